//! More invariants of the exact solver: stiffening raises frequencies; a hollow shaft matches
//! its closed form.
mod common;
use common::random::arb_rotor;
use common::rel;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rotormodal::model::{EndCondition, ExactSolver, Rotor, SearchLimit};
use std::f64::consts::PI;

fn modes(r: &Rotor, n: usize) -> Vec<f64> {
    ExactSolver::new(r)
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz
}

/// All modes including rigid ones (as zeros), so that lists of rotors with different rigid-body
/// counts compare mode by mode.
fn all_modes(r: &Rotor, n: usize) -> Vec<f64> {
    let s = ExactSolver::new(r);
    let mut v = vec![0.0; s.rigid_body_modes()];
    v.extend(
        s.natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz,
    );
    v.truncate(n);
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: RngSeed::Fixed(0x0005_717f), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn frequencies_rise_with_any_support_or_contact_stiffness(r in arb_rotor(5, true), factor in 1.5f64..100.0, which in 0usize..4) {
        prop_assume!(which < 2 || !r.sleeves().is_empty());
        let bump = |e: &mut EndCondition| match e {
            EndCondition::Springs { k_w, k_theta } => { *k_w = (*k_w).max(1e3) * factor; *k_theta = (*k_theta).max(1e3) * factor; }
            EndCondition::Free => *e = EndCondition::Springs { k_w: 1e3 * factor, k_theta: 1e3 * factor },
            _ => {}
        };
        let stiffer = common::edited(&r, |stiffer| match which {
            0 => bump(&mut stiffer.shaft.left),
            1 => bump(&mut stiffer.shaft.right),
            2 => stiffer.sleeves[0].contact[0].k_w *= factor,
            _ => stiffer.sleeves[0].contact[0].k_theta *= factor,
        });
        let (a, b) = (all_modes(&r, 6), all_modes(&stiffer, 6));
        for (x, y) in a.iter().zip(&b) {
            // Rayleigh: adding stiffness never lowers an eigenvalue (tolerance for quasi-rigid
            // modes, resolved to ~ε‖K‖/k).
            prop_assert!(*y >= *x * (1.0 - 1e-7) - 1e-6, "{} Hz fell to {} Hz", x, y);
        }
    }
}

#[test]
fn uniform_hollow_pinned_shaft_matches_the_timoshenko_closed_form() {
    let (l, d_o, d_i) = (1.2, 0.25, 0.15);
    let r = Rotor::from_toml_str(&format!(
        "[materials.steel]\nyoungs_modulus = 210e9\ndensity = 7800\npoisson_ratio = 0.3\n[shaft]\nmaterial = \"steel\"\nsections = [ {{ length = {l}, outer_diameter = {d_o}, inner_diameter = {d_i} }} ]\nleft = \"pinned\"\nright = \"pinned\"\n"
    ))
    .unwrap();
    let (e, rho, nu) = (210e9, 7800.0, 0.3);
    let chi: f64 = d_i / d_o;
    let c = (1.0 + chi * chi).powi(2);
    let kappa = 6.0 * (1.0 + nu) * c / ((7.0 + 6.0 * nu) * c + (20.0 + 12.0 * nu) * chi * chi);
    let (a, i) = (
        PI / 4.0 * (d_o * d_o - d_i * d_i),
        PI / 64.0 * (d_o.powi(4) - d_i.powi(4)),
    );
    let kga = kappa * e / (2.0 * (1.0 + nu)) * a;
    for (n, got) in modes(&r, 5).into_iter().enumerate() {
        let k = (n + 1) as f64 * PI / l;
        let aa = rho * a * rho * i;
        let bb = rho * a * (e * i * k * k + kga) + rho * i * kga * k * k;
        let cc = kga * e * i * k.powi(4);
        let expect = (2.0 * cc / (bb + (bb * bb - 4.0 * aa * cc).sqrt())).sqrt() / (2.0 * PI);
        assert!(rel(got, expect) < 1e-8, "mode {}: {got} vs {expect}", n + 1);
    }
}
