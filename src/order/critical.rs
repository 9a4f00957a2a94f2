//! Critical speeds from one channel's order track (a Bode plot): the peak, the phase change
//! through it, API 684's amplification factor by the half-power method with its uncertainty,
//! and the separation margin from the operating speed.

use super::error::OrderError;
use super::margin::{required_margin_pct, separation_margin_pct};
use super::phase_turn::{
    lag_floor_deg, phase_rise_z, phase_turns, PhaseTurn, FIT_PCT, PHASE_RISE_Z,
};
use num_complex::Complex64;

/// How to look for criticals.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalOptions {
    /// The operating speed for the separation margin, rpm.
    pub operating_rpm: Option<f64>,
    /// A critical is the largest amplitude within ± this share of its speed, %.
    pub window_pct: f64,
    /// Points averaged (complex phasors) before the peak search, odd.
    pub smoothing_points: usize,
    /// The largest error of the tachometer's edge times that is smooth over many
    /// revolutions, s (the edge fit's bound, [`super::EdgeFit::edge_time_error_samples`] over
    /// the sample rate; 0 for edges used as interpolated, whose errors are independent from
    /// one revolution to the next and so in the phasor noise). An order-n phase lag carries up
    /// to n·360°·this·(rev/s) of it, which the phase tests of a critical must stand out of:
    /// on a noise-free record the phasor noise is near zero and the fit's ripple alone
    /// (0.004°/rpm) met them, nine phantom criticals on one 2 % mode.
    pub tach_time_error_s: f64,
}

impl Default for CriticalOptions {
    fn default() -> Self {
        CriticalOptions {
            operating_rpm: None,
            window_pct: 3.0,
            smoothing_points: 5,
            tach_time_error_s: 0.0,
        }
    }
}

/// A critical speed measured on one channel and order.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredCritical {
    /// The excitation order (1 = synchronous).
    pub order: f64,
    /// Speed of the amplitude peak, rpm (vertex of a least-squares parabola through the
    /// points within 95 % of the peak).
    pub speed_rpm: f64,
    /// Its standard error, rpm: the parabola's from the amplitude noise, and at least half the
    /// half-width of the top within two standard errors of the peak (a flat top's resolution).
    pub speed_se_rpm: f64,
    /// Peak amplitude, in the channel's unit.
    pub peak_amplitude: f64,
    /// Phase lag at the peak, degrees (after the keyphasor edge when it is referenced).
    pub phase_deg: f64,
    /// Phase lag change from N₁ to N₂, degrees (90° for a single mode).
    pub phase_change_deg: Option<f64>,
    /// Half-power speeds N₁, N₂, rpm, where the amplitude is the peak's 1/√2.
    pub half_power_rpm: [Option<f64>; 2],
    /// AF = N_c/(N₂ − N₁) (API 684).
    pub amplification_factor: Option<f64>,
    /// Standard error of the AF from the amplitude noise, propagated.
    pub amplification_factor_se: Option<f64>,
    /// |N_c − N_op|/N_op, %.
    pub separation_margin_pct: Option<f64>,
    /// The margin API 684 requires for this AF, %.
    pub required_margin_pct: Option<f64>,
    /// What could not be decided, and why.
    pub notes: Vec<String>,
}

