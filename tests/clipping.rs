//! Clipping at ordinary sample rates: a response clipped at 50 % or 60 % of its peak (noise
//! added after the clip, as in an overloaded amplifier followed by the ADC) is warned about in
//! every `synth` format at 2 560 and 25 600 Hz, and the unclipped recording is not.
mod common;

fn synth(dir: &std::path::Path, format: &str, fs: &str, clip: Option<&str>) -> std::path::PathBuf {
    let ext = if format == "csv" { "csv" } else { "wav" };
    let out = dir.join(format!("{format}-{fs}-{}.{ext}", clip.unwrap_or("none")));
    let mut cmd = assert_cmd::Command::cargo_bin("rotormodal").unwrap();
    cmd.arg("synth")
        .arg(common::repo("models/exciter.toml"))
        .args([
            "--hit",
            "0.02",
            "--response",
            "3.12",
            "--frequencies",
            "103.1,173.4,232.8,389.1,610.9",
        ])
        .args([
            "--damping",
            "0.008",
            "--fs",
            fs,
            "--duration",
            "12",
            "--hits",
            "3",
        ])
        .args(["--noise-db", "50", "--seed", "3", "--format", format]);
    if let Some(c) = clip {
        cmd.args(["--clip", c]);
    }
    cmd.arg("--out").arg(&out).assert().success();
    out
}

fn clip_warnings(path: &std::path::Path) -> usize {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(path)
        .args(["--fmax", "1000"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr)
        .matches("clipped")
        .count()
}

#[test]
fn clipped_responses_are_warned_about_in_every_format_and_unclipped_ones_are_not() {
    let dir = tempfile::tempdir().unwrap();
    for fs in ["2560", "25600"] {
        for format in ["wav16", "wav24", "wavf32", "csv"] {
            for clip in ["0.5", "0.6"] {
                let n = clip_warnings(&synth(dir.path(), format, fs, Some(clip)));
                assert_eq!(
                    n, 3,
                    "{format} at {fs} Hz clipped at {clip}: {n} of 3 hits warned"
                );
            }
            let n = clip_warnings(&synth(dir.path(), format, fs, None));
            assert_eq!(
                n, 0,
                "{format} at {fs} Hz unclipped: {n} false clipping warnings"
            );
        }
    }
}
