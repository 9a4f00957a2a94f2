//! Checks of the coupled zone's transfer matrix against the Taylor series and of its quartic
//! against the traces of Â's powers.

use super::super::eigen::largest_real_part;
use super::super::expm::expm;
use super::super::field::{system_coupled, ComplexHarmonic, Harmonic};
use super::super::mesh::safe_length;
use super::super::rotor::Contact;
use super::super::section::BeamProperties;
use super::*;
use num_complex::Complex64;

/// The single beam's tests' deterministic stream of uniform numbers (`between`: log-uniform).
use super::super::transfer::tests::{norm1, relative, Draws};

fn tube(e: f64, rho: f64, d: f64, di: f64, timoshenko: bool) -> BeamProperties {
    let area = std::f64::consts::PI / 4.0 * (d * d - di * di);
    let inertia = std::f64::consts::PI / 64.0 * (d.powi(4) - di.powi(4));
    BeamProperties {
        ei: e * inertia,
        kga: if timoshenko {
            0.85 * e / 2.6 * area
        } else {
            f64::INFINITY
        },
        rho_a: rho * area,
        rho_i: if timoshenko { rho * inertia } else { 0.0 },
    }
}

/// A steel shaft of 20-300 mm with a sleeve around it (steel, aluminium or a soft equivalent
/// material like the exciter's armature, 1.1-4 times the shaft's diameter), contact springs
/// from nearly loose to stiff (1e5 to 1e11 per metre), and a zone 5 cm to 2 m long.
fn coupled_zone(r: &mut Draws) -> (BeamProperties, BeamProperties, Contact, f64) {
    let d = r.between(0.02, 0.3);
    let timoshenko = r.next() < 0.75;
    let shaft = tube(210e9, 7800.0, d, 0.0, timoshenko);
    let (e, rho) = match (3.0 * r.next()) as u32 {
        0 => (210e9, 7800.0),
        1 => (70e9, 2700.0),
        _ => (r.between(5e9, 1e11), r.between(3000.0, 9000.0)),
    };
    let sleeve = tube(e, rho, d * r.between(1.1, 4.0), d, timoshenko);
    let contact = Contact {
        k_w: r.between(1e5, 1e11),
        k_theta: r.between(1e5, 1e11),
    };
    (shaft, sleeve, contact, r.between(0.05, 2.0))
}

/// ‖Â‖₁ up to which the Taylor series scales by at most 2⁶ and keeps 1e-13 itself.
const MODERATE: f64 = 64.0;

/// The stretch length the mesh would cut the zone to at `h` (as `stretch_counts` does: no
/// clamped-clamped mode of either beam in a stretch up to 1.25 ω, and no exponential growing
/// by more than e² across one at ω = 0 or at 1.25 ω).
fn as_meshed(s: &BeamProperties, a: &BeamProperties, c: Contact, l: f64, h: Harmonic) -> f64 {
    let w = h.omega.max(1e-6) * 1.25;
    let bound = (w * w + 2.0 * w * h.gyro.abs()).sqrt();
    let lmax = safe_length(s, bound).min(safe_length(a, bound));
    let g = |h: Harmonic| largest_real_part(&system_coupled(s, a, c, l, s.ei, h));
    let growth = g(Harmonic::still(0.0)).max(g(Harmonic {
        omega: w,
        gyro: h.gyro,
    }));
    let n = ((l / lmax).ceil() as usize)
        .max((growth / 2.0).ceil() as usize)
        .max(1);
    l / n as f64
}

#[test]
fn the_quartic_has_the_power_sums_of_the_squared_system_matrix() {
    // Newton's identities on P_k = tr(Â^{2k})/2 (each μ is a double eigenvalue of Â²), an
    // independent route to e₁..e₄; and e₄ = det Â.
    let mut r = Draws(7);
    for _ in 0..500 {
        let (s, a, c, l) = coupled_zone(&mut r);
        let top = (25.0 * s.ei / (s.rho_a * l.powi(4))).sqrt();
        let h = Harmonic {
            omega: top * r.next(),
            gyro: 0.0,
        };
        let m = system_coupled(&s, &a, c, l, s.ei, h);
        let e = invariants(&entries(&m));
        let b = m * m;
        let p = |k: i32| (b.pow(k as u32)).trace() / 2.0;
        let e1 = p(1);
        let e2 = (e1 * p(1) - p(2)) / 2.0;
        let e3 = (e2 * p(1) - e1 * p(2) + p(3)) / 3.0;
        let e4 = (e3 * p(1) - e2 * p(2) + e1 * p(3) - p(4)) / 4.0;
        // Newton's identities cancel: compare on the scale of the terms they sum.
        let scale = root_bound(&e).max(1e-300);
        for (k, (x, y)) in e.iter().zip([e1, e2, e3, e4]).enumerate() {
            let tol = 1e-9 * scale.powi(k as i32 + 1) + 1e-12 * y.abs();
            assert!((x - y).abs() <= tol, "e{} {x:e} against {y:e}", k + 1);
        }
        let det = m.determinant();
        assert!((e[3] - det).abs() <= 1e-9 * scale.powi(4) + 1e-12 * det.abs());
    }
}

