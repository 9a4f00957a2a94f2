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
use super::field::ElementStiffness;
use super::point::RotorPoint;
use super::rotor::Rotor;
use super::sensitivity::{scaled, Alike, OMEGA_STEP};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// One mode's shape at the points as a unit vector, and its derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSensitivity {
    /// W at the points divided by its Euclidean norm (sign as the null vector falls).
    pub unit: Vec<f64>,
    /// d(unit)/dθ_k: a row per point, a column per parameter (orthogonal to `unit`, and
    /// independent of how the mode is scaled).
    pub derivatives: DMatrix<f64>,
}

/// The frequency derivatives of every mode, and the shape derivatives of the modes asked
/// for (`None` for the others), from [`ExactSolver::frequency_and_shape_derivatives`].
pub type Derivatives = (DMatrix<f64>, Vec<Option<ShapeSensitivity>>);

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
        let all = vec![true; frequencies_hz.len()];
        Ok(self
            .frequency_and_shape_derivatives(frequencies_hz, &all, perturbed, steps, points)?
            .map(|(_, shapes)| shapes.into_iter().flatten().collect()))
    }

    /// [`ExactSolver::frequency_derivatives`] of every mode at `frequencies_hz` (the same
    /// numbers) and, for the modes marked in `shaped`, [`ExactSolver::shape_derivatives`]
    /// on the same mesh (planned for the highest of `frequencies_hz`): a shaped mode's
    /// dynamic stiffnesses at ω ± δω and of the perturbed rotors are assembled once for both.
    ///
    /// # Errors
    /// As [`ExactSolver::shape_derivatives`].
    pub fn frequency_and_shape_derivatives(
        &self,
        frequencies_hz: &[f64],
        shaped: &[bool],
        perturbed: &[(&Rotor, &Rotor)],
        steps: &[f64],
        points: &[RotorPoint],
    ) -> Result<Option<Derivatives>, ModelError> {
        let m = frequencies_hz.len();
        if m == 0 {
            return Ok(Some((DMatrix::zeros(0, perturbed.len()), Vec::new())));
        }
        let top = 2.0 * PI * frequencies_hz.iter().copied().fold(0.0, f64::max) * 1.01;
        let Some(alike) = self.alike(perturbed, top) else {
            return Ok(None);
        };
        let touched: Vec<Vec<bool>> = alike
            .others
            .iter()
            .zip(&alike.meshes)
            .map(|((p, q), (mp, mq))| touched_points(p, mp, q, mq, points))
            .collect();
        // One task per mode: a fit's other starts keep the cores busy, and when the last start
        // runs alone its modes share them (the same numbers on any number of threads).
        use rayon::prelude::*;
        let rows = frequencies_hz
            .par_iter()
            .zip(shaped)
            .map(|(f, with_shape)| {
                if *with_shape {
                    self.shape_derivative(&alike, *f, steps, points, &touched)
                        .map(|(row, s)| (row, Some(s)))
                } else {
                    self.frequency_row(&alike, *f, steps).map(|row| (row, None))
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let d = DMatrix::from_fn(m, perturbed.len(), |i, k| rows[i].0[k]);
        Ok(Some((d, rows.into_iter().map(|(_, s)| s).collect())))
    }

    /// One mode of [`ExactSolver::frequency_and_shape_derivatives`]: its frequency row (as
    /// [`ExactSolver::frequency_row`], the same numbers) and its shape derivatives;
    /// `touched[k][i]`: whether parameter k can change W at point i at fixed φ.
    fn shape_derivative(
        &self,
        alike: &Alike,
        frequency_hz: f64,
        steps: &[f64],
        points: &[RotorPoint],
        touched: &[Vec<bool>],
    ) -> Result<(Vec<f64>, ShapeSensitivity), ModelError> {
        let mesh = &alike.mesh;
        let w = 2.0 * PI * frequency_hz;
        let here = self.stretch_matrices(mesh, self.harmonic(w), w, |_| None)?;
        let k0 = self.stiffness_with(mesh, w, &here)?;
        let phi = Self::null_vector_of(k0.clone())?;
        let phi_s = phi.as_slice();
        let InOmega {
            kw,
            aw,
            d_omega,
            log_ref,
        } = self.in_omega(mesh, w, &phi, points)?;
        // Nelson: φ' with its component at φ's largest dof held at zero.
        let pin = phi.iamax();
        let mut pinned = k0;
        pinned.pin(pin);
        let factors = pinned.ldlt();
        let mut row = Vec::with_capacity(steps.len());
        let mut d_phis = Vec::with_capacity(steps.len());
        let mut aks = Vec::with_capacity(steps.len());
        let mut w_ks = Vec::with_capacity(steps.len());
        for (k, ((p, q), (mp, mq))) in alike.others.iter().zip(&alike.meshes).enumerate() {
            let (sp, sq) = (
                self.stretches_like(mesh, &here, p, mp, w)?,
                self.stretches_like(mesh, &here, q, mq, w)?,
            );
            let (kp, kq) = (p.stiffness_with(mp, w, &sp)?, q.stiffness_with(mq, w, &sq)?);
            let kk = difference(&kp.mul_vec(phi_s), &kq.mul_vec(phi_s), 2.0 * steps[k]);
            let d_theta = (scaled(Self::factor_of(kp), log_ref)
                - scaled(Self::factor_of(kq), log_ref))
                / (2.0 * steps[k]);
            row.push(-d_theta / d_omega / (2.0 * PI));
            let w_k = -dot(phi_s, &kk) / dot(phi_s, &kw);
            let mut rhs: Vec<f64> = kk.iter().zip(&kw).map(|(a, b)| -(a + w_k * b)).collect();
            rhs[pin] = 0.0;
            factors.solve(&mut rhs);
            d_phis.push(DVector::from_vec(rhs));
            // Points in stretches the parameter leaves alone have ∂A/∂θ φ = 0 exactly.
            let wanted = Some(touched[k].as_slice());
            aks.push(difference(
                &deflection(p, mp, w, &phi, points, wanted, &sp)?,
                &deflection(q, mq, w, &phi, points, wanted, &sq)?,
                2.0 * steps[k],
            ));
            w_ks.push(w_k);
        }
        // W = Aφ and A φ'_k with one set of the stretches' exponentials.
        let mut vectors: Vec<&DVector<f64>> = vec![&phi];
        vectors.extend(d_phis.iter());
        let at_w = self.deflections_each(mesh, w, &vectors, points, None, Some(&here))?;
        let big_w = &at_w[0];
        let n = big_w.len();
        let d_w = DMatrix::from_fn(n, steps.len(), |i, k| {
            at_w[k + 1][i] + aks[k][i] + w_ks[k] * aw[i]
        });
        Ok((row, unit_and_derivative(big_w, &d_w)))
    }
}

/// The terms in ω of one mode's derivatives ([`ExactSolver::in_omega`]).
struct InOmega {
    /// ∂K/∂ω φ.
    kw: Vec<f64>,
    /// ∂A/∂ω φ at the points.
    aw: Vec<f64>,
    /// ∂D/∂ω, D = det K scaled by exp(−`log_ref`).
    d_omega: f64,
    /// ln |det K(ω + δω)|, the scale of every determinant of the frequency row.
    log_ref: f64,
}

impl ExactSolver<'_> {
    /// ∂K/∂ω φ and ∂A/∂ω φ by central differences in ω at the root `w` with shape `phi`, and
    /// ∂D/∂ω from the same two matrices, factorised (as [`ExactSolver::frequency_row`]).
    fn in_omega(
        &self,
        mesh: &Mesh,
        w: f64,
        phi: &DVector<f64>,
        points: &[RotorPoint],
    ) -> Result<InOmega, ModelError> {
        let phi_s = phi.as_slice();
        let dw = OMEGA_STEP * w;
        let stretches_at =
            |omega: f64| self.stretch_matrices(mesh, self.harmonic(omega), omega, |_| None);
        let (s_up, s_dn) = (stretches_at(w + dw)?, stretches_at(w - dw)?);
        let k_up = self.stiffness_with(mesh, w + dw, &s_up)?;
        let k_dn = self.stiffness_with(mesh, w - dw, &s_dn)?;
        let kw = difference(&k_up.mul_vec(phi_s), &k_dn.mul_vec(phi_s), 2.0 * dw);
        let up = Self::factor_of(k_up);
        let log_ref = up.log_abs_det;
        let d_omega = (up.sign - scaled(Self::factor_of(k_dn), log_ref)) / (2.0 * dw);
        let aw = difference(
            &deflection(self, mesh, w + dw, phi, points, None, &s_up)?,
            &deflection(self, mesh, w - dw, phi, points, None, &s_dn)?,
            2.0 * dw,
        );
        Ok(InOmega {
            kw,
            aw,
            d_omega,
            log_ref,
        })
    }
}

/// W at `points` of the dof vector `phi` of `s` meshed as `m`, at `omega`, with the stretch
/// stiffnesses `known` there ([`ExactSolver::deflections_each`]).
fn deflection(
    s: &ExactSolver,
    m: &Mesh,
    omega: f64,
    phi: &DVector<f64>,
    points: &[RotorPoint],
    wanted: Option<&[bool]>,
    known: &[Option<ElementStiffness<f64>>],
) -> Result<Vec<f64>, ModelError> {
    s.deflections_each(m, omega, &[phi], points, wanted, Some(known))
        .map(|mut v| v.pop().unwrap_or_default())
}

/// Whether W at each point, for a fixed dof vector, can differ between the rotors `p` and
/// `q` (meshed alike as `mp`, `mq`): it cannot where the point lies on the same carrier in
/// both and every stretch that could hold it is the same stretch of the same zone in both
/// (then both evaluate the same numbers and their difference is exactly 0).
fn touched_points(
    p: &ExactSolver,
    mp: &Mesh,
    q: &ExactSolver,
    mq: &Mesh,
    points: &[RotorPoint],
) -> Vec<bool> {
    points
        .iter()
        .map(|pt| {
            let (sp, sq) = (p.rotor().snap(pt), q.rotor().snap(pt));
            let same_place = sp == sq
                && p.rotor().locate(pt).ok() == q.rotor().locate(pt).ok()
                && p.harmonic(1.0) == q.harmonic(1.0)
                && mp.elements.len() == mq.elements.len();
            !same_place
                || mp.elements.iter().zip(&mq.elements).any(|(a, b)| {
                    let holds = |x: f64| x >= a.x0_m && x <= a.x0_m + a.length_m;
                    let alike = a.x0_m == b.x0_m
                        && a.length_m == b.length_m
                        && a.zone == b.zone
                        && a.dofs == b.dofs
                        && p.zones()[a.zone] == q.zones()[b.zone];
                    holds(sp.x_m) && !alike
                })
        })
        .collect()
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
