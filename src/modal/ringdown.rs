//! A second look at the record length once the modes are known. The first record follows
//! the response's ringing and a floor of [`MIN_LINES`](super::test_frfs::MIN_LINES) lines,
//! set before any mode is known; where every mode the estimator then finds is heavily damped
//! (5–10 % on rotors in bearings, joints, seals), the modes have rung out within a small part
//! of that record and the rest of it is noise alone, which spreads over every line and buries
//! those broad peaks (three modes of 5, 8 and 10 % from 1.8 s records at 40 dB: two found,
//! 1 % off with MPC 0.73; from 0.4 s, all three within 0.1 %). Shortening the record to what
//! the slowest mode found needs keeps all that the modes put into it and drops that noise.

use super::estimate::ModalEstimate;
use super::{LscfError, TestFrfs};
use crate::progress::Progress;
use crate::signal::analysis::{ChainOptions, FileResult};
use crate::signal::io::Input;
use std::path::PathBuf;

/// A mode has rung out when its amplitude has fallen this many nepers (80 dB): beyond the
/// dynamic range a single mode of a hammer test stands over its noise.
pub const RUNG_OUT_NEPERS: f64 = 9.210_340_371_976_184;

/// The record is shortened only where it is more than this many times what the slowest
/// mode needs: the noise left out is then ≥ 3/4 of the record's (≥ 6 dB on every line).
pub const SHORTEN_RATIO: f64 = 4.0;

/// Fewest lines the shortened records keep over the band the modes were fitted on.
pub const MIN_BAND_LINES: f64 = 256.0;

/// The record length, s, that the modes of `e` need (each rung out by [`RUNG_OUT_NEPERS`]
/// from its own decay rate ζω, the window's removed), where it is shorter than
/// `record_s / SHORTEN_RATIO`; `None` where the record is not that much longer than needed,
/// where `e` has no mode, or where a mode with no measurable damping is among them. The
/// modes counted are the listed ones and the suspension modes (they ring as long as they
/// ring, whether listed or not); stationary lines and poles the force does not excite are
/// not modes of the structure and are left out. At least [`MIN_BAND_LINES`] lines over the
/// fitted band are kept.
pub fn record_the_modes_need_s(e: &ModalEstimate, record_s: f64) -> Option<f64> {
    let rates = e
        .modes
        .iter()
        .map(|m| Some(m.damping_ratio * 2.0 * std::f64::consts::PI * m.frequency_hz))
        .chain(e.set_aside.suspension_modes.iter().map(|s| {
            s.damping_ratio
                .map(|z| z * 2.0 * std::f64::consts::PI * s.frequency_hz)
        }))
        .collect::<Option<Vec<f64>>>()?;
    let slowest = rates.into_iter().fold(f64::INFINITY, f64::min);
    if !(slowest.is_finite() && slowest > 0.0 && record_s.is_finite()) {
        return None;
    }
    let (lo, hi) = e.fitted_band_hz;
    let needed = (RUNG_OUT_NEPERS / slowest).max(MIN_BAND_LINES / (hi - lo).max(f64::MIN_POSITIVE));
    (needed * SHORTEN_RATIO < record_s).then_some(needed)
}

/// The note that says why the records were shortened, for `record_s` → `needed_s`.
pub fn shortened_note(record_s: f64, needed_s: f64) -> String {
    format!(
        "records shortened from {record_s:.2} s to {needed_s:.2} s after each hit: every mode found had rung out by 80 dB within it (the slowest's decay rate ζω), so the rest of each record held noise alone; the modes are estimated again on the shorter records (`--record` sets the length)"
    )
}

/// The estimator's result on a test's recordings.
pub type Estimated = Result<(TestFrfs, ModalEstimate), LscfError>;

