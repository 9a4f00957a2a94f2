//! Resonances shown by the phase of the 1× response where its amplitude has no peak that
//! stands out of the noise: a well-damped mode beside a lightly damped one adds a turn of the
//! phasor (its lag rises by up to 90° through it) to a nearly flat amplitude.
//!
//! The lag rate dφ/dN is the slope of a weighted straight line through the lag within
//! ± [`FIT_PCT`] of each speed (weights a²/σ², the inverse variance of a point's lag); a
//! resonance is a local maximum of it standing at least [`TURN_Z`] standard errors above the
//! slowest rise on either side within ± [`SIDE_PCT`]. The speed where the lag rises fastest is
//! the natural frequency of a circle fit (Ewins, *Modal Testing*, 2000, §4.3: the sweep rate
//! along the modal circle peaks at the natural frequency), not an amplitude peak.

use super::critical::{interp, CriticalOptions};

/// Half-width of the line fitted for the lag rate, % of speed.
pub(crate) const FIT_PCT: f64 = 3.0;
/// How far either side the slowest rise is looked for, % of speed.
const SIDE_PCT: f64 = 15.0;
/// Significance of a phase turn, standard errors (of the rate's rise above the slower side's
/// minimum, and of the rate itself). Over 600 simulated tracks at 20 and 40 dB
/// (tests/runup_order_tracking.rs's cases, 60 seeds) noise peaks reached 4.3 and the 8 %
/// mode beside a 2 % one stood 20 or more: 8 sits between.
const TURN_Z: f64 = 8.0;
/// A point's phase is trusted for this only where its smoothed amplitude is this many
/// standard errors (about 6° of phase noise at most).
const AMPLITUDE_Z: f64 = 10.0;

/// A phase turn found: the index of the speed where the lag rises fastest, the rate there
/// (degrees per rpm), its significance and a half-width of its top (rpm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PhaseTurn {
    pub index: usize,
    pub rate_deg_per_rpm: f64,
    pub z: f64,
    pub top_half_width_rpm: f64,
}

/// The phase turns in points sorted by speed: `lags` the unwrapped lags of the smoothed
/// phasors and the largest slow error of each the tachometer leaves (degrees), `amp` their
/// amplitudes, `sigma` the raw phasors' noise per component. A turn must stand out of the
/// noise after the most the tachometer's error can tilt the rates compared (a bounded error,
/// not a random one: it is taken off, then the rest is tested).
pub(crate) fn phase_turns(
    speed: &[f64],
    (lags, floor): (&[f64], &[f64]),
    amp: &[f64],
    sigma: f64,
) -> Vec<PhaseTurn> {
    let n = speed.len();
    let fits: Vec<Option<(f64, f64, f64)>> = (0..n)
        .map(|i| lag_rate(speed, (lags, floor), amp, sigma, i))
        .collect();
    let rates: Vec<Option<(f64, f64)>> = fits.iter().map(|f| f.map(|(r, se, _)| (r, se))).collect();
    let tilt = |j: usize| fits[j].map_or(0.0, |f| f.2);
    let mut out = Vec::new();
    for i in 0..n {
        let Some((r, se)) = rates[i] else { continue };
        let near = |pct: f64| {
            let h = speed[i] * pct / 100.0;
            let lo = speed.partition_point(|&s| s < speed[i] - h);
            let hi = speed.partition_point(|&s| s <= speed[i] + h);
            (lo, hi)
        };
        let (lo, hi) = near(FIT_PCT);
        let top = (lo..hi).all(|j| rates[j].is_none_or(|(q, _)| q < r || (q == r && j >= i)));
        if !top || (r - tilt(i)) / se < TURN_Z || amp[i] < AMPLITUDE_Z * sigma {
            continue;
        }
        let (lo, hi) = near(SIDE_PCT);
        let slowest = |range: std::ops::Range<usize>| {
            range
                .filter_map(|j| rates[j].map(|q| (q.0, q.1, tilt(j))))
                .min_by(|a, b| a.0.total_cmp(&b.0))
        };
        let (Some(left), Some(right)) = (slowest(lo..i), slowest(i + 1..hi)) else {
            continue;
        };
        let side = if left.0 > right.0 { left } else { right };
        let z = (r - side.0 - tilt(i) - side.2) / se.hypot(side.1);
        if z >= TURN_Z {
            out.push(PhaseTurn {
                index: i,
                rate_deg_per_rpm: r,
                z,
                top_half_width_rpm: top_half_width(speed, &rates, i, 2.0 * se),
            });
        }
    }
    out
}

