//! A mode that noise split into two poles, one of which the excitation screen sets aside, is
//! fitted again without that half (`modal/refit.rs`). The draw is fixed: the exciter hit at
//! A, B and C, response at C, 20 dB, synth seeds 25 312–25 314 (offset 4242's repeat 7 of
//! `tests/uncertainties_match_the_scatter.rs`), where the third mode (216.361 Hz) came out at
//! 215.636 Hz with a spread of 0.29 Hz beside a pole at 217.38 Hz set aside as unexcited: 2.5
//! spreads and 6.6 reported standard uncertainties off, and it pulled the identified k_w 5
//! standard errors away.
mod common;

const POINTS: [(&str, f64); 3] = [("A", 0.02), ("B", 1.57), ("C", 3.12)];
/// The exact model's third flexible mode of `models/exciter.toml`, Hz (README's `modes`).
const MODE_3_HZ: f64 = 216.3609;

#[test]
fn the_third_mode_lies_within_its_spread_of_the_truth_and_the_set_aside_half_is_still_reported() {
    let dir = tempfile::tempdir().unwrap();
    let rotor = common::repo("models/exciter.toml");
    let mut files = Vec::new();
    for (k, (name, x)) in POINTS.iter().enumerate() {
        let out = dir.path().join(format!("hit-{name}.wav"));
        let (code, _, err) = common::cli(&[
            "synth",
            rotor.to_str().unwrap(),
            "--hit",
            &x.to_string(),
            "--response",
            "3.12",
            "--modes",
            "5",
            "--noise-db",
            "20",
            "--seed",
            &(25_312 + k).to_string(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(0), "{err}");
        files.push(out.display().to_string());
    }
    let mut args = vec!["peaks"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--fmax", "1000", "--format", "json", "--quiet"]);
    let v = common::cli_json(&args);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 5, "{modes:#?}");
    let m = &modes[2];
    let f = m["frequency_hz"].as_f64().unwrap();
    let spread = m["frequency_spread_hz"].as_f64().unwrap();
    // Rule: within one spread across orders of the truth (it was 2.5 spreads off).
    assert!(
        (f - MODE_3_HZ).abs() <= spread,
        "mode 3 at {f:.3} ± {spread:.3} Hz against {MODE_3_HZ} Hz"
    );
    // The half set aside is still said to be set aside, with its evidence.
    let aside = v["not_excited"].as_array().unwrap();
    assert!(
        aside
            .iter()
            .any(|p| (p["frequency_hz"].as_f64().unwrap() - 217.38).abs() < 0.1),
        "{aside:#?}"
    );
}
