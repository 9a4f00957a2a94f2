//! `rotormodal points`: the exchange search with restarts finds a set at least as good as the
//! best of 10 000 random sets of the same candidates (same grid, same minimum spacing), and
//! never places two points closer than the stated minimum.
mod common;
use num_complex::Complex64;
use rotormodal::correlate::{auto_mac, model_shapes_at, place_points, MIN_SPACING_FRACTION};

/// Largest off-diagonal AutoMAC of the grid columns `pick` of the shapes `w`.
fn worst(w: &[Vec<f64>], pick: &[usize]) -> f64 {
    let c: Vec<Vec<Complex64>> = w
        .iter()
        .map(|r| pick.iter().map(|&k| Complex64::new(r[k], 0.0)).collect())
        .collect();
    let a = auto_mac(&c);
    let mut m: f64 = 0.0;
    for (i, r) in a.iter().enumerate() {
        for (j, v) in r.iter().enumerate() {
            if i != j {
                m = m.max(*v);
            }
        }
    }
    m
}

#[test]
fn the_proposed_points_are_no_worse_than_the_best_of_ten_thousand_random_sets() {
    let rotor = common::load("models/exciter.toml", &[]);
    let l = rotor.length_m();
    let grid: Vec<f64> = (0..61).map(|k| l * k as f64 / 60.0).collect();
    let gap = (MIN_SPACING_FRACTION * 60.0).round() as usize;
    let mut g = common::gaussian(common::seed(77));
    for (count, modes) in [(5, 6), (4, 5)] {
        let p = place_points(&rotor, modes, count).unwrap();
        assert_eq!(p.positions_m.len(), count);
        for w in p.positions_m.windows(2) {
            assert!(
                w[1] - w[0] >= MIN_SPACING_FRACTION * l - 1e-9,
                "{:?}",
                p.positions_m
            );
        }
        let (_, w) = model_shapes_at(&rotor, modes, &grid).unwrap();
        let mut best = f64::INFINITY;
        let mut sets = 0;
        while sets < 10_000 {
            let mut pick: Vec<usize> = Vec::new();
            while pick.len() < count {
                // A uniform candidate from a Gaussian draw's fractional part (the test's one
                // generator).
                let k = ((g().abs() * 1e4).fract() * 61.0) as usize % 61;
                if pick.iter().all(|&q| q.abs_diff(k) >= gap) {
                    pick.push(k);
                }
            }
            best = best.min(worst(&w, &pick));
            sets += 1;
        }
        println!(
            "count {count}, modes {modes}: exchange {:.3}, best random {best:.3}",
            p.worst
        );
        assert!(
            p.worst <= best + 1e-9,
            "exchange {} vs random {best}",
            p.worst
        );
    }
}
