//! Whether the zones and the uniform factor on the moduli are each needed: likelihood-ratio
//! tests of the nested models.
//!
//! A uniform change of the moduli and a change of the zones can both move every frequency;
//! where a zone is poorly seen by the points its factor and the uniform one are confounded
//! along a curved valley of the misfit, and a Wald test (estimate over its linearised
//! standard error at the fit) can call the uniform factor changed at 2.7 standard errors
//! while holding it at 1 costs the fit almost nothing. Seen at 30 dB, contact zone 1 of 5 at
//! 60 %: both free, moduli 99.35 ± 0.24 % and zone 1 at 0.85 (χ² 6.4); the moduli held,
//! zone 1 at 0.58 (χ² 8.5); the verdict read "every modulus changed uniformly …, no contact
//! zone changed". The likelihood ratio compares the nested models' minima instead: with
//! whitened residuals (each over its standard uncertainty) and the smaller model true,
//! χ²_small − χ²_big is χ²-distributed with as many degrees of freedom as the big model
//! has parameters more (Wilks' theorem; the misfit's curvature, not its linearisation, is
//! what it measures). Three fits at the smallest λ of the L-curve (10⁻³, practically
//! unregularised):
//!
//! - **both** free (the L-curve's own fit at that λ);
//! - **zones only**, the moduli held at the baseline's (from that fit's zones, and from no
//!   change; the better of the two): Δχ² against χ²₁ tests the uniform factor;
//! - **uniform only**, the zones held: Δχ² against χ² with the zones' effective number of
//!   parameters (the influence matrix's trace less the uniform factor's 1, `adequacy.rs`)
//!   tests whether the zones explain anything a uniform change does not.
//!
//! The localisation calls the uniform factor changed only where the likelihood ratio
//! rejects "moduli unchanged" as well as its Wald test, says "no contact zone changed" only
//! where the zones add nothing significant to a uniform change, and says it cannot tell
//! which where each alone explains the data as well as both.

use super::l_curve::{solve_free, Fit, LPoint};
use super::locate::{GlobalChange, LocateInput};
use crate::model::ModelError;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The likelihood-ratio tests of one localisation (the module's doc).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NestedTests {
    /// χ² of the data with the zones and the uniform factor free.
    pub chi2_both: f64,
    /// χ² with the moduli held at the baseline's, the zones free.
    pub chi2_zones_only: f64,
    /// χ² with the zones held, the uniform factor free.
    pub chi2_uniform_only: f64,
    /// The zones' effective number of parameters: the degrees of freedom of the zones' test.
    pub zone_dof: f64,
    /// P(χ²₁ ≥ χ²_zones only − χ²_both): small where the uniform factor is needed.
    pub uniform_p: f64,
    /// P(χ²_zone_dof ≥ χ²_uniform only − χ²_both): small where the zones are needed.
    pub zones_p: f64,
    /// χ² of the baseline's model unchanged.
    pub chi2_none: f64,
    /// P(χ²₁ ≥ χ²_none − χ²_uniform only): small where a uniform change alone explains the
    /// data better than no change.
    pub none_p: f64,
    /// The uniform-only fit's E / E of the baseline.
    pub uniform_only_ratio: f64,
    /// Its standard error (the fit's information, one parameter).
    pub uniform_only_ratio_se: f64,
}

impl NestedTests {
    /// The zones together explain the data better than a uniform change alone, at half the
    /// family-wise `level` (the other half is the uniform factor's where they do not).
    pub fn zones_needed(&self, level: f64) -> bool {
        self.zones_p < level / 2.0
    }

    /// The zones are needed and the uniform factor beside them is not (its likelihood ratio
    /// does not reject "moduli unchanged" at half the family-wise `level`): the model the
    /// tests pick is the zones' alone, and the localisation is read from its fit with the
    /// moduli held (`reduced.rs`).
    pub fn moduli_held(&self, level: f64) -> bool {
        self.zones_needed(level) && self.uniform_p >= level / 2.0
    }

    /// The uniform change as the model the tests pick reads it. Where the zones are needed,
    /// the fit with both (`both`: ratio, se), called where Holm's rule over the zones and it
    /// rejects (`rejected`). Where they are not, the zones are dropped: the uniform-only
    /// fit's, called where it explains the data better than no change at half the `level`.
    /// Never called where the fit does not explain the data (`explained`).
    pub(super) fn global(
        &self,
        both: (f64, f64),
        rejected: bool,
        explained: bool,
        level: f64,
    ) -> GlobalChange {
        let (modulus_ratio, modulus_ratio_se, changed) = if self.zones_needed(level) {
            (both.0, both.1, rejected)
        } else {
            (
                self.uniform_only_ratio,
                self.uniform_only_ratio_se,
                self.none_p < level / 2.0,
            )
        };
        GlobalChange {
            modulus_ratio,
            modulus_ratio_se,
            changed: explained && changed,
        }
    }
}

