//! Poles of a set of FRFs by the least-squares complex frequency-domain estimator (LSCF;
//! Guillaume, Verboven, Vanlanduit, Van der Auweraer and Peeters, "A poly-reference
//! implementation of the least-squares complex frequency-domain estimator", IMAC XXI, 2003;
//! its single-reference form here): one common denominator A(z) = Σ_j α_j z^j for every FRF,
//! z = exp(iωΔt) with Δt = 1/(2 f_top), numerators B_o(z) per FRF, fitted by linear least
//! squares on the error B_o − H_o A.
//!
//! Unit weighting makes every block of the normal equations a real Toeplitz matrix of sums
//! Σ_k w_k z_k^m (m = −n … n), so one pass over the data at the largest order gives the
//! normal equations of every order as leading blocks: the sweep over orders costs
//! O(outputs × order³) after one O(lines × outputs × order) pass. The numerators are
//! eliminated (the reduced normal equations M = Σ_o T_o − S_oᵀ R⁻¹ S_o) and α_n = 1.

use nalgebra::{Cholesky, DMatrix, DVector, Schur};
use num_complex::Complex64;
use std::f64::consts::PI;

/// One estimated pole.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Pole {
    /// Undamped natural frequency |λ|/2π, Hz.
    pub frequency_hz: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping_ratio: f64,
}

impl Pole {
    /// The pole λ in the upper half plane, rad/s.
    pub fn lambda(self) -> Complex64 {
        let w = 2.0 * PI * self.frequency_hz;
        let z = self.damping_ratio;
        Complex64::new(-z * w, w * (1.0 - z * z).max(0.0).sqrt())
    }
}

/// The data of an LSCF sweep, prepared once.
#[derive(Debug, Clone)]
pub struct Lscf {
    dt_s: f64,
    fmin_hz: f64,
    fmax_hz: f64,
    max_order: usize,
    /// r(m) = Σ_k z_k^m, m = 0 … 2n (the negative lags are conjugates).
    r: Vec<Complex64>,
    /// Per FRF: g(m) = Σ_k H_k z_k^m and t(m) = Σ_k |H_k|² z_k^m, m = −n … n (index m + n).
    g: Vec<Vec<Complex64>>,
    t: Vec<Vec<Complex64>>,
}

/// Why poles could not be estimated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LscfError {
    /// No FRF, FRFs of different lengths, or too few lines for the order.
    #[error("{0}")]
    Data(String),
    /// A normal-equation matrix or the companion matrix could not be decomposed.
    #[error("numerical failure: {0}")]
    Numerical(String),
}

impl LscfError {
    /// True for data that cannot be fitted (the input's fault), false for numerical failures.
    pub fn is_input_error(&self) -> bool {
        matches!(self, LscfError::Data(_))
    }
}

impl Lscf {
    /// Prepares the sums for `frfs` (each sampled at `frequencies_hz`) on the band
    /// [fmin_hz, fmax_hz], for orders up to `max_order`.
    ///
    /// # Errors
    /// [`LscfError::Data`] for no FRFs, FRFs not as long as the frequency axis, a band with
    /// fewer lines than twice the order, or a band that is not 0 ≤ fmin < fmax.
    pub fn new(
        frequencies_hz: &[f64],
        frfs: &[&[Complex64]],
        fmin_hz: f64,
        fmax_hz: f64,
        max_order: usize,
    ) -> Result<Lscf, LscfError> {
        if frfs.is_empty() || frfs.iter().any(|h| h.len() != frequencies_hz.len()) {
            return Err(LscfError::Data(
                "expected one or more FRFs, each as long as the frequency axis".into(),
            ));
        }
        if !(fmin_hz >= 0.0 && fmax_hz > fmin_hz) {
            return Err(LscfError::Data(format!(
                "expected a band 0 <= fmin < fmax, found {fmin_hz} to {fmax_hz} Hz"
            )));
        }
        let lines: Vec<usize> = (0..frequencies_hz.len())
            .filter(|&k| frequencies_hz[k] >= fmin_hz && frequencies_hz[k] <= fmax_hz)
            .collect();
        if lines.len() < 2 * max_order + 2 {
            return Err(LscfError::Data(format!(
                "{} lines in the band for order {max_order}; expected at least {}",
                lines.len(),
                2 * max_order + 2
            )));
        }
        let dt_s = 1.0 / (2.0 * fmax_hz);
        let n = max_order;
        let mut r = vec![Complex64::new(0.0, 0.0); 2 * n + 1];
        let mut g = vec![vec![Complex64::new(0.0, 0.0); 2 * n + 1]; frfs.len()];
        let mut t = vec![vec![Complex64::new(0.0, 0.0); 2 * n + 1]; frfs.len()];
        for &k in &lines {
            let z = Complex64::from_polar(1.0, 2.0 * PI * frequencies_hz[k] * dt_s);
            // Powers z^m for m = 0 … 2n by recurrence (|z| = 1: no growth).
            let mut p = Complex64::new(1.0, 0.0);
            let mut pw = Vec::with_capacity(2 * n + 1);
            for _ in 0..=2 * n {
                pw.push(p);
                p *= z;
            }
            for m in 0..=2 * n {
                r[m] += pw[m];
            }
            for (o, h) in frfs.iter().enumerate() {
                let hk = h[k];
                let a2 = hk.norm_sqr();
                // m ≥ 0 at index n + m, its negative at n − m (z^−m = conj z^m).
                for m in 0..=n {
                    g[o][n + m] += hk * pw[m];
                    t[o][n + m] += a2 * pw[m];
                }
                for m in 1..=n {
                    g[o][n - m] += hk * pw[m].conj();
                }
            }
        }
        for to in t.iter_mut() {
            for m in 1..=n {
                to[n - m] = to[n + m].conj();
            }
        }
        Ok(Lscf {
            dt_s,
            fmin_hz,
            fmax_hz,
            max_order: n,
            r,
            g,
            t,
        })
    }

