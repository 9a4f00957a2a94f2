//! Lines that are not the structure's: a pole the estimator fits to mains hum or a machine's
//! tone is stable over the orders, of MPC 1 (the line is in every FRF) and of near-zero
//! damping (a stationary sinusoid decays only as the response window makes it). Such a pole
//! is a stationary line when the recordings show it before the first hit and at the same
//! level in the decay tails, where the structure's modes are at rest and have decayed
//! (`is_stationary`); the lines found are grouped on multiples of one fundamental
//! ([`fundamentals`]).

use super::estimate::EstimatedMode;
use super::quiet::Segment;
use super::test_frfs::TestFrfs;
use crate::signal::background::Background;

/// A line before the hit stands this far (power ratio, 6 dB) above the noise floor beside
/// it (`FLOOR_BINS`, 3 to 8 bins away): a noise-only line's power is exponential
/// about the floor and exceeds 4 times it with probability e⁻⁴ ≈ 2 % on one channel (far less
/// pooled over channels and recordings), and must pass the other three tests besides.
pub const LINE_OVER_FLOOR: f64 = 4.0;

/// The line's power in the decay tails is within this factor (6 dB) of its power before the
/// hit: a mode that rings into the tail exceeds it, one at rest before the hit is not a line
/// there.
pub const TAIL_FACTOR: f64 = 4.0;

/// The strongest line before the hit near the pole lies within this many of the quiet
/// segment's bins of it: a mode beside a harmonic (half a bin or more away) is not the
/// harmonic.
pub const LOCATION_BINS: f64 = 0.25;

/// A stationary line's pole has no damping of its own; the estimate's is below this.
pub const MAX_LINE_DAMPING: f64 = 0.002;

/// Harmonics lie on multiples of their fundamental within this fraction of their frequency.
pub const HARMONIC_TOLERANCE: f64 = 1e-3;

/// Highest harmonic order tried when looking for a fundamental.
pub const MAX_HARMONIC_ORDER: usize = 20;

/// A pole set aside as a stationary line.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StationaryLine {
    /// The pole's frequency, Hz.
    pub frequency_hz: f64,
    /// Its damping ratio as estimated (the window's decay removed).
    pub damping_ratio: f64,
    /// The fundamental of the lines it lies on a multiple of, Hz (itself, order 1, when alone).
    pub fundamental_hz: f64,
    /// frequency / fundamental, rounded.
    pub order: usize,
    /// Its power before the first hit over the noise floor beside it, dB (pooled over
    /// channels and recordings).
    pub before_over_floor_db: f64,
    /// Its power in the decay tails against before the hit, dB (0 for a stationary line).
    pub tail_to_before_db: f64,
    /// The mean coherence γ² of the test's H1s at its line (none without a force).
    pub coherence: Option<f64>,
}

/// What the quiet segments say about one frequency, pooled over channels and recordings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineEvidence {
    /// Σ line power before the hit.
    pub before: f64,
    /// Σ floor beside it before the hit (in line-power units).
    pub floor: f64,
    /// Σ mean line power over the tails.
    pub tail: f64,
    /// Where the strongest line within a bin lies, in bins from the frequency.
    pub offset_bins: f64,
}

/// The evidence at `f_hz` from the recordings' quiet segments; `None` where none gives a
/// floor there.
pub fn evidence(backgrounds: &[&Background], f_hz: f64) -> Option<LineEvidence> {
    const STEPS: i32 = 20;
    let mut e = LineEvidence {
        before: 0.0,
        floor: 0.0,
        tail: 0.0,
        offset_bins: 0.0,
    };
    let mut scan = vec![0.0; (2 * STEPS + 1) as usize];
    for b in backgrounds {
        for c in &b.channels {
            let before = Segment::new(&c.before, b.sample_rate_hz);
            let Some(floor) = before.floor_line_power(f_hz) else {
                continue;
            };
            e.floor += floor;
            e.before += before.line_power(f_hz);
            let tails: Vec<f64> = c
                .tails
                .iter()
                .map(|t| Segment::new(t, b.sample_rate_hz).line_power(f_hz))
                .collect();
            e.tail += tails.iter().sum::<f64>() / tails.len().max(1) as f64;
            let bin = before.bin_hz();
            for (j, s) in scan.iter_mut().enumerate() {
                let offset = (j as i32 - STEPS) as f64 / STEPS as f64;
                *s += before.line_power(f_hz + offset * bin);
            }
        }
    }
    if e.floor <= 0.0 {
        return None;
    }
    let top = (0..scan.len()).max_by(|&a, &b| scan[a].total_cmp(&scan[b]))?;
    e.offset_bins = (top as i32 - STEPS) as f64 / STEPS as f64;
    Some(e)
}

