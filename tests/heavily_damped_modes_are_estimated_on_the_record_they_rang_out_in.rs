//! Three heavily damped modes (ζ 5, 8 and 10 %, as on rotors in fluid-film bearings or with
//! damped joints) from a roving-hammer test with hits 2 s apart at 40 dB: they ring out in
//! about 0.3 s, and the first record (1.5 s, set before any mode is known) is mostly noise,
//! which buries their broad peaks (main before this test: two of three found, 1 % off, MPC
//! 0.73). The estimator's second look (`modal::ringdown`) shortens the record to what the
//! slowest mode found needs and estimates again: every mode within the hammer cases'
//! bandwidth-scaled tolerance (0.05 % × ζ/1 %: the Cramér–Rao bound grows with the
//! half-power bandwidth 2ζf), damping within 10 %, MAC ≥ 0.99, in every one of eight seeds.
mod common;
use common::roving::{recordings_at, Mode};
use rotormodal::modal::mac;

const MODES: &[Mode] = &[
    (100.0, 0.05, [1.0, 0.6, -0.4]),
    (180.0, 0.08, [0.6, -1.0, 0.5]),
    (350.0, 0.10, [-0.4, 0.5, 1.0]),
];

#[test]
fn three_modes_of_five_to_ten_percent_damping_are_found_on_the_shortened_records() {
    let mut failures = Vec::new();
    for n in 0..8 {
        let seed = common::seed(300 + n);
        let inputs = recordings_at(MODES, &[(2560.0, 2.0); 3], 3, 40.0, seed, &|_, _| 0.0);
        let (e, note) = common::roving::estimate(inputs);
        assert!(
            note.as_deref().is_some_and(|n| n.contains("shortened")),
            "seed {seed}: the records were not shortened ({note:?})"
        );
        let found: Vec<String> = e
            .modes
            .iter()
            .map(|m| {
                format!(
                    "{:.2} Hz ζ {:.2} %",
                    m.frequency_hz,
                    100.0 * m.damping_ratio
                )
            })
            .collect();
        println!("seed {seed}: {}", found.join(", "));
        if e.modes.len() != MODES.len() {
            failures.push(format!(
                "seed {seed}: {} modes for 3 ({found:?})",
                e.modes.len()
            ));
            continue;
        }
        for ((f, z, shape), m) in MODES.iter().zip(&e.modes) {
            let df = (m.frequency_hz - f).abs() / f;
            let dz = (m.damping_ratio - z).abs() / z;
            let measured: Vec<num_complex::Complex64> = m
                .shape
                .iter()
                .map(|c| num_complex::Complex64::new(c.re, c.im))
                .collect();
            let truth: Vec<num_complex::Complex64> = shape
                .iter()
                .map(|&s| num_complex::Complex64::new(s, 0.0))
                .collect();
            let m_ac = mac(&measured, &truth);
            if df > 0.0005 * (z / 0.01) || dz > 0.10 || m_ac < 0.99 {
                failures.push(format!(
                    "seed {seed}: {f} Hz mode at {:.3} Hz ({:.3} %), ζ {:.2} % ({:.1} % off), MAC {m_ac:.4}",
                    m.frequency_hz,
                    100.0 * df,
                    100.0 * m.damping_ratio,
                    100.0 * dz
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A lightly damped mode among the heavily damped ones: at 60 Hz, ζ 0.5 % rings 80 dB down
/// in 4.9 s, and the 3.7 s record stays as it is, with no note; at 520 Hz the same ζ rings
/// out in 0.56 s, the record is shortened, and that mode is found as well as on the long
/// record (within 0.05 % and 10 %).
#[test]
fn a_lightly_damped_mode_among_them_keeps_what_it_needs() {
    for (f, shortened) in [(60.0, false), (520.0, true)] {
        let mut modes = MODES.to_vec();
        modes.push((f, 0.005, [1.0, -0.5, 0.8]));
        let inputs = recordings_at(
            &modes,
            &[(2560.0, 4.0); 3],
            3,
            40.0,
            common::seed(1),
            &|_, _| 0.0,
        );
        let (e, note) = common::roving::estimate(inputs);
        assert_eq!(note.is_some(), shortened, "{f} Hz: {note:?}");
        assert!(
            e.modes
                .iter()
                .any(|m| (m.frequency_hz - f).abs() < 0.0005 * f
                    && (m.damping_ratio - 0.005).abs() < 0.0005),
            "the {f} Hz mode: {:?}",
            e.modes
                .iter()
                .map(|m| (m.frequency_hz, m.damping_ratio))
                .collect::<Vec<_>>()
        );
    }
}
