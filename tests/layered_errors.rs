//! The library speaks of its own settings (the keys campaign files and scripts use); only the
//! command line turns them into its flags, and only where its user typed flags.
mod common;
use rotormodal::signal::io::{read, ReadOptions};

/// A 2 × 64 float64 .npy with no time row: the sample rate must be given.
fn npy_without_rate(dir: &std::path::Path) -> std::path::PathBuf {
    let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 64), }";
    let mut h = header.to_string();
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(h.len() as u16).to_le_bytes());
    bytes.extend_from_slice(h.as_bytes());
    for i in 0..128 {
        bytes.extend_from_slice(&((i as f64) * 1.7).sin().to_le_bytes());
    }
    let path = dir.join("no-rate.npy");
    std::fs::write(&path, bytes).unwrap();
    path
}

#[test]
fn a_library_message_names_the_setting_by_its_key_not_a_flag() {
    let dir = tempfile::tempdir().unwrap();
    let Err(e) = read(&npy_without_rate(dir.path()), &ReadOptions::default()) else {
        panic!("read without a sample rate")
    };
    let e = e.to_string();
    assert!(e.contains("give `sample_rate`"), "{e}");
    assert!(!e.contains("--"), "{e}");

    let rotor = common::load("models/exciter.toml", &[]);
    let e = rotormodal::model::analysis::scan(&rotor, 0.0, 100.0, 1)
        .err()
        .unwrap()
        .to_string();
    assert!(e.starts_with("`points`"), "{e}");
}

#[test]
fn the_command_line_names_the_same_setting_by_its_flag() {
    let dir = tempfile::tempdir().unwrap();
    let path = npy_without_rate(dir.path());
    let (code, _, err) = common::cli(&["peaks", path.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("give --sample-rate"), "{err}");
    let (code, _, err) = common::cli(&[
        "scan",
        &common::repo("models/exciter.toml").display().to_string(),
        "--fmax",
        "100",
        "--points",
        "1",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--points: expected at least 2"), "{err}");
}
