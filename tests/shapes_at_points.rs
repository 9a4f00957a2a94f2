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

#[test]
fn modes_at_prints_the_deflection_at_the_points_and_refuses_points_off_the_shaft() {
    let v = common::cli_json(&[
        "modes",
        &common::repo("models/exciter.toml").display().to_string(),
        "--count",
        "3",
        "--at",
        "0.02,1.57,3.12",
        "--format",
        "json",
    ]);
    assert_eq!(v["at_m"], serde_json::json!([0.02, 1.57, 3.12]));
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    for (k, f) in common::first_modes(&rotor, 3).iter().enumerate() {
        let (_, w) = solver.mode_shape_at(*f, 300, &[0.02, 1.57, 3.12]).unwrap();
        let printed: Vec<f64> = v["w_at"][k]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        // The same evaluation; the frequencies may differ in their last bit between the
        // command's search and this one.
        for (a, b) in printed.iter().zip(&w) {
            assert!(
                (a - b).abs() < 1e-12,
                "mode {}: {printed:?} vs {w:?}",
                k + 1
            );
        }
    }
    let (code, _, err) = common::cli(&[
        "modes",
        &common::repo("models/exciter.toml").display().to_string(),
        "--at",
        "9",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--at: expected positions on the shaft"),
        "{err}"
    );
}

/// The sleeve's own deflection at its sample positions, and the sleeve's balance of forces in
/// a free vibration: its ends are free, so the contact's total force equals its inertia,
/// ω² ∫ρA_s W_s dx = ∫k_w (W_s − W) dx (paper eqs. 4–5 integrated along the sleeve).
#[test]
fn deflection_on_a_sleeve_is_the_sleeves_own_and_balances_the_contact_force() {
    use rotormodal::model::RotorPoint;
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    let sleeve = &rotor.sleeves()[0];
    let rho_a = rotor.properties(&sleeve.body.sections[0]).rho_a;
    for f in common::first_modes(&rotor, 5) {
        let (shape, _) = solver.mode_shape_at(f, 4000, &[]).unwrap();
        let samples = &shape.sleeves[0].1;
        let p = samples[samples.len() / 3];
        let (_, w) = solver
            .mode_shape_at_points(
                f,
                4000,
                &[
                    RotorPoint::sleeve(&sleeve.name, p.x_m),
                    RotorPoint::shaft(p.x_m),
                ],
            )
            .unwrap();
        assert!((w[0] - p.w).abs() < 1e-12, "{f} Hz: {} vs {}", w[0], p.w);
        assert!((w[1] - shape.shaft_deflection_at(p.x_m)).abs() < 2e-5);
        let omega2 = (2.0 * std::f64::consts::PI * f).powi(2);
        let (mut inertia, mut contact) = (0.0, 0.0);
        for s in samples.windows(2) {
            let dx = s[1].x_m - s[0].x_m;
            let mid = |a: f64, b: f64| 0.5 * (a + b) * dx;
            inertia += omega2 * rho_a * mid(s[0].w, s[1].w);
            let gap = |q: &rotormodal::model::ShapePoint| q.w - shape.shaft_deflection_at(q.x_m);
            contact += sleeve.contact[0].k_w * mid(gap(&s[0]), gap(&s[1]));
        }
        let scale = inertia.abs().max(contact.abs());
        assert!(
            (inertia - contact).abs() < 2e-3 * scale,
            "{f} Hz: inertia {inertia:.6e} vs contact {contact:.6e}"
        );
    }
    // A sleeve the rotor does not have, and a point beyond the sleeve's ends.
    let f = common::first_modes(&rotor, 1)[0];
    assert!(solver
        .mode_shape_at_points(f, 100, &[RotorPoint::sleeve("rotor", 1.0)])
        .is_err());
    assert!(solver
        .mode_shape_at_points(f, 100, &[RotorPoint::sleeve(&sleeve.name, 0.1)])
        .is_err());
}
