//! Support springs many orders stiffer than the shaft (a clamp written as 1e15 N/m springs):
//! the FE cross-check stays with the exact solution for every mode count, and `compare` does
//! not cry wolf. Before the fix the FE first mode was 134.8, 163.4, 135.1, 134.9 Hz for
//! 1, 2, 4, 8 modes asked (exact 134.78 Hz).
mod common;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};

const STIFF: &str = r#"
name = "stiff springs"
[units]
length = "mm"
[materials.steel]
youngs_modulus = 210e9
density = 7800
poisson_ratio = 0.3
[materials.aluminium]
youngs_modulus = 70e9
density = 2700
poisson_ratio = 0.33
[shaft]
material = "steel"
sections = [
  { length = 400, outer_diameter = 120, inner_diameter = 40 },
  { length = 600, outer_diameter = 150, inner_diameter = 40, material = "aluminium" },
  { length = 500, outer_diameter = 120, inner_diameter = 40 },
]
left = { k_w = 1e15, k_theta = 1e15 }
right = { k_w = 1e15, k_theta = 1e15 }
[[sleeves]]
name = "a"
start = 450
material = "steel"
sections = [ { length = 300, outer_diameter = 260, inner_diameter = 150 } ]
contact = { k_w = 4e8, k_theta = 3e8 }
[[sleeves]]
name = "b"
start = 1100
material = "aluminium"
sections = [ { length = 250, outer_diameter = 220, inner_diameter = 120 } ]
contact = { k_w = 2e9, k_theta = 1e8 }
[[stations]]
name = "disk"
position = 300
mass = 20
diametral_inertia = 0.3
"#;

fn count(n: usize) -> SearchLimit {
    SearchLimit::Count {
        count: n,
        fmax_hz: None,
    }
}

#[test]
fn fe_modes_of_a_rotor_on_1e15_springs_match_the_exact_ones_for_any_mode_count() {
    let rotor = Rotor::from_toml_str(STIFF).unwrap();
    let exact = ExactSolver::new(&rotor)
        .natural_frequencies(count(12))
        .unwrap()
        .frequencies_hz;
    for n in [1, 2, 4, 8, 12] {
        let fe = fe_natural_frequencies(&rotor, FeOptions::default(), count(n))
            .unwrap()
            .frequencies_hz;
        assert_eq!(fe.len(), n);
        for (i, f) in fe.iter().enumerate() {
            // The default mesh's discretisation error on the cross-check rotors is ≤ 0.006 %.
            assert!(
                common::rel(*f, exact[i]) < 5e-4,
                "{n} modes asked, mode {}: FE {f} vs exact {}",
                i + 1,
                exact[i]
            );
        }
    }
}

#[test]
fn compare_says_nothing_when_fe_and_exact_agree_within_the_discretisation_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stiff.toml");
    std::fs::write(&path, STIFF).unwrap();
    for rotor in [
        path,
        common::repo("models/exciter.toml"),
        common::repo("models/stepped-rotor.toml"),
    ] {
        let out = assert_cmd::Command::cargo_bin("rotormodal")
            .unwrap()
            .arg("compare")
            .arg(&rotor)
            .args(["--count", "6"])
            .output()
            .unwrap();
        assert!(out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("warning"), "{}: {err}", rotor.display());
    }
}
