//! Every number a `--set` path names is its own field: setting one path changes what that path
//! reads and nothing that any other path reads (a catch-all arm that sent an unmatched field to
//! `k_theta` would fail here).
mod common;
use rotormodal::model::RotorSpec;

const PATHS: &[&str] = &[
    "materials.steel.youngs_modulus",
    "materials.steel.density",
    "materials.steel.poisson_ratio",
    "materials.steel.shear_coefficient",
    "shaft.sections.1.length",
    "shaft.sections.1.outer_diameter",
    "shaft.sections.1.inner_diameter",
    "shaft.sections.1.shear_coefficient",
    "shaft.left.k_w",
    "shaft.left.k_theta",
    "shaft.right.k_w",
    "shaft.right.k_theta",
    "sleeves.armature.start",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
    "sleeves.armature.left.k_w",
    "sleeves.armature.left.k_theta",
    "sleeves.armature.right.k_w",
    "sleeves.armature.right.k_theta",
    "sleeves.armature.sections.0.length",
    "sleeves.armature.sections.0.outer_diameter",
    "sleeves.armature.sections.0.inner_diameter",
    "sleeves.armature.sections.0.shear_coefficient",
    "stations.0.position",
    "stations.0.mass",
    "stations.0.diametral_inertia",
    "stations.0.polar_inertia",
    "stations.0.k_w",
    "stations.0.k_theta",
    "stations.0.c_w",
    "stations.0.c_theta",
];

fn spec() -> RotorSpec {
    let mut s = RotorSpec::from_file(&common::repo("models/exciter-bearings.toml")).unwrap();
    // Free ends become springs on the first write; make every end springs up front so that
    // each path reads a number.
    for p in PATHS
        .iter()
        .filter(|p| p.contains(".left.") || p.contains(".right."))
    {
        s.set_number(p, 0.0).unwrap();
    }
    s
}

fn read_all(s: &mut RotorSpec) -> Vec<Option<f64>> {
    PATHS.iter().map(|p| s.get(p).unwrap()).collect()
}

#[test]
fn every_set_path_writes_its_own_field_and_no_other() {
    let mut before = spec();
    let base = read_all(&mut before);
    for (k, path) in PATHS.iter().enumerate() {
        let mut s = spec();
        // A value no field holds.
        let v = 12345.678 + k as f64;
        s.set_number(path, v).unwrap();
        let after = read_all(&mut s);
        assert_eq!(after[k], Some(v), "{path} does not read back what was set");
        for (j, other) in PATHS.iter().enumerate() {
            if j != k {
                assert_eq!(after[j], base[j], "setting {path} changed {other}");
            }
        }
    }
}
