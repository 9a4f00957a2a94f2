//! Whirl frequencies of the spinning FE model: the roots of (K − ω²M + γωG)x = 0 with γ = +Ω
//! (forward) or −Ω (backward), found by the Sturm count of the banded matrix and Brent's method
//! on its determinant.
//!
//! The problem is hyperbolic (K ≥ 0, M > 0, G ≥ 0), so for ω > 0 the negative pivots of
//! K − ω²M + γωG count the whirl frequencies of that direction below ω (each is a min–max value
//! of the positive root of xᵀ(K − ω²M + γωG)x = 0). This shares the counting idea with the
//! exact solver, not its matrices: K, M and G here come from interpolated elements.

use super::mesh::{FeMesh, FeOptions};
use super::solve::{assemble, assemble_gyroscopic};
use crate::model::damped::{root_from, DampedRoot};
use crate::model::error::ModelError;
use crate::model::exact::ExactSolver;
use crate::model::roots::brent;
use crate::model::roots::continue_root;
use crate::model::rotor::Rotor;
use crate::model::search::Whirl;
use num_complex::Complex64;
use std::f64::consts::PI;

/// FE whirl frequencies of one direction at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct FeWhirl {
    /// Whirl frequencies in (0, fmax], ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Roots at zero frequency (rigid motions that stay at rest in this direction).
    pub rigid_body_modes: usize,
    /// Degrees of freedom.
    pub ndof: usize,
}

/// A planned FE model for whirl: assembled once, evaluated at any speed and frequency.
pub struct FeWhirlSolver<'r> {
    rotor: &'r Rotor,
    k: super::banded::Banded,
    m: super::banded::Banded,
    g: super::banded::Banded,
    /// Support damping on the diagonal.
    damping: Vec<(usize, f64)>,
    ndof: usize,
}

impl<'r> FeWhirlSolver<'r> {
    /// The FE model of `rotor`, assembled once for every speed.
    ///
    /// # Errors
    /// As [`FeMesh::new`](super::FeMesh::new).
    pub fn new(rotor: &'r Rotor, options: FeOptions) -> Result<FeWhirlSolver<'r>, ModelError> {
        let mesh = FeMesh::new(rotor, options)?;
        let (k, m) = assemble(&mesh);
        let g = assemble_gyroscopic(&mesh);
        Ok(FeWhirlSolver {
            rotor,
            k,
            m,
            g,
            damping: mesh.damping.clone(),
            ndof: mesh.ndof,
        })
    }

    /// Degrees of freedom.
    pub fn ndof(&self) -> usize {
        self.ndof
    }

    /// Whirl frequencies of direction `whirl` up to `fmax_hz` at `spin_rad_s`.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when the eigenvalue problem at this speed does not converge.
    pub fn frequencies(
        &self,
        spin_rad_s: f64,
        whirl: Whirl,
        fmax_hz: f64,
    ) -> Result<FeWhirl, ModelError> {
        if !(fmax_hz > 0.0 && fmax_hz.is_finite()) {
            return Err(ModelError::invalid(
                "fmax",
                "a finite frequency > 0 Hz",
                format!("{fmax_hz} Hz"),
            ));
        }
        // The rigid motions that stay at zero are a property of the description (which
        // motions the supports leave free and which of them tilt a body with polar inertia);
        // counting them from the pivots at ω → 0 would hang on rounding.
        let base = ExactSolver::spinning(self.rotor, spin_rad_s, whirl)?.rigid_body_modes();
        let gyro = whirl.signed(spin_rad_s);
        let factor = |w: f64| {
            self.k
                .combine(1.0, &self.m, -w * w)
                .combine(1.0, &self.g, gyro * w)
                .factor()
        };
        let count = |w: f64| if w <= 0.0 { base } else { factor(w).negatives };
        let hi = 2.0 * PI * fmax_hz;
        let j_hi = count(hi);
        let mut roots = Vec::new();
        let mut stack = vec![(0.0, base, hi, j_hi)];
        while let Some((a, ja, b, jb)) = stack.pop() {
            if jb <= ja {
                continue;
            }
            if jb - ja == 1 {
                roots.push(polish(&factor, &count, a, ja, b)?);
                continue;
            }
            if b - a <= 1e-13 * b {
                roots.extend(std::iter::repeat_n(0.5 * (a + b), jb - ja));
                continue;
            }
            let mid = 0.5 * (a + b);
            let jm = count(mid);
            if jm < ja || jm > jb {
                return Err(ModelError::Numerical(format!(
                    "the FE whirl count is not monotonic near {:.6} Hz: the matrices lost their digits",
                    mid / (2.0 * PI)
                )));
            }
            stack.push((mid, jm, b, jb));
            stack.push((a, ja, mid, jm));
        }
        roots.sort_by(f64::total_cmp);
        Ok(FeWhirl {
            frequencies_hz: roots.into_iter().map(|w| w / (2.0 * PI)).collect(),
            rigid_body_modes: base,
            ndof: self.ndof,
        })
    }
}

impl FeWhirlSolver<'_> {
    /// ln det of K − μ²M + γμG + iτμC (complex symmetric, banded LDLᵀ without pivoting).
    fn damped_log_det(&self, mu: Complex64, gyro: f64, tau: f64) -> Complex64 {
        let (n, bw) = (self.k.n, self.k.bw);
        let i = Complex64::new(0.0, 1.0);
        // Row-major band: row r holds columns r−bw..=r.
        let mut a = vec![Complex64::new(0.0, 0.0); n * (bw + 1)];
        let at = |r: usize, c: usize| r * (bw + 1) + (bw - (r - c));
        for r in 0..n {
            for c in r.saturating_sub(bw)..=r {
                a[at(r, c)] =
                    self.k.get(r, c) - mu * mu * self.m.get(r, c) + mu * (gyro * self.g.get(r, c));
            }
        }
        for &(d, c) in &self.damping {
            a[at(d, d)] += i * mu * (tau * c);
        }
        let mut log = Complex64::new(0.0, 0.0);
        for k in 0..n {
            let d = a[at(k, k)];
            log += d.ln();
            let end = (k + bw + 1).min(n);
            for r in k + 1..end {
                let l = a[at(r, k)] / d;
                for c in k + 1..=r {
                    let v = a[at(c, k)];
                    a[at(r, c)] -= l * v;
                }
            }
        }
        log
    }

