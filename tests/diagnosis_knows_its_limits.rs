//! `diagnose --locate` where its model of the change (zone-wise looseness of both springs)
//! is not the truth, on synthetic campaigns at 40 dB whose truth is known (the exciter with
//! one zone of five changed, or the whole rotor's moduli): the change is either located
//! (right zone, right spring) or declared not explained, never read as another zone having
//! "gained" (or, where the points do not determine the zones, said not to be locatable); a
//! uniform change of the moduli calls no zone; another rotor is refused; renamed
//! points are reported as unused shapes.
mod common;
use std::path::{Path, PathBuf};

use common::campaign::{exciter_variant as rotor, Synthetic, ABC};

/// A campaign of hits at `points`, response at the last point, recorded from `truth` at
/// 40 dB, analysed against `model`.
fn campaign(dir: &Path, truth: &Path, model: &Path, points: &[(&str, f64)], seed: u64) -> PathBuf {
    Synthetic {
        truth,
        model,
        points,
        response: points[points.len() - 1].0,
        noise_db: 40.0,
        seed,
        extra: "",
    }
    .write(dir)
}

fn diagnose(base: &Path, later: &Path, extra: &[&str]) -> serde_json::Value {
    common::campaign::locate(base, &[later], 5, extra)
}

/// No zone but `allowed` is called changed, no changed zone "gained", and either `allowed`
/// is called changed or the verdict says the change is not explained.
fn located_or_not_explained(v: &serde_json::Value, allowed: usize) {
    let verdict = v["verdict"].to_string();
    let zones = v["zones"].as_array().unwrap();
    for (i, z) in zones.iter().enumerate() {
        if i != allowed {
            assert_eq!(z["changed"], false, "zone {i}: {z}\n{verdict}");
        }
    }
    assert!(!verdict.contains("gained"), "{verdict}");
    let located = zones[allowed]["changed"] == true;
    println!(
        "zone {allowed}: located {located}; not explained {}; cannot locate {}",
        verdict.contains("not explained"),
        verdict.contains("cannot locate")
    );
    assert!(
        located
            || verdict.contains("not explained")
            || verdict.contains("cannot locate")
            || verdict.contains("cannot tell which contact zone changed"),
        "neither located nor declared not explained or not locatable:\n{verdict}"
    );
    // No uniform change claimed for a zone's loss.
    assert!(!verdict.contains("every modulus changed"), "{verdict}");
}

#[test]
fn one_spring_of_zone_3_halved_is_located_or_declared_not_explained_never_gained() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, &intact, ABC, 10);
    for (kw, kt) in [(1.0, 0.5), (0.5, 1.0)] {
        let truth = rotor(dir.path(), 3, kw, kt, 1.0);
        let after = campaign(
            &dir.path().join(format!("after-{kw}-{kt}")),
            &truth,
            &intact,
            ABC,
            20,
        );
        for extra in [&[][..], &["--separate"][..]] {
            let v = diagnose(&base, &after, extra);
            located_or_not_explained(&v, 3);
        }
    }
}

#[test]
fn a_uniform_half_percent_softer_rotor_calls_no_zone_and_reads_as_a_uniform_change() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, &intact, ABC, 10);
    let warm = rotor(dir.path(), 0, 1.0, 1.0, 0.995);
    let after = campaign(&dir.path().join("warm"), &warm, &intact, ABC, 20);
    let v = diagnose(&base, &after, &[]);
    let verdict = v["verdict"].to_string();
    assert!(
        v["zones"]
            .as_array()
            .unwrap()
            .iter()
            .all(|z| z["changed"] == false),
        "{verdict}"
    );
    let g = &v["global"];
    let (r, se) = (
        g["modulus_ratio"].as_f64().unwrap(),
        g["modulus_ratio_se"].as_f64().unwrap(),
    );
    // The truth within two standard errors. (At A, B, C the global factor's standard error
    // is about the size of the 0.5 % change itself, 0.5 %: the verdict reads "uniform", and
    // its size is not resolved; the se is asserted only to stay below a 2 % change.)
    assert!((r - 0.995).abs() <= 2.0 * se && se < 0.01, "{g}");
    assert!(!verdict.contains("gained"), "{verdict}");
}

#[test]
fn another_rotor_is_refused_and_renamed_points_are_said_to_leave_the_shapes_unused() {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let base = campaign(&dir.path().join("base"), &intact, &intact, ABC, 10);
    let longer = dir.path().join("longer.toml");
    let text = std::fs::read_to_string(&intact).unwrap().replace(
        "{ length = 95,    outer_diameter = 194 }",
        "{ length = 195,    outer_diameter = 194 }",
    );
    std::fs::write(&longer, text).unwrap();
    let other = campaign(&dir.path().join("other"), &longer, &longer, ABC, 20);
    let v = diagnose(&base, &other, &[]);
    let verdict = v["verdict"].to_string();
    assert!(verdict.contains("not the baseline's rotor"), "{verdict}");
    assert!(
        !verdict.contains("no significant frequency change"),
        "{verdict}"
    );
    let renamed = &[("P", 0.02), ("Q", 1.57), ("R", 3.12)];
    let loose = rotor(dir.path(), 1, 0.5, 0.5, 1.0);
    let after = campaign(&dir.path().join("renamed"), &loose, &intact, renamed, 30);
    let verdict = diagnose(&base, &after, &[])["verdict"].to_string();
    assert!(verdict.contains("the shapes were not used"), "{verdict}");
    // One point renamed: the shapes are compared at the two shared, and the verdict names
    // the points left out.
    let one = &[("A", 0.02), ("B", 1.57), ("Z", 3.12)];
    let after = campaign(&dir.path().join("one-renamed"), &loose, &intact, one, 40);
    let verdict = diagnose(&base, &after, &[])["verdict"].to_string();
    assert!(
        verdict.contains("compared at the 2 point(s)")
            && verdict.contains("the baseline's C, this one's Z"),
        "{verdict}"
    );
}
