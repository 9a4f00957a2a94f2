//! A recording's `response` list must fit the recording: a point named twice is refused, and
//! points beyond the recording's response channels are said to have measured nothing.
mod common;

/// The shipped campaign with point D = 2.5 m and the first recording's response `response`.
fn campaign_with(dir: &std::path::Path, response: &str) -> std::path::PathBuf {
    let text = common::shipped_campaign_text("exciter")
        .replacen("response = \"C\"", &format!("response = {response}"), 1)
        .replacen("[points]", "[points]\nD = 2.5", 1);
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_point_named_twice_in_a_response_list_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let c = campaign_with(dir.path(), "[\"C\", \"C\"]");
    let (code, _, err) = common::cli(&["run", c.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains(
            "recordings[0].response: expected one point per response channel, found \"C\" twice"
        ),
        "{err}"
    );
}

#[test]
fn a_list_longer_than_the_recordings_response_channels_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let c = campaign_with(dir.path(), "[\"C\", \"D\"]");
    let (code, out, err) = common::cli(&["run", c.to_str().unwrap(), "--quiet"]);
    let out = String::from_utf8_lossy(&out);
    assert_eq!(code, Some(0), "{err}");
    // The run's warnings are part of its report (stdout), with the campaign's others.
    assert!(
        out.contains("names 2 points (C, D) for 1 response channel(s); D measured nothing"),
        "{out}"
    );
}

#[test]
fn one_recording_listed_for_two_hits_is_refused_naming_both_entries() {
    // The FRFs are keyed by their recording: listed for hits A and B, one file used to lose
    // point B from Table 2 and the shapes without a word.
    let dir = tempfile::tempdir().unwrap();
    let text = common::shipped_campaign_text("exciter");
    let first = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("file = "))
        .unwrap()
        .to_string();
    let second = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("file = "))
        .nth(1)
        .unwrap()
        .to_string();
    let text = text.replacen(&second, &first, 1);
    let p = dir.path().join("test.toml");
    std::fs::write(&p, text).unwrap();
    let (code, _, err) = common::cli(&["run", p.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("recordings[1].file: expected each recording once")
            && err.contains("(it is recordings[0] already)"),
        "{err}"
    );
}
