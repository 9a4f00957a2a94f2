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

/// How many decay times τ = 1/(ζω) of the longest-ringing mode the synthesis period extends
/// past the recording: its wrap-around is e^(−40) ≈ 4e-18 of the response.
const DECAYS_PADDED: f64 = 40.0;

/// Longest synthesis period, as a multiple of the recording: a mode that rings longer than
/// this allows (ζ of 1e-5 and less) wraps its end into the start, as a structure still ringing
/// from an earlier test would.
const MAX_PERIOD_RECORDINGS: usize = 16;

/// Force and acceleration of the test, as a data acquisition with anti-aliasing filters
/// records them: the force samples are those of the half-sine pulses, the structure responds to
/// their band-limited interpolation, so that in the band the sampled response is exactly the
/// modal accelerance Σ R (iω)² / (ω_r² − ω² + 2iζω_rω) applied to the sampled force. The
/// response is synthesised in the frequency domain over a period padded with DECAYS_PADDED
/// decay times of the longest-ringing mode (a real FFT, planned once). (An exact time-domain
/// integration for a force linear between samples, as this synthesis once did, drives the
/// structure with a force whose spectrum is the samples' times sinc²(πf/fs): every FRF then
/// comes out sinc²-low, 17 % at a quarter of the sample rate.)
pub fn simulate(modes: &[ModalTerm], t: &HammerTest) -> Simulated {
    let n = (t.duration_s * t.sample_rate_hz).round() as usize;
    let f = force(t, n);
    let mut a = accelerance_response(modes, &f, t.sample_rate_hz);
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

/// The response to `f` (sampled at `fs`) of the modal accelerance of `modes`, through a real FFT
/// over the padded period.
fn accelerance_response(modes: &[ModalTerm], f: &[f64], fs: f64) -> Vec<f64> {
    use num_complex::Complex64;
    let n = f.len();
    if n == 0 {
        return Vec::new();
    }
    let tau_s = modes
        .iter()
        .filter(|m| m.frequency_hz > 0.0)
        .map(|m| 1.0 / (m.damping_ratio * 2.0 * PI * m.frequency_hz))
        .fold(0.0, f64::max);
    let pad = ((DECAYS_PADDED * tau_s * fs).ceil() as usize).min(MAX_PERIOD_RECORDINGS * n);
    // Even, with small prime factors: RustFFT is fastest there.
    let period = (n + pad.max(2)).next_multiple_of(1024);
    let mut planner = realfft::RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(period);
    let inverse = planner.plan_fft_inverse(period);
    let mut buffer = forward.make_input_vec();
    buffer[..n].copy_from_slice(f);
    let mut spectrum = forward.make_output_vec();
    forward
        .process(&mut buffer, &mut spectrum)
        .expect("buffer lengths come from the plan");
    let last = spectrum.len() - 1;
    for (k, x) in spectrum.iter_mut().enumerate() {
        let w = 2.0 * PI * k as f64 * fs / period as f64;
        let h: Complex64 = modes
            .iter()
            .map(|m| {
                if m.frequency_hz == 0.0 {
                    // A rigid-body mode: a = F/m while the hammer pushes.
                    return Complex64::new(m.residue_per_kg, 0.0);
                }
                let wr = 2.0 * PI * m.frequency_hz;
                let d = Complex64::new(wr * wr - w * w, 2.0 * m.damping_ratio * wr * w);
                m.residue_per_kg * (-w * w) / d
            })
            .sum();
        *x *= h / period as f64;
        // The inverse of a real signal's spectrum has real ends (the period is even).
        if k == 0 || k == last {
            x.im = 0.0;
        }
    }
    inverse
        .process(&mut spectrum, &mut buffer)
        .expect("buffer lengths come from the plan");
    buffer.truncate(n);
    buffer
}
