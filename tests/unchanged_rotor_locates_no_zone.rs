//! Issue 28's false-alarm requirement: repeats of a test of an unchanged rotor (the exciter,
//! hits at A, B, C, response at C; only the noise drawn anew) located against a baseline of
//! the same rotor at the same noise level must call no contact zone changed, at 40, 30 and
//! 20 dB ("cannot tell", "cannot locate" and "not explained" are right answers; a located
//! zone is not).
//!
//! Each repeat is an independent pair: its baseline and its later test both drawn afresh
//! (baseline seed 9000 + 10 n, later 9500 + 10 n, through `common::seed`). Ten repeats
//! against one shared baseline are not independent: a baseline drawn 2 σ off in one shape
//! component moves every repeat's localisation the same way, so one unlucky baseline makes
//! ten false zones, and zero in ten says little about the rate.
//!
//! Rule: 0 located zones in 10 pairs at each level. Zones are called changed only where the
//! zones' likelihood ratio rejects (`nested.rs`, at half the family-wise 5 %) and then by
//! Holm's rule over the determined factors and the uniform one (family-wise 5 %): with
//! honest errors a pair raises a false zone with probability at most 0.05, and 1 or more in
//! 10 with P ≤ 0.40; the rows also carry the 0.03 % frequency and 0.01 shape repeatability a
//! synthetic repeat does not have, so the true rate is far below the bound. The assertion is
//! 0 of 10 (any false zone is reported with its evidence). At 20 dB "cannot tell" (the
//! quality gate: MPC, coherence) is the expected answer. The rates of each outcome and each
//! pair's tests are printed.
mod common;
use common::campaign::locate;
use std::path::{Path, PathBuf};

const PAIRS: u64 = 10;

fn campaign(dir: &Path, noise_db: f64, seed: u64) -> PathBuf {
    common::campaign::abc(dir, &common::repo("models/exciter.toml"), noise_db, seed)
}

fn pairs_at(noise_db: f64) {
    let dir = tempfile::tempdir().unwrap();
    let (mut located, mut unexplained, mut global, mut doubted) = (0, 0, 0, 0);
    let mut false_zones = Vec::new();
    for n in 0..PAIRS {
        let base = campaign(&dir.path().join(format!("b{n}")), noise_db, 9000 + 10 * n);
        let later = campaign(&dir.path().join(format!("r{n}")), noise_db, 9500 + 10 * n);
        let v = locate(&base, &[&later], 5, &[]);
        let l = &v["campaigns"][0]["localisation"];
        let zones = l["zones"].as_array().unwrap();
        let changed: Vec<usize> = (0..zones.len())
            .filter(|&i| zones[i]["changed"] == true)
            .collect();
        located += usize::from(!changed.is_empty());
        unexplained += usize::from(l["adequacy"]["explained"] == false);
        global += usize::from(l["global"]["changed"] == true);
        doubted += usize::from(!l["quality_doubts"].as_array().unwrap().is_empty());
        let t = &l["nested"];
        let f = |x: &serde_json::Value| x.as_f64().unwrap_or(f64::NAN);
        println!(
            "{noise_db} dB, pair {n}: zones changed {changed:?}; χ² {:.1} for {:.1} dof; zones' LR {:.1} for {:.1} dof (p {:.3}); modulus {:.4} ± {:.4}",
            f(&l["adequacy"]["chi2"]),
            f(&l["adequacy"]["dof"]),
            f(&t["chi2_uniform_only"]) - f(&t["chi2_both"]),
            f(&t["zone_dof"]),
            f(&t["zones_p"]),
            f(&l["global"]["modulus_ratio"]),
            f(&l["global"]["modulus_ratio_se"]),
        );
        if !changed.is_empty() {
            false_zones.push(format!("pair {n}: {}", v["verdict"]));
        }
    }
    println!(
        "{noise_db} dB: {located} of {PAIRS} pairs located a zone, {unexplained} not explained, {doubted} below the shapes' quality gate, {global} a uniform change"
    );
    assert!(
        false_zones.is_empty(),
        "zones located in an unchanged rotor\n{}",
        false_zones.join("\n")
    );
}

#[test]
fn ten_independent_pairs_at_40_db_of_an_unchanged_rotor_locate_no_zone() {
    pairs_at(40.0);
}

#[test]
fn ten_independent_pairs_at_30_db_of_an_unchanged_rotor_locate_no_zone() {
    pairs_at(30.0);
}

#[test]
fn ten_independent_pairs_at_20_db_of_an_unchanged_rotor_locate_no_zone() {
    pairs_at(20.0);
}
