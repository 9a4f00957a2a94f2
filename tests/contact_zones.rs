//! A sleeve's contact in zones along it (issue 18): one zone is the uniform contact bit for
//! bit, equal zones with the same springs add up to it (1e-9), a zone addressed by
//! `--set sleeves.armature.contact.2.k_w` is the explicit list's zone 2, the FE cross-check
//! follows a loosened zone, and loosening any zone lowers every frequency (Rayleigh).
mod common;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{Rotor, RotorSpec, SearchLimit};

const UNIFORM: &str = "contact = { k_w = 413397935, k_theta = 311125997 }";

/// The exciter with its contact line replaced by `contact`.
fn exciter_with(contact: &str) -> RotorSpec {
    let text = std::fs::read_to_string(common::repo("models/exciter.toml")).unwrap();
    assert!(text.contains(UNIFORM));
    RotorSpec::from_toml_str(&text.replace(UNIFORM, contact), "exciter").unwrap()
}

fn exact(r: &Rotor, n: usize) -> Vec<f64> {
    common::first_modes(r, n)
}

fn fe(r: &Rotor, n: usize) -> Vec<f64> {
    fe_natural_frequencies(
        r,
        FeOptions::default(),
        SearchLimit::Count {
            count: n,
            fmax_hz: None,
        },
    )
    .unwrap()
    .frequencies_hz
}

#[test]
fn one_zone_is_the_uniform_contact_bit_for_bit() {
    let uniform = exciter_with(UNIFORM).build().unwrap();
    for one in [
        "contact = [ { length = 1361, k_w = 413397935, k_theta = 311125997 } ]",
        "contact = { k_w = 413397935, k_theta = 311125997, zones = 1 }",
    ] {
        let r = exciter_with(one).build().unwrap();
        assert_eq!(exact(&r, 8), exact(&uniform, 8), "{one}");
        assert_eq!(fe(&r, 8), fe(&uniform, 8), "{one}");
    }
}

#[test]
fn equal_zones_with_the_same_springs_add_up_to_the_uniform_contact() {
    let uniform = exact(&exciter_with(UNIFORM).build().unwrap(), 8);
    for split in [
        "contact = { k_w = 413397935, k_theta = 311125997, zones = 5 }",
        "contact = [ { length = 500, k_w = 413397935, k_theta = 311125997 }, { length = 861, k_w = 413397935, k_theta = 311125997 } ]",
    ] {
        let f = exact(&exciter_with(split).build().unwrap(), 8);
        for (a, b) in f.iter().zip(&uniform) {
            assert!((a - b).abs() < 1e-9 * b, "{split}: {a} vs {b}");
        }
    }
}

#[test]
fn a_zone_set_by_path_is_the_lists_zone_and_the_fe_cross_check_follows_it() {
    let mut by_path = exciter_with("contact = { k_w = 413397935, k_theta = 311125997, zones = 5 }");
    by_path
        .set("sleeves.armature.contact.2.k_w", "206698967.5")
        .unwrap();
    by_path
        .set("sleeves.armature.contact.2.k_theta", "155562998.5")
        .unwrap();
    let z = |kw: &str, kt: &str| format!("{{ length = 272.2, k_w = {kw}, k_theta = {kt} }}");
    let full = z("413397935", "311125997");
    let half = z("206698967.5", "155562998.5");
    let list = format!("contact = [ {full}, {full}, {half}, {full}, {full} ]");
    let a = exact(&by_path.build().unwrap(), 8);
    let b = exact(&exciter_with(&list).build().unwrap(), 8);
    assert_eq!(a, b);
    assert_eq!(
        by_path.get("sleeves.armature.contact.2.k_w").unwrap(),
        Some(206698967.5)
    );
    // The FE model, meshed on the zones, agrees with the exact solution as for uniform contact.
    let f = fe(&by_path.build().unwrap(), 8);
    for (x, e) in f.iter().zip(&a) {
        assert!((x - e).abs() < 1e-4 * e, "FE {x} vs exact {e}");
    }
    // Halving one zone's springs lowers every frequency, and moves some by more than 0.1 %.
    let uniform = exact(&exciter_with(UNIFORM).build().unwrap(), 8);
    assert!(a.iter().zip(&uniform).all(|(l, u)| l <= u));
    assert!(a.iter().zip(&uniform).any(|(l, u)| (u - l) / u > 1e-3));
}

#[test]
fn zones_are_checked_and_addressed_by_name_with_clear_errors() {
    let short =
        exciter_with("contact = [ { length = 1000, k_w = 413397935, k_theta = 311125997 } ]");
    let e = short.build().unwrap_err().to_string();
    assert!(
        e.contains("sleeves.armature.contact") && e.contains("1361 mm") && e.contains("1000 mm"),
        "{e}"
    );
    let mut zoned = exciter_with("contact = { k_w = 413397935, k_theta = 311125997, zones = 5 }");
    let e = zoned
        .set("sleeves.armature.contact.5.k_w", "1")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("contact zone 5 is out of range") && e.contains("0 to 4"),
        "{e}"
    );
    let mut list = exciter_with(
        "contact = [ { length = 600, k_w = 1e8, k_theta = 1e8 }, { length = 761, k_w = 4e8, k_theta = 3e8 } ]",
    );
    let e = list
        .set("sleeves.armature.contact.k_w", "1")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("the contact has 2 zones") && e.contains("contact.I.k_w"),
        "{e}"
    );
    assert!(list
        .number_paths()
        .contains(&"sleeves.armature.contact.1.k_theta".to_string()));
    let text = std::fs::read_to_string(common::repo("models/exciter.toml"))
        .unwrap()
        .replace(UNIFORM, "contact = [ { length = 1361, k_w = 1e8 } ]");
    let e = RotorSpec::from_toml_str(&text, "x.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("k_theta"), "{e}");
}

/// `campbell` sees the zones too: on the exciter on its bearings, zone 2 halved by path gives
/// the explicit list's whirl lines, and lines below the intact rotor's.
#[test]
fn campbell_honours_a_loosened_zone() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(common::repo("models/exciter-bearings.toml")).unwrap();
    assert!(text.contains(UNIFORM));
    let write = |name: &str, contact: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text.replace(UNIFORM, contact)).unwrap();
        p.display().to_string()
    };
    let zoned = write(
        "zoned.toml",
        "contact = { k_w = 413397935, k_theta = 311125997, zones = 5 }",
    );
    let z = |kw: &str, kt: &str| format!("{{ length = 272.2, k_w = {kw}, k_theta = {kt} }}");
    let (full, half) = (z("413397935", "311125997"), z("206698967.5", "155562998.5"));
    let list = write(
        "list.toml",
        &format!("contact = [ {full}, {full}, {half}, {full}, {full} ]"),
    );
    let run = |rotor: &str, sets: &[&str]| {
        let mut a = vec![
            "campbell", rotor, "--speeds", "0:3000:4", "--fmax", "400", "--format", "json",
        ];
        for s in sets {
            a.extend(["--set", s]);
        }
        common::cli_json(&a)
    };
    let by_path = run(
        &zoned,
        &[
            "sleeves.armature.contact.2.k_w=206698967.5",
            "sleeves.armature.contact.2.k_theta=155562998.5",
        ],
    );
    let by_list = run(&list, &[]);
    let intact = run(
        &common::repo("models/exciter-bearings.toml")
            .display()
            .to_string(),
        &[],
    );
    let lines = |v: &serde_json::Value| v["lines"].to_string();
    assert_eq!(lines(&by_path), lines(&by_list));
    assert_ne!(lines(&by_path), lines(&intact));
}
