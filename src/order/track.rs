//! Computed order tracking: each channel resampled at constant shaft-angle increments from the
//! speed profile, then a DFT over blocks of whole revolutions gives the orders' phasors.

use super::error::OrderError;
use super::profile::SpeedProfile;
use num_complex::Complex64;
use std::f64::consts::PI;

/// How to track.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackOptions {
    /// Orders to track (1 = synchronous), each a multiple of 1/`revs_per_block`.
    pub orders: Vec<f64>,
    /// Revolutions per DFT block: the order resolution is 1/`revs_per_block`.
    pub revs_per_block: usize,
    /// Highest order kept in the order map.
    pub map_max_order: f64,
}

impl Default for TrackOptions {
    fn default() -> Self {
        TrackOptions {
            orders: vec![1.0],
            revs_per_block: 1,
            map_max_order: 10.0,
        }
    }
}

/// The orders at one block.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderPoint {
    /// Mean speed over the block, rpm (revolutions over its duration).
    pub speed_rpm: f64,
    /// Centre of the block, s.
    pub time_s: f64,
    /// Per tracked order: the phasor a such that the order's part of the signal is
    /// Re(a·e^{inθ}) = |a| cos(nθ − φ), φ = −arg a the phase lag after the keyphasor edge.
    pub phasors: Vec<Complex64>,
}

/// What the tracking resolves.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Resolution {
    /// Order resolution, orders (1/revolutions per block).
    pub order: f64,
    /// Samples per revolution of the angle-domain signal.
    pub samples_per_rev: usize,
    /// Largest change of speed within one block, rpm (how far each point smears the speed).
    pub speed_rpm_max: f64,
    /// Median speed step between points, rpm.
    pub speed_step_rpm: f64,
}

/// Order amplitudes per block (rows) at orders 0, Δ, 2Δ, … (columns), Δ = the order resolution.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderMap {
    /// Order of each column.
    pub orders: Vec<f64>,
    /// Amplitude per block and order, in the channel's unit.
    pub amplitudes: Vec<Vec<f64>>,
}

/// One channel tracked.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderTrack {
    /// The orders tracked.
    pub orders: Vec<f64>,
    /// One point per block, in time order.
    pub points: Vec<OrderPoint>,
    /// The resolution.
    pub resolution: Resolution,
    /// The order map.
    pub map: OrderMap,
}

/// The profile's highest speed, revolutions per second.
fn top_speed_hz(profile: &SpeedProfile) -> f64 {
    profile.speeds_rpm().iter().fold(0.0_f64, |a, &b| a.max(b)) / 60.0
}

/// Samples per revolution: a power of two at which the angle-domain rate at the top speed is
/// at least the recording's, so resampling loses nothing the recording holds (no aliasing
/// when the recording was itself alias-free).
fn samples_per_rev(profile: &SpeedProfile, fs: f64) -> usize {
    ((fs / top_speed_hz(profile)).ceil() as usize)
        .next_power_of_two()
        .clamp(16, 1 << 16)
}

/// Catmull–Rom cubic interpolation of uniformly sampled `x` at fractional index `u`.
fn interpolate(x: &[f64], u: f64) -> f64 {
    let i = (u.floor() as isize).clamp(1, x.len() as isize - 3) as usize;
    let f = u - i as f64;
    let (p0, p1, p2, p3) = (x[i - 1], x[i], x[i + 1], x[i + 2]);
    p1 + 0.5
        * f
        * (p2 - p0 + f * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + f * (3.0 * (p1 - p2) + p3 - p0)))
}

fn check(options: &TrackOptions, samples: usize) -> Result<(), OrderError> {
    if options.revs_per_block == 0 {
        return Err(OrderError::invalid(
            "revolutions per block",
            "at least 1",
            0,
        ));
    }
    let b = options.revs_per_block as f64;
    for &n in &options.orders {
        let k = n * b;
        if !(n > 0.0 && (k - k.round()).abs() < 1e-9) {
            return Err(OrderError::invalid(
                "orders",
                format!(
                    "orders > 0 that are multiples of 1/{} (the order resolution)",
                    options.revs_per_block
                ),
                n,
            ));
        }
    }
    if samples < 8 {
        return Err(OrderError::invalid(
            "recording",
            "at least 8 samples",
            samples,
        ));
    }
    Ok(())
}

