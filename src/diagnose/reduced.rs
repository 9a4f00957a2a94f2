//! The fit a localisation is read from, and whether that fit's calls are the data's or its
//! start's.
//!
//! **The model the tests pick.** Where the nested tests (`nested.rs`) need the zones but not
//! the uniform factor beside them, the localisation is read from the zones-only fit (the
//! moduli held at the baseline's, practically unregularised: λ = 10⁻³) rather than from the
//! L-curve's fit with both free. A uniform factor the data do not need still takes up part
//! of a zone's change along the valley where the two are confounded: at 30 dB, contact zone
//! 1 of 5 at 60 %, offset 1000, the fit with both free read zone 1 at 0.85 beside moduli
//! 99.35 ± 0.24 %, the moduli held at 0.58 (the truth 0.60), the likelihood ratio between
//! them 2.07 for 1 degree of freedom. Its standard errors are the unregularised
//! information's at that fit, the uniform factor out of the family (it is held, and its test
//! spent the other half of the level).
//!
//! **Other minima.** The misfit of zone factors is not convex: a zone near a node of the
//! measured modes can nearly detach while a neighbour stiffens, and the two profiles fit the
//! frequencies and shapes about equally well. Seen at 30 dB, offset 31 337, zone 1 at 60 %:
//! the fit with both free read zone 1 at 0.07 ± 0.05 and zone 2 "gained 84 ± 21 %" at
//! χ² = 13.8 for 14 degrees of freedom; a standard error at one minimum describes that basin
//! only. The zones-only model is fitted from three starts (the both-free fit's zones, no
//! change, the L-curve's corner); every other minimum whose χ² lies within the joint
//! confidence region of the best (Δχ² ≤ the χ² quantile at 1 − the family-wise level for the
//! zones' effective number of parameters: the region a likelihood-ratio test cannot reject)
//! is a fit the data allow as well; where its calls differ from the best's, no zone is
//! called and the verdict names both.

use super::l_curve::{Fit, LPoint};
use super::locate::LocateInput;
use nalgebra::DMatrix;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The fit a localisation reads: its λ, ln θ, Jacobian, Fisher information JᵀJ, the
/// penalised covariance (A⁻¹ F A⁻¹, A = F + λ²P) and its effective number of parameters
/// (tr A⁻¹F).
pub(super) struct Chosen {
    pub lambda: f64,
    pub u: Vec<f64>,
    pub j: DMatrix<f64>,
    pub f: DMatrix<f64>,
    pub cov: DMatrix<f64>,
    pub effective: f64,
}

/// The L-curve's corner fit (`path`, `pick`), or with `held` the best zones-only fit.
pub(super) fn chosen(
    inp: &LocateInput,
    mut path: Vec<LPoint>,
    pick: usize,
    zone_fits: &[Fit],
    held: bool,
) -> Chosen {
    let smallest = path.last().map_or(1e-3, |p| p.0);
    let (lambda, u, j) = match zone_fits.first() {
        Some((u, _, j)) if held => (smallest, u.clone(), j.clone()),
        _ => {
            let (lambda, _, _, u, j) = path.swap_remove(pick);
            (lambda, u, j)
        }
    };
    let (cov, effective, f) = covariance(inp, &j, lambda, held);
    Chosen {
        lambda,
        u,
        j,
        f,
        cov,
        effective,
    }
}

/// (covariance, effective parameters, information) of a fit with Jacobian `j` at `lambda`;
/// `held`: the uniform factor's column is zero and its row the identity's (it does not move).
fn covariance(
    inp: &LocateInput,
    j: &DMatrix<f64>,
    lambda: f64,
    held: bool,
) -> (DMatrix<f64>, f64, DMatrix<f64>) {
    let n = inp.parameters();
    let f = j.transpose() * j;
    let mut pen = inp.penalty() * (lambda * lambda);
    if held {
        let g = inp.global_index();
        pen[(g, g)] = 1.0;
    }
    let ai = (&f + pen)
        .try_inverse()
        .unwrap_or_else(|| DMatrix::from_element(n, n, f64::INFINITY));
    let cov = &ai * &f * &ai;
    let effective = (&ai * &f).trace();
    (cov, effective, f)
}

/// Another minimum of the zones-only model the data allow as well as the best, with other
/// calls.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct OtherMinimum {
    /// Its χ².
    pub chi2: f64,
    /// The best minimum's.
    pub best_chi2: f64,
    /// The joint confidence region's Δχ² bound it lies within.
    pub region: f64,
    /// Each zone's k_w factor there (k_w zones, then k_θ zones with `separate`).
    pub ratios: Vec<f64>,
    /// The zones (0-based) called changed there.
    pub called: Vec<usize>,
    /// The zones called changed at the best.
    pub best_called: Vec<usize>,
}

fn chi2(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// The zones (0-based) whose k_w or k_θ factor Holm's rule rejects at `fit`.
fn calls(inp: &LocateInput, u: &[f64], j: &DMatrix<f64>, se: (&[f64], &[f64])) -> Vec<usize> {
    let (cov, _, f) = covariance(inp, j, 1e-3, true);
    let (_, mut p) = super::locate::standard_errors(inp, u, &cov, &f, se);
    p[inp.global_index()] = None;
    let rejected = super::family::holm(&p, inp.family_level);
    (0..inp.zones)
        .filter(|&i| rejected[i] || (inp.separate && rejected[inp.zones + i]))
        .collect()
}

/// The zones-only fits (best first) within the best's joint confidence region whose calls
/// differ from the best's (the module's doc), where the localisation reads that fit
/// (`held`); `se` the identifiability standard errors and the no-change floor the
/// localisation's standard errors take; `zone_dof` the zones' effective number of
/// parameters.
pub(super) fn other_minima(
    inp: &LocateInput,
    held: bool,
    zone_fits: &[Fit],
    se: (&[f64], &[f64]),
    zone_dof: f64,
) -> Vec<OtherMinimum> {
    let Some((bu, br, bj)) = zone_fits.first().filter(|_| held) else {
        return Vec::new();
    };
    let best = chi2(br);
    let region = ChiSquared::new(zone_dof.max(1.0))
        .map_or(f64::INFINITY, |d| d.inverse_cdf(1.0 - inp.family_level));
    let best_called = calls(inp, bu, bj, se);
    if best_called.is_empty() {
        return Vec::new();
    }
    zone_fits[1..]
        .iter()
        .filter(|(_, r, _)| chi2(r) - best <= region)
        .filter_map(|(u, r, j)| {
            let called = calls(inp, u, j, se);
            (called != best_called).then(|| OtherMinimum {
                chi2: chi2(r),
                best_chi2: best,
                region,
                ratios: u[..inp.global_index()].iter().map(|x| x.exp()).collect(),
                called,
                best_called: best_called.clone(),
            })
        })
        .collect()
}
