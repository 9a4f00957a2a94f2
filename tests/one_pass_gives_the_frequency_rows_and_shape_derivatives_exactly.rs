//! The identification's Jacobian takes the frequency rows and the shape derivatives of the
//! paired modes from one pass (`ExactSolver::frequency_and_shape_derivatives`, which assembles
//! each shaped mode's K(ω ± δω) and perturbed-rotor K(ω) once for both). Its frequency rows
//! must be `ExactSolver::frequency_derivatives`' numbers bit for bit (the same matrices, the
//! same factorisations), whichever modes carry shapes, and its shape derivatives those of
//! `ExactSolver::shape_derivatives` on the same mesh, also bit for bit (the points a parameter
//! leaves alone give an exact zero either way). The derivatives' accuracy against whole
//! solutions is `shape_derivatives_match_central_differences`' subject.
mod common;
use rotormodal::model::{ExactSolver, Rotor, RotorPoint, RotorSpec, SearchLimit};

use common::EXCITER_FREE as FREE;
const H: f64 = 1e-4;

fn exciter() -> RotorSpec {
    let text = std::fs::read_to_string(common::repo("models/exciter.toml")).unwrap();
    RotorSpec::from_toml_str(&text, "exciter").unwrap()
}

fn moved(k: usize, t: f64) -> Rotor {
    let mut spec = exciter();
    let v = spec.get(FREE[k]).unwrap().unwrap();
    spec.set_number(FREE[k], v * t.exp()).unwrap();
    spec.build().unwrap()
}

#[test]
fn one_pass_gives_the_frequency_rows_and_the_shape_derivatives_bit_for_bit() {
    // The campaign's three points (two in single zones, one under the armature) and one more
    // under the armature.
    let points = vec![
        RotorPoint::shaft(0.02),
        RotorPoint::shaft(1.57),
        RotorPoint::shaft(3.12),
        RotorPoint::shaft(0.9),
    ];
    let base = exciter().build().unwrap();
    let solver = ExactSolver::new(&base);
    // Seven modes, as the fit asks for five measured ones and two spares.
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: 7,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    let plus_minus: Vec<(Rotor, Rotor)> = (0..FREE.len())
        .map(|k| (moved(k, H), moved(k, -H)))
        .collect();
    let pairs: Vec<(&Rotor, &Rotor)> = plus_minus.iter().map(|(a, b)| (a, b)).collect();
    let steps = vec![H; FREE.len()];
    let rows = solver
        .frequency_derivatives(&f, &pairs, &steps)
        .unwrap()
        .expect("the exciter's parameters keep its zones");
    let shapes = solver
        .shape_derivatives(&f, &pairs, &steps, &points)
        .unwrap()
        .expect("the exciter's parameters keep its zones");
    for shaped in [
        vec![true; 7],
        vec![true, true, false, true, true, true, false],
        vec![false; 7],
    ] {
        let (d, sens) = solver
            .frequency_and_shape_derivatives(&f, &shaped, &pairs, &steps, &points)
            .unwrap()
            .expect("the exciter's parameters keep its zones");
        assert_eq!(d, rows, "frequency rows with shapes for {shaped:?}");
        for (j, s) in sens.iter().enumerate() {
            assert_eq!(s.is_some(), shaped[j], "mode {j}");
            if let Some(s) = s {
                assert_eq!(s, &shapes[j], "mode {j}'s shape derivatives");
            }
        }
    }
}
