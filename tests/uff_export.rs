//! `peaks --uff`: the test's FRFs as UFF 58 and the modes as UFF 55, read back: the modes and
//! shapes as the JSON gives them (to the 6 digits of the E13.5 fields), the FRFs as the
//! estimator fitted them (the same modes from the file, damping then with the window's decay).
mod common;
use rotormodal::signal::io::{read, read_uff_modes, Input};

#[test]
fn the_uff_file_gives_back_the_frfs_and_the_modes_with_their_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let uff = dir.path().join("test.uff");
    let files = [
        "recordings/exciter/hit-A.csv",
        "recordings/exciter/hit-B.wav",
        "recordings/exciter/hit-C.wav",
    ];
    let mut args = vec!["peaks"];
    args.extend(files);
    args.extend(["--fmax", "1000", "--format", "json", "--uff"]);
    let uff_arg = uff.to_str().unwrap().to_string();
    args.push(&uff_arg);
    let v = common::cli_json(&args);
    let modes = read_uff_modes(&uff).unwrap();
    let json = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), json.len());
    for (m, j) in modes.iter().zip(json) {
        let f = j["frequency_hz"].as_f64().unwrap();
        let z = j["damping_ratio"].as_f64().unwrap();
        assert!(
            (m.frequency_hz - f).abs() / f < 1e-5,
            "{} vs {f}",
            m.frequency_hz
        );
        assert!(
            (m.damping_ratio - z).abs() / z < 1e-4,
            "{} vs {z}",
            m.damping_ratio
        );
        let shape = j["shape"].as_array().unwrap();
        assert_eq!(m.nodes.len(), shape.len());
        for (k, ((node, values), c)) in m.nodes.iter().zip(shape).enumerate() {
            assert_eq!(*node, k as i64 + 1);
            // x, y, z translations; measured in z.
            assert_eq!(values.len(), 3);
            assert!((values[2].re - c["re"].as_f64().unwrap()).abs() < 1e-5);
            assert!((values[2].im - c["im"].as_f64().unwrap()).abs() < 1e-5);
        }
    }
    let Input::Frf(frfs) = read(&uff, &Default::default()).unwrap() else {
        panic!("FRFs expected")
    };
    assert_eq!(frfs.len(), 3);
    for (f, name) in frfs.iter().zip(files) {
        assert_eq!(f.name, format!("{name} acceleration"));
    }
    // The FRFs as written give the same modes again.
    let again = common::cli_json(&[
        "peaks", &uff_arg, "--fmin", "50", "--fmax", "1000", "--format", "json",
    ]);
    for (a, b) in again["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .zip(v["frequencies_hz"].as_array().unwrap())
    {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!((a - b).abs() / b < 1e-4, "{a} vs {b}");
    }
}

#[test]
fn a_file_without_dataset_55_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("none.uff");
    std::fs::write(&p, "    -1\n   151\nheader\n    -1\n").unwrap();
    let e = read_uff_modes(&p).unwrap_err().to_string();
    assert!(
        e.contains("none.uff") && e.contains("no UFF dataset 55"),
        "{e}"
    );
}

#[test]
fn uff_goes_only_with_the_estimator() {
    let (code, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-C.wav",
        "--method",
        "peak",
        "--uff",
        "x.uff",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--uff goes with --method lscf"), "{err}");
}

#[test]
fn a_node_with_more_values_than_record_6_says_is_refused_by_line_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("odd.uff");
    // Three complex translations per node (6 values), but the node gives 7.
    std::fs::write(
        &p,
        "    -1\n    55\nid1\nid2\nid3\nid4\nid5\n         1         3         2         8         5         3\n         2         6         1         1\n  -5.0E0  6.4E2  0.0  0.0  0.0  0.0\n         1\n 0.0 0.0 0.0 0.0 1.0 0.0 2.0\n    -1\n",
    )
    .unwrap();
    let e = read_uff_modes(&p).unwrap_err().to_string();
    assert!(
        e.contains("odd.uff") && e.contains("7 values; record 6 says 6"),
        "{e}"
    );
}
