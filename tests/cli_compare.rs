//! `compare` and `modes --method fe` end to end.
mod common;
use assert_cmd::Command;

#[test]
fn compare_against_fe_is_within_0_01_percent_on_the_exciter() {
    let v = common::cli_json(&["compare", "models/exciter.toml", "--format", "json"]);
    assert_eq!(v["modes"].as_array().unwrap().len(), 10);
    assert!(v["max_abs_difference_pct"].as_f64().unwrap() < 0.01);
}

#[test]
fn compare_against_a_published_list_reproduces_the_table4_fem_column_with_six_sevenths() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ansys.json");
    std::fs::write(&file, r#"{"frequencies_hz": [512.9, 1251.7, 2017.4, 2694.5, 3194.1, 3766.2, 4281.7, 4344.6, 4546.5]}"#).unwrap();
    let v = common::cli_json(&[
        "compare",
        "models/stepped-rotor.toml",
        "--against",
        file.to_str().unwrap(),
        "--set",
        "materials.steel.shear_coefficient=0.857142857142857",
        "--format",
        "json",
    ]);
    assert_eq!(v["modes"].as_array().unwrap().len(), 9);
    assert!(v["max_abs_difference_pct"].as_f64().unwrap() < 0.12, "{v}");
}

#[test]
fn modes_by_fe_prints_the_same_json_keys_as_the_exact_method() {
    let v = common::cli_json(&[
        "modes",
        "models/stepped-rotor.toml",
        "--method",
        "fe",
        "--count",
        "4",
        "--element-length",
        "0.01",
        "--format",
        "json",
    ]);
    assert_eq!(v["rigid_body_modes"], 2);
    let f = v["frequencies_hz"].as_array().unwrap();
    assert_eq!(f.len(), 4);
    assert!((f[0].as_f64().unwrap() - 513.7).abs() < 1.0);
}

#[test]
fn bad_reference_list_is_an_input_error_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ref.csv");
    std::fs::write(&file, "frequency_hz\n512.9\nabc\n").unwrap();
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .args([
            "compare",
            "models/stepped-rotor.toml",
            "--against",
            file.to_str().unwrap(),
        ])
        .current_dir(common::repo(""))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("ref.csv") && err.contains("line 3") && err.contains("abc"),
        "{err}"
    );
}
