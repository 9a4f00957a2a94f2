"""ROSS models of rotormodal's shipped rotors, shared by the comparison scripts (not part of CI).

The exciter: ROSS has no distributed shaft-sleeve contact and no rotational link stiffness, so
the armature is a coaxial shaft (CoAxialRotor) tied to the shaft at every node by link bearings
of k_w times the node's share of the contact length; rotormodal's side uses k_theta = 0 to match.
"""
import ross as rs

SECTIONS = [(282, 194), (190, 180), (87.5, 194), (290, 220.4), (1361, 220.4), (532, 220.4),
            (112.5, 194), (190, 180), (95, 194)]            # mm, paper Table 1
SLEEVE = dict(start=849.5, length=1361.0, d_in=220.4, d_out=625.0)
STEEL = rs.Material(name="steel", rho=7800.0, E=210e9, Poisson=0.3)

def exciter(e_a, rho_a, k_w, element_mm, supports=()):
    """`supports`: (position mm, k N/m) isotropic bearings; none: free-free (1 N/m stand-ins)."""
    arm = rs.Material(name="armature", rho=rho_a, E=e_a, Poisson=0.3)
    shaft, xs = [], [0.0]
    for l, d in SECTIONS:
        n = max(1, round(l / element_mm))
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
    if supports:
        bearings = [rs.BearingElement(n=min(range(len(xs)), key=lambda i: abs(xs[i] - x)), kxx=k, cxx=0.0)
                    for x, k in supports]
    else:
        # Free-free: 1 N/m stand-ins at the ends (ROSS needs bearings).
        bearings = [rs.BearingElement(n=0, kxx=1.0, cxx=0.0), rs.BearingElement(n=len(shaft), kxx=1.0, cxx=0.0)]
    for j, i in enumerate(range(i0, i1 + 1)):
        share = (xs[min(i + 1, i1)] - xs[max(i - 1, i0)]) / 2 / 1000
        bearings.append(rs.BearingElement(n=i, n_link=first + j, kxx=k_w * share, cxx=0.0))
    return rs.CoAxialRotor([shaft, sleeve], [], bearings)

