//! The tachometer channel to a speed profile: pulse edges with sub-sample interpolation and a
//! clean-up that bridges missing pulses and drops doubled ones; or an rpm signal integrated.

use super::edge_fit::fit_edges;
use super::error::OrderError;
use super::profile::{PulseRepairs, SpeedProfile};
use std::f64::consts::PI;

/// What the tachometer channel carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TachKind {
    /// A pulse train (keyphasor notch, optical once-per-rev, toothed wheel).
    Pulses,
    /// The running speed itself, rpm, sampled like the other channels.
    Rpm,
}

/// How to read the tachometer.
#[derive(Debug, Clone, PartialEq)]
pub struct TachOptions {
    /// Pulses per shaft revolution (1 for a keyphasor).
    pub pulses_per_rev: usize,
    /// The kind of signal.
    pub kind: TachKind,
}

/// Fewest pulse intervals a usable profile has.
const MIN_INTERVALS: usize = 8;
/// Largest share of intervals that may need repair before the train is called unusable.
const MAX_REPAIRED_SHARE: f64 = 0.05;

/// The speed profile of the tachometer channel `name` sampled at `sample_rate_hz`.
///
/// Pulses: the threshold is midway between the channel's 2nd and 98th percentiles (for a
/// pulse shorter than 2 % of the time, the median and the pulses' level: `levels`), with a
/// hysteresis of 10 % of that range; the pulse is the minority state (a notch on a high
/// baseline or a spike on a low one) and its leading edge marks the angle, its time placed
/// between the two samples that straddle the threshold by linear interpolation. An interval
/// under half the local period (the median of its ten neighbours) is a doubled pulse: of its
/// two edges the one farther from the period's prediction is dropped. An interval of m ≥ 2
/// periods (within ±0.3) is m − 1 missing pulses: the angle steps by m pulse pitches. Where
/// most edges jump across 80 % of the swing between two samples (a square pulse: the edge
/// time is known only to the sample), the kept edges' times and slopes are those of a local
/// quadratic fit against the pulse count, whose resolution is stated on the profile
/// (the method in `order/edge_fit.rs`; [`SpeedProfile::edge_fit`]).
///
/// # Errors
/// [`OrderError::Tachometer`] for a flat channel, fewer than 8 intervals, intervals that fit
/// no whole number of periods, more than 5 % of intervals repaired, or an rpm signal that is
/// negative or zero throughout.
pub fn speed_profile(
    name: &str,
    samples: &[f64],
    sample_rate_hz: f64,
    options: &TachOptions,
) -> Result<SpeedProfile, OrderError> {
    if options.pulses_per_rev == 0 {
        return Err(OrderError::invalid("pulses per rev", "at least 1", 0));
    }
    match options.kind {
        TachKind::Pulses => from_pulses(name, samples, sample_rate_hz, options.pulses_per_rev),
        TachKind::Rpm => super::rpm_signal::from_rpm(name, samples, sample_rate_hz),
    }
}

fn percentile(samples: &[f64], q: f64) -> f64 {
    let mut v: Vec<f64> = samples.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    let k = ((v.len() - 1) as f64 * q).round() as usize;
    *v.select_nth_unstable_by(k, f64::total_cmp).1
}

/// The baseline and pulse levels: the 2nd and 98th percentiles, unless the pulse fills less
/// than about 2 % of the time (a short keyphasor pulse, 0.5 ms at 600 rpm is 0.5 %), where
/// those two are both baseline (their swing under half the largest excursion from the
/// median): then the median is the baseline and the pulse level the median of the samples
/// beyond half the largest excursion, on its side — robust to a lone spike, which gives too few
/// edges and the intervals' checks refuse it.
fn levels(samples: &[f64]) -> (f64, f64) {
    let (p2, p98) = (percentile(samples, 0.02), percentile(samples, 0.98));
    let med = percentile(samples, 0.5);
    let (mn, mx) = samples
        .iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let reach = (mx - med).max(med - mn);
    if !(reach > 0.0) || p98 - p2 >= 0.5 * reach {
        return (p2, p98);
    }
    if mx - med >= med - mn {
        let top: Vec<f64> = samples
            .iter()
            .copied()
            .filter(|&x| x > med + 0.5 * reach)
            .collect();
        (med, percentile(&top, 0.5))
    } else {
        let low: Vec<f64> = samples
            .iter()
            .copied()
            .filter(|&x| x < med - 0.5 * reach)
            .collect();
        (percentile(&low, 0.5), med)
    }
}

