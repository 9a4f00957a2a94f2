//! The shaft's deflection at given points is the exact field there: it agrees with a finely
//! sampled shape, and with the sampled shape's own values at its sample positions.
mod common;
use rotormodal::model::{ExactSolver, SearchLimit};

#[test]
fn deflection_at_points_agrees_with_the_sampled_shape() {
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: 5,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    let at = [0.02, 1.57, 3.12, 0.0, rotor.length_m()];
    for fk in &f {
        let (fine, w) = solver.mode_shape_at(*fk, 4000, &at).unwrap();
        for (x, wx) in at.iter().zip(&w) {
            let interp = fine.shaft_deflection_at(*x);
            // Linear interpolation on a 4000-point grid: error ~ (L/4000)² W''/8.
            assert!(
                (wx - interp).abs() < 2e-5,
                "{fk} Hz at {x} m: {wx} vs {interp}"
            );
        }
        // At a sample position the two are the same evaluation.
        let p = fine.shaft[fine.shaft.len() / 3];
        let (_, w) = solver.mode_shape_at(*fk, 4000, &[p.x_m]).unwrap();
        assert!((w[0] - p.w).abs() < 1e-12, "{} vs {}", w[0], p.w);
    }
    assert!(solver.mode_shape_at(f[0], 100, &[-0.1]).is_err());
}
