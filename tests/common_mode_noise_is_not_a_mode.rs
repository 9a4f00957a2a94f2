//! Noise that two accelerometers share (a floor's vibration: narrowband at 14.25 and 256.5 Hz,
//! and broadband) is in both FRFs alike; a pole fitted to it is stable with a shape of MPC 1.
//! The noise measured before the first hit predicts how far such noise stands in H1, and a
//! pole that stands less than 10 dB above it is set aside (`not_excited`). Rule (every seed
//! of four): no mode within 2 Hz of either resonance of the noise, every true mode within
//! 0.1 %; and nothing of the noise listed as a suspension mode.
#[path = "common/background.rs"]
mod background;
mod common;
use background::{estimate, every_mode_found, listed, Added, BASE};

#[test]
fn poles_of_noise_common_to_two_accelerometers_are_not_modes() {
    let noise = [(14.25, 0.01), (256.5, 0.005)];
    let added = Added {
        common: Some((noise.to_vec(), 34.0)),
        ..Added::default()
    };
    for n in 1..=4 {
        let seed = common::seed(n);
        let (_, e) = estimate(BASE, &[2, 1], &added, seed);
        let list = listed(&e);
        assert!(
            every_mode_found(&e, BASE, 1e-3),
            "seed {seed}: a true mode is missing: {list:?} (set aside {:?})",
            e.set_aside.not_excited
        );
        for m in &e.modes {
            assert!(
                noise.iter().all(|(f, _)| (m.frequency_hz - f).abs() > 2.0),
                "seed {seed}: noise at {:.2} Hz listed as a mode: {list:?}",
                m.frequency_hz
            );
        }
        assert!(
            e.set_aside.suspension_modes.is_empty(),
            "seed {seed}: {:?}",
            e.set_aside.suspension_modes
        );
        eprintln!(
            "seed {seed}: set aside {:?}",
            e.set_aside
                .not_excited
                .iter()
                .map(|p| format!("{:.2} Hz ({:.1} dB)", p.frequency_hz, p.peak_to_noise_db))
                .collect::<Vec<_>>()
        );
    }
}
