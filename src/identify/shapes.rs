//! Shape residuals for [`Objective::FrequencyShape`](super::Objective::FrequencyShape): the
//! measured shape at the points against the paired model mode's, both as real unit vectors,
//! so that a component off by 0.01 of the shape's norm weighs as a frequency off by 1 % (times
//! the weight).
//!
//! The measured complex shape is turned real along its principal direction (the phase θ that
//! maximises Σ Re(e^{−iθ}φ_k)², θ = ½ arg Σ φ_k²), which for a lightly damped, normal mode
//! loses nothing (MPC ≈ 1). The model shape's sign follows the measured one. The residual
//! vector's squared norm is 2(1 − cos α), α the angle between the two: for small misfit it is
//! (1 − MAC) to first order, but unlike 1 − MAC it is linear in the shape error, so its
//! Jacobian is not zero at a perfect fit (a least-squares fit and a Fisher information need
//! that).

use nalgebra::DMatrix;
use num_complex::Complex64;

/// The measured shape as a real unit vector (principal direction of its components).
pub fn measured_unit(shape: &[Complex64]) -> Vec<f64> {
    let s: Complex64 = shape.iter().map(|c| c * c).sum();
    let rot = Complex64::from_polar(1.0, -0.5 * s.arg());
    unit(&shape.iter().map(|c| (c * rot).re).collect::<Vec<_>>())
}

/// `w` scaled to unit norm (zero stays zero).
fn unit(w: &[f64]) -> Vec<f64> {
    let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n > 0.0 {
        w.iter().map(|x| x / n).collect()
    } else {
        w.to_vec()
    }
}

/// weight · (model − measured) of the two unit shapes, the model's sign turned to the
/// measured one's.
pub(crate) fn residual_rows(measured_unit: &[f64], model_w: &[f64], weight: f64) -> Vec<f64> {
    let m = unit(model_w);
    let dot: f64 = m.iter().zip(measured_unit).map(|(a, b)| a * b).sum();
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    m.iter()
        .zip(measured_unit)
        .map(|(a, b)| weight * (sign * a - b))
        .collect()
}

/// d(residual_rows)/dθ for a model shape given as a unit vector and its derivatives (a row
/// per point, a column per parameter): weight · sign · d(unit).
pub(crate) fn residual_derivative(
    measured_unit: &[f64],
    model_unit: &[f64],
    derivatives: &DMatrix<f64>,
    weight: f64,
) -> DMatrix<f64> {
    let dot: f64 = model_unit
        .iter()
        .zip(measured_unit)
        .map(|(a, b)| a * b)
        .sum();
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    derivatives * (weight * sign)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_measured_shape_with_any_complex_scale_matches_its_real_mode_exactly() {
        let w = [0.3, -1.0, 0.55, 0.1];
        let c: Vec<Complex64> = w
            .iter()
            .map(|x| Complex64::from_polar(2.7, 2.4) * x)
            .collect();
        let r = residual_rows(&measured_unit(&c), &w.map(|x| -4.0 * x), 1.0);
        assert!(r.iter().all(|x| x.abs() < 1e-14), "{r:?}");
    }

    #[test]
    fn the_residuals_squared_norm_is_two_minus_twice_the_cosine() {
        let a = [1.0, 0.0, 0.0];
        let b = [0.8, 0.6, 0.0];
        let r = residual_rows(&a, &b, 1.0);
        let n2: f64 = r.iter().map(|x| x * x).sum();
        assert!((n2 - 2.0 * (1.0 - 0.8)).abs() < 1e-15);
    }
}
