#!/usr/bin/env bash
# Behaviour unchanged? Builds REF (default HEAD) in a scratch worktree, runs
# scripts/golden-outputs.sh with both binaries and diffs every output byte for byte.
#
#   scripts/same-outputs.sh            # working tree against HEAD
#   scripts/same-outputs.sh v0.3       # working tree against a tag or commit
set -euo pipefail
ref=${1:-HEAD}
root=$(cd "$(dirname "$0")/.." && pwd)
scratch=${TMPDIR:-/tmp}/rotormodal-same-outputs
rm -rf "$scratch/before" "$scratch/after"
mkdir -p "$scratch"
if [ ! -d "$scratch/tree" ]; then
    git -C "$root" worktree add --detach "$scratch/tree" "$ref" >/dev/null
else
    git -C "$scratch/tree" checkout --quiet --detach "$ref"
fi
# the scratch build shares nothing with the working tree's target/, so both stay incremental
(cd "$scratch/tree" && cargo build --release --quiet --bin rotormodal)
(cd "$root" && cargo build --release --quiet --bin rotormodal)
BIN="$scratch/tree/target/release/rotormodal" "$root/scripts/golden-outputs.sh" "$scratch/before" >/dev/null
"$root/scripts/golden-outputs.sh" "$scratch/after" >/dev/null
if diff -r "$scratch/before" "$scratch/after"; then
    echo "identical: $(find "$scratch/after" -type f | wc -l) outputs, $(git -C "$root" rev-parse --short "$ref") vs working tree"
else
    echo "outputs differ from $ref (above)" >&2
    exit 1
fi
