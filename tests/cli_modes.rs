//! The `modes` and `scan` commands end to end, and their errors on bad rotor files.
mod common;
use assert_cmd::Command;
use predicates::prelude::*;

fn rotormodal() -> Command {
    Command::cargo_bin("rotormodal").unwrap()
}

#[test]
fn modes_json_lists_flexible_frequencies_and_counts_rigid_body_modes() {
    let v = common::cli_json(&[
        "modes",
        "models/exciter.toml",
        "--count",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(v["rigid_body_modes"], 2);
    let f: Vec<f64> = v["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 5);
    assert!(f.windows(2).all(|w| w[0] < w[1]));
    assert!((f[0] - 111.4).abs() / 111.4 < 0.007);
}

#[test]
fn set_turns_a_free_end_into_springs() {
    let args = [
        "modes",
        "models/stepped-rotor.toml",
        "--fmax",
        "600",
        "--format",
        "json",
        "--set",
        "shaft.left.k_w=1e8",
        "--set",
        "shaft.left.k_theta=1e8",
        "--set",
        "shaft.right.k_w=1e8",
        "--set",
        "shaft.right.k_theta=1e8",
    ];
    let out = rotormodal()
        .args(args)
        .current_dir(common::repo(""))
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["rigid_body_modes"], 0);
    let f: Vec<f64> = v["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // Table 4, third case: 50.4, 120.2, 558.4 Hz.
    assert_eq!(f.len(), 3);
    for (g, p) in f.iter().zip([50.4, 120.2, 558.4]) {
        assert!((g - p).abs() / p < 0.0025, "{g} vs {p}");
    }
}

#[test]
fn shapes_and_plots_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg, scan_csv, scan_svg) = (
        dir.path().join("s.csv"),
        dir.path().join("s.svg"),
        dir.path().join("h.csv"),
        dir.path().join("h.svg"),
    );
    rotormodal()
        .args(["modes", "models/exciter.toml", "--count", "3"])
        .arg("--shapes")
        .arg(&csv)
        .arg("--plot")
        .arg(&svg)
        .current_dir(common::repo(""))
        .assert()
        .success()
        .stdout(predicate::str::contains("rigid-body"));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("mode,frequency_hz,body,x_m,w,phi_rad"));
    assert!(text.contains(",armature,"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    rotormodal()
        .args([
            "scan",
            "models/stepped-rotor.toml",
            "--fmin",
            "100",
            "--fmax",
            "1500",
            "--points",
            "200",
        ])
        .arg("--out")
        .arg(&scan_csv)
        .arg("--plot")
        .arg(&scan_svg)
        .current_dir(common::repo(""))
        .assert()
        .success();
    let rows = std::fs::read_to_string(&scan_csv).unwrap();
    assert_eq!(rows.lines().count(), 201);
    // h dips at the first two natural frequencies (513.7 and 1257.3 Hz).
    let h: Vec<(f64, f64)> = rows
        .lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[0].parse().unwrap(), c[1].parse().unwrap())
        })
        .collect();
    let local_min: Vec<f64> = h
        .windows(3)
        .filter(|w| w[1].1 < w[0].1 && w[1].1 < w[2].1)
        .map(|w| w[1].0)
        .collect();
    assert!(
        local_min.iter().any(|f| (f - 513.7).abs() < 8.0),
        "{local_min:?}"
    );
    assert!(
        local_min.iter().any(|f| (f - 1257.3).abs() < 8.0),
        "{local_min:?}"
    );
}

/// Writes a rotor file with one line replaced and runs `modes` on it.
fn bad_rotor(replace: (&str, &str), expect: &[&str]) {
    let text = std::fs::read_to_string(common::repo("models/exciter.toml")).unwrap();
    assert!(
        text.contains(replace.0),
        "test setup: `{}` not in the model",
        replace.0
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, text.replacen(replace.0, replace.1, 1)).unwrap();
    let out = rotormodal().arg("modes").arg(&path).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for e in expect {
        assert!(err.contains(e), "expected `{e}` in: {err}");
    }
}

#[test]
fn negative_length_is_rejected_naming_the_field() {
    bad_rotor(
        (
            "{ length = 190,   outer_diameter = 180 },",
            "{ length = -190,   outer_diameter = 180 },",
        ),
        &["shaft.sections[1].length", "positive length", "-190 mm"],
    );
}

#[test]
fn zero_length_is_rejected_naming_the_field() {
    bad_rotor(
        ("{ length = 282,", "{ length = 0,"),
        &["shaft.sections[0].length", "0 mm"],
    );
}

#[test]
fn inner_diameter_not_below_outer_is_rejected() {
    bad_rotor(
        (
            "outer_diameter = 625, inner_diameter = 220.4",
            "outer_diameter = 625, inner_diameter = 625",
        ),
        &[
            "sleeves.armature.sections[0].inner_diameter",
            "less than the outer diameter",
        ],
    );
}

#[test]
fn unknown_material_is_rejected_with_a_suggestion() {
    bad_rotor(
        ("material = \"armature\"", "material = \"armatur\""),
        &["sleeves.armature", "armatur", "did you mean `armature`"],
    );
}

#[test]
fn sleeve_outside_the_shaft_is_rejected() {
    bad_rotor(
        ("start = 849.5", "start = 2000"),
        &["sleeves.armature.start", "lies on the shaft"],
    );
}

#[test]
fn unknown_field_is_rejected_with_its_line() {
    bad_rotor(
        (
            "poisson_ratio = 0.3\n",
            "poisson_ratio = 0.3\npoison_ratio = 0.3\n",
        ),
        &["bad.toml", "line", "unknown field `poison_ratio`"],
    );
}

#[test]
fn unknown_length_unit_is_rejected() {
    bad_rotor(
        ("length = \"mm\"", "length = \"inch\""),
        &["bad.toml", "inch"],
    );
}

#[test]
fn unknown_set_path_is_rejected_with_a_suggestion() {
    for (set, words) in [
        (
            "sleeves.armature.contact.k_thete=1",
            ["k_thete", "did you mean `k_theta`"],
        ),
        (
            "sleeves.rotor.start=1",
            ["no sleeve named `rotor`", "armature"],
        ),
    ] {
        let (code, _, err) = common::cli(&["modes", "models/exciter.toml", "--set", set]);
        assert_eq!(code, Some(2));
        assert!(words.iter().all(|w| err.contains(w)), "{err}");
    }
}

#[test]
fn empty_and_missing_files_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty.toml");
    std::fs::write(&empty, "").unwrap();
    let out = rotormodal().arg("modes").arg(&empty).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("empty.toml"));
    let out = rotormodal()
        .args(["modes", "no/such/rotor.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/rotor.toml"));
}

/// A count the search cannot reach in reasonable time (its cost grows as the count squared)
/// is refused at once with the limit and the way to ask for more, not left to run for hours.
#[test]
fn a_million_modes_are_refused_at_once_with_the_limit_and_the_band_to_use_instead() {
    rotormodal()
        .args(["modes", "models/exciter.toml", "--count", "1000000"])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("1 to 1000 modes").and(predicate::str::contains("1000000")),
        );
}
