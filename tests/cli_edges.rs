//! Edges of the command line found by trying it as a new user: a reader that closes the pipe
//! early, a synth output whose extension names the format, campaign fields that must be
//! refused with the field named.
mod common;
use std::io::Read;
use std::process::{Command, Stdio};

#[test]
fn a_closed_pipe_ends_the_program_quietly_with_success() {
    // Well over the 64 kB a pipe buffers, read one line, close.
    let mut child = Command::new(assert_cmd::cargo::cargo_bin("rotormodal"))
        .args(["campbell"])
        .arg(common::repo("models/exciter-bearings.toml"))
        .args(["--speeds", "0:3600:400", "--fmax", "600", "--format", "csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    out.read_exact(&mut first).unwrap();
    drop(out);
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(status.code(), Some(0), "{err}");
}

fn synth(out: &std::path::Path, format: Option<&str>) -> std::process::Output {
    let mut cmd = assert_cmd::Command::cargo_bin("rotormodal").unwrap();
    cmd.arg("synth")
        .arg(common::repo("models/exciter.toml"))
        .args([
            "--hit",
            "0.02",
            "--response",
            "3.12",
            "--duration",
            "2",
            "--hits",
            "1",
        ]);
    if let Some(f) = format {
        cmd.args(["--format", f]);
    }
    cmd.arg("--out").arg(out).output().unwrap()
}

#[test]
fn synth_takes_its_format_from_the_extension_and_refuses_a_contradiction() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("x.csv");
    assert!(synth(&csv, None).status.success());
    let text = std::fs::read_to_string(&csv).expect("a CSV file, not a WAV");
    assert!(
        text.lines().next().unwrap().contains(','),
        "{}",
        &text[..80]
    );
    let wav = dir.path().join("x.wav");
    assert!(synth(&wav, None).status.success());
    assert_eq!(&std::fs::read(&wav).unwrap()[..4], b"RIFF");
    let clash = synth(&dir.path().join("y.csv"), Some("wav16"));
    assert_eq!(clash.status.code(), Some(2));
    let err = String::from_utf8_lossy(&clash.stderr);
    assert!(
        err.contains("--format wav16") && err.contains("y.csv"),
        "{err}"
    );
    let unknown = synth(&dir.path().join("y.dat"), None);
    assert_eq!(unknown.status.code(), Some(2));
}

fn campaign(points: &str, identify: &str) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    let rec = common::repo("recordings/exciter");
    let toml = format!(
        "name = \"edge\"\nrotor = \"{}\"\n[points]\n{points}\n[[recordings]]\nfile = \"{}/hit-C.wav\"\nhit = \"C\"\nresponse = \"C\"\n{identify}\n",
        common::repo("models/exciter.toml").display(),
        rec.display()
    );
    let path = dir.path().join("c.toml");
    std::fs::write(&path, toml).unwrap();
    assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("run")
        .arg(&path)
        .arg("--quiet")
        .output()
        .unwrap()
}

#[test]
fn a_campaign_point_outside_the_shaft_is_refused_with_its_name() {
    let out = campaign("C = 3.5", "");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("points.C") && err.contains("3.5"), "{err}");
}

#[test]
fn zero_identification_starts_are_refused_not_run_as_one() {
    let out = campaign(
        "C = 3.12",
        "[identify]\nfree = [\"materials.armature.density\"]\nstarts = 0",
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("identify.starts"), "{err}");
}

#[test]
fn a_directory_given_as_a_recording_is_called_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("is a directory"), "{err}");
}

#[test]
fn a_typo_in_a_free_parameter_is_reported_as_a_free_parameter_not_a_set() {
    let dir = tempfile::tempdir().unwrap();
    let measured = dir.path().join("m.txt");
    std::fs::write(&measured, "103.1\n173.4\n").unwrap();
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("identify")
        .arg(common::repo("models/exciter.toml"))
        .arg("--measured")
        .arg(&measured)
        .args(["--free", "materials.armature.densty"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("free parameter materials.armature.densty")
            && err.contains("density")
            && !err.contains("--set"),
        "{err}"
    );
}

#[test]
fn negative_numbers_are_taken_as_values_and_refused_where_invalid() {
    let run = |args: &[&str]| {
        assert_cmd::Command::cargo_bin("rotormodal")
            .unwrap()
            .args(args)
            .output()
            .unwrap()
    };
    let wav = common::repo("recordings/exciter/hit-C.wav");
    let rotor = common::repo("models/exciter.toml");
    for (args, words) in [
        (
            vec!["peaks", wav.to_str().unwrap(), "--fmin", "-3"],
            "--fmin: expected a frequency of at least 0 Hz, found -3",
        ),
        (
            vec![
                "modes",
                rotor.to_str().unwrap(),
                "--fmin",
                "-3",
                "--fmax",
                "200",
            ],
            "--fmin: expected a frequency of at least 0 Hz",
        ),
        (
            vec![
                "synth",
                rotor.to_str().unwrap(),
                "--hit",
                "0.02",
                "--response",
                "3.12",
                "--noise-db",
                "-40",
                "--out",
                "never.wav",
            ],
            "--noise-db: expected",
        ),
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(words) && !err.contains("unexpected argument"),
            "{args:?}: {err}"
        );
    }
}

/// A sample rate far beyond any DAQ (a unit or typing error) is refused before anything is
/// sized from it: an allocation of gigabytes aborted the process (exit 134) before.
#[test]
fn an_absurd_sample_rate_is_refused_with_the_limit_not_allocated() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("x.csv");
    let mut text = String::from("force,acc\n");
    for k in 0..4096 {
        let v = if k < 4 { 100.0 } else { 0.0 };
        text.push_str(&format!("{v},{}\n", (k as f64 * 0.3).sin()));
    }
    std::fs::write(&csv, text).unwrap();
    let (code, _, err) = common::cli(&["peaks", csv.to_str().unwrap(), "--sample-rate", "1e308"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("at most 1e7 Hz") && err.contains("found 1e308 Hz"),
        "{err}"
    );
}

/// Help and version written to a full disk are an output that failed: exit 2, as for every
/// other output, not 0.
#[test]
fn help_to_a_full_disk_exits_2() {
    let full = std::fs::File::create("/dev/full").unwrap();
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_rotormodal"))
        .arg("--help")
        .stdout(full)
        .status()
        .unwrap();
    assert_eq!(status.code(), Some(2));
}