    /// The damped root continued from the FE undamped root `undamped_hz` of direction `whirl`
    /// at `spin_rad_s`, as the exact solver's [`ExactSolver::damped_root`].
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when the complex root is not found near `undamped_hz`.
    pub fn damped_root(
        &self,
        spin_rad_s: f64,
        whirl: Whirl,
        undamped_hz: f64,
    ) -> Result<DampedRoot, ModelError> {
        let gyro = whirl.signed(spin_rad_s);
        let w0 = 2.0 * PI * undamped_hz;
        let mut ln_det = |z: Complex64, tau: f64| -> Result<Complex64, ModelError> {
            Ok(self.damped_log_det(z, gyro, tau))
        };
        let mu = continue_root(Complex64::new(w0, 0.0), &mut ln_det)?.map_err(|why| {
            ModelError::Numerical(format!(
                "FE: could not follow the whirl root at {undamped_hz:.6} Hz into damping ({why})"
            ))
        })?;
        Ok(root_from(mu, undamped_hz))
    }
}

fn polish(
    factor: &dyn Fn(f64) -> super::banded::Ldl,
    count: &dyn Fn(f64) -> usize,
    a: f64,
    ja: usize,
    b: f64,
) -> Result<f64, ModelError> {
    let mut a = a;
    if a <= 0.0 {
        let mut t = 0.5 * b;
        while count(t) != ja {
            t *= 0.5;
            if t < 1e-12 * b {
                return Err(ModelError::Numerical(format!(
                    "could not separate an FE whirl root from zero below {:.3e} Hz",
                    b / (2.0 * PI)
                )));
            }
        }
        a = t;
    }
    let log_ref = factor(a).log_det().0;
    let f = |w: f64| -> Result<f64, ModelError> {
        let (log, sign) = factor(w).log_det();
        Ok(sign * (log - log_ref).clamp(-700.0, 700.0).exp())
    };
    brent(a, b, f(a)?, f(b)?, &f).map_err(|e| {
        e.into_model(|| {
            format!(
                "FE whirl root polishing in {:.6} to {:.6} Hz failed",
                a / (2.0 * PI),
                b / (2.0 * PI)
            )
        })
    })
}