/// The criticals in `(speed_rpm, phasor)` points of one order (any order of points).
///
/// The amplitude noise σ is estimated from second differences of consecutive phasors
/// (|Δ²a| is Rayleigh with scale σ√6 for independent noise); the standard errors follow
/// from it. A peak is a critical when the amplitude falls to 1/√2 of it on at least one side
/// before rising above it again, and the phase lag rises through it (from N₁, or the peak, to
/// N₂, or the peak) by at least 5 standard errors: a resonance turns the
/// phasor, a noise bump does not. The AF needs both sides. A resonance whose amplitude has no
/// peak standing out of the noise (a well-damped mode beside a lightly damped one) is found
/// by its phase turn (`phase_turn.rs`) and listed without AF, with a note.
///
/// # Errors
/// [`OrderError::Invalid`] for fewer than 12 points or options out of range.
pub fn critical_speeds(
    order: f64,
    points: &[(f64, Complex64)],
    options: &CriticalOptions,
) -> Result<Vec<MeasuredCritical>, OrderError> {
    if points.len() < 12 {
        return Err(OrderError::invalid(
            "order track",
            "at least 12 points",
            points.len(),
        ));
    }
    if options.smoothing_points % 2 == 0 || !(options.window_pct > 0.0) {
        return Err(OrderError::invalid(
            "critical-speed options",
            "an odd smoothing count and a window > 0 %",
            format!(
                "{} points, {} %",
                options.smoothing_points, options.window_pct
            ),
        ));
    }
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    let speed: Vec<f64> = p.iter().map(|q| q.0).collect();
    let raw: Vec<f64> = p.iter().map(|q| q.1.norm()).collect();
    let smooth = smoothed(&p, options.smoothing_points);
    let amp: Vec<f64> = smooth.iter().map(|c| c.norm()).collect();
    let sigma = phasor_noise(&p);
    let lags = unwrapped_lags(&smooth);
    let floor = lag_floor_deg(order, &speed, options);
    let mut out = Vec::new();
    let sig_s = sigma / (options.smoothing_points as f64).sqrt();
    for i in candidates(&speed, &amp, options.window_pct, sig_s) {
        let top = vertex(&speed, &raw, &amp, i, sigma, sig_s);
        // The half-power level is the unsmoothed peak's: averaging the phasors over the
        // smoothing window lowers a sharp peak (by 1.6 % for 5 points over a tenth of the
        // half-power band), which would widen the band and lower the AF by three times that.
        let level = top.amplitude / 2f64.sqrt();
        let hp = [
            half_power(&speed, &amp, i, -1, level),
            half_power(&speed, &amp, i, 1, level),
        ];
        if hp[0].is_none() && hp[1].is_none()
            || phase_rise_z(&speed, &amp, (&lags, &floor), i, hp, sig_s) < PHASE_RISE_Z
        {
            continue;
        }
        out.push(measure(
            order,
            &speed,
            (&lags, &amp),
            hp,
            top,
            sig_s,
            options,
        ));
    }
    for turn in phase_turns(&speed, (&lags, &floor), &amp, sigma) {
        let s = speed[turn.index];
        let inside = out.iter().any(|c: &MeasuredCritical| {
            let w = c.speed_rpm * options.window_pct / 100.0;
            let lo = c.half_power_rpm[0].unwrap_or(c.speed_rpm - w);
            let hi = c.half_power_rpm[1].unwrap_or(c.speed_rpm + w);
            (lo..=hi).contains(&s)
        });
        if !inside {
            out.push(phase_turn_critical(
                order, &speed, &amp, &lags, turn, options,
            ));
        }
    }
    out.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    Ok(out)
}

/// A critical found by its phase turn alone: no amplitude peak, no half-power band, no AF.
fn phase_turn_critical(
    order: f64,
    speed: &[f64],
    amp: &[f64],
    lags: &[f64],
    turn: PhaseTurn,
    options: &CriticalOptions,
) -> MeasuredCritical {
    let i = turn.index;
    let s = speed[i];
    let sm = options.operating_rpm.map(|op| separation_margin_pct(s, op));
    let req = options
        .operating_rpm
        .and_then(|op| required_margin_pct(None, s, op));
    MeasuredCritical {
        order,
        speed_rpm: s,
        // The lag rate is a 2 × FIT_PCT % wide average: its top is no narrower than that.
        speed_se_rpm: turn.top_half_width_rpm.max(0.5 * s * FIT_PCT / 100.0),
        peak_amplitude: amp[i],
        phase_deg: lags[i],
        phase_change_deg: None,
        half_power_rpm: [None, None],
        amplification_factor: None,
        amplification_factor_se: None,
        separation_margin_pct: sm,
        required_margin_pct: req,
        notes: vec![format!(
            "found by its phase: the lag rises fastest here ({:.3}°/rpm, {:.0} standard errors above the slowest rise within ±15 %), but the amplitude has no peak standing out of the noise: the speed is where the phase turns fastest (a circle fit's natural frequency), not an amplitude peak, and no amplification factor is given",
            turn.rate_deg_per_rpm, turn.z
        )],
    }
}

