//! The campaign's measured shapes against its verified model's: the MAC matrix at the named
//! points, the AutoMAC of the measured set, and pairs by shape ([`crate::correlate`]).

use super::shapes::MeasuredShapes;
use super::VerifiedModel;
use crate::correlate::DEFAULT_MAC_THRESHOLD;
use crate::correlate::{auto_mac, close_pairs, mac_matrix, pair_by_mac, MacPair};
use crate::model::{ExactSolver, ModelError};
use num_complex::Complex64;

/// AutoMAC above which two measured modes are said to look alike at the points.
pub const AUTO_MAC_WARNING: f64 = 0.8;

/// Model modes correlated beyond the measured ones (a measured mode may be a higher model mode).
const EXTRA_MODEL_MODES: usize = 3;

/// Measured against model shapes at the points.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Correlation {
    /// The points, along the shaft.
    pub points: Vec<String>,
    /// The measured modes (rows), Hz.
    pub measured_hz: Vec<f64>,
    /// The model modes (columns), ascending, Hz.
    pub model_hz: Vec<f64>,
    /// The model's W at the points, one row per model mode (each mode's scale arbitrary: the
    /// MAC does not see it).
    pub model_at_points: Vec<Vec<f64>>,
    /// MAC, measured rows × model columns.
    pub matrix: Vec<Vec<f64>>,
    /// AutoMAC of the measured shapes.
    pub auto_mac: Vec<Vec<f64>>,
    /// Each measured mode's partner by MAC.
    pub pairs: Vec<MacPair>,
    /// The least MAC of a pair.
    pub threshold: f64,
}

impl Correlation {
    /// Correlates `shapes` with the first modes of `model` (as many as measured and three
    /// more, those the model's band holds).
    ///
    /// # Errors
    /// [`ModelError`] when a model shape cannot be computed at the points.
    pub fn new(shapes: &MeasuredShapes, model: &VerifiedModel) -> Result<Correlation, ModelError> {
        let solver = ExactSolver::new(&model.rotor);
        let model_hz: Vec<f64> = model
            .frequencies_hz
            .iter()
            .copied()
            .take(shapes.modes.len() + EXTRA_MODEL_MODES)
            .collect();
        let model_at_points = model_hz
            .iter()
            .map(|f| Ok(solver.mode_shape_at_points(*f, 2, &shapes.locations)?.1))
            .collect::<Result<Vec<_>, ModelError>>()?;
        let measured: Vec<Vec<Complex64>> = shapes.modes.iter().map(|m| m.complex()).collect();
        let measured_hz: Vec<f64> = shapes.modes.iter().map(|m| m.frequency_hz).collect();
        let matrix = mac_matrix(&measured, &model_at_points);
        let pairs = pair_by_mac(&matrix, &measured_hz, &model_hz, DEFAULT_MAC_THRESHOLD);
        Ok(Correlation {
            points: shapes.points.clone(),
            auto_mac: auto_mac(&measured),
            measured_hz,
            model_hz,
            model_at_points,
            matrix,
            pairs,
            threshold: DEFAULT_MAC_THRESHOLD,
        })
    }

    /// What the reader should know: modes the points cannot tell apart, measured modes with
    /// no model partner, and pairs by frequency (`paired_by`: measured i → 0-based model
    /// mode, `None` where it is unpaired) that shapes contradict.
    pub fn warnings(&self, paired_by: Option<&[Option<usize>]>) -> Vec<String> {
        let mut w = Vec::new();
        let points = self.points.join(", ");
        for (i, j, v) in close_pairs(&self.auto_mac, AUTO_MAC_WARNING) {
            w.push(format!(
                "measured modes {} and {} ({:.2} and {:.2} Hz) look alike at points {points} (AutoMAC {v:.2}): more or other points would tell them apart",
                i + 1, j + 1, self.measured_hz[i], self.measured_hz[j]
            ));
        }
        for p in &self.pairs {
            if p.model.is_none() {
                w.push(format!(
                    "measured mode {} ({:.2} Hz) has no model mode with MAC ≥ {:.1} (best {:.2})",
                    p.measured + 1,
                    self.measured_hz[p.measured],
                    self.threshold,
                    p.mac
                ));
            }
        }
        // A model mode inside the measured band that no measured shape is: missed by the test
        // (a node at every point, not excited) or not in the structure.
        let top = self.measured_hz.iter().copied().fold(0.0, f64::max);
        for (k, f) in self.model_hz.iter().enumerate() {
            if *f < top && self.pairs.iter().all(|p| p.model != Some(k)) {
                w.push(format!(
                    "model mode {} ({f:.2} Hz) is inside the measured band but no measured mode has its shape at {points}",
                    k + 1
                ));
            }
        }
        for (i, k) in paired_by.unwrap_or(&[]).iter().enumerate() {
            let (Some(k), Some(by_shape)) = (*k, self.pairs.get(i).and_then(|p| p.model)) else {
                continue;
            };
            if by_shape != k {
                w.push(format!(
                    "measured mode {} ({:.2} Hz) is paired with model mode {} (MAC {:.2}) but its shape is model mode {}'s (MAC {:.2})",
                    i + 1,
                    self.measured_hz[i],
                    k + 1,
                    self.mac_of(i, k),
                    by_shape + 1,
                    self.mac_of(i, by_shape)
                ));
            }
        }
        w
    }

    /// MAC of measured mode `i` against model mode `k` (0-based; NaN outside the matrix).
    pub fn mac_of(&self, i: usize, k: usize) -> f64 {
        self.matrix
            .get(i)
            .and_then(|r| r.get(k))
            .copied()
            .unwrap_or(f64::NAN)
    }
}
