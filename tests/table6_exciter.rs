//! Paper Table 6: the exciter rotor with the Table 5 parameters.
mod common;
use common::*;
use rotormodal::model::ExactSolver;

#[test]
fn exciter_with_table5_parameters_reproduces_table6() {
    let r = load("models/exciter.toml", &[]);
    let f = first_modes(&r, 5);
    let paper = [111.4, 168.5, 215.6, 387.6, 605.2];
    for (i, (&got, &p)) in f.iter().zip(paper.iter()).enumerate() {
        assert!(
            rel(got, p) < 0.007,
            "mode {}: {got:.2} Hz vs Table 6 {p} Hz ({:.2} %)",
            i + 1,
            100.0 * rel(got, p)
        );
    }
    assert_eq!(ExactSolver::new(&r).rigid_body_modes(), 2);
}

#[test]
fn exciter_mode_shapes_move_shaft_and_armature() {
    let r = load("models/exciter.toml", &[]);
    let s = ExactSolver::new(&r);
    let f = first_modes(&r, 2);
    for fr in f {
        let m = s.mode_shape(fr, 300).unwrap();
        assert_eq!(m.sleeves.len(), 1);
        let arm = &m.sleeves[0].1;
        assert!(arm.first().unwrap().x_m > 0.84 && arm.last().unwrap().x_m < 2.22);
        let peak = m
            .shaft
            .iter()
            .chain(arm)
            .map(|p| p.w.abs())
            .fold(0.0, f64::max);
        assert!((peak - 1.0).abs() < 1e-12, "normalised to max |W| = 1");
        assert!(m.modal_mass_kg > 0.0);
    }
}
