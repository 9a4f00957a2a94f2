//! Roots tracked from a nearby rotor, and their derivatives with respect to the rotor's numbers.
//!
//! Both serve iterative fits (identification), where the same rotor is solved hundreds of times
//! with slightly different numbers:
//!
//! * [`ExactSolver::natural_frequencies_near`] polishes each root inside a narrow bracket around
//!   a guess (the previous iterate's root, extrapolated) and uses the Wittrick–Williams count
//!   only to certify that every bracket holds exactly one root and that no root lies between
//!   them: the answer is the one the full search gives, at a fraction of the factorisations.
//! * [`ExactSolver::frequency_derivatives`] gives dω/dθ at each root by the implicit function
//!   theorem on the determinant D(ω, θ) = det K(ω; θ) of the dynamic stiffness meshed alike for
//!   every θ: dω/dθ = −(∂D/∂θ)/(∂D/∂ω), both partial derivatives by central differences of D at
//!   fixed ω (one factorisation each, no root set solved).

use super::error::ModelError;
use super::exact::{ExactSolver, Factor, Mesh};
use super::field::ElementStiffness;
use super::roots::brent;
use super::rotor::Rotor;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Relative half-width of the widest bracket around a guess.
const WIDEST_BRACKET: f64 = 0.5;

/// A guess of one root: where it should be and how far off that may be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootGuess {
    /// The root's frequency, Hz (a previous solution near the new one).
    pub frequency_hz: f64,
    /// Relative half-width of the first bracket tried (widened by 8× until it certifies, up
    /// to 0.5; clamped to at least 1e-9).
    pub relative_width: f64,
}

/// Relative step in ω for ∂D/∂ω.
pub(crate) const OMEGA_STEP: f64 = 1e-6;

