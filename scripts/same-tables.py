#!/usr/bin/env python3
"""Compare two `rotormodal run --format json` reports: the largest relative difference of
Table 5 (identified values), their standard errors (both kinds), the shape weight, Table 6
(the pairs' model frequencies and errors) and the MAC matrix, and whether the warnings, the
verdict and the pairing agree. Exit 1 when a relative
difference exceeds TOL (default 1e-6) or the warnings, pairs or counts differ.
Usage: scripts/same-tables.py BASE.json NEW.json [TOL]"""
import json
import sys


def numbers(x, path=""):
    if isinstance(x, bool) or x is None:
        return
    if isinstance(x, (int, float)):
        yield path, float(x)
    elif isinstance(x, dict):
        for k, v in x.items():
            yield from numbers(v, f"{path}/{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from numbers(v, f"{path}[{i}]")


def main():
    a, b = (json.load(open(p)) for p in sys.argv[1:3])
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
    ia, ib = a["identification"], b["identification"]
    groups = {
        "Table 5 values": (ia["parameters"], ib["parameters"]),
        "standard errors": (ia["standard_errors"], ib["standard_errors"]),
        "frequency-only standard errors": (ia["frequencies_only"], ib["frequencies_only"]),
        "shape weight, scatter": (
            [ia["shape_weight"], ia["residual_scatter"], ia["objective"]],
            [ib["shape_weight"], ib["residual_scatter"], ib["objective"]],
        ),
        "Table 6 (the pairs' model frequencies, errors, MAC)": (ia["pairs"], ib["pairs"]),
        "MAC": (a.get("mac"), b.get("mac")),
    }
    bad = False
    for name, (x, y) in groups.items():
        nx, ny = list(numbers(x)), list(numbers(y))
        if [p for p, _ in nx] != [p for p, _ in ny]:
            print(f"{name}: different layout")
            bad = True
            continue
        worst, where = 0.0, ""
        for (p, u), (_, v) in zip(nx, ny):
            r = abs(u - v) / max(abs(u), abs(v), 1e-300) if u != v else 0.0
            if r > worst:
                worst, where = r, p
        print(f"{name}: largest relative difference {worst:.2e} {where}")
        bad |= worst > tol
    modes = lambda i: [p.get("model_mode") for p in i["pairs"]]  # noqa: E731
    checks = {
        "warnings": (ia["warnings"], ib["warnings"]),
        "report warnings": (a.get("warnings"), b.get("warnings")),
        "verdict": (a.get("verdict"), b.get("verdict")),
        "pairing": (modes(ia), modes(ib)),
        "at_bound": (ia["at_bound"], ib["at_bound"]),
        "converged": (ia["converged"], ib["converged"]),
    }
    for key, (x, y) in checks.items():
        same = x == y
        print(f"{key}: {'same' if same else 'DIFFERENT'}")
        bad |= not same
    sys.exit(1 if bad else 0)


main()
