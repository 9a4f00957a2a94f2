//! Sub-sample timing for a tachometer whose edges carry none: a pulse with vertical edges
//! jumps from its low to its high level between two samples, so threshold interpolation puts
//! every edge at the same fraction of a sample and the edge time is known only to ±½ sample
//! (a uniform error of standard deviation 1/(fs√12)). Each revolution's period then carries
//! up to a sample of error (0.7 % of the speed at 2000 rpm and 5120 Hz), which smears the
//! Bode curve along the speed axis and the order phasors.
//!
//! The shaft's angle is smooth over many revolutions, so the edge times are smoothed against
//! the pulse count by a local quadratic least-squares fit (Savitzky & Golay 1964, "Smoothing
//! and differentiation of data by simplified least squares procedures", Anal. Chem. 36; here
//! on the pulse count, whose steps are uneven where a missing pulse was bridged): at each edge
//! the fit over the pulses within ±m of it gives the edge time and dt/dθ.
//!
//! The quantisation error is not white: while the period stays near a whole number of samples
//! it is a slow sawtooth, whose one-sample jump inside a window tilts the fitted slope by at
//! most 1.5/(2m + 1) samples per pitch (the least-squares slope of a unit step at the
//! window's centre; at the first and last m edges, where the window cannot be centred and the
//! slope is taken at its side, 4/(2m + 1)). That is the stated resolution: the speed is known
//! to 1.5/((2m + 1) N)
//! at N samples per pulse pitch (N at the record's fastest speed), and the half-width m is
//! the smallest that brings it to 2e-4 (1/200 of a 2 % critical's half-power band). The bias
//! of a quadratic over ±m pulses grows as m⁴ t''''(θ): where the median absolute residual of
//! the fits exceeds twice the quantisation's own (¼ sample), the speed changes faster than a
//! quadratic follows over that window, and m is halved (down to 2, the resolution stated
//! with it).

/// Worst-case relative speed error from the quantisation that the window is chosen for.
const TARGET_SPEED_ERROR: f64 = 2e-4;
/// Smallest and largest half-width, pulses.
const MIN_HALF_WIDTH: usize = 2;
const MAX_HALF_WIDTH: usize = 200;

/// The smoothing applied to a tachometer's edge times.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EdgeFit {
    /// The narrowest and widest half-width used, pulses each side of an edge.
    pub half_width_pulses: (usize, usize),
    /// The largest relative speed error the edges' quantisation leaves after the fit away
    /// from the record's ends, 1.5/((2m + 1) N) at the edge's N samples per pitch (2e-4
    /// unless the bias check narrowed a window).
    pub speed_error_relative: f64,
    /// Edges whose window the bias check narrowed (the speed changing faster than a quadratic
    /// follows over the window the resolution asked for).
    pub narrowed: usize,
    /// The largest relative speed error the quantisation leaves at the record's first and
    /// last edges, whose windows are narrowed to stay centred (1.5/((2m + 1) N) at their own
    /// m, 4/((2m + 1) N) at the two outermost, whose window of ±2 slides inward).
    pub end_speed_error_relative: f64,
    /// Revolutions at each end of the record over which the windows are narrower than
    /// inside (where `end_speed_error_relative` applies).
    pub end_revolutions: f64,
    /// The largest error the quantisation (±½ sample per edge) can leave in an order-1 phase
    /// over those revolutions, degrees: ½ Σ|w_j| samples of edge time, w the fit's weights
    /// of the edge times for the edge's own time, over the samples per revolution there. A
    /// window of ±2 pulses gives up to 0.67 sample (2.8° at 3600 rpm and 5120 Hz): the first
    /// and last few revolutions of a square keyphasor carry no more than that.
    pub end_phase_error_deg: f64,
    /// The largest error the quantisation can leave in any fitted edge time, samples: ½ Σ|w_j|
    /// over every edge (0.69 at most for a centred window, up to 0.73 at the outermost edges).
    /// The fit's errors are smooth over many revolutions, so the phasor noise (from second
    /// differences of consecutive points) does not see them: an order-n phase carries up to
    /// n × 360° × this × (rev/s)/fs of slow error, which the critical search must stand out of.
    pub edge_time_error_samples: f64,
    /// The edges' random scatter about a smooth t(θ) beyond the quantisation's (a pickup's
    /// jitter, noise on the pulse), standard deviation in samples, from the third differences
    /// of the edge times (median |Δ³t| / (0.6745 √20), which the speed's own change and a slow
    /// quantisation sawtooth leave near zero; less 0.35 sample in quadrature, the
    /// quantisation's own on that scale where it scatters as white). Where it is there, the window is not narrowed for it (the
    /// bias check allows it), and 3 of its standard errors through the fit are added to the
    /// stated speed resolution and edge time error.
    pub edge_jitter_samples: f64,
}