impl ExactSolver<'_> {
    /// The flexible natural frequencies next to `guesses` (ascending, one guess per mode,
    /// the i-th guess for the i-th flexible mode), certified: the i-th root is polished in a
    /// bracket whose Wittrick–Williams counts say it holds the i-th root and no other (the
    /// bracket is widened from the guess and then halved on the count until it does).
    /// `Ok(None)` when the guesses are too far off, or two roots coincide (then use
    /// [`ExactSolver::natural_frequencies`]).
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when K(ω) cannot be formed or a root cannot be polished.
    pub fn natural_frequencies_near(
        &self,
        guesses: &[RootGuess],
    ) -> Result<Option<Vec<f64>>, ModelError> {
        let n = guesses.len();
        if n == 0 {
            return Ok(Some(Vec::new()));
        }
        let g: Vec<f64> = guesses.iter().map(|x| 2.0 * PI * x.frequency_hz).collect();
        if !g.iter().all(|w| w.is_finite() && *w > 0.0) || g.windows(2).any(|w| w[1] <= w[0]) {
            return Ok(None);
        }
        let top = g[n - 1] * (1.0 + WIDEST_BRACKET);
        let mesh = self.mesh(top);
        let r = self.rigid_body_modes();
        // Each root is bracketed and polished on its own counts, so the modes run in parallel
        // (the same numbers on any number of threads); the first mode in order that fails or
        // cannot be certified decides, as a loop over the modes would.
        use rayon::prelude::*;
        let each: Vec<Result<Option<f64>, ModelError>> = (0..n)
            .into_par_iter()
            .map(|i| self.root_near(&mesh, g[i], guesses[i].relative_width, r + i, top))
            .collect();
        let mut roots = Vec::with_capacity(n);
        for root in each {
            match root? {
                Some(f) => roots.push(f),
                None => return Ok(None),
            }
        }
        Ok(Some(roots))
    }

    /// One root of [`ExactSolver::natural_frequencies_near`]: the one with `want` roots
    /// (rigid-body modes included) below it, next to the guess `g0` (rad/s) with the first
    /// bracket's relative half-width `width`, below `top`; Hz, or `Ok(None)` where it cannot be
    /// certified.
    fn root_near(
        &self,
        mesh: &Mesh,
        g0: f64,
        width: f64,
        want: usize,
        top: f64,
    ) -> Result<Option<f64>, ModelError> {
        // A bracket [lo, hi] with J(lo) = want and J(hi) = want + 1 holds this root and
        // nothing else.
        let first = width.clamp(1e-9, WIDEST_BRACKET);
        let (mut dl, mut du) = (first, first);
        let mut lo = g0 * (1.0 - dl);
        let mut hi = (g0 * (1.0 + du)).min(top);
        let mut fl = self.factor(mesh, lo)?;
        let mut fh = self.factor(mesh, hi)?;
        let mut widenings = 0;
        while fl.negatives > want || fh.negatives <= want {
            widenings += 1;
            if widenings > 8 {
                return Ok(None);
            }
            if fl.negatives > want {
                dl = (dl * 8.0).min(0.999);
                lo = g0 * (1.0 - dl);
                fl = self.factor(mesh, lo)?;
            }
            if fh.negatives <= want {
                if hi >= top {
                    return Ok(None);
                }
                du *= 8.0;
                hi = (g0 * (1.0 + du)).min(top);
                fh = self.factor(mesh, hi)?;
            }
        }
        // Bisection on the count until the bracket holds root i alone.
        let mut halvings = 0;
        while fl.negatives != want || fh.negatives != want + 1 {
            halvings += 1;
            if halvings > 60 || hi - lo <= 1e-13 * hi {
                // A repeated root: the full search reports multiplicities.
                return Ok(None);
            }
            let m = 0.5 * (lo + hi);
            let fm = self.factor(mesh, m)?;
            if fm.negatives <= want {
                lo = m;
                fl = fm;
            } else {
                hi = m;
                fh = fm;
            }
        }
        let log_ref = fl.log_abs_det;
        let f = |w: f64| self.scaled_det(mesh, w, log_ref);
        let fa = fl.sign;
        let fb = fh.sign * (fh.log_abs_det - log_ref).clamp(-700.0, 700.0).exp();
        let w = brent(lo, hi, fa, fb, &f).map_err(|e| {
            e.into_model(|| {
                format!(
                    "root polishing in {:.6} to {:.6} Hz failed",
                    lo / (2.0 * PI),
                    hi / (2.0 * PI)
                )
            })
        })?;
        Ok(Some(w / (2.0 * PI)))
    }

    /// dω/dθ (Hz per unit of θ) at each of `frequencies_hz` (roots of this solver's rotor),
    /// for parameters θ_k given as rotors at θ_k ± `steps[k]` (`perturbed[k] = (plus, minus)`).
    ///
    /// Every rotor is meshed with this rotor's stretches, so that the determinants compare
    /// like with like; `Ok(None)` when a perturbed rotor's zones differ in kind (a parameter
    /// that moves a boundary across another), where the derivative must be found otherwise.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when K(ω) cannot be formed.
    pub fn frequency_derivatives(
        &self,
        frequencies_hz: &[f64],
        perturbed: &[(&Rotor, &Rotor)],
        steps: &[f64],
    ) -> Result<Option<DMatrix<f64>>, ModelError> {
        let m = frequencies_hz.len();
        let mut out = DMatrix::zeros(m, perturbed.len());
        if m == 0 {
            return Ok(Some(out));
        }
        let top = 2.0 * PI * frequencies_hz.iter().copied().fold(0.0, f64::max) * 1.01;
        let Some(alike) = self.alike(perturbed, top) else {
            return Ok(None);
        };
        // One task per root (see `shape_derivatives`).
        use rayon::prelude::*;
        let rows = frequencies_hz
            .par_iter()
            .map(|f| self.frequency_row(&alike, *f, steps))
            .collect::<Result<Vec<_>, _>>()?;
        for (i, row) in rows.iter().enumerate() {
            for (k, x) in row.iter().enumerate() {
                out[(i, k)] = *x;
            }
        }
        Ok(Some(out))
    }
}

impl ExactSolver<'_> {
    /// One row of [`ExactSolver::frequency_derivatives`]: dω/dθ_k (Hz per unit of θ_k) at the
    /// root `frequency_hz`, on the rotors meshed alike.
    pub(crate) fn frequency_row(
        &self,
        alike: &Alike,
        frequency_hz: f64,
        steps: &[f64],
    ) -> Result<Vec<f64>, ModelError> {
        let mesh = &alike.mesh;
        let w = 2.0 * PI * frequency_hz;
        let dw = OMEGA_STEP * w;
        let up = self.factor(mesh, w + dw)?;
        let log_ref = up.log_abs_det;
        let d_omega = (up.sign - self.scaled_det(mesh, w - dw, log_ref)?) / (2.0 * dw);
        let here = self.stretch_matrices(mesh, self.harmonic(w), w, |_| None)?;
        let det_of = |s: &ExactSolver, m: &Mesh| -> Result<f64, ModelError> {
            let mats = self.stretches_like(mesh, &here, s, m, w)?;
            Ok(scaled(s.factor_with(m, w, &mats)?, log_ref))
        };
        alike
            .others
            .iter()
            .zip(&alike.meshes)
            .zip(steps)
            .map(|(((p, q), (mp, mq)), h)| {
                let d_theta = (det_of(p, mp)? - det_of(q, mq)?) / (2.0 * h);
                Ok(-d_theta / d_omega / (2.0 * PI))
            })
            .collect()
    }
}

