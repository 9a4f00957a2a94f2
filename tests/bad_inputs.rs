//! The bad-input corpus (tests/bad-inputs/, made by scripts/make-bad-inputs.py): every file
//! gets exit code 2, a message that names the file and what was wrong, and no panic.
mod common;
use assert_cmd::Command;

#[derive(serde::Deserialize)]
struct Cases {
    case: Vec<Case>,
}

#[derive(serde::Deserialize)]
struct Case {
    file: String,
    command: String,
    expect: Vec<String>,
}

#[test]
fn every_bad_input_gets_a_clear_error_and_exit_code_2() {
    let dir = common::repo("tests/bad-inputs");
    let cases: Cases =
        toml::from_str(&std::fs::read_to_string(dir.join("cases.toml")).unwrap()).unwrap();
    assert!(cases.case.len() >= 40, "{} cases", cases.case.len());
    let mut failures = Vec::new();
    for c in &cases.case {
        let path = dir.join(&c.file);
        let p = path.to_str().unwrap();
        let args: Vec<&str> = match c.command.as_str() {
            "peaks" => vec!["peaks", p],
            "modes" => vec!["modes", p, "--count", "3"],
            "run" => vec!["run", p, "--quiet"],
            "identify" => vec![
                "identify",
                "models/exciter.toml",
                "--measured",
                p,
                "--free",
                "materials.armature.density",
                "--starts",
                "1",
            ],
            other => panic!("unknown command {other}"),
        };
        let out = Command::cargo_bin("rotormodal")
            .unwrap()
            .args(&args)
            .current_dir(common::repo(""))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        let mut why = Vec::new();
        if out.status.code() != Some(2) {
            why.push(format!("exit {:?}", out.status.code()));
        }
        if err.contains("panicked") {
            why.push("panicked".into());
        }
        let named = err.contains(&c.file)
            || c.command == "run" && err.contains(".toml")
            || c.command == "run" && err.contains(".wav");
        if !named {
            why.push("file not named".into());
        }
        for e in &c.expect {
            if !err.contains(e.as_str()) {
                why.push(format!("missing `{e}`"));
            }
        }
        if !why.is_empty() {
            failures.push(format!(
                "{} ({}): {} — stderr: {}",
                c.file,
                c.command,
                why.join(", "),
                err.trim()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.case.len(),
        failures.join("\n")
    );
}

#[test]
fn huge_files_and_absurdly_wide_headers_fail_at_once_with_a_clear_message() {
    let dir = tempfile::tempdir().unwrap();
    // Sparse 2 GB files: nothing is read before the size check (or, for streamed text, past
    // the first block, whose NUL bytes give the error).
    for (ext, words) in [
        ("wav", "not read"),
        ("npy", "not read"),
        ("lvm", "not read"),
        ("uff", "not read"),
        ("csv", "binary"),
    ] {
        let p = dir.path().join(format!("huge.{ext}"));
        std::fs::File::create(&p).unwrap().set_len(2 << 30).unwrap();
        let out = Command::cargo_bin("rotormodal")
            .unwrap()
            .arg("peaks")
            .arg(&p)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{ext}: {err}");
        assert!(err.contains(words) && err.contains("huge"), "{ext}: {err}");
    }
    // Ten million columns: the header line alone is over 100 MB.
    let p = dir.path().join("wide.csv");
    let mut header = String::with_capacity(110_000_000);
    for i in 0..10_000_000 {
        header.push_str(&format!("c{i},"));
    }
    header.push_str("end\n1\n");
    std::fs::write(&p, header).unwrap();
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(&p)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("longer than 1 MB"), "{err}");
}
