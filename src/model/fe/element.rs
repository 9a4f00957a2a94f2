//! One Timoshenko element: shape functions and their integrals by Gauss quadrature.

use crate::model::section::BeamProperties;
use nalgebra::{Matrix4, RowVector4};

/// 5-point Gauss–Legendre on [0, 1]: exact to degree 9 (the mass integrand is degree 6).
const GAUSS: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_095),
    (0.230_765_344_947_158, 0.239_314_335_249_683),
    (0.5, 0.284_444_444_444_444),
    (0.769_234_655_052_842, 0.239_314_335_249_683),
    (0.953_089_922_969_332, 0.118_463_442_528_095),
];

/// Shape functions of deflection and rotation at ξ = x/L for dofs [w1, θ1, w2, θ2], with the
/// shear parameter φ = 12EI/(κGA L²) (φ = 0: Hermite cubics, Euler–Bernoulli).
pub(crate) struct Shape {
    pub w: RowVector4<f64>,
    pub theta: RowVector4<f64>,
    /// dθ/dx.
    pub dtheta: RowVector4<f64>,
    /// dw/dx − θ (constant along the element).
    pub gamma: RowVector4<f64>,
}

pub(crate) fn phi(b: &BeamProperties, l: f64) -> f64 {
    if b.kga.is_finite() {
        12.0 * b.ei / (b.kga * l * l)
    } else {
        0.0
    }
}

pub(crate) fn shape(x: f64, l: f64, p: f64) -> Shape {
    let c = 1.0 / (1.0 + p);
    let (x2, x3) = (x * x, x * x * x);
    let w = RowVector4::new(
        c * (2.0 * x3 - 3.0 * x2 - p * x + 1.0 + p),
        c * l * (x3 - (2.0 + p / 2.0) * x2 + (1.0 + p / 2.0) * x),
        c * (-2.0 * x3 + 3.0 * x2 + p * x),
        c * l * (x3 - (1.0 - p / 2.0) * x2 - (p / 2.0) * x),
    );
    let dw = RowVector4::new(
        c * (6.0 * x2 - 6.0 * x - p) / l,
        c * (3.0 * x2 - (4.0 + p) * x + 1.0 + p / 2.0),
        c * (-6.0 * x2 + 6.0 * x + p) / l,
        c * (3.0 * x2 - (2.0 - p) * x - p / 2.0),
    );
    let theta = RowVector4::new(
        c * 6.0 * (x2 - x) / l,
        c * (3.0 * x2 - (4.0 + p) * x + 1.0 + p),
        -c * 6.0 * (x2 - x) / l,
        c * (3.0 * x2 - (2.0 - p) * x),
    );
    let dtheta = RowVector4::new(
        c * 6.0 * (2.0 * x - 1.0) / (l * l),
        c * (6.0 * x - 4.0 - p) / l,
        -c * 6.0 * (2.0 * x - 1.0) / (l * l),
        c * (6.0 * x - 2.0 + p) / l,
    );
    Shape {
        w,
        theta,
        dtheta,
        gamma: dw - theta,
    }
}

/// Element stiffness and consistent mass matrices.
pub(crate) fn stiffness_mass(b: &BeamProperties, l: f64) -> (Matrix4<f64>, Matrix4<f64>) {
    let p = phi(b, l);
    let (mut k, mut m) = (Matrix4::zeros(), Matrix4::zeros());
    for (x, wgt) in GAUSS {
        let s = shape(x, l, p);
        let dx = wgt * l;
        k += s.dtheta.transpose() * s.dtheta * (b.ei * dx);
        if b.kga.is_finite() {
            k += s.gamma.transpose() * s.gamma * (b.kga * dx);
        }
        m +=
            s.w.transpose() * s.w * (b.rho_a * dx) + s.theta.transpose() * s.theta * (b.rho_i * dx);
    }
    (k, m)
}

/// Consistent gyroscopic matrix of the element in the complex whirl coordinate:
/// ∫ρJ_p θᵀθ dx with ρJ_p = 2ρI (every axisymmetric section), so that the whirl equation is
/// (K − ω²M + γωG)x = 0, γ = ±Ω.
pub(crate) fn gyroscopic(b: &BeamProperties, l: f64) -> Matrix4<f64> {
    let p = phi(b, l);
    let mut g = Matrix4::zeros();
    for (x, wgt) in GAUSS {
        let s = shape(x, l, p);
        g += s.theta.transpose() * s.theta * (2.0 * b.rho_i * wgt * l);
    }
    g
}

