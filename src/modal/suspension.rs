//! Suspension (rigid-body) modes of a free-free test: the rotor bouncing, swaying and
//! pitching on its soft supports. They are not the rotor's flexible modes (the model has no
//! suspension) and do not go into Table 2; engineers check them against the first flexible
//! mode, which the suspension leaves unchanged to within a per cent or so when the suspension
//! modes lie at a tenth of it or below ([`RATIO_WARNING`]).
//!
//! The rule, for want of positions (the estimator knows no rotor): the modes below the first
//! gap of at least [`SUSPENSION_GAP`] in frequency between neighbouring modes, where at most
//! [`MAX_SUSPENSION_MODES`] (a rigid body's six) lie below it. A free-free beam's first two
//! flexible modes are 2.8 apart, a rotor's with disks a little more: a gap of 8 is not theirs, nor a cantilever's 6.27.
//! Peaks the peak picker finds below the first flexible mode over that gap (in any of its
//! sources) are suspension modes too (a bounce of a few lines' bandwidth is often too
//! short of lines for the estimator's sweeps), unless the quiet stretch before the first hit
//! holds a line there already (the background's, not the rotor's: the rotor is at rest on
//! its suspension before the hit); the modes of a fit of that band alone likewise. A mode the
//! hit raises far over the line before it
//! ([`MIN_RAISE_OVER_BEFORE`](super::excitation_screen::MIN_RAISE_OVER_BEFORE)) is the
//! rotor's all the same: still bouncing from an earlier knock when the record began.

use super::estimate::EstimatedMode;
use crate::signal::analysis::MeasuredModes;
use crate::signal::background::Background;

/// Suspension modes lie at least this factor below the first flexible mode. Not less than 8:
/// a clamped-free beam's first two modes are (4.694/1.875)² = 6.27 apart, so a smaller gap
/// takes a cantilever's (or a shaft clamped in a fixture's) first bending mode for a bounce;
/// 8 still takes the suspension modes engineers accept (a tenth of the first flexible mode,
/// [`RATIO_WARNING`], and a little above, which is warned about).
pub const SUSPENSION_GAP: f64 = 8.0;

/// Modes below the first gap of this factor are examined for a background: one that the
/// quiet stretch before the hit already shows is the floor's, not the rotor's (a gap of 4
/// is not a free-free beam's first two flexible modes', 2.8 apart). Of the others, only those
/// [`SUSPENSION_GAP`] below the first flexible mode are suspension modes.
pub const BACKGROUND_GAP: f64 = 4.0;

/// At most this many suspension modes (a rigid body's degrees of freedom).
pub const MAX_SUSPENSION_MODES: usize = 6;

/// A suspension mode above this fraction of the first flexible mode gets a warning: the
/// suspension then stiffens the flexible modes measurably.
pub const RATIO_WARNING: f64 = 0.1;

/// Where a suspension mode was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SuspensionSource {
    /// The modal estimator's mode.
    Lscf,
    /// The peak picker's (the estimator's sweeps did not give it).
    PeakPicker,
}

/// A mode of the rotor on its suspension.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SuspensionMode {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio, where estimated.
    pub damping_ratio: Option<f64>,
    /// Its frequency over the first flexible mode's.
    pub ratio_to_first_flexible: f64,
    /// The first flexible mode, Hz.
    pub first_flexible_hz: f64,
    /// Where it was found.
    pub source: SuspensionSource,
}

/// The first flexible mode of the ascending `modes`, Hz: the first above the suspension
/// modes ([`suspension_count`]).
pub fn first_flexible_hz(modes: &[EstimatedMode]) -> Option<f64> {
    let freqs: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
    freqs.get(suspension_count(&freqs)).copied()
}

/// How many of the ascending `modes` are suspension modes (see the module's rule).
pub fn suspension_count(frequencies_hz: &[f64]) -> usize {
    (1..frequencies_hz.len().min(MAX_SUSPENSION_MODES + 1))
        .find(|&k| frequencies_hz[k] >= BACKGROUND_GAP * frequencies_hz[k - 1])
        .unwrap_or(0)
}

