"""Monte Carlo of the exciter rotor's first five natural frequencies over the uncertainty of
the parameters identified from the paper's Table 2.

Identifies the armature's E and density and the contact stiffnesses (as the campaign
`recordings/exciter/test.toml` does), draws parameter sets from a log-normal distribution
with the identified standard errors (independent, clipped to the identification's bounds),
solves every model on all cores and prints each frequency's spread; with matplotlib, plots the
histograms to `monte_carlo.png`. `monte_carlo_dask.py` runs the same models on a Dask cluster.

    python python/examples/monte_carlo.py [N]     # N draws, default 2000
"""

import pathlib
import sys
from typing import List, Tuple

import numpy as np

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
FREE = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
]
BOUNDS = {FREE[0]: (10e9, 130e9), FREE[1]: (3000.0, 9000.0)}
TABLE2 = [103.1, 173.4, 232.8, 389.1, 610.9]


def models(n: int = 2000, seed: int = 1) -> Tuple[rotormodal.Identification, List[rotormodal.Rotor]]:
    """The Table 2 fit and `n` rotors drawn around it (the same for the same seed)."""
    rotor = rotormodal.load_rotor(ROOT / "models" / "exciter.toml")
    fit = rotormodal.identify(rotor, TABLE2, FREE, bounds=BOUNDS)
    values = np.array([fit.parameters[p] for p in FREE])
    se = np.nan_to_num(fit.standard_errors, nan=np.inf)
    # Standard errors of more than the value itself (E_a: the frequencies hardly fix it)
    # are capped at a factor of e in log space, so that the draws stay physical.
    sigma = np.minimum(se / values, 1.0)
    rng = np.random.default_rng(seed)
    draws = values * np.exp(sigma * rng.standard_normal((n, len(FREE))))
    for k, p in enumerate(FREE):
        lo, hi = BOUNDS.get(p, (0.0, np.inf))
        draws[:, k] = np.clip(draws[:, k], lo, hi)
    return fit, [rotor.with_values(dict(zip(FREE, d))) for d in draws]


def summary(fit: rotormodal.Identification, f: np.ndarray) -> None:
    print(f"{len(f)} models, parameters at the Table 2 fit (RMS {fit.rms_error_pct:.2f} %):")
    for i in range(5):
        lo, hi = np.percentile(f[:, i], [2.5, 97.5])
        print(
            f"  mode {i + 1}: measured {TABLE2[i]:7.1f} Hz, model {f[:, i].mean():7.1f} ± "
            f"{f[:, i].std():5.1f} Hz (95 % {lo:.1f} to {hi:.1f})"
        )


def main(n: int = 2000, seed: int = 1, plot: bool = True) -> np.ndarray:
    fit, rotors = models(n, seed)
    f = rotormodal.modes_many(rotors, count=5)
    summary(fit, f)
    if plot:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            return f
        fig, axes = plt.subplots(1, 5, figsize=(15, 3))
        for i, ax in enumerate(axes):
            ax.hist(f[:, i], bins=40)
            ax.axvline(TABLE2[i], color="k", linestyle="--")
            ax.set_xlabel(f"mode {i + 1} (Hz)")
        fig.tight_layout()
        fig.savefig("monte_carlo.png", dpi=100)
        print("wrote monte_carlo.png")
    return f


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2000)
