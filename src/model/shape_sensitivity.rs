//! The derivative of a mode's shape at points with respect to the rotor's numbers, by Nelson's
//! method on the dynamic stiffness (Nelson 1976, "Simplified calculation of eigenvector
//! derivatives", AIAA J. 14(9)), so that a fit with shapes needs no mode shape of a perturbed
//! rotor.
//!
//! At a root, K(ω(θ); θ) φ(θ) = 0. Differentiating,
//!
//! K φ' = −(∂K/∂θ + ω' ∂K/∂ω) φ,
//!
//! singular but consistent when ω' = −φᵀ(∂K/∂θ)φ / φᵀ(∂K/∂ω)φ, the frequency derivative taken
//! from the same φ (then the right side is orthogonal to φ to rounding; a derivative from
//! elsewhere, such as `ExactSolver::frequency_derivatives`, agrees to O(h²) but leaves an
//! inconsistency that the dropped equation would carry into φ'). Nelson fixes the component of φ' at φ's
//! largest dof to zero, which leaves a regular, still banded, system; the part of φ' along φ
//! that this choice sets only rescales the mode and drops out of its direction. The deflections
//! at the points are W = A(θ, ω) φ, linear in φ (the element states of `field`), so
//!
//! W' = A φ' + (∂A/∂θ + ω' ∂A/∂ω) φ.
//!
//! ∂K/∂θ and ∂A/∂θ are central differences at fixed ω and fixed φ of rotors meshed alike (as
//! for the frequency rows; one assembly each, no null vector), ∂K/∂ω and ∂A/∂ω central
//! differences in ω.

use super::error::ModelError;
use super::exact::{ExactSolver, Mesh};
use super::point::RotorPoint;
use super::rotor::Rotor;
use super::sensitivity::Alike;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// Relative step in ω for ∂K/∂ω and ∂A/∂ω.
const OMEGA_STEP: f64 = 1e-6;

/// One mode's shape at the points as a unit vector, and its derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSensitivity {
    /// W at the points divided by its Euclidean norm (sign as the null vector falls).
    pub unit: Vec<f64>,
    /// d(unit)/dθ_k: a row per point, a column per parameter (orthogonal to `unit`, and
    /// independent of how the mode is scaled).
    pub derivatives: DMatrix<f64>,
}

impl ExactSolver<'_> {
    /// The shapes at `points` of the modes at `frequencies_hz` (roots of this solver's rotor)
    /// and their derivatives with respect to parameters θ_k
    /// given as rotors at θ_k ± `steps[k]` (`perturbed[k] = (plus, minus)`).
    ///
    /// `Ok(None)` where [`ExactSolver::frequency_derivatives`] gives none (a perturbed rotor
    /// whose zones differ in kind).
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when K(ω) cannot be formed or a point lies in no element;
    /// [`ModelError::BadSetting`] for a point off its body.
    pub fn shape_derivatives(
        &self,
        frequencies_hz: &[f64],
        perturbed: &[(&Rotor, &Rotor)],
        steps: &[f64],
        points: &[RotorPoint],
    ) -> Result<Option<Vec<ShapeSensitivity>>, ModelError> {
        if frequencies_hz.is_empty() {
            return Ok(Some(Vec::new()));
        }
        let top = 2.0 * PI * frequencies_hz.iter().copied().fold(0.0, f64::max) * 1.01;
        let Some(alike) = self.alike(perturbed, top) else {
            return Ok(None);
        };
        // One task per mode: a fit's other starts keep the cores busy, and when the last start
        // runs alone its modes share them (the same numbers on any number of threads).
        use rayon::prelude::*;
        frequencies_hz
            .par_iter()
            .map(|f| self.shape_derivative(&alike, *f, steps, points))
            .collect::<Result<Vec<_>, _>>()
            .map(Some)
    }

    /// [`ExactSolver::shape_derivatives`] for one mode.
    fn shape_derivative(
        &self,
        alike: &Alike,
        frequency_hz: f64,
        steps: &[f64],
        points: &[RotorPoint],
    ) -> Result<ShapeSensitivity, ModelError> {
        let mesh = &alike.mesh;
        let w = 2.0 * PI * frequency_hz;
        let here = self.stretch_matrices(mesh, self.harmonic(w), w, |_| None)?;
        let k0 = self.stiffness_with(mesh, w, &here)?;
        let phi = Self::null_vector_of(k0.clone())?;
        let phi_s = phi.as_slice();
        let at = |s: &ExactSolver, m: &Mesh, omega: f64, u: &DVector<f64>| {
            s.deflections_with(m, omega, u, points)
        };
        let big_w = at(self, mesh, w, &phi)?;
        // ∂K/∂ω φ and ∂A/∂ω φ.
        let dw = OMEGA_STEP * w;
        let kw = difference(
            &self.stiffness(mesh, w + dw)?.mul_vec(phi_s),
            &self.stiffness(mesh, w - dw)?.mul_vec(phi_s),
            2.0 * dw,
        );
        let aw = difference(
            &at(self, mesh, w + dw, &phi)?,
            &at(self, mesh, w - dw, &phi)?,
            2.0 * dw,
        );
        // Nelson: φ' with its component at φ's largest dof held at zero.
        let pin = phi.iamax();
        let mut pinned = k0;
        pinned.pin(pin);
        let factors = pinned.ldlt();
        let n = big_w.len();
        let mut d_w = DMatrix::zeros(n, steps.len());
        for (k, ((p, q), (mp, mq))) in alike.others.iter().zip(&alike.meshes).enumerate() {
            let kp = p.stiffness_with(mp, w, &self.stretches_like(mesh, &here, p, mp, w)?)?;
            let kq = q.stiffness_with(mq, w, &self.stretches_like(mesh, &here, q, mq, w)?)?;
            let kk = difference(&kp.mul_vec(phi_s), &kq.mul_vec(phi_s), 2.0 * steps[k]);
            let w_k = -dot(phi_s, &kk) / dot(phi_s, &kw);
            let mut rhs: Vec<f64> = kk.iter().zip(&kw).map(|(a, b)| -(a + w_k * b)).collect();
            rhs[pin] = 0.0;
            factors.solve(&mut rhs);
            let ak = difference(&at(p, mp, w, &phi)?, &at(q, mq, w, &phi)?, 2.0 * steps[k]);
            let a_dphi = at(self, mesh, w, &DVector::from_vec(rhs))?;
            for i in 0..n {
                d_w[(i, k)] = a_dphi[i] + ak[i] + w_k * aw[i];
            }
        }
        Ok(unit_and_derivative(&big_w, &d_w))
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// (a − b) / h, entry by entry.
fn difference(a: &[f64], b: &[f64], h: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| (x - y) / h).collect()
}

/// u = W/|W| and du = (I − u uᵀ) dW / |W|.
fn unit_and_derivative(big_w: &[f64], d_w: &DMatrix<f64>) -> ShapeSensitivity {
    let norm = big_w.iter().map(|x| x * x).sum::<f64>().sqrt();
    let unit: Vec<f64> = big_w.iter().map(|x| x / norm).collect();
    let u = DVector::from_column_slice(&unit);
    let mut derivatives = d_w / norm;
    for mut c in derivatives.column_iter_mut() {
        let along = u.dot(&c);
        c -= &u * along;
    }
    ShapeSensitivity { unit, derivatives }
}
