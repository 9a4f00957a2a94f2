//! LSCF + stabilization + LSFD on FRFs whose modes and shapes are known: every mode found, no
//! spurious one, frequencies, damping and shapes within the stated tolerances, without noise
//! and with 1 % complex noise on every line (a signal-to-noise ratio of 40 dB at every
//! frequency, as an averaged H1 of a hammer test has it; noise relative to the largest peak
//! would bury the 6 %-damped mode, 66 dB below the 0.05 % one, in these receptances).
mod common;
use num_complex::Complex64;
use rotormodal::modal::{
    analyze_test, mac, residues, select, stabilization, Lscf, StabilityOptions, TestFrfs,
};
use std::f64::consts::PI;

/// (frequency Hz, damping ratio, shape at the three points): a light and a heavy mode, two
/// modes 1 % apart, one with a node at point 2.
const MODES: &[(f64, f64, [f64; 3])] = &[
    (100.0, 0.010, [1.0, 0.6, -0.4]),
    (150.0, 0.0005, [0.5, -1.0, 0.8]),
    (300.0, 0.020, [1.0, 0.0, 0.7]),
    (303.0, 0.020, [0.3, 1.0, -0.9]),
    (600.0, 0.060, [-0.8, 0.9, 1.0]),
];

/// Receptance FRFs at the three points for a hit at point 0, mass-normalised modes, on
/// 0.25 Hz lines to 1 kHz; `noise` is the complex noise's RMS relative to |H| at each line.
fn frfs(noise: f64, seed: u64) -> (Vec<f64>, Vec<Vec<Complex64>>) {
    let f: Vec<f64> = (0..=4000).map(|k| 0.25 * k as f64).collect();
    let mut gauss = common::gaussian(seed.max(1));
    let h: Vec<Vec<Complex64>> = (0..3)
        .map(|p| {
            let clean: Vec<Complex64> = f
                .iter()
                .map(|&fk| {
                    let w = 2.0 * PI * fk;
                    MODES
                        .iter()
                        .map(|(fr, z, s)| {
                            let wr = 2.0 * PI * fr;
                            s[p] * s[0] / Complex64::new(wr * wr - w * w, 2.0 * z * wr * w)
                        })
                        .sum()
                })
                .collect();
            let sigma = noise / 2f64.sqrt();
            clean
                .into_iter()
                .map(|c| c * Complex64::new(1.0 + sigma * gauss(), sigma * gauss()))
                .collect()
        })
        .collect();
    (f, h)
}

fn estimate(noise: f64, seed: u64) -> Vec<(f64, f64, Vec<Complex64>, f64)> {
    let (f, h) = frfs(noise, seed);
    let refs: Vec<&[Complex64]> = h.iter().map(|v| v.as_slice()).collect();
    let o = StabilityOptions::default();
    let lscf = Lscf::new(&f, &refs, 50.0, 900.0, *o.orders.last().unwrap()).unwrap();
    let diagram = stabilization(&lscf, &o).unwrap();
    let modes = select(&diagram, &o);
    let poles: Vec<_> = modes.iter().map(|m| m.pole).collect();
    let shapes = residues(&f, &refs, &poles, 50.0, 900.0).unwrap();
    shapes
        .into_iter()
        .map(|s| (s.pole.frequency_hz, s.pole.damping_ratio, s.shape, s.mpc))
        .collect()
}

fn check(noise: f64, seed: u64, f_tol: f64, z_tol: f64, mac_min: f64) {
    let found = estimate(noise, seed);
    let list: Vec<String> = found
        .iter()
        .map(|(f, z, _, _)| format!("{f:.3} Hz ζ {z:.5}"))
        .collect();
    assert_eq!(found.len(), MODES.len(), "noise {noise}: {list:?}");
    for ((fr, zr, s), (f, z, shape, _)) in MODES.iter().zip(&found) {
        assert!(
            (f - fr).abs() / fr < f_tol,
            "{fr} Hz found at {f} ({list:?})"
        );
        assert!((z - zr).abs() / zr < z_tol, "{fr} Hz: ζ {z} vs {zr}");
        let truth: Vec<Complex64> = s.iter().map(|x| Complex64::new(*x, 0.0)).collect();
        let m = mac(shape, &truth);
        assert!(m >= mac_min, "{fr} Hz: MAC {m}");
    }
}