/// Leading-edge times, s, by threshold crossing with hysteresis, and how many of the edges
/// jumped across most of the swing between two samples (vertical edges: no sub-sample timing).
fn edges(samples: &[f64], fs: f64, lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let thr = 0.5 * (lo + hi);
    let hyst = 0.1 * (hi - lo);
    let above = samples.iter().filter(|&&x| x > thr).count();
    // The pulse is the rarer state; flip so that pulses are high.
    let sign = if 2 * above > samples.len() { -1.0 } else { 1.0 };
    let (thr, mut armed) = (sign * thr, false);
    let (mut out, mut full_swing) = (Vec::new(), 0usize);
    for i in 1..samples.len() {
        let (a, b) = (sign * samples[i - 1], sign * samples[i]);
        if b < thr - hyst {
            armed = true;
        }
        if armed && a <= thr && b > thr {
            out.push((i as f64 - 1.0 + (thr - a) / (b - a)) / fs);
            // A jump over most of the swing in one sample: no sample on the edge itself.
            if b - a > 0.8 * (hi - lo) {
                full_swing += 1;
            }
            armed = false;
        }
    }
    (out, full_swing)
}

fn from_pulses(
    name: &str,
    samples: &[f64],
    fs: f64,
    ppr: usize,
) -> Result<SpeedProfile, OrderError> {
    let (lo, hi) = levels(samples);
    if !(hi > lo) {
        return Err(OrderError::tach(
            name,
            format!("the channel is flat ({lo} to {hi}); expected pulses"),
        ));
    }
    let (raw, full_swing) = edges(samples, fs, lo, hi);
    if raw.len() < MIN_INTERVALS + 1 {
        return Err(OrderError::tach(
            name,
            format!(
                "{} pulse edges found; at least {} expected (is it a pulse channel? an rpm signal needs the rpm kind)",
                raw.len(),
                MIN_INTERVALS + 1
            ),
        ));
    }
    let (kept, steps, repairs) = clean(name, &raw)?;
    let pitch = 2.0 * PI / ppr as f64;
    let mut counts = Vec::with_capacity(kept.len());
    let mut count = 0usize;
    counts.push(0.0);
    for s in &steps {
        count += s;
        counts.push(count as f64);
    }
    let angles: Vec<f64> = counts.iter().map(|c| c * pitch).collect();
    if 2 * full_swing > raw.len() {
        if let Some((times, per_pulse, fit)) = fit_edges(&kept, &counts, fs, ppr) {
            let slopes = per_pulse.iter().map(|s| s / pitch).collect();
            return Ok(SpeedProfile::smoothed(
                times,
                angles,
                slopes,
                ppr == 1,
                repairs,
                fit,
            ));
        }
    }
    Ok(SpeedProfile::new(kept, angles, ppr == 1, repairs))
}

/// Local period at interval `i`: the median of the intervals around it.
fn local_period(d: &[f64], i: usize) -> f64 {
    let (a, b) = (i.saturating_sub(5), (i + 6).min(d.len()));
    let mut w: Vec<f64> = d[a..b].to_vec();
    let k = w.len() / 2;
    *w.select_nth_unstable_by(k, f64::total_cmp).1
}

