//! Poles the force does not excite. Noise that several accelerometers share (a ground loop,
//! a cable's pick-up, a floor's vibration) is the same in all their FRFs: a pole fitted to it
//! is stable over the orders and its shape of MPC 1. What tells it from a mode is its size:
//! H1 = S_fx / S_ff averages a noise uncorrelated with the force down to a variance
//! E|N|² / (n S_ff) per line (n hits, E|N|² the noise's share of one hit's windowed spectrum),
//! and the noise's spectrum is measured before the first hit
//! ([`Background`](crate::signal::background::Background)). A pole whose peak in the FRFs,
//! |R| / σ, stands less than [`MIN_PEAK_TO_NOISE`] above that noise is one the data cannot
//! tell from the noise; a mode of the structure, excited by the hammer, stands far above it.

use super::estimate::EstimatedMode;
use super::quiet::Segment;
use super::stationary_lines::nearest_line;
use super::test_frfs::TestFrfs;
use crate::signal::analysis::{ChainData, FileResult};

/// A pole's peak power in the FRFs over the noise power the quiet stretch predicts there
/// (pooled over the FRFs) below this (10 dB, a peak under 3.2 standard deviations of the
/// noise) is not taken for a mode: a pole fitted to noise follows its largest few lines. (The
/// modes of a hammer test with noise 20 dB below the response's peak stand 17 dB and more
/// above it; at 40 dB, 30 dB and more.)
pub const MIN_PEAK_TO_NOISE: f64 = 10.0;

/// A pole below the first flexible mode that the quiet stretch before the first hit already
/// shows is the background's (a floor's vibration, a machine) unless its peak in the FRFs
/// stands this far (20 dB) over the noise that stretch predicts there, counting the line
/// itself: the hit then raised it a hundredfold in power over what was there before, which a
/// stationary background does not do (H1 averages it down, as any noise uncorrelated with the
/// force) and a rotor still ringing on its suspension from an earlier knock does. (Floor
/// vibrations shared by two accelerometers, `tests/common_mode_noise_is_not_a_mode.rs`, stand
/// 5–10 dB over it; a 4 Hz bounce still ringing from an earlier knock 22–25 dB over the
/// floor before the hit, 27–28 dB at its H1 line, `tests/suspension_modes_are_reported_apart.rs`;
/// the same bounce in a noise-free record, 105 dB.)
pub const MIN_RAISE_OVER_BEFORE: f64 = 100.0;

/// Why a pole was set aside as not excited by the force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UnexcitedReason {
    /// Its peak stands less than [`MIN_PEAK_TO_NOISE`] over the noise before the first hit.
    BelowNoise,
    /// Below the first flexible mode, there before the first hit already, and its peak less
    /// than [`MIN_RAISE_OVER_BEFORE`] over what that stretch predicts (or nothing to compare:
    /// no force or no quiet stretch in the FRFs).
    ThereBeforeTheHit,
    /// Below the first flexible mode, and no peak there that stands out of the noise in any
    /// recording ([`FALSE_ALARM`](super::suspension::FALSE_ALARM)); `peak_to_noise_db` is
    /// then the highest picked peak there over its spectrum's floor (−∞: none).
    NoPeakOutOfTheNoise,
}

/// A pole set aside because the force does not excite it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnexcitedPole {
    /// Why it was set aside.
    pub reason: UnexcitedReason,
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio as estimated.
    pub damping_ratio: f64,
    /// Its shape's modal phase collinearity.
    pub mpc: f64,
    /// Its peak power in the FRFs over the noise's there, dB (pooled over the FRFs).
    pub peak_to_noise_db: f64,
    /// The coherence between the response channels before the first hit around its
    /// frequency (the largest over the recordings with two or more): near 1 for noise the
    /// channels share, what makes its shape collinear.
    pub channel_coherence_before: Option<f64>,
}

/// The peak of `m` in each FRF against the noise the quiet stretches predict there, as a
/// power ratio pooled over the FRFs; `None` where no FRF has a force and a quiet stretch.
pub fn peak_to_noise(m: &EstimatedMode, files: &[FileResult], test: &TestFrfs) -> Option<f64> {
    let k = nearest_line(&test.frequencies_hz, m.frequency_hz)?;
    let w = 2.0 * std::f64::consts::PI * m.frequency_hz;
    // The pole in the data: the window's decay added back.
    let sigma = m.damping_ratio * w + test.added_decay_rate;
    let (mut peak, mut noise) = (0.0, 0.0);
    for (c, (recording, channel)) in m.shape.iter().zip(&test.labels) {
        let Some(f) = files.iter().find(|f| &f.source == recording) else {
            continue;
        };
        let Some(variance) = noise_variance(f, channel, k, m.frequency_hz) else {
            continue;
        };
        let r = num_complex::Complex64::new(c.residue_re, c.residue_im).norm()
            / sigma.max(f64::MIN_POSITIVE);
        peak += r * r;
        noise += variance;
    }
    (noise > 0.0).then(|| peak / noise)
}

