//! Hammer responses of structures with complex (non-proportionally damped) modes: the
//! accelerance Σ_r (iω)² [R_r/(iω − λ_r) + R_r*/(iω − λ_r*)] with complex residues R_r,
//! applied to the sampled force in the frequency domain over a period padded past the
//! ringing (as `synth::simulate` does for real residues).
use num_complex::Complex64;
use std::f64::consts::PI;

/// A mode: frequency Hz, damping ratio, and the complex residue at one hit/response pair in
/// (m/s²)/N × rad/s units of R (the pole-residue form's R).
#[derive(Clone, Copy, Debug)]
pub struct ComplexTerm {
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    pub residue: Complex64,
}

impl ComplexTerm {
    pub fn lambda(&self) -> Complex64 {
        let w = 2.0 * PI * self.frequency_hz;
        let z = self.damping_ratio;
        Complex64::new(-z * w, w * (1.0 - z * z).sqrt())
    }
}

/// The residue R of a mass-normalised real mode φ(hit)φ(response) = `r_per_kg` turned by
/// `phase_rad`: r e^{iθ} / (2iω_d), so that θ = 0 is `synth`'s real mode.
pub fn residue(frequency_hz: f64, damping_ratio: f64, r_per_kg: f64, phase_rad: f64) -> Complex64 {
    let wd = 2.0 * PI * frequency_hz * (1.0 - damping_ratio * damping_ratio).sqrt();
    r_per_kg * Complex64::from_polar(1.0, phase_rad) / Complex64::new(0.0, 2.0 * wd)
}

/// The acceleration response to the force `f` sampled at `fs`.
pub fn response(modes: &[ComplexTerm], f: &[f64], fs: f64) -> Vec<f64> {
    let n = f.len();
    let tau_s = modes
        .iter()
        .map(|m| 1.0 / (m.damping_ratio * 2.0 * PI * m.frequency_hz))
        .fold(0.0, f64::max);
    let pad = ((40.0 * tau_s * fs).ceil() as usize).min(16 * n);
    let period = (n + pad.max(2)).next_multiple_of(1024);
    let mut planner = realfft::RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(period);
    let inverse = planner.plan_fft_inverse(period);
    let mut buffer = forward.make_input_vec();
    buffer[..n].copy_from_slice(f);
    let mut spectrum = forward.make_output_vec();
    forward.process(&mut buffer, &mut spectrum).unwrap();
    let last = spectrum.len() - 1;
    for (k, x) in spectrum.iter_mut().enumerate() {
        let s = Complex64::new(0.0, 2.0 * PI * k as f64 * fs / period as f64);
        let h: Complex64 = modes
            .iter()
            .map(|m| {
                let l = m.lambda();
                s * s * (m.residue / (s - l) + m.residue.conj() / (s - l.conj()))
            })
            .sum();
        *x *= h / period as f64;
        if k == 0 || k == last {
            x.im = 0.0;
        }
    }
    inverse.process(&mut spectrum, &mut buffer).unwrap();
    buffer.truncate(n);
    buffer
}
