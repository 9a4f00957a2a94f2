//! A campaign's test.uff read back: the modes of its datasets 55 are the report's, the FRFs
//! of its datasets 58 (ASCII and binary 58b) give the true damping back (the recordings were
//! made with 0.8 % modal damping; the exponential window's added decay is not in the export),
//! the nodes are the campaign's points (reference = hit point, the driving point the FRF whose
//! two nodes agree), the units are the channels', the geometry is the points' positions.
mod common;
use rotormodal::signal::io::{read, read_uff_modes, Input};

fn campaign(dir: &std::path::Path) -> std::path::PathBuf {
    let rec = common::repo("recordings/exciter");
    let text = format!(
        r#"rotor = "{rotor}"
[points]
A = 0.02
B = 1.57
C = 3.12
[[recordings]]
file = "{r}/hit-A.csv"
hit = "A"
response = ["C"]
[[recordings]]
file = "{r}/hit-B.wav"
hit = "B"
response = "C"
[[recordings]]
file = "{r}/hit-C.wav"
hit = "C"
response = [{{ channel = "acceleration", point = "C" }}]
[signal]
fmax = 1000.0
"#,
        rotor = common::repo("models/exciter.toml").display(),
        r = rec.display()
    );
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_campaigns_uff_gives_back_its_modes_points_units_and_true_damping() {
    let dir = tempfile::tempdir().unwrap();
    let toml = campaign(dir.path());
    let out = dir.path().join("report");
    let v = common::cli_json(&[
        "run",
        toml.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--format",
        "json",
        "--quiet",
    ]);
    let uff = out.join("test.uff");
    let modes = read_uff_modes(&uff).unwrap();
    let report = v["modal"]["estimate"]["modes"]
        .as_array()
        .or_else(|| v["modal"]["modes"].as_array())
        .expect("the report's modes");
    assert_eq!(modes.len(), report.len());
    for (m, r) in modes.iter().zip(report) {
        let f = r["frequency_hz"].as_f64().unwrap();
        assert!(
            (m.frequency_hz - f).abs() / f < 1e-5,
            "{} vs {f}",
            m.frequency_hz
        );
        // Mass-normalised shapes at the three points (nodes 1, 2, 3 along the shaft).
        assert_eq!(
            m.nodes.iter().map(|n| n.0).collect::<Vec<_>>(),
            vec![1, 2, 3]
        );
    }
    let text = String::from_utf8_lossy(&std::fs::read(&uff).unwrap()).into_owned();
    assert!(text.contains("   164\n"), "no units dataset");
    assert!(text.contains("    15\n         1         0         0         0   2.00000E-2"));
    assert!(text.contains("nodes: 1=A 2=B 3=C"));
    assert!(text.contains("mass-normalised shape"));
    // Record 6 of each FRF: response C (node 3), reference its hit point; hit-C is the
    // driving point.
    for (hit, node) in [("A", 1), ("B", 2), ("C", 3)] {
        let r6 = format!(
            "    4         1    0         0 C                  3   3 {hit:<10}{node:>10}   3"
        );
        assert!(text.contains(&r6), "{r6}");
    }
    assert_eq!(text.matches("Response             m/s^2").count(), 3);
    assert_eq!(text.matches("Force                N").count(), 3);
    // The FRFs as written give the true damping back, ASCII and binary alike.
    for binary in [false, true] {
        let file = if binary {
            // The same campaign, test.uff's FRFs as 58b: the same modes, nodes and units.
            let out_b = dir.path().join("report-binary");
            common::cli_json(&[
                "run",
                toml.to_str().unwrap(),
                "--out",
                out_b.to_str().unwrap(),
                "--uff-binary",
                "--format",
                "json",
                "--quiet",
            ]);
            let b = out_b.join("test.uff");
            let bytes = std::fs::read(&b).unwrap();
            assert_eq!(bytes.windows(4).filter(|w| w == b"58b ").count(), 3);
            let text_b = String::from_utf8_lossy(&bytes).into_owned();
            assert!(text_b.contains("nodes: 1=A 2=B 3=C"));
            assert_eq!(text_b.matches("Response             m/s^2").count(), 3);
            let modes_b = read_uff_modes(&b).unwrap();
            assert_eq!(modes_b.len(), modes.len());
            for (a, m) in modes_b.iter().zip(&modes) {
                assert_eq!(a.frequency_hz, m.frequency_hz);
                assert_eq!(a.nodes, m.nodes);
            }
            b
        } else {
            uff.clone()
        };
        let Input::Frf(frfs) = read(&file, &Default::default()).unwrap() else {
            panic!("FRFs expected")
        };
        assert_eq!(frfs.len(), 3);
        let again = common::cli_json(&[
            "peaks",
            file.to_str().unwrap(),
            "--fmin",
            "50",
            "--fmax",
            "1000",
            "--format",
            "json",
        ]);
        let back = again["modes"].as_array().unwrap();
        assert_eq!(back.len(), 5);
        for m in back {
            let z = m["damping_ratio"].as_f64().unwrap();
            assert!(
                (z - 0.008).abs() / 0.008 < 0.005,
                "binary {binary}: ζ = {z} for the true 0.008"
            );
        }
    }
}