    /// The largest order prepared.
    pub fn max_order(&self) -> usize {
        self.max_order
    }

    /// The poles of the model of `order` (≤ the prepared maximum) inside the band, with
    /// positive frequency and 0 < ζ < 1, ascending in frequency.
    ///
    /// # Errors
    /// [`LscfError::Numerical`] when the normal equations are singular or the companion
    /// matrix's Schur form does not converge (bounded at 100 sweeps per row).
    pub fn poles(&self, order: usize) -> Result<Vec<Pole>, LscfError> {
        let n = order.min(self.max_order);
        if n == 0 {
            return Ok(Vec::new());
        }
        let big = self.max_order;
        let size = n + 1;
        // R[j][l] = Re r(l − j), S_o[j][l] = −Re g_o(l − j), T_o[j][l] = Re t_o(l − j).
        let r_at = |d: isize| {
            if d >= 0 {
                self.r[d as usize].re
            } else {
                self.r[(-d) as usize].re
            }
        };
        let rm = DMatrix::from_fn(size, size, |j, l| r_at(l as isize - j as isize));
        let chol = Cholesky::new(rm).ok_or_else(|| {
            LscfError::Numerical(format!(
                "the order-{n} basis matrix is not positive definite"
            ))
        })?;
        let mut m = DMatrix::<f64>::zeros(size, size);
        for o in 0..self.g.len() {
            let at = |v: &Vec<Complex64>, d: isize| v[(big as isize + d) as usize].re;
            let s = DMatrix::from_fn(size, size, |j, l| -at(&self.g[o], l as isize - j as isize));
            let t = DMatrix::from_fn(size, size, |j, l| at(&self.t[o], l as isize - j as isize));
            let rs = chol.solve(&s);
            m += t - s.transpose() * rs;
        }
        // α_n = 1: M[..n, ..n] α = −M[..n, n].
        let a = m.view((0, 0), (n, n)).into_owned();
        let b = -m.view((0, n), (n, 1)).into_owned();
        let alpha = a.lu().solve(&b).ok_or_else(|| {
            LscfError::Numerical(format!("the order-{n} normal equations are singular"))
        })?;
        // Companion matrix of the monic z^n + α_{n−1} z^{n−1} + … + α_0.
        let mut c = DMatrix::<f64>::zeros(n, n);
        for i in 1..n {
            c[(i, i - 1)] = 1.0;
        }
        for i in 0..n {
            c[(i, n - 1)] = -alpha[i];
        }
        let schur = Schur::try_new(c, f64::EPSILON, 100 * n.max(1)).ok_or_else(|| {
            LscfError::Numerical(format!("the order-{n} companion matrix did not converge"))
        })?;
        // Only reads the converged quasi-triangular factor: the iteration, with its limit, is
        // `try_new` above.
        let roots: DVector<Complex64> = schur.complex_eigenvalues();
        let mut poles: Vec<Pole> = roots
            .iter()
            .filter_map(|z| {
                let lambda = z.ln() / self.dt_s;
                let w = lambda.norm();
                let p = Pole {
                    frequency_hz: w / (2.0 * PI),
                    damping_ratio: -lambda.re / w,
                };
                (lambda.im > 0.0
                    && p.damping_ratio > 0.0
                    && p.damping_ratio < 1.0
                    && p.frequency_hz >= self.fmin_hz
                    && p.frequency_hz <= self.fmax_hz)
                    .then_some(p)
            })
            .collect();
        poles.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Ok(poles)
    }
}
