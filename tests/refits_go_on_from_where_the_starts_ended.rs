//! The refits at the shape weight estimated from the residuals go on from where each start of
//! the previous fit ended (`identify/starts.rs`) instead of rerunning the seeded starting
//! points: the optimum they report must be the one a fresh multi-start fit at the same final
//! weight finds (what the refits computed before). The data: the exciter with its four
//! unknowns moved, frequencies with a model misfit of a few per cent, shapes at seven points
//! with noise, so the residuals' scatter moves the weight far from its start.
mod common;
use num_complex::Complex64;
use rotormodal::identify::{
    identify, Identification, IdentifyOptions, Objective, Pairing, Parameter, PointShapes,
};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec};

const FREE: [&str; 4] = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
];
const TRUTH: [f64; 4] = [6.5e10, 6600.0, 5e8, 2.8e8];
const MISFIT: [f64; 5] = [0.03, -0.018, -0.036, 0.012, 0.024];
const SEVEN: [f64; 7] = [0.02, 1.57, 3.12, 0.366, 0.785, 2.198, 2.878];
/// The weight the fit starts from: far from what the residuals give (the frequencies' 3 %
/// misfit against shapes with 1 % noise: about 3), so that every refit runs.
const FIRST_WEIGHT: f64 = 0.01;

fn measured(noise: f64, seed: u64) -> (Vec<f64>, PointShapes) {
    let pairs: Vec<(&str, f64)> = FREE.iter().copied().zip(TRUTH).collect();
    let rotor = common::load("models/exciter.toml", &pairs);
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 5);
    let mut g = common::gaussian(seed);
    let shapes = f
        .iter()
        .map(|fk| {
            let w = solver.mode_shape_at(*fk, 2, &SEVEN).unwrap().1;
            let big = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            w.iter()
                .map(|v| Complex64::from_polar(0.7, 0.4) * (v + noise * big * g()))
                .collect()
        })
        .collect();
    (
        f.iter().zip(MISFIT).map(|(f, e)| f * (1.0 + e)).collect(),
        PointShapes {
            points: SEVEN.iter().map(|x| RotorPoint::shaft(*x)).collect(),
            shapes,
        },
    )
}

fn fit(seed: u64, shape_weight: f64, estimate: bool) -> Identification {
    fit_with(seed, shape_weight, estimate, 4, false)
}

/// `from_truth`: the file's values (the first start) set to the truth first.
fn fit_with(
    seed: u64,
    shape_weight: f64,
    estimate: bool,
    starts: usize,
    from_truth: bool,
) -> Identification {
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    if from_truth {
        for (p, v) in FREE.iter().zip(TRUTH) {
            spec.set_number(p, v).unwrap();
        }
    }
    let params: Vec<Parameter> = FREE
        .iter()
        .map(|p| Parameter::new(&mut spec, p, None).unwrap())
        .collect();
    let (f, shapes) = measured(0.01, seed);
    let o = IdentifyOptions {
        objective: Objective::FrequencyShape,
        pairing: Pairing::Order,
        shapes: Some(shapes),
        shape_weight,
        estimate_shape_weight: estimate,
        starts,
        ..IdentifyOptions::default()
    };
    identify(&spec, &params, &f, &o, &mut |_, _| {}).unwrap()
}

/// Rule: on every one of three noise draws, the refitted optimum and a fresh 4-start fit at
/// the refits' final weight agree to 1e-5 relative in every parameter and in its standard
/// error (both stop on the same Levenberg–Marquardt tests, which leave the last digits of a
/// poorly determined direction free: 2.5e-7 on the shipped campaign), and the weight moved
/// (the refits ran).
#[test]
fn refits_from_where_the_starts_ended_reach_the_optimum_a_fresh_fit_at_the_final_weight_finds() {
    for n in 0..3 {
        let seed = common::seed(2900 + n);
        let refitted = fit(seed, FIRST_WEIGHT, true);
        let w = refitted.shape_weight;
        assert!(
            (w / FIRST_WEIGHT).ln().abs() > 1.0,
            "seed {seed}: the weight stayed at {w} (no refit ran)"
        );
        let fresh = fit(seed, w, false);
        for (a, b) in refitted.parameters.iter().zip(&fresh.parameters) {
            let dv = (a.value / b.value - 1.0).abs();
            let ds = (a.standard_error / b.standard_error - 1.0).abs();
            assert!(
                dv < 1e-5 && ds < 1e-5,
                "seed {seed}, {}: refitted {:e} ± {:e}, fresh {:e} ± {:e}",
                a.path,
                a.value,
                a.standard_error,
                b.value,
                b.standard_error
            );
        }
    }
}

/// Rule: while the weight moves only the best start is refitted (the others once it has
/// settled), which must leave the reported optimum where refitting every start puts it. A
/// one-start fit has no other start, so its refits are the best start's alone; where the
/// 4-start fit reports its first start (the same point: the file's values, set to the truth so
/// that this start finds the best optimum) as the optimum, the two must agree to 1e-6 relative
/// (the "identical") in every value and the weight, on each of three noise draws; bit
/// for bit where the first start led the weight all along, to the stopping test's reach where
/// another start led it until the others caught up. Standard errors to 1e-5: they come from
/// the Jacobian at the optimum, and two optima within the stopping test's reach differ in it
/// (seed offset 2718: E_a 3.3e-8 apart, its standard error, 8.5 % of E_a, 2.2e-6 apart); they
/// print to three figures. The first start must be at the reported optimum (to 1e-6) on at
/// least two draws, or the test checks little.
#[test]
fn refitting_only_the_best_start_while_the_weight_moves_leaves_its_optimum() {
    let close = |a: f64, b: f64| (a / b - 1.0).abs() <= 1e-6;
    let close_se = |a: f64, b: f64| (a / b - 1.0).abs() <= 1e-5;
    let mut compared = 0;
    for n in 0..3 {
        let seed = common::seed(2910 + n);
        let many = fit_with(seed, FIRST_WEIGHT, true, 4, true);
        let reported: Vec<f64> = many.parameters.iter().map(|p| p.value).collect();
        // The first start reached the reported optimum (the same point to 1e-6: another start
        // that also reached it may be the one reported, its values differing in the last
        // digits the stopping test leaves).
        let same = many.starts[0].values.len() == reported.len()
            && many.starts[0]
                .values
                .iter()
                .zip(&reported)
                .all(|(a, b)| close(*a, *b));
        if !same {
            println!("seed {seed}: another optimum than the first start's was reported");
            continue;
        }
        compared += 1;
        let one = fit_with(seed, FIRST_WEIGHT, true, 1, true);
        let (w1, w4) = (one.shape_weight, many.shape_weight);
        assert!(close(w1, w4), "seed {seed}: weight {w1:e} against {w4:e}");
        for (a, b) in one.parameters.iter().zip(&many.parameters) {
            assert!(
                close(a.value, b.value) && close_se(a.standard_error, b.standard_error),
                "seed {seed}, {}: one start {:e} ± {:e}, four {:e} ± {:e}",
                a.path,
                a.value,
                a.standard_error,
                b.value,
                b.standard_error
            );
        }
    }
    assert!(
        compared >= 2,
        "the first start was the reported optimum on {compared} of 3 draws"
    );
}
