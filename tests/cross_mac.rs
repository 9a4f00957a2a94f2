//! `rotormodal mac`: two campaigns' modes paired by the cross-MAC of their measured shapes. The
//! second campaign is of the same rotor with the armature's Young's modulus lowered from
//! 76.9 to 12 GPa, which brings an armature mode below the shaft's fourth (model modes 4 and 5
//! swap shapes): its fifth mode is the baseline's fourth, 3.9 % lower, and its fourth mode is
//! nobody's.
mod common;
use rotormodal::correlate::{mac_real, pair_by_mac};
use rotormodal::model::ExactSolver;
use std::path::{Path, PathBuf};

const POINTS: [(&str, f64); 4] = [("A", 0.02), ("B", 1.57), ("C", 3.12), ("D", 2.4)];

/// A campaign of hits at every point, response at C, of the exciter with `sets`, five modes.
fn campaign(dir: &Path, sets: &[&str]) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let rotor = common::repo("models/exciter.toml").display().to_string();
    let mut text = format!("rotor = \"{rotor}\"\n[points]\n");
    for (n, x) in POINTS {
        text.push_str(&format!("{n} = {x}\n"));
    }
    text.push_str("[signal]\nfmax = 1000.0\n");
    for (k, (n, x)) in POINTS.iter().enumerate() {
        let file = dir.join(format!("hit-{n}.wav"));
        let mut args = vec![
            "synth".to_string(),
            rotor.clone(),
            "--hit".into(),
            x.to_string(),
            "--response".into(),
            "3.12".into(),
            "--modes".into(),
            "5".into(),
            "--noise-db".into(),
            "50".into(),
            "--seed".into(),
            (70 + k).to_string(),
            "--out".into(),
            file.display().to_string(),
        ];
        for s in sets {
            args.extend(["--set".to_string(), s.to_string()]);
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, _, err) = common::cli(&refs);
        assert_eq!(code, Some(0), "{err}");
        text.push_str(&format!(
            "[[recordings]]\nfile = \"hit-{n}.wav\"\nhit = \"{n}\"\nresponse = \"C\"\n"
        ));
    }
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// The model's first five modes' W at the points, with `e_a`.
fn model(e_a: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let rotor = common::load(
        "models/exciter.toml",
        &[("materials.armature.youngs_modulus", e_a)],
    );
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 5);
    let at: Vec<f64> = POINTS.iter().map(|p| p.1).collect();
    let w = f
        .iter()
        .map(|fk| solver.mode_shape_at(*fk, 2, &at).unwrap().1)
        .collect();
    (f, w)
}

#[test]
fn a_later_campaign_whose_modes_swapped_is_paired_by_shape_as_the_models_are() {
    let dir = tempfile::tempdir().unwrap();
    let before = campaign(&dir.path().join("before"), &[]);
    let after = campaign(
        &dir.path().join("after"),
        &["materials.armature.youngs_modulus=1.2e10"],
    );
    let svg = dir.path().join("cross.svg");
    let v = common::cli_json(&[
        "mac",
        before.to_str().unwrap(),
        after.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // The shared points, along the shaft (a MAC does not depend on their order).
    assert_eq!(v["points"], serde_json::json!(["A", "B", "D", "C"]));
    // The pairing of the exact shapes of the two models (the independent value).
    let (fa, wa) = model(76943391600.0);
    let (fb, wb) = model(1.2e10);
    let exact: Vec<Vec<f64>> = wa
        .iter()
        .map(|x| {
            let c: Vec<num_complex::Complex64> = x.iter().map(|v| (*v).into()).collect();
            wb.iter().map(|y| mac_real(&c, y)).collect()
        })
        .collect();
    let expected: Vec<Option<usize>> = pair_by_mac(&exact, &fa, &fb, 0.6)
        .iter()
        .map(|p| p.model)
        .collect();
    assert_eq!(
        expected[3],
        Some(4),
        "the swap: baseline mode 4 is the later mode 5"
    );
    let found: Vec<Option<usize>> = v["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["model"].as_u64().map(|j| j as usize))
        .collect();
    assert_eq!(found, expected);
    // The measured cross-MAC of each pair is the exact one within 0.02 (50 dB noise).
    let matrix = &v["matrix"];
    for (i, j) in expected.iter().enumerate() {
        if let Some(j) = j {
            let m = matrix[i][*j].as_f64().unwrap();
            assert!(
                m > 0.9 && (m - exact[i][*j]).abs() < 0.02,
                "{i}-{j}: {m} vs {}",
                exact[i][*j]
            );
        }
    }
}

#[test]
fn campaigns_without_two_shared_points_are_refused_naming_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let before = campaign(&dir.path().join("before"), &[]);
    let other = dir.path().join("before").join("other.toml");
    let text = std::fs::read_to_string(&before)
        .unwrap()
        .replace("A = 0.02", "A = 0.05")
        .replace("B = 1.57", "B = 1.6")
        .replace("D = 2.4", "D = 2.5");
    std::fs::write(&other, text).unwrap();
    let (code, _, err) = common::cli(&["mac", before.to_str().unwrap(), other.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("share 1 measuring point"), "{err}");
}