/// Centred moving average of the phasors over `w` points.
pub(super) fn smoothed(p: &[(f64, Complex64)], w: usize) -> Vec<Complex64> {
    let h = w / 2;
    (0..p.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(h), (i + h + 1).min(p.len()));
            p[a..b].iter().map(|q| q.1).sum::<Complex64>() / (b - a) as f64
        })
        .collect()
}

/// The phasors' noise standard deviation per component, from the median of |Δ²a|
/// (points in speed order).
pub(crate) fn phasor_noise(p: &[(f64, Complex64)]) -> f64 {
    let mut d: Vec<f64> = p
        .windows(3)
        .map(|w| (w[0].1 - 2.0 * w[1].1 + w[2].1).norm())
        .collect();
    let k = d.len() / 2;
    let med = *d.select_nth_unstable_by(k, f64::total_cmp).1;
    med / (2.0 * 2f64.ln()).sqrt() / 6f64.sqrt()
}

/// Phase lag −arg a, unwrapped along speed, degrees.
fn unwrapped_lags(a: &[Complex64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(a.len());
    for c in a {
        let mut v = -c.arg().to_degrees();
        if let Some(&prev) = out.last() {
            v += 360.0 * ((prev - v) / 360.0).round();
        }
        out.push(v);
    }
    out
}

/// Indices of local maxima within ± `window_pct` of their speed (the window cut at the
/// record's ends) whose fall to the half-power level is at least 5 standard errors of the
/// smoothed amplitude (`sigma`), not among the two points at either end. A maximum nearer an
/// end than half the window is a peak only where the amplitude falls from it to that end by
/// [`END_FALL_Z`] standard errors: else the record may end on a rising flank
/// ([`end_rise`] says so).
fn candidates(speed: &[f64], amp: &[f64], window_pct: f64, sigma: f64) -> Vec<usize> {
    let n = speed.len();
    (2..n.saturating_sub(2))
        .filter(|&i| {
            let w = speed[i] * window_pct / 100.0;
            amp[i] * (1.0 - std::f64::consts::FRAC_1_SQRT_2) >= 5.0 * sigma
                && (0..n)
                    .filter(|&j| (speed[j] - speed[i]).abs() <= w && j != i)
                    .all(|j| amp[j] < amp[i] || (amp[j] == amp[i] && j > i))
        })
        .filter(|&i| {
            let half = speed[i] * window_pct / 100.0 / 2.0;
            let fell = |end: usize| amp[i] - amp[end] >= END_FALL_Z * sigma;
            (speed[i] - speed[0] > half || fell(0))
                && (speed[n - 1] - speed[i] > half || fell(n - 1))
        })
        .collect()
}

/// Fall, in standard errors of the smoothed amplitude, from a maximum near an end of the
/// record to that end for it to count as a peak (and not the top of a flank the record cuts).
const END_FALL_Z: f64 = 3.0;

/// Rise, in standard errors of the smoothed amplitude, over the last ± window of the record
/// towards an end that says the amplitude is still climbing there.
const END_RISE_Z: f64 = 5.0;

/// Rise of the phase lag with speed across the window next to an end, degrees, below which no
/// critical lies at that end or within half a window beyond it. A single mode with AF ≥ 2.5
/// (ζ ≤ 0.2; API 684 asks no margin of a more damped one) there turns the lag by at least
/// 8.5° across a 3 % window; the rise of an amplitude far from any critical — the forcing's
/// Ω², or the climb out of an antiresonance (a node of the mode passing the probe) — turns it
/// by a degree or two (a 2 % critical 10 % beyond the end: 2.4°).
const END_TURN_DEG: f64 = 5.0;

/// Where the record ends on a rising amplitude that may be a critical's: a note for each end
/// whose amplitude is within [`END_FALL_Z`] standard errors of the largest over the window
/// next to it, has risen by [`END_RISE_Z`] across that window, and whose phase lag rises with
/// speed across it as a resonance's does — by [`PHASE_RISE_Z`] standard errors and by at
/// least [`END_TURN_DEG`] — a critical at or just beyond that end cannot be told from a
/// flank. An amplitude that rises with a flat phase (the climb out of an antiresonance, the
/// forcing's Ω² far below a critical) is no sign of one and gets no note. Points as for
/// [`critical_speeds`].
pub fn end_rise(order: f64, points: &[(f64, Complex64)], options: &CriticalOptions) -> Vec<String> {
    if points.len() < 12 {
        return Vec::new();
    }
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    let speed: Vec<f64> = p.iter().map(|q| q.0).collect();
    let smooth = smoothed(&p, options.smoothing_points);
    let amp: Vec<f64> = smooth.iter().map(|c| c.norm()).collect();
    let lags = unwrapped_lags(&smooth);
    let sig_s = phasor_noise(&p) / (options.smoothing_points as f64).sqrt();
    let floor = lag_floor_deg(order, &speed, options);
    let n = speed.len();
    let mut notes = Vec::new();
    for (end, word) in [(0, "lowest"), (n - 1, "highest")] {
        let w = speed[end] * options.window_pct / 100.0;
        let near: Vec<usize> = (0..n)
            .filter(|&j| (speed[j] - speed[end]).abs() <= w)
            .collect();
        let top = near.iter().map(|&j| amp[j]).fold(0.0, f64::max);
        let far = near
            .iter()
            .copied()
            .max_by(|&a, &b| {
                (speed[a] - speed[end])
                    .abs()
                    .total_cmp(&(speed[b] - speed[end]).abs())
            })
            .unwrap_or(end);
        let rise = amp[end] - amp[far];
        let (lo, hi) = if end == 0 { (end, far) } else { (far, end) };
        let turn = lags[hi] - lags[lo];
        let turn_se = (sig_s / amp[lo]).hypot(sig_s / amp[hi]).to_degrees();
        let slack = floor[lo] + floor[hi];
        if top - amp[end] < END_FALL_Z * sig_s
            && rise >= END_RISE_Z * sig_s
            && turn >= END_TURN_DEG
            && turn - slack >= PHASE_RISE_Z * turn_se
        {
            notes.push(format!(
                "the {order}× amplitude still rises at the record's {word} speed ({:.0} rpm: by {:.0} % over its last {:.0} rpm, {:.0} standard errors) and its phase lag turns as a resonance's ({turn:.1}° ± {turn_se:.1}° over that span): the record ends too near a peak, or on its flank, to decide whether a critical lies there",
                speed[end],
                100.0 * rise / amp[far].max(1e-300),
                (speed[far] - speed[end]).abs(),
                rise / sig_s
            ));
        }
    }
    notes
}

/// The speed on side `dir` (−1 below, +1 above) of peak `i` where the smoothed amplitude falls
/// below `level` (the half-power level), with the slope there (amplitude per rpm): linear
/// interpolation; `None` when the data end or the amplitude rises above the peak first.
pub(super) fn half_power(
    speed: &[f64],
    amp: &[f64],
    i: usize,
    dir: isize,
    level: f64,
) -> Option<(f64, f64)> {
    let mut j = i as isize;
    loop {
        let k = j + dir;
        if k < 0 || k as usize >= amp.len() || amp[k as usize] > amp[i] {
            return None;
        }
        let (a, b) = (j as usize, k as usize);
        if amp[b] < level {
            let f = (amp[a] - level) / (amp[a] - amp[b]);
            let slope = (amp[b] - amp[a]) / (speed[b] - speed[a]);
            return Some((speed[a] + f * (speed[b] - speed[a]), slope));
        }
        j = k;
    }
}

/// The top of a peak: its speed and amplitude with their standard errors.
#[derive(Debug, Clone, Copy)]
pub(super) struct Top {
    pub(super) speed_rpm: f64,
    speed_se_rpm: f64,
    pub(super) amplitude: f64,
    amplitude_se: f64,
}

/// Least-squares fits to the unsmoothed amplitudes at the top of peak `i`: its speed from a
/// cubic through −1/a² of the points within 90 % of the peak, its amplitude from a parabola
/// through those within 95 % (at least 5 points each), with standard errors propagated from
/// the phasor noise `sigma` (σ of 1/a² is 2σ/a³, each point weighted by it). A single mode's
/// 1/|a|² is a quadratic in speed near its peak (a Lorentzian's reciprocal), so a cubic of it
/// leaves only the other modes' and the forcing's slow share unfitted; a cubic through a
/// itself left the resonance's quintic and higher terms, which moved the peak by up to 0.3 rpm
/// (1–3 standard errors at 40 dB on the exciter's 1.75 % critical) as the points fell on the
/// speed grid, the scatter that set identify's two stiffnesses 3 standard errors off. The
/// amplitude is the parabola's: over the top 10 % the resonance's quartic term lowers a
/// fitted top by 0.2 %, which would lower the AF three times as much. Where a fit does not
/// curve the right way at a stationary point inside its points (a flat or lopsided top), the
/// sampled maximum, uncertain by half the span of the top within two standard errors of it.
pub(super) fn vertex(
    speed: &[f64],
    raw: &[f64],
    amp: &[f64],
    i: usize,
    sigma: f64,
    sigma_smooth: f64,
) -> Top {
    let x0 = speed[i];
    let fit = |level: f64, degree: usize, reciprocal: bool| {
        let (a, b) = top_span(amp, i, level, sigma_smooth);
        let xs: Vec<f64> = speed[a..=b].iter().map(|s| s - x0).collect();
        let pts = &raw[a..=b];
        let (ys, sigmas): (Vec<f64>, Vec<f64>) = if reciprocal {
            pts.iter()
                .map(|&y| (-1.0 / (y * y), 2.0 * sigma / y.powi(3)))
                .unzip()
        } else {
            (pts.to_vec(), vec![sigma; pts.len()])
        };
        let top = poly_top(&xs, &ys, degree, &sigmas);
        (top, speed[b] - speed[a])
    };
    let (cubic, span) = fit(0.90, 3, true);
    let (parabola, _) = fit(0.95, 2, false);
    match (cubic, parabola) {
        (Some(c), Some(p)) => Top {
            speed_rpm: x0 + c.0,
            speed_se_rpm: c.1,
            amplitude: p.2,
            amplitude_se: p.3,
        },
        _ => Top {
            speed_rpm: x0,
            speed_se_rpm: 0.5 * flat_half_width(speed, amp, i, 2.0 * sigma_smooth).max(0.5 * span),
            amplitude: amp[i],
            amplitude_se: sigma_smooth,
        },
    }
}

/// The points around peak `i` down to `level` of it, walking down the peak's own flanks only
/// (a walk stops where the amplitude rises again by more than the noise: a neighbouring
/// mode's flank), at least 2 on either side where there are.
fn top_span(amp: &[f64], i: usize, level: f64, sigma_smooth: f64) -> (usize, usize) {
    let (mut a, mut b) = (i, i);
    while a > 0
        && ((amp[a - 1] >= level * amp[i] && amp[a - 1] <= amp[a] + 2.0 * sigma_smooth)
            || i - a < 2)
    {
        a -= 1;
    }
    while b + 1 < amp.len()
        && ((amp[b + 1] >= level * amp[i] && amp[b + 1] <= amp[b] + 2.0 * sigma_smooth)
            || b - i < 2)
    {
        b += 1;
    }
    (a, b)
}

/// The maximum of a least-squares polynomial of `degree` 2 or 3 through (`xs`, `ys`): (its
/// abscissa, standard error, value, standard error) for independent noise `sigmas` on the
/// ys (weighted least squares); `None` without a stationary point that curves down inside
/// the xs.
fn poly_top(xs: &[f64], ys: &[f64], degree: usize, sigmas: &[f64]) -> Option<(f64, f64, f64, f64)> {
    let k = degree + 1;
    if xs.len() < 5 || sigmas.iter().any(|s| !(*s > 0.0 && s.is_finite())) {
        return None;
    }
    // Rows scaled by 1/σ: the weighted problem as an ordinary one with unit noise.
    let m = nalgebra::DMatrix::from_fn(xs.len(), k, |r, c| xs[r].powi(c as i32) / sigmas[r]);
    let y = nalgebra::DVector::from_fn(ys.len(), |r, _| ys[r] / sigmas[r]);
    let inv = (m.transpose() * &m).try_inverse()?;
    let c = &inv * m.transpose() * y;
    let c3 = if degree == 3 { c[3] } else { 0.0 };
    let curve = |x: f64| 2.0 * c[2] + 6.0 * c3 * x;
    let disc = c[2] * c[2] - 3.0 * c[1] * c3;
    let xv = if c3 == 0.0 {
        -c[1] / (2.0 * c[2])
    } else if disc < 0.0 {
        return None;
    } else {
        // The roots of c1 + 2c2x + 3c3x² without cancellation; the one that curves down.
        let q = -(c[2] + c[2].signum() * disc.sqrt());
        [q / (3.0 * c3), c[1] / q]
            .into_iter()
            .filter(|&x| curve(x) < 0.0)
            .min_by(|a, b| a.abs().total_cmp(&b.abs()))?
    };
    if !(curve(xv) < 0.0) || !(xs[0]..=xs[xs.len() - 1]).contains(&xv) {
        return None;
    }
    // Implicit differentiation of the slope's zero: δxv = −(∂slope/∂c · δc)/curve(xv); the
    // value at the vertex moves with c only (its derivative in x is zero there).
    let g = nalgebra::DVector::from_fn(k, |j, _| match j {
        0 => 0.0,
        _ => j as f64 * xv.powi(j as i32 - 1),
    }) / -curve(xv);
    let h = nalgebra::DVector::from_fn(k, |j, _| xv.powi(j as i32));
    let var = |g: &nalgebra::DVector<f64>| (g.transpose() * &inv * g)[0].max(0.0);
    let value = (0..k).map(|j| c[j] * xv.powi(j as i32)).sum();
    Some((xv, var(&g).sqrt(), value, var(&h).sqrt()))
}

/// Whether the peak at `nc`'s fit (the points within 90 % of it, `top_span`) reaches the
/// record's end `k` (0 or the last index): a half-power point can also be missing for a
/// higher neighbour, where the fit stops short of the end.
fn fit_reaches(speed: &[f64], amp: &[f64], nc: f64, k: usize, sigma_smooth: f64) -> bool {
    let i = (0..speed.len())
        .min_by(|&x, &y| (speed[x] - nc).abs().total_cmp(&(speed[y] - nc).abs()))
        .unwrap_or(k);
    let (a, b) = top_span(amp, i, 0.90, sigma_smooth);
    if k == 0 {
        a == 0
    } else {
        b == k
    }
}

#[allow(clippy::too_many_arguments)]
fn measure(
    order: f64,
    speed: &[f64],
    (lags, amp): (&[f64], &[f64]),
    hp: [Option<(f64, f64)>; 2],
    top: Top,
    sigma_smooth: f64,
    options: &CriticalOptions,
) -> MeasuredCritical {
    let (nc, mut nc_se, peak) = (top.speed_rpm, top.speed_se_rpm, top.amplitude);
    let mut notes = Vec::new();
    let lag_at = |s: f64| interp(speed, lags, s);
    let (af, af_se, dphi) = match hp {
        [Some((n1, s1)), Some((n2, s2))] => {
            let w = n2 - n1;
            let (s1, s2) = (s1.abs().max(1e-300), s2.abs().max(1e-300));
            let se_l = top.amplitude_se / 2f64.sqrt();
            let se_w = ((sigma_smooth / s1).powi(2)
                + (sigma_smooth / s2).powi(2)
                + (se_l * (1.0 / s1 + 1.0 / s2)).powi(2))
            .sqrt();
            let af = nc / w;
            let se = af * ((nc_se / nc).powi(2) + (se_w / w).powi(2)).sqrt();
            (Some(af), Some(se), Some(lag_at(n2) - lag_at(n1)))
        }
        _ => {
            // Where the peak's fit (its points within 90 % of it) reaches the record's end, the
            // fit has points on one side only (a record that starts or ends mid-critical):
            // its place is known no better than the distance to that end (a fit of one
            // flank put a peak 0.46 % inside the record 2.1 rpm low with an SE of 0.03).
            let k = if hp[0].is_none() { 0 } else { speed.len() - 1 };
            let to_end = (speed[k] - nc).abs();
            let at_end = fit_reaches(speed, amp, nc, k, sigma_smooth);
            notes.push(format!(
                "the amplitude does not fall to 1/√2 of the peak {} the critical inside the run: no amplification factor, and the peak speed is not bracketed ({})",
                if hp[0].is_none() { "below" } else { "above" },
                if at_end {
                    format!("the record ends {to_end:.1} rpm from it: its standard error is that distance")
                } else {
                    "its standard error covers the noise only".to_string()
                }
            ));
            if at_end {
                nc_se = nc_se.max(to_end);
            }
            (None, None, None)
        }
    };
    if let Some(d) = dphi {
        if d.abs() < 45.0 {
            notes.push(format!("the phase changes by only {d:.0}° between the half-power points (90° for a single mode): the peak may not be a resonance"));
        }
    }
    let (sm, req) = match options.operating_rpm {
        Some(op) => (
            Some(separation_margin_pct(nc, op)),
            required_margin_pct(af, nc, op),
        ),
        None => (None, None),
    };
    MeasuredCritical {
        order,
        speed_rpm: nc,
        speed_se_rpm: nc_se,
        peak_amplitude: peak,
        phase_deg: lag_at(nc),
        phase_change_deg: dphi,
        half_power_rpm: [hp[0].map(|h| h.0), hp[1].map(|h| h.0)],
        amplification_factor: af,
        amplification_factor_se: af_se,
        separation_margin_pct: sm,
        required_margin_pct: req,
        notes,
    }
}

/// Half the span of speeds around peak `i` whose amplitude is within `tol` of it, rpm.
fn flat_half_width(speed: &[f64], amp: &[f64], i: usize, tol: f64) -> f64 {
    let (mut a, mut b) = (i, i);
    while a > 0 && amp[a - 1] >= amp[i] - tol {
        a -= 1;
    }
    while b + 1 < amp.len() && amp[b + 1] >= amp[i] - tol {
        b += 1;
    }
    0.5 * (speed[b] - speed[a])
}

/// Linear interpolation of `y(x)` (x increasing), held at the ends.
pub(super) fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    let k = x.partition_point(|&v| v < at).clamp(1, x.len() - 1);
    let f = ((at - x[k - 1]) / (x[k] - x[k - 1])).clamp(0.0, 1.0);
    y[k - 1] + f * (y[k] - y[k - 1])
}
