//! No solver loops forever: the rotor that hung nalgebra's unbounded Schur iteration, a
//! campaign that ran into it inside the identification, and 2 000 random parameter sets across
//! every default identification bound, each solved under a deadline so that a hang fails the
//! test instead of stalling the suite.
mod common;
use rotormodal::identify::default_bounds;
use rotormodal::model::{ExactSolver, PaperMatrix, RotorSpec, SearchLimit};
use std::sync::mpsc;
use std::time::Duration;

const HUNG: [(&str, &str); 4] = [
    ("materials.armature.youngs_modulus", "130000000000.0"),
    ("materials.armature.density", "9000.000000000004"),
    ("sleeves.armature.contact.k_w", "2831995.873950508"),
    ("sleeves.armature.contact.k_theta", "7027921.272585569"),
];

#[test]
fn the_rotor_that_hung_the_schur_iteration_gives_its_five_modes() {
    let mut cmd = assert_cmd::Command::cargo_bin("rotormodal").unwrap();
    cmd.arg("modes")
        .arg(common::repo("models/exciter.toml"))
        .args(["--count", "5"]);
    for (k, v) in HUNG {
        cmd.args(["--set", &format!("{k}={v}")]);
    }
    let out = cmd.timeout(Duration::from_secs(60)).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        text.lines()
            .filter(|l| l.trim_start().starts_with(char::is_numeric))
            .count(),
        5,
        "{text}"
    );
}

#[test]
fn a_campaign_freeing_only_density_and_contact_stiffness_finishes() {
    let dir = tempfile::tempdir().unwrap();
    let rec = common::repo("recordings/exciter");
    let toml = format!(
        r#"name = "density and k_w only"
rotor = "{rotor}"
[points]
A = 0.02
B = 1.57
C = 3.12
[[recordings]]
file = "{rec}/hit-A.csv"
hit = "A"
response = "C"
[[recordings]]
file = "{rec}/hit-B.wav"
hit = "B"
response = "C"
[[recordings]]
file = "{rec}/hit-C.wav"
hit = "C"
response = "C"
[signal]
fmax = 1000.0
[identify]
free = ["materials.armature.density", "sleeves.armature.contact.k_w"]
bounds = {{ "materials.armature.density" = [3000, 9000] }}
starts = 1
"#,
        rotor = common::repo("models/exciter.toml").display(),
        rec = rec.display()
    );
    let path = dir.path().join("campaign.toml");
    std::fs::write(&path, toml).unwrap();
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("run")
        .arg(&path)
        .args(["--quiet", "--format", "json"])
        .timeout(Duration::from_secs(120))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Log-uniform in [lo, hi].
fn log_uniform(state: &mut u64, lo: f64, hi: f64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    let x = (*state >> 11) as f64 / (1u64 << 53) as f64;
    (lo.ln() + (hi.ln() - lo.ln()) * x).exp()
}

#[test]
fn two_thousand_random_parameter_sets_across_the_default_bounds_all_finish() {
    let base = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let paths = [
        "materials.armature.youngs_modulus",
        "materials.armature.density",
        "sleeves.armature.contact.k_w",
        "sleeves.armature.contact.k_theta",
    ];
    let mut state = 0x5eed_2026_u64;
    let sets: Vec<Vec<f64>> = (0..2000)
        .map(|_| {
            paths
                .iter()
                .map(|p| {
                    let (lo, hi) = default_bounds(p, 1.0);
                    log_uniform(&mut state, lo, hi)
                })
                .collect()
        })
        .collect();
    let (tx, rx) = mpsc::channel();
    let worker_sets = sets.clone();
    std::thread::spawn(move || {
        for (i, values) in worker_sets.iter().enumerate() {
            let mut spec = base.clone();
            for (p, v) in paths.iter().zip(values) {
                spec.set_number(p, *v).unwrap();
            }
            let rotor = spec.build().unwrap();
            let t0 = std::time::Instant::now();
            let modes = ExactSolver::new(&rotor).natural_frequencies(SearchLimit::Count {
                count: 5,
                fmax_hz: None,
            });
            // The paper's indicator at one frequency goes through the same eigenvalue code.
            let h = PaperMatrix::new(&rotor).indicators(2.0 * std::f64::consts::PI * 150.0);
            drop(h);
            // Reported, not asserted: timings are for benchmarks.
            let seconds = t0.elapsed().as_secs_f64();
            if tx
                .send((i, modes.map(|m| m.frequencies_hz), seconds))
                .is_err()
            {
                return;
            }
        }
    });
    let mut failures = Vec::new();
    let mut slowest = 0.0f64;
    for received in 0..sets.len() {
        // Each solve takes about a millisecond; a minute means it is stuck.
        let (i, modes, seconds) = rx
            .recv_timeout(Duration::from_secs(60))
            .unwrap_or_else(|_| {
                panic!(
                    "a solve did not finish within 60 s: set {received}, {:?}",
                    sets[received]
                )
            });
        slowest = slowest.max(seconds);
        match modes {
            Ok(f) => {
                assert_eq!(f.len(), 5, "set {i} {:?}: {f:?}", sets[i]);
                assert!(
                    f.windows(2).all(|w| w[0] <= w[1]) && f[0] > 0.0,
                    "set {i}: {f:?}"
                );
            }
            Err(e) => failures.push(format!("set {i} {:?}: {e}", sets[i])),
        }
    }
    eprintln!(
        "slowest of 2000 solves (5 modes + one h): {:.1} ms; {} errors",
        1e3 * slowest,
        failures.len()
    );
    // Every set inside the default bounds is a rotor the identification may visit: each must
    // give its five modes (none failed when the bound was set; an error here is a regression).
    assert!(
        failures.is_empty(),
        "{} of 2000 sets failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
