//! The finite-element cross-check of a Campbell diagram: the FE model's whirl frequencies at
//! every speed beside the exact solver's.

use super::{FeOptions, FeWhirlSolver};
use crate::model::campbell::{Campbell, RAD_S_PER_RPM};
use crate::model::{ModelError, Rotor, Whirl};

/// FE whirl frequencies beside a Campbell diagram's exact ones.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellCheck {
    /// Longest element, m.
    pub element_length_m: f64,
    /// Degrees of freedom of the FE model.
    pub ndof: usize,
    /// Per speed, the largest relative deviation of an FE whirl frequency from the exact
    /// one, %.
    pub per_speed_percent: Vec<f64>,
    /// Number of frequencies compared.
    pub compared: usize,
    /// Speeds and whirl directions where the two found a different number of roots below the
    /// band's top (a root at the band edge: FE frequencies lie slightly above the exact).
    pub count_mismatch: Vec<String>,
}

/// The FE model's whirl frequencies (damped where the diagram is) at every speed of `c`,
/// compared with the exact ones.
///
/// # Errors
/// [`ModelError`] when the FE model cannot be built or solved.
pub fn check_campbell(
    rotor: &Rotor,
    c: &Campbell,
    options: FeOptions,
) -> Result<CampbellCheck, ModelError> {
    let h = options.element_length_for(rotor);
    let fe = FeWhirlSolver::new(rotor, options)?;
    let mut per = Vec::new();
    let mut compared = 0;
    let mut count_mismatch = Vec::new();
    for (k, &w) in c.speeds_rad_s.iter().enumerate() {
        let mut worst: f64 = 0.0;
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let exact = c.at(k, whirl);
            let mut f = fe.frequencies(w, whirl, c.fmax_hz)?.frequencies_hz;
            if c.damped {
                f = f
                    .iter()
                    .map(|&u| Ok(fe.damped_root(w, whirl, u)?.frequency_hz))
                    .collect::<Result<Vec<f64>, ModelError>>()?;
                f.sort_by(f64::total_cmp);
            }
            // FE frequencies lie slightly above the exact ones: a root just under fmax may sit
            // above it in FE. Compare what both found.
            if f.len() != exact.len() {
                count_mismatch.push(format!(
                    "{:.1} rpm {}: exact {} roots, FE {} below {} Hz",
                    w / RAD_S_PER_RPM,
                    whirl.name(),
                    exact.len(),
                    f.len(),
                    c.fmax_hz
                ));
            }
            for (a, b) in exact.iter().zip(&f) {
                worst = worst.max((b - a).abs() / a * 100.0);
                compared += 1;
            }
        }
        per.push(worst);
    }
    Ok(CampbellCheck {
        element_length_m: h,
        ndof: fe.ndof(),
        per_speed_percent: per,
        compared,
        count_mismatch,
    })
}
