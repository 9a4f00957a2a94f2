//! The shaft angle from an rpm channel: the signal smoothed to the speed resolution its own
//! noise allows, then integrated; the noise that remains stated (the speed's per point, and the
//! wander of the integrated angle that an rpm signal's phases carry).

use super::error::OrderError;
use super::profile::{PulseRepairs, SpeedProfile};
use std::f64::consts::PI;

/// The noise of an rpm channel and what it leaves in the profile.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RpmNoise {
    /// The signal's white-noise standard deviation per sample, rpm (from second differences
    /// of consecutive samples: √6 σ for white noise, the speed's own change negligible).
    pub sample_sd_rpm: f64,
    /// Span of the local quadratic the signal is smoothed with, s (1/fs: none).
    pub smoothing_s: f64,
    /// The smoothed speed's standard deviation, rpm: 1.5 σ/√(samples in the span) (the
    /// centre of a least-squares quadratic over n points has variance ≈ 9σ²/(4n)).
    pub speed_sd_rpm: f64,
    /// Standard deviation of the integrated angle's wander over a span T, per √T: rad/√s,
    /// σ_ω/√fs (the integral of white noise is a random walk); phases of an rpm-signal
    /// profile drift by this against the truth, which no smoothing removes at spans longer
    /// than the smoothing's.
    pub angle_walk_rad_per_sqrt_s: f64,
}

/// Relative speed resolution the smoothing aims at (1/200 of a 2 % critical's half-power
/// band, as the square-pulse edge fit does).
const TARGET: f64 = 2e-4;
/// Samples averaged into one bin before the quadratic (exact means; keeps the fit cheap).
const BIN: usize = 16;
/// Longest smoothing span as a share of the record: the quadratic must follow the speed law.
const MAX_SPAN_SHARE: f64 = 0.1;

/// θ(t) from an rpm channel: white noise estimated from second differences, the signal
/// smoothed by a local quadratic (Savitzky–Golay, slid inward at the ends) over the span that
/// brings the speed's noise to [`TARGET`] of the median speed (at most [`MAX_SPAN_SHARE`] of
/// the record), then integrated by the trapezoidal rule, sampled every 1/8 revolution.
pub(super) fn from_rpm(name: &str, samples: &[f64], fs: f64) -> Result<SpeedProfile, OrderError> {
    if let Some((i, v)) = samples
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite() || **v < 0.0)
    {
        return Err(OrderError::tach(
            name,
            format!("sample {i} is {v} rpm; expected a speed >= 0"),
        ));
    }
    let (smooth, noise) = smoothed(samples, fs);
    let step = 2.0 * PI / 8.0;
    let (mut theta, mut next) = (0.0_f64, 0.0_f64);
    let (mut times, mut angles) = (Vec::new(), Vec::new());
    for i in 1..smooth.len() {
        let (w0, w1) = (smooth[i - 1] * PI / 30.0, smooth[i] * PI / 30.0);
        let dth = 0.5 * (w0 + w1) / fs;
        while next <= theta + dth && dth > 0.0 {
            // The angle grows almost linearly within one sample (the speed changes little
            // over 1/fs), so the crossing is placed by linear interpolation of θ.
            let frac = (next - theta) / dth;
            times.push((i as f64 - 1.0 + frac) / fs);
            angles.push(next);
            next += step;
        }
        theta += dth;
    }
    if times.len() < 3 * 8 {
        return Err(OrderError::tach(
            name,
            format!(
                "the rpm signal covers {:.2} revolutions; at least 3 expected",
                theta / (2.0 * PI)
            ),
        ));
    }
    let mut p = SpeedProfile::new(times, angles, false, PulseRepairs::default());
    p.rpm_noise = Some(noise);
    Ok(p)
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let k = v.len() / 2;
    *v.select_nth_unstable_by(k, f64::total_cmp).1
}

/// The smoothed signal (one value per sample) and its noise.
fn smoothed(x: &[f64], fs: f64) -> (Vec<f64>, RpmNoise) {
    // |Δ²x| of white noise is normal with sd √6 σ: its median is 0.6745 √6 σ.
    let d2: Vec<f64> = x
        .windows(3)
        .map(|w| (w[0] - 2.0 * w[1] + w[2]).abs())
        .collect();
    let sigma = median(d2) / (0.6745 * 6f64.sqrt());
    let level = median(x.iter().copied().filter(|&v| v > 0.0).collect());
    let wanted = (1.5 * sigma / (TARGET * level.max(1e-300))).powi(2);
    let cap = MAX_SPAN_SHARE * x.len() as f64;
    let span = wanted.min(cap).max(1.0);
    let half_bins = (span / (2.0 * BIN as f64)).round() as usize;
    let walk = sigma * PI / 30.0 / fs.sqrt();
    if half_bins < 2 {
        let noise = RpmNoise {
            sample_sd_rpm: sigma,
            smoothing_s: 1.0 / fs,
            speed_sd_rpm: sigma,
            angle_walk_rad_per_sqrt_s: walk,
        };
        return (x.to_vec(), noise);
    }
    let bins: Vec<f64> = x
        .chunks(BIN)
        .map(|c| c.iter().sum::<f64>() / c.len() as f64)
        .collect();
    let centres: Vec<f64> = (0..bins.len())
        .map(|k| (k * BIN) as f64 + 0.5 * (x.len().min((k + 1) * BIN) - k * BIN) as f64 - 0.5)
        .collect();
    let fitted: Vec<f64> = (0..bins.len())
        .map(|k| local_quadratic(&centres, &bins, k, half_bins))
        .collect();
    let out: Vec<f64> = (0..x.len())
        .map(|i| {
            let u = i as f64;
            let k = centres
                .partition_point(|&c| c < u)
                .clamp(1, centres.len().max(2) - 1);
            if centres.len() < 2 {
                return fitted[0];
            }
            let f = (u - centres[k - 1]) / (centres[k] - centres[k - 1]);
            fitted[k - 1] + f * (fitted[k] - fitted[k - 1])
        })
        .collect();
    let n = (2 * half_bins + 1) * BIN;
    let noise = RpmNoise {
        sample_sd_rpm: sigma,
        smoothing_s: n as f64 / fs,
        speed_sd_rpm: 1.5 * sigma / (n as f64).sqrt(),
        angle_walk_rad_per_sqrt_s: walk,
    };
    (out, noise)
}

