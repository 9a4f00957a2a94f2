//! What an identification is asked to do, and the checks made before it starts.

use super::objective::{Objective, Pairing, PointShapes};
use super::parameters::Parameter;
use crate::model::ModelError;
use crate::setting::Setting;

/// Identification options.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifyOptions {
    /// What is minimised.
    pub objective: Objective,
    /// How measured frequencies are paired with model modes.
    pub pairing: Pairing,
    /// Number of starts: the file's values, then seeded random points in the log bounds.
    pub starts: usize,
    /// Seed of the random starts.
    pub seed: u64,
    /// Levenberg–Marquardt iterations per start.
    pub max_iterations: usize,
    /// The measured shapes at the points, one per measured frequency (needed by
    /// [`Pairing::Mac`] and [`Objective::FrequencyShape`]).
    pub shapes: Option<PointShapes>,
    /// With [`Objective::FrequencyShape`]: the weight of a shape residual (a component of the
    /// unit shape) against a relative frequency error, i.e. σ_frequency / σ_shape. 1: a shape
    /// off by 0.01 of its norm at a point weighs as a frequency off by 1 %.
    pub shape_weight: f64,
    /// With [`Objective::FrequencyShape`]: take `shape_weight` as the first guess only and
    /// refit with the weight the residuals' own scatter gives (`weight.rs`), until it settles.
    pub estimate_shape_weight: bool,
    /// The recordings' measured standard uncertainties (relative frequency, unit-shape
    /// component), where known: the standard errors then follow from them (`fit.rs`).
    pub measured: Option<super::weight::MeasuredUncertainty>,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        IdentifyOptions {
            objective: Objective::Frequency,
            pairing: Pairing::Order,
            starts: 8,
            seed: 2026,
            max_iterations: 200,
            shapes: None,
            shape_weight: 1.0,
            estimate_shape_weight: false,
            measured: None,
        }
    }
}

/// The options and inputs checked before any model is solved.
/// The most starts an identification takes: each is a whole Levenberg–Marquardt fit (a few
/// hundred model evaluations), so 1 000 starts is already minutes, and a count beyond it is a
/// typo rather than a search.
pub const MAX_STARTS: usize = 1000;

pub(super) fn check_inputs(
    params: &[Parameter],
    measured: &[f64],
    o: &IdentifyOptions,
) -> Result<(), ModelError> {
    let n = o.shapes.as_ref().map_or(0, |s| s.shapes.len());
    for (needs, setting, what) in [
        (
            o.pairing == Pairing::Mac,
            Setting::Pairing,
            "pairing by MAC",
        ),
        (
            o.objective == Objective::FrequencyShape,
            Setting::Objective,
            "the frequency+shape objective",
        ),
    ] {
        if needs && n != measured.len() {
            return Err(ModelError::setting(
                setting,
                "",
                format!("a measured shape at the points for each of the {} measured frequencies ({what}: a campaign with shapes at its points, or --measured with shapes)", measured.len()),
                format!("{n} shapes"),
            ));
        }
    }
    if let Some(s) = &o.shapes {
        let points = s.points.len();
        if let Some(bad) = s.shapes.iter().position(|c| c.len() != points) {
            return Err(ModelError::setting(
                Setting::Measured,
                "",
                format!("{points} components (one per point) in every measured shape"),
                format!("{} in shape {}", s.shapes[bad].len(), bad + 1),
            ));
        }
    }
    if o.objective == Objective::FrequencyShape
        && !(o.shape_weight > 0.0 && o.shape_weight.is_finite())
    {
        return Err(ModelError::setting(
            Setting::ShapeWeight,
            "",
            "a positive shape weight",
            o.shape_weight,
        ));
    }
    if !(1..=MAX_STARTS).contains(&o.starts) {
        return Err(ModelError::setting(
            Setting::Starts,
            "",
            format!("1 to {MAX_STARTS} starts"),
            o.starts,
        ));
    }
    if params.is_empty() {
        return Err(ModelError::setting(
            Setting::Free,
            "",
            "at least one parameter path",
            "none",
        ));
    }
    if measured.is_empty() {
        return Err(ModelError::setting(
            Setting::Measured,
            "",
            "at least one measured frequency",
            "none",
        ));
    }
    Ok(())
}
