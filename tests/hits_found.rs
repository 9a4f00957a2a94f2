//! The trigger on the hammer channel: clear of a robust noise estimate (a 20 dB force channel
//! gives its three hits, not a phantom hit at every noise peak), and weak hits below the
//! trigger are named, not dropped in silence.
mod common;

fn synth_csv(dir: &std::path::Path, noise_db: &str) -> std::path::PathBuf {
    let out = dir.join(format!("hits-{noise_db}.csv"));
    assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("synth")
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
            "2560",
            "--duration",
            "12",
            "--hits",
            "3",
        ])
        .args(["--noise-db", noise_db, "--seed", "3", "--out"])
        .arg(&out)
        .assert()
        .success();
    out
}

fn peaks_text(path: &std::path::Path) -> (String, String) {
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
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_force_channel_at_20_db_gives_its_three_hits_and_no_phantom_double_hits() {
    let dir = tempfile::tempdir().unwrap();
    let (out, err) = peaks_text(&synth_csv(dir.path(), "20"));
    assert!(out.contains("3 hit(s)"), "{out}\n{err}");
    assert!(!err.contains("double hit"), "{err}");
}

#[test]
fn a_hit_weaker_than_the_trigger_is_named_with_its_time() {
    let dir = tempfile::tempdir().unwrap();
    let csv = synth_csv(dir.path(), "50");
    // The second hit (at 4.3 s) a tenth as strong: scale both channels from 4 s to 8 s.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let mut out = format!("{}\n", lines.next().unwrap());
    for l in lines {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        let k = if (4.0..8.0).contains(&v[0]) { 0.1 } else { 1.0 };
        out.push_str(&format!("{},{},{}\n", v[0], v[1] * k, v[2] * k));
    }
    let weak = dir.path().join("weak.csv");
    std::fs::write(&weak, out).unwrap();
    let (out, err) = peaks_text(&weak);
    assert!(out.contains("2 hit(s)"), "{out}");
    assert!(err.contains("weak hit") && err.contains("4.3"), "{err}");
}

#[test]
fn a_recording_stopped_just_after_its_last_hit_keeps_the_complete_hits_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    // The shipped test cut 18 ms after the third hit (at 8.167 s).
    let text = std::fs::read_to_string(common::repo("recordings/exciter/hit-A.csv")).unwrap();
    let mut lines = text.lines();
    let mut out = format!("{}\n", lines.next().unwrap());
    for l in lines {
        let t: f64 = l.split(',').next().unwrap().parse().unwrap();
        if t < 8.185 {
            out.push_str(l);
            out.push('\n');
        }
    }
    let cut = dir.path().join("cut.csv");
    std::fs::write(&cut, out).unwrap();
    let (out, err) = peaks_text(&cut);
    assert!(out.contains("H1], 2 hit(s): "), "{out}");
    assert!(
        out.contains("  103.1    173.4    232.8    389.1    610.9\n"),
        "{out}"
    );
    assert!(
        err.contains("stops 0.018 s after hit 3") && err.contains("left out"),
        "{err}"
    );
}
