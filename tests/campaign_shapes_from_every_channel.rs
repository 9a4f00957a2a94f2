//! A roving-hammer test with two accelerometers: the second accelerometer's FRFs, which do not
//! involve the reference point, give the shapes their component at its point, scaled through
//! the driving point; without one, the note says which point lacks what. The model the
//! recordings are made from gives the true shapes (MAC against them).
mod common;

const POINTS: [(&str, f64); 4] = [("A", 0.02), ("B", 1.57), ("D", 2.5), ("C", 3.12)];

fn synth(dir: &std::path::Path, hit: f64, response: f64, name: &str) -> Vec<String> {
    let out = dir.join(name);
    let (code, _, err) = common::cli(&[
        "synth",
        "models/exciter.toml",
        "--hit",
        &hit.to_string(),
        "--response",
        &response.to_string(),
        "--duration",
        "6",
        "--noise-db",
        "60",
        "--seed",
        &common::seed(3).to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    std::fs::read_to_string(out)
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

/// Hits at A and B measured at C and D (one file, two accelerometers), and, with `driving`, a
/// hit at C measured at C.
fn campaign(dir: &std::path::Path, driving: bool) -> std::path::PathBuf {
    let mut recordings = String::new();
    for (h, x) in [("A", 0.02), ("B", 1.57)] {
        let c = synth(dir, x, 3.12, "c.csv");
        let d = synth(dir, x, 2.5, "d.csv");
        // The same seed: the same hammer, so one force column serves both responses.
        let mut text = format!("{},acc_d [m/s^2]\n", c[0]);
        for (a, b) in c.iter().zip(&d).skip(1) {
            text.push_str(&format!("{a},{}\n", b.rsplit(',').next().unwrap()));
        }
        let f = dir.join(format!("hit-{h}.csv"));
        std::fs::write(&f, text).unwrap();
        recordings.push_str(&format!(
            "[[recordings]]\nfile = \"{}\"\nhit = \"{h}\"\nresponse = [\"C\", \"D\"]\n",
            f.display()
        ));
    }
    if driving {
        synth(dir, 3.12, 3.12, "hit-C.csv");
        recordings.push_str(&format!(
            "[[recordings]]\nfile = \"{}\"\nhit = \"C\"\nresponse = \"C\"\n",
            dir.join("hit-C.csv").display()
        ));
    }
    let points: String = POINTS.iter().map(|(p, x)| format!("{p} = {x}\n")).collect();
    let text = format!(
        "name = \"two accelerometers\"\nrotor = \"{}\"\n[points]\n{points}{recordings}[signal]\nfmax = 700.0\n",
        common::repo("models/exciter.toml").display()
    );
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn mac(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    dot * dot / (a.iter().map(|x| x * x).sum::<f64>() * b.iter().map(|x| x * x).sum::<f64>())
}

#[test]
fn the_second_accelerometer_s_point_gets_its_component_through_the_driving_point() {
    let dir = tempfile::tempdir().unwrap();
    let c = campaign(dir.path(), true);
    let json = common::cli_json(&["run", c.to_str().unwrap(), "--format", "json", "--quiet"]);
    let shapes = &json["modal"]["shapes"];
    let names: Vec<&str> = shapes["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    assert_eq!(names, ["A", "B", "D", "C"], "{shapes}");
    let at: Vec<String> = POINTS.iter().map(|(_, x)| x.to_string()).collect();
    let model = common::cli_json(&[
        "modes",
        "models/exciter.toml",
        "--count",
        "3",
        "--at",
        &at.join(","),
        "--format",
        "json",
    ]);
    for k in 0..3 {
        let measured: Vec<f64> = shapes["modes"][k]["shape"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c[0].as_f64().unwrap())
            .collect();
        let truth = common::floats(&model["w_at"][k]);
        // Noise 60 dB down: the shapes agree with the model's to well within 1 % of MAC.
        let m = mac(&measured, &truth);
        assert!(
            m > 0.99,
            "mode {}: MAC {m} ({measured:?} vs {truth:?})",
            k + 1
        );
    }
    let warnings = json["warnings"].to_string();
    assert!(
        warnings.contains("shapes at D") && warnings.contains("driving point at C"),
        "{warnings}"
    );
}

#[test]
fn without_a_driving_point_the_note_says_which_point_lacks_what() {
    let dir = tempfile::tempdir().unwrap();
    let c = campaign(dir.path(), false);
    let json = common::cli_json(&["run", c.to_str().unwrap(), "--format", "json", "--quiet"]);
    let warnings = json["warnings"].to_string();
    assert!(
        warnings.contains("(A → D) is left out of the shapes")
            && warnings.contains("driving point (an FRF hit and measured at one point) at C or at A, and neither was recorded"),
        "{warnings}"
    );
}
