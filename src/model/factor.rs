//! The LDLᵀ of K(ω) reduced to what the root search needs: the negative-pivot count J(ω)
//! (Sylvester's law of inertia) and ln|det K(ω)| with its sign.

use super::band::SymmetricBand;
use super::error::ModelError;
use super::exact::ExactSolver;
use super::field::{ElementStiffness, Inertia};
use super::mesh::Mesh;

/// LDLᵀ summary of K(ω).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Factor {
    pub negatives: usize,
    pub log_abs_det: f64,
    pub sign: f64,
}

impl ExactSolver<'_> {
    /// Negative-pivot count and log-determinant of K(ω), by banded LDLᵀ without pivoting
    /// (Sylvester's law of inertia makes the pivot signs the eigenvalue signs).
    pub(crate) fn factor(&self, mesh: &Mesh, omega: f64) -> Result<Factor, ModelError> {
        let a = self.stiffness(mesh, omega)?;
        Ok(Self::factor_of(a))
    }

    /// As [`ExactSolver::factor`], with the stretch stiffnesses given (at `omega`).
    pub(crate) fn factor_with(
        &self,
        mesh: &Mesh,
        omega: f64,
        stiffness: &[Option<ElementStiffness<f64>>],
    ) -> Result<Factor, ModelError> {
        Ok(Self::factor_of(
            self.stiffness_with(mesh, omega, stiffness)?,
        ))
    }

    /// K(ω) from the stretch stiffnesses at `omega` (see [`ExactSolver::stretch_matrices`]).
    pub(crate) fn stiffness_with(
        &self,
        mesh: &Mesh,
        omega: f64,
        stiffness: &[Option<ElementStiffness<f64>>],
    ) -> Result<SymmetricBand<f64>, ModelError> {
        let h = self.harmonic(omega);
        self.scatter(mesh, stiffness, |t| {
            let (m, d) = h.point(t.mass, t.inertia, t.polar);
            (t.k_w + m, t.k_theta + d)
        })
    }

    /// J(ω) on `mesh`: the negative pivots of K(ω) alone (what bisection needs; no logarithm
    /// per pivot, which was a tenth of a long rotor's root search).
    pub(crate) fn negatives(&self, mesh: &Mesh, omega: f64) -> Result<usize, ModelError> {
        let mut a = self.stiffness(mesh, omega)?;
        let mut negatives = 0;
        a.eliminate(|d| negatives += usize::from(d < 0.0));
        Ok(negatives)
    }

    pub(crate) fn factor_of(mut a: SymmetricBand<f64>) -> Factor {
        let mut f = Factor {
            negatives: 0,
            log_abs_det: 0.0,
            sign: 1.0,
        };
        // ln|det| = ln m + e ln 2 with the product of the |pivots| kept as m · 2^e, m in [1, 2):
        // one logarithm per factorisation instead of one per pivot (a tenth of a long rotor's
        // root search). Pivots whose product with m leaves the normal range (a nudged zero, a
        // NaN) are taken by their own logarithm, as before.
        let (mut mantissa, mut exponent) = (1.0f64, 0i64);
        a.eliminate(|d| {
            if d < 0.0 {
                f.negatives += 1;
                f.sign = -f.sign;
            }
            let x = mantissa * d.abs();
            if x.is_normal() {
                let bits = x.to_bits();
                exponent += ((bits >> 52) & 0x7ff) as i64 - 1023;
                mantissa = f64::from_bits((bits & !(0x7ff << 52)) | (1023 << 52));
            } else {
                f.log_abs_det += d.abs().ln();
            }
        });
        f.log_abs_det += mantissa.ln() + exponent as f64 * std::f64::consts::LN_2;
        f
    }
}
