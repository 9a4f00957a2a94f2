//! Every iterative loop has a limit: an identification's starts are whole fits, and a count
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
