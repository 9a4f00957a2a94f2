//! How close the estimator comes to the Cramér–Rao bound: for one damped sinusoid in white
//! noise (the spectrum of a 2 s record at 1 kHz fitted over 1–500 Hz), the RMS frequency error
//! of LSCF + selection + the maximum-likelihood refinement over 40 noise realisations against
//! the bound computed here from the Fisher information of the four parameters (amplitude,
//! decay rate, angular frequency, phase). Measured 0.93× (40 realisations: the RMS itself
//! scatters by ±11 %); LSCF's poles alone gave 1.78× (its linearised error weights the lines
//! by |A(z)|², so it is not the least-squares estimator).
mod common;
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;
use realfft::RealFftPlanner;
use rotormodal::modal::{refine, select, stabilization, Lscf, StabilityOptions};
use std::f64::consts::PI;

const FS: f64 = 1000.0;
const N: usize = 2000;
const F0: f64 = 50.3;
const ZETA: f64 = 0.01;
const NOISE: f64 = 0.02;

fn signal(t: f64) -> (f64, Vector4<f64>) {
    // s = A e^{−σt} cos(ωt + φ), A = 1, φ = 0.3; derivatives by A, σ, ω, φ.
    let w = 2.0 * PI * F0;
    let sigma = ZETA * w;
    let (a, phi) = (1.0, 0.3);
    let e = (-sigma * t).exp();
    let (c, s) = ((w * t + phi).cos(), (w * t + phi).sin());
    (
        a * e * c,
        Vector4::new(e * c, -t * a * e * c, -t * a * e * s, -a * e * s),
    )
}

/// √(F⁻¹)_ωω / 2π: the Cramér–Rao bound of the frequency, Hz.
fn frequency_bound_hz() -> f64 {
    let mut f = Matrix4::zeros();
    for k in 0..N {
        let (_, d) = signal(k as f64 / FS);
        f += d * d.transpose();
    }
    f /= NOISE * NOISE;
    let inv = f.try_inverse().expect("Fisher information invertible");
    inv[(2, 2)].sqrt() / (2.0 * PI)
}

#[test]
fn refined_frequency_errors_stay_within_one_and_a_half_times_the_cramer_rao_bound() {
    let bound = frequency_bound_hz();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(N);
    let mut gauss = common::gaussian(0x9e37_79b9_7f4a_7c15);
    let freqs: Vec<f64> = (0..=N / 2).map(|k| k as f64 * FS / N as f64).collect();
    // The default sweep: a noisy band needs over-modelling (the order-2 pole of one mode in
    // 500 Hz of noise is biased to ζ 0.4; from order ~16 on it settles).
    let o = StabilityOptions::default();
    let runs = 40;
    let mut sq = 0.0;

    for _ in 0..runs {
        let mut x: Vec<f64> = (0..N)
            .map(|k| signal(k as f64 / FS).0 + NOISE * gauss())
            .collect();
        let mut spec = fft.make_output_vec();
        fft.process(&mut x, &mut spec).unwrap();
        let spec: Vec<Complex64> = spec.iter().map(|c| c / FS).collect();
        let lscf = Lscf::new(&freqs, &[&spec], 1.0, FS / 2.0, 60).unwrap();
        let modes = select(&stabilization(&lscf, &o).unwrap(), &o);
        let poles: Vec<_> = modes.iter().map(|m| m.pole).collect();
        let refined = refine(&freqs, &[&spec], &poles, 1.0, FS / 2.0).unwrap();
        // The signal's ω is its damped angular frequency: compare with the pole's Im λ.
        let damped = refined
            .poles
            .iter()
            .map(|p| p.lambda().im / (2.0 * PI))
            .min_by(|a, b| (a - F0).abs().total_cmp(&(b - F0).abs()))
            .expect("the mode is found");
        sq += (damped - F0).powi(2);
    }
    let rms = (sq / runs as f64).sqrt();
    eprintln!(
        "RMS {rms:.3e} Hz, bound {bound:.3e} Hz, ratio {:.2}",
        rms / bound
    );
    // Below 0.6× would mean the bound is wrong (40 realisations scatter the RMS by ±11 %).
    assert!(
        rms <= 1.5 * bound && rms >= 0.6 * bound,
        "RMS frequency error {rms:.3e} Hz vs the Cramér–Rao bound {bound:.3e} Hz ({:.2}×)",
        rms / bound
    );
}