/// The value at `xs[k]` of the least-squares quadratic through the `2h + 1` points around
/// it (the window slid inward at the ends).
fn local_quadratic(xs: &[f64], ys: &[f64], k: usize, h: usize) -> f64 {
    let n = xs.len();
    let w = (2 * h + 1).min(n);
    let a = k.saturating_sub(h).min(n - w);
    let x0 = xs[k];
    let (mut s, mut b) = ([0.0f64; 5], [0.0f64; 3]);
    for j in a..a + w {
        let u = (xs[j] - x0) / (h as f64 * BIN as f64);
        let mut p = 1.0;
        for (q, v) in s.iter_mut().enumerate() {
            *v += p;
            if q < 3 {
                b[q] += p * ys[j];
            }
            p *= u;
        }
    }
    let m = nalgebra::Matrix3::new(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
    match m.try_inverse() {
        Some(inv) => (inv * nalgebra::Vector3::new(b[0], b[1], b[2]))[0],
        None => ys[k],
    }
}

/// Significance, in standard deviations of the angle's wander over the same time, of the lag
/// change through a critical on an rpm-signal profile: the phase evidence of a critical (the
/// lag's turn between the half-power points, or across ± 3 % of speed for one found without
/// an AF) must exceed the drift the integrated angle has over that time. A resonance turns
/// the lag by 45–90° there; the trial's noisy rpm channel (1 % of the top speed per sample)
/// drifts 3° per √s, and its phantom phase turns were 1.9 and 2.9 times that.
const WANDER_Z: f64 = 5.0;

/// The criticals of an rpm-signal profile with the speed's noise propagated into their
/// standard errors (the speed se √(se² + σ_N²), the AF's with √2 σ_N on the band), those
/// whose phase evidence does not stand [`WANDER_Z`] times above the angle's wander dropped,
/// and a note for each dropped.
pub(super) fn with_rpm_noise(
    criticals: Vec<super::critical::MeasuredCritical>,
    track: &super::track::OrderTrack,
    noise: &RpmNoise,
) -> (Vec<super::critical::MeasuredCritical>, Vec<String>) {
    let sd = noise.speed_sd_rpm;
    let mut notes = Vec::new();
    let mut kept = Vec::new();
    for mut c in criticals {
        let Some(k) = track
            .orders
            .iter()
            .position(|&n| (n - c.order).abs() < 1e-9)
        else {
            kept.push(c);
            continue;
        };
        let w = 0.03 * c.speed_rpm;
        let (lo, hi) = match c.half_power_rpm {
            [Some(a), Some(b)] => (a, b),
            _ => (c.speed_rpm - w, c.speed_rpm + w),
        };
        let (turn, secs) = lag_change(track, k, lo, hi);
        let turn = c.phase_change_deg.unwrap_or(turn).abs();
        let wander = (noise.angle_walk_rad_per_sqrt_s * secs.sqrt()).to_degrees();
        if turn < WANDER_Z * wander {
            notes.push(format!(
                "the {}× critical at {:.0} rpm is not listed: its phase lag turns by {turn:.1}° over {secs:.2} s, {:.1} times the {wander:.1}° that the angle integrated from this rpm signal (noise {:.1} rpm per sample) drifts over that time; a critical must turn it {WANDER_Z} times that",
                c.order,
                c.speed_rpm,
                turn / wander.max(1e-300),
                noise.sample_sd_rpm
            ));
            continue;
        }
        c.speed_se_rpm = c.speed_se_rpm.hypot(sd);
        if let (Some(af), Some(se), [Some(a), Some(b)]) = (
            c.amplification_factor,
            c.amplification_factor_se,
            c.half_power_rpm,
        ) {
            c.amplification_factor_se = Some(se.hypot(af * 2f64.sqrt() * sd / (b - a)));
        }
        kept.push(c);
    }
    (kept, notes)
}

/// The change of order `k`'s lag (degrees, unwrapped along speed) from speed `lo` to `hi`,
/// and the time the track takes between them, s.
fn lag_change(track: &super::track::OrderTrack, k: usize, lo: f64, hi: f64) -> (f64, f64) {
    let mut pts: Vec<(f64, f64, f64)> = track
        .points
        .iter()
        .filter(|p| (lo..=hi).contains(&p.speed_rpm))
        .map(|p| (p.speed_rpm, p.time_s, -p.phasors[k].arg().to_degrees()))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    if pts.len() < 2 {
        return (0.0, 0.0);
    }
    let mut lag = pts[0].2;
    for w in pts.windows(2) {
        lag += ((w[1].2 - w[0].2 + 180.0).rem_euclid(360.0)) - 180.0;
    }
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    (lag - first.2, (last.1 - first.1).abs())
}
