//! A mode whose frequency drifts as its amplitude decays (a joint or clamp that softens with
//! amplitude) puts two poles on one peak of a linear fit. With one shape over the FRFs (here a
//! single accelerometer) nothing tells them from one mode: the estimator reports one mode,
//! its spread covering both poles, and says why (`modal/merge.rs`). Main gave two confident
//! modes on the real ARTS-Lab cantilever (6.609 and 6.638 Hz, spreads 0.004 Hz) and on the
//! synthetic drift below.
mod common;
use rotormodal::modal::{analyze_inputs, analyze_test, estimate_files, ModalEstimate};
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{recording_from_arrays, ForceChannel, Input, ReadOptions};
use std::f64::consts::PI;
use std::path::PathBuf;

/// The modes of `e` within `half_width_hz` of `f_hz`.
fn near(e: &ModalEstimate, f_hz: f64, half_width_hz: f64) -> Vec<(f64, f64)> {
    e.modes
        .iter()
        .filter(|m| (m.frequency_hz - f_hz).abs() <= half_width_hz)
        .map(|m| (m.frequency_hz, m.frequency_spread_hz))
        .collect()
}

#[test]
fn the_real_cantilevers_first_mode_is_one_mode_at_6_62_hz() {
    let Some(p) = common::realworld("arts-lab-cantilever-beam-impulse/timeseries_data.lvm") else {
        return;
    };
    let files = analyze_test(&[p], &ReadOptions::default(), &ChainOptions::default()).unwrap();
    let (_, e) = estimate_files(&files, None, None, None).unwrap();
    // Rule: one mode within 0.2 Hz of the published 6.62 Hz (its two decimals: within
    // 0.01 Hz), its spread covering the published value within two spreads, and a note.
    let first = near(&e, 6.62, 0.2);
    assert_eq!(first.len(), 1, "first modes {first:?}");
    let (f, spread) = first[0];
    assert!((f - 6.62).abs() <= 0.01, "{f} Hz");
    assert!((f - 6.62).abs() <= 2.0 * spread, "{f} ± {spread} Hz");
    assert!(
        e.warnings
            .iter()
            .any(|w| w.contains("one mode where the fit put poles")),
        "{:?}",
        e.warnings
    );
    // The other two published modes are untouched.
    for t in [41.4, 116.9] {
        assert_eq!(near(&e, t, 0.5).len(), 1, "{t} Hz in {:?}", e.modes);
    }
}

/// A free decay after one impulse, 30 s at 2048 Hz, one accelerometer, no force: a mode at
/// `f0` whose frequency rises by `drift` (relative) and whose decay rate doubles as its
/// amplitude A falls (f = f0 (1 + drift (1 − A)), σ = ζ2πf0 (1 + 2(1 − A)), ζ 0.4 %: the
/// cantilever's rising frequency and quickening decay), and a linear mode at 73 Hz (ζ 0.3 %),
/// with white noise 60 dB below the first mode's amplitude.
fn drifting_decay(f0: f64, drift: f64, seed: u64) -> Vec<(PathBuf, Input)> {
    let fs = 2048.0;
    let n = (30.0 * fs) as usize;
    let start = fs as usize;
    let (sigma0, z2, f2) = (0.004 * 2.0 * PI * f0, 0.003, 73.0);
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let (mut a, mut phase) = (1.0f64, 0.0f64);
    let x: Vec<f64> = (0..n)
        .map(|k| {
            let noise = 1e-3 * gauss();
            if k < start {
                return noise;
            }
            let t = (k - start) as f64 / fs;
            let y =
                a * phase.cos() + 0.3 * (-z2 * 2.0 * PI * f2 * t).exp() * (2.0 * PI * f2 * t).cos();
            a *= (-sigma0 * (1.0 + 2.0 * (1.0 - a)) / fs).exp();
            phase += 2.0 * PI * f0 * (1.0 + drift * (1.0 - a)) / fs;
            y + noise
        })
        .collect();
    let read = ReadOptions {
        force: ForceChannel::None,
        ..ReadOptions::default()
    };
    let name = "drift.csv";
    let rec = recording_from_arrays(
        name,
        fs,
        vec![("acceleration".into(), "m/s^2".into(), x)],
        &read,
    )
    .unwrap();
    vec![(PathBuf::from(name), Input::Time(rec))]
}

#[test]
fn a_mode_drifting_almost_one_percent_as_it_decays_is_one_mode_covering_its_drift() {
    // Main gave two or three modes on 11.9–12.2 Hz with spreads of 0.01–0.03 Hz. Rule, in
    // every one of five seeds: one mode within 2 % of 12 Hz, whose two spreads reach both
    // the start frequency f0 and the end one f0 (1 + drift); the linear 73 Hz mode one mode
    // within 0.05 %.
    let (f0, drift) = (12.0, 0.008);
    for n in 1..=5 {
        let seed = common::seed(n);
        let files =
            analyze_inputs(drifting_decay(f0, drift, seed), &ChainOptions::default()).unwrap();
        let (_, e) = estimate_files(&files, None, None, None).unwrap();
        let got = near(&e, f0, 0.02 * f0);
        assert_eq!(got.len(), 1, "seed {seed}: {got:?}");
        let (f, spread) = got[0];
        for end in [f0, f0 * (1.0 + drift)] {
            assert!(
                (f - end).abs() <= 2.0 * spread,
                "seed {seed}: {f} ± {spread} Hz"
            );
        }
        let linear = near(&e, 73.0, 0.5);
        assert_eq!(linear.len(), 1, "seed {seed}: {linear:?}");
        assert!(
            (linear[0].0 - 73.0).abs() <= 0.0005 * 73.0,
            "seed {seed}: {linear:?}"
        );
    }
}
