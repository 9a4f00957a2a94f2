//! The estimator's poles that are not the structure's flexible modes, set aside from its
//! modes (and so from Table 2 and the identification) with the evidence for each: stationary
//! lines such as mains hum ([`super::stationary_lines`]), poles the force does not excite
//! ([`super::excitation_screen`]) and the rotor's modes on its suspension
//! ([`super::suspension`]). [`set_aside`] is called on an estimate of recordings (the quiet
//! stretches before the hits are the evidence); measured FRFs keep every mode.

use super::estimate::EstimatedMode;
use super::estimate::ModalEstimate;
use super::excitation_screen::{UnexcitedPole, UnexcitedReason};
use super::screen::line_spacing;
use super::stationary_lines::StationaryLine;
use super::suspension::SuspensionMode;
use super::test_frfs::TestFrfs;
use crate::signal::analysis::{combine_files, ChainData, FileResult};

/// What was set aside from an estimate's modes.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct SetAside {
    /// Stationary lines (present before the hit and in the decay tails at one level), each
    /// with its fundamental.
    pub harmonics: Vec<StationaryLine>,
    /// Poles whose peak the noise before the hit explains.
    pub not_excited: Vec<UnexcitedPole>,
    /// Rigid-body modes on the suspension, each with its ratio to the first flexible mode.
    pub suspension_modes: Vec<SuspensionMode>,
    /// Suspension modes too close to the first flexible mode.
    pub warnings: Vec<String>,
    /// What could not be screened and why.
    pub notes: Vec<String>,
}

impl SetAside {
    /// Whether nothing was set aside and nothing is to be said.
    pub fn is_empty(&self) -> bool {
        self == &SetAside::default()
    }
}

/// Moves the modes of `e` that are stationary lines, not excited by the force or suspension
/// modes into `e.set_aside`. `files` are the recordings `test` was gathered from.
pub fn set_aside(files: &[FileResult], test: &TestFrfs, e: &mut ModalEstimate) {
    let mut out = SetAside::default();
    let timed = files
        .iter()
        .filter(|f| matches!(f.data, ChainData::Spectra(_)))
        .count();
    // Without a force channel the hits are found on the response, and the stretch before
    // the first one found may still ring from an earlier hit the record began after (the
    // real ARTS cantilever's does): it is no evidence of what is there without a hit.
    let backgrounds: Vec<_> = if test.response_only {
        Vec::new()
    } else {
        files.iter().filter_map(|f| f.background.as_ref()).collect()
    };
    if test.response_only && timed > 0 {
        out.notes.push(
            "response-only recordings: the stretch before the first hit found may ring from an earlier hit, so lines, noise and suspension modes are not screened".to_string(),
        );
    } else if backgrounds.len() < timed {
        out.notes.push(format!(
            "{} of {timed} recording(s) have no quiet stretch of {} s before their first hit: their lines and noise are not screened",
            timed - backgrounds.len(),
            crate::signal::background::MIN_SEGMENT_S
        ));
    }
    if !backgrounds.is_empty() {
        drop_lines_and_unexcited(files, test, &backgrounds, e, &mut out);
    }
    let aside: Vec<f64> = out
        .harmonics
        .iter()
        .map(|l| l.frequency_hz)
        .chain(out.not_excited.iter().map(|p| p.frequency_hz))
        .collect();
    let picked = combine_files(files, None);
    let low = low_band_modes(files, test, e, &backgrounds);
    // A mode there before the hit is the background's unless the hit raised it far over
    // what was there (a rotor still bouncing from an earlier knock).
    let background = |m: &EstimatedMode| {
        super::suspension::there_before_the_hit(&backgrounds, m.frequency_hz)
            && super::excitation_screen::peak_to_noise(m, files, test)
                .is_none_or(|z| z < super::excitation_screen::MIN_RAISE_OVER_BEFORE)
    };
    let (suspension_modes, there_before) = super::suspension::split(
        &mut e.modes,
        &low,
        &picked,
        &aside,
        line_spacing(&test.frequencies_hz),
        &background,
        &|f| {
            super::suspension::there_before_the_hit(&backgrounds, f)
                && super::excitation_screen::line_to_noise(f, files)
                    .is_none_or(|z| z < super::excitation_screen::MIN_RAISE_OVER_BEFORE)
        },
    );
    out_of_the_noise(suspension_modes, files, test, &mut out);
    background_lines(there_before, files, test, &mut out);
    out.warnings = super::suspension::warnings(&out.suspension_modes);
    e.set_aside = out;
}