/// Whether a pole of damping ratio `damping_ratio` with evidence `e` is a stationary line:
/// above the floor before the hit by [`LINE_OVER_FLOOR`], at that level in the tails within
/// [`TAIL_FACTOR`], the line before the hit on the pole within [`LOCATION_BINS`], and its
/// damping below [`MAX_LINE_DAMPING`].
pub(crate) fn is_stationary(e: &LineEvidence, damping_ratio: f64) -> bool {
    e.offset_bins.abs() <= LOCATION_BINS && is_stationary_at_harmonic(e, damping_ratio)
}

/// The mains frequencies, Hz: a group of lines whose own fundamental is a multiple of one
/// of them (and not of the other) is mains hum, its fundamental that frequency. Hum is the
/// stationary line a hammer test meets most; where only its 9th harmonic rises above the
/// floor, "540 Hz, order 1" would hide what it is.
pub const MAINS_HZ: [f64; 2] = [50.0, 60.0];

/// Each line's fundamental and order: the largest f₀ (a line's frequency over 1 to
/// [`MAX_HARMONIC_ORDER`]) with the most lines on its multiples (within
/// [`HARMONIC_TOLERANCE`]), those lines taken, and again for the rest; a group's f₀ then
/// replaced by the one mains frequency ([`MAINS_HZ`]) it is a multiple of, where exactly one
/// is (300 Hz, a multiple of both, stays itself: which mains it is cannot be told).
pub fn fundamentals(frequencies_hz: &[f64]) -> Vec<(f64, usize)> {
    let mut out = groups(frequencies_hz);
    let multiple = |f0: f64, f: f64| {
        let n = (f / f0).round();
        n >= 1.0 && n <= MAX_HARMONIC_ORDER as f64 && (f - n * f0).abs() <= HARMONIC_TOLERANCE * f
    };
    for (k, &f) in frequencies_hz.iter().enumerate() {
        let f0 = out[k].0;
        let mains: Vec<f64> = MAINS_HZ.into_iter().filter(|&m| multiple(m, f0)).collect();
        if let [m] = mains[..] {
            out[k] = (m, (f / m).round() as usize);
        }
    }
    out
}

/// A pole on a multiple of a confirmed fundamental lies within this fraction of it: hum's
/// harmonics are exact multiples, and the poles of stationary lines are sharp (the shipped
/// hum tests put the 9th harmonic 4e-6 from 9 × the fundamental's pole).
pub const HARMONIC_MATCH: f64 = 2e-4;

/// The fundamentals that two or more lines lie on multiples of: a series of harmonics is
/// there, and a pole on another of its multiples is one more of them.
fn confirmed_fundamentals(frequencies_hz: &[f64]) -> Vec<f64> {
    let groups = fundamentals(frequencies_hz);
    let mut out: Vec<f64> = Vec::new();
    for &(f0, _) in &groups {
        let members = groups.iter().filter(|g| g.0 == f0).count();
        if members >= 2 && !out.contains(&f0) {
            out.push(f0);
        }
    }
    out
}

/// [`is_stationary`] without the location test, for a pole on a multiple of a confirmed
/// fundamental: at a line only a few times over the floor the noise moves the strongest bin
/// of the 2 s before the hit by up to half a bin, and the harmonic series locates the line
/// better than that bin does.
fn is_stationary_at_harmonic(e: &LineEvidence, damping_ratio: f64) -> bool {
    let tail_ratio = e.tail / e.before.max(f64::MIN_POSITIVE);
    e.before >= LINE_OVER_FLOOR * e.floor
        && (1.0 / TAIL_FACTOR..=TAIL_FACTOR).contains(&tail_ratio)
        && damping_ratio.abs() < MAX_LINE_DAMPING
}

/// [`fundamentals`]' grouping, before the mains frequencies are considered.
fn groups(frequencies_hz: &[f64]) -> Vec<(f64, usize)> {
    let mut out = vec![(0.0, 0); frequencies_hz.len()];
    let mut left: Vec<usize> = (0..frequencies_hz.len()).collect();
    let on = |f0: f64, f: f64| {
        let n = (f / f0).round();
        (n >= 1.0 && (f - n * f0).abs() <= HARMONIC_TOLERANCE * f).then_some(n as usize)
    };
    while !left.is_empty() {
        let mut best = (0usize, 0.0f64);
        for &i in &left {
            for n in 1..=MAX_HARMONIC_ORDER {
                let f0 = frequencies_hz[i] / n as f64;
                let count = left
                    .iter()
                    .filter(|&&j| on(f0, frequencies_hz[j]).is_some())
                    .count();
                if count > best.0 || (count == best.0 && f0 > best.1) {
                    best = (count, f0);
                }
            }
        }
        let f0 = best.1;
        left.retain(|&j| match on(f0, frequencies_hz[j]) {
            Some(n) => {
                out[j] = (f0, n);
                false
            }
            None => true,
        });
    }
    out
}

