use crate::model::expm::expm;
use nalgebra::{Matrix4, Vector4};
use std::f64::consts::PI;

/// One mode as seen from the hit point to the response point: the residue φ_hit φ_resp / m_r
/// (1/kg), frequency and damping. A rigid-body mode has frequency 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalTerm {
    /// Natural frequency, Hz (0 for a rigid-body mode).
    pub frequency_hz: f64,
    /// Modal damping ratio.
    pub damping_ratio: f64,
    /// φ(hit) φ(response) of the mass-normalised mode, 1/kg.
    pub residue_per_kg: f64,
}

/// What the test does.
#[derive(Debug, Clone, PartialEq)]
pub struct HammerTest {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Length, s.
    pub duration_s: f64,
    /// Hit times, s.
    pub hit_times_s: Vec<f64>,
    /// Half-sine pulse length, s.
    pub pulse_s: f64,
    /// Peak force, N.
    pub peak_force_n: f64,
    /// A second, weaker pulse after `delay_s` at `fraction` of the force, on the hit numbered
    /// `hit` (1-based).
    pub double_hit: Option<(usize, f64, f64)>,
    /// Response clipped at this fraction of its peak (an overloaded amplifier).
    pub clip_fraction: Option<f64>,
    /// Noise on both channels: its standard deviation is the channel's peak × 10^(−dB/20).
    pub noise_db: Option<f64>,
    /// Seed of the noise.
    pub seed: u64,
}

/// Sampled force (N) and acceleration (m/s²).
#[derive(Debug, Clone, PartialEq)]
pub struct Simulated {
    /// Hammer force, N.
    pub force_n: Vec<f64>,
    /// Response acceleration, m/s².
    pub acceleration_m_s2: Vec<f64>,
}

/// A small, seeded Gaussian generator (xorshift64* and Box–Muller): reproducible across
/// platforms and releases, which a recording shipped with the repository needs.
pub(crate) struct Gaussian {
    uniform: crate::rng::XorShift64Star,
    spare: Option<f64>,
}

impl Gaussian {
    pub fn new(seed: u64) -> Gaussian {
        Gaussian {
            uniform: crate::rng::XorShift64Star::from_seed(seed),
            spare: None,
        }
    }
    fn uniform(&mut self) -> f64 {
        self.uniform.next_open()
    }
    pub fn next(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let (u, v) = (self.uniform(), self.uniform());
        let r = (-2.0 * u.ln()).sqrt();
        self.spare = Some(r * (2.0 * PI * v).sin());
        r * (2.0 * PI * v).cos()
    }
}

/// Samples of the force: half-sine pulses at the hit times (and the double hit).
fn force(t: &HammerTest, n: usize) -> Vec<f64> {
    let dt = 1.0 / t.sample_rate_hz;
    let mut f = vec![0.0; n];
    let mut pulses: Vec<(f64, f64)> = t.hit_times_s.iter().map(|&s| (s, t.peak_force_n)).collect();
    if let Some((k, delay, frac)) = t.double_hit {
        if let Some(&s) = t.hit_times_s.get(k.saturating_sub(1)) {
            pulses.push((s + delay, frac * t.peak_force_n));
        }
    }
    for (start, amp) in pulses {
        let i0 = (start / dt).floor().max(0.0) as usize;
        let i1 = ((start + t.pulse_s) / dt).ceil() as usize;
        for (i, v) in f.iter_mut().enumerate().take(i1.min(n - 1) + 1).skip(i0) {
            let tau = i as f64 * dt - start;
            if tau > 0.0 && tau < t.pulse_s {
                *v += amp * (PI * tau / t.pulse_s).sin();
            }
        }
    }
    f
}

/// Force and acceleration of the test. Each mode's modal coordinate is integrated exactly for
/// a force that is linear between samples (first-order hold, through the matrix exponential of
/// the augmented system), so the only approximation is the force's interpolation.
pub fn simulate(modes: &[ModalTerm], t: &HammerTest) -> Simulated {
    let n = (t.duration_s * t.sample_rate_hz).round() as usize;
    let dt = 1.0 / t.sample_rate_hz;
    let f = force(t, n);
    let mut a = vec![0.0; n];
    for m in modes {
        if m.frequency_hz == 0.0 {
            // A rigid-body mode accelerates only while the hammer pushes.
            for (ai, fi) in a.iter_mut().zip(&f) {
                *ai += m.residue_per_kg * fi;
            }
            continue;
        }
        let w = 2.0 * PI * m.frequency_hz;
        let z = m.damping_ratio;
        // Augmented state [q, v, f, ḟ]: q' = v, v' = f − 2ζωv − ω²q, f' = ḟ, ḟ' = 0.
        let aug = Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0,
            -w * w,
            -2.0 * z * w,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ) * dt;
        let e = expm(&aug);
        let (mut q, mut v) = (0.0, 0.0);
        for k in 0..n {
            a[k] += m.residue_per_kg * (f[k] - 2.0 * z * w * v - w * w * q);
            if k + 1 < n {
                let slope = (f[k + 1] - f[k]) / dt;
                let s = e * Vector4::new(q, v, f[k], slope);
                q = s[0];
                v = s[1];
            }
        }
    }
    if let Some(c) = t.clip_fraction {
        let peak = a.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let lim = c * peak;
        a.iter_mut().for_each(|x| *x = x.clamp(-lim, lim));
    }
    let mut force_n = f;
    if let Some(db) = t.noise_db {
        let mut g = Gaussian::new(t.seed);
        for x in [&mut force_n, &mut a] {
            let peak = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let s = peak * 10f64.powf(-db / 20.0);
            x.iter_mut().for_each(|v| *v += s * g.next());
        }
    }
    Simulated {
        force_n,
        acceleration_m_s2: a,
    }
}
