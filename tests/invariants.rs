//! Invariants of the exact solver (proptest, seeded by proptest's own deterministic config).
mod common;
use common::random::arb_rotor;
use common::rel;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rotormodal::model::{Body, EndCondition, ExactSolver, PaperMatrix, Rotor, SearchLimit};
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

/// Compares two frequency lists. Quasi-rigid modes (a heavy rotor bouncing on soft springs,
/// below 2 Hz here) are resolved only to about ε‖K‖/k_spring by any formulation that forms
/// K(ω) = K_static − ω²M, so they are held to 1e-5; every other mode to `tol`.
fn same(a: &[f64], b: &[f64], tol: f64) -> Result<(), TestCaseError> {
    prop_assert_eq!(a.len(), b.len(), "{:?} vs {:?}", a, b);
    for (x, y) in a.iter().zip(b) {
        let t = if *y < 2.0 { tol.max(1e-5) } else { tol };
        prop_assert!(rel(*x, *y) < t, "{} vs {} ({:e})", x, y, rel(*x, *y));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, rng_seed: RngSeed::Fixed(0x5eed_2026), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn splitting_a_section_in_two_changes_no_frequency(r in arb_rotor(5, true), which in 0usize..5) {
        let base = modes(&r, 6);
        let split = common::edited(&r, |split| {
            let i = which % split.shaft.sections.len();
            let mut half = split.shaft.sections[i].clone();
            half.length_m *= 0.5;
            split.shaft.sections[i] = half.clone();
            split.shaft.sections.insert(i, half);
        });
        same(&modes(&split, 6), &base, 1e-9)?;
    }

    #[test]
    fn scaling_stiffness_and_mass_together_changes_no_frequency(r in arb_rotor(5, true), s in 0.1f64..10.0) {
        let base = modes(&r, 6);
        let scaled = common::edited(&r, |scaled| {
            for m in &mut scaled.materials {
                m.youngs_modulus_pa *= s;
                m.density_kg_m3 *= s;
            }
            let scale_end = |e: &mut EndCondition| if let EndCondition::Springs { k_w, k_theta } = e { *k_w *= s; *k_theta *= s; };
            scale_end(&mut scaled.shaft.left);
            scale_end(&mut scaled.shaft.right);
            for sl in &mut scaled.sleeves {
                sl.contact[0].k_w *= s;
                sl.contact[0].k_theta *= s;
            }
            for st in &mut scaled.stations {
                st.mass_kg *= s;
                st.diametral_inertia_kg_m2 *= s;
                st.k_w *= s;
                st.k_theta *= s;
            }
        });
        same(&modes(&scaled, 6), &base, 1e-9)?;
    }

    #[test]
    fn mirror_reversing_the_rotor_changes_no_frequency(r in arb_rotor(6, true)) {
        same(&modes(&r.mirrored(), 6), &modes(&r, 6), 1e-9)?;
    }

    #[test]
    fn sleeve_without_contact_gives_the_union_of_shaft_and_sleeve(r in arb_rotor(4, true)) {
        prop_assume!(!r.sleeves().is_empty());
        let free = common::edited(&r, |free| {
            free.sleeves[0].contact[0].k_w = 0.0;
            free.sleeves[0].contact[0].k_theta = 0.0;
        });
        let shaft_only = common::edited(&r, |p| p.sleeves.clear());
        let sleeve_alone = common::edited(&r, |p| {
            p.shaft = Body { ..r.sleeves()[0].body.clone() };
            p.sleeves.clear();
            p.stations.clear();
        });
        let solver = ExactSolver::new(&free);
        prop_assert_eq!(
            solver.rigid_body_modes(),
            ExactSolver::new(&shaft_only).rigid_body_modes() + ExactSolver::new(&sleeve_alone).rigid_body_modes()
        );
        let fmax = modes(&shaft_only, 4)[3];
        let band = SearchLimit::Band { fmin_hz: 0.0, fmax_hz: fmax * 1.0001 };
        let mut union: Vec<f64> = ExactSolver::new(&shaft_only).natural_frequencies(band).unwrap().frequencies_hz;
        union.extend(ExactSolver::new(&sleeve_alone).natural_frequencies(band).unwrap().frequencies_hz);
        union.sort_by(f64::total_cmp);
        let got = solver.natural_frequencies(band).unwrap().frequencies_hz;
        same(&got, &union, 1e-9)?;
        // And a vanishing contact tends to the same union.
        let weak = common::edited(&free, |weak| {
            weak.sleeves[0].contact[0].k_w = 1e-3;
            weak.sleeves[0].contact[0].k_theta = 1e-3;
        });
        let w = ExactSolver::new(&weak).natural_frequencies(band).unwrap().frequencies_hz;
        // The sleeve's rigid-body modes become very low modes on the weak springs; every
        // mode of the union must still be there.
        let weak_solver = ExactSolver::new(&weak);
        let extra = solver.rigid_body_modes() - weak_solver.rigid_body_modes();
        prop_assert_eq!(w.len(), union.len() + extra, "{:?} vs {:?}", w, union);
        for f in &union {
            let near = w.iter().map(|g| rel(*g, *f)).fold(f64::INFINITY, f64::min);
            prop_assert!(near < if *f < 2.0 { 1e-5 } else { 1e-6 }, "{} Hz not found in {:?}", f, w);
        }
    }
}

#[test]
fn paper_indicator_has_ghost_dips_where_the_exact_solver_has_no_root() {
    // Coupled zone of the exciter: ω² = k_w (1/ρA_shaft + 1/ρA_armature) (about 204.08 Hz).
    let r = common::load("models/exciter.toml", &[]);
    let p = PaperMatrix::new(&r);
    let z = r.sleeves()[0].body.sections[0].clone();
    let shaft = r.shaft().sections[4].clone();
    let ra_a = r
        .materials()
        .iter()
        .find(|m| m.name == "armature")
        .unwrap()
        .density_kg_m3
        * z.area_m2();
    let ra_s = 7800.0 * shaft.area_m2();
    let fg = (r.sleeves()[0].contact[0].k_w * (1.0 / ra_s + 1.0 / ra_a)).sqrt() / (2.0 * PI);
    assert!((fg - 204.08).abs() < 0.01, "ghost frequency {fg}");
    let h = |f: f64| p.indicators(2.0 * PI * f).unwrap().h;
    let dip = h(fg) / h(fg - 1.0).min(h(fg + 1.0));
    assert!(dip < 1e-4, "h drops at the defective point: ratio {dip:e}");
    let solver = ExactSolver::new(&r);
    let near = solver
        .natural_frequencies(SearchLimit::Band {
            fmin_hz: fg - 1.0,
            fmax_hz: fg + 1.0,
        })
        .unwrap();
    assert!(
        near.frequencies_hz.is_empty(),
        "no natural frequency at the ghost: {:?}",
        near.frequencies_hz
    );

    // Timoshenko cut-off of the 54 cm section of the Table 4 rotor, about 3571.6 Hz.
    let r = common::load("models/stepped-rotor.toml", &[]);
    let p = PaperMatrix::new(&r);
    let s = &r.shaft().sections[5];
    let kappa = 6.0 * 1.3 / (7.0 + 1.8);
    let fc =
        (kappa * (210e9 / 2.6) * s.area_m2() / (7800.0 * s.second_moment_m4())).sqrt() / (2.0 * PI);
    assert!((fc - 3571.6).abs() < 0.1, "cut-off {fc}");
    let h = |f: f64| p.indicators(2.0 * PI * f).unwrap().h;
    assert!(h(fc) / h(fc - 1.0).min(h(fc + 1.0)) < 1e-2);
    let near = ExactSolver::new(&r)
        .natural_frequencies(SearchLimit::Band {
            fmin_hz: fc - 1.0,
            fmax_hz: fc + 1.0,
        })
        .unwrap();
    assert!(near.frequencies_hz.is_empty());
}

#[test]
fn close_pairs_near_4_3_khz_are_kept_apart() {
    let r = common::load("models/stepped-rotor.toml", &[]);
    let f = ExactSolver::new(&r)
        .natural_frequencies(SearchLimit::Band {
            fmin_hz: 4000.0,
            fmax_hz: 4500.0,
        })
        .unwrap()
        .frequencies_hz;
    assert_eq!(f.len(), 2, "{f:?}");
    assert!(f[1] - f[0] > 70.0);
}

#[test]
fn roots_are_polished_to_1e_9() {
    // The polished root sits on a sign change of det K within 1e-9 relative.
    let r = common::load("models/exciter.toml", &[]);
    let s = ExactSolver::new(&r);
    for f in common::first_modes(&r, 5) {
        let below = s.count_below(2.0 * PI * f * (1.0 - 1e-9)).unwrap();
        let above = s.count_below(2.0 * PI * f * (1.0 + 1e-9)).unwrap();
        assert_eq!(above, below + 1, "at {f} Hz");
    }
}
