//! Identification with the measured shapes in the objective (`Objective::FrequencyShape`):
//! the frequencies carry a model misfit of a few per cent (the paper's situation: 5 % on
//! Table 6), the shapes at the points are the rotor's. The truth is the exciter with all four
//! unknowns moved off the file's values; every fit starts from the file.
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
/// A misfit of the model's frequencies, ±3 % at most, in a pattern no parameter produces.
const MISFIT: [f64; 5] = [0.03, -0.018, -0.036, 0.012, 0.024];
const ABC: [f64; 3] = [0.02, 1.57, 3.12];
/// A, B, C and the four points `rotormodal points --count 4 --modes 5` proposes.
const SEVEN: [f64; 7] = [0.02, 1.57, 3.12, 0.366, 0.785, 2.198, 2.878];

/// The truth's five frequencies with the misfit, and its shapes at `at` with Gaussian noise
/// `noise` of each shape's largest component and an arbitrary complex scale.
fn measured(at: &[f64], noise: f64, seed: u64) -> (Vec<f64>, PointShapes) {
    let pairs: Vec<(&str, f64)> = FREE.iter().copied().zip(TRUTH).collect();
    let rotor = common::load("models/exciter.toml", &pairs);
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 5);
    let mut g = common::gaussian(seed);
    let shapes = f
        .iter()
        .map(|fk| {
            let w = solver.mode_shape_at(*fk, 2, at).unwrap().1;
            let big = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            w.iter()
                .map(|v| Complex64::from_polar(0.4, -1.1) * (v + noise * big * g()))
                .collect()
        })
        .collect();
    (
        f.iter().zip(MISFIT).map(|(f, e)| f * (1.0 + e)).collect(),
        PointShapes {
            points: at.iter().map(|x| RotorPoint::shaft(*x)).collect(),
            shapes,
        },
    )
}

fn fit(objective: Objective, at: &[f64], noise: f64, shape_weight: f64) -> Identification {
    fit_seeded(objective, at, noise, shape_weight, common::seed(2027))
}

fn fit_seeded(
    objective: Objective,
    at: &[f64],
    noise: f64,
    shape_weight: f64,
    seed: u64,
) -> Identification {
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let params: Vec<Parameter> = FREE
        .iter()
        .map(|p| Parameter::new(&mut spec, p, None).unwrap())
        .collect();
    let (f, shapes) = measured(at, noise, seed);
    let o = IdentifyOptions {
        objective,
        pairing: Pairing::Order,
        shapes: Some(shapes),
        shape_weight,
        starts: 1,
        ..IdentifyOptions::default()
    };
    identify(&spec, &params, &f, &o, &mut |_, _| {}).unwrap()
}

/// (value/truth − 1) of each parameter.
fn errors(id: &Identification) -> Vec<f64> {
    id.values()
        .iter()
        .zip(TRUTH)
        .map(|(v, t)| v / t - 1.0)
        .collect()
}

#[test]
fn shapes_at_seven_points_recover_all_four_parameters_where_the_frequencies_leave_e_a_undetermined()
{
    let by_f = fit(Objective::Frequency, &SEVEN, 0.0, 1.0);
    let e = errors(&by_f);
    // The misfit moves every parameter, E_a by tens of per cent, and it is poorly determined.
    assert!(e[0].abs() > 0.2, "E_a off by {:.3} by frequencies", e[0]);
    assert!(by_f.parameters[0].relative_se_pct() > 30.0);
    // Shapes weighted as 0.3 % noise against the 3 % misfit (weight 10) pin all four.
    let by_fs = fit(Objective::FrequencyShape, &SEVEN, 0.0, 10.0);
    for (p, e) in FREE.iter().zip(errors(&by_fs)) {
        assert!(e.abs() < 0.01, "{p}: off by {:.4} with shapes", e);
    }
    // Through a JSON round trip the frequencies' own standard errors are reported too, and
    // are larger for E_a than with the shapes.
    let fo = by_fs
        .frequencies_only
        .as_ref()
        .expect("shapes in the objective");
    assert!(fo.standard_errors[0] > 3.0 * by_fs.parameters[0].standard_error);
    let v = serde_json::to_value(&by_fs).unwrap();
    assert!(v["frequencies_only"]["standard_errors"][FREE[0]].is_number());
}

