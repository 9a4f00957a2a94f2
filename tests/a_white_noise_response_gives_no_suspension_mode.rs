//! A roving-hammer test of three flexible modes (80, 200, 420 Hz, ζ 1 %) with white noise on
//! force and response, 20 and 30 dB below each channel's peak, one hit per recording: there
//! is no suspension mode, and none may be reported. The peak picker's 15 dB over its floor
//! (the 10th percentile, 10 dB under the noise's mean) is cleared by noise on dozens of lines
//! at 20 dB; on main every such test listed one or two "suspension modes" at 5–8 Hz from
//! those peaks. Now a peak-picker candidate must stand where noise reaches with probability
//! 1 % over the lines searched (`suspension::clear_of_noise_db`).
//!
//! Rule: over 10 seeds at each level, at most one test with a suspension mode (each seed's
//! candidates are tested at 1 % together), and at 30 dB the flexible modes all found (within 0.5 %).
mod common;
use common::roving::{recordings_at, Mode};

const MODES: &[Mode] = &[
    (80.0, 0.01, [1.0, 0.6, -0.4]),
    (200.0, 0.01, [0.6, -1.0, 0.5]),
    (420.0, 0.01, [-0.4, 0.5, 1.0]),
];

#[test]
fn white_noise_on_a_hammer_test_is_not_a_suspension_mode() {
    for db in [20.0, 30.0] {
        let mut with_suspension = Vec::new();
        for n in 0..10 {
            let seed = common::seed(400 + n);
            let inputs = recordings_at(MODES, &[(2560.0, 4.0); 3], 1, db, seed, &|_, _| 0.0);
            let e = common::roving::estimate(inputs);
            // At 20 dB one hit does not always give the 80 Hz mode (issue 27's 20 dB rows):
            // the modes are asked at 30 dB only.
            for (f, ..) in MODES.iter().filter(|_| db >= 30.0) {
                assert!(
                    e.modes
                        .iter()
                        .any(|m| (m.frequency_hz - f).abs() <= 5e-3 * f),
                    "{db} dB, seed {seed}: the {f} Hz mode: {:?}",
                    e.modes.iter().map(|m| m.frequency_hz).collect::<Vec<_>>()
                );
            }
            let s = &e.set_aside.suspension_modes;
            if !s.is_empty() {
                println!("{db} dB, seed {seed}: {s:?}");
                with_suspension.push(seed);
            }
        }
        println!(
            "{db} dB: a suspension mode in {} of 10 tests",
            with_suspension.len()
        );
        assert!(
            with_suspension.len() <= 1,
            "{db} dB: suspension modes from noise in seeds {with_suspension:?}"
        );
    }
}
