//! Shifts across campaigns at several angular positions of the rotor (paper section 6: the
//! rotor turned between tests). A change that moves with the angle (a crack that opens and
//! closes with the load's direction) shows as shifts that differ by more than their
//! uncertainties; a uniform one (a loosened joint) as shifts that agree. The test is the χ²
//! of the shifts about their weighted mean, n − 1 degrees of freedom.

use super::Comparison;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// One baseline mode's shifts against the angle.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AngleTrend {
    /// The baseline mode, 1-based.
    pub mode: usize,
    /// (angle in degrees, shift %, half-width of its interval %), ascending angle.
    pub points: Vec<(f64, f64, f64)>,
    /// The weighted mean shift, %.
    pub mean_shift_pct: f64,
    /// χ² of the shifts about it.
    pub chi2: f64,
    /// The probability of a χ² that large were the shifts equal.
    pub p_value: f64,
    /// The shifts differ with the angle (p below 1 − confidence).
    pub direction_dependent: bool,
    /// What it says.
    pub sentence: String,
}

/// A trend per baseline mode paired in at least two campaigns that state an angle.
pub fn angle_trends(comparisons: &[Comparison], confidence: f64) -> Vec<AngleTrend> {
    let with_angle: Vec<(&Comparison, f64)> = comparisons
        .iter()
        .filter_map(|c| c.condition.angle_deg.map(|a| (c, a)))
        .collect();
    if with_angle.len() < 2 {
        return Vec::new();
    }
    let modes: Vec<usize> = {
        let mut m: Vec<usize> = with_angle
            .iter()
            .flat_map(|(c, _)| c.shifts.iter().map(|s| s.mode))
            .collect();
        m.sort_unstable();
        m.dedup();
        m
    };
    // The interval half-widths are t·σ; χ² wants σ: at the normal quantile of `confidence`.
    let z = statrs::distribution::Normal::standard().inverse_cdf(0.5 + 0.5 * confidence);
    modes
        .into_iter()
        .filter_map(|mode| {
            let mut points: Vec<(f64, f64, f64)> = with_angle
                .iter()
                .filter_map(|(c, a)| {
                    c.shifts
                        .iter()
                        .find(|s| s.mode == mode)
                        .map(|s| (*a, s.shift_pct, s.uncertainty_pct))
                })
                .collect();
            if points.len() < 2 {
                return None;
            }
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let w: Vec<f64> = points
                .iter()
                .map(|p| (z / p.2.max(1e-12)).powi(2))
                .collect();
            let mean = points.iter().zip(&w).map(|(p, w)| p.1 * w).sum::<f64>() / w.iter().sum::<f64>();
            let chi2: f64 = points.iter().zip(&w).map(|(p, w)| w * (p.1 - mean).powi(2)).sum();
            let dof = (points.len() - 1) as f64;
            let p_value = ChiSquared::new(dof).map_or(f64::NAN, |d| 1.0 - d.cdf(chi2));
            let direction_dependent = p_value < 1.0 - confidence;
            let spread = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
                - points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
            let sentence = if direction_dependent {
                format!("mode {mode}: the shift varies with the angle ({spread:.2} % from {:.0}° to {:.0}°, χ² = {chi2:.1}, p = {p_value:.3}): a direction-dependent change, as a crack that opens and closes", points[0].0, points[points.len() - 1].0)
            } else {
                format!("mode {mode}: the shift is the same at every angle within its uncertainty (mean {mean:+.2} %, χ² = {chi2:.1}, p = {p_value:.2}): a uniform change, as a loosened joint, if it is significant")
            };
            Some(AngleTrend {
                mode,
                points,
                mean_shift_pct: mean,
                chi2,
                p_value,
                direction_dependent,
                sentence,
            })
        })
        .collect()
}
