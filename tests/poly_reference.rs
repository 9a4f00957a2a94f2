//! The poly-reference LSCF (PolyMAX's denominator): a roving hammer over four points read by
//! two accelerometers is an FRF matrix of four outputs by two references (by reciprocity), and
//! its poles are the roots of a 2 × 2 matrix polynomial. Two modes at nearly one frequency
//! with different participation at the two accelerometers (the split x/y bending pair of a
//! slightly asymmetric rotor) are two poles of it.
mod common;
use num_complex::Complex64;
use rotormodal::modal::{
    analyze_inputs, mac, stabilization, Lscf, Stability, StabilityOptions, TestFrfs,
};
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{recording_from_arrays, Input, ReadOptions};
use rotormodal::synth::{simulate, ModalTerm};
use std::path::PathBuf;

/// Frequency Hz, damping ratio, shape at points 0 to 3; the accelerometers are at 0 and 3.
type Mode = (f64, f64, [f64; 4]);

const ACCELEROMETERS: [usize; 2] = [0, 3];

fn recordings(modes: &[Mode], noise_db: f64, seed: u64) -> Vec<(PathBuf, Input)> {
    let fs = 2048.0;
    let t = common::hammer_test(fs, 5, 4.0, 0.001, seed);
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let mut noisy = |mut x: Vec<f64>| {
        common::add_noise(&mut x, Some(noise_db), &mut gauss);
        x
    };
    (0..4)
        .map(|hit| {
            let mut channels = Vec::new();
            for &acc in &ACCELEROMETERS {
                let terms: Vec<ModalTerm> = modes
                    .iter()
                    .map(|(f, z, s)| ModalTerm {
                        frequency_hz: *f,
                        damping_ratio: *z,
                        residue_per_kg: 1e-3 * s[hit] * s[acc],
                    })
                    .collect();
                let s = simulate(&terms, &t);
                if channels.is_empty() {
                    channels.push(("force".to_string(), "N".to_string(), noisy(s.force_n)));
                }
                channels.push((
                    format!("acc_p{acc}"),
                    "m/s^2".to_string(),
                    noisy(s.acceleration_m_s2),
                ));
            }
            let name = format!("hit_p{hit}.csv");
            let rec = recording_from_arrays(&name, fs, channels, &ReadOptions::default()).unwrap();
            (PathBuf::from(name), Input::Time(rec))
        })
        .collect()
}

fn test_frfs(modes: &[Mode], noise_db: f64, seed: u64) -> TestFrfs {
    let files =
        analyze_inputs(recordings(modes, noise_db, seed), &ChainOptions::default()).unwrap();
    TestFrfs::gather(&files).unwrap()
}

/// A pair 0.15 % apart (a tenth of their half-power bandwidth), each seen mostly by one
/// accelerometer, and a mode of its own.
const PAIR: &[Mode] = &[
    (200.0, 0.005, [1.0, 0.5, -0.3, 0.25]),
    (200.3, 0.005, [0.3, -0.6, 0.8, 1.0]),
    (320.0, 0.008, [0.7, -1.0, 0.4, 0.9]),
];

#[test]
fn a_roving_hammer_read_by_two_accelerometers_is_an_frf_matrix_of_two_references() {
    let t = test_frfs(PAIR, 40.0, 1);
    assert_eq!(t.rows.len(), 4, "four hit points are the outputs");
    assert!(t.rows.iter().all(|r| r.len() == 2), "{:?}", t.rows);
    for (o, row) in t.rows.iter().enumerate() {
        for (p, &k) in row.iter().enumerate() {
            assert_eq!(t.labels[k].0, format!("hit_p{o}.csv"));
            assert_eq!(t.labels[k].1, format!("acc_p{}", ACCELEROMETERS[p]));
        }
    }
}

/// The poles of one LSCF order over [150, 370] Hz, with the FRF matrix's rows or one FRF per row.
fn poles_near_the_pair(t: &TestFrfs, poly: bool, order: usize) -> Vec<f64> {
    let refs: Vec<&[Complex64]> = t.frfs.iter().map(|h| h.as_slice()).collect();
    let rows: Vec<Vec<&[Complex64]>> = if poly {
        t.rows
            .iter()
            .map(|r| r.iter().map(|&k| refs[k]).collect())
            .collect()
    } else {
        refs.iter().map(|h| vec![*h]).collect()
    };
    let lscf = Lscf::poly_reference(&t.frequencies_hz, &rows, 150.0, 370.0, order).unwrap();
    lscf.poles(order)
        .unwrap()
        .iter()
        .map(|p| p.frequency_hz)
        .filter(|f| (199.0..=201.5).contains(f))
        .collect()
}

