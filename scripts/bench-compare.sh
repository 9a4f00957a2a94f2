#!/usr/bin/env bash
# rotormodal side by side with what users would otherwise run, in one run on this machine,
# every side pinned to one core (taskset) with BLAS/OpenMP threads set to 1, wall and CPU time:
#   1. `modes` vs ROSS `run_modal` on the paper's Table 4 rotor (1 cm elements, dense solver);
#   2. `identify` vs scipy.optimize.least_squares over ROSS run_modal (exciter, 3 parameters);
#   3. `peaks` vs numpy/scipy/pandas on a 60 s, 3-channel, 51.2 kHz recording (bench-signal.sh);
#   4. `campbell` vs ROSS per-speed run_modal (campbell-ross.sh);
#   5. a Monte Carlo of 10 000 exciter models through the Python package vs the same loop over
#      ROSS run_modal (bench-python-mc.py; ROSS on the first MC_ROSS draws, default 20).
# Installs numpy, scipy, pandas and ROSS into a virtual environment under target/ (ROSS 3.x
# needs Python >= 3.13; with an older Python pip picks the newest ROSS that installs).
# Writes target/bench-compare.md. Not part of CI. SKIP="modes signal campbell" leaves parts out;
# RUNS (default 3) sets the repetitions, IDENTIFY_NFEV (default 40) caps the scipy loop.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-3}
SKIP=${SKIP:-}
skip() { case " $SKIP " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
NFEV=${IDENTIFY_NFEV:-40}
. scripts/venv.sh
cargo build --release --quiet
ROSS_VERSION=$("$VENV/bin/python" -c "import ross; print(ross.__version__)" 2>/dev/null | tail -1)

# Median wall and CPU seconds of RUNS whole-process runs of one or more commands separated by
# `--`, the commands alternating (A B A B ...) so that drift hits all alike: "wall cpu" per
# command, space-separated.
time_runs() {
  "$VENV/bin/python" - "$RUNS" "$@" <<'PY'
import os, statistics, subprocess, sys, time
runs, args = int(sys.argv[1]), sys.argv[2:]
cmds, cur = [], []
for a in args:
    if a == "--":
        cmds.append(cur); cur = []
    else:
        cur.append(a)
cmds.append(cur)
wall = [[] for _ in cmds]; cpu = [[] for _ in cmds]
for _ in range(runs):
    for i, cmd in enumerate(cmds):
        t0, c0 = time.perf_counter(), os.times()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        c1 = os.times()
        wall[i].append(time.perf_counter() - t0)
        cpu[i].append((c1.children_user - c0.children_user) + (c1.children_system - c0.children_system))
print(" ".join(f"{statistics.median(w)} {statistics.median(c)}" for w, c in zip(wall, cpu)))
PY
}

# 1. Modes of the Table 4 rotor.
if ! skip modes; then
ross=$(taskset -c 0 "$VENV/bin/python" scripts/bench-ross.py "$RUNS" 2>/dev/null | tail -1)
ours_ff=$(taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --count 9 --format json)
ours_kw=$(taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --count 9 --format json --set shaft.left.k_w=1e8 --set shaft.right.k_w=1e8)
# In process: criterion's estimate for the same root set, measured now, on the same core.
taskset -c 0 cargo bench --quiet --bench exact_model -- "full root set/Table 4 rotor" > target/bench-criterion.txt 2>/dev/null
crit=$(grep -A1 "Table 4 rotor, all modes below 5 kHz" target/bench-criterion.txt | grep -o "time: *\[[^]]*\]" | head -1 | tr -d '[]' | awk '{print $4, $5}')
t_crit=$("$VENV/bin/python" -c "import sys; v, u = sys.argv[1], sys.argv[2]; print(float(v) * {'ns': 1e-9, 'µs': 1e-6, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[u])" $crit)
t_whole=$(time_runs taskset -c 0 ./target/release/rotormodal modes models/stepped-rotor.toml --fmax 5000 --format json \
  -- taskset -c 0 "$VENV/bin/python" scripts/bench-ross.py 1 once)
"$VENV/bin/python" - "$ross" "$ours_ff" "$ours_kw" $t_whole $t_crit <<'PY' > target/bench-modes.md
import json, sys
ross = json.loads(sys.argv[1]); ff = json.loads(sys.argv[2]); kw = json.loads(sys.argv[3])
t_ours, c_ours = float(sys.argv[4]), float(sys.argv[5])
t_rw, c_rw = float(sys.argv[6]), float(sys.argv[7])
t_in = float(sys.argv[8])
print("## Modes of the Table 4 rotor: rotormodal `modes` vs ROSS `run_modal`\n")
print("| case | mode | rotormodal (exact) Hz | ROSS (1 cm) Hz | difference % |")
print("|---|---|---|---|---|")
worst = 0.0
for name, ours in (("free-free", ff), ("k_w=1e8", kw)):
    ours_f = [f for f in ours["frequencies_hz"] if f > 5.0]
    for i, (a, b) in enumerate(zip(ours_f, ross[name]["frequencies_hz"])):
        worst = max(worst, abs(b - a) / a)
        print(f"| {name} | {i+1} | {a:.1f} | {b:.1f} | {100*(b-a)/a:+.3f} |")
print(f"\nLargest difference {100*worst:.3f} %.\n")
print("| timing, one core | rotormodal | ROSS run_modal | ratio |")
print("|---|---|---|---|")
tr, cr = ross["free-free"]["median_s"], ross["free-free"]["median_cpu_s"]
print(f"| all modes below 5 kHz, in process: criterion `exact_model` vs `run_modal` alone | {t_in*1000:.2f} ms | {tr:.2f} s | {tr/t_in:.0f}× |")
print(f"| whole process (start, read/build the model, solve), wall | {t_ours:.3f} s | {t_rw:.2f} s | {t_rw/t_ours:.0f}× |")
print(f"| whole process, CPU | {c_ours:.3f} s | {c_rw:.2f} s | {c_rw/max(c_ours, 1e-3):.0f}× |")
print(f"| rotormodal whole process vs `run_modal` alone | {t_ours:.3f} s | {tr:.2f} s | {tr/t_ours:.0f}× |")
PY
fi

# 2. Identification: synthetic measured list from the exact model at known parameters
# (k_theta = 0, which ROSS cannot represent otherwise), the same start 30 % off for both.
TRUTH="--set sleeves.armature.contact.k_theta=0 --set materials.armature.youngs_modulus=8e10 --set materials.armature.density=5800 --set sleeves.armature.contact.k_w=3.5e8"
meas=$(./target/release/rotormodal modes models/exciter.toml --count 5 --format json $TRUTH \
  | "$VENV/bin/python" -c "import json,sys; print(','.join('%.6f'%f for f in json.load(sys.stdin)['frequencies_hz']))")
echo "{\"frequencies_hz\": [$meas]}" > target/bench-identify-measured.json
FREE=materials.armature.youngs_modulus,materials.armature.density,sleeves.armature.contact.k_w
START="--set sleeves.armature.contact.k_theta=0 --set materials.armature.youngs_modulus=1.04e11 --set materials.armature.density=4500 --set sleeves.armature.contact.k_w=5.0e8"
ours_id=$(taskset -c 0 ./target/release/rotormodal identify models/exciter.toml --measured target/bench-identify-measured.json --free $FREE $START --starts 1 --format json 2>/dev/null)
t_id=$(time_runs taskset -c 0 ./target/release/rotormodal identify models/exciter.toml --measured target/bench-identify-measured.json --free $FREE $START --starts 1 --format json)
ross_id=$(taskset -c 0 "$VENV/bin/python" scripts/bench-identify-ross.py "$meas" 1.04e11 4500 5.0e8 "$NFEV" 2>/dev/null | tail -1)
"$VENV/bin/python" - "$ours_id" "$ross_id" $t_id <<'PY' > target/bench-identify.md
import json, sys
ours = json.loads(sys.argv[1]); ross = json.loads(sys.argv[2]); t, c = float(sys.argv[3]), float(sys.argv[4])
truth = {"youngs_modulus": 8e10, "density": 5800.0, "k_w": 3.5e8}
mine = {k.split(".")[-1]: v for k, v in ours["parameters"].items()}
print("## Identification: rotormodal `identify` vs scipy least_squares over ROSS run_modal\n")
print("Exciter rotor, armature E and ρ and contact k_w (k_θ = 0: ROSS has no rotational link")
print("stiffness), measured list = the exact model's first 5 frequencies at E = 80 GPa,")
print("ρ = 5800 kg/m³, k_w = 3.5e8 N/m², one start at E = 104 GPa, ρ = 4500, k_w = 5e8 for both.")
print("ROSS: CoAxialRotor, 5 cm elements, armature tied by link bearings at every node.\n")
print("| parameter | truth | rotormodal | error % | scipy + ROSS | error % |")
print("|---|---|---|---|---|---|")
for k, v in truth.items():
    a, b = mine[k], ross["parameters"][k]
    print(f"| {k} | {v:.4g} | {a:.6g} | {100*(a-v)/v:+.3f} | {b:.6g} | {100*(b-v)/v:+.3f} |")
print()
print("| timing, one core | rotormodal identify (whole process) | scipy + ROSS | ratio |")
print("|---|---|---|---|")
print(f"| one start, wall | {t:.3f} s | {ross['seconds']:.1f} s ({ross['evaluations']} model evaluations of {ross['median_evaluation_s']:.1f} s; {ross['message']}) | {ross['seconds']/t:.0f}× |")
print(f"| one start, CPU | {c:.3f} s | {ross['cpu_seconds']:.1f} s | {ross['cpu_seconds']/max(c, 1e-3):.0f}× |")
PY

# 5. Monte Carlo through the Python package (both cores for modes_many, as a user runs it).
if ! skip python; then
"$VENV/bin/pip" install --quiet ./python
mc=$(cd scripts && "../$VENV/bin/python" bench-python-mc.py "${MC_N:-10000}" "${MC_ROSS:-20}" 2>/dev/null | tail -1)
"$VENV/bin/python" - "$mc" <<'PY' > target/bench-python.md
import json, sys
m = json.loads(sys.argv[1])
print("## Monte Carlo of the exciter's first 5 frequencies: Python package vs ROSS run_modal\n")
print(f"E_a, ρ_a and k_w log-normal (σ = 10 %) around 80 GPa, 5800 kg/m³, 3.5e8 N/m², k_θ = 0.")
print(f"rotormodal: {m['n']} models (`Rotor.with_values`, `modes_many` on both cores); ROSS:")
print(f"CoAxialRotor with 5 cm elements, `run_modal` per model, on the first {m['n_ross']} draws.")
print(f"Largest difference between the two on those draws: {100*m['max_difference']:.3f} % (ROSS's discretisation).\n")
print("| per model | rotormodal (Python) | ROSS run_modal | ratio |")
print("|---|---|---|---|")
r = m["ross_per_model_s"]
print(f"| both cores (modes_many) | {1e3*m['ours_per_model_s']:.3f} ms | {r:.2f} s | {r/m['ours_per_model_s']:.0f}× |")
print(f"| one core (Rotor.modes in a loop) | {1e3*m['ours_one_core_per_model_s']:.3f} ms | {r:.2f} s | {r/m['ours_one_core_per_model_s']:.0f}× |")
print(f"\n{m['n']} rotormodal models in {m['ours_s']:.2f} s (building them {m['ours_build_s']:.2f} s); first-mode spread {m['std_hz'][0]:.2f} Hz around {m['mean_hz'][0]:.2f} Hz.")
PY
fi

# 6. The modal estimator against sdypy-EMA on the simulated hammer tests (SKIP=ema leaves it
# out; needs sdypy-EMA and pyuff in the venv).
if ! skip ema; then
  "$VENV/bin/pip" install --quiet sdypy-EMA pyuff >/dev/null 2>&1 || true
  rm -rf target/hammer-cases
  HAMMER_CASES_OUT=target/hammer-cases cargo test --release --quiet --test hammer_cases export -- --ignored >/dev/null
  "$VENV/bin/python" scripts/bench-ema-compare.py target/hammer-cases 2>/dev/null > target/bench-ema.md
fi

# 3. Signal chain, 4. Campbell.
case " $SKIP " in *" signal "*) ;; *) RUNS=$RUNS bash scripts/bench-signal.sh >/dev/null ;; esac
case " $SKIP " in *" campbell "*) ;; *) bash scripts/campbell-ross.sh >/dev/null ;; esac

{
  echo "# rotormodal against the tools users would otherwise run"
  echo
  echo "$(date -u +%Y-%m-%d), $(getconf _NPROCESSORS_ONLN) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), ROSS $ROSS_VERSION, every side pinned to one core; medians of $RUNS runs."
  echo
  skip modes || { cat target/bench-modes.md; echo; }
  cat target/bench-identify.md; echo
  case " $SKIP " in *" signal "*) ;; *) echo "## Signal chain: rotormodal \`peaks\` vs numpy/scipy/pandas"; echo; cat target/bench-signal.md; echo ;; esac
  case " $SKIP " in *" campbell "*) ;; *) echo "## Campbell diagram: rotormodal \`campbell\` vs ROSS"; echo; cat target/campbell-ross.md ;; esac
  skip python || { echo; cat target/bench-python.md; }
  skip ema || { echo; echo "## Modal estimation: rotormodal vs sdypy-EMA (LSCF + LSFD), simulated hammer tests"; echo; cat target/bench-ema.md; }
} > target/bench-compare.md
cat target/bench-compare.md