/// The lag's rate at point `i` (degrees per rpm), its standard error, and the most the lags'
/// bounded errors `floor` can tilt it (Σ w_j|x_j − x̄|·floor_j / Σ w_j(x_j − x̄)², the
/// weighted line's slope for errors of those sizes and the worst signs), or `None` where the
/// fit's span would leave the data.
fn lag_rate(
    speed: &[f64],
    (lags, floor): (&[f64], &[f64]),
    amp: &[f64],
    sigma: f64,
    i: usize,
) -> Option<(f64, f64, f64)> {
    let h = speed[i] * FIT_PCT / 100.0;
    if speed[i] - h < speed[0] || speed[i] + h > speed[speed.len() - 1] {
        return None;
    }
    let lo = speed.partition_point(|&s| s < speed[i] - h);
    let hi = speed.partition_point(|&s| s <= speed[i] + h);
    // A raw point's lag has variance (σ/a)²; the smoothed phasors' errors are correlated over
    // the smoothing, which leaves a slope's variance over many smoothing lengths that of the raw
    // points (σ²/Σwx², with the raw weights).
    let w: Vec<f64> = (lo..hi).map(|j| (amp[j] / sigma).powi(2)).collect();
    let sw: f64 = w.iter().sum();
    let xm = (lo..hi).zip(&w).map(|(j, w)| w * speed[j]).sum::<f64>() / sw;
    let ym = (lo..hi).zip(&w).map(|(j, w)| w * lags[j]).sum::<f64>() / sw;
    let sxx: f64 = (lo..hi)
        .zip(&w)
        .map(|(j, w)| w * (speed[j] - xm).powi(2))
        .sum();
    let sxy: f64 = (lo..hi)
        .zip(&w)
        .map(|(j, w)| w * (speed[j] - xm) * (lags[j] - ym))
        .sum();
    if !(sxx > 0.0) {
        return None;
    }
    let tilt: f64 = (lo..hi)
        .zip(&w)
        .map(|(j, w)| w * (speed[j] - xm).abs() * floor[j])
        .sum::<f64>()
        / sxx;
    Some((sxy / sxx, (1.0 / sxx).sqrt().to_degrees(), tilt))
}

/// Half the span of speeds around `i` whose lag rate is within `tol` of its peak, rpm.
fn top_half_width(speed: &[f64], rates: &[Option<(f64, f64)>], i: usize, tol: f64) -> f64 {
    let r = rates[i].map_or(0.0, |q| q.0);
    let within = |j: usize| rates[j].is_some_and(|(q, _)| q >= r - tol);
    let (mut a, mut b) = (i, i);
    while a > 0 && within(a - 1) {
        a -= 1;
    }
    while b + 1 < speed.len() && within(b + 1) {
        b += 1;
    }
    0.5 * (speed[b] - speed[a])
}

/// Significance of the phase-lag rise through an amplitude peak, standard errors, for it to
/// count as a critical. A resonance turns the lag by 90° between its half-power points (45°
/// from the peak to one of them), which on the tests' 20 dB coast-downs stands 20 or more
/// standard errors; noise bumps on a flank, whose amplitude falls to 1/√2 by the flank's own
/// slope, turn it by the noise only (within 2 standard errors over 600 simulated tracks).
pub(crate) const PHASE_RISE_Z: f64 = 5.0;

/// The largest slow error of each point's lag the tachometer leaves, degrees:
/// order·360°·`tach_time_error_s`·(rev/s).
pub(crate) fn lag_floor_deg(order: f64, speed: &[f64], options: &CriticalOptions) -> Vec<f64> {
    speed
        .iter()
        .map(|s| order.abs() * 360.0 * options.tach_time_error_s * s / 60.0)
        .collect()
}

/// The rise of the lag from N₁ (or the peak, without N₁) to N₂ (or the peak), less what the
/// tachometer's slow error (`lags.1`, degrees per point) can make of it at both ends, over its
/// standard error (σ/a per point in radians, from the smoothed amplitudes there).
pub(crate) fn phase_rise_z(
    speed: &[f64],
    amp: &[f64],
    (lags, floor): (&[f64], &[f64]),
    i: usize,
    hp: [Option<(f64, f64)>; 2],
    sigma_smooth: f64,
) -> f64 {
    let lo = hp[0].map_or(speed[i], |h| h.0);
    let hi = hp[1].map_or(speed[i], |h| h.0);
    let slack = interp(speed, floor, lo) + interp(speed, floor, hi);
    let rise = interp(speed, lags, hi) - interp(speed, lags, lo) - slack;
    let se = (sigma_smooth / interp(speed, amp, lo))
        .hypot(sigma_smooth / interp(speed, amp, hi))
        .to_degrees();
    rise / se
}
