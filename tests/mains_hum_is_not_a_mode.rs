//! Mains hum and its harmonics on the accelerometer are stationary lines, not modes: the
//! estimator fits them as stable poles of MPC 1 and near-zero damping (on main 50 to 300 Hz
//! were listed as modes), and the quiet stretch before the first hit shows them there already,
//! at the level they keep in the decay tails. Rule: in every seed of four, no mode within
//! 0.2 Hz of a harmonic, every true mode within 0.1 %, and every line set aside on a multiple
//! of the hum's fundamental with that fundamental (within 0.1 Hz); in at least three of the
//! four, a harmonic set aside. (The hum is 40 dB below the peak, at the level of the noise:
//! in some draws no hum line is fitted as a pole at all, and then it is nowhere, neither in
//! Table 2 nor set aside, which is right; the set-aside list is what cannot be wrong.)
#[path = "common/background.rs"]
mod background;
mod common;
use background::{estimate, every_mode_found, listed, Added, Mode, BASE};

fn check(modes: &[Mode], f0: f64) {
    let added = Added {
        hum: Some((f0, 9, 40.0)),
        ..Added::default()
    };
    let mut with_lines = 0;
    for n in 1..=4 {
        let seed = common::seed(n);
        let (_, e) = estimate(modes, &[2], &added, seed);
        let list = listed(&e);
        assert!(
            every_mode_found(&e, modes, 1e-3),
            "seed {seed}: a true mode is missing: {list:?}"
        );
        for m in &e.modes {
            let k = (m.frequency_hz / f0).round();
            assert!(
                (m.frequency_hz - k * f0).abs() > 0.2,
                "seed {seed}: the harmonic {:.2} Hz is listed as a mode: {list:?}",
                m.frequency_hz
            );
        }
        let h = &e.set_aside.harmonics;
        with_lines += usize::from(!h.is_empty());
        for l in h {
            assert!(
                (l.fundamental_hz - f0).abs() < 0.1
                    && (l.frequency_hz - l.order as f64 * f0).abs() < 0.1,
                "seed {seed}: {l:?}"
            );
        }
        eprintln!(
            "seed {seed}: harmonics set aside {:?}",
            h.iter()
                .map(|l| format!(
                    "{:.2} (×{}, {:.0} dB)",
                    l.frequency_hz, l.order, l.before_over_floor_db
                ))
                .collect::<Vec<_>>()
        );
    }
    assert!(
        with_lines >= 3,
        "a harmonic set aside in {with_lines} of 4 seeds (at least 3 needed)"
    );
}

#[test]
fn fifty_hertz_hum_with_harmonics_to_450_hz_is_set_aside_and_every_mode_kept() {
    check(BASE, 50.0);
}

#[test]
fn a_mode_three_hertz_from_a_sixty_hertz_harmonic_is_kept() {
    // 237 Hz, 3 Hz (half its half-power bandwidth) below the fourth harmonic.
    let mut modes = BASE.to_vec();
    modes[2].0 = 237.0;
    check(&modes, 60.0);
}
