//! A record that ends just past a critical, or just before it, is not a record without a
//! critical: the peak is found when the amplitude has turned down before the end, and where it
//! has not, the channel says that the record ends too near a peak to decide.

mod common;
use num_complex::Complex64;
use rotormodal::order::{
    analyze_runup, CriticalOptions, RunupOptions, TachKind, TachOptions, TrackOptions,
};
use rotormodal::synth::{simulate_runup, Runup};

/// One mode's unbalance response r²/(1 − r² + 2iζr), r = Ω/ω (rpm).
fn mode(rpm_n: f64, zeta: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let r = w * 30.0 / std::f64::consts::PI / rpm_n;
        Complex64::new(r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * zeta * r) * 1e-5
    }
}

/// The closed form's amplitude peak, rpm: r = 1/√(1 − 2ζ²).
fn peak_rpm(rpm_n: f64, zeta: f64) -> f64 {
    rpm_n / (1.0 - 2.0 * zeta * zeta).sqrt()
}

#[test]
fn a_coastdown_starting_near_a_critical_finds_it_or_says_it_cannot_decide() {
    // Rule: for 2 % and 5 % modes, coast-downs starting 2 % below to 3 % above the peak, 40 dB,
    // 3 seeds each: a start at least 1 % above the peak must list the critical within 0.3 %;
    // every other start lists it within 0.3 % or says the amplitude still rises at the top.
    // No record is left with neither.
    for (zeta, rpm_n) in [(0.02, 2000.0), (0.05, 2400.0)] {
        let peak = peak_rpm(rpm_n, zeta);
        for frac in [-0.02, -0.005, 0.0, 0.005, 0.01, 0.02, 0.03] {
            for s in 0..3 {
                let start = peak * (1.0 + frac);
                let r = Runup {
                    start_rpm: start,
                    end_rpm: 0.5 * peak,
                    duration_s: 12.0,
                    sample_rate_hz: 5120.0,
                    pulses_per_rev: 1,
                    missing_pulses: vec![],
                    doubled_pulses: vec![],
                    noise_db: Some(40.0),
                    seed: common::seed(100 + s),
                };
                let h = mode(rpm_n, zeta);
                let sig = simulate_runup(&r, &[&h]);
                let o = RunupOptions {
                    tach: TachOptions {
                        pulses_per_rev: 1,
                        kind: TachKind::Pulses,
                    },
                    track: TrackOptions::default(),
                    critical: CriticalOptions::default(),
                    probes: None,
                };
                let a = analyze_runup(
                    ("keyphasor", &sig.keyphasor),
                    &[("x", &sig.channels[0])],
                    r.sample_rate_hz,
                    &o,
                )
                .unwrap();
                let ch = &a.channels[0];
                let found = ch
                    .criticals
                    .iter()
                    .any(|c| (c.speed_rpm / peak - 1.0).abs() < 0.003);
                let wrong: Vec<f64> = ch
                    .criticals
                    .iter()
                    .map(|c| c.speed_rpm)
                    .filter(|v| (v / peak - 1.0).abs() >= 0.003)
                    .collect();
                let says = ch.notes.iter().any(|n| n.contains("still rises"));
                let what = format!(
                    "ζ {zeta}, start {start:.0} rpm (peak {peak:.0}), seed {s}: criticals {:?}, notes {:?}",
                    ch.criticals.iter().map(|c| c.speed_rpm).collect::<Vec<_>>(),
                    ch.notes
                );
                assert!(wrong.is_empty(), "a critical off the peak: {what}");
                // A peak the record does not bracket (no AF) states a standard error that
                // covers its distance from the truth (3 SE): a one-flank fit put one 2.1 rpm
                // low with an SE of 0.03 where the record started 0.46 % above the peak.
                for c in ch
                    .criticals
                    .iter()
                    .filter(|c| c.amplification_factor.is_none())
                {
                    let off = (c.speed_rpm - peak).abs();
                    eprintln!(
                        "ζ {zeta} start {frac:+} seed {s}: unbracketed {:.1} ± {:.1} rpm, {off:.1} rpm off",
                        c.speed_rpm, c.speed_se_rpm
                    );
                    assert!(off <= 3.0 * c.speed_se_rpm, "{what}: {c:#?}");
                }
                if frac >= 0.01 {
                    assert!(found, "missed: {what}");
                } else {
                    assert!(found || says, "neither found nor said: {what}");
                }
            }
        }
    }
}
