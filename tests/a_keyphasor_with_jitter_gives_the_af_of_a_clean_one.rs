//! A square keyphasor whose edges scatter (a pickup's jitter, noise on the pulse) by about a
//! sample: the edge fit took the scatter for the quadratic's bias and narrowed its windows to
//! ±2–7 pulses, which left the speed to 0.3 % and smeared the Bode curve: the 2 % mode's AF
//! came out 23.8 ± 0.04 for 24.9 (4.6 % low, 28 standard errors). The scatter is now measured
//! (third differences of the edge times) and allowed for, and stated.

mod common;
use common::{gaussian, seed};
use num_complex::Complex64;
use rotormodal::order::analyze_runup;
use rotormodal::synth::{simulate_runup, Runup};
use std::f64::consts::PI;

fn mode(wn_rpm: f64, zeta: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let r = w * 30.0 / PI / wn_rpm;
        Complex64::new(50e-6 * r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * zeta * r)
    }
}

/// A square pulse of a tenth of the local period at each rising half-height crossing of the
/// smooth keyphasor `kp`, moved by `jitter_s` × a unit normal draw.
fn jittered_square(kp: &[f64], fs: f64, jitter_s: f64, next: &mut impl FnMut() -> f64) -> Vec<f64> {
    let mut edges = Vec::new();
    for j in 1..kp.len() {
        if kp[j - 1] < 2.5 && kp[j] >= 2.5 {
            let f = (2.5 - kp[j - 1]) / (kp[j] - kp[j - 1]);
            edges.push((j as f64 - 1.0 + f) / fs + jitter_s * next());
        }
    }
    let mut out = vec![0.0; kp.len()];
    for k in 0..edges.len().saturating_sub(1) {
        let width = 0.1 * (edges[k + 1] - edges[k]);
        let (a, b) = (
            (edges[k] * fs).ceil() as usize,
            ((edges[k] + width) * fs).ceil() as usize,
        );
        for v in out.iter_mut().take(b.min(kp.len())).skip(a) {
            *v = 5.0;
        }
    }
    out
}

fn options() -> rotormodal::order::RunupOptions {
    common::once_per_rev_order_1()
}

/// Rule, over 3 seeds (each its own jitter and noise): the jittered keyphasor's critical within
/// 0.05 % and its AF within 1.5 % of the same record's with the smooth keyphasor (whose edges
/// are interpolated to a small fraction of a sample), and the stated jitter within 20 % of the
/// 1 sample put in. Before, the AF was 4.6 % low on every seed.
#[test]
fn a_jittered_square_keyphasor_gives_the_speed_and_af_of_the_smooth_one() {
    let fs = 5120.0;
    let h = mode(2000.0, 0.02);
    for s in 0..3 {
        let r = Runup {
            start_rpm: 3000.0,
            end_rpm: 1000.0,
            duration_s: 30.0,
            sample_rate_hz: fs,
            pulses_per_rev: 1,
            missing_pulses: vec![],
            doubled_pulses: vec![],
            noise_db: Some(40.0),
            seed: seed(80 + s),
        };
        let sig = simulate_runup(&r, &[&h]);
        let mut g = gaussian(seed(90 + s));
        let square = jittered_square(&sig.keyphasor, fs, 1.0 / fs, &mut g);
        let ch = [("x", sig.channels[0].as_slice())];
        let clean = analyze_runup(("keyphasor", &sig.keyphasor), &ch, fs, &options()).unwrap();
        let jit = analyze_runup(("keyphasor", &square), &ch, fs, &options()).unwrap();
        let (c0, c1) = (&clean.channels[0].criticals, &jit.channels[0].criticals);
        assert_eq!((c0.len(), c1.len()), (1, 1), "{c0:#?} {c1:#?}");
        let (af0, af1) = (
            c0[0].amplification_factor.unwrap(),
            c1[0].amplification_factor.unwrap(),
        );
        let fit = jit.profile.edge_fit.expect("square edges are smoothed");
        eprintln!(
            "seed {s}: smooth {:.2} rpm AF {af0:.2}; jittered {:.2} rpm AF {af1:.2} ({:.2} %), jitter stated {:.2} samples, speed to {:.3} %",
            c0[0].speed_rpm,
            c1[0].speed_rpm,
            100.0 * (af1 / af0 - 1.0),
            fit.edge_jitter_samples,
            100.0 * fit.speed_error_relative
        );
        assert!((c1[0].speed_rpm / c0[0].speed_rpm - 1.0).abs() < 5e-4);
        assert!((af1 / af0 - 1.0).abs() < 0.015, "AF {af1} for {af0}");
        assert!((fit.edge_jitter_samples - 1.0).abs() < 0.2, "{fit:?}");
    }
}
