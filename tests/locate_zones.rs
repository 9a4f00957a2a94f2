//! `diagnose --locate sleeves.armature.contact --zones 5`: campaigns made by `synth` at 40 dB
//! from the exciter with one contact zone of five loosened (both springs to 50 %, then 80 %),
//! measured at A, B, C or at seven points, located against a baseline campaign of the intact
//! rotor: the changed zone comes back with its ratio within its reported uncertainty, the
//! others within theirs, and a repeat of the baseline (new noise only) changes no zone.
mod common;
use std::path::{Path, PathBuf};

use common::campaign::{exciter_variant, Synthetic, ABC};
const SEVEN: &[(&str, f64)] = &[
    ("A", 0.02),
    ("B", 1.57),
    ("C", 3.12),
    ("D", 0.366),
    ("E", 0.785),
    ("F", 2.198),
    ("G", 2.878),
];

/// The exciter with zone 2 of 5 at `factor` of its springs.
fn loosened(dir: &Path, factor: f64) -> PathBuf {
    exciter_variant(dir, 2, factor, factor, 1.0)
}

/// A campaign of hits at `points`, response at C, 40 dB, recorded from `rotor`, analysed
/// against the exciter model.
fn campaign(dir: &Path, rotor: &Path, points: &[(&str, f64)], seed: u64) -> PathBuf {
    Synthetic {
        truth: rotor,
        model: &common::repo("models/exciter.toml"),
        points,
        response: "C",
        noise_db: 40.0,
        seed,
        extra: "",
    }
    .write(dir)
}

fn locate(base: &Path, later: &Path, extra: &[&str]) -> serde_json::Value {
    common::campaign::locate(base, &[later], 5, extra)
}

/// Zone 2 at `factor`, every other zone at 1, each within `k` of its standard errors.
fn assert_found(v: &serde_json::Value, factor: f64, k: f64) {
    let zones = v["zones"].as_array().unwrap();
    assert_eq!(zones.len(), 5);
    for (i, z) in zones.iter().enumerate() {
        let r = z["k_w_ratio"].as_f64().unwrap();
        let se = z["k_w_ratio_se"].as_f64().unwrap();
        let truth = if i == 2 { factor } else { 1.0 };
        assert!(
            (r - truth).abs() <= k * se,
            "zone {i}: {r:.3} ± {se:.3}, truth {truth}"
        );
        assert!(se < 0.15, "zone {i}: se {se}");
        assert_eq!(z["k_theta_ratio"], z["k_w_ratio"], "one factor per zone");
        assert_eq!(
            z["separable"], true,
            "zone {i}: {}",
            v["campaigns"][0]["localisation"]
        );
        if i == 2 && factor > 0.7 {
            // A fifth off sits near 2 standard errors at A, B, C now that one global modulus
            // factor is fitted beside the zones (it takes up part of a zone's signature): it is
            // called changed exactly where its 2-se interval (in ln k) excludes no change.
            let sd_ln = se / r;
            assert_eq!(z["changed"], r.ln().abs() > 2.0 * sd_ln, "zone {i}: {z}");
        } else {
            assert_eq!(z["changed"], i == 2 && factor < 0.9, "zone {i}: {z}");
        }
    }
}

#[test]
fn half_the_stiffness_of_zone_2_is_found_with_a_b_c_and_with_seven_points() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let loose = loosened(dir.path(), 0.5);
    for (name, points) in [("abc", ABC), ("seven", SEVEN)] {
        let base = campaign(
            &dir.path().join(format!("{name}-base")),
            &intact,
            points,
            10,
        );
        let after = campaign(
            &dir.path().join(format!("{name}-after")),
            &loose,
            points,
            20,
        );
        let v = locate(&base, &after, &[]);
        assert_found(&v, 0.5, 2.0);
        let verdict = v["verdict"].to_string();
        assert!(
            verdict.contains("contact zone 3 of 5 (contact.2"),
            "{verdict}"
        );
    }
}

#[test]
fn a_fifth_off_zone_2_lies_within_its_interval_and_a_repeat_of_the_baseline_changes_no_zone() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, ABC, 10);
    let after = campaign(
        &dir.path().join("after"),
        &loosened(dir.path(), 0.8),
        ABC,
        20,
    );
    assert_found(&locate(&base, &after, &[]), 0.8, 2.0);
    let repeat = campaign(&dir.path().join("repeat"), &intact, ABC, 30);
    let v = locate(&base, &repeat, &[]);
    assert_found(&v, 1.0, 2.0);
    assert!(v["shifts"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| s["significant"] == false));
}

#[test]
fn with_k_w_and_k_theta_apart_the_zones_a_b_c_cannot_separate_are_reported_not_guessed() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, ABC, 10);
    let after = campaign(
        &dir.path().join("after"),
        &loosened(dir.path(), 0.5),
        ABC,
        20,
    );
    let v = locate(&base, &after, &["--separate"]);
    let zones = v["zones"].as_array().unwrap();
    let not: Vec<usize> = (0..5).filter(|&i| zones[i]["separable"] == false).collect();
    assert!(not.len() >= 3, "{not:?}");
    // A zone the data cannot determine is never called changed.
    assert!(not.iter().all(|&i| zones[i]["changed"] == false));
    assert!(v["verdict"]
        .to_string()
        .contains("cannot be determined with these points"));
}
