//! Bad recordings get errors that name the file and the line or channel; never a panic.
mod common;
use assert_cmd::Command;

fn peaks(name: &str, content: &[u8], extra: &[&str]) -> (i32, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, content).unwrap();
    let out = Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(&path)
        .args(extra)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!err.contains("panicked"), "{err}");
    (out.status.code().unwrap_or(-1), err)
}

fn expect(name: &str, content: &[u8], extra: &[&str], parts: &[&str]) {
    let (code, err) = peaks(name, content, extra);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains(name), "file not named: {err}");
    for p in parts {
        assert!(err.contains(p), "expected `{p}` in: {err}");
    }
}

#[test]
fn ragged_csv_row_names_the_line() {
    expect(
        "ragged.csv",
        b"time,force,acc\n0,0,0\n0.001,1,2\n0.002,3\n",
        &[],
        &["line 4", "expected 3 values"],
    );
}

#[test]
fn non_numeric_cell_names_the_line_and_column() {
    expect(
        "cell.csv",
        b"time,force,acc\n0,0,0\n0.001,x1,2\n",
        &[],
        &["line 3", "column `force`", "x1"],
    );
}

#[test]
fn non_uniform_time_is_rejected() {
    let mut s = String::from("time,acc\n");
    for i in 0..100 {
        let t = if i < 50 {
            i as f64 * 0.001
        } else {
            i as f64 * 0.001 + 0.01
        };
        s.push_str(&format!("{t},{}\n", (i as f64).sin()));
    }
    expect(
        "jump.csv",
        s.as_bytes(),
        &[],
        &["non-uniform sampling at sample 50"],
    );
}

#[test]
fn time_going_backwards_is_rejected() {
    expect(
        "back.csv",
        b"time,acc\n0,1\n0.002,2\n0.001,3\n0.003,4\n",
        &[],
        &["backwards"],
    );
}

#[test]
fn empty_file_is_rejected() {
    expect("empty.csv", b"", &[], &["empty"]);
}

#[test]
fn nan_sample_names_the_column() {
    expect(
        "nan.csv",
        b"time,acc\n0,1\n0.001,nan\n",
        &[],
        &["line 3", "column `acc`", "not a finite number"],
    );
}

#[test]
fn duplicate_header_names_are_rejected() {
    expect(
        "dup.csv",
        b"time,acc,acc\n0,1,2\n",
        &[],
        &["duplicate channel name `acc`"],
    );
}

#[test]
fn missing_time_column_needs_a_sample_rate() {
    expect(
        "notime.csv",
        b"force,acc\n0,1\n1,2\n",
        &[],
        &["--sample-rate"],
    );
}

#[test]
fn unknown_channel_name_lists_the_channels() {
    expect(
        "chan.csv",
        b"time,force,acc\n0,0,0\n0.001,1,2\n",
        &["--response", "accel"],
        &["channel `accel`", "0: time", "2: acc"],
    );
}

#[test]
fn truncated_wav_is_rejected() {
    let mut w = Vec::new();
    w.extend(b"RIFF");
    w.extend(1000u32.to_le_bytes());
    w.extend(b"WAVEfmt ");
    w.extend(16u32.to_le_bytes());
    w.extend(1u16.to_le_bytes());
    w.extend(2u16.to_le_bytes());
    w.extend(8000u32.to_le_bytes());
    w.extend(32000u32.to_le_bytes());
    w.extend(4u16.to_le_bytes());
    w.extend(16u16.to_le_bytes());
    w.extend(b"data");
    w.extend(800u32.to_le_bytes());
    w.extend([0u8; 40]);
    expect("short.wav", &w, &[], &["truncated"]);
}

#[test]
fn binary_garbage_named_csv_is_rejected() {
    expect(
        "garbage.csv",
        &[0u8, 159, 146, 150, 7, 0, 1],
        &[],
        &["binary"],
    );
}

#[test]
fn recording_with_a_constant_force_has_no_hit() {
    let mut s = String::from("time,force,acc\n");
    for i in 0..2000 {
        s.push_str(&format!(
            "{},{},{}\n",
            i as f64 / 1000.0,
            1.0,
            (i as f64 * 0.3).sin()
        ));
    }
    expect("flat.csv", s.as_bytes(), &[], &["constant"]);
}

#[test]
fn one_sample_recording_is_rejected() {
    expect("one.csv", b"time,force,acc\n0,1,2\n", &[], &["time column"]);
}
