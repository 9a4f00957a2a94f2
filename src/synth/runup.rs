//! Run-up and coast-down recordings: a speed law, a keyphasor pulse train with its edges at
//! the exact shaft angles 2πk/N, and response channels built from each channel's complex 1×
//! response H(Ω) quasi-statically: x(t) = Re(H(Ω(t)) e^{iθ(t)}). The quasi-static form is the
//! steady forced response at the instantaneous speed: it holds while the speed changes little
//! over the half-power band's time constant, which the tests' sweep rates respect; the
//! transient lag of a fast sweep through a lightly damped critical is not modelled.

use crate::rng::XorShift64Star;
use num_complex::Complex64;
use std::f64::consts::PI;

/// The speed law and the acquisition.
#[derive(Debug, Clone, PartialEq)]
pub struct Runup {
    /// Speed at t = 0, rpm.
    pub start_rpm: f64,
    /// Speed at the end, rpm (below `start_rpm` for a coast-down).
    pub end_rpm: f64,
    /// Length of the recording, s.
    pub duration_s: f64,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Keyphasor pulses per revolution.
    pub pulses_per_rev: usize,
    /// Pulse indices (0-based) to leave out (a missing pulse).
    pub missing_pulses: Vec<usize>,
    /// Pulse indices after which a spurious second pulse appears a quarter pitch later.
    pub doubled_pulses: Vec<usize>,
    /// White noise on each response channel, dB below the channel's largest 1× amplitude
    /// (RMS of the sinusoid there against the noise's standard deviation).
    pub noise_db: Option<f64>,
    /// Noise seed.
    pub seed: u64,
}

/// A synthetic run-up.
#[derive(Debug, Clone, PartialEq)]
pub struct RunupSignals {
    /// The keyphasor channel, V (0 baseline, 5 V pulses).
    pub keyphasor: Vec<f64>,
    /// The response channels.
    pub channels: Vec<Vec<f64>>,
}

impl Runup {
    /// Speed at `t`, rad/s (linear in time).
    pub fn speed_rad_s(&self, t: f64) -> f64 {
        let (w0, w1) = (self.start_rpm * PI / 30.0, self.end_rpm * PI / 30.0);
        w0 + (w1 - w0) * t / self.duration_s
    }

    /// Shaft angle at `t`, rad (θ(0) = 0, the first keyphasor edge).
    pub fn angle_rad(&self, t: f64) -> f64 {
        let (w0, w1) = (self.start_rpm * PI / 30.0, self.end_rpm * PI / 30.0);
        w0 * t + 0.5 * (w1 - w0) * t * t / self.duration_s
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        (self.duration_s * self.sample_rate_hz).round() as usize
    }

    /// True for a recording without samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Smooth 0→1 step over u ∈ [0, 1] (raised cosine).
fn step(u: f64) -> f64 {
    if u <= 0.0 {
        0.0
    } else if u >= 1.0 {
        1.0
    } else {
        0.5 - 0.5 * (PI * u).cos()
    }
}

/// Keyphasor level at shaft angle `theta`: a pulse of a fifth of the pitch whose leading edge
/// (a raised cosine over a twentieth of the pitch) crosses half height at θ = 2πk/N; a doubled
/// pulse is a second one 0.4 pitch after the listed one.
fn pulse(theta: f64, r: &Runup) -> f64 {
    let pitch = 2.0 * PI / r.pulses_per_rev as f64;
    let edge = pitch / 20.0;
    let shape =
        |d: f64| step((d + edge / 2.0) / edge) * step((pitch / 5.0 - d + edge / 2.0) / edge);
    let k = (theta / pitch + 0.5).floor().max(0.0);
    let mut v = 0.0;
    if !r.missing_pulses.contains(&(k as usize)) {
        v += shape(theta - k * pitch);
    }
    for &j in &r.doubled_pulses {
        let d = theta - (j as f64 + 0.4) * pitch;
        if d.abs() < pitch {
            v += shape(d);
        }
    }
    5.0 * v.min(1.0)
}

/// The recording: keyphasor and `responses[c](Ω)` for each channel c (complex 1× phasor of
/// Re(H e^{iθ})).
pub fn simulate_runup(r: &Runup, responses: &[&dyn Fn(f64) -> Complex64]) -> RunupSignals {
    let n = r.len();
    let fs = r.sample_rate_hz;
    let keyphasor: Vec<f64> = (0..n)
        .map(|i| pulse(r.angle_rad(i as f64 / fs), r))
        .collect();
    let mut rng = XorShift64Star::from_seed(r.seed);
    let channels = responses
        .iter()
        .map(|h| {
            let mut x: Vec<f64> = (0..n)
                .map(|i| {
                    let t = i as f64 / fs;
                    (h(r.speed_rad_s(t)) * Complex64::from_polar(1.0, r.angle_rad(t))).re
                })
                .collect();
            if let Some(db) = r.noise_db {
                let top = (0..200)
                    .map(|k| h(r.speed_rad_s(r.duration_s * k as f64 / 199.0)).norm())
                    .fold(0.0, f64::max);
                let sd = top / 2f64.sqrt() / 10f64.powf(db / 20.0);
                for v in &mut x {
                    *v += sd * gauss(&mut rng);
                }
            }
            x
        })
        .collect();
    RunupSignals {
        keyphasor,
        channels,
    }
}

/// A standard normal number (Box–Muller).
fn gauss(rng: &mut XorShift64Star) -> f64 {
    let (u1, u2) = (rng.next_open(), rng.next_open());
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// What a response channel of a model run-up measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Shaft displacement (proximity probes), m.
    Displacement,
    /// Velocity (velocity pickups), m/s: iΩ times the displacement phasor (quasi-static).
    Velocity,
    /// Acceleration (bearing-cap accelerometers), m/s²: −Ω² times the displacement phasor
    /// (the quasi-static form leaves out the terms in dΩ/dt, which are small at run-up rates).
    Acceleration,
}

/// A run-up of a rotor model: an unbalance, and X/Y channels at stations.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRunup {
    /// The unbalance.
    pub unbalance: crate::model::Unbalance,
    /// Where the X/Y pairs measure, m from the shaft's left end (nodes of the rotor).
    pub positions_m: Vec<f64>,
    /// What they measure.
    pub measure: Measure,
}

