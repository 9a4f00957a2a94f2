//! The model's unbalance response against the Jeffcott rotor's closed form: a disk of mass m
//! at mid-span of a massless pinned-pinned shaft (stiffness k = 48EI/L³) with a damper c at
//! the disk, unbalance U = mε there: W = UΩ² / (k − mΩ² + icΩ) (the disk's tilt does not
//! couple with its translation at mid-span of a symmetric shaft, so gyroscopic moments do
//! not enter).
mod common;
use num_complex::Complex64;
use rotormodal::model::{unbalance_response, Rotor, Unbalance};

fn jeffcott(m: f64, c: f64) -> (Rotor, f64) {
    let (base, k, _) = common::disk_on_massless_shaft(m, 0.5, 0.8);
    let rotor = common::edited(&base, |p| p.stations[0].c_w = c);
    (rotor, k)
}

#[test]
fn a_damped_jeffcott_rotor_follows_its_closed_form_through_the_critical() {
    let m = 40.0;
    let (_, k) = jeffcott(m, 0.0);
    let wn = (k / m).sqrt();
    // ζ = 3 %: c = 2ζ√(km).
    let c = 2.0 * 0.03 * (k * m).sqrt();
    let (rotor, _) = jeffcott(m, c);
    let u = Unbalance {
        position_m: 0.5,
        amount_kg_m: 1e-3,
        angle_deg: 30.0,
    };
    let speeds: Vec<f64> = (1..=40).map(|i| wn * 0.05 * i as f64).collect();
    let w = unbalance_response(&rotor, &u, &[0.5, 0.0], &speeds).unwrap();
    for (row, &om) in w.iter().zip(&speeds) {
        let force = Complex64::from_polar(u.amount_kg_m * om * om, -30f64.to_radians());
        let want = force / Complex64::new(k - m * om * om, c * om);
        // The shaft's mass is 1e-9 of steel's, so the closed form holds to that order.
        assert!(
            (row[0] - want).norm() < 1e-6 * want.norm(),
            "{:.3} ωn: {} vs {}",
            om / wn,
            row[0],
            want
        );
        // A pinned end does not move.
        assert!(row[1].norm() < 1e-9 * want.norm());
    }
}

#[test]
fn a_position_off_the_nodes_is_refused_with_the_nodes_listed() {
    let (rotor, _) = jeffcott(40.0, 100.0);
    let u = Unbalance {
        position_m: 0.31,
        amount_kg_m: 1e-3,
        angle_deg: 0.0,
    };
    let e = unbalance_response(&rotor, &u, &[0.5], &[100.0])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unbalance position") && e.contains("0.5000"),
        "{e}"
    );
}
