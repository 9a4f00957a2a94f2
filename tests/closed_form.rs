//! Closed-form solutions of uniform beams.
mod common;
use common::*;
use rotormodal::model::ExactSolver;
use std::f64::consts::PI;

const EB: &str = "[theory]\nshear_deformation = false\nrotary_inertia = false";

/// n-th positive root of cos x cosh x = 1 (free-free Euler–Bernoulli beam), by bisection
/// in ((n + 1/2)π − 0.5, (n + 1/2)π + 0.5), written as cos x − 1/cosh x to stay finite.
fn free_free_root(n: usize) -> f64 {
    let c = (n as f64 + 0.5) * PI;
    let g = |x: f64| x.cos() - 1.0 / x.cosh();
    let (mut a, mut b) = (c - 0.5, c + 0.5);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if g(a).signum() == g(m).signum() {
            a = m
        } else {
            b = m
        }
    }
    0.5 * (a + b)
}

#[test]
fn free_free_uniform_beam_in_euler_bernoulli_limit_matches_beta_l() {
    let (l, d) = (2.0, 0.05);
    let r = uniform_beam(l, d, "free", "free", EB);
    let beta_l: Vec<f64> = (1..=5).map(free_free_root).collect();
    let (e, rho) = (210e9, 7800.0);
    let a = PI * d * d / 4.0;
    let i = PI * d.powi(4) / 64.0;
    let f = first_modes(&r, 5);
    assert!((beta_l[0] - 4.730_040_745).abs() < 1e-8);
    for (k, (&got, bl)) in f.iter().zip(beta_l).enumerate() {
        let expect = bl * bl / (2.0 * PI * l * l) * (e * i / (rho * a)).sqrt();
        assert!(rel(got, expect) < 1e-8, "mode {}: {got} vs {expect}", k + 1);
    }
    assert_eq!(ExactSolver::new(&r).rigid_body_modes(), 2);
}

/// Lower root of the Timoshenko dispersion relation for the wavenumber k (simply supported
/// mode n has k = nπ/L):
/// (ρAω² − κGAk²)(ρIω² − EIk² − κGA) = (κGAk)².
fn timoshenko_pinned(n: usize, l: f64, d: f64) -> f64 {
    let (e, rho, nu) = (210e9, 7800.0, 0.3);
    let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    let g = e / (2.0 * (1.0 + nu));
    let (a, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    let k = n as f64 * PI / l;
    let kga = kappa * g * a;
    let aa = rho * a * rho * i;
    let bb = rho * a * (e * i * k * k + kga) + rho * i * kga * k * k;
    let cc = kga * e * i * k.powi(4);
    let w2 = 2.0 * cc / (bb + (bb * bb - 4.0 * aa * cc).sqrt());
    w2.sqrt() / (2.0 * PI)
}

#[test]
fn simply_supported_timoshenko_beam_matches_its_frequency_equation() {
    // Stubby (L/D = 5) so that shear and rotary inertia matter by tens of percent.
    let (l, d) = (1.0, 0.2);
    let r = uniform_beam(l, d, "pinned", "pinned", "");
    let f = first_modes(&r, 6);
    for (k, &got) in f.iter().enumerate() {
        let expect = timoshenko_pinned(k + 1, l, d);
        assert!(rel(got, expect) < 1e-8, "mode {}: {got} vs {expect}", k + 1);
    }
    assert_eq!(ExactSolver::new(&r).rigid_body_modes(), 0);
}

#[test]
fn simply_supported_mode_shapes_are_sines() {
    let (l, d) = (1.0, 0.2);
    let r = uniform_beam(l, d, "pinned", "pinned", "");
    let s = ExactSolver::new(&r);
    for (n, f) in first_modes(&r, 3).into_iter().enumerate() {
        let m = s.mode_shape(f, 200).unwrap();
        let k = (n + 1) as f64 * PI / l;
        // Compare with c sin(kx), c fitted by least squares (the samples need not hit the peak).
        let num: f64 = m.shaft.iter().map(|p| p.w * (k * p.x_m).sin()).sum();
        let den: f64 = m.shaft.iter().map(|p| (k * p.x_m).sin().powi(2)).sum();
        let c = num / den;
        assert!((c.abs() - 1.0).abs() < 1e-3);
        for p in &m.shaft {
            let expect = c * (k * p.x_m).sin();
            assert!(
                (p.w - expect).abs() < 1e-7,
                "mode {} at x={}: {} vs {}",
                n + 1,
                p.x_m,
                p.w,
                expect
            );
        }
    }
}

#[test]
fn clamped_free_euler_bernoulli_cantilever_matches_beta_l() {
    let (l, d) = (0.8, 0.02);
    let r = uniform_beam(l, d, "clamped", "free", EB);
    let beta_l = [1.875_104_069, 4.694_091_133, 7.854_757_438, 10.995_540_73];
    let (a, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    for (k, (&got, bl)) in first_modes(&r, 4).iter().zip(beta_l).enumerate() {
        let expect = bl * bl / (2.0 * PI * l * l) * (210e9 * i / (7800.0 * a)).sqrt();
        assert!(rel(got, expect) < 1e-8, "mode {}: {got} vs {expect}", k + 1);
    }
}