/// Smoothed edge times and dt/d(count) (s per pulse pitch) at each edge, for edges `times`
/// at pulse counts `counts` (increasing; steps of 1, or more across a bridged missing pulse),
/// sampled at `fs`. `None` when there are too few pulses for the smallest window.
pub(crate) fn fit_edges(
    times: &[f64],
    counts: &[f64],
    fs: f64,
    pulses_per_rev: usize,
) -> Option<(Vec<f64>, Vec<f64>, EdgeFit)> {
    let n = times.len();
    let span = counts[n - 1] - counts[0];
    if n < 2 * MIN_HALF_WIDTH + 1 || span < (4 * MIN_HALF_WIDTH) as f64 {
        return None;
    }
    let limit = ((span / 4.0).floor() as usize).clamp(MIN_HALF_WIDTH, MAX_HALF_WIDTH);
    let (mut out_t, mut out_s) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut fit = EdgeFit {
        half_width_pulses: (usize::MAX, 0),
        speed_error_relative: 0.0,
        narrowed: 0,
        end_speed_error_relative: 0.0,
        end_revolutions: 0.0,
        end_phase_error_deg: 0.0,
        edge_time_error_samples: 0.0,
        edge_jitter_samples: edge_jitter_s(times, counts, 1.0 / fs) * fs,
    };
    let jitter = fit.edge_jitter_samples;
    // Quantisation alone leaves residuals within ±½ sample; jitter adds its own scatter.
    let allowed_rms = (0.5 / fs).hypot(1.5 * jitter / fs);
    let mut end_pulses: f64 = 0.0;
    for i in 0..n {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        let samples_per_pulse = (times[b] - times[a]) / (counts[b] - counts[a]) * fs;
        let wanted = (1.5 / (TARGET_SPEED_ERROR * samples_per_pulse) - 1.0) / 2.0;
        let mut m = (wanted.ceil().max(0.0) as usize).clamp(MIN_HALF_WIDTH, limit);
        // Near the record's ends the window is narrowed to stay centred on the edge: a window
        // slid inward puts the edge at its side, where a quadratic's bias (the cubic term of
        // t(θ), largest where the speed changes fastest: at an exponential coast-down's
        // start) set the edge times off by up to 0.7 sample, 3° of phase at 3600 rpm.
        let room = (counts[i] - counts[0]).min(counts[n - 1] - counts[i]);
        let centred = (room.floor().max(0.0) as usize).max(MIN_HALF_WIDTH);
        let at_end = centred < m;
        m = m.min(centred);
        let first_m = m;
        // Each pass halves m: at most log2(MAX_HALF_WIDTH) passes. An RMS above what
        // quantisation and jitter leave is the fit's bias.
        let (t, slope) = loop {
            let (t, slope, rms) = fit_one(times, counts, i, m);
            if rms <= allowed_rms || m == MIN_HALF_WIDTH {
                break (t, slope);
            }
            m = (m / 2).max(MIN_HALF_WIDTH);
        };
        if m < first_m {
            fit.narrowed += 1;
        }
        let (lo, hi) = fit.half_width_pulses;
        fit.half_width_pulses = (lo.min(m), hi.max(m));
        let slid = room < m as f64;
        let mf = m as f64;
        // The jitter's share: 3 standard errors of the fit's slope, σ/√(Σk²), and of its value.
        let slope_jitter = 3.0 * jitter * (3.0 / (mf * (mf + 1.0) * (2.0 * mf + 1.0))).sqrt();
        let time_jitter = 3.0 * jitter * centre_weight(m).sqrt();
        let e =
            (if slid { 4.0 } else { 1.5 } / (2.0 * mf + 1.0) + slope_jitter) / samples_per_pulse;
        let time_error = if at_end {
            fit.end_speed_error_relative = fit.end_speed_error_relative.max(e);
            end_pulses = end_pulses.max(room);
            let per_rev = samples_per_pulse * pulses_per_rev.max(1) as f64;
            let q = 0.5 * time_weights_l1(counts, i, m) + time_jitter;
            fit.end_phase_error_deg = fit.end_phase_error_deg.max(360.0 * q / per_rev);
            q
        } else {
            fit.speed_error_relative = fit.speed_error_relative.max(e);
            0.5 * centred_weights_l1(m) + time_jitter
        };
        fit.edge_time_error_samples = fit.edge_time_error_samples.max(time_error);
        out_t.push(t);
        out_s.push(slope);
    }
    fit.end_revolutions = end_pulses / pulses_per_rev.max(1) as f64;
    Some((out_t, out_s, fit))
}

