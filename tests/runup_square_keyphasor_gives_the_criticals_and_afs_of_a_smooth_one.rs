//! A keyphasor with vertical edges (a square pulse, as many real tachometers give): each edge
//! is known only to the sample it falls on, so each revolution's period carries up to a
//! sample of error (0.7 % of the speed at 2000 rpm and 5120 Hz). The speed profile must still
//! place the criticals and their amplification factors as a smooth pulse does.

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

/// Seeds per damping; every one must pass, at any `ROTORMODAL_SEED_OFFSET`. The bounds are
/// the (critical speed 0.3 %, AF 10 %) against the closed form's peak 2000/√(1 − 2ζ²)
/// rpm and AF 1/(2ζ). At 2560 Hz with the edge times used as interpolated (each a sample's
/// fraction off), the 2 % mode's AF came out 73–76 % high and the 8 % mode's peak up to 1.2 %
/// off on every seed (the error is the tachometer's, not the noise's), so the test fails
/// without the smoothed profile; with it, speed within 0.01 % and AF within 3 %.
const SEEDS: u64 = 3;

#[test]
fn a_square_keyphasor_gives_the_two_and_eight_percent_criticals_and_their_afs() {
    let mut worst = (0.0_f64, 0.0_f64);
    for zeta in [0.02, 0.08] {
        let h = mode(2000.0, zeta);
        let peak = 2000.0 / (1.0 - 2.0 * zeta * zeta).sqrt();
        for s in 0..SEEDS {
            let r = Runup {
                start_rpm: 3000.0,
                end_rpm: 1000.0,
                duration_s: 60.0,
                sample_rate_hz: 2560.0,
                pulses_per_rev: 1,
                missing_pulses: vec![37],
                doubled_pulses: vec![411],
                noise_db: Some(40.0),
                seed: common::seed(40 + s),
            };
            let sig = simulate_runup(&r, &[&h]);
            // The raised-cosine edges thresholded at half height: vertical edges on samples.
            let square: Vec<f64> = common::squared(&sig.keyphasor);
            let o = common::once_per_rev_order_1();
            let res = analyze_runup(
                ("keyphasor", &square),
                &[("x", &sig.channels[0])],
                r.sample_rate_hz,
                &o,
            )
            .unwrap();
            assert_eq!(res.profile.repairs.missing, 1);
            assert_eq!(res.profile.repairs.doubled, 1);
            let fit = res.profile.edge_fit.expect("vertical edges are smoothed");
            assert!(fit.speed_error_relative < 1e-3, "{fit:?}");
            let c = &res.channels[0].criticals;
            assert_eq!(c.len(), 1, "ζ {zeta} seed {s}: {c:#?}");
            let speed_err = c[0].speed_rpm / peak - 1.0;
            let af = c[0].amplification_factor.expect("both half-power points");
            let af_err = af * 2.0 * zeta - 1.0;
            eprintln!(
                "square keyphasor ζ {zeta} seed {s}: speed {:+.3} %, AF {af:.2} ({:+.1} %)",
                100.0 * speed_err,
                100.0 * af_err
            );
            worst = (worst.0.max(speed_err.abs()), worst.1.max(af_err.abs()));
            assert!(speed_err.abs() < 0.003, "ζ {zeta} seed {s}: {speed_err}");
            assert!(af_err.abs() < 0.10, "ζ {zeta} seed {s}: AF {af}");
        }
    }
    eprintln!(
        "square keyphasor: worst speed {:.3} %, AF {:.1} %",
        100.0 * worst.0,
        100.0 * worst.1
    );
}
