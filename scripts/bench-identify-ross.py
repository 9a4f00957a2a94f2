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
import ross as rs
from scipy.optimize import least_squares

ELEMENT_MM = 50.0
SECTIONS = [(282, 194), (190, 180), (87.5, 194), (290, 220.4), (1361, 220.4), (532, 220.4),
            (112.5, 194), (190, 180), (95, 194)]            # mm, paper Table 1
SLEEVE = dict(start=849.5, length=1361.0, d_in=220.4, d_out=625.0)
STEEL = rs.Material(name="steel", rho=7800.0, E=210e9, Poisson=0.3)

def model(e_a, rho_a, k_w):
    arm = rs.Material(name="armature", rho=rho_a, E=e_a, Poisson=0.3)
    shaft, xs = [], [0.0]
    for l, d in SECTIONS:
        n = max(1, round(l / ELEMENT_MM))
        for _ in range(n):
            shaft.append(rs.ShaftElement(L=l / n / 1000, idl=0.0, odl=d / 1000, material=STEEL,
                                         shear_effects=True, rotary_inertia=True, gyroscopic=True))
            xs.append(xs[-1] + l / n)
    i0 = min(range(len(xs)), key=lambda i: abs(xs[i] - SLEEVE["start"]))
    i1 = min(range(len(xs)), key=lambda i: abs(xs[i] - SLEEVE["start"] - SLEEVE["length"]))
    sleeve = [rs.ShaftElement(L=(xs[i + 1] - xs[i]) / 1000, idl=SLEEVE["d_in"] / 1000,
                              odl=SLEEVE["d_out"] / 1000, material=arm, shear_effects=True,
                              rotary_inertia=True, gyroscopic=True) for i in range(i0, i1)]
    first = len(shaft) + 1                                   # first node of the second shaft
    # Free-free: 1 N/m stand-ins at the ends (ROSS needs bearings).
    bearings = [rs.BearingElement(n=0, kxx=1.0, cxx=0.0), rs.BearingElement(n=len(shaft), kxx=1.0, cxx=0.0)]
    for j, i in enumerate(range(i0, i1 + 1)):
        share = (xs[min(i + 1, i1)] - xs[max(i - 1, i0)]) / 2 / 1000
        bearings.append(rs.BearingElement(n=i, n_link=first + j, kxx=k_w * share, cxx=0.0))
    return rs.CoAxialRotor([shaft, sleeve], [], bearings)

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
