//! Issue 28's rows "a later test with 4 modes instead of 5" and "one contact zone loosened":
//! the identified parameters' verdict lines only for changes the data determine and the
//! identified parameters can describe. The exciter, hits at A, B, C at 40 dB, E_a, ρ_a, k_w
//! and k_θ identified in every campaign (seeds through `common::seed`).
//!
//! Rules.
//! - Four modes, the rotor unchanged, three draws: no line states a change of the armature's
//!   modulus (its ratio is either determined worse than 10 % and "not compared", or tested by
//!   Holm's rule at 5 % family-wise over the determined parameters: a false line with
//!   probability ≤ 0.05 a draw); asserted: a line on any parameter in at most 1 of 3 draws
//!   (P ≤ 0.007 for two or more), and none on the modulus.
//! - Contact zone 1 of five at half its stiffness, three draws: the later identification's
//!   frequency residuals scatter hundreds of times beyond the baseline's (uniform parameters
//!   cannot describe one zone's loss; measured 1.7–2.0 % against 0.003 %): F = 4–5·10⁵, whose
//!   p-value is still only about 1e-3 because the baseline's frequency group keeps one degree
//!   of freedom (five frequencies, four parameters), below the 0.01 level in every draw; so
//!   no parameter line is stated in any, and the verdict says why.
mod common;
use common::campaign::{exciter_variant, Synthetic, ABC};
use std::path::{Path, PathBuf};

const IDENTIFY: &str = "[identify]\nfree = [\"materials.armature.youngs_modulus\", \"materials.armature.density\", \"sleeves.armature.contact.k_w\", \"sleeves.armature.contact.k_theta\"]\nbounds = { \"materials.armature.youngs_modulus\" = [10e9, 130e9], \"materials.armature.density\" = [3000, 9000] }\nstarts = 4\n";

fn campaign(dir: &Path, truth: &Path, seed: u64) -> PathBuf {
    Synthetic {
        truth,
        model: &common::repo("models/exciter.toml"),
        points: ABC,
        response: "C",
        noise_db: 40.0,
        seed,
        extra: IDENTIFY,
    }
    .write(dir)
}

/// `campaign` with the recordings of the first four modes only.
fn four_modes(dir: &Path, seed: u64) -> PathBuf {
    let p = campaign(dir, &common::repo("models/exciter.toml"), seed);
    for (k, (n, x)) in ABC.iter().enumerate() {
        let out = dir.join(format!("hit-{n}.wav"));
        let (code, _, err) = common::cli(&[
            "synth",
            common::repo("models/exciter.toml").to_str().unwrap(),
            "--hit",
            &x.to_string(),
            "--response",
            "3.12",
            "--modes",
            "4",
            "--noise-db",
            "40",
            "--seed",
            &common::seed(seed + k as u64).to_string(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(0), "{err}");
    }
    p
}

fn diagnose(base: &Path, later: &[PathBuf]) -> serde_json::Value {
    let mut a = vec!["diagnose", base.to_str().unwrap()];
    a.extend(later.iter().map(|p| p.to_str().unwrap()));
    a.extend(["--format", "json", "--quiet"]);
    common::cli_json(&a)
}

/// The verdict's lines on one campaign that state a parameter's ratio.
fn parameter_lines(v: &serde_json::Value, name: &str) -> Vec<String> {
    v["verdict"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| s.as_str())
        .filter(|s| s.starts_with(name) && s.contains("% of the baseline's."))
        .map(String::from)
        .collect()
}

#[test]
fn four_modes_state_no_modulus_change_and_a_loosened_zone_states_no_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, 500);
    let loose = exciter_variant(dir.path(), 1, 0.5, 0.5, 1.0);
    let mut later: Vec<PathBuf> = (0..3)
        .map(|n| four_modes(&dir.path().join(format!("four-{n}")), 600 + 10 * n))
        .collect();
    later.extend(
        (0..3).map(|n| campaign(&dir.path().join(format!("zone-{n}")), &loose, 700 + 10 * n)),
    );
    let v = diagnose(&base, &later);
    let c = v["campaigns"].as_array().unwrap();
    let mut with_lines = 0;
    for (n, (p, c)) in later.iter().zip(c).enumerate() {
        let name = c["name"].as_str().unwrap();
        let lines = parameter_lines(&v, name);
        for q in c["parameters"].as_array().unwrap() {
            println!(
                "{}: {} ratio {:.3} ± {:.3}",
                p.parent().unwrap().file_name().unwrap().to_string_lossy(),
                q["path"].as_str().unwrap(),
                q["ratio"].as_f64().unwrap(),
                q["ratio_se"].as_f64().unwrap()
            );
        }
        if n < 3 {
            assert!(
                !lines.iter().any(|l| l.contains("youngs_modulus")),
                "{lines:?}"
            );
            with_lines += usize::from(!lines.is_empty());
        } else {
            let why = c["parameters_unexplained"].as_str().unwrap_or_default();
            println!("{why}");
            assert!(lines.is_empty(), "{lines:?}");
            assert!(
                why.contains("not of the identified parameters' kind"),
                "{c}"
            );
        }
    }
    assert!(
        with_lines <= 1,
        "parameter lines in {with_lines} of 3 four-mode draws\n{}",
        v["verdict"]
    );
}
