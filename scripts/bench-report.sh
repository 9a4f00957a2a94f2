#!/usr/bin/env bash
# How long `run --out` takes to write the report folder of the shipped exciter campaign, this
# tree's writer against an older one (OLD_BIN, default: REF=main built in a scratch worktree),
# in one run, the two alternating (A B A B ...) so that the machine's load hits both alike.
# The time is the span between the progress lines "writing the report to" and "done" (the
# folder and the text summary; the analysis before it is the same in both). Prints each
# side's median and the ratio new/old.
#   scripts/bench-report.sh            # RUNS=5 REF=main
#   OLD_BIN=/path/to/old/rotormodal scripts/bench-report.sh
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-5}
new=${NEW_BIN:-target/release/rotormodal}
[ -x "$new" ] || cargo build --release --quiet --bin rotormodal
if [ -z "${OLD_BIN:-}" ]; then
  ref=${REF:-main}
  scratch=${TMPDIR:-/tmp}/rotormodal-bench-report
  [ -d "$scratch/tree" ] || git worktree add --detach "$scratch/tree" "$ref" >/dev/null
  git -C "$scratch/tree" checkout --quiet --detach "$ref"
  (cd "$scratch/tree" && cargo build --release --quiet --bin rotormodal)
  OLD_BIN="$scratch/tree/target/release/rotormodal"
fi
python3 - "$RUNS" "$OLD_BIN" "$new" <<'PY'
import re, statistics, subprocess, sys, tempfile
runs, old, new = int(sys.argv[1]), sys.argv[2], sys.argv[3]
def once(binary):
    with tempfile.TemporaryDirectory() as d:
        err = subprocess.run([binary, "run", "recordings/exciter/test.toml", "--out", d + "/r"],
                             capture_output=True, text=True, check=True).stderr
    t = {}
    for line in err.splitlines():
        m = re.match(r"\[\s*([0-9.]+) s\] (.*)", line)
        if m and m.group(2).startswith("writing the report"):
            t["start"] = float(m.group(1))
        elif m and m.group(2) == "done":
            t["end"] = float(m.group(1))
    return t["end"] - t["start"]
times = {old: [], new: []}
for _ in range(runs):
    for b in (old, new):
        times[b].append(once(b))
mo, mn = statistics.median(times[old]), statistics.median(times[new])
print(f"report folder written (median of {runs}): old {mo:.3f} s, new {mn:.3f} s, ratio new/old {mn / mo:.2f}")
print("old:", " ".join(f"{x:.3f}" for x in times[old]))
print("new:", " ".join(f"{x:.3f}" for x in times[new]))
PY
