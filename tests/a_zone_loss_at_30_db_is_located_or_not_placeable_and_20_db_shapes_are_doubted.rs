//! Issue 28's "30 dB, zone 1 at 60 %" row and the data-quality gate's coherence: the exciter
//! with contact zone 1 (0-based, `contact.1`) of five at 60 % of both springs, hits at A, B,
//! C, recorded at 30 dB and at 20 dB, located against a baseline of the intact rotor at the
//! same noise level (seeds through `common::seed`).
//!
//! Rules.
//! - 30 dB, ten independent pairs (baseline seed 9000 + 10 n, later 9500 + 10 n): in every
//!   pair zone 1 is located, or the verdict says it cannot tell which zone changed or that
//!   the change is not explained (no zone called), never "no contact zone changed". Located
//!   in at least 7 of 10: with the moduli held where the nested tests do not need them
//!   (`diagnose/reduced.rs`) zone 1 reads 0.60 ± 0.04, some 13 standard errors from no
//!   change, so a miss is the χ² test's (at 1 %, on shape errors 0.7–1.0 of their scatter)
//!   or the offset grid's (a test at 5 %): at 10 % per pair, 4 or more misses in 10 come up
//!   with P ≈ 0.013 (measured: 8–9 of 10 at offsets 0, 7, 1000, 31 337). A located zone 1
//!   lies within 3 of its standard errors of 0.60 (P ≈ 0.003 per pair for an honest one).
//!   Another zone is called in at most 1 of 10 (Holm's at 5 % family-wise: 2 or more of 10
//!   with P ≤ 0.09).
//! - 20 dB, two repeats: the shapes' coherence (0.6–0.85 at their strongest FRFs) is below
//!   the gate's 0.9 in every repeat, so the verdict is "cannot tell" with the coherence named,
//!   and no zone is called changed.
mod common;
use common::campaign::{abc as campaign, exciter_variant, locate};
use std::path::{Path, PathBuf};

const PAIRS: u64 = 10;

/// The later campaigns' localisations against one baseline at `noise_db`.
fn localisations(noise_db: f64, repeats: u64) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let loose = exciter_variant(dir.path(), 1, 0.6, 0.6, 1.0);
    let base = campaign(&dir.path().join("base"), &intact, noise_db, 9000);
    let later: Vec<PathBuf> = (0..repeats)
        .map(|n| {
            campaign(
                &dir.path().join(format!("r{n}")),
                &loose,
                noise_db,
                9100 + 10 * n,
            )
        })
        .collect();
    let refs: Vec<&Path> = later.iter().map(PathBuf::as_path).collect();
    locate(&base, &refs, 5, &[])
}

/// Pair `n`: a baseline of the intact rotor (seed 9000 + 10 n) and a later test of the
/// loosened one (9500 + 10 n), each drawn afresh, the later one's localisation and verdict.
fn pair(dir: &Path, noise_db: f64, n: u64) -> (serde_json::Value, Vec<String>) {
    let intact = common::repo("models/exciter.toml");
    let loose = exciter_variant(dir, 1, 0.6, 0.6, 1.0);
    let base = campaign(&dir.join(format!("b{n}")), &intact, noise_db, 9000 + 10 * n);
    let later = campaign(&dir.join(format!("r{n}")), &loose, noise_db, 9500 + 10 * n);
    let v = locate(&base, &[&later], 5, &[]);
    let verdict = v["verdict"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| s.as_str().map(String::from))
        .collect();
    (v["campaigns"][0]["localisation"].clone(), verdict)
}

fn changed(l: &serde_json::Value) -> Vec<usize> {
    let zones = l["zones"].as_array().unwrap();
    (0..zones.len())
        .filter(|&i| zones[i]["changed"] == true)
        .collect()
}

#[test]
fn zone_1_at_60_percent_at_30_db_is_located_or_said_not_placeable_and_no_other_zone_is_called() {
    let dir = tempfile::tempdir().unwrap();
    let (mut found, mut wrong, mut far, mut unexplained) = (0, 0, 0, 0);
    for n in 0..PAIRS {
        let (l, verdict) = pair(dir.path(), 30.0, n);
        let z = changed(&l);
        found += usize::from(z.contains(&1));
        wrong += usize::from(z.iter().any(|&i| i != 1));
        let cannot_tell = verdict.iter().any(|s| {
            s.contains("cannot tell which contact zone changed")
                || s.contains("the change is not explained")
        });
        unexplained += usize::from(l["adequacy"]["explained"] == false);
        if !z.contains(&1) {
            println!("pair {n}: {verdict:?}");
        }
        assert!(
            z.contains(&1) || cannot_tell,
            "pair {n}: zone 1 neither located nor said not to be placeable\n{verdict:?}"
        );
        assert!(
            !verdict
                .iter()
                .any(|s| s.contains("no contact zone changed")),
            "{verdict:?}"
        );
        let one = &l["zones"][1];
        let (r, se) = (
            one["k_w_ratio"].as_f64().unwrap(),
            one["k_w_ratio_se"].as_f64().unwrap(),
        );
        if z.contains(&1) && (r - 0.6).abs() > 3.0 * se {
            far += 1;
        }
        println!(
            "pair {n}: zones changed {z:?}; zone 1 ratio {r:.3} ± {se:.3}; χ² {:.1} for {:.1} dof; moduli held {}; other minima {}",
            l["adequacy"]["chi2"].as_f64().unwrap(),
            l["adequacy"]["dof"].as_f64().unwrap(),
            l["moduli_held"],
            l["other_minima"].as_array().map_or(0, Vec::len)
        );
    }
    println!(
        "30 dB: zone 1 located in {found} of {PAIRS} (else \"cannot tell\"), {unexplained} not explained, another zone called in {wrong}, a located zone 1 beyond 3 se of 0.60 in {far}"
    );
    assert!(wrong <= 1, "a wrong zone in {wrong} of {PAIRS}");
    assert!(found >= 7, "zone 1 located in {found} of {PAIRS}");
    assert_eq!(far, 0, "zone 1 located beyond 3 se of the truth");
}

#[test]
fn at_20_db_the_shapes_coherence_downgrades_the_verdict_to_cannot_tell() {
    let v = localisations(20.0, 2);
    for c in v["campaigns"].as_array().unwrap() {
        let l = &c["localisation"];
        let doubts = l["quality_doubts"].to_string();
        println!("{doubts}");
        assert!(doubts.contains("coherence"), "{doubts}");
        assert!(changed(l).is_empty(), "{}", v["verdict"]);
    }
    let verdict = v["verdict"].to_string();
    assert!(
        verdict.contains("cannot tell which contact zone changed") && verdict.contains("coherence"),
        "{verdict}"
    );
}