#[test]
fn two_modes_a_tenth_of_their_bandwidth_apart_are_two_poles_of_the_two_reference_fit() {
    for seed in 1..=3 {
        let t = test_frfs(PAIR, 40.0, seed);
        for order in [8, 12, 16, 20, 24] {
            let poly = poles_near_the_pair(&t, true, order);
            assert_eq!(poly.len(), 2, "seed {seed} order {order}: {poly:?}");
            // Measured: within 0.019 Hz (a sixteenth of the spacing) at every order.
            assert!(
                (poly[0] - 200.0).abs() < 0.025 && (poly[1] - 200.3).abs() < 0.025,
                "seed {seed} order {order}: {poly:?}"
            );
            // One common scalar denominator sees one pole between them: the case needs the
            // participation that only the matrix denominator carries.
            let single = poles_near_the_pair(&t, false, order);
            assert_eq!(single.len(), 1, "seed {seed} order {order}: {single:?}");
        }
    }
}

#[test]
fn the_estimator_resolves_the_pair_on_the_frf_matrix() {
    // Measured over seeds 1 to 3: within 0.021 Hz (1.1e-4) and 1.8 % in damping; fitted one
    // FRF per row, the estimator gives 199.97 Hz at twice the damping, or one mode only.
    for seed in 1..=3 {
        let t = test_frfs(PAIR, 40.0, seed);
        let e = t
            .estimate(
                None,
                Some(400.0),
                &rotormodal::modal::StabilityOptions::default(),
            )
            .unwrap();
        let f: Vec<f64> = e.modes.iter().map(|m| m.frequency_hz).collect();
        assert_eq!(f.len(), 3, "seed {seed}: {f:?}");
        for (got, (want, z, _)) in e.modes.iter().zip(PAIR) {
            assert!((got.frequency_hz - want).abs() < 0.03, "seed {seed}: {f:?}");
            assert!(
                (got.damping_ratio - z).abs() / z < 0.05,
                "seed {seed}: ζ {} vs {z}",
                got.damping_ratio
            );
        }
    }
}

#[test]
fn each_pole_of_the_pair_participates_as_its_mode_does_at_the_two_accelerometers() {
    // The residue of mode r at hit h and accelerometer a is φ_r(h) φ_r(a): its participation
    // over the references is φ_r at the accelerometers, [1, 0.25] and [0.3, 1].
    let truth = [[1.0, 0.25], [0.3, 1.0]];
    let t = test_frfs(PAIR, 40.0, 1);
    let refs: Vec<&[Complex64]> = t.frfs.iter().map(|h| h.as_slice()).collect();
    let rows: Vec<Vec<&[Complex64]>> = t
        .rows
        .iter()
        .map(|r| r.iter().map(|&k| refs[k]).collect())
        .collect();
    let lscf = Lscf::poly_reference(&t.frequencies_hz, &rows, 150.0, 370.0, 24).unwrap();
    for order in [8, 16, 24] {
        let pair: Vec<_> = lscf
            .poles_with_participation(order)
            .unwrap()
            .into_iter()
            .filter(|(p, _)| (199.0..=201.5).contains(&p.frequency_hz))
            .collect();
        assert_eq!(pair.len(), 2, "order {order}");
        for ((p, w), want) in pair.iter().zip(truth) {
            let want: Vec<Complex64> = want.iter().map(|v| Complex64::new(*v, 0.0)).collect();
            let m = mac(w, &want);
            assert!(
                m > 0.99,
                "order {order}, {:.3} Hz: participation MAC {m:.4}",
                p.frequency_hz
            );
        }
    }
    // In the diagram the pair's poles are labelled stable in participation too.
    let o = StabilityOptions {
        orders: (4..=24).step_by(2).collect(),
        ..StabilityOptions::default()
    };
    let d = stabilization(&lscf, &o).unwrap();
    let labelled = d
        .iter()
        .filter(|p| (199.9..=200.4).contains(&p.pole.frequency_hz))
        .filter(|p| p.stability == Stability::Participation)
        .count();
    assert!(
        labelled >= 12,
        "{labelled} participation-stable poles of the pair in 11 orders"
    );
}
