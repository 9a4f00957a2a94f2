//! A campaign whose recordings each carry two accelerometers (the hammer fixed at C, one
//! accelerometer at the driving point C and a second roving over A, D and B), the points
//! given by order (`response = ["C", "A"]`) and by channel name
//! (`{ channel = "acc_y", point = "D" }`): `run` gives the shapes at all four points, every
//! channel's, mass-normalised as the exact model the recordings were made from.
mod common;
use rotormodal::model::{ExactSolver, RotorPoint};
use std::path::Path;

const FREQUENCIES: &str = "103.1,173.4,232.8,389.1,610.9";

/// One channel of the exciter model hit at 3.12 m and measured at `response_m`, 60 dB noise.
fn synth(dir: &Path, name: &str, response_m: f64, seed: u64) -> String {
    let out = dir.join(name);
    let (code, _, err) = common::cli(&[
        "synth",
        common::repo("models/exciter.toml").to_str().unwrap(),
        "--hit",
        "3.12",
        "--response",
        &response_m.to_string(),
        "--frequencies",
        FREQUENCIES,
        "--noise-db",
        "60",
        "--seed",
        &seed.to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    std::fs::read_to_string(out).unwrap()
}

/// A two-accelerometer recording: time and force of the first synthesis (one force sensor),
/// `acc_x` measured at 3.12 m and `acc_y` at `second_m`, each with its own noise.
fn two_channel_recording(dir: &Path, name: &str, second_m: f64, seed: u64) {
    let x = synth(dir, "x.csv", 3.12, seed);
    let y = synth(dir, "y.csv", second_m, seed + 1000);
    let mut text = String::from("time_s,force [N],acc_x [m/s^2],acc_y [m/s^2]\n");
    for (lx, ly) in x.lines().zip(y.lines()).skip(1) {
        let acc_y = ly.rsplit(',').next().unwrap();
        text.push_str(&format!("{lx},{acc_y}\n"));
    }
    std::fs::write(dir.join(name), text).unwrap();
}

/// W/√m_modal of the model's first five modes at `at`, one row per mode.
fn model_mass_normalised(at: &[RotorPoint]) -> Vec<Vec<f64>> {
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    common::first_modes(&rotor, 5)
        .iter()
        .map(|f| {
            let (shape, w) = solver.mode_shape_at_points(*f, 600, at).unwrap();
            w.iter().map(|v| v / shape.modal_mass_kg.sqrt()).collect()
        })
        .collect()
}

#[test]
fn two_accelerometers_per_recording_give_shapes_at_every_channels_point() {
    // 60 dB below the peaks, three recordings of three hits: the residues of the weakest
    // accelerances (mode 1 at B, near its node) a per cent or so off; 3 % of each mode's
    // largest component holds over the seeds (rule: every seed, every point).
    for n in 0..3 {
        let seed = common::seed(300 + 10 * n);
        let dir = tempfile::tempdir().unwrap();
        two_channel_recording(dir.path(), "hit-c-a.csv", 0.02, seed);
        two_channel_recording(dir.path(), "hit-c-d.csv", 2.40, seed + 1);
        two_channel_recording(dir.path(), "hit-c-b.csv", 1.57, seed + 2);
        let campaign = dir.path().join("test.toml");
        std::fs::write(
            &campaign,
            format!(
                r#"rotor = "{}"
[points]
A = 0.02
B = 1.57
C = 3.12
D = 2.40
[signal]
fmax = 1000.0
[[recordings]]
file = "hit-c-a.csv"
hit = "C"
response = ["C", "A"]
[[recordings]]
file = "hit-c-d.csv"
hit = "C"
response = [{{ channel = "acc_y", point = "D" }}, {{ channel = "acc_x", point = "C" }}]
[[recordings]]
file = "hit-c-b.csv"
hit = "C"
response = ["C", "B"]
"#,
                common::repo("models/exciter.toml").display()
            ),
        )
        .unwrap();
        let r = common::cli_json(&["run", campaign.to_str().unwrap(), "--format", "json"]);
        let shapes = &r["modal"]["shapes"];
        let names: Vec<&str> = shapes["locations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l["point"].as_str().unwrap())
            .collect();
        assert_eq!(names, ["A", "B", "D", "C"], "{shapes}");
        let at: Vec<RotorPoint> = shapes["locations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| RotorPoint::shaft(l["x_m"].as_f64().unwrap()))
            .collect();
        let model = model_mass_normalised(&at);
        let modes = shapes["modes"].as_array().unwrap();
        assert_eq!(modes.len(), model.len(), "seed {seed}: {shapes}");
        for (i, (m, w)) in modes.iter().zip(&model).enumerate() {
            let phi = common::floats(&m["mass_normalised"]);
            let sign = phi.iter().zip(w).map(|(a, b)| a * b).sum::<f64>().signum();
            let big = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (k, (a, b)) in phi.iter().zip(w).enumerate() {
                assert!(
                    (sign * a - b).abs() <= 0.03 * big,
                    "seed {seed}, mode {} point {}: measured {a:.5e}, model {b:.5e} (1/√kg)",
                    i + 1,
                    names[k]
                );
            }
        }
    }
}