/// The suspension modes among `modes` (removed from it) and among the peak picker's `picked`
/// below the first flexible mode; empty where there is no flexible mode.
/// `low` are the modes of a fit of the band below the first flexible mode over
/// [`SUSPENSION_GAP`] alone (screened as the others), where the test's sweeps, over many more
/// lines, pass a bounce by. `is_background` tells the modes that are the background's (there
/// before the hit, and not raised by it), `is_background_at` the peak picker's frequencies
/// likewise; the background's modes of `modes` below the gap are returned second.
pub(crate) fn split(
    modes: &mut Vec<EstimatedMode>,
    low: &[EstimatedMode],
    picked: &MeasuredModes,
    set_aside_hz: &[f64],
    line_spacing_hz: f64,
    is_background: &dyn Fn(&EstimatedMode) -> bool,
    is_background_at: &dyn Fn(f64) -> bool,
) -> (Vec<SuspensionMode>, Vec<EstimatedMode>) {
    let Some(gap_top) = first_flexible_hz(modes) else {
        return (Vec::new(), Vec::new());
    };
    let n = modes
        .iter()
        .take_while(|m| m.frequency_hz < gap_top)
        .count();
    // A mode below the gap that was there before the hit, at a level the hit did not raise
    // far, is the background's, not the rotor's: it is returned apart. Of the rest, those less than SUSPENSION_GAP below the
    // first flexible mode are flexible (a cantilever's first): they go back.
    let (before, below): (Vec<EstimatedMode>, Vec<EstimatedMode>) =
        modes.drain(..n).partition(|m| is_background(m));
    // From the top down: a candidate less than SUSPENSION_GAP below the first flexible mode
    // is flexible and becomes the first; the first that is not leaves all below it apart.
    let mut below = below;
    let mut first = gap_top;
    let mut k = below.len();
    while k > 0 && below[k - 1].frequency_hz * SUSPENSION_GAP > first {
        k -= 1;
        first = below[k].frequency_hz;
    }
    let flexible = below.split_off(k);
    modes.splice(0..0, flexible);
    let mode = |frequency_hz: f64, damping_ratio: Option<f64>, source| SuspensionMode {
        frequency_hz,
        damping_ratio,
        ratio_to_first_flexible: frequency_hz / first,
        first_flexible_hz: first,
        source,
    };
    let mut out: Vec<SuspensionMode> = below
        .iter()
        .map(|m| {
            mode(
                m.frequency_hz,
                Some(m.damping_ratio),
                SuspensionSource::Lscf,
            )
        })
        .collect();
    let near = |a: f64, b: f64| (a - b).abs() <= (2.0 * line_spacing_hz).max(0.01 * a);
    for m in low {
        let f = m.frequency_hz;
        if f * SUSPENSION_GAP <= first
            && out.len() < MAX_SUSPENSION_MODES
            && !out.iter().any(|s| near(s.frequency_hz, f))
            && !set_aside_hz.iter().any(|g| near(*g, f))
            && !is_background(m)
        {
            out.push(mode(f, Some(m.damping_ratio), SuspensionSource::Lscf));
        }
    }
    for p in &picked.modes {
        let f = p.frequency_hz;
        let seen = !p.found_in.is_empty();
        if seen
            && f * SUSPENSION_GAP <= first
            && f > 2.0 * line_spacing_hz
            && out.len() < MAX_SUSPENSION_MODES
            && !out.iter().any(|s| near(s.frequency_hz, f))
            && !set_aside_hz.iter().any(|g| near(*g, f))
            && !is_background_at(f)
        {
            out.push(mode(f, p.damping_ratio, SuspensionSource::PeakPicker));
        }
    }
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    (out, before)
}