/// The upper tail of χ²_ν at `x` (1 where `x` ≤ 0 or ν < 1: nothing to test with).
fn tail(x: f64, dof: f64) -> f64 {
    if !(x > 0.0) || !(dof >= 1.0) {
        return 1.0;
    }
    ChiSquared::new(dof).map_or(1.0, |d| d.sf(x))
}

fn chi2(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// The tests for `inp`, given the L-curve's fits (`path`, from the largest λ: its last,
/// at the smallest, is the fit with both free) and the baseline model's frequencies and
/// shapes (`bf`, `bw`); beside them the zones-only fits from each start (from the fit with
/// both free, from no change, from the L-curve's corner; the moduli held), the best first.
///
/// # Errors
/// [`ModelError`] when a nested model cannot be solved.
pub(super) fn nested_tests(
    inp: &LocateInput,
    (bf, bw): (&[f64], &[Vec<f64>]),
    path: &[LPoint],
) -> Result<(NestedTests, Vec<Fit>), ModelError> {
    let (lambda, _, _, u, j) = path
        .last()
        .ok_or_else(|| ModelError::Numerical("the L-curve has no fit".into()))?;
    let lambda = *lambda;
    let n = inp.parameters();
    let g = inp.global_index();
    let both = chi2(&super::locate::residuals(inp, bf, bw, u)?);
    let zones_free: Vec<bool> = (0..n).map(|k| k != g).collect();
    let held = |u: &[f64]| {
        let mut v = u.to_vec();
        v[g] = 0.0;
        v
    };
    let zero = vec![0.0; n];
    let corner = held(&path[super::l_curve::corner(path)].3);
    let mut fits = Vec::new();
    for start in [held(u), zero.clone(), corner] {
        fits.push(solve_free(inp, bf, bw, &start, lambda, &zones_free)?);
    }
    fits.sort_by(|a, b| chi2(&a.1).total_cmp(&chi2(&b.1)));
    let zones_only = chi2(&fits[0].1);
    let uniform_free: Vec<bool> = (0..n).map(|k| k == g).collect();
    let (ug, r, jg) = solve_free(inp, bf, bw, &zero, lambda, &uniform_free)?;
    let uniform_only = chi2(&r);
    let none = chi2(&super::locate::residuals(inp, bf, bw, &zero)?);
    let ratio = ug[g].exp();
    let info = jg.column(g).norm_squared();
    // The bigger model's minimum is at most either nested one's and any of its regularised
    // fits' data misfit (a local minimum of the Gauss–Newton path may not be).
    let on_path = path
        .iter()
        .map(|p| (2.0 * p.1).exp())
        .fold(f64::INFINITY, f64::min);
    let both = both.min(zones_only).min(uniform_only).min(on_path);
    let f = j.transpose() * j;
    let zone_dof = (&f + inp.penalty() * (lambda * lambda))
        .try_inverse()
        .map_or(f64::NAN, |a| (a * &f).trace() - 1.0);
    Ok((
        NestedTests {
            chi2_both: both,
            chi2_zones_only: zones_only,
            chi2_uniform_only: uniform_only,
            zone_dof,
            uniform_p: tail(zones_only - both, 1.0),
            zones_p: tail(uniform_only - both, zone_dof),
            chi2_none: none,
            none_p: tail(none - uniform_only, 1.0),
            uniform_only_ratio: ratio,
            uniform_only_ratio_se: ratio / info.sqrt().max(1e-300),
        },
        fits,
    ))
}

#[cfg(test)]
mod tests {
    use super::tail;

    #[test]
    fn the_tail_of_chi2_with_one_degree_of_freedom_at_3_84_is_5_percent() {
        assert!((tail(3.841459, 1.0) - 0.05).abs() < 1e-6);
        // ν = 2: e^{−x/2}.
        assert!((tail(5.0, 2.0) - (-2.5f64).exp()).abs() < 1e-12);
        assert_eq!(tail(-1.0, 3.0), 1.0);
        assert_eq!(tail(4.0, 0.5), 1.0);
    }
}