/// Consistent contact coupling between a shaft element and the coincident sleeve element, from
/// the energy ½∫ k_w (w_s − w_a)² + k_θ (θ_s − θ_a)² dx: the blocks (ss, sa, aa).
pub(crate) fn contact(
    shaft: &BeamProperties,
    sleeve: &BeamProperties,
    k_w: f64,
    k_theta: f64,
    l: f64,
) -> (Matrix4<f64>, Matrix4<f64>, Matrix4<f64>) {
    let (ps, pa) = (phi(shaft, l), phi(sleeve, l));
    let (mut ss, mut sa, mut aa) = (Matrix4::zeros(), Matrix4::zeros(), Matrix4::zeros());
    for (x, wgt) in GAUSS {
        let (s, a) = (shape(x, l, ps), shape(x, l, pa));
        let dx = wgt * l;
        ss += (s.w.transpose() * s.w * k_w + s.theta.transpose() * s.theta * k_theta) * dx;
        aa += (a.w.transpose() * a.w * k_w + a.theta.transpose() * a.theta * k_theta) * dx;
        sa -= (s.w.transpose() * a.w * k_w + s.theta.transpose() * a.theta * k_theta) * dx;
    }
    (ss, sa, aa)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_functions_interpolate_the_nodal_values() {
        let (l, p) = (0.3, 0.7);
        let a = shape(0.0, l, p);
        let b = shape(1.0, l, p);
        let close = |v: RowVector4<f64>, e: [f64; 4]| (0..4).all(|i| (v[i] - e[i]).abs() < 1e-14);
        assert!(close(a.w, [1.0, 0.0, 0.0, 0.0]) && close(a.theta, [0.0, 1.0, 0.0, 0.0]));
        assert!(close(b.w, [0.0, 0.0, 1.0, 0.0]) && close(b.theta, [0.0, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn euler_bernoulli_limit_gives_the_classical_stiffness() {
        let b = BeamProperties {
            ei: 2.0,
            kga: f64::INFINITY,
            rho_a: 1.0,
            rho_i: 0.0,
        };
        let l = 0.5;
        let (k, m) = stiffness_mass(&b, l);
        let c = b.ei / l.powi(3);
        assert!((k[(0, 0)] - 12.0 * c).abs() < 1e-10 * c);
        assert!((k[(1, 1)] - 4.0 * c * l * l).abs() < 1e-10 * c);
        assert!((m[(0, 0)] - 156.0 * l / 420.0).abs() < 1e-12);
    }

    #[test]
    fn shear_strain_is_constant_and_rigid_motions_cost_no_energy() {
        let b = BeamProperties {
            ei: 3.0,
            kga: 5.0,
            rho_a: 1.0,
            rho_i: 0.1,
        };
        let (k, _) = stiffness_mass(&b, 0.4);
        // Translation [1, 0, 1, 0] and rotation [−l/2, 1, l/2, 1] about the middle.
        for q in [
            nalgebra::Vector4::new(1.0, 0.0, 1.0, 0.0),
            nalgebra::Vector4::new(-0.2, 1.0, 0.2, 1.0),
        ] {
            assert!((k * q).norm() < 1e-12);
        }
        let p = phi(&b, 0.4);
        let g0 = shape(0.1, 0.4, p).gamma;
        let g1 = shape(0.8, 0.4, p).gamma;
        assert!((g0 - g1).norm() < 1e-12);
    }
}

#[cfg(test)]
mod closed_form_stiffness {
    use super::*;

    #[test]
    fn timoshenko_stiffness_matches_the_closed_form() {
        let b = BeamProperties {
            ei: 3.0,
            kga: 50.0,
            rho_a: 1.0,
            rho_i: 0.1,
        };
        let l = 0.4;
        let p = phi(&b, l);
        let (k, _) = stiffness_mass(&b, l);
        let c = b.ei / ((1.0 + p) * l.powi(3));
        let exact = Matrix4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            (4.0 + p) * l * l,
            -6.0 * l,
            (2.0 - p) * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            (2.0 - p) * l * l,
            -6.0 * l,
            (4.0 + p) * l * l,
        ) * c;
        eprintln!("{k}\n{exact}");
        assert!((k - exact).norm() < 1e-10 * exact.norm());
    }
}
