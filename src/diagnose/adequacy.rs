//! Whether a fitted model explains its data: the whitened residuals' χ² against their
//! degrees of freedom.
//!
//! Each residual is a difference over its standard uncertainty, so where the model holds and
//! the uncertainties are right, ‖r‖² is χ²-distributed with ν = rows − p_eff degrees of
//! freedom, p_eff the effective number of fitted parameters. For a Tikhonov fit
//! (regularisation λ²‖P u‖²) p_eff is the trace of the influence matrix,
//! tr((JᵀJ + λ²P)⁻¹ JᵀJ) (Hastie & Tibshirani, *Generalized Additive Models*, 1990, §3.5),
//! which falls from the number of parameters towards 0 as λ grows. A χ² beyond its upper
//! [`ADEQUACY_LEVEL`] tail says the model (zone-wise looseness, one global modulus) does not
//! explain the data: the change is of another kind, or the data's uncertainties are larger
//! than assumed. Either way no zone's value can be trusted.

use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The tail probability below which a fit is declared not to explain its data.
pub const ADEQUACY_LEVEL: f64 = 0.01;

/// The χ² test of a fit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Adequacy {
    /// Sum of the squared whitened data residuals.
    pub chi2: f64,
    /// Degrees of freedom: data rows less the effective number of parameters.
    pub dof: f64,
    /// P(χ²_ν ≥ chi2): small where the model does not explain the data.
    pub p_value: f64,
    /// `p_value` at least [`ADEQUACY_LEVEL`] (true where there are no degrees of freedom to
    /// test with: see `testable`).
    pub explained: bool,
    /// At least one degree of freedom to test with.
    pub testable: bool,
}

impl Adequacy {
    /// The test of `chi2` with `rows` data rows and `effective_parameters`.
    pub fn new(chi2: f64, rows: usize, effective_parameters: f64) -> Adequacy {
        let dof = rows as f64 - effective_parameters;
        let testable = dof >= 1.0 && chi2.is_finite();
        let p_value = if testable {
            ChiSquared::new(dof).map_or(f64::NAN, |d| d.sf(chi2))
        } else {
            f64::NAN
        };
        Adequacy {
            chi2,
            dof,
            p_value,
            explained: !testable || p_value >= ADEQUACY_LEVEL,
            testable,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chi2_equal_to_its_degrees_of_freedom_is_explained_and_four_times_it_is_not() {
        let a = Adequacy::new(20.0, 25, 5.0);
        assert!(a.explained && (a.p_value - 0.4579).abs() < 1e-3, "{a:?}");
        // For even ν the tail is closed: P(χ²_ν ≥ x) = e^{−x/2} Σ_{k<ν/2} (x/2)^k/k!, which for
        // x = 80, ν = 20 is 3.92593e-9.
        let b = Adequacy::new(80.0, 25, 5.0);
        let closed: f64 = (-40f64).exp()
            * (0..10)
                .map(|k| 40f64.powi(k) / (1..=k).map(f64::from).product::<f64>())
                .sum::<f64>();
        assert!(
            !b.explained && (b.p_value / closed - 1.0).abs() < 1e-6,
            "{b:?} vs {closed:e}"
        );
    }

    #[test]
    fn without_degrees_of_freedom_nothing_is_tested() {
        let a = Adequacy::new(3.0, 4, 3.5);
        assert!(!a.testable && a.explained && a.p_value.is_nan());
    }
}
