//! A campaign's modes from the modal estimator: shapes at its named points, mass-normalised
//! where it has a driving point, checked against the exact model the recordings were made
//! from (its mass-normalised W(x)/√m_modal at the points).
mod common;
use rotormodal::campaign::{run, CampaignResult, EstimationMethod, MeasuredShapes};
use rotormodal::model::{ExactSolver, RotorPoint};
use std::path::Path;

const TABLE2: [f64; 5] = [103.1, 173.4, 232.8, 389.1, 610.9];

fn quiet(path: &Path) -> CampaignResult {
    run(path, false, &mut |_| {}).unwrap()
}

/// W/√m_modal of the model's first `TABLE2.len()` modes at `at`, one row per mode.
fn model_mass_normalised(at: &[RotorPoint]) -> Vec<Vec<f64>> {
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    common::first_modes(&rotor, TABLE2.len())
        .iter()
        .map(|f| {
            let (shape, w) = solver.mode_shape_at_points(*f, 600, at).unwrap();
            w.iter().map(|v| v / shape.modal_mass_kg.sqrt()).collect()
        })
        .collect()
}

/// Each measured mass-normalised shape equals the model's within `tol` of its largest
/// component (the global sign is free).
fn assert_mass_normalised_as_model(s: &MeasuredShapes, tol: f64) {
    let model = model_mass_normalised(&s.locations);
    assert_eq!(s.modes.len(), model.len());
    for (i, (m, w)) in s.modes.iter().zip(&model).enumerate() {
        let phi = m.mass_normalised.as_ref().expect("a driving point");
        let dot: f64 = phi.iter().zip(w).map(|(a, b)| a * b).sum();
        let sign = dot.signum();
        let big = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (k, (a, b)) in phi.iter().zip(w).enumerate() {
            assert!(
                (sign * a - b).abs() <= tol * big,
                "mode {} point {}: measured {a:.5e}, model {b:.5e} (1/√kg)",
                i + 1,
                s.points[k]
            );
        }
    }
}

#[test]
fn the_shipped_campaign_measures_table2_and_the_models_mass_normalised_shapes_at_a_b_c() {
    let r = quiet(&common::repo("recordings/exciter/test.toml"));
    assert_eq!(r.method, EstimationMethod::Lscf);
    for (g, p) in r.measured_hz.iter().zip(TABLE2) {
        assert!((g - p).abs() / p < 1e-4, "{g} vs Table 2 {p}");
    }
    let s = r.modal.as_ref().unwrap().shapes.as_ref().unwrap();
    assert_eq!(s.points, ["A", "B", "C"]);
    assert_eq!(s.reference, "C");
    // 50 dB noise on 16-bit recordings: residues to a fraction of a per cent.
    assert_mass_normalised_as_model(s, 0.01);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("mode 4") && w.contains("node at point B")),
        "B is at a node of mode 4: {:?}",
        r.warnings
    );
}

/// Writes a recording of the exciter model (Table 2's frequencies, its shapes) hit at `hit_m`
/// and measured at `response_m`, noise 50 dB below each channel's peak.
fn synth(dir: &Path, name: &str, hit_m: f64, response_m: f64, seed: u64) {
    synth_at(
        dir,
        name,
        &hit_m.to_string(),
        &response_m.to_string(),
        seed,
        "50",
    );
}

/// As [`synth`], the noise `noise_db` below the peaks ("none": only the WAV's 16-bit rounding).
fn synth_noise(dir: &Path, name: &str, hit_m: f64, response_m: f64, seed: u64, noise_db: &str) {
    synth_at(
        dir,
        name,
        &hit_m.to_string(),
        &response_m.to_string(),
        seed,
        noise_db,
    );
}

/// As [`synth_noise`], the points as `synth --hit` takes them (`1.57`, `armature@1.57`).
fn synth_at(dir: &Path, name: &str, hit: &str, response: &str, seed: u64, noise_db: &str) {
    let noise = ["--noise-db", noise_db];
    let (code, _, err) = common::cli(&[
        "synth",
        common::repo("models/exciter.toml").to_str().unwrap(),
        "--hit",
        hit,
        "--response",
        response,
        "--frequencies",
        "103.1,173.4,232.8,389.1,610.9",
        "--seed",
        &seed.to_string(),
        "--out",
        dir.join(name).to_str().unwrap(),
        if noise_db == "none" {
            "--hits"
        } else {
            noise[0]
        },
        if noise_db == "none" { "3" } else { noise[1] },
    ]);
    assert_eq!(code, Some(0), "{err}");
}

