//! A noisy rpm channel (the speed itself, white noise of 1 % of the top speed per sample, as
//! the run-up trial's): the speed is smoothed to the resolution its noise allows and its noise
//! propagated into the criticals' standard errors, and the drift of the angle integrated from
//! it is no "critical found by its phase". Before: 2004.8 ± 0.1 rpm for 2000.8 (29 SE), AF
//! 23.41 ± 0.04 for 24.96 (38 SE), and two phantom criticals.
mod common;
use num_complex::Complex64;
use rotormodal::order::{
    analyze_runup, CriticalOptions, RunupAnalysis, RunupOptions, TachKind, TachOptions,
    TrackOptions,
};
use rotormodal::synth::{simulate_runup, Runup};

fn mode(wn_rpm: f64, zeta: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let r = w * 30.0 / std::f64::consts::PI / wn_rpm;
        1e-4 * Complex64::new(r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * zeta * r)
    }
}

/// 3600 → 600 rpm in 20 s at 5120 Hz through a 2 % mode at 2000 rpm, 40 dB on the response;
/// the tachometer an rpm channel with white noise `rpm_noise` × 3600 rpm per sample.
fn run(seed: u64, rpm_noise: f64) -> RunupAnalysis {
    let r = Runup {
        start_rpm: 3600.0,
        end_rpm: 600.0,
        duration_s: 20.0,
        sample_rate_hz: 5120.0,
        pulses_per_rev: 1,
        missing_pulses: vec![],
        doubled_pulses: vec![],
        noise_db: Some(40.0),
        seed,
    };
    let h = mode(2000.0, 0.02);
    let s = simulate_runup(&r, &[&h]);
    let mut g = common::gaussian(seed.wrapping_mul(7919).max(1));
    let rpm: Vec<f64> = (0..r.len())
        .map(|i| {
            let t = i as f64 / r.sample_rate_hz;
            r.speed_rad_s(t) * 30.0 / std::f64::consts::PI + rpm_noise * 3600.0 * g()
        })
        .collect();
    let o = RunupOptions {
        tach: TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Rpm,
        },
        track: TrackOptions::default(),
        critical: CriticalOptions::default(),
        probes: None,
    };
    analyze_runup(
        ("rpm", &rpm),
        &[("x", &s.channels[0])],
        r.sample_rate_hz,
        &o,
    )
    .unwrap()
}

/// Five seeds, every one must pass: one critical (no phase-only phantom: their phase drift
/// stood 1.4–2.9 times the angle's wander against the 5 required), its speed and AF within
/// 3 of their standard errors of the same response read with a clean rpm channel (a 3-SE
/// miss has a chance of 0.3 % per draw, 1.3 % over five).
#[test]
fn a_noisy_rpm_channel_gives_one_critical_within_three_standard_errors_of_the_clean_ones() {
    for n in 0..5 {
        let seed = common::seed(70 + n);
        let clean = &run(seed, 0.0).channels[0].criticals;
        assert_eq!(clean.len(), 1, "{clean:?}");
        let noisy_run = run(seed, 0.01);
        let ch = &noisy_run.channels[0];
        assert_eq!(
            ch.criticals.len(),
            1,
            "seed {n}: {:?} {:?}",
            ch.criticals,
            ch.notes
        );
        let (c, k) = (&ch.criticals[0], &clean[0]);
        let dz = (c.speed_rpm - k.speed_rpm) / c.speed_se_rpm;
        let (af, af_k) = (
            c.amplification_factor.unwrap(),
            k.amplification_factor.unwrap(),
        );
        let az = (af - af_k) / c.amplification_factor_se.unwrap();
        eprintln!(
            "seed {n}: {:.2} ± {:.2} rpm (clean {:.2}), AF {af:.2} ± {:.2} (clean {af_k:.2})",
            c.speed_rpm,
            c.speed_se_rpm,
            k.speed_rpm,
            c.amplification_factor_se.unwrap()
        );
        assert!(dz.abs() < 3.0, "speed {dz:.1} SE off");
        assert!(az.abs() < 3.0, "AF {az:.1} SE off");
        assert!(noisy_run.profile.rpm_noise.unwrap().speed_sd_rpm > 0.0);
    }
}