#[test]
fn closed_form_agrees_with_the_taylor_series_over_random_coupled_stretches() {
    // Frequencies from 1e-9 of the band's top (the low-frequency limit, where the contact's
    // relative motion gives complex μ) through the band a mesh allows, spinning both ways,
    // every stretch cut as the mesh cuts it.
    let mut r = Draws(29);
    let (mut worst, mut used, mut fallbacks, mut large) = (0.0f64, 0, 0, 0);
    let mut worst_large = 0.0f64;
    for _ in 0..4000 {
        let (s, a, c, l) = coupled_zone(&mut r);
        let top = (25.0 * s.ei / (s.rho_a * l.powi(4))).sqrt();
        let omega = if r.next() < 0.33 {
            top * r.between(1e-9, 1e-2)
        } else {
            top * r.next()
        };
        let h = Harmonic {
            omega,
            gyro: (r.next() - 0.5) * 2.0 * omega,
        };
        let l = as_meshed(&s, &a, c, l, h);
        let m = system_coupled(&s, &a, c, l, s.ei, h);
        match transfer_coupled(&m) {
            Some(t) if norm1(&m) <= MODERATE => {
                used += 1;
                worst = worst.max(relative(&t, &expm(&m)));
            }
            Some(t) => {
                large += 1;
                worst_large = worst_large.max(relative(&t, &expm(&m)));
            }
            None => fallbacks += 1,
        }
    }
    eprintln!(
        "{used} compared (worst {worst:e}), {large} with ‖Â‖₁ > 64 (worst {worst_large:e}), \
         {fallbacks} fell back"
    );
    assert!(worst <= 1e-13, "largest relative difference {worst:e}");
    // Beyond ‖Â‖₁ = 64 the Taylor series squares seven times or more and drifts (as for the
    // single beam, `super::transfer`): at the draw where the two differ most (2.7e-11,
    // ‖Â‖₁ = 1.8e5, a stubby stretch with a stiff contact), exp(Â) evaluated with 50 digits
    // (mpmath.expm) is within 1.6e-16 of the closed form and 2.7e-11 of the Taylor series.
    assert!(worst_large <= 1e-10, "{large} large: {worst_large:e}");
    assert!(
        used > 3000,
        "{used} compared, {large} large, {fallbacks} fell back"
    );
    assert!(
        fallbacks <= 40,
        "{fallbacks} of 4000 fell back on the Taylor series"
    );
}

#[test]
fn complex_frequencies_of_damped_whirl_agree_too() {
    let mut r = Draws(31);
    let (mut worst, mut fallbacks) = (0.0f64, 0);
    for _ in 0..1000 {
        let (s, a, c, l) = coupled_zone(&mut r);
        let top = (25.0 * s.ei / (s.rho_a * l.powi(4))).sqrt();
        let re = top * r.next();
        let l = as_meshed(&s, &a, c, l, Harmonic::still(re));
        let h = ComplexHarmonic {
            mu: Complex64::new(re, (r.next() - 0.5) * 0.2 * re),
            gyro: (r.next() - 0.5) * 2.0 * re,
        };
        let m = system_coupled(&s, &a, c, l, s.ei, h);
        match transfer_coupled(&m) {
            Some(t) if norm1(&m) <= MODERATE => worst = worst.max(relative(&t, &expm(&m))),
            Some(_) => {}
            None => fallbacks += 1,
        }
    }
    assert!(worst <= 1e-13, "largest relative difference {worst:e}");
    assert!(fallbacks <= 10, "{fallbacks} of 1000 fell back");
}

#[test]
fn without_springs_the_zone_is_two_independent_beams() {
    // k = t = 0: exp(Â) is the two single beams' closed forms side by side.
    let mut r = Draws(5);
    for _ in 0..200 {
        let (s, a, _, l) = coupled_zone(&mut r);
        let loose = Contact {
            k_w: 0.0,
            k_theta: 0.0,
        };
        let h = Harmonic::still((s.ei / (s.rho_a * l.powi(4))).sqrt() * 3.0 * r.next());
        let l = as_meshed(&s, &a, loose, l, h);
        let m = system_coupled(&s, &a, loose, l, s.ei, h);
        let t = transfer_coupled(&m).expect("moderate roots");
        let single = |b: &BeamProperties| super::super::field::system_single(b, l, s.ei, h);
        let ts = expm(&single(&s));
        let ta = expm(&single(&a));
        for i in 0..4 {
            for j in 0..4 {
                let (bi, bj) = ((i % 2) + 4 * (i / 2), (j % 2) + 4 * (j / 2));
                let tol = 1e-13 * ts.norm().max(ta.norm());
                assert!((t[(bi, bj)] - ts[(i, j)]).abs() <= tol);
                assert!((t[(bi + 2, bj + 2)] - ta[(i, j)]).abs() <= tol);
                assert!(t[(bi, bj + 2)].abs() <= tol && t[(bi + 2, bj)].abs() <= tol);
            }
        }
    }
}

