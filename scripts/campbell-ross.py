"""ROSS whirl frequencies per speed for scripts/campbell-ross.sh (not part of CI). Prints JSON.

argv: case, top speed rpm, steps, fmax Hz. Cases:
  stepped  models/stepped-rotor-bearings.toml: the paper's Table 3 shaft in 1 cm Timoshenko
           elements (shear, rotary inertia, gyroscopic), a disk at mid-span, isotropic 1e8 N/m
           bearings at the ends;
  exciter  models/exciter-bearings.toml with k_theta = 0 (see ross_models.py): 2 cm elements,
           the armature a coaxial shaft on link bearings, 1e9 N/m bearings at the journals.
Whirl frequencies from run_modal with the dense eigensolver (ROSS's own run_campbell takes the
sparse ARPACK path), split by ROSS's whirl classification."""
import json, math, sys, time
import ross as rs
from ross_models import exciter

D = [24, 50, 40, 46, 36, 54, 36, 46, 40, 50, 24]   # cm, paper Table 3
L = [20, 15, 15, 20, 20, 10, 20, 20, 15, 15, 20]
DISK = dict(m=38.42, Id=0.7544, Ip=1.5062)          # as in the rotor file

def stepped():
    steel = rs.Material(name="steel", rho=7800.0, E=210e9, Poisson=0.3)
    elements = []
    for d, l in zip(D, L):
        for _ in range(int(round(l))):              # 1 cm elements
            elements.append(rs.ShaftElement(L=0.01, idl=0.0, odl=d / 100.0, material=steel,
                                            shear_effects=True, rotary_inertia=True, gyroscopic=True))
    nodes = len(elements)
    disk = rs.DiskElement(n=95, m=DISK["m"], Id=DISK["Id"], Ip=DISK["Ip"])
    bearings = [rs.BearingElement(n=0, kxx=1e8, cxx=0.0), rs.BearingElement(n=nodes, kxx=1e8, cxx=0.0)]
    return rs.Rotor(elements, disk_elements=[disk], bearing_elements=bearings)

if __name__ == "__main__":
    case, rpm_to, steps, fmax = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
    if case == "stepped":
        r = stepped()
    else:
        r = exciter(76943391600.0, 6035.0, 413397935.0, 20.0, supports=((377.0, 1e9), (2950.0, 1e9)))
    out = {"speeds_rpm": [], "forward_hz": [], "backward_hz": [], "seconds": []}
    for k in range(steps):
        rpm = rpm_to * k / (steps - 1)
        w = rpm * math.pi / 30.0
        t0 = time.perf_counter()
        m = r.run_modal(speed=w, num_modes=40, sparse=False)
        whirl = m.whirl_direction()
        out["seconds"].append(time.perf_counter() - t0)
        fw, bw = [], []
        for wd, d in zip(m.wd, whirl):
            f = wd / (2 * math.pi)
            if f <= 0.0 or f > fmax:
                continue
            if d == "Forward":
                fw.append(f)
            elif d == "Backward":
                bw.append(f)
            # "Mixed" and None (axial, torsional) are left out; at speed 0 the x/y pairs have
            # no defined whirl and ROSS may call them anything.
        out["speeds_rpm"].append(rpm)
        out["forward_hz"].append(sorted(fw))
        out["backward_hz"].append(sorted(bw))
    print(json.dumps(out))
