//! Every iterative loop has a limit. An identification's starts are whole fits, and a count
//! past `MAX_STARTS` is refused before any is run (exit 2, naming `--starts`), not run for
//! hours.
mod common;

#[test]
fn a_billion_starts_are_refused_naming_the_flag_and_the_limit() {
    let d = tempfile::tempdir().unwrap();
    let measured = d.path().join("measured.txt");
    std::fs::write(&measured, "103.1\n173.4\n").unwrap();
    let (code, _, stderr) = common::cli(&[
        "identify",
        "models/exciter.toml",
        "--free",
        "materials.armature.density",
        "--measured",
        measured.to_str().unwrap(),
        "--starts",
        "1000000000",
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    for part in ["--starts", "1 to 1000", "1000000000"] {
        assert!(stderr.contains(part), "`{part}` missing from: {stderr}");
    }
}

/// A band is counted before its modes are located (Sylvester's law): one of 10⁹ Hz holds
/// millions and would bisect for hours; refused with the count (exit 2).
#[test]
fn a_band_of_millions_of_modes_is_refused_with_its_count() {
    let (code, _, stderr) = common::cli(&["modes", "models/exciter.toml", "--fmax", "1e9"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("at most 1000 modes") && stderr.contains("modes between 0 and"),
        "{stderr}"
    );
}