/// The stretches `growth_stretches` makes of a growth exponent (at least one).
fn count(g: f64) -> usize {
    ((g / 2.0).ceil() as usize).max(1)
}

#[test]
fn growth_exponents_from_the_quartic_are_the_schur_decompositions() {
    // The mesh's stretch counts ceil(g/2) from the roots of p against the 8×8 Schur
    // decomposition they replace: the same count in every draw, g within 1e-8 (near-double
    // roots limit both to about 1e-9; only the count is used).
    let mut r = Draws(41);
    let (mut worst, mut stalled) = (0.0f64, 0);
    for _ in 0..2000 {
        let (s, a, c, l) = coupled_zone(&mut r);
        let top = (25.0 * s.ei / (s.rho_a * l.powi(4))).sqrt();
        let omega = if r.next() < 0.33 { 0.0 } else { top * r.next() };
        let h = Harmonic {
            omega,
            gyro: (r.next() - 0.5) * 2.0 * omega,
        };
        // The whole zone (as growth_stretches sees it), not a meshed stretch.
        let m = system_coupled(&s, &a, c, l, s.ei, h);
        let g = largest_real_part_coupled(&m).expect("converges");
        let reference = largest_real_part(&m);
        let dense = nalgebra::DMatrix::from_fn(8, 8, |i, j| m[(i, j)]);
        if super::super::eigen::complex_eigenvalues(&dense).is_none() {
            // The 8×8 iteration stalled and gave its upper bound.
            stalled += 1;
            assert!(
                g <= reference * (1.0 + 1e-12),
                "{g} above the bound {reference}"
            );
            continue;
        }
        worst = worst.max((g - reference).abs() / reference.max(1.0));
        assert_eq!(count(g), count(reference), "{g} against {reference}");
    }
    assert!(worst <= 1e-8, "largest difference {worst:e}");
    assert!(stalled <= 40, "{stalled} of 2000 stalled");
}

#[test]
fn growth_exponents_of_single_beams_from_their_quadratic_are_the_schur_decompositions() {
    let mut r = Draws(43);
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        let (s, _, _, l) = coupled_zone(&mut r);
        let top = (25.0 * s.ei / (s.rho_a * l.powi(4))).sqrt();
        let omega = if r.next() < 0.33 {
            0.0
        } else {
            4.0 * top * r.next()
        };
        let h = Harmonic {
            omega,
            gyro: (r.next() - 0.5) * 2.0 * omega,
        };
        let m = super::super::field::system_single(&s, l, s.ei, h);
        let g = super::super::transfer::largest_real_part_single(&m).expect("finite");
        let reference = largest_real_part(&m);
        worst = worst.max((g - reference).abs() / reference.max(1.0));
        assert_eq!(count(g), count(reference), "{g} against {reference}");
    }
    assert!(worst <= 1e-9, "largest difference {worst:e}");
}

#[test]
fn the_squared_pattern_lists_every_nonzero_entry_of_the_square() {
    // B = Â² from the dense product against the 28 places listed: nothing outside them.
    let mut r = Draws(3);
    let (s, a, c, l) = coupled_zone(&mut r);
    let m = system_coupled(&s, &a, c, l, s.ei, Harmonic::still(1e3));
    let dense = m * m;
    let rows: Rows<f64> = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let sparse = times_sparse(&rows, &PATTERN, &rows);
    assert_eq!(dense, SMatrix::<f64, 8, 8>::from_fn(|i, j| sparse[i][j]));
    for i in 0..8 {
        for j in 0..8 {
            let listed = SQUARE_PATTERN.contains(&(i, j));
            assert!(
                listed || dense[(i, j)] == 0.0,
                "B[{i},{j}] = {}",
                dense[(i, j)]
            );
            assert!(
                !listed || dense[(i, j)] != 0.0,
                "B[{i},{j}] listed but zero"
            );
        }
    }
    let pattern_nonzero = (0..64).filter(|&k| m[(k % 8, k / 8)] != 0.0).count();
    assert_eq!(pattern_nonzero, PATTERN.len());
}
