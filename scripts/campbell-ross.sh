#!/usr/bin/env bash
# rotormodal `campbell` against ROSS, whirl frequencies side by side per speed and direction and
# the time of both on one core, on two rotors:
#   models/stepped-rotor-bearings.toml (Table 3 shaft, disk, 1e8 N/m end bearings), 0-30000 rpm;
#   models/exciter-bearings.toml with k_theta = 0 (ROSS has no rotational contact), 0-3600 rpm.
# Installs ROSS into a virtual environment under target/ (shared with bench-compare.sh). Writes
# target/campbell-ross.md. Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/venv.sh
cargo build --release --quiet

compare() { # case rotor-file rpm steps fmax [--set ...]
  local case=$1 file=$2 rpm=$3 steps=$4 fmax=$5; shift 5
  local ross
  ross=$(taskset -c 0 "$VENV/bin/python" scripts/campbell-ross.py "$case" "$rpm" "$steps" "$fmax" 2>/dev/null | tail -1)
  local cmd=(taskset -c 0 ./target/release/rotormodal campbell "$file" --speeds "0:$rpm:$steps" --fmax "$fmax" --format json "$@")
  "${cmd[@]}" > "target/campbell-ours-$case.json"
  # Median wall time of 7 whole-process runs (one run is a few ms: /usr/bin/time is too coarse).
  local t_ours
  t_ours=$("$VENV/bin/python" - "${cmd[@]}" <<'PY'
import statistics, subprocess, sys, time
ts = []
for _ in range(7):
    t0 = time.perf_counter()
    subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
    ts.append(time.perf_counter() - t0)
print(statistics.median(ts))
PY
)
  "$VENV/bin/python" - "$ross" "$t_ours" "target/campbell-ours-$case.json" "$file $*" <<'PY'
import json, sys
ross = json.loads(sys.argv[1]); t_ours = float(sys.argv[2])
ours = json.load(open(sys.argv[3]))
def at(k, whirl):
    return sorted(l["frequencies_hz"][k] for l in ours["lines"]
                  if l["whirl"] == whirl and l["frequencies_hz"][k] is not None)
print(f"### `{sys.argv[4].strip()}`\n")
print("| speed rpm | whirl | rotormodal (exact) Hz | ROSS Hz | difference % |")
print("|---|---|---|---|---|")
worst = 0.0
for k, rpm in enumerate(ross["speeds_rpm"]):
    for whirl, key in (("forward", "forward_hz"), ("backward", "backward_hz")):
        mine = at(k, whirl)
        for f in ross[key][k]:
            # ROSS classifies whirl from its orbits and may drop or mislabel a mode: pair each
            # of its frequencies with the nearest exact one of the same direction.
            a = min(mine, key=lambda x: abs(x - f)) if mine else float("nan")
            d = 100 * (f - a) / a
            if rpm > 0:
                worst = max(worst, abs(d))
            print(f"| {rpm:.0f} | {whirl} | {a:.3f} | {f:.3f} | {d:+.4f} |")
t_ross = sum(ross["seconds"])
print(f"\nLargest difference at speed: {worst:.4f} %\n")
print("| timing, one core | rotormodal campbell (whole process) | ROSS run_modal, summed over speeds | ratio |")
print("|---|---|---|---|")
print(f"| {len(ross['speeds_rpm'])} speeds, up to {ours['fmax_hz']:.0f} Hz | {t_ours*1000:.1f} ms | {t_ross:.1f} s | {t_ross/t_ours:.0f}× |\n")
PY
}

{
  compare stepped models/stepped-rotor-bearings.toml 30000 7 1500
  compare exciter models/exciter-bearings.toml 3600 4 400 --set sleeves.armature.contact.k_theta=0
} | tee target/campbell-ross.md
