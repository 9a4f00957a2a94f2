#!/usr/bin/env bash
# rotormodal `modes` against ROSS `run_modal` on the paper's Table 4 rotor (1 cm elements,
# dense eigensolver), both pinned to one core: frequencies side by side and times, as a table in
# target/bench-compare.md. Installs ROSS into a virtual environment under target/. Not part of CI.
# (The signal-chain comparison with numpy/scipy/pandas is scripts/bench-signal.sh.)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-3}
VENV=target/bench-venv
PY=$(command -v python3.13 || command -v python3.12 || command -v python3)
if [ ! -x "$VENV/bin/python" ]; then "$PY" -m venv "$VENV"; fi
"$VENV/bin/python" -c "import ross" >/dev/null 2>&1 || "$VENV/bin/pip" install --quiet ross-rotordynamics "plotly<6" numpy scipy pandas
cargo build --release --quiet
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
ross=$(taskset -c 0 "$VENV/bin/python" scripts/bench-ross.py "$RUNS" 2>/dev/null | tail -1)
ours_ff=$(taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --count 9 --format json)
ours_kw=$(taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --count 9 --format json --set shaft.left.k_w=1e8 --set shaft.right.k_w=1e8)
t_ours=()
for r in $(seq "$RUNS"); do
  /usr/bin/time -o target/bench-time.txt -f "%e" taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --fmax 5000 --format json >/dev/null
  t_ours+=("$(tail -1 target/bench-time.txt)")
done
"$VENV/bin/python" - "$ross" "$ours_ff" "$ours_kw" "${t_ours[@]}" <<'PY' | tee target/bench-compare.md
import json, statistics, sys
ross = json.loads(sys.argv[1]); ff = json.loads(sys.argv[2]); kw = json.loads(sys.argv[3])
t_ours = statistics.median(float(x) for x in sys.argv[4:])
print("| case | mode | rotormodal (exact) Hz | ROSS (1 cm) Hz | difference % |")
print("|---|---|---|---|---|")
for name, ours in (("free-free", ff), ("k_w=1e8", kw)):
    ours_f = [f for f in ours["frequencies_hz"] if f > 5.0]
    for i, (a, b) in enumerate(zip(ours_f, ross[name]["frequencies_hz"])):
        print(f"| {name} | {i+1} | {a:.1f} | {b:.1f} | {100*(b-a)/a:+.2f} |")
print()
print("| timing, one core | rotormodal | ROSS run_modal | ratio |")
print("|---|---|---|---|")
tr = ross["free-free"]["median_s"]
print(f"| all modes below 5 kHz, whole process vs run_modal alone | {t_ours:.3f} s | {tr:.2f} s | {tr/t_ours:.0f}× |")
print(f"| in-process (criterion: 0.71 ms) | 0.00071 s | {tr:.2f} s | {tr/0.00071:.0f}× |")
PY
