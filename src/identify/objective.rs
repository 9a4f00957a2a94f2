use crate::model::{ExactSolver, ModelError, PaperMatrix, RotorSpec, SearchLimit};
use std::f64::consts::PI;

/// What is minimised (`objective = "frequency" | "frequency+shape" | "condition"` in a
/// campaign file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Objective {
    /// Relative frequency errors (model − measured)/measured, least squares.
    #[default]
    Frequency,
    /// The paper's eq. (24): h(ω_i) at the measured frequencies, no root finding.
    Condition,
    /// The relative frequency errors and, for each paired mode, the difference of the measured
    /// and model shapes at the points as unit vectors, times
    /// [`IdentifyOptions::shape_weight`](super::IdentifyOptions::shape_weight) (the ratio of the
    /// frequencies' relative uncertainty to the shapes'). Needs the measured shapes
    /// ([`PointShapes`]).
    #[serde(rename = "frequency+shape")]
    FrequencyShape,
}

/// How measured frequencies are paired with model modes (`pairing = "order" | "auto"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Pairing {
    /// Measured i with model mode i.
    #[default]
    Order,
    /// Each measured value with a distinct model mode, in ascending order, minimising the
    /// squared relative errors (a model mode may stay unmatched: a mode at a node of every
    /// measuring point).
    Auto,
    /// Each measured mode with the model mode of highest MAC at the measuring points (at
    /// least [`DEFAULT_MAC_THRESHOLD`](crate::correlate::DEFAULT_MAC_THRESHOLD), frequency
    /// deciding between MACs within 0.02), re-decided at every evaluation so that pairs follow
    /// modes that swap order as the parameters move; a measured mode with no partner adds no
    /// residual. Needs the measured shapes ([`PointShapes`]: a campaign).
    Mac,
}

/// Measured mode shapes at points on the shaft, for [`Pairing::Mac`].
#[derive(Debug, Clone, PartialEq)]
pub struct PointShapes {
    /// The points (on the shaft or a sleeve).
    pub points: Vec<crate::model::RotorPoint>,
    /// One complex shape per measured frequency, a component per point.
    pub shapes: Vec<Vec<num_complex::Complex64>>,
}

/// Each measured mode's model mode (if any), and the model's W at the points, a row per mode.
pub(crate) type ShapePairs = (Vec<Option<usize>>, Vec<Vec<f64>>);

/// The model mode (if any) paired by MAC with each measured mode, for the rotor and its
/// frequencies `model_hz`; and the model's W at the points (arbitrary scale), a row per mode.
pub(crate) fn pair_by_shape(
    rotor: &crate::model::Rotor,
    model_hz: &[f64],
    measured_hz: &[f64],
    shapes: &PointShapes,
) -> Result<ShapePairs, ModelError> {
    let solver = ExactSolver::new(rotor);
    let model = solver.deflections_of_modes(model_hz, &shapes.points)?;
    let mac = crate::correlate::mac_matrix(&shapes.shapes, &model);
    let pairs = crate::correlate::pair_by_mac(
        &mac,
        measured_hz,
        model_hz,
        crate::correlate::DEFAULT_MAC_THRESHOLD,
    )
    .into_iter()
    .map(|p| p.model)
    .collect();
    Ok((pairs, model))
}

/// Extra model modes computed for automatic pairing.
pub(crate) const EXTRA_MODES: usize = 3;

/// Model frequencies at a parameter vector (in the file's units).
pub(crate) fn model_frequencies(
    base: &RotorSpec,
    paths: &[String],
    values: &[f64],
    count: usize,
) -> Result<Vec<f64>, ModelError> {
    let mut spec = base.clone();
    for (p, v) in paths.iter().zip(values) {
        spec.set_number(p, *v)?;
    }
    let rotor = spec.build()?;
    Ok(ExactSolver::new(&rotor)
        .natural_frequencies(SearchLimit::Count {
            count,
            fmax_hz: None,
        })?
        .frequencies_hz)
}

/// h(ω_i) at the measured frequencies.
pub(crate) fn condition_residuals(
    base: &RotorSpec,
    paths: &[String],
    values: &[f64],
    measured: &[f64],
) -> Result<Vec<f64>, ModelError> {
    let mut spec = base.clone();
    for (p, v) in paths.iter().zip(values) {
        spec.set_number(p, *v)?;
    }
    let rotor = spec.build()?;
    let q = PaperMatrix::new(&rotor);
    measured
        .iter()
        .map(|f| Ok(q.indicators(2.0 * PI * f)?.h))
        .collect()
}

/// Indices of the model modes paired with each measured value.
pub(crate) fn pair(measured: &[f64], model: &[f64], pairing: Pairing) -> Option<Vec<usize>> {
    let (m, n) = (measured.len(), model.len());
    if n < m {
        return None;
    }
    match pairing {
        // Pairs by shape need the rotor: `Problem::pairs`; by frequency alone, order.
        Pairing::Order | Pairing::Mac => Some((0..m).collect()),
        Pairing::Auto => {
            // Order-preserving assignment by dynamic programming: cost[i][j] = best with measured
            // 0..=i assigned and measured i on model j.
            let e = |i: usize, j: usize| ((model[j] - measured[i]) / measured[i]).powi(2);
            let mut cost = vec![vec![f64::INFINITY; n]; m];
            let mut from = vec![vec![0usize; n]; m];
            for (j, c) in cost[0].iter_mut().enumerate() {
                *c = e(0, j);
            }
            for i in 1..m {
                let mut best = (f64::INFINITY, 0);
                for j in i..n {
                    if cost[i - 1][j - 1] < best.0 {
                        best = (cost[i - 1][j - 1], j - 1);
                    }
                    cost[i][j] = best.0 + e(i, j);
                    from[i][j] = best.1;
                }
            }
            let mut j = (0..n).min_by(|&a, &b| cost[m - 1][a].total_cmp(&cost[m - 1][b]))?;
            let mut out = vec![0; m];
            for i in (0..m).rev() {
                out[i] = j;
                j = from[i][j];
            }
            Some(out)
        }
    }
}
