"""The identification loop a ROSS user would write: scipy.optimize.least_squares over ROSS
run_modal, fitting the exciter armature's E and rho and the shaft-armature contact stiffness
k_w to measured frequencies. ROSS has no distributed contact and no rotational link stiffness,
so the armature is a coaxial shaft (CoAxialRotor) tied to the shaft at every node by link
bearings of k_w times the node's share of the contact length, and both sides use k_theta = 0
(three parameters, not the paper's four). Elements of about ELEMENT_MM, the x/y pairs of
bending modes kept (axial and torsional modes come single). One start, at most MAX_NFEV model
evaluations. Prints JSON. Used by scripts/bench-compare.sh; not part of CI.

argv: measured frequencies (comma-separated Hz), start E, rho, k_w, max_nfev."""
import json, math, sys, time
import numpy as np
from scipy.optimize import least_squares
from ross_models import exciter

ELEMENT_MM = 50.0

def model(e_a, rho_a, k_w):
    return exciter(e_a, rho_a, k_w, ELEMENT_MM)

def bending(rotor, count):
    wn = sorted(w for w in rotor.run_modal(speed=0, num_modes=4 * count + 12, sparse=False).wn
                if w > 2 * math.pi * 5.0)
    f, i = [], 0
    while i + 1 < len(wn) and len(f) < count:
        if abs(wn[i + 1] - wn[i]) <= 1e-6 * wn[i]:
            f.append(wn[i] / (2 * math.pi)); i += 2
        else:
            i += 1
    return np.array(f + [np.nan] * (count - len(f)))

if __name__ == "__main__":
    measured = np.array([float(x) for x in sys.argv[1].split(",")])
    p0 = np.array([float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])])
    max_nfev = int(sys.argv[5])
    evals = []
    def residual(x):
        p = p0 * np.exp(x)                                   # log space, as rotormodal
        t0 = time.perf_counter()
        f = bending(model(*p), len(measured))
        evals.append(time.perf_counter() - t0)
        return (f - measured) / measured
    t0, c0 = time.perf_counter(), time.process_time()
    r = least_squares(residual, np.zeros(3), method="trf", x_scale=1.0, diff_step=1e-4,
                      max_nfev=max_nfev)
    total, cpu = time.perf_counter() - t0, time.process_time() - c0
    p = p0 * np.exp(r.x)
    print(json.dumps({"parameters": {"youngs_modulus": p[0], "density": p[1], "k_w": p[2]},
                      "rms_percent": float(100 * np.sqrt(np.mean(r.fun ** 2))),
                      "evaluations": len(evals), "seconds": total, "cpu_seconds": cpu,
                      "median_evaluation_s": float(np.median(evals)),
                      "status": int(r.status), "message": r.message}))