/// An order above the recording's Nyquist at the top speed is an alias there (and one past
/// half the block's `s` samples per revolution no bin at all): refused.
fn check_nyquist(
    options: &TrackOptions,
    profile: &SpeedProfile,
    sample_rate_hz: f64,
    s: usize,
) -> Result<(), OrderError> {
    let top_hz = top_speed_hz(profile);
    let highest = (0.5 * sample_rate_hz / top_hz).min(0.5 * s as f64);
    match options.orders.iter().find(|&&n| n > highest) {
        Some(&n) => Err(OrderError::invalid(
            "orders",
            format!(
                "orders up to {highest:.1} (the recording's Nyquist {:.0} Hz over the top speed {:.0} rpm)",
                0.5 * sample_rate_hz,
                60.0 * top_hz
            ),
            n,
        )),
        None => Ok(()),
    }
}

/// Tracks `options.orders` of `samples` (sampled at `sample_rate_hz`) along `profile`.
///
/// Each block of B = `revs_per_block` revolutions, resampled at S samples per revolution
/// (Catmull–Rom between the recording's samples at the times of equal angle steps), gives
/// a_n = (2/SB) Σ x_j e^{−inθ_j}: over whole revolutions a stationary order n is caught
/// without leakage, so a pure order has its exact amplitude and phase; an order's amplitude
/// that changes within a block is its block average.
///
/// # Errors
/// [`OrderError::Invalid`] for orders that are not multiples of 1/B, or a profile shorter than
/// one block.
pub fn track_orders(
    samples: &[f64],
    sample_rate_hz: f64,
    profile: &SpeedProfile,
    options: &TrackOptions,
) -> Result<OrderTrack, OrderError> {
    check(options, samples.len())?;
    let s = samples_per_rev(profile, sample_rate_hz);
    check_nyquist(options, profile, sample_rate_hz, s)?;
    let b = options.revs_per_block;
    let n_block = s * b;
    let (a0, a1) = profile.angle_range();
    let t_last = (samples.len() - 1) as f64 / sample_rate_hz;
    let blocks = ((a1 - a0) / (2.0 * PI * b as f64)).floor() as usize;
    let dth = 2.0 * PI / s as f64;
    let map_cols = (options.map_max_order * b as f64).floor() as usize + 1;
    let bins: Vec<usize> = options
        .orders
        .iter()
        .map(|n| (n * b as f64).round() as usize)
        .collect();
    let mut points = Vec::with_capacity(blocks);
    let mut map = Vec::with_capacity(blocks);
    let mut planner = rustfft::FftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(n_block);
    let mut buf = vec![Complex64::new(0.0, 0.0); n_block];
    let mut smear: f64 = 0.0;
    for k in 0..blocks {
        let start = a0 + (k * b) as f64 * 2.0 * PI;
        let angles: Vec<f64> = (0..=n_block).map(|j| start + j as f64 * dth).collect();
        let times = profile.times_at(&angles);
        if times[n_block] > t_last {
            break;
        }
        for (j, c) in buf.iter_mut().enumerate() {
            *c = Complex64::new(interpolate(samples, times[j] * sample_rate_hz), 0.0);
        }
        fft.process(&mut buf);
        // θ_j = start + jΔθ: the DFT bin is referred to θ = 0 by e^{−in·start}.
        let scale = 2.0 / n_block as f64;
        let phasors = bins
            .iter()
            .zip(&options.orders)
            .map(|(&q, &n)| buf[q] * scale * Complex64::from_polar(1.0, -n * start))
            .collect();
        map.push(
            (0..map_cols.min(n_block / 2))
                .map(|q| buf[q].norm() * scale)
                .collect(),
        );
        let speeds = profile_speed_span(&times, n_block, s);
        smear = smear.max(speeds);
        points.push(OrderPoint {
            speed_rpm: profile.mean_rpm(start, angles[n_block]),
            time_s: 0.5 * (times[0] + times[n_block]),
            phasors,
        });
    }
    if points.is_empty() {
        return Err(too_short(b, a1 - a0));
    }
    without_mirror(&mut points, &options.orders, a0, s, b);
    Ok(OrderTrack {
        orders: options.orders.clone(),
        resolution: Resolution {
            order: 1.0 / b as f64,
            samples_per_rev: s,
            speed_rpm_max: smear,
            speed_step_rpm: median_step(&points),
        },
        points,
        map: OrderMap {
            orders: (0..map_cols.min(n_block / 2))
                .map(|q| q as f64 / b as f64)
                .collect(),
            amplitudes: map,
        },
    })
}

