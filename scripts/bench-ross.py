"""ROSS run_modal on the Table 4 rotor (1 cm Timoshenko elements, dense eigensolver), printed as
JSON: frequencies (one per x/y pair) and the median time of `runs` calls. Used by
scripts/bench-compare.sh; not part of CI."""
import json, math, sys, time
import ross as rs

D = [24, 50, 40, 46, 36, 54, 36, 46, 40, 50, 24]   # cm, paper Table 3
L = [20, 15, 15, 20, 20, 10, 20, 20, 15, 15, 20]

def rotor(k_w):
    steel = rs.Material(name="steel", rho=7800.0, E=210e9, Poisson=0.3)
    elements = []
    for d, l in zip(D, L):
        n = int(round(l))              # 1 cm elements
        for _ in range(n):
            elements.append(rs.ShaftElement(L=l / n / 100.0, idl=0.0, odl=d / 100.0, material=steel,
                                            shear_effects=True, rotary_inertia=True, gyroscopic=True))
    nodes = len(elements)
    bearings = [rs.BearingElement(n=0, kxx=k_w, cxx=0.0), rs.BearingElement(n=nodes, kxx=k_w, cxx=0.0)]
    return rs.Rotor(elements, bearing_elements=bearings)

def modes(k_w, count, runs):
    times, cpus, f = [], [], None
    for _ in range(runs):
        r = rotor(k_w)                  # a new rotor: nothing cached between timed calls
        t0, c0 = time.perf_counter(), time.process_time()
        m = r.run_modal(speed=0, num_modes=4 * count + 8, sparse=False)
        times.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        wn = sorted(w for w in m.wn if w > 2 * math.pi * 5.0)
        # Bending modes come twice (x and y planes); ROSS's 6-dof elements also give single
        # axial and torsional modes, which are left out.
        f, i = [], 0
        while i + 1 < len(wn) and len(f) < count:
            if abs(wn[i + 1] - wn[i]) <= 1e-6 * wn[i]:
                f.append(wn[i] / (2 * math.pi))
                i += 2
            else:
                i += 1
    times.sort(); cpus.sort()
    return f, times[len(times) // 2], cpus[len(cpus) // 2]

if __name__ == "__main__":
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    if len(sys.argv) > 2 and sys.argv[2] == "once":
        # One free-free solve and nothing else: for timing the whole process (interpreter
        # start, imports, model building, run_modal) against rotormodal's whole process.
        modes(1.0, 9, 1)
        sys.exit(0)
    out = {}
    # ROSS bearings have no rotational stiffness: free-free (k = 1 N/m, a numerical stand-in for
    # 0) and translational springs of 1e8 N/m only.
    for name, k in (("free-free", 1.0), ("k_w=1e8", 1e8)):
        f, t, c = modes(k, 9, runs)
        out[name] = {"frequencies_hz": f, "median_s": t, "median_cpu_s": c}
    print(json.dumps(out))
