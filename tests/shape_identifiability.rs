//! What shapes at the measuring points add to the identification of the paper's four unknowns
//! (issue 17): the Fisher information of the first five frequencies with and without the
//! shapes at the points (unit-norm shapes, noise 1 % of the norm), from central differences
//! of the exact model at the Table 5 values. The frequencies' noise is the paper's misfit, 5 %
//! (the model cannot do better on Table 2: its Table 6 RMS is 5.1 %). The standard errors of
//! ln(parameter) are the relative standard errors a fit could reach at best. (Information only
//! adds: more rows can only lower them, which the test checks.)
mod common;
use nalgebra::DMatrix;
use rotormodal::model::{ExactSolver, RotorSpec};

const FREE: [&str; 4] = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
];
const MODES: usize = 5;
const SIGMA_F: f64 = 0.05;
const SIGMA_SHAPE: f64 = 0.01;
const STEP: f64 = 1e-4;

/// Frequencies and unit-norm shapes at `at` (sign: largest component positive) with each free
/// number scaled by exp(du).
fn response(du: &[f64], at: &[f64]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    for (p, d) in FREE.iter().zip(du) {
        let v = spec.get(p).unwrap().unwrap();
        spec.set_number(p, v * d.exp()).unwrap();
    }
    let rotor = spec.build().unwrap();
    let f = common::first_modes(&rotor, MODES);
    let solver = ExactSolver::new(&rotor);
    let shapes = f
        .iter()
        .map(|fr| {
            let w = solver.mode_shape_at(*fr, 2, at).unwrap().1;
            let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            let big = w
                .iter()
                .copied()
                .fold(0.0f64, |a, x| if x.abs() > a.abs() { x } else { a });
            w.iter().map(|x| x / n * big.signum()).collect()
        })
        .collect();
    (f, shapes)
}

/// Relative standard errors of the four parameters and the singular values of the weighted
/// Jacobian, from frequencies alone and with the shapes at `at`.
fn standard_errors(at: &[f64], with_shapes: bool) -> (Vec<f64>, Vec<f64>) {
    let rows = MODES + if with_shapes { MODES * at.len() } else { 0 };
    let mut j = DMatrix::<f64>::zeros(rows, FREE.len());
    let (f0, _) = response(&[0.0; 4], at);
    for k in 0..FREE.len() {
        let mut up = [0.0; 4];
        let mut dn = [0.0; 4];
        up[k] = STEP;
        dn[k] = -STEP;
        let (fu, su) = response(&up, at);
        let (fd, sd) = response(&dn, at);
        for i in 0..MODES {
            j[(i, k)] = (fu[i] - fd[i]) / (2.0 * STEP) / f0[i] / SIGMA_F;
            if with_shapes {
                for p in 0..at.len() {
                    j[(MODES + i * at.len() + p, k)] =
                        (su[i][p] - sd[i][p]) / (2.0 * STEP) / SIGMA_SHAPE;
                }
            }
        }
    }
    let svd = j.clone().svd(false, false);
    let fisher = j.transpose() * &j;
    let cov = fisher.try_inverse().unwrap();
    (
        (0..FREE.len()).map(|k| cov[(k, k)].sqrt()).collect(),
        svd.singular_values.iter().copied().collect(),
    )
}

#[test]
fn shapes_at_a_b_c_determine_the_density_and_the_contact_but_not_the_armatures_youngs_modulus() {
    let abc = [0.02, 1.57, 3.12];
    let six = [0.02, 0.8, 1.57, 2.0, 2.6, 3.12];
    let (f_only, sv_f) = standard_errors(&abc, false);
    let (with_abc, sv_abc) = standard_errors(&abc, true);
    let (with_six, sv_six) = standard_errors(&six, true);
    // For the record (`-- --nocapture`); the README quotes these.
    eprintln!("frequencies only: relative SE {f_only:.4?}, singular values {sv_f:.3?}");
    eprintln!("+ shapes at A, B, C: relative SE {with_abc:.4?}, singular values {sv_abc:.3?}");
    eprintln!("+ shapes at six points: relative SE {with_six:.4?}, singular values {sv_six:.3?}");
    for k in 0..FREE.len() {
        assert!(
            with_abc[k] <= f_only[k] && with_six[k] <= with_abc[k],
            "{}",
            FREE[k]
        );
    }
    // E_a: undetermined by frequencies (> 100 %), and still above 30 % with shapes at six
    // points; ρ_a, k_w and k_θ within 15 % with shapes at A, B, C.
    assert!(
        f_only[0] > 1.0 && with_six[0] > 0.3,
        "E_a {f_only:?} {with_six:?}"
    );
    assert!(with_abc[1..].iter().all(|s| *s < 0.15), "{with_abc:?}");
}

#[test]
fn the_library_gives_the_same_standard_errors_as_this_tests_own_differences() {
    let spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let free: Vec<String> = FREE.iter().map(|s| s.to_string()).collect();
    let abc = [0.02, 1.57, 3.12];
    let lib = rotormodal::correlate::standard_errors(
        &spec,
        &free,
        MODES,
        Some(&abc),
        (SIGMA_F, SIGMA_SHAPE),
    )
    .unwrap();
    let (own, _) = standard_errors(&abc, true);
    for (l, o) in lib.iter().zip(&own) {
        let l = l.expect("determined");
        assert!((l - o).abs() <= 1e-9 * o, "{l} vs {o}");
    }
}

#[test]
fn proposed_points_tell_the_first_five_modes_apart_better_than_a_b_c() {
    let rotor = common::load("models/exciter.toml", &[]);
    let abc = rotormodal::correlate::evaluate_points(&rotor, MODES, &[0.02, 1.57, 3.12]).unwrap();
    for count in [3, 4] {
        let p = rotormodal::correlate::place_points(&rotor, MODES, count).unwrap();
        assert_eq!(p.positions_m.len(), count);
        assert!(p.positions_m.windows(2).all(|w| w[0] < w[1]));
        // A, B, C: modes 2 and 4 are one shape there (0.995); the proposal separates all.
        assert!(abc.worst > 0.99, "{}", abc.worst);
        assert!(
            p.worst < 0.65,
            "{count} points: largest AutoMAC {}",
            p.worst
        );
    }
    let four = rotormodal::correlate::place_points(&rotor, MODES, 4).unwrap();
    let three = rotormodal::correlate::place_points(&rotor, MODES, 3).unwrap();
    assert!(
        four.worst <= three.worst,
        "a point more cannot make it worse (greedy)"
    );
}

#[test]
fn the_points_command_compares_its_proposal_with_the_current_points() {
    let v = common::cli_json(&[
        "points",
        "models/exciter.toml",
        "--count",
        "4",
        "--against",
        "0.02,1.57,3.12",
        "--free",
        "materials.armature.youngs_modulus,sleeves.armature.contact.k_w",
        "--format",
        "json",
    ]);
    assert_eq!(v["proposed"]["positions_m"].as_array().unwrap().len(), 4);
    let worst = |k: &str| v[k]["worst"].as_f64().unwrap();
    assert!(worst("proposed") < worst("against"));
    let se = &v["standard_errors"];
    let e_a = |k: &str| se[k][0].as_f64().unwrap();
    assert!(e_a("proposed") < e_a("against") && e_a("against") < e_a("frequencies_only"));
    let (code, _, err) = common::cli(&["points", "models/exciter.toml", "--count", "1"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--count"), "{err}");
}