/// Over ten noise draws (seeds through `common::seed`): the shapes at A, B, C fix ρ_a, k_w
/// and k_θ within their standard errors, E_a is less well determined there than at seven
/// points, and its standard error covers its error.
///
/// Rules: each of ρ_a, k_w, k_θ has a median relative se below 10 %; an error within 3 standard errors has probability 0.997 for a correct se, so in
/// 30 (3 parameters × 10 seeds) at most one may fall outside (P(≥ 2 of 30) ≈ 0.004); E_a's
/// error within 2 se in at least 8 of 10 draws at each point set (P ≈ 0.99 for a correct se);
/// the median E_a se at seven points below the median at A, B, C. The spreads are printed
/// (one draw's figure is not the method's: single seeds gave 12–44 % at A, B, C).
#[test]
fn with_a_b_c_alone_e_a_stays_undetermined_and_its_standard_error_says_so() {
    let mut outside_3se = 0;
    let (mut covered_abc, mut covered_seven) = (0, 0);
    let (mut se_abc, mut se_seven) = (Vec::new(), Vec::new());
    let mut se_fixed: [Vec<f64>; 3] = Default::default();
    for n in 0..10 {
        let seed = common::seed(2027 + n);
        // Shapes with 1 % noise, weighted as 1 % against the 3 % misfit (weight 3).
        let id = fit_seeded(Objective::FrequencyShape, &ABC, 0.01, 3.0, seed);
        let e = errors(&id);
        for k in 1..4 {
            let se = id.parameters[k].standard_error / id.parameters[k].value;
            outside_3se += usize::from(e[k].abs() >= 3.0 * se);
            se_fixed[k - 1].push(se);
        }
        let a = id.parameters[0].relative_se_pct();
        se_abc.push(a);
        covered_abc += usize::from(100.0 * e[0].abs() < 2.0 * a);
        let seven = fit_seeded(Objective::FrequencyShape, &SEVEN, 0.01, 3.0, seed);
        let b = seven.parameters[0].relative_se_pct();
        se_seven.push(b);
        covered_seven += usize::from(100.0 * errors(&seven)[0].abs() < 2.0 * b);
    }
    se_abc.sort_by(f64::total_cmp);
    se_seven.sort_by(f64::total_cmp);
    println!(
        "E_a se over 10 seeds: A, B, C median {:.1} % (range {:.1}–{:.1}), covered by 2 se in {covered_abc} of 10; seven points median {:.1} % (range {:.1}–{:.1}), covered in {covered_seven} of 10; ρ_a, k_w, k_θ outside 3 se at A, B, C: {outside_3se} of 30",
        se_abc[5], se_abc[0], se_abc[9], se_seven[5], se_seven[0], se_seven[9]
    );
    assert!(outside_3se <= 1, "{outside_3se} of 30 outside 3 se");
    // ρ_a, k_w, k_θ determined: each one's median relative se below 10 % (single draws reach
    // 16 % for k_θ).
    for (k, v) in se_fixed.iter_mut().enumerate() {
        v.sort_by(f64::total_cmp);
        assert!(v[5] < 0.1, "{}: median se {:.3}", FREE[k + 1], v[5]);
    }
    assert!(
        covered_abc >= 8 && covered_seven >= 8,
        "{covered_abc}, {covered_seven}"
    );
    assert!(se_seven[5] < se_abc[5], "{se_seven:?} vs {se_abc:?}");
}

#[test]
fn the_shape_objective_refuses_to_run_without_shapes_naming_the_objective() {
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let params = vec![Parameter::new(&mut spec, FREE[1], None).unwrap()];
    let o = IdentifyOptions {
        objective: Objective::FrequencyShape,
        ..IdentifyOptions::default()
    };
    let e = identify(&spec, &params, &[100.0, 170.0], &o, &mut |_, _| {})
        .unwrap_err()
        .to_string();
    assert!(e.contains("objective") && e.contains("0 shapes"), "{e}");
}

#[test]
fn identify_reads_the_measured_shapes_of_a_campaign_report_and_reports_what_they_add() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let (code, _, err) = common::cli(&[
        "run",
        common::repo("recordings/exciter/test.toml")
            .to_str()
            .unwrap(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let report = out.join("report.json");
    let rotor = common::repo("models/exciter.toml").display().to_string();
    let v = common::cli_json(&[
        "identify",
        &rotor,
        "--measured",
        report.to_str().unwrap(),
        "--free",
        "materials.armature.density,sleeves.armature.contact.k_w",
        "--objective",
        "frequency+shape",
        "--pairing",
        "mac",
        "--starts",
        "1",
        "--format",
        "json",
    ]);
    assert_eq!(v["pairs"].as_array().unwrap().len(), 5);
    assert!(v["frequencies_only"]["singular_values"].is_array());
    // A list of frequencies has no shapes: exit 2, naming the file and what is missing.
    let list = dir.path().join("f.txt");
    std::fs::write(&list, "103.1\n173.4\n").unwrap();
    let (code, _, err) = common::cli(&[
        "identify",
        &rotor,
        "--measured",
        list.to_str().unwrap(),
        "--free",
        "materials.armature.density",
        "--objective",
        "frequency+shape",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("f.txt") && err.contains("shapes"), "{err}");
}