/// Speeds of the response table: a step of at most 1 rpm (so that cubic interpolation
/// between them is exact to ~1e-6 of the amplitude for a half-power band of 20 rpm or more).
fn table_speeds(r: &Runup) -> Vec<f64> {
    let (lo, hi) = (r.start_rpm.min(r.end_rpm), r.start_rpm.max(r.end_rpm));
    let n = ((hi - lo).ceil() as usize).max(2) + 3;
    // Uniform from 1 rpm below to 1 rpm above (not below 0: a run-up from rest would clamp
    // the first nodes onto one speed, and the interpolation's spacing to zero).
    let (from, to) = ((lo - 1.0).max(0.0), hi + 1.0);
    (0..=n)
        .map(|k| (from + (to - from) * k as f64 / n as f64) * PI / 30.0)
        .collect()
}

/// Catmull–Rom interpolation of `table` (at `speeds`, uniform) at `w`.
fn lookup(speeds: &[f64], table: &[Complex64], w: f64) -> Complex64 {
    let h = speeds[1] - speeds[0];
    let u = ((w - speeds[0]) / h).clamp(1.0, (speeds.len() - 3) as f64);
    let i = u.floor() as usize;
    let f = u - i as f64;
    let (p0, p1, p2, p3) = (table[i - 1], table[i], table[i + 1], table[i + 2]);
    p1 + (p2 - p0 + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3 + (p1 * 3.0 - p2 * 3.0 + p3 - p0) * f) * f)
        * (0.5 * f)
}

/// A run-up of `rotor` with `m`'s unbalance: channel names (`x@M`, `y@M` per position), the
/// recording. The 1× phasor of each pair is the exact unbalance response W(Ω) (x sees
/// Re(W e^{iθ}), y sees Im(W e^{iθ}) = Re(−iW e^{iθ})), tabulated every rpm or less and
/// interpolated.
///
/// # Errors
/// As [`crate::model::unbalance_response`] (a position that is not a node, an undamped rotor
/// at a critical speed).
pub fn model_runup(
    rotor: &crate::model::Rotor,
    r: &Runup,
    m: &ModelRunup,
) -> Result<(Vec<String>, RunupSignals), crate::model::ModelError> {
    use rayon::prelude::*;
    let speeds = table_speeds(r);
    let rows: Result<Vec<Vec<Complex64>>, _> = speeds
        .par_chunks(64)
        .map(|s| crate::model::unbalance_response(rotor, &m.unbalance, &m.positions_m, s))
        .collect::<Result<Vec<_>, _>>()
        .map(|v| v.into_iter().flatten().collect());
    let rows = rows?;
    let mut names = Vec::new();
    let mut tables: Vec<Vec<Complex64>> = Vec::new();
    for (j, x) in m.positions_m.iter().enumerate() {
        for (axis, turn) in [
            ("x", Complex64::new(1.0, 0.0)),
            ("y", Complex64::new(0.0, -1.0)),
        ] {
            names.push(format!("{axis}@{x}"));
            tables.push(
                rows.iter()
                    .zip(&speeds)
                    .map(|(row, w)| match m.measure {
                        Measure::Displacement => row[j] * turn,
                        Measure::Velocity => row[j] * turn * Complex64::new(0.0, *w),
                        Measure::Acceleration => row[j] * turn * (-w * w),
                    })
                    .collect(),
            );
        }
    }
    let fns: Vec<Box<dyn Fn(f64) -> Complex64 + '_>> = tables
        .iter()
        .map(|t| Box::new(|w: f64| lookup(&speeds, t, w)) as Box<dyn Fn(f64) -> Complex64>)
        .collect();
    let refs: Vec<&dyn Fn(f64) -> Complex64> = fns.iter().map(|f| f.as_ref()).collect();
    Ok((names, simulate_runup(r, &refs)))
}
