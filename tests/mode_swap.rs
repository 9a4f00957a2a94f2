//! Two model modes that swap order as a parameter moves: lowering the armature's Young's
//! modulus from the file's 76.9 GPa to 12 GPa brings an armature bending mode down through the
//! shaft's fourth mode (model modes 4 and 5 exchange shapes). A test that measured the shaft's
//! modes but not the armature's (its modes 1, 2, 3 and 5 at the truth) is paired right only if
//! pairs are re-decided by shape as the fit moves: by order, its fourth mode is paired with
//! model mode 4, the shaft mode at the start and the armature mode at the truth.
mod common;
use num_complex::Complex64;
use rotormodal::correlate::mac_real;
use rotormodal::identify::{
    identify, Identification, IdentifyOptions, Objective, Pairing, Parameter, PointShapes,
};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec};

const E_A: &str = "materials.armature.youngs_modulus";
const TRUTH: f64 = 1.2e10;
/// A, B, C and a fourth point off the nodes that make modes 2 and 4 alike at A, B, C.
const AT: [f64; 4] = [0.02, 1.57, 3.12, 2.4];

/// The first five modes' frequencies and W at the points, of the exciter with `e_a`.
fn modes(e_a: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let rotor = common::load("models/exciter.toml", &[(E_A, e_a)]);
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 5);
    let w = f
        .iter()
        .map(|fk| solver.mode_shape_at(*fk, 2, &AT).unwrap().1)
        .collect();
    (f, w)
}

fn complex(w: &[f64]) -> Vec<Complex64> {
    w.iter()
        .map(|v| Complex64::from_polar(1.3, 0.4) * v)
        .collect()
}

fn fit(pairing: Pairing, objective: Objective, starts: usize) -> Identification {
    let (f, w) = modes(TRUTH);
    let keep = [0usize, 1, 2, 4];
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let params = vec![Parameter::new(&mut spec, E_A, Some((5e9, 3e11))).unwrap()];
    let o = IdentifyOptions {
        pairing,
        objective,
        starts,
        shapes: Some(PointShapes {
            points: AT.iter().map(|x| RotorPoint::shaft(*x)).collect(),
            shapes: keep.iter().map(|&k| complex(&w[k])).collect(),
        }),
        ..IdentifyOptions::default()
    };
    let measured: Vec<f64> = keep.iter().map(|&k| f[k]).collect();
    identify(&spec, &params, &measured, &o, &mut |_, _| {}).unwrap()
}

#[test]
fn the_two_modes_do_swap_between_the_file_and_the_truth() {
    let (_, start) = modes(7.6943391600e10);
    let (_, truth) = modes(TRUTH);
    // The truth's fifth mode is the file model's fourth, and the truth's fourth is new.
    assert!(mac_real(&complex(&truth[4]), &start[3]) > 0.95);
    assert!(mac_real(&complex(&truth[3]), &start[3]) < 0.6);
}

#[test]
fn pairing_by_mac_follows_the_swap_and_recovers_the_modulus() {
    let id = fit(Pairing::Mac, Objective::Frequency, 1);
    assert!(
        (id.values()[0] / TRUTH - 1.0).abs() < 1e-4,
        "{:e}",
        id.values()[0]
    );
    let modes: Vec<usize> = id.pairs.iter().map(|p| p.model_mode).collect();
    assert_eq!(modes, [1, 2, 3, 5]);
    // With the shapes in the objective too (their misfit holds the fit short of the crossing
    // from some starts: the multi-start finds the truth as the best optimum).
    let id = fit(Pairing::Mac, Objective::FrequencyShape, 8);
    assert!(
        (id.values()[0] / TRUTH - 1.0).abs() < 1e-4,
        "{:e}",
        id.values()[0]
    );
    assert_eq!(id.pairs[3].model_mode, 5);
}

#[test]
fn pairing_by_order_mispairs_the_swapped_mode_and_fits_a_wrong_modulus() {
    let id = fit(Pairing::Order, Objective::Frequency, 8);
    assert_eq!(id.pairs[3].model_mode, 4);
    assert!(
        (id.values()[0] / TRUTH - 1.0).abs() > 0.1,
        "by order the modulus came out {:e}",
        id.values()[0]
    );
}
