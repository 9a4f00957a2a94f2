//! A file copied for another hit point (another name, the same samples) would give both
//! points the same shape component without a word; the campaign warns, naming both.
mod common;

#[test]
fn a_copy_of_hit_a_given_for_hit_b_is_warned_about_naming_both_files() {
    let d = tempfile::tempdir().unwrap();
    let src = common::repo("recordings/exciter");
    for f in ["hit-A.csv", "hit-C.wav"] {
        std::fs::copy(src.join(f), d.path().join(f)).unwrap();
    }
    std::fs::copy(src.join("hit-A.csv"), d.path().join("hit-A-copy.csv")).unwrap();
    let toml = std::fs::read_to_string(src.join("test.toml"))
        .unwrap()
        .replace("hit-B.wav", "hit-A-copy.csv")
        .replace(
            "../../models/exciter.toml",
            common::repo("models/exciter.toml").to_str().unwrap(),
        );
    let campaign = d.path().join("test.toml");
    std::fs::write(&campaign, toml).unwrap();
    let (code, stdout, stderr) = common::cli(&["-q", "run", campaign.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stderr}");
    let out = String::from_utf8_lossy(&stdout);
    let line = out
        .lines()
        .find(|l| l.contains("same samples"))
        .unwrap_or_else(|| panic!("no warning in: {out}"));
    assert!(
        line.contains("hit-A.csv (hit A)") && line.contains("hit-A-copy.csv (hit B)"),
        "{line}"
    );
}
