//! A `[points]` entry that is neither a position nor a table is refused with what a point may
//! be and what was found (serde's "did not match any variant of untagged enum" said neither).
mod common;

#[test]
fn a_point_given_as_a_word_is_refused_saying_what_a_point_may_be() {
    let dir = tempfile::tempdir().unwrap();
    let text = common::shipped_campaign_text("exciter").replacen("A = 0.02", "A = \"left\"", 1);
    let p = dir.path().join("test.toml");
    std::fs::write(&p, text).unwrap();
    let (code, _, err) = common::cli(&["run", p.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(!err.contains("untagged enum"), "{err}");
    for part in [
        "string \"left\"",
        "position on the shaft in m",
        "{ body = \"armature\", x = 1.57 }",
    ] {
        assert!(err.contains(part), "`{part}` missing: {err}");
    }
}
