#!/usr/bin/env bash
# rotormodal `campbell` against ROSS on models/stepped-rotor-bearings.toml (the Table 3 shaft,
# a disk at mid-span, 1e8 N/m bearings at the ends), 0 to 30000 rpm: whirl frequencies side by
# side per speed and direction, and the time of both on one core. Installs ROSS into a virtual
# environment under target/ (shared with bench-compare.sh). Writes target/campbell-ross.md.
# Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
RPM=${RPM:-30000}; STEPS=${STEPS:-7}; FMAX=${FMAX:-1500}
VENV=target/bench-venv
PY=$(command -v python3.13 || command -v python3.12 || command -v python3)
if [ ! -x "$VENV/bin/python" ]; then "$PY" -m venv "$VENV"; fi
"$VENV/bin/python" -c "import ross" >/dev/null 2>&1 || "$VENV/bin/pip" install --quiet ross-rotordynamics "plotly<6" numpy scipy pandas
cargo build --release --quiet
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
ross=$(taskset -c 0 "$VENV/bin/python" scripts/campbell-ross.py "$RPM" "$STEPS" "$FMAX" 2>/dev/null | tail -1)
CMD=(taskset -c 0 ./target/release/rotormodal campbell models/stepped-rotor-bearings.toml
     --speeds "0:$RPM:$STEPS" --fmax "$FMAX" --format json)
"${CMD[@]}" > target/campbell-ours.json
# Median wall time of 7 whole-process runs (one run is a few ms: /usr/bin/time is too coarse).
t_ours=$("$VENV/bin/python" - "${CMD[@]}" <<'PY'
import statistics, subprocess, sys, time
ts = []
for _ in range(7):
    t0 = time.perf_counter()
    subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
    ts.append(time.perf_counter() - t0)
print(statistics.median(ts))
PY
)
"$VENV/bin/python" - "$ross" "$t_ours" <<'PY' | tee target/campbell-ross.md
import json, sys
ross = json.loads(sys.argv[1]); t_ours = float(sys.argv[2])
ours = json.load(open("target/campbell-ours.json"))
def at(k, whirl):
    return sorted(l["frequencies_hz"][k] for l in ours["lines"]
                  if l["whirl"] == whirl and l["frequencies_hz"][k] is not None)
print("| speed rpm | whirl | rotormodal (exact) Hz | ROSS (1 cm elements) Hz | difference % |")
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
print()
print(f"Largest difference at speed: {worst:.4f} %")
print()
print("| timing, one core | rotormodal campbell (whole process) | ROSS run_modal, summed over speeds | ratio |")
print("|---|---|---|---|")
print(f"| {len(ross['speeds_rpm'])} speeds, up to {ours['fmax_hz']:.0f} Hz | {t_ours*1000:.1f} ms | {t_ross:.1f} s | {t_ross/t_ours:.0f}× |")
PY
