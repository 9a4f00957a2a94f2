//! Every number a `--set` path names is its own field: setting one path changes what that path
//! reads and nothing that any other path reads (a catch-all arm that sent an unmatched field to
//! `k_theta` would fail here).
mod common;
use rotormodal::model::RotorSpec;

/// Every number path of the exciter on its bearings (materials, sections, ends, the sleeve and
/// its contact, stations), with every end given springs so that each path reads a number.
fn spec_and_paths() -> (RotorSpec, Vec<String>) {
    let mut s = RotorSpec::from_file(&common::repo("models/exciter-bearings.toml")).unwrap();
    for end in [
        "shaft.left",
        "shaft.right",
        "sleeves.armature.left",
        "sleeves.armature.right",
    ] {
        s.set_number(&format!("{end}.k_w"), 0.0).unwrap();
    }
    let paths = s.number_paths();
    (s, paths)
}

fn read_all(s: &mut RotorSpec, paths: &[String]) -> Vec<Option<f64>> {
    paths.iter().map(|p| s.get(p).unwrap()).collect()
}

#[test]
fn the_path_list_covers_every_kind_of_number_in_the_file() {
    let (_, paths) = spec_and_paths();
    for p in [
        "materials.steel.youngs_modulus",
        "materials.armature.shear_coefficient",
        "shaft.sections.1.inner_diameter",
        "shaft.left.k_theta",
        "sleeves.armature.start",
        "sleeves.armature.contact.k_w",
        "sleeves.armature.right.k_w",
        "sleeves.armature.sections.0.outer_diameter",
        "stations.0.c_theta",
        "stations.1.position",
    ] {
        assert!(paths.iter().any(|q| q == p), "{p} missing from {paths:?}");
    }
    // 2 materials × 4, 11 shaft sections × 4, 4 ends × 2, the sleeve's start and contact,
    // its sections × 4, 2 stations × 8.
    let n_sections = paths.iter().filter(|p| p.ends_with(".length")).count();
    assert_eq!(paths.len(), 8 + 4 * n_sections + 8 + 3 + 16, "{paths:?}");
}

#[test]
fn every_set_path_writes_its_own_field_and_no_other() {
    let (mut before, paths) = spec_and_paths();
    let base = read_all(&mut before, &paths);
    for (k, path) in paths.iter().enumerate() {
        let mut s = before.clone();
        // A value no field holds.
        let v = 12345.678 + k as f64;
        s.set_number(path, v).unwrap();
        let after = read_all(&mut s, &paths);
        assert_eq!(after[k], Some(v), "{path} does not read back what was set");
        for (j, other) in paths.iter().enumerate() {
            if j != k {
                assert_eq!(after[j], base[j], "setting {path} changed {other}");
            }
        }
    }
}