/// Moves the modes of `e` that are stationary lines (against `backgrounds`) or that the
/// force does not excite into `out`, and fits the modes kept again where one of them shared a
/// kept mode's resonance ([`super::refit`]).
fn drop_lines_and_unexcited(
    files: &[FileResult],
    test: &TestFrfs,
    backgrounds: &[&crate::signal::background::Background],
    e: &mut ModalEstimate,
    out: &mut SetAside,
) {
    let lines = super::stationary_lines::find(&e.modes, backgrounds, test);
    let mut drop: Vec<usize> = lines.iter().map(|(i, _)| *i).collect();
    out.harmonics = lines.into_iter().map(|(_, l)| l).collect();
    if !test.response_only {
        for (i, p) in super::excitation_screen::find(&e.modes, files, test) {
            if !drop.contains(&i) {
                drop.push(i);
                out.not_excited.push(p);
            }
        }
    }
    let dropped_hz: Vec<f64> = drop.iter().map(|&i| e.modes[i].frequency_hz).collect();
    let mut i = 0;
    e.modes.retain(|_| {
        i += 1;
        !drop.contains(&(i - 1))
    });
    // A pole dropped from within a kept mode's resonance shared its peak in the fit.
    if dropped_hz
        .iter()
        .any(|&f| super::refit::shared_a_resonance(e, f))
    {
        if let Err(err) = test.refit(e) {
            out.notes.push(format!(
                "the modes could not be fitted again without the poles set aside beside them ({err}): their values are from the fit with those poles"
            ));
        }
    }
}

/// The modes below the gap that were there before the hit and not raised by it, the
/// background's (a floor's vibration), into `out.not_excited`.
fn background_lines(
    there_before: Vec<EstimatedMode>,
    files: &[FileResult],
    test: &TestFrfs,
    out: &mut SetAside,
) {
    // Below the gap but there before the hit, and not raised by it: the background's (a
    // floor's vibration).
    for m in there_before {
        let z = super::excitation_screen::peak_to_noise(&m, files, test);
        out.not_excited.push(UnexcitedPole {
            reason: UnexcitedReason::ThereBeforeTheHit,
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            mpc: m.mpc,
            peak_to_noise_db: z.map_or(f64::NAN, |z| 10.0 * z.max(f64::MIN_POSITIVE).log10()),
            channel_coherence_before: super::excitation_screen::channel_coherence_before(
                files,
                m.frequency_hz,
            ),
        });
    }
}

/// The suspension `modes` that stand out of the noise
/// ([`stands_out_of_the_noise`](super::suspension::stands_out_of_the_noise)) into
/// `out.suspension_modes`; the estimator's poles that do not into `out.not_excited` with why
/// (the peak picker's are its noise's peaks, listed with its other peaks).
fn out_of_the_noise(
    modes: Vec<super::suspension::SuspensionMode>,
    files: &[FileResult],
    test: &TestFrfs,
    out: &mut SetAside,
) {
    let spacing = line_spacing(&test.frequencies_hz);
    for m in modes {
        let tol = (2.0 * spacing).max(0.01 * m.frequency_hz);
        let top = m.first_flexible_hz / super::suspension::SUSPENSION_GAP;
        match super::suspension::stands_out_of_the_noise(files, m.frequency_hz, tol, top) {
            Ok(()) => out.suspension_modes.push(m),
            Err(_) if m.source == super::suspension::SuspensionSource::PeakPicker => {}
            Err(highest) => out.not_excited.push(UnexcitedPole {
                reason: UnexcitedReason::NoPeakOutOfTheNoise,
                frequency_hz: m.frequency_hz,
                damping_ratio: m.damping_ratio.unwrap_or(f64::NAN),
                mpc: f64::NAN,
                peak_to_noise_db: highest,
                channel_coherence_before: None,
            }),
        }
    }
}

/// The modes of the band below the first flexible mode over
/// [`SUSPENSION_GAP`](super::suspension::SUSPENSION_GAP), fitted alone, less those the screens
/// set aside (stationary lines, poles the force does not excite) and those of scattered phase
/// (MPC below 0.9: a rigid body moves every point in phase or opposite). None without a quiet
/// stretch to screen them by, or where the band holds fewer than 8 lines.
fn low_band_modes(
    files: &[FileResult],
    test: &TestFrfs,
    e: &ModalEstimate,
    backgrounds: &[&crate::signal::background::Background],
) -> Vec<super::estimate::EstimatedMode> {
    let Some(first) = super::suspension::first_flexible_hz(&e.modes) else {
        return Vec::new();
    };
    let top = first / super::suspension::SUSPENSION_GAP;
    let lines = test
        .frequencies_hz
        .iter()
        .filter(|f| **f > 0.0 && **f <= top)
        .count();
    if backgrounds.is_empty() || lines < 8 || test.response_only {
        return Vec::new();
    }
    let Ok(low) = test.estimate(None, Some(top), &super::StabilityOptions::default()) else {
        return Vec::new();
    };
    let lines = super::stationary_lines::find(&low.modes, backgrounds, test);
    let unexcited = super::excitation_screen::find(&low.modes, files, test);
    low.modes
        .into_iter()
        .enumerate()
        .filter(|(i, m)| {
            m.mpc >= 0.9
                && !lines.iter().any(|(j, _)| j == i)
                && !unexcited.iter().any(|(j, _)| j == i)
        })
        .map(|(_, m)| m)
        .collect()
}