/// Kept edges, the pulse count between consecutive kept edges, and what was repaired.
fn clean(name: &str, raw: &[f64]) -> Result<(Vec<f64>, Vec<usize>, PulseRepairs), OrderError> {
    let d: Vec<f64> = raw.windows(2).map(|w| w[1] - w[0]).collect();
    let mut rep = PulseRepairs::default();
    let mut kept = vec![raw[0]];
    let mut steps: Vec<usize> = Vec::new();
    let mut i = 1;
    while i < raw.len() {
        let period = local_period(&d, i - 1);
        let last = *kept.last().expect("one kept");
        let r = (raw[i] - last) / period;
        if r < 0.5 {
            // Doubled: keep whichever of `last` and raw[i] sits nearer the period grid.
            rep.doubled += 1;
            if kept.len() >= 2 {
                let pred = kept[kept.len() - 2] + period * *steps.last().expect("a step") as f64;
                if (raw[i] - pred).abs() < (last - pred).abs() {
                    *kept.last_mut().expect("one kept") = raw[i];
                }
            }
            i += 1;
            continue;
        }
        let m = r.round();
        if (r - m).abs() > 0.3 {
            return Err(OrderError::tach(
                name,
                format!(
                    "the interval ending at {:.6} s is {r:.2} pulse periods (local period {:.6} s); expected a whole number (is the speed changing by more than 30 % per revolution, or the signal noisy?)",
                    raw[i], period
                ),
            ));
        }
        rep.missing += m as usize - 1;
        kept.push(raw[i]);
        steps.push(m as usize);
        i += 1;
    }
    let share = (rep.missing + rep.doubled) as f64 / d.len() as f64;
    if share > MAX_REPAIRED_SHARE {
        return Err(OrderError::tach(
            name,
            format!(
                "{} missing and {} doubled pulses in {} intervals ({:.1} %; at most {:.0} % can be repaired with confidence)",
                rep.missing,
                rep.doubled,
                d.len(),
                100.0 * share,
                100.0 * MAX_REPAIRED_SHARE
            ),
        ));
    }
    Ok((kept, steps, rep))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn train(
        fs: f64,
        n: usize,
        period_s: f64,
        skip: Option<usize>,
        double: Option<usize>,
    ) -> Vec<f64> {
        let mut x = vec![0.0; n];
        for (i, v) in x.iter_mut().enumerate() {
            let t = i as f64 / fs;
            let k = (t / period_s).floor() as usize;
            let ph = t / period_s - k as f64;
            if Some(k) != skip && ph < 0.1 {
                *v = 5.0;
            }
            if Some(k) == double && (0.3..0.35).contains(&ph) {
                *v = 5.0;
            }
        }
        x
    }

    #[test]
    fn a_missing_and_a_doubled_pulse_are_repaired() {
        let fs = 10_000.0;
        let x = train(fs, 40_000, 0.02, Some(50), Some(120));
        let o = TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        };
        let p = speed_profile("tach", &x, fs, &o).unwrap();
        assert_eq!(
            p.repairs,
            PulseRepairs {
                missing: 1,
                doubled: 1
            }
        );
        let t0 = p.times_s[0];
        for (t, a) in p.times_s.iter().zip(&p.angles_rad) {
            // Edges of a square train at 10 kHz sit within a sample and a half of k·T.
            assert!((t - t0 - a / (2.0 * PI) * 0.02).abs() < 1.5 / fs, "{t} {a}");
        }
    }

    /// A pulse of 1 % of the period (under the 2 % the percentiles see: before, "the channel
    /// is flat (0 to 0)") gives every edge within 1.5 samples; a lone spike on a flat channel
    /// is still refused.
    #[test]
    fn a_short_pulse_is_read_and_a_lone_spike_is_not() {
        let fs = 10_000.0;
        let x: Vec<f64> = (0..40_000)
            .map(|i| {
                let ph = (i as f64 / fs / 0.02).fract();
                if ph < 0.01 {
                    5.0
                } else {
                    0.01 * ((i * 7919) % 13) as f64
                }
            })
            .collect();
        let o = TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        };
        let p = speed_profile("tach", &x, fs, &o).unwrap();
        assert_eq!(p.times_s.len(), 199, "{:?}", p.repairs);
        let t0 = p.times_s[0];
        for (t, a) in p.times_s.iter().zip(&p.angles_rad) {
            assert!((t - t0 - a / (2.0 * PI) * 0.02).abs() < 1.5 / fs, "{t} {a}");
        }
        let mut spike = vec![0.0; 40_000];
        spike[1234] = 5.0;
        assert!(speed_profile("tach", &spike, fs, &o).is_err());
    }

    #[test]
    fn noise_alone_is_refused() {
        let mut state = 12345u64;
        let x: Vec<f64> = (0..5000)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        let o = TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        };
        let e = match speed_profile("tach", &x, 1000.0, &o) {
            Ok(_) => panic!("white noise gave a speed profile"),
            Err(e) => e.to_string(),
        };
        assert!(e.contains("tachometer channel `tach`: unusable"), "{e}");
        let flat = vec![1.0; 100];
        assert!(speed_profile("tach", &flat, 1000.0, &o).is_err());
    }
}
