//! The analytic shape derivatives the identification's Jacobian uses (Nelson's method on K(ω),
//! `ExactSolver::shape_derivatives`) against central differences of whole mode shapes: each
//! neighbour rotor solved afresh (its own roots, its own mesh and null vector), the unit shape
//! at the points differenced (Richardson-extrapolated, error O(h⁴)). They agree to 1e-6 of
//! the mode's largest shape derivative for every free parameter of the exciter's
//! identification and each of its first five modes (the analytic side's own differences of K,
//! step 1e-4, err by about 1e-8).
mod common;
use rotormodal::model::{ExactSolver, Rotor, RotorPoint, RotorSpec, SearchLimit};

use common::EXCITER_FREE as FREE;
const MODES: usize = 5;
const H: f64 = 1e-4;

fn exciter() -> RotorSpec {
    let text = std::fs::read_to_string(common::repo("models/exciter.toml")).unwrap();
    RotorSpec::from_toml_str(&text, "exciter").unwrap()
}

/// The exciter with ln(parameter k) moved by `t`.
fn moved(k: usize, t: f64) -> Rotor {
    let mut spec = exciter();
    let v = spec.get(FREE[k]).unwrap().unwrap();
    spec.set_number(FREE[k], v * t.exp()).unwrap();
    spec.build().unwrap()
}

fn frequencies(r: &Rotor) -> Vec<f64> {
    ExactSolver::new(r)
        .natural_frequencies(SearchLimit::Count {
            count: MODES,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz
}

/// Mode j's shape at the points as a unit vector with the sign of `like`.
fn unit_shape(r: &Rotor, f: f64, points: &[RotorPoint], like: &[f64]) -> Vec<f64> {
    let w = ExactSolver::new(r).deflections_at(f, points).unwrap();
    let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
    let dot: f64 = w.iter().zip(like).map(|(a, b)| a * b).sum();
    let s = dot.signum() / n;
    w.iter().map(|x| x * s).collect()
}

/// The campaign's three points (two in single zones, one under the armature), one more under
/// the armature, one on it, and one on the boundary where the armature begins.
fn points() -> Vec<RotorPoint> {
    vec![
        RotorPoint::shaft(0.02),
        RotorPoint::shaft(1.57),
        RotorPoint::shaft(3.12),
        RotorPoint::shaft(0.9),
        RotorPoint::sleeve("armature", 1.57),
        RotorPoint::shaft(0.8495),
    ]
}

#[test]
fn shape_derivatives_by_nelsons_method_match_central_differences_of_whole_mode_shapes() {
    let points = points();
    let base = exciter().build().unwrap();
    let f0 = frequencies(&base);
    let solver = ExactSolver::new(&base);
    let plus_minus: Vec<(Rotor, Rotor)> = (0..FREE.len())
        .map(|k| (moved(k, H), moved(k, -H)))
        .collect();
    let pairs: Vec<(&Rotor, &Rotor)> = plus_minus.iter().map(|(a, b)| (a, b)).collect();
    let steps = vec![H; FREE.len()];
    let sens = solver
        .shape_derivatives(&f0, &pairs, &steps, &points)
        .unwrap()
        .expect("the exciter's parameters keep its zones");
    let mut worst: f64 = 0.0;
    for (j, s) in sens.iter().enumerate() {
        let fd: Vec<Vec<f64>> = (0..FREE.len())
            .map(|k| central_difference(k, j, &points, &s.unit))
            .collect();
        // The size of this mode's shape sensitivity: its largest column.
        let size = fd
            .iter()
            .map(|c| c.iter().map(|x| x * x).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        for (k, c) in fd.iter().enumerate() {
            let err = c
                .iter()
                .enumerate()
                .map(|(i, x)| (x - s.derivatives[(i, k)]).abs())
                .fold(0.0, f64::max)
                / size;
            eprintln!("mode {} {}: {err:.1e}", j + 1, FREE[k]);
            assert!(
                err < 1e-6,
                "mode {} ({:.3} Hz), {}: analytic {:?} against central differences {c:?} (error {err:.2e} of the mode's largest derivative {size:.3e})",
                j + 1,
                f0[j],
                FREE[k],
                s.derivatives.column(k).iter().collect::<Vec<_>>()
            );
            worst = worst.max(err);
        }
    }
    eprintln!("largest difference {worst:.2e} of a mode's largest derivative");
}

/// d(unit shape of mode j)/d ln θ_k by central differences of whole solutions, Richardson-
/// extrapolated from steps 2h and h (error O(h⁴); h = 1e-3, so that the shapes' rounding,
/// ~1e-12, costs no more than 1e-9 of the derivative).
fn central_difference(k: usize, j: usize, points: &[RotorPoint], like: &[f64]) -> Vec<f64> {
    let at = |t: f64| {
        let r = moved(k, t);
        let f = frequencies(&r)[j];
        unit_shape(&r, f, points, like)
    };
    let h = 1e-3;
    let d = |h: f64| -> Vec<f64> {
        let (up, dn) = (at(h), at(-h));
        up.iter()
            .zip(&dn)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect()
    };
    let (wide, narrow) = (d(2.0 * h), d(h));
    narrow
        .iter()
        .zip(&wide)
        .map(|(n, w)| (4.0 * n - w) / 3.0)
        .collect()
}

/// The identification's Jacobian takes the frequency rows and the shape derivatives of the
/// paired modes from one pass (`ExactSolver::frequency_and_shape_derivatives`, which assembles
/// each shaped mode's K(ω ± δω) and perturbed-rotor K(ω) once for both, and reuses their
/// stretch stiffnesses for the deflections). Its frequency rows must be
/// `ExactSolver::frequency_derivatives`' numbers bit for bit (the same matrices, the same
/// factorisations), whichever modes carry shapes, and its shape derivatives those of
/// `ExactSolver::shape_derivatives` on the same mesh (the points a parameter leaves alone give
/// an exact zero either way); the test above checks their accuracy against whole solutions.
#[test]
fn one_pass_gives_the_frequency_rows_and_the_shape_derivatives_bit_for_bit() {
    let points = points();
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
