//! The FE frequencies with an estimate of their discretisation error, for the cross-check of
//! the exact solver (paper Table 4).

use super::{fe_natural_frequencies, FeOptions, FeResult};
use crate::model::{ModelError, Rotor, SearchLimit};

/// FE frequencies with each one's expected discretisation error.
#[derive(Debug, Clone, PartialEq)]
pub struct FeEstimate {
    /// The FE solution at the asked element length.
    pub fe: FeResult,
    /// Per mode, the expected |FE − exact| in Hz: the error falls as h², so it is 4/3 of the
    /// change on elements half as long (Richardson).
    pub expected_error_hz: Vec<f64>,
}

impl FeEstimate {
    /// Solves the FE model at `options` and on elements half as long.
    ///
    /// # Errors
    /// As [`fe_natural_frequencies`].
    pub fn new(
        rotor: &Rotor,
        options: FeOptions,
        limit: SearchLimit,
    ) -> Result<FeEstimate, ModelError> {
        let fe = fe_natural_frequencies(rotor, options, limit)?;
        let finer = fe_natural_frequencies(
            rotor,
            FeOptions {
                element_length_m: Some(0.5 * options.element_length_for(rotor)),
            },
            limit,
        )?;
        let expected_error_hz = fe
            .frequencies_hz
            .iter()
            .zip(&finer.frequencies_hz)
            .map(|(c, f)| 4.0 / 3.0 * (c - f).abs())
            .collect();
        Ok(FeEstimate {
            fe,
            expected_error_hz,
        })
    }

    /// The modes (0-based, with exact and FE Hz and the expected error) where the FE and
    /// `exact` frequencies differ by more than three times the expected discretisation error
    /// (and more than the rounding level of either): one of the two is wrong for this rotor.
    pub fn disagreements(&self, exact: &[f64]) -> Vec<(usize, f64, f64, f64)> {
        exact
            .iter()
            .zip(&self.fe.frequencies_hz)
            .zip(&self.expected_error_hz)
            .enumerate()
            .filter(|(_, ((e, o), x))| (*o - *e).abs() > 3.0 * *x + 1e-8 * e.abs())
            .map(|(i, ((e, o), x))| (i, *e, *o, *x))
            .collect()
    }
}
