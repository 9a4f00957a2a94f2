#![allow(dead_code)]
pub mod random;
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
use std::path::PathBuf;

pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

pub fn load(path: &str, sets: &[(&str, f64)]) -> Rotor {
    let sets: Vec<(String, String)> = sets
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    Rotor::from_file(&repo(path), &sets).expect("shipped model loads")
}

pub fn first_modes(rotor: &Rotor, n: usize) -> Vec<f64> {
    let f = ExactSolver::new(rotor)
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })
        .expect("solve");
    assert_eq!(f.frequencies_hz.len(), n, "found fewer modes than asked");
    f.frequencies_hz
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A uniform steel beam as a rotor file.
pub fn uniform_beam(length_m: f64, d_m: f64, left: &str, right: &str, theory: &str) -> Rotor {
    Rotor::from_toml_str(&format!(
        r#"
name = "uniform"
{theory}
[materials.steel]
youngs_modulus = 210e9
density = 7800
poisson_ratio = 0.3
[shaft]
material = "steel"
sections = [ {{ length = {length_m}, outer_diameter = {d_m} }} ]
left = "{left}"
right = "{right}"
"#
    ))
    .expect("valid uniform beam")
}

/// Runs the binary from the repository root; (exit code, stdout, stderr).
pub fn cli(args: &[&str]) -> (Option<i32>, Vec<u8>, String) {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .args(args)
        .current_dir(repo(""))
        .output()
        .unwrap();
    (
        out.status.code(),
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs the binary, expects success and parses its stdout as JSON.
pub fn cli_json(args: &[&str]) -> serde_json::Value {
    let (code, stdout, stderr) = cli(args);
    assert_eq!(code, Some(0), "{stderr}");
    serde_json::from_slice(&stdout).unwrap()
}