/// As [`peak_to_noise`] for a frequency without a pole (a peak the peak picker found): |H1|²
/// at the line nearest `f_hz` in each recording's FRFs against the noise predicted there.
pub fn line_to_noise(f_hz: f64, files: &[FileResult]) -> Option<f64> {
    let (mut peak, mut noise) = (0.0, 0.0);
    for f in files {
        let ChainData::Spectra(s) = &f.data else {
            continue;
        };
        let Some(k) = nearest_line(&s.frequencies_hz, f_hz) else {
            continue;
        };
        for c in &s.responses {
            let (Some(h1), Some(variance)) = (c.h1.as_ref(), noise_variance(f, &c.name, k, f_hz))
            else {
                continue;
            };
            peak += h1.get(k).map_or(0.0, |h| h.norm_sqr());
            noise += variance;
        }
    }
    (noise > 0.0).then(|| peak / noise)
}

/// The variance per line of H1 of `channel` of `f` at line `k` (at `f_hz`) that the noise
/// before its first hit gives: dt² q W / (n S_ff), q the broadband floor or a narrowband noise
/// at `f_hz` itself, whichever is larger; `None` without a force or a quiet stretch.
fn noise_variance(f: &FileResult, channel: &str, k: usize, f_hz: f64) -> Option<f64> {
    let (Some(b), ChainData::Spectra(s)) = (&f.background, &f.data) else {
        return None;
    };
    let sff = s.force_power.as_ref().and_then(|p| p.get(k))?;
    let q = b
        .channels
        .iter()
        .find(|x| x.name == channel)
        .and_then(|x| {
            let seg = Segment::new(&x.before, b.sample_rate_hz);
            Some(seg.noise_power(f_hz)?.max(seg.power_at(f_hz)))
        })?;
    let dt = 1.0 / s.sample_rate_hz;
    Some(dt * dt * q * b.window_energy / (s.averages.max(1) as f64 * sff.max(f64::MIN_POSITIVE)))
}

/// The largest coherence between two response channels of one recording before its first
/// hit, over the lines within [`FLOOR_BINS`](super::quiet::FLOOR_BINS)' reach of `f_hz`.
pub(crate) fn channel_coherence_before(files: &[FileResult], f_hz: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for b in files.iter().filter_map(|f| f.background.as_ref()) {
        let segs: Vec<Segment> = b
            .channels
            .iter()
            .map(|c| Segment::new(&c.before, b.sample_rate_hz))
            .collect();
        if segs.len() < 2 {
            continue;
        }
        let bin = segs[0].bin_hz();
        let lines: Vec<f64> = (-8..=8)
            .map(|j| f_hz + j as f64 * bin)
            .filter(|g| *g > bin && *g < 0.5 * b.sample_rate_hz - bin)
            .collect();
        let x: Vec<Vec<num_complex::Complex64>> = segs
            .iter()
            .map(|s| lines.iter().map(|g| s.projection(*g)).collect())
            .collect();
        for i in 0..x.len() {
            for j in i + 1..x.len() {
                let cross: num_complex::Complex64 =
                    x[i].iter().zip(&x[j]).map(|(a, b)| a * b.conj()).sum();
                let pi: f64 = x[i].iter().map(|a| a.norm_sqr()).sum();
                let pj: f64 = x[j].iter().map(|a| a.norm_sqr()).sum();
                let g = cross.norm_sqr() / (pi * pj).max(f64::MIN_POSITIVE);
                best = Some(best.map_or(g, |v: f64| v.max(g)));
            }
        }
    }
    best
}

/// The modes of `modes` the force does not excite ([`MIN_PEAK_TO_NOISE`]), by index.
pub(crate) fn find(
    modes: &[EstimatedMode],
    files: &[FileResult],
    test: &TestFrfs,
) -> Vec<(usize, UnexcitedPole)> {
    modes
        .iter()
        .enumerate()
        .filter_map(|(i, m)| {
            let z = peak_to_noise(m, files, test)?;
            (z < MIN_PEAK_TO_NOISE).then(|| {
                (
                    i,
                    UnexcitedPole {
                        reason: UnexcitedReason::BelowNoise,
                        frequency_hz: m.frequency_hz,
                        damping_ratio: m.damping_ratio,
                        mpc: m.mpc,
                        peak_to_noise_db: 10.0 * z.max(f64::MIN_POSITIVE).log10(),
                        channel_coherence_before: channel_coherence_before(files, m.frequency_hz),
                    },
                )
            })
        })
        .collect()
}
