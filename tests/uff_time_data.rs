//! UFF 58 time responses (function type 1, as Testlab and pyuff export throughput data) are a
//! recording, not FRFs: the same hammer test as CSV and as UFF gives the same modes; spectra
//! and other function types are refused with exit 2.
mod common;

/// The shipped CSV hammer test written as UFF 58 datasets of `function` type, the force with
/// record 9 data type 13 (excitation force) and the response 12 (acceleration).
fn csv_as_uff(function: u32) -> String {
    let text = std::fs::read_to_string(common::repo("recordings/exciter/hit-A.csv")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let dt = rows[1][0] - rows[0][0];
    let mut out = String::new();
    for (col, data_type, node, label) in [(1, 13, 1, "Force"), (2, 12, 3, "Acceleration")] {
        out.push_str("    -1\n    58\n");
        out.push_str(&format!(
            "{label} at node {node}\nNONE\n15-Dec-26 12:00:00\nNONE\nNONE\n"
        ));
        out.push_str(&format!(
            "{function:5}         0    0         0 NONE       {node:10}   3 NONE                1   3\n"
        ));
        out.push_str(&format!(
            "    4{:10}    1  0.00000E+00  {dt:.11E}  0.00000E+00\n",
            rows.len()
        ));
        out.push_str("   17    0    0    0 Time                 s                   \n");
        out.push_str(&format!(
            "{data_type:5}    0    0    0 {label:20} NONE                \n"
        ));
        out.push_str("    0    0    0    0 NONE                 NONE                \n");
        out.push_str("    0    0    0    0 NONE                 NONE                \n");
        for chunk in rows.chunks(4) {
            for r in chunk {
                out.push_str(&format!("{:20.11E}", r[col]));
            }
            out.push('\n');
        }
        out.push_str("    -1\n");
    }
    out
}

fn peaks(path: &std::path::Path) -> std::process::Output {
    assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(path)
        .args(["--fmax", "1000", "--format", "json"])
        .output()
        .unwrap()
}

#[test]
fn a_uff_time_response_gives_the_modes_of_the_same_test_as_csv() {
    let dir = tempfile::tempdir().unwrap();
    let uff = dir.path().join("hit-A.uff");
    std::fs::write(&uff, csv_as_uff(1)).unwrap();
    let from_uff = peaks(&uff);
    assert!(
        from_uff.status.success(),
        "{}",
        String::from_utf8_lossy(&from_uff.stderr)
    );
    let from_csv = peaks(&common::repo("recordings/exciter/hit-A.csv"));
    let f = |o: &std::process::Output| -> Vec<f64> {
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["frequencies_hz"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (a, b) = (f(&from_uff), f(&from_csv));
    assert_eq!(a.len(), 5, "{a:?}");
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        // The UFF carries 12 digits, the CSV 10: the same modes to far below a bin.
        assert!(common::rel(*x, *y) < 1e-6, "{x} vs {y}");
    }
}

#[test]
fn a_uff_cross_spectrum_is_refused_with_its_function_type() {
    let dir = tempfile::tempdir().unwrap();
    let uff = dir.path().join("spectra.uff");
    std::fs::write(&uff, csv_as_uff(3)).unwrap();
    let out = peaks(&uff);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("function type 3") && err.contains("spectra.uff"),
        "{err}"
    );
}
