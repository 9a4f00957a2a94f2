//! `run` on the shipped campaign, end to end.
mod common;
use assert_cmd::Command;

const TABLE2: [f64; 5] = [103.1, 173.4, 232.8, 389.1, 610.9];

#[test]
fn shipped_campaign_reproduces_table2_and_fits_no_worse_than_the_paper() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .args([
            "run",
            "recordings/exciter/test.toml",
            "--format",
            "json",
            "--quiet",
            "--out",
        ])
        .arg(dir.path())
        .current_dir(common::repo(""))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "--quiet keeps stderr empty: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f: Vec<f64> = v["table2"]["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 5, "{f:?}");
    for (g, p) in f.iter().zip(TABLE2) {
        assert!((g - p).abs() / p < 0.001, "{g} vs Table 2 {p}");
    }
    let rms = v["identification"]["rms_error_pct"].as_f64().unwrap();
    // Frequencies and shapes, the shape weight from each group's scatter (the shapes fit to
    // their measured noise, the frequencies carry the model's error): the frequency RMS of
    // the paper's Table 6 errors (8.1, −2.8, −7.4, −0.4, −0.9 %: 5.08 %) within 0.1 point.
    // Weighting the shapes by their scatter costs the frequencies 0.05 point (5.14 %; at
    // weight 1, which fits the shapes 4 times worse than their noise, 5.07 %).
    let paper = ([8.1f64, -2.8, -7.4, -0.4, -0.9]
        .iter()
        .map(|e| e * e)
        .sum::<f64>()
        / 5.0)
        .sqrt();
    assert!(
        rms <= paper + 0.1,
        "RMS {rms} % vs the paper's {paper:.2} %"
    );
    for file in [
        "report.html",
        "report.md",
        "report.json",
        "table2.csv",
        "table5.csv",
        "table6.csv",
        "spectra.svg",
        "indicators.svg",
        "mode-shapes.svg",
        "frequencies.svg",
    ] {
        let p = dir.path().join(file);
        assert!(
            p.exists() && std::fs::metadata(&p).unwrap().len() > 100,
            "{file}"
        );
    }
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    assert!(
        html.contains("<svg") && html.contains("Table 6"),
        "figures and tables inline"
    );
}

fn broken_campaign(dir: &std::path::Path) -> std::path::PathBuf {
    let src = common::repo("recordings/exciter");
    for f in ["hit-A.csv", "hit-C.wav"] {
        std::fs::copy(src.join(f), dir.join(f)).unwrap();
    }
    std::fs::write(dir.join("hit-B.wav"), b"RIFF not really").unwrap();
    let text = std::fs::read_to_string(src.join("test.toml"))
        .unwrap()
        .replace(
            "../../models/exciter.toml",
            &common::repo("models/exciter.toml").display().to_string(),
        );
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_broken_recording_stops_the_run_with_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let c = broken_campaign(dir.path());
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("run")
        .arg(&c)
        .arg("--quiet")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("hit-B.wav") && err.contains("B → C"), "{err}");
    assert!(!err.contains("panicked"));
}

#[test]
fn keep_going_leaves_the_broken_recording_out_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let c = broken_campaign(dir.path());
    let rep = dir.path().join("report");
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("run")
        .arg(&c)
        .args(["--quiet", "--keep-going", "--out"])
        .arg(&rep)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("2 of 3 recordings analysed"), "{text}");
    assert!(text.contains("recording hit-B.wav left out"), "{text}");
    let md = std::fs::read_to_string(rep.join("report.md")).unwrap();
    assert!(md.contains("**left out**"));
}

#[test]
fn spectrum_command_writes_h1_and_coherence() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("c.csv");
    let svg = dir.path().join("c.svg");
    Command::cargo_bin("rotormodal")
        .unwrap()
        .args(["spectrum", "recordings/exciter/hit-C.wav", "--out"])
        .arg(&csv)
        .arg("--plot")
        .arg(&svg)
        .current_dir(common::repo(""))
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    let head = text.lines().next().unwrap();
    assert!(
        head.contains("acceleration_h1_abs") && head.contains("acceleration_coherence"),
        "{head}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("coherence"));
}
