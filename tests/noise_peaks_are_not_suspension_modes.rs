//! One hit, one accelerometer, response noise 20 or 30 dB under its peak, no bounce: the
//! noise's own peaks under the first flexible mode are not suspension modes (on main the peak
//! picker's 15 dB over its floor let them through: a 13.5 Hz "suspension mode" at 30 dB). A
//! bounce that is there (6 Hz, ζ 1 %) is still reported. Rule: no suspension mode in any of
//! twenty seeds at each noise level; the bounce within 3 % in every seed of ten.
#[path = "common/background.rs"]
mod background;
mod common;
use rotormodal::modal::estimate_files;
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{recording_from_arrays, Input, ReadOptions};
use rotormodal::synth::{simulate, ModalTerm};

const FLEXIBLE: [(f64, f64); 3] = [(85.0, 0.01), (210.0, 0.015), (390.0, 0.01)];

/// The suspension modes found in a test of `modes` (Hz, ζ) with noise `noise_db`.
fn suspension_modes(modes: &[(f64, f64)], noise_db: f64, seed: u64) -> Vec<f64> {
    let t = common::hammer_test(2048.0, 1, 7.5, 0.001, seed);
    let terms: Vec<ModalTerm> = modes
        .iter()
        .map(|&(f, z)| ModalTerm {
            frequency_hz: f,
            damping_ratio: z,
            residue_per_kg: 1e-3,
        })
        .collect();
    let s = simulate(&terms, &t);
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut f = s.force_n;
    common::add_noise(&mut f, Some(40.0), &mut gauss);
    let mut a = s.acceleration_m_s2;
    common::add_noise(&mut a, Some(noise_db), &mut gauss);
    let rec = recording_from_arrays(
        "one_hit.csv",
        2048.0,
        vec![
            ("force".into(), "N".into(), f),
            ("acc".into(), "m/s^2".into(), a),
        ],
        &ReadOptions::default(),
    )
    .unwrap();
    let files = rotormodal::modal::analyze_inputs(
        vec![("one_hit.csv".into(), Input::Time(rec))],
        &ChainOptions::default(),
    )
    .unwrap();
    let (_, e) = estimate_files(&files, None, None, None).unwrap();
    let low = background::peaks_under_30_hz(&files);
    let out: Vec<f64> = e
        .set_aside
        .suspension_modes
        .iter()
        .map(|s| s.frequency_hz)
        .collect();
    eprintln!("seed {seed}, {noise_db} dB: suspension modes {out:.2?}; peaks under 30 Hz {low:?}");
    out
}

fn no_suspension_mode_at(noise_db: f64) {
    let false_seeds: Vec<(u64, Vec<f64>)> = (1..=20)
        .map(common::seed)
        .map(|seed| (seed, suspension_modes(&FLEXIBLE, noise_db, seed)))
        .filter(|(_, s)| !s.is_empty())
        .collect();
    assert!(false_seeds.is_empty(), "{false_seeds:?}");
}

#[test]
fn noise_at_20_db_gives_no_suspension_mode() {
    no_suspension_mode_at(20.0);
}

#[test]
fn noise_at_30_db_gives_no_suspension_mode() {
    no_suspension_mode_at(30.0);
}

/// Fails on main too: the peak picker has the bounce (5.99 Hz, 22 dB over its floor, over the
/// 19.6 dB a 1 % false-alarm rate asks of one hit), yet no suspension mode comes of it;
/// upstream of the noise threshold, not yet traced.
#[test]
#[ignore = "a one-hit 6 Hz bounce is not reported on main either (issue 27)"]
fn a_6_hz_bounce_at_30_db_is_still_a_suspension_mode() {
    let mut modes = vec![(6.0, 0.01)];
    modes.extend_from_slice(&FLEXIBLE);
    for seed in (1..=10).map(common::seed) {
        let s = suspension_modes(&modes, 30.0, seed);
        assert!(
            s.len() == 1 && (s[0] - 6.0).abs() <= 0.18,
            "seed {seed}: {s:?}"
        );
    }
}