/// A campaign file in `dir` over `recordings` (file, hit, response) and `extra` lines in
/// `[signal]`.
fn campaign(dir: &Path, recordings: &[(&str, &str, &str)], extra: &str) -> std::path::PathBuf {
    campaign_with(dir, "B = 1.57", recordings, extra)
}

/// As [`campaign`], point B given by `b` (e.g. on the armature).
fn campaign_with(
    dir: &Path,
    b: &str,
    recordings: &[(&str, &str, &str)],
    extra: &str,
) -> std::path::PathBuf {
    let mut text = format!(
        "rotor = \"{}\"\n[points]\nA = 0.02\n{b}\nC = 3.12\n[signal]\nfmax = 1000.0\n{extra}\n",
        common::repo("models/exciter.toml").display()
    );
    for (file, hit, response) in recordings {
        text.push_str(&format!(
            "[[recordings]]\nfile = \"{file}\"\nhit = \"{hit}\"\nresponse = \"{response}\"\n"
        ));
    }
    let p = dir.join("campaign.toml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_roving_accelerometer_test_gives_the_same_shapes_by_reciprocity() {
    // Without added noise the scaling is exact to 0.1 % (CSV, 10 digits); at 50 dB the
    // weakest accelerance (mode 1) is a few per cent of the peak and its residue ~2 % off.
    for (noise, tol) in [("none", 0.001), ("50", 0.02)] {
        let dir = tempfile::tempdir().unwrap();
        for (k, (name, x)) in [("a.csv", 0.02), ("b.csv", 1.57), ("c.csv", 3.12)]
            .iter()
            .enumerate()
        {
            synth_noise(dir.path(), name, 0.02, *x, 40 + k as u64, noise);
        }
        let r = quiet(&campaign(
            dir.path(),
            &[
                ("a.csv", "A", "A"),
                ("b.csv", "A", "B"),
                ("c.csv", "A", "C"),
            ],
            "",
        ));
        let s = r.modal.as_ref().unwrap().shapes.as_ref().unwrap();
        assert_eq!(s.reference, "A", "the hammer stays at A");
        assert_mass_normalised_as_model(s, tol);
    }
}

#[test]
fn without_a_driving_point_the_shapes_are_only_normalised_and_the_report_says_so() {
    let dir = tempfile::tempdir().unwrap();
    synth(dir.path(), "a.wav", 0.02, 3.12, 51);
    synth(dir.path(), "b.wav", 1.57, 3.12, 52);
    let r = quiet(&campaign(
        dir.path(),
        &[("a.wav", "A", "C"), ("b.wav", "B", "C")],
        "",
    ));
    let s = r.modal.as_ref().unwrap().shapes.as_ref().unwrap();
    assert_eq!(s.points, ["A", "B"]);
    assert!(s.modes.iter().all(|m| m.mass_normalised.is_none()));
    assert!(r.warnings.iter().any(|w| w.contains("no driving point")));
    // The ratio φ_B/φ_A is the model's (the unknown scale cancels), for the modes both see.
    let model = model_mass_normalised(&s.locations);
    for (i, (m, w)) in s.modes.iter().zip(&model).enumerate() {
        let measured = m.shape[1][0] / m.shape[0][0];
        let expected = w[1] / w[0];
        assert!(
            (measured - expected).abs() < 0.01 * expected.abs().max(1.0),
            "mode {}: φ_B/φ_A {measured:.4} vs the model's {expected:.4}",
            i + 1
        );
    }
}

#[test]
fn a_response_only_campaign_says_why_it_has_no_shapes_at_the_points() {
    let dir = tempfile::tempdir().unwrap();
    synth(dir.path(), "a.wav", 0.02, 3.12, 61);
    synth(dir.path(), "c.wav", 3.12, 3.12, 62);
    let p = campaign(dir.path(), &[("a.wav", "A", "C"), ("c.wav", "C", "C")], "");
    let text = std::fs::read_to_string(&p).unwrap().replace(
        "response = \"C\"\n",
        "response = \"C\"\nforce_channel = \"none\"\n",
    );
    std::fs::write(&p, text).unwrap();
    let r = quiet(&p);
    let m = r.modal.as_ref().expect("free decays still give the poles");
    assert!(m.estimate.response_only);
    assert!(m.shapes.as_ref().unwrap_err().contains("no force"));
    for (g, f) in r.measured_hz.iter().zip(TABLE2) {
        assert!((g - f).abs() / f < 1e-3, "{g} vs {f}");
    }
}

#[test]
fn method_peak_keeps_the_peak_picker_and_its_table() {
    let dir = tempfile::tempdir().unwrap();
    synth(dir.path(), "a.wav", 0.02, 3.12, 71);
    let r = quiet(&campaign(
        dir.path(),
        &[("a.wav", "A", "C")],
        "method = \"peak\"",
    ));
    assert_eq!(r.method, EstimationMethod::Peak);
    assert!(r.modal.is_none());
    assert_eq!(r.measured_hz, r.picked.frequencies_hz);
    let t2 = rotormodal::report::campaign::table2(&r);
    assert!(t2.header.iter().any(|h| h == "found_in"));
}

/// A point on the armature itself (`B = { body = "armature", x = 1.57 }`): the hammer hits the
/// sleeve, and the campaign's shape there is the sleeve's own W (which on the exciter differs
/// from the shaft's under it by the contact layer), mass-normalised and correlated as such.
#[test]
fn a_point_on_the_armature_measures_the_sleeves_own_shape() {
    let dir = tempfile::tempdir().unwrap();
    synth_at(dir.path(), "a.wav", "0.02", "3.12", 61, "50");
    synth_at(dir.path(), "b.wav", "armature@1.57", "3.12", 62, "50");
    synth_at(dir.path(), "c.wav", "3.12", "3.12", 63, "50");
    let r = quiet(&campaign_with(
        dir.path(),
        "B = { body = \"armature\", x = 1.57 }",
        &[
            ("a.wav", "A", "C"),
            ("b.wav", "B", "C"),
            ("c.wav", "C", "C"),
        ],
        "",
    ));
    let s = r.modal.as_ref().unwrap().shapes.as_ref().unwrap();
    assert_eq!(s.locations[1], RotorPoint::sleeve("armature", 1.57));
    assert_mass_normalised_as_model(s, 0.02);
    let c = r.correlation.as_ref().expect("shapes and a model");
    for (i, row) in c.matrix.iter().enumerate() {
        assert!(
            row[i] >= 0.99,
            "mode {}: MAC {:.4} on the diagonal",
            i + 1,
            row[i]
        );
    }
    // The shaft under the armature has another shape: a campaign that put B there would be
    // measurably off for some mode.
    let shaft = model_mass_normalised(&[RotorPoint::shaft(1.57)]);
    let sleeve = model_mass_normalised(&[RotorPoint::sleeve("armature", 1.57)]);
    assert!(shaft
        .iter()
        .zip(&sleeve)
        .any(|(a, b)| (a[0] - b[0]).abs() > 0.1 * b[0].abs().max(a[0].abs())));
}

#[test]
fn a_point_off_its_sleeve_or_on_a_sleeve_the_rotor_lacks_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    synth_at(dir.path(), "a.wav", "0.02", "3.12", 61, "50");
    for (b, says) in [
        (
            "B = { body = \"armature\", x = 0.3 }",
            "points.B: expected positions on the sleeve armature",
        ),
        (
            "B = { body = \"rotor\", x = 1.5 }",
            "points.B: expected a sleeve of the rotor (armature)",
        ),
    ] {
        let p = campaign_with(dir.path(), b, &[("a.wav", "A", "C")], "");
        let e = run(&p, false, &mut |_| {}).unwrap_err().to_string();
        assert!(e.contains(says), "{e}");
    }
}
