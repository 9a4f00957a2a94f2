//! `runup --pulses-per-rev N --against --unbalance M`: with N pulses per revolution and
//! none distinguished, θ = 0 is the record's first pulse, which may be any of the N marks,
//! so a fitted unbalance angle is known only to a multiple of 360°/N. The run-up trial's
//! 2-pulse coast-down printed the angle bare, 180° from the truth, beside a heading that said
//! "phases are relative to the start"; now the JSON carries `phase_ambiguity_deg` (in `tach`
//! and `against`), the table gives the other angle, and the sentence above it says why.
mod common;
use common::{cli, cli_json, seed};

const ROTOR: &str = common::EXCITER_BEARINGS;
const DAMPING: [&str; 4] = common::BEARING_DAMPING;
/// The unbalance's angle put in, degrees.
const TRUTH_DEG: f64 = 40.0;

/// Degrees from `a` to `b` wrapped into (−180, 180].
fn diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

/// The coast-down of seed `s` with `pulses` keyphasor pulses per revolution, run by `runup`
/// as JSON and as text.
fn run(s: u64, pulses: usize, dir: &std::path::Path) -> (serde_json::Value, String) {
    let wav = dir.join(format!("k{pulses}-{s}.wav")).display().to_string();
    let (sd, n) = (s.to_string(), pulses.to_string());
    let unbalance = format!("2.2105:0.002:{TRUTH_DEG}");
    let mut a = vec![
        "synth",
        ROTOR,
        "--runup",
        "--rpm",
        "1800:2600",
        "--duration",
        "8",
        "--fs",
        "10240",
        "--unbalance",
        &unbalance,
        "--probe-at",
        "2.95",
        "--noise-db",
        "40",
        "--keyphasor-pulses",
        &n,
        "--seed",
        &sd,
        "--out",
        &wav,
    ];
    a.extend(DAMPING);
    let (code, _, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    let mut a = vec![
        "runup",
        &wav,
        "--pulses-per-rev",
        &n,
        "--rotor",
        ROTOR,
        "--against",
        "--unbalance",
        "2.2105",
    ];
    a.extend(DAMPING);
    let (code, text, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    a.extend(["--format", "json"]);
    (cli_json(&a), String::from_utf8(text).unwrap())
}

/// Rules, over 3 seeds each with 1 and 2 pulses per revolution. One pulse: ambiguity 0, the
/// fitted angle within 1° of the truth (its noise at 40 dB is a few hundredths of a degree),
/// no caveat. Two pulses: `phase_ambiguity_deg` 180 in `tach` and `against`; the fitted
/// angle or the one 180° from it within 1° of the truth; the table row gives both, and the
/// sentence above it says the angle is known only to a multiple of 180°.
#[test]
fn two_pulses_per_revolution_give_the_angle_to_a_multiple_of_180_degrees_and_say_so() {
    let dir = tempfile::tempdir().unwrap();
    for n in 0..3 {
        let s = seed(440 + n);
        for pulses in [1usize, 2] {
            let (v, text) = run(s, pulses, dir.path());
            let r = &v["runups"][0];
            let amb = r["tach"]["phase_ambiguity_deg"].as_f64().unwrap();
            assert_eq!(
                r["against"]["phase_ambiguity_deg"].as_f64(),
                Some(amb),
                "seed {s}"
            );
            let angles: Vec<f64> = r["against"]["bode"]
                .as_array()
                .unwrap()
                .iter()
                .map(|b| b["unbalance_angle_deg"].as_f64().unwrap())
                .collect();
            assert!(!angles.is_empty(), "seed {s}: no Bode fit");
            eprintln!("seed {s}, {pulses} pulse(s): angles {angles:?}, ambiguity {amb}");
            if pulses == 1 {
                assert_eq!(amb, 0.0, "seed {s}");
                for a in &angles {
                    assert!(diff(*a, TRUTH_DEG).abs() < 1.0, "seed {s}: {a}");
                }
                assert!(!text.contains("known only to a multiple"), "{text}");
            } else {
                assert_eq!(amb, 180.0, "seed {s}");
                for a in &angles {
                    let off = diff(*a, TRUTH_DEG)
                        .abs()
                        .min(diff(*a + 180.0, TRUTH_DEG).abs());
                    assert!(off < 1.0, "seed {s}: {a}");
                    let other = diff(*a + 180.0, 0.0);
                    assert!(
                        text.contains(&format!("{a:.1} or {other:.1}")),
                        "seed {s}: the row of {a:.1} does not give {other:.1}:\n{text}"
                    );
                }
                assert!(
                    text.contains("the angle is known only to a multiple of 180°"),
                    "{text}"
                );
            }
        }
    }
}
