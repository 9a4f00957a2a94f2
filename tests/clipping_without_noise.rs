//! A noise-free response clipped at half its peak is a clip in every integer format at
//! 25 600 Hz, 12 s records (main warned 0 of 3 hits in wav16 and wav24: its top is exactly flat: before, the noise estimate from the record's ringing
//! tail was larger than 3 % of the peak and the flat-top test gave up), and the unclipped
//! noise-free recording is not.
mod common;

fn clip_warnings(dir: &std::path::Path, format: &str, clip: Option<&str>) -> usize {
    let ext = if format == "csv" { "csv" } else { "wav" };
    let out = dir.join(format!("{format}-{}.{ext}", clip.unwrap_or("none")));
    let mut cmd = assert_cmd::Command::cargo_bin("rotormodal").unwrap();
    cmd.arg("synth")
        .arg(common::repo("models/exciter.toml"))
        .args(["--hit", "0.02", "--response", "3.12"])
        .args(["--frequencies", "103.1,173.4,232.8,389.1,610.9"])
        .args(["--damping", "0.008", "--fs", "25600", "--duration", "12"])
        .args(["--hits", "3", "--seed", "3", "--format", format]);
    if let Some(c) = clip {
        cmd.args(["--clip", c]);
    }
    cmd.arg("--out").arg(&out).assert().success();
    let run = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(&out)
        .args(["--fmax", "1000", "--method", "peak"])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    String::from_utf8_lossy(&run.stderr)
        .matches("clipped")
        .count()
}

#[test]
fn a_noise_free_response_clipped_at_half_its_peak_is_warned_in_every_hit() {
    let dir = tempfile::tempdir().unwrap();
    for format in ["wav16", "wav24", "csv"] {
        assert_eq!(
            clip_warnings(dir.path(), format, Some("0.5")),
            3,
            "{format}"
        );
        assert_eq!(
            clip_warnings(dir.path(), format, None),
            0,
            "{format} unclipped"
        );
    }
}