/// det K scaled by exp(−`log_ref`), from its factorisation (as [`ExactSolver::scaled_det`]).
pub(crate) fn scaled(x: Factor, log_ref: f64) -> f64 {
    x.sign * (x.log_abs_det - log_ref).clamp(-700.0, 700.0).exp()
}

/// Rotors meshed like one: its mesh, the others' solvers and meshes (same dofs).
pub(crate) struct Alike<'r> {
    pub mesh: Mesh,
    pub others: Vec<(ExactSolver<'r>, ExactSolver<'r>)>,
    pub meshes: Vec<(Mesh, Mesh)>,
}

impl ExactSolver<'_> {
    /// This rotor meshed for frequencies up to `top` (rad/s), and each pair of `perturbed`
    /// rotors meshed with the same stretch counts; `None` when one differs in kind (zones or
    /// dofs), so that its K(ω) cannot be compared entry by entry with this one's.
    pub(crate) fn alike<'r>(
        &self,
        perturbed: &[(&'r Rotor, &'r Rotor)],
        top: f64,
    ) -> Option<Alike<'r>> {
        let counts = self.stretch_counts(top);
        let mesh = self.mesh_from(top, &counts);
        let mut others = Vec::with_capacity(perturbed.len());
        for (plus, minus) in perturbed {
            let (p, q) = (ExactSolver::new(plus), ExactSolver::new(minus));
            if !same_kind(self, &p) || !same_kind(self, &q) {
                return None;
            }
            others.push((p, q));
        }
        let meshes: Vec<(Mesh, Mesh)> = others
            .iter()
            .map(|(p, q)| (p.mesh_from(top, &counts), q.mesh_from(top, &counts)))
            .collect();
        if meshes
            .iter()
            .any(|(a, b)| a.ndof != mesh.ndof || b.ndof != mesh.ndof)
        {
            return None;
        }
        Some(Alike {
            mesh,
            others,
            meshes,
        })
    }

    /// The stretch stiffnesses of `other` (meshed as `m`, like this rotor's `mesh`) at `w`.
    /// A parameter changes only some zones (the armature's, the contact's): `other` takes the
    /// others' from this rotor's `here` (at the same ω), which also makes their difference
    /// exactly zero.
    pub(crate) fn stretches_like(
        &self,
        mesh: &Mesh,
        here: &[Option<ElementStiffness<f64>>],
        other: &ExactSolver,
        m: &Mesh,
        w: f64,
    ) -> Result<Vec<Option<ElementStiffness<f64>>>, ModelError> {
        other.stretch_matrices(m, other.harmonic(w), w, |kind| {
            (other.zones()[kind] == self.zones()[kind] && m.zone_kind[kind] == mesh.zone_kind[kind])
                .then(|| here[kind].clone())
                .flatten()
        })
    }
}

/// Whether two rotors have zones of the same kind in the same order (the same dofs once meshed
/// alike).
fn same_kind(a: &ExactSolver, b: &ExactSolver) -> bool {
    a.rigid_body_modes() == b.rigid_body_modes()
        && a.zones().len() == b.zones().len()
        && a.zones().iter().zip(b.zones()).all(|(x, y)| {
            x.sleeve.as_ref().map(|s| s.0) == y.sleeve.as_ref().map(|s| s.0)
                && x.shaft.section == y.shaft.section
        })
        && a.layout.nodes.len() == b.layout.nodes.len()
        && a.layout.nodes.iter().zip(&b.layout.nodes).all(|(x, y)| {
            x.shaft.hold_w == y.shaft.hold_w
                && x.shaft.hold_theta == y.shaft.hold_theta
                && x.sleeves.len() == y.sleeves.len()
                && x.sleeves.iter().zip(&y.sleeves).all(|(s, t)| {
                    s.0 == t.0 && s.1.hold_w == t.1.hold_w && s.1.hold_theta == t.1.hold_theta
                })
        })
}
