#!/usr/bin/env python3
"""rotormodal's modal estimator against sdypy-EMA (LSCF + LSFD) on the simulated hammer tests
of tests/hammer_cases.rs (seed 1), the same FRFs for both: missed and spurious modes,
frequency, damping and MAC errors, run times.

Usage: scripts/bench-ema-compare.py DIR   (DIR written by
`HAMMER_CASES_OUT=DIR cargo test --release --test hammer_cases export -- --ignored`;
scripts/bench-compare.sh does both). Prints a Markdown table.

sdypy-EMA has no automatic pole selection (its `select_poles` is a mouse on a plot): the same
rule as rotormodal's is applied to its stabilization (poles stable within 1 % in frequency and
5 % in damping from one order to the next, ζ < 0.2, clustered with a 0.3 % gap, kept where
found in 30 % of the orders, the cluster median), then its `select_closest_poles` and LSFD
(`get_constants`). Orders to 60 for both. The FRFs carry the response window's added decay;
both damping estimates have it removed (ζ = (σ − σ_w)/ω).
"""
import json
import pathlib
import sys
import time
import warnings

import numpy as np
import pyuff
import sdypy.EMA as EMA


def frfs(uff):
    sets = pyuff.UFF(str(uff)).read_sets()
    d58 = [s for s in sets if s["type"] == 58]
    return np.asarray(d58[0]["x"]), np.asarray([s["data"] for s in d58])


def select(all_poles):
    """The automatic rule on sdypy's poles per order."""
    stable, orders, previous = [], 0, None
    for poles in all_poles:
        poles = np.asarray(poles)
        poles = poles[poles.imag > 0] if poles.size else poles
        if poles.size == 0:
            previous = None
            continue
        orders += 1
        f = np.abs(poles) / (2 * np.pi)
        z = -poles.real / np.abs(poles)
        if previous is not None:
            pf, pz = previous
            for fi, zi in zip(f, z):
                k = np.argmin(np.abs(pf - fi))
                if abs(pf[k] - fi) <= 0.01 * fi and 0 < zi < 0.2 and abs(pz[k] - zi) <= 0.05 * zi:
                    stable.append((fi, zi))
        previous = (f, z)
    stable.sort()
    clusters = []
    for fi, zi in stable:
        if clusters and fi - clusters[-1][-1][0] <= 0.003 * fi:
            clusters[-1].append((fi, zi))
        else:
            clusters.append([(fi, zi)])
    return [np.median([c[0] for c in cl]) for cl in clusters if len(cl) >= 0.3 * orders]


def mac(a, b):
    a, b = np.asarray(a, complex), np.asarray(b, complex)
    return abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def score(found, truth):
    """(found f, ζ, shape) against the truth: missed, spurious, worst df %, dz %, MAC."""
    used, df, dz, macs = set(), 0.0, 0.0, []
    for t in truth:
        near = [k for k, m in enumerate(found) if abs(m[0] - t["frequency_hz"]) <= 0.01 * t["frequency_hz"]]
        if not near:
            continue
        k = min(near, key=lambda k: abs(found[k][0] - t["frequency_hz"]))
        used.add(k)
        df = max(df, 100 * abs(found[k][0] - t["frequency_hz"]) / t["frequency_hz"])
        dz = max(dz, 100 * abs(found[k][1] - t["damping_ratio"]) / t["damping_ratio"])
        macs.append(mac(found[k][2], t["shape"]))
    missed = len(truth) - len(used)
    return missed, len(found) - len(used), df, dz, min(macs) if macs else float("nan")


def sdypy_modes(f, h, band, added):
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = EMA.Model(frf=h, freq=f, lower=band[0], upper=band[1], pol_order_high=60, frf_form="accelerance")
        m.get_poles(show_progress=False)
        approx = select(m.all_poles)
        if not approx:
            return [], time.perf_counter() - t0
        m.select_closest_poles(approx, f_window=10)
        _, a = m.get_constants(whose_poles="own", FRF_ind="all")
    seconds = time.perf_counter() - t0
    out = []
    for r, (fn, xi) in enumerate(zip(m.nat_freq, m.nat_xi)):
        w = 2 * np.pi * fn
        shape = a[:, r]
        out.append((fn, (xi * w - added) / w, shape / shape[np.argmax(np.abs(shape))]))
    return out, seconds


def main(folder):
    rows = []
    for case in sorted(pathlib.Path(folder).glob("*.json")):
        c = json.loads(case.read_text())
        f, h = frfs(case.with_suffix(".uff"))
        ours = [(m["frequency_hz"], m["damping_ratio"], [complex(*x) for x in m["shape"]]) for m in c["rotormodal"]["modes"]]
        theirs, t_theirs = sdypy_modes(f, h, c["band_hz"], c["added_decay_rate"])
        rows.append((c["name"], score(ours, c["modes"]), c["rotormodal"]["seconds"], score(theirs, c["modes"]), t_theirs))
    print("| case | rotormodal: missed / spurious, worst Δf, Δζ, MAC, time | sdypy-EMA: missed / spurious, worst Δf, Δζ, MAC, time |")
    print("|---|---|---|")
    for name, a, ta, b, tb in rows:
        fmt = lambda s, t: f"{s[0]} / {s[1]}, {s[2]:.3f} %, {s[3]:.1f} %, {s[4]:.4f}, {1e3 * t:.0f} ms"
        print(f"| {name} | {fmt(a, ta)} | {fmt(b, tb)} |")


if __name__ == "__main__":
    main(sys.argv[1])
