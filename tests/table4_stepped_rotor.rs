//! Paper Table 4: the multi-stepped rotor of Table 3 under four end-spring cases.
mod common;
use common::*;
use rotormodal::model::ExactSolver;

/// (k_w N/m, k_θ N m/rad, the paper's "Present" row, its FEM (ANSYS Beam181) row).
const CASES: [(f64, f64, [f64; 9], [f64; 9]); 4] = [
    (
        0.0,
        0.0,
        [
            513.7, 1257.3, 2031.0, 2713.0, 3225.3, 3797.7, 4326.5, 4399.8, 4591.5,
        ],
        [
            512.9, 1251.7, 2017.4, 2694.5, 3194.1, 3766.2, 4281.7, 4344.6, 4546.5,
        ],
    ),
    (
        1e11,
        1e5,
        [
            190.9, 621.0, 1102.3, 1755.2, 2536.4, 3391.2, 4044.1, 4346.9, 4502.2,
        ],
        [
            190.6, 617.9, 1095.9, 1744.9, 2516.1, 3369.0, 4001.2, 4293.2, 4451.1,
        ],
    ),
    (
        1e8,
        1e8,
        [
            50.4, 120.2, 558.4, 1304.1, 2098.8, 2825.0, 3344.3, 3860.1, 4350.7,
        ],
        [
            50.3, 120.3, 557.5, 1298.4, 2084.7, 2804.7, 3309.0, 3823.5, 4303.1,
        ],
    ),
    (
        1e4,
        1e10,
        [
            123.2, 598.7, 1362.1, 2189.8, 2990.0, 3548.2, 3972.0, 4393.1, 4476.6,
        ],
        [
            123.1, 596.5, 1355.9, 2173.5, 2967.9, 3507.4, 3925.1, 4339.6, 4421.1,
        ],
    ),
];

fn springs(kw: f64, kt: f64) -> Vec<(&'static str, f64)> {
    vec![
        ("shaft.left.k_w", kw),
        ("shaft.left.k_theta", kt),
        ("shaft.right.k_w", kw),
        ("shaft.right.k_theta", kt),
    ]
}

/// The flexible modes the paper lists: in case 4 the rotor bounces on its soft 1e4 N/m springs
/// at about 0.5 Hz, a quasi-rigid mode the paper's table leaves out; it is checked separately.
fn listed_modes(kw: f64, kt: f64, extra: &[(&'static str, f64)]) -> Vec<f64> {
    let mut sets = springs(kw, kt);
    sets.extend_from_slice(extra);
    let r = load("models/stepped-rotor.toml", &sets);
    let f = first_modes(&r, 10);
    f.into_iter().filter(|&x| x > 10.0).take(9).collect()
}

#[test]
fn table4_present_row_is_reproduced_for_all_four_support_cases() {
    let mut sq = 0.0;
    let mut n = 0;
    let mut worst = 0.0f64;
    for (kw, kt, present, _) in CASES {
        let f = listed_modes(kw, kt, &[]);
        for (i, (&got, &paper)) in f.iter().zip(present.iter()).enumerate() {
            let e = rel(got, paper);
            assert!(
                e < 0.0025,
                "k_w={kw:e}, k_θ={kt:e}, mode {}: {got:.2} Hz vs paper {paper} Hz ({:.3} %)",
                i + 1,
                100.0 * e
            );
            sq += e * e;
            worst = worst.max(e);
            n += 1;
        }
    }
    let rms = (sq / n as f64).sqrt();
    eprintln!(
        "Table 4 Present rows: RMS deviation {:.4} %, max {:.4} % over {n} modes",
        100.0 * rms,
        100.0 * worst
    );
    assert_eq!(n, 36);
    assert!(
        rms <= 0.0006,
        "RMS deviation from the Present rows {:.4} %",
        100.0 * rms
    );
}

#[test]
fn ansys_fem_column_is_matched_with_the_six_sevenths_shear_coefficient() {
    // ANSYS Beam181 with its own shear coefficient; κ = 6/7 reproduces it.
    for (kw, kt, _, fem) in CASES {
        let f = listed_modes(kw, kt, &[("materials.steel.shear_coefficient", 6.0 / 7.0)]);
        for (i, (&got, &paper)) in f.iter().zip(fem.iter()).enumerate() {
            let e = rel(got, paper);
            assert!(
                e < 0.0012,
                "k_w={kw:e}, k_θ={kt:e}, mode {}: {got:.2} Hz vs ANSYS {paper} Hz ({:.3} %)",
                i + 1,
                100.0 * e
            );
        }
    }
}

#[test]
fn soft_spring_case_has_the_rigid_bounce_mode_the_table_omits() {
    let r = load("models/stepped-rotor.toml", &springs(1e4, 1e10));
    let f = first_modes(&r, 1)[0];
    // Rigid translation on two 1e4 N/m springs (the 1e10 N m/rad springs hold the rotation,
    // and bending hardly enters at 0.5 Hz).
    let expected = (2.0e4 / r.mass_kg()).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(
        rel(f, expected) < 1e-3,
        "bounce mode {f} Hz vs rigid estimate {expected} Hz"
    );
    assert_eq!(ExactSolver::new(&r).rigid_body_modes(), 0);
    // docs/validation.md states the figure; it must be this one (it once said 0.49 Hz).
    let readme = std::fs::read_to_string(common::repo("docs/validation.md")).unwrap();
    let stated = readme
        .split("bounces on its soft springs at ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|x| x.parse::<f64>().ok())
        .expect("docs/validation.md states the bounce frequency");
    assert!(
        (stated - f).abs() < 0.0005,
        "docs/validation.md says {stated} Hz, the solver {f:.4} Hz"
    );
    let mass = readme
        .split("for its ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|x| x.parse::<f64>().ok())
        .expect("docs/validation.md states the mass");
    assert!(
        (mass - r.mass_kg()).abs() < 0.5,
        "docs/validation.md says {mass} kg, the rotor {:.1} kg",
        r.mass_kg()
    );
}

#[test]
fn free_free_rotor_has_two_rigid_body_modes() {
    let r = load("models/stepped-rotor.toml", &[]);
    assert_eq!(ExactSolver::new(&r).rigid_body_modes(), 2);
}
