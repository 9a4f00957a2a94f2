//! Issue 28's rows where the localisation's zone grid does not match the truth: a 0.35 m
//! patch at half its springs straddling the boundary of zones 2 and 3 of five, and a truth
//! in five zones (zone 2 of 5 at half) located with `--zones 3`, whose boundary at 0.454 m
//! of the sleeve cuts the loose zone two to one. The exciter, hits at A, B, C, response at
//! C, 40 dB, three noise draws each (seeds through `common::seed`), against a baseline of the
//! intact rotor.
//!
//! Rule: a zone that holds none of the loose length is never called changed, nor the
//! uniform factor on the moduli, and no zone is called to have gained (every truth here only loses); the zones that hold it may be
//! called or not ("cannot tell" is a right answer). Zones are called by Holm's rule at 5 %
//! family-wise, so an honest fit calls a wrong zone with P ≤ 0.05 per draw; 0 of 3 per case
//! is asserted (P ≥ 0.86 for an honest one), the zones' ratios are printed.
mod common;
use common::campaign::{abc, exciter_zones, locate, KT, KW};
use std::path::{Path, PathBuf};

/// The exciter with its 1361 mm contact in pieces (length mm, factor on both springs).
fn exciter_pieces(dir: &Path, pieces: &[(f64, f64)]) -> PathBuf {
    let uniform = exciter_zones(dir, &[(1.0, 1.0)], 1.0);
    let text = std::fs::read_to_string(&uniform).unwrap();
    let zones: Vec<String> = pieces
        .iter()
        .map(|(l, f)| format!("{{ length = {l}, k_w = {}, k_theta = {} }}", KW * f, KT * f))
        .collect();
    let one = format!("{{ length = 1361, k_w = {KW}, k_theta = {KT} }}");
    assert!(text.contains(&one), "the uniform variant's contact line");
    let p = dir.join("pieces.toml");
    std::fs::write(&p, text.replace(&one, &zones.join(", "))).unwrap();
    p
}

/// Zones called changed (index, k_w ratio) in each of three draws of `truth`; with the
/// uniform factor called changed, a zone `usize::MAX` at its ratio (no truth here has one).
fn calls(truth_pieces: &[(f64, f64)], zones: usize) -> Vec<Vec<(usize, f64)>> {
    let dir = tempfile::tempdir().unwrap();
    let intact = common::repo("models/exciter.toml");
    let truth = exciter_pieces(dir.path(), truth_pieces);
    let base = abc(&dir.path().join("base"), &intact, 40.0, 9500);
    let later: Vec<PathBuf> = (0..3)
        .map(|n| {
            abc(
                &dir.path().join(format!("r{n}")),
                &truth,
                40.0,
                9600 + 10 * n,
            )
        })
        .collect();
    let refs: Vec<&Path> = later.iter().map(PathBuf::as_path).collect();
    let v = locate(&base, &refs, zones, &[]);
    v["campaigns"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .map(|(n, c)| {
            let z = c["localisation"]["zones"].as_array().unwrap();
            let ratios: Vec<String> = z
                .iter()
                .map(|z| {
                    format!(
                        "{:.3} ± {:.3}",
                        z["k_w_ratio"].as_f64().unwrap(),
                        z["k_w_ratio_se"].as_f64().unwrap()
                    )
                })
                .collect();
            let l = &c["localisation"];
            println!(
                "draw {n}, --zones {zones}: {ratios:?}; offset grid disagrees at {}",
                l["grid_disagreements"]
            );
            let g = &l["global"];
            (0..z.len())
                .filter(|&i| z[i]["changed"] == true)
                .map(|i| (i, z[i]["k_w_ratio"].as_f64().unwrap()))
                .chain(
                    (g["changed"] == true)
                        .then(|| (usize::MAX, g["modulus_ratio"].as_f64().unwrap())),
                )
                .collect()
        })
        .collect()
}

#[test]
#[ignore = "fails (issue 28): zone 3 of 5 'gained 13 ± 3 %' in 1 of 3 draws; the grid offset by half a zone reads that stretch 0.99 ± 0.19 at A, B, C, too loose to contradict 1.13 ± 0.03 (grid_shift.rs); run with --ignored"]
fn a_patch_straddling_two_zones_makes_no_neighbour_gain() {
    // Zones of 272.2 mm: the patch from 369.4 to 719.4 mm straddles the boundary of zones 1
    // and 2 (0-based) at 544.4 mm.
    let c = calls(&[(369.4, 1.0), (350.0, 0.5), (641.6, 1.0)], 5);
    for (n, z) in c.iter().enumerate() {
        assert!(
            z.iter().all(|&(i, r)| (i == 1 || i == 2) && r < 1.0),
            "draw {n}: zones called {z:?} (the patch is in zones 1 and 2 only, a loss)"
        );
    }
}

/// Session 12 put most of the loss in zone 1 of 3 (a third of the loose length, 0.798 ±
/// 0.004; zone 0, two thirds, 0.916 ± 0.009) and the moduli at 99.00 ± 0.08 %; the grid
/// offset by half a zone reads those stretches 0.85 and 0.86 ± 0.02 (z = +3.3, −3.0), so
/// no zone and no uniform change is called ("cannot tell", the 0.45 m zone length stated).
#[test]
fn a_truth_in_five_zones_located_in_three_puts_no_loss_where_there_was_none() {
    // Zone 1 of 5 (272.2 to 544.4 mm) at half: two thirds of it in zone 0 of 3 (to 453.7
    // mm), a third in zone 1; zone 2 of 3 holds none of it.
    let c = calls(
        &[
            (272.2, 1.0),
            (272.2, 0.5),
            (272.2, 1.0),
            (272.2, 1.0),
            (272.2, 1.0),
        ],
        3,
    );
    for (n, z) in c.iter().enumerate() {
        assert!(
            z.iter().all(|&(i, r)| i <= 1 && r < 1.0),
            "draw {n}: zones called {z:?} (the loss is in zones 0 and 1 of 3 only)"
        );
        // Zone 0 holds two thirds of the loose length: where both are called it must not be
        // the one said to have lost less.
        if let (Some(a), Some(b)) = (z.iter().find(|c| c.0 == 0), z.iter().find(|c| c.0 == 1)) {
            assert!(
                a.1 <= b.1,
                "draw {n}: zone 0 at {:.3}, zone 1 at {:.3}",
                a.1,
                b.1
            );
        }
    }
}