/// What the estimator makes of a test's recordings: the analysed recordings (one record
/// length for all, [`common_record`](super::common_record)), the estimate on them
/// ([`estimate_files_with_progress`](super::estimate_files_with_progress) with the band
/// `fmin_hz`–`fmax_hz` and `count`), and, where every mode found rang out within a small part
/// of the records ([`record_the_modes_need_s`]), the recordings analysed and estimated again
/// on the shorter record with the note that says so (also among the first recording's
/// notes, where every output shows them). The second estimate is kept where it
/// finds modes. Never shortened where `chain` gives the record length.
///
/// # Errors
/// As [`analyze_inputs`](super::analyze_inputs).
pub fn estimate_inputs(
    inputs: Vec<(PathBuf, Input)>,
    chain: &ChainOptions,
    (fmin_hz, fmax_hz): (Option<f64>, Option<f64>),
    count: Option<usize>,
    progress: &mut dyn Progress,
) -> Result<(Vec<FileResult>, Estimated, Option<String>), crate::signal::SignalError> {
    use super::{analyze_inputs, common_record, estimate_files_with_progress};
    let again = match chain.hits.record_s {
        Some(_) => None,
        None => common_record(inputs.iter().map(|(_, i)| i), chain)
            .0
            .hits
            .record_s
            .map(|record| (record, inputs.clone())),
    };
    let files = analyze_inputs(inputs, chain)?;
    progress.stage("modal estimation (poles, stabilization, shapes)");
    let first = estimate_files_with_progress(&files, fmin_hz, fmax_hz, count, progress);
    let shorter = match (&first, again) {
        (Ok((_, e)), Some((record, inputs))) => {
            record_the_modes_need_s(e, record).map(|needed| (record, needed, inputs))
        }
        _ => None,
    };
    if let Some((record, needed, inputs)) = shorter {
        let mut short = *chain;
        short.hits.record_s = Some(needed);
        let files_short = analyze_inputs(inputs, &short)?;
        progress.stage("modal estimation on the shortened records");
        let second = estimate_files_with_progress(&files_short, fmin_hz, fmax_hz, count, progress);
        if second.as_ref().is_ok_and(|(_, e)| !e.modes.is_empty()) {
            let note = shortened_note(record, needed);
            let mut files_short = files_short;
            if let Some(first) = files_short.first_mut() {
                first.notes.push(note.clone());
            }
            return Ok((files_short, second, Some(note)));
        }
    }
    Ok((files, first, None))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal::estimate::EstimatedMode;

    fn estimate_with(modes: &[(f64, f64)]) -> ModalEstimate {
        let mut e = ModalEstimate {
            band_hz: (0.0, 1280.0),
            fitted_band_hz: (0.0, 1280.0),
            warnings: Vec::new(),
            modes: Vec::new(),
            diagram: Vec::new(),
            response_only: false,
            fit: Vec::new(),
            misfit: Vec::new(),
            set_aside: Default::default(),
        };
        e.modes = modes
            .iter()
            .map(|&(f, z)| EstimatedMode {
                frequency_hz: f,
                damping_ratio: z,
                frequency_spread_hz: 0.0,
                damping_spread: 0.0,
                orders: 10,
                mpc: 1.0,
                mpd_deg: 0.0,
                peak_to_misfit: 100.0,
                shape: Vec::new(),
                doubtful: false,
            })
            .collect();
        e
    }

    /// A 100 Hz mode at ζ 5 % decays at 31.4 1/s: 80 dB in 0.293 s.
    #[test]
    fn heavily_damped_modes_need_a_fraction_of_a_long_record() {
        let e = estimate_with(&[(100.0, 0.05), (350.0, 0.10)]);
        let t = record_the_modes_need_s(&e, 1.8).expect("shortened");
        assert!((t - RUNG_OUT_NEPERS / (0.05 * 2.0 * std::f64::consts::PI * 100.0)).abs() < 1e-12);
        assert!(
            record_the_modes_need_s(&e, 1.0).is_none(),
            "1.0 s is < 4 × 0.293 s"
        );
    }

    /// One lightly damped mode among them keeps the record: ζ 0.5 % at 100 Hz needs 2.9 s.
    #[test]
    fn one_lightly_damped_mode_keeps_the_record() {
        let e = estimate_with(&[(100.0, 0.005), (350.0, 0.10)]);
        assert!(record_the_modes_need_s(&e, 4.0).is_none());
    }

    #[test]
    fn no_mode_no_damping_or_a_narrow_band_keep_the_record() {
        assert!(record_the_modes_need_s(&estimate_with(&[]), 10.0).is_none());
        assert!(record_the_modes_need_s(&estimate_with(&[(100.0, 0.0)]), 10.0).is_none());
        let mut e = estimate_with(&[(100.0, 0.1)]);
        e.fitted_band_hz = (90.0, 110.0);
        // 256 lines over 20 Hz need 12.8 s.
        assert!(record_the_modes_need_s(&e, 30.0).is_none());
    }
}
