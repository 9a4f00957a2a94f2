//! The command line's files in and out: each OS cause said once and exit 2 for what the user
//! can fix, `--format csv` a real CSV or refused, standard input, `compare --against` a UFF,
//! points at the shaft's very end.
mod common;

#[test]
fn a_missing_file_says_its_cause_once_and_exits_2() {
    let (code, _, err) = common::cli(&["peaks", "no-such-file.csv"]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.matches("No such file").count(), 1, "{err}");
}

#[test]
fn an_unwritable_output_exits_2_with_its_cause_once() {
    let (code, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--uff",
        "/no-such-dir/x/test.uff",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.matches("No such file").count(), 1, "{err}");
}

#[test]
fn diagnose_refuses_csv_naming_its_formats() {
    let (code, _, err) = common::cli(&[
        "diagnose",
        "recordings/exciter/test.toml",
        "recordings/exciter-loosened/test.toml",
        "--format",
        "csv",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("text, json and markdown"), "{err}");
}

#[test]
fn standard_input_is_read_with_its_format_and_refused_without() {
    let (code, _, err) = common::cli(&["peaks", "-"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--input-format"), "{err}");
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .args([
            "peaks",
            "-",
            "--input-format",
            "csv",
            "--fmax",
            "1000",
            "--format",
            "json",
        ])
        .current_dir(common::repo(""))
        .pipe_stdin(common::repo("recordings/exciter/hit-A.csv"))
        .unwrap()
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // Table 2's first measured frequency, as from the file itself.
    let f = common::floats(&v["frequencies_hz"]);
    assert!(common::near(&f, 103.1, 0.1), "{f:?}");
}

#[test]
fn compare_against_a_uff_reads_its_modes() {
    let dir = tempfile::tempdir().unwrap();
    let uff = dir.path().join("m.uff");
    common::cli_json(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "recordings/exciter/hit-B.wav",
        "--fmax",
        "1000",
        "--format",
        "json",
        "--uff",
        uff.to_str().unwrap(),
    ]);
    let (code, out, err) = common::cli(&[
        "compare",
        "models/exciter.toml",
        "--against",
        uff.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8_lossy(&out);
    assert!(text.contains("103.10"), "{text}");
}

#[test]
fn a_point_at_the_shafts_free_end_is_on_the_shaft() {
    // The exciter's shaft is 3140 mm long.
    let (code, _, err) = common::cli(&[
        "modes",
        "models/exciter.toml",
        "--count",
        "2",
        "--at",
        "3.14",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let (code, _, err) = common::cli(&[
        "modes",
        "models/exciter.toml",
        "--count",
        "2",
        "--at",
        "3.1401",
    ]);
    assert_eq!(code, Some(2), "{err}");
}

#[test]
fn run_format_csv_is_table2_as_table2_csv_writes_it() {
    let (code, out, err) = common::cli(&[
        "run",
        "recordings/exciter/test.toml",
        "--format",
        "csv",
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8(out).unwrap();
    let mut lines = text.lines();
    assert!(
        lines.next().unwrap().starts_with("mode,measured_hz,"),
        "{text}"
    );
    for (k, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[0], (k + 1).to_string(), "{line}");
        let f: f64 = cells[1].parse().unwrap();
        assert!(f > 100.0 && f < 1000.0, "{line}");
    }
}
