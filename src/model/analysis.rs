//! The model's two user-facing computations, as plain results: the natural frequencies with the
//! paper's indicators at each root, and a scan of h(ω) and q(ω) over a band.

use super::error::ModelError;
use super::exact::{ExactSolver, SearchLimit};
use super::paper::PaperMatrix;
use super::rotor::Rotor;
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
    pub rotor: String,
    pub indicator: Indicator,
    pub rigid_body_modes: usize,
    pub frequencies_hz: Vec<f64>,
    pub modes: Vec<ModeResult>,
    /// Modes asked for by `--count` that were not found below `searched_to_hz`.
    pub missing: usize,
    pub searched_to_hz: f64,
}

/// Natural frequencies (exact solver) with the paper's indicators at every root.
pub fn natural_frequencies(
    rotor: &Rotor,
    limit: SearchLimit,
    indicator: Indicator,
) -> Result<ModesReport, ModelError> {
    let solver = ExactSolver::new(rotor);
    let nf = solver.natural_frequencies(limit)?;
    let paper = PaperMatrix::new(rotor);
    let modes = nf
        .frequencies_hz
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let at = paper.indicators(2.0 * PI * f);
            let near = paper
                .indicators(2.0 * PI * f * 1.005)
                .h
                .max(paper.indicators(2.0 * PI * f * 0.995).h);
            ModeResult {
                mode: i + 1,
                frequency_hz: f,
                h: at.h,
                q_abs: at.q_abs,
                h_dip: if near > 0.0 { at.h / near } else { 0.0 },
            }
        })
        .collect();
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
    pub frequency_hz: f64,
    pub h: f64,
    pub q_abs: f64,
}

/// h(ω) and |q(ω)| on `points` equally spaced frequencies from `fmin_hz` to `fmax_hz`.
pub fn scan(
    rotor: &Rotor,
    fmin_hz: f64,
    fmax_hz: f64,
    points: usize,
) -> Result<Vec<ScanPoint>, ModelError> {
    if !(fmin_hz >= 0.0 && fmax_hz > fmin_hz && fmax_hz.is_finite()) {
        return Err(ModelError::invalid(
            "--fmin/--fmax",
            "0 <= fmin < fmax (Hz)",
            format!("{fmin_hz} to {fmax_hz}"),
        ));
    }
    if points < 2 {
        return Err(ModelError::invalid("--points", "at least 2", points));
    }
    let paper = PaperMatrix::new(rotor);
    Ok((0..points)
        .map(|i| {
            let f = fmin_hz + (fmax_hz - fmin_hz) * i as f64 / (points - 1) as f64;
            // ω = 0 makes the zone matrices nilpotent; start just above it.
            let w = (2.0 * PI * f).max(1e-9);
            let x = paper.indicators(w);
            ScanPoint {
                frequency_hz: f,
                h: x.h,
                q_abs: x.q_abs,
            }
        })
        .collect())
}
