//! A noise-free record (a synthetic file of floats, no noise added) with a square keyphasor:
//! the phasors' own noise is then nearly zero, and what is left of error in the 1× phase is
//! the tachometer's (each vertical edge known only to its sample, smoothed by the edge fit).
//! A critical must stand out of that, not only of the phasor noise.

mod common;
use num_complex::Complex64;
use rotormodal::order::analyze_runup;
use rotormodal::synth::{simulate_runup, Runup};
use std::f64::consts::PI;

/// Unbalance response of one mode: r²/(1 − r² + 2iζr), r = Ω/ω (rpm).
fn mode(wn_rpm: f64, zeta: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let r = w * 30.0 / PI / wn_rpm;
        Complex64::new(50e-6 * r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * zeta * r)
    }
}

#[test]
fn a_noise_free_square_keyphasor_coast_down_lists_its_one_critical_and_no_phantom() {
    for (fs, duration, zeta) in [
        (5120.0, 24.0, 0.02),
        (2560.0, 60.0, 0.02),
        (5120.0, 24.0, 0.08),
        (25600.0, 12.0, 0.02),
    ] {
        let h = mode(2000.0, zeta);
        let peak = 2000.0 / (1.0 - 2.0 * zeta * zeta).sqrt();
        let r = Runup {
            start_rpm: 3600.0,
            end_rpm: 600.0,
            duration_s: duration,
            sample_rate_hz: fs,
            pulses_per_rev: 1,
            missing_pulses: vec![],
            doubled_pulses: vec![],
            noise_db: None,
            seed: 1,
        };
        // The Y probe 90° after the X one: the same whirl seen a quarter turn later.
        let hy = |w: f64| h(w) * Complex64::new(0.0, -1.0);
        let sig = simulate_runup(&r, &[&h, &hy]);
        let square: Vec<f64> = common::squared(&sig.keyphasor);
        let o = common::once_per_rev_order_1();
        let res = analyze_runup(
            ("keyphasor", &square),
            &[("x", &sig.channels[0]), ("y", &sig.channels[1])],
            fs,
            &o,
        )
        .unwrap();
        for ch in &res.channels {
            let c = &ch.criticals;
            let listed: Vec<(f64, Option<f64>)> = c
                .iter()
                .map(|c| (c.speed_rpm, c.amplification_factor))
                .collect();
            println!("fs {fs} ζ {zeta} {}: {listed:?}", ch.name);
            // One mode, one critical: every other listed speed is a phantom.
            assert_eq!(c.len(), 1, "fs {fs} ζ {zeta} {}: {c:#?}", ch.name);
            let err = c[0].speed_rpm / peak - 1.0;
            assert!(err.abs() < 3e-3, "speed {} for {peak}", c[0].speed_rpm);
            let af = c[0].amplification_factor.expect("both half-power points");
            assert!(
                (af * 2.0 * zeta - 1.0).abs() < 0.1,
                "AF {af} for {}",
                0.5 / zeta
            );
        }
    }
}