/// Edge `i`'s local fit over ±m pulses (the window slid inward at the record's ends so that
/// it spans 2m pitches throughout): its time, dt/d(count), and the window's residual RMS.
fn fit_one(times: &[f64], counts: &[f64], i: usize, m: usize) -> (f64, f64, f64) {
    let (w, c) = (m as f64, counts[i]);
    let (first, last) = (counts[0], counts[counts.len() - 1]);
    let from = (c - w).min(last - 2.0 * w).max(first);
    let lo = counts.partition_point(|&x| x < from - 1e-9);
    let hi = counts.partition_point(|&x| x <= from + 2.0 * w + 1e-9);
    let (y, x) = (&times[lo..hi], &counts[lo..hi]);
    let q = local_quadratic(y, x, times[i]);
    let ss: f64 = y
        .iter()
        .zip(x)
        .map(|(&yj, &xj)| (yj - q.value(xj)).powi(2))
        .sum();
    (q.value(c), q.slope(c), (ss / y.len() as f64).sqrt())
}

/// Σ|w_j| of the weights by which edge `i`'s fitted time over ±m pulses depends on the edge
/// times of its window (the fit is linear in them): unit edge times fitted one by one.
fn time_weights_l1(counts: &[f64], i: usize, m: usize) -> f64 {
    let zero = vec![0.0; counts.len()];
    let (w, c) = (m as f64, counts[i]);
    let (first, last) = (counts[0], counts[counts.len() - 1]);
    let from = (c - w).min(last - 2.0 * w).max(first);
    let lo = counts.partition_point(|&x| x < from - 1e-9);
    let hi = counts.partition_point(|&x| x <= from + 2.0 * w + 1e-9);
    (lo..hi)
        .map(|j| {
            let mut y = zero[lo..hi].to_vec();
            y[j - lo] = 1.0;
            local_quadratic(&y, &counts[lo..hi], 0.0).value(c).abs()
        })
        .sum()
}

/// The edges' random scatter beyond the quantisation's, s: median |Δ³t| over runs of four
/// edges one pulse apart, over 0.6745 √20 (Δ³ of white noise has variance 20σ²; a quadratic
/// t(θ) has none, and a slow quantisation sawtooth gives mostly zeros), less the white
/// quantisation's 0.35 sample in quadrature. 0 with fewer than 8 such runs.
fn edge_jitter_s(times: &[f64], counts: &[f64], fs_inv: f64) -> f64 {
    let mut d: Vec<f64> = (0..times.len().saturating_sub(3))
        .filter(|&k| (counts[k + 3] - counts[k] - 3.0).abs() < 1e-9)
        .map(|k| (times[k + 3] - 3.0 * times[k + 2] + 3.0 * times[k + 1] - times[k]).abs())
        .collect();
    if d.len() < 8 {
        return 0.0;
    }
    let mid = d.len() / 2;
    let med = *d.select_nth_unstable_by(mid, f64::total_cmp).1;
    let sd = med / (0.6745 * 20f64.sqrt());
    // Where the period's fraction of a sample changes from pulse to pulse the quantisation
    // itself scatters as white, uniform over a sample (already in the bound): only what
    // exceeds it is jitter. Its Δ³ (four uniforms, lighter-tailed than a normal) reads up to
    // 0.33 sample on this scale (0.32 on the unit test's quantised edges, 0.33 on a 2-pulse
    // wheel), not 1/√12 = 0.29: 0.35 sample is taken off in quadrature.
    let q = 0.35 * fs_inv;
    (sd * sd - q * q).max(0.0).sqrt()
}

/// The centre weight of the centred quadratic smoother over ±m, w₀ = 3(3m² + 3m − 1)/((4m² −
/// 1)(2m + 3)), which is also Σw_k² (the smoother is a projection): the variance of the
/// fitted edge time per unit variance of white edge noise.
fn centre_weight(m: usize) -> f64 {
    let m = m as f64;
    3.0 * (3.0 * m * m + 3.0 * m - 1.0) / ((4.0 * m * m - 1.0) * (2.0 * m + 3.0))
}

/// Σ|w_k| of the centred quadratic smoothing weights over ±m evenly spaced pulses,
/// w_k = 3(3m² + 3m − 1 − 5k²)/((4m² − 1)(2m + 3)) (Savitzky & Golay 1964): 1.343 at m = 2,
/// 1.381 at 3, 1.324 for large m. (A window across a bridged missing pulse is uneven; its
/// weights differ from these by a pulse's share, O(1/m).)
fn centred_weights_l1(m: usize) -> f64 {
    let m = m as f64;
    let d = (4.0 * m * m - 1.0) * (2.0 * m + 3.0);
    let k_max = m as i64;
    (-k_max..=k_max)
        .map(|k| (3.0 * (3.0 * m * m + 3.0 * m - 1.0 - 5.0 * (k * k) as f64) / d).abs())
        .sum()
}

/// A quadratic in the centred, scaled abscissa, offset by `y0`.
struct Quadratic {
    centre: f64,
    scale: f64,
    y0: f64,
    c: [f64; 3],
}

