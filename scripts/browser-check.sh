#!/usr/bin/env bash
# The browser check of the HTML reports (.ci/run): renders `run`'s report of the shipped
# exciter campaign and `diagnose`'s of the loosened pair in headless Chromium (Debian's
# chromium, installed where absent; playwright-core from npm into target/browser-check) and
# fails on console errors, missing images, horizontal overflow at 800 px, a legend over the
# data or overlapping/clipped text in a figure, a still animation. Screenshots: docs/img/
# (SHOTS=dir to put them elsewhere).
set -euo pipefail
cd "$(dirname "$0")/.."
work=target/browser-check
shots=${SHOTS:-docs/img}
if ! command -v chromium >/dev/null 2>&1; then
  apt-get update && apt-get install -y chromium
fi
mkdir -p "$work"
if [ ! -d "$work/node_modules/playwright-core" ]; then
  (cd "$work" && { [ -f package.json ] || npm init -y >/dev/null; } && npm install --no-audit --no-fund playwright-core@1)
fi
bin=${BIN:-target/release/rotormodal}
[ -x "$bin" ] || cargo build --release --bin rotormodal
rm -rf "$work/run" "$work/diagnose"
"$bin" run recordings/exciter/test.toml --out "$work/run" --quiet >/dev/null
"$bin" diagnose recordings/exciter/test.toml recordings/exciter-loosened/test.toml \
  --locate sleeves.armature.contact --quiet --out "$work/diagnose" >/dev/null
cp scripts/browser-check.mjs "$work/check.mjs"
SHOTS_800=${SHOTS_800:-$work} node "$work/check.mjs" "$shots" run="$work/run/report.html" diagnose="$work/diagnose/report.html"
