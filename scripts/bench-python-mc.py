"""Monte Carlo of the exciter's first 5 frequencies: rotormodal's Python package against the
same loop over ROSS run_modal, side by side in one run (scripts/bench-compare.sh, part 5).

Both sides draw the armature's E and density and the contact k_w log-normally (σ = 10 %)
around E = 80 GPa, ρ = 5800 kg/m³, k_w = 3.5e8 N/m² with k_θ = 0 (ROSS has no rotational link
stiffness). rotormodal: N models built with Rotor.with_values and solved by modes_many (both
cores, and again on one). ROSS: the CoAxialRotor of scripts/ross_models.py with 5 cm
elements, run_modal per model, on the first N_ROSS draws (a ROSS model takes ~0.1 s, so the
full N would take minutes; the per-model time is what is compared). Prints JSON.

argv: N (default 10000), N_ROSS (default 100)."""
import json, os, sys, time
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
N = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
N_ROSS = int(sys.argv[2]) if len(sys.argv) > 2 else 100
ROOT = os.path.join(os.path.dirname(__file__), "..")
FREE = ["materials.armature.youngs_modulus", "materials.armature.density",
        "sleeves.armature.contact.k_w"]
rng = np.random.default_rng(2026)
draws = np.array([8e10, 5800.0, 3.5e8]) * np.exp(0.1 * rng.standard_normal((N, 3)))

import rotormodal
base = rotormodal.load_rotor(os.path.join(ROOT, "models/exciter.toml"),
                             set={"sleeves.armature.contact.k_theta": 0.0})
t0, c0 = time.perf_counter(), time.process_time()
models = [base.with_values(dict(zip(FREE, d))) for d in draws]
t_build = time.perf_counter() - t0
f_ours = rotormodal.modes_many(models, count=5)
t_ours, c_ours = time.perf_counter() - t0, time.process_time() - c0
# One core: the same models one at a time.
t1 = time.perf_counter()
one = np.array([m.modes(count=5) for m in models[:max(N // 10, 1)]])
t_one = (time.perf_counter() - t1) / max(N // 10, 1)
assert np.array_equal(one, f_ours[: len(one)])

from bench_identify_ross_model import bending, model   # noqa: E402  (scripts/)
t2, c2 = time.perf_counter(), time.process_time()
f_ross = np.array([bending(model(*d), 5) for d in draws[:N_ROSS]])
t_ross, c_ross = time.perf_counter() - t2, time.process_time() - c2
diff = np.nanmax(np.abs(f_ross - f_ours[:N_ROSS]) / f_ours[:N_ROSS])
print(json.dumps({
    "n": N, "n_ross": N_ROSS,
    "ours_s": t_ours, "ours_cpu_s": c_ours, "ours_build_s": t_build,
    "ours_per_model_s": t_ours / N, "ours_one_core_per_model_s": t_one,
    "ross_s": t_ross, "ross_cpu_s": c_ross, "ross_per_model_s": t_ross / N_ROSS,
    "max_difference": float(diff),
    "mean_hz": f_ours.mean(axis=0).tolist(), "std_hz": f_ours.std(axis=0).tolist(),
}))