/// The modes of `modes` that are stationary lines, by index, each as a [`StationaryLine`].
pub(crate) fn find(
    modes: &[EstimatedMode],
    backgrounds: &[&Background],
    test: &TestFrfs,
) -> Vec<(usize, StationaryLine)> {
    let db = |x: f64| 10.0 * x.max(f64::MIN_POSITIVE).log10();
    let evidences: Vec<Option<LineEvidence>> = modes
        .iter()
        .map(|m| evidence(backgrounds, m.frequency_hz))
        .collect();
    let mut found: Vec<(usize, LineEvidence)> = (0..modes.len())
        .filter_map(|i| Some((i, evidences[i]?)))
        .filter(|(i, e)| is_stationary(e, modes[*i].damping_ratio))
        .collect();
    let freqs: Vec<f64> = found.iter().map(|(i, _)| modes[*i].frequency_hz).collect();
    let confirmed = confirmed_fundamentals(&freqs);
    for (i, m) in modes.iter().enumerate() {
        let Some(e) = evidences[i] else { continue };
        let on_harmonic = confirmed.iter().any(|&f0| {
            let n = (m.frequency_hz / f0).round();
            n >= 1.0 && (m.frequency_hz - n * f0).abs() <= HARMONIC_MATCH * m.frequency_hz
        });
        if on_harmonic
            && !found.iter().any(|(j, _)| *j == i)
            && is_stationary_at_harmonic(&e, m.damping_ratio)
        {
            found.push((i, e));
        }
    }
    found.sort_by_key(|(i, _)| *i);
    let freqs: Vec<f64> = found.iter().map(|(i, _)| modes[*i].frequency_hz).collect();
    found
        .iter()
        .zip(fundamentals(&freqs))
        .map(|((i, e), (fundamental_hz, order))| {
            let m = &modes[*i];
            (
                *i,
                StationaryLine {
                    frequency_hz: m.frequency_hz,
                    damping_ratio: m.damping_ratio,
                    fundamental_hz,
                    order,
                    before_over_floor_db: db(e.before / e.floor),
                    tail_to_before_db: db(e.tail / e.before),
                    coherence: mean_coherence(test, m.frequency_hz),
                },
            )
        })
        .collect()
}

/// The mean coherence of the test's H1s at the line nearest `f_hz`.
pub(crate) fn mean_coherence(test: &TestFrfs, f_hz: f64) -> Option<f64> {
    let k = nearest_line(&test.frequencies_hz, f_hz)?;
    let g: Vec<f64> = test
        .coherence
        .iter()
        .filter_map(|c| c.as_ref().and_then(|c| c.get(k).copied()))
        .collect();
    (!g.is_empty()).then(|| g.iter().sum::<f64>() / g.len() as f64)
}

/// The index of the line of `frequencies_hz` nearest `f_hz`.
pub(crate) fn nearest_line(frequencies_hz: &[f64], f_hz: f64) -> Option<usize> {
    (0..frequencies_hz.len()).min_by(|&a, &b| {
        (frequencies_hz[a] - f_hz)
            .abs()
            .total_cmp(&(frequencies_hz[b] - f_hz).abs())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonics_get_their_fundamental_and_a_lone_line_itself() {
        let f = [50.0, 100.01, 149.98, 250.0, 37.3, 450.02];
        let got = fundamentals(&f);
        for (i, (f0, n)) in got.iter().enumerate() {
            if i == 4 {
                assert_eq!((*f0, *n), (37.3, 1));
            } else {
                assert!((f0 - 50.0).abs() < 0.05, "{f0}");
                assert_eq!(*n, (f[i] / 50.0f64).round() as usize);
            }
        }
    }

    #[test]
    fn a_lone_line_on_a_multiple_of_one_mains_frequency_gets_that_mains() {
        let lone = |f: f64| fundamentals(&[f])[0];
        assert_eq!(lone(540.02), (60.0, 9));
        assert_eq!(lone(1000.3), (50.0, 20));
        // 300 Hz is the 6th of 50 and the 5th of 60: left itself.
        assert_eq!(lone(300.0), (300.0, 1));
        assert_eq!(lone(37.3), (37.3, 1));
    }

    #[test]
    fn two_lines_on_even_multiples_of_fifty_are_mains_not_a_hundred() {
        let got = fundamentals(&[100.0, 200.02]);
        assert_eq!(got[0], (50.0, 2));
        assert_eq!(got[1], (50.0, 4));
    }
}
