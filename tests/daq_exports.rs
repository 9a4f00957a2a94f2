//! Text exports as DAQ software writes them: a delimiter at the end of every line, metadata
//! lines without `#` above the header, a bare `Time` column in milliseconds. Each gives the
//! modes of the shipped CSV (or, for the milliseconds, a message that says what to do).
mod common;

/// The shipped hammer test rewritten row by row.
fn rewrite(
    dir: &std::path::Path,
    file: &str,
    head: &str,
    row: impl Fn(&[&str]) -> String,
) -> std::path::PathBuf {
    let text = std::fs::read_to_string(common::repo("recordings/exciter/hit-A.csv")).unwrap();
    let mut out = String::from(head);
    for l in text.lines().skip(1) {
        let v: Vec<&str> = l.split(',').collect();
        out.push_str(&row(&v));
        out.push('\n');
    }
    let p = dir.join(file);
    std::fs::write(&p, out).unwrap();
    p
}

fn peaks(path: &std::path::Path, extra: &[&str]) -> std::process::Output {
    assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(path)
        .args(["--fmax", "1000"])
        .args(extra)
        .output()
        .unwrap()
}

fn five_modes(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    // The recording as read gives its three hits and Table 2 (the estimator's modes).
    assert!(text.contains("H1], 3 hit(s): "), "{text}");
    assert!(
        text.contains("  103.1    173.4    232.8    389.1    610.9\n"),
        "{text}"
    );
}

#[test]
fn a_delimiter_at_the_end_of_every_line_is_not_a_column() {
    let dir = tempfile::tempdir().unwrap();
    let p = rewrite(dir.path(), "trailing.txt", "time\tforce\taccel\t\n", |v| {
        format!("{}\t{}\t{}\t", v[0], v[1], v[2])
    });
    five_modes(&peaks(&p, &[]));
}

#[test]
fn metadata_lines_above_the_header_are_skipped_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let head = "Dewesoft X3 export\nSample rate: 2560 Hz\nStart time;2026-12-15 10:00:00\ntime_s;force [N];acceleration [m/s^2]\n";
    let p = rewrite(dir.path(), "meta.csv", head, |v| v.join(";"));
    let out = peaks(&p, &[]);
    five_modes(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("skipped 3 line(s) of metadata") && err.contains("line 4"),
        "{err}"
    );
}

#[test]
fn a_bare_time_column_in_milliseconds_is_named_and_time_unit_reads_it() {
    let dir = tempfile::tempdir().unwrap();
    let p = rewrite(dir.path(), "ms.csv", "Time,Force,Accel\n", |v| {
        format!(
            "{:.6},{},{}",
            v[0].parse::<f64>().unwrap() * 1e3,
            v[1],
            v[2]
        )
    });
    let out = peaks(&p, &[]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("looks like milliseconds") && err.contains("--time-unit ms"),
        "{err}"
    );
    five_modes(&peaks(&p, &["--time-unit", "ms"]));
}