#[test]
fn noise_free_frfs_give_every_mode_exactly() {
    check(0.0, 1, 1e-5, 1e-3, 0.9999);
}

#[test]
fn frfs_with_40_db_noise_give_every_mode_within_the_field_s_tolerances() {
    for seed in 1..=5 {
        check(0.01, seed, 5e-4, 0.10, 0.99);
    }
}

/// RMS of what a cubic in iω leaves of `h` over the lines `k` (a background without a
/// resonance): the estimator-independent check of the 901 Hz mode.
fn cubic_background_rms(f: &[f64], h: &[Complex64], k: std::ops::Range<usize>) -> f64 {
    let s: Vec<Complex64> = k.clone().map(|i| Complex64::new(0.0, f[i] / 1e3)).collect();
    let a = nalgebra::DMatrix::from_fn(k.len(), 4, |r, c| s[r].powi(c as i32));
    let b = nalgebra::DVector::from_iterator(k.len(), k.clone().map(|i| h[i]));
    let svd = a.clone().svd(true, true);
    let x = svd.solve(&b, 1e-12).unwrap();
    ((&b - &a * &x).norm_squared() / k.len() as f64).sqrt()
}

/// The pyuff FRFs (a free-free beam, hammer roving over three points, one accelerometer) hold
/// the beam's six bending modes and, at point 3 only, a seventh resonance at 901 Hz on the
/// skirt of the 958 Hz mode: a circle in the Nyquist plane over 900-902 Hz (Re H from −0.43
/// to −0.69, Im to −0.23 against a line-to-line scatter of 0.01), no |H| peak (the peak
/// picker misses it), likely a torsional or in-plane mode excited off the beam's axis. It is
/// checked here without the estimator: a cubic background over 880-924 Hz leaves 5× more at
/// point 3 than at points 1 and 2.
#[test]
fn the_pyuff_measured_frfs_give_the_six_bending_modes_and_the_weak_one_at_point_3() {
    let Some(p) = common::realworld("ladisk-pyuff-measured-frf-uff58/measurement.uff") else {
        return;
    };
    let files = analyze_test(
        &[p],
        &Default::default(),
        &rotormodal::signal::analysis::ChainOptions::default(),
    )
    .unwrap();
    let test = TestFrfs::gather(&files).unwrap();
    let f = &test.frequencies_hz;
    let at = |i: usize| {
        let k = f.partition_point(|x| *x < 880.0);
        cubic_background_rms(f, &test.frfs[i], k..k + 45)
    };
    let (r1, r2, r3) = (at(0), at(1), at(2));
    assert!(r3 > 5.0 * r1.max(r2), "background rms {r1} {r2} {r3}");
    let e = test
        .estimate(Some(20.0), Some(990.0), &StabilityOptions::default())
        .unwrap();
    let found: Vec<f64> = e.modes.iter().map(|m| m.frequency_hz).collect();
    assert_eq!(found.len(), 7, "seven modes, no spurious one: {found:?}");
    for (g, target) in found
        .iter()
        .zip([51.5, 142.2, 278.7, 460.4, 687.2, 901.0, 958.5])
    {
        assert!((g - target).abs() < 1.0, "{target} Hz found at {g}");
    }
    for m in &e.modes {
        // Lightly damped modes of a beam are real: MPC near 1 at all three points.
        assert!(m.mpc > 0.98, "{:.1} Hz: MPC {}", m.frequency_hz, m.mpc);
        assert_eq!(m.shape.len(), 3, "a component at each of the three points");
    }
    let weak = &e.modes[5].shape;
    let norm = |c: &rotormodal::modal::ShapeComponent| c.re.hypot(c.im);
    assert!(
        norm(&weak[2]) > 0.99 && norm(&weak[0]).max(norm(&weak[1])) < 0.2,
        "901 Hz: seen at point 3 only ({weak:?})"
    );
}