impl Quadratic {
    fn value(&self, x: f64) -> f64 {
        let u = (x - self.centre) / self.scale;
        self.y0 + self.c[0] + (self.c[1] + self.c[2] * u) * u
    }

    fn slope(&self, x: f64) -> f64 {
        let u = (x - self.centre) / self.scale;
        (self.c[1] + 2.0 * self.c[2] * u) / self.scale
    }
}

/// The least-squares quadratic through (x, y). The abscissae are
/// centred on the window and scaled to [−1, 1], and `y0` (the edge's own time) subtracted, so
/// that the normal equations stay well conditioned at the window's side.
fn local_quadratic(y: &[f64], x: &[f64], y0: f64) -> Quadratic {
    let (x_lo, x_hi) = (x[0], x[x.len() - 1]);
    let (centre, scale) = (0.5 * (x_lo + x_hi), 0.5 * (x_hi - x_lo));
    let mut s = [0.0_f64; 5];
    let mut r = [0.0_f64; 3];
    for (&yj, &xj) in y.iter().zip(x) {
        let u = (xj - centre) / scale;
        let v = yj - y0;
        let mut p = 1.0;
        for (k, sk) in s.iter_mut().enumerate() {
            *sk += p;
            if k < 3 {
                r[k] += p * v;
            }
            p *= u;
        }
    }
    // Solve [[s0 s1 s2][s1 s2 s3][s2 s3 s4]] c = r by Cramer's rule (3 × 3, positive definite
    // for 3 or more distinct abscissae, which every window of 2m + 1 ≥ 5 pitches has).
    let det3 = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let mat = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
    let d = det3(mat);
    let coef = |col: usize| {
        let mut m = mat;
        for k in 0..3 {
            m[k][col] = r[k];
        }
        det3(m) / d
    };
    Quadratic {
        centre,
        scale,
        y0,
        c: [coef(0), coef(1), coef(2)],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantised_edges_of_a_decelerating_shaft_give_its_speed_to_the_stated_resolution() {
        // t(k) of a speed falling linearly from 50 to 30 rev/s over 2000 revolutions, edges
        // rounded down to a 5120 Hz sample grid (plus the half sample threshold interpolation
        // adds to a vertical edge).
        let fs = 5120.0;
        let (f0, f1, revs) = (50.0_f64, 30.0_f64, 2000.0_f64);
        let alpha = (f1 * f1 - f0 * f0) / (2.0 * revs);
        let t_of = |k: f64| (-f0 + (f0 * f0 + 2.0 * alpha * k).sqrt()) / alpha;
        let mut counts: Vec<f64> = (0..2000).map(f64::from).collect();
        counts.remove(37);
        let times: Vec<f64> = counts
            .iter()
            .map(|&k| ((t_of(k) * fs).floor() + 0.5) / fs)
            .collect();
        let (t, s, fit) = fit_edges(&times, &counts, fs, 1).unwrap();
        let mut worst: f64 = 0.0;
        let m = fit.half_width_pulses.1;
        for (i, ((&k, &tk), &sk)) in counts.iter().zip(&t).zip(&s).enumerate() {
            let f_true = (f0 * f0 + 2.0 * alpha * k).sqrt();
            let e = (1.0 / (sk * f_true) - 1.0).abs();
            if i < m || i + m >= counts.len() {
                assert!(e < fit.end_speed_error_relative, "{k}: {e} {fit:?}");
            } else {
                worst = worst.max(e);
            }
            assert!((tk - t_of(k)).abs() < 0.5 / fs, "{k}");
        }
        // The stated worst case holds at every edge (the raw edges' is 1/102, a sample in the
        // 102 of the fastest revolution).
        assert!(worst < fit.speed_error_relative, "{worst} {fit:?}");
        assert!(
            fit.speed_error_relative <= 2e-4 && fit.narrowed == 0,
            "{fit:?}"
        );
        // Every fitted edge time within the stated bound of the truth (in samples).
        let worst_t = counts
            .iter()
            .zip(&t)
            .map(|(&k, &tk)| ((tk - t_of(k)) * fs).abs())
            .fold(0.0, f64::max);
        assert!(worst_t <= fit.edge_time_error_samples, "{worst_t} {fit:?}");
        assert!(
            (0.66..0.75).contains(&fit.edge_time_error_samples),
            "{fit:?}"
        );
    }

    #[test]
    fn the_centred_weights_sum_is_the_fits_own() {
        // The closed form against the fit itself, made linear in unit edge times.
        let counts: Vec<f64> = (0..41).map(f64::from).collect();
        for m in [2, 3, 7, 20] {
            let direct = time_weights_l1(&counts, 20, m);
            assert!(
                (direct - centred_weights_l1(m)).abs() < 1e-9,
                "{m}: {direct}"
            );
        }
    }
}
