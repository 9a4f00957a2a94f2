//! The model's two user-facing computations, as plain results: the natural frequencies with the
//! paper's indicators at each root, and a scan of h(ω) and q(ω) over a band.

use super::error::ModelError;
use super::exact::{ExactSolver, SearchLimit};
use super::paper::PaperMatrix;
use super::rotor::Rotor;
use crate::setting::Setting;
use serde::Serialize;
use std::f64::consts::PI;

/// The indicator reported beside each root and drawn by `scan` (eq. 20 or eq. 21).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Indicator {
    /// h(ω) = 1/cond Q, eq. (21).
    Condition,
    /// q(ω) = det Q, eq. (20).
    Determinant,
}

/// One natural frequency with the paper's indicators evaluated at it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeResult {
    /// 1-based flexible mode number.
    pub mode: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// h(ω) at the root (zero in exact arithmetic).
    pub h: f64,
    /// |q(ω)| at the root.
    pub q_abs: f64,
    /// h at the root relative to h 0.5 % away: how deep the paper's dip is.
    pub h_dip: f64,
}

/// Natural frequencies of a rotor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesReport {
    /// The rotor's name.
    pub rotor: String,
    /// The paper's indicator reported at each root, if asked for (`modes` is empty without).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub indicator: Option<Indicator>,
    /// Zero-frequency modes (0 to 2 per free body).
    pub rigid_body_modes: usize,
    /// Flexible natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Per mode, the indicator's value at the root (with `indicator`).
    pub modes: Vec<ModeResult>,
    /// Modes asked for by `--count` that were not found below `searched_to_hz`.
    pub missing: usize,
    /// Top of the band searched, Hz.
    pub searched_to_hz: f64,
}

/// Natural frequencies (exact solver), with the paper's indicators at every root where
/// `indicator` asks for them.
///
/// The indicators cost a dense SVD of Q (order 4 per zone, 8 per coupled zone) three times per
/// root: cubic in the zones, where the roots themselves cost a linear banded factorisation.
/// On a 200-section rotor they are minutes against a tenth of a second, so they are computed
/// only on request, in parallel over the roots.
///
/// # Errors
/// [`ModelError`] from the root search or from the indicators' eigenvalue iterations.
pub fn natural_frequencies(
    rotor: &Rotor,
    limit: SearchLimit,
    indicator: Option<Indicator>,
) -> Result<ModesReport, ModelError> {
    use rayon::prelude::*;
    let solver = ExactSolver::new(rotor);
    let nf = solver.natural_frequencies(limit)?;
    let paper = PaperMatrix::new(rotor);
    let wanted: &[f64] = if indicator.is_some() {
        &nf.frequencies_hz
    } else {
        &[]
    };
    let modes = wanted
        .par_iter()
        .enumerate()
        .map(|(i, &f)| {
            let at = paper.indicators(2.0 * PI * f)?;
            let near = paper
                .indicators(2.0 * PI * f * 1.005)?
                .h
                .max(paper.indicators(2.0 * PI * f * 0.995)?.h);
            Ok(ModeResult {
                mode: i + 1,
                frequency_hz: f,
                h: at.h,
                q_abs: at.q_abs,
                h_dip: if near > 0.0 { at.h / near } else { 0.0 },
            })
        })
        .collect::<Result<_, ModelError>>()?;
    Ok(ModesReport {
        rotor: rotor.name.clone(),
        indicator,
        rigid_body_modes: nf.rigid_body_modes,
        frequencies_hz: nf.frequencies_hz,
        modes,
        missing: nf.missing,
        searched_to_hz: nf.searched_to_hz,
    })
}

/// One point of an indicator scan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScanPoint {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// h(ω) = 1/cond Q (paper Fig. 6).
    pub h: f64,
    /// |q(ω)| = |det Q| (paper Fig. 7).
    pub q_abs: f64,
}

/// h(ω) and |q(ω)| on `points` equally spaced frequencies from `fmin_hz` to `fmax_hz`.
///
/// # Errors
/// [`ModelError::Invalid`] for a band that is not 0 ≤ fmin < fmax, [`ModelError::BadSetting`]
/// for fewer than 2 points; [`ModelError::Numerical`] when Q cannot be decomposed.
pub fn scan(
    rotor: &Rotor,
    fmin_hz: f64,
    fmax_hz: f64,
    points: usize,
) -> Result<Vec<ScanPoint>, ModelError> {
    check_band("band", fmin_hz, fmax_hz)?;
    if points < 2 {
        return Err(ModelError::setting(
            Setting::Points,
            "",
            "at least 2",
            points,
        ));
    }
    scan_at(rotor, &uniform(fmin_hz, fmax_hz, points))
}

fn check_band(field: &str, fmin_hz: f64, fmax_hz: f64) -> Result<(), ModelError> {
    if fmin_hz >= 0.0 && fmax_hz > fmin_hz && fmax_hz.is_finite() {
        Ok(())
    } else {
        Err(ModelError::invalid(
            field,
            "0 <= fmin < fmax (Hz)",
            format!("{fmin_hz} to {fmax_hz}"),
        ))
    }
}

/// `points` ≥ 2 equally spaced frequencies from `fmin_hz` to `fmax_hz`, both included.
fn uniform(fmin_hz: f64, fmax_hz: f64, points: usize) -> Vec<f64> {
    (0..points)
        .map(|i| fmin_hz + (fmax_hz - fmin_hz) * i as f64 / (points - 1) as f64)
        .collect()
}

/// h(ω) and |q(ω)| at the given frequencies (Hz), evaluated in parallel, in the given order.
///
/// # Errors
/// [`ModelError::Numerical`] when Q cannot be decomposed at a frequency.
pub fn scan_at(rotor: &Rotor, frequencies_hz: &[f64]) -> Result<Vec<ScanPoint>, ModelError> {
    use rayon::prelude::*;
    let paper = PaperMatrix::new(rotor);
    frequencies_hz
        .par_iter()
        .map(|&f| {
            // ω = 0 makes the zone matrices nilpotent; start just above it.
            let w = (2.0 * PI * f).max(1e-9);
            let x = paper.indicators(w)?;
            Ok(ScanPoint {
                frequency_hz: f,
                h: x.h,
                q_abs: x.q_abs,
            })
        })
        .collect()
}

/// A scan for a plot: `points` equally spaced frequencies in the band, and around each of
/// `roots_hz` a geometric ladder of offsets (10⁻⁶ to 3 % of the root, 12 per side), so that
/// the dips of h and q at the roots are drawn to their depth instead of to wherever the
/// uniform grid happens to fall. Sorted by frequency.
///
/// # Errors
/// As [`scan`].
pub fn scan_for_plot(
    rotor: &Rotor,
    fmin_hz: f64,
    fmax_hz: f64,
    roots_hz: &[f64],
    points: usize,
) -> Result<Vec<ScanPoint>, ModelError> {
    check_band("band", fmin_hz, fmax_hz)?;
    let mut grid = uniform(fmin_hz, fmax_hz, points.max(2));
    const STEPS: i32 = 12;
    for &r in roots_hz.iter().filter(|r| **r > fmin_hz && **r < fmax_hz) {
        grid.push(r);
        for k in 0..STEPS {
            // From 3e-2 down to 1e-6 of the root, evenly in log.
            let d = 3e-2 * (1e-6f64 / 3e-2).powf(k as f64 / (STEPS - 1) as f64);
            grid.extend([r * (1.0 - d), r * (1.0 + d)]);
        }
    }
    grid.retain(|f| *f >= fmin_hz && *f <= fmax_hz);
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    scan_at(rotor, &grid)
}