/// Whether the quiet stretches before the hits hold a line at `f_hz`
/// ([`LINE_OVER_FLOOR`](super::stationary_lines::LINE_OVER_FLOOR) over the floor beside it):
/// a peak there is the background's (a floor's vibration, a machine), not the rotor bouncing
/// after the hit.
pub(crate) fn there_before_the_hit(backgrounds: &[&Background], f_hz: f64) -> bool {
    super::stationary_lines::evidence(backgrounds, f_hz)
        .is_some_and(|e| e.before >= super::stationary_lines::LINE_OVER_FLOOR * e.floor)
}

/// False-alarm rate of a suspension mode in noise alone, over the lines below the first
/// flexible mode over [`SUSPENSION_GAP`] of all the recordings
/// ([`noise_peak_threshold_db`](crate::signal::peaks::noise_peak_threshold_db)).
pub const FALSE_ALARM: f64 = 0.01;

/// Whether some recording with spectra shows a peak within `tol_hz` of `f_hz` that stands out
/// of its noise: [`FALSE_ALARM`] over the lines up to `top_hz` of all of them, from the number
/// of hits each averages. A peak picked 15 dB over the floor of one hit's spectrum is as
/// likely noise as not (each line exponential: 19–20 dB is the 1 % rate over 100 lines);
/// five hits averaged bring the noise's peaks to within 8–9 dB of the floor, and a bounce
/// stands 15–19 dB over it (`tests/suspension_modes_are_reported_apart.rs`). `Err` with the
/// highest height found, dB (−∞: no peak there).
pub(crate) fn stands_out_of_the_noise(
    files: &[crate::signal::analysis::FileResult],
    f_hz: f64,
    tol_hz: f64,
    top_hz: f64,
) -> Result<(), f64> {
    let spectra: Vec<_> = files
        .iter()
        .filter_map(|file| match &file.data {
            crate::signal::analysis::ChainData::Spectra(s) => Some((file, s)),
            _ => None,
        })
        .collect();
    let lines: usize = spectra
        .iter()
        .map(|(_, s)| {
            s.frequencies_hz
                .iter()
                .filter(|f| **f > 0.0 && **f <= top_hz)
                .count()
        })
        .sum();
    let mut highest = f64::NEG_INFINITY;
    for (file, s) in &spectra {
        let threshold =
            crate::signal::peaks::noise_peak_threshold_db(s.averages, lines, FALSE_ALARM);
        let best = file
            .channels
            .iter()
            .flat_map(|c| c.peaks.iter())
            .filter(|p| (p.frequency_hz - f_hz).abs() <= tol_hz)
            .map(|p| p.height_db)
            .fold(f64::NEG_INFINITY, f64::max);
        if best >= threshold {
            return Ok(());
        }
        highest = highest.max(best);
    }
    Err(highest)
}

/// A warning for each suspension mode above [`RATIO_WARNING`] of the first flexible mode.
pub fn warnings(modes: &[SuspensionMode]) -> Vec<String> {
    modes
        .iter()
        .filter(|s| s.ratio_to_first_flexible > RATIO_WARNING)
        .map(|s| {
            format!(
                "the suspension mode at {:.2} Hz is {:.2} of the first flexible mode ({:.1} Hz), above {RATIO_WARNING}: the suspension is stiff enough to shift the flexible modes; soften it (flexible modes should be at least 10 times the suspension's)",
                s.frequency_hz, s.ratio_to_first_flexible, s.first_flexible_hz
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_modes_below_the_first_gap_of_four_are_the_suspensions() {
        assert_eq!(suspension_count(&[1.5, 2.1, 103.0, 173.0]), 2);
        assert_eq!(suspension_count(&[103.0, 173.0, 232.0]), 0);
        // A free-free beam's first two flexible modes (2.76 apart) are not a gap.
        assert_eq!(suspension_count(&[22.4, 61.7, 120.9]), 0);
        // Seven modes below a gap are more than a rigid body has.
        assert_eq!(
            suspension_count(&[1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 50.0]),
            0
        );
    }
}