/// Removes from each block's phasor the leak of its own order's mirror image.
///
/// A real signal's order n is (a e^{inθ} + ā e^{−inθ})/2. Over a block of whole revolutions
/// the e^{−inθ} part is orthogonal to the DFT's e^{−inθ} kernel while a is constant; when a
/// changes within the block, a(u) = a₀ + a₁u (u from −½ to ½ across it), the bin gets
/// ā₁ e^{−2in·θ₀} K besides a₀, K = (1/N) Σ_j (j/N) z^j = 1/(N(z − 1)), z = e^{−4πin/S}
/// (≈ i/(4πnB)). Its phase against a₀ turns with twice the channel's phase, so it is a ripple
/// that differs between an X and a Y probe of one bearing (by up to 3 % of the AF through a
/// 1.75 % critical on the exciter's coast-down). a₁ is taken from the neighbouring blocks
/// (contiguous, one block apart: a₁ ≈ (a_{k+1} − a_{k−1})/2; one-sided at the ends).
fn without_mirror(points: &mut [OrderPoint], orders: &[f64], a0: f64, s: usize, b: usize) {
    if points.len() < 3 {
        return;
    }
    let n_block = (s * b) as f64;
    for (k, &n) in orders.iter().enumerate() {
        let z = Complex64::from_polar(1.0, -4.0 * PI * n / s as f64);
        let kernel = 1.0 / (n_block * (z - 1.0)) * Complex64::from_polar(1.0, -2.0 * n * a0);
        let a: Vec<Complex64> = points.iter().map(|p| p.phasors[k]).collect();
        let last = a.len() - 1;
        for (i, p) in points.iter_mut().enumerate() {
            let slope = match i {
                0 => a[1] - a[0],
                _ if i == last => a[last] - a[last - 1],
                _ => 0.5 * (a[i + 1] - a[i - 1]),
            };
            p.phasors[k] -= slope.conj() * kernel;
        }
    }
}

fn too_short(b: usize, span_rad: f64) -> OrderError {
    OrderError::invalid(
        "recording",
        format!("a tachometer covering at least {b} revolution(s) inside the recording"),
        format!("{:.2} revolutions", span_rad / (2.0 * PI)),
    )
}

/// Speed change across a block: the speed over its first against its last angle step, rpm.
fn profile_speed_span(times: &[f64], n_block: usize, s: usize) -> f64 {
    let rpm = |dt: f64| 60.0 / (s as f64 * dt);
    (rpm(times[1] - times[0]) - rpm(times[n_block] - times[n_block - 1])).abs()
}

fn median_step(points: &[OrderPoint]) -> f64 {
    let mut d: Vec<f64> = points
        .windows(2)
        .map(|w| (w[1].speed_rpm - w[0].speed_rpm).abs())
        .collect();
    if d.is_empty() {
        return 0.0;
    }
    let k = d.len() / 2;
    *d.select_nth_unstable_by(k, f64::total_cmp).1
}
