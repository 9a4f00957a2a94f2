//! Poles of a set of FRFs by the least-squares complex frequency-domain estimator (LSCF;
//! Guillaume, Verboven, Vanlanduit, Van der Auweraer and Peeters, "A poly-reference
//! implementation of the least-squares complex frequency-domain estimator", IMAC XXI, 2003,
//! the method of PolyMAX): the FRF matrix H (outputs × references) as a right matrix fraction
//! H(z) = B(z) A(z)⁻¹, the denominator A(z) = Σ_j α_j z^j a polynomial of references ×
//! references matrices common to every output, z = exp(iωΔt) with Δt = 1/(2 f_top), the
//! numerator rows B_o(z) per output, fitted by linear least squares on the error B_o − H_o A.
//! With one reference (every FRF its own row) A is a scalar: the common-denominator LSCF.
//! With several (a roving hammer read through two or more accelerometers: by reciprocity the
//! accelerometers are the references) the poles are the roots of det A(z), eigenvalues of a
//! block companion matrix, and two modes at one frequency with different participation are
//! two poles.
//!
//! Unit weighting makes every block of the normal equations a real Toeplitz matrix of sums
//! Σ_k w_k z_k^m (m = −n … n), so one pass over the data at the largest order gives the
//! normal equations of every order as leading blocks: the sweep over orders costs
//! O(outputs × (order × references)³) after one O(lines × FRFs × references × order) pass.
//! The numerators are eliminated (the reduced normal equations M = Σ_o T_o − S_oᵀ R⁻¹ S_o;
//! every column of α meets the same M) and α_n = I.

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

/// Sums over lines of z^m, H z^m and H* H z^m.
type Sums = (
    Vec<Complex64>,
    Vec<Vec<Vec<Complex64>>>,
    Vec<Vec<Vec<Vec<Complex64>>>>,
);

/// The sums r, g, t of [`Lscf`] over `lines`, lags −n … n, in one pass over the data.
fn toeplitz_sums(
    frequencies_hz: &[f64],
    rows: &[Vec<&[Complex64]>],
    lines: &[usize],
    dt_s: f64,
    n: usize,
) -> Sums {
    let refs = rows.first().map_or(0, Vec::len);
    let zero = Complex64::new(0.0, 0.0);
    let lags = 2 * n + 1;
    let mut r = vec![zero; lags];
    let mut g = vec![vec![vec![zero; lags]; refs]; rows.len()];
    let mut t = vec![vec![vec![vec![zero; lags]; refs]; refs]; rows.len()];
    let mut pw = Vec::with_capacity(lags);
    for &k in lines {
        let z = Complex64::from_polar(1.0, 2.0 * PI * frequencies_hz[k] * dt_s);
        // Powers z^m for m = 0 … 2n by recurrence (|z| = 1: no growth).
        pw.clear();
        let mut p = Complex64::new(1.0, 0.0);
        for _ in 0..lags {
            pw.push(p);
            p *= z;
        }
        for (rm, pm) in r.iter_mut().zip(&pw) {
            *rm += pm;
        }
        let (pos_pw, neg_pw) = (&pw[..=n], &pw[1..=n]);
        for (o, row) in rows.iter().enumerate() {
            for (p, h) in row.iter().enumerate() {
                let hk = h[k];
                // m ≥ 0 at index n + m, its negative at n − m (z^−m = conj z^m).
                let (neg, pos) = g[o][p].split_at_mut(n);
                for (x, w) in pos.iter_mut().zip(pos_pw) {
                    *x += hk * w;
                }
                for (x, w) in neg.iter_mut().rev().zip(neg_pw) {
                    *x += hk * w.conj();
                }
                // t_pq(−m) = conj t_qp(m): the lags m ≥ 0 of every pair suffice.
                for (q, hq) in row.iter().enumerate() {
                    let c = hk.conj() * hq[k];
                    for (x, w) in t[o][p][q][n..].iter_mut().zip(pos_pw) {
                        *x += c * w;
                    }
                }
            }
        }
    }
    for to in t.iter_mut() {
        let positive = to.clone();
        for (p, tp) in to.iter_mut().enumerate() {
            for (q, tpq) in tp.iter_mut().enumerate() {
                for m in 1..=n {
                    tpq[n - m] = positive[q][p][n + m].conj();
                }
            }
        }
    }
    (r, g, t)
}

/// The data of an LSCF sweep, prepared once.
#[derive(Debug, Clone)]
pub struct Lscf {
    dt_s: f64,
    fmin_hz: f64,
    fmax_hz: f64,
    max_order: usize,
    /// References (columns of the FRF matrix).
    refs: usize,
    /// r(m) = Σ_k z_k^m, m = 0 … 2n (the negative lags are conjugates).
    r: Vec<Complex64>,
    /// Per output o and reference p: g(m) = Σ_k H_op,k z_k^m, m = −n … n (index m + n).
    g: Vec<Vec<Vec<Complex64>>>,
    /// Per output o and references p, q: t(m) = Σ_k conj(H_op,k) H_oq,k z_k^m, m = −n … n.
    t: Vec<Vec<Vec<Vec<Complex64>>>>,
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
    /// Prepares the sums for `frfs` (each sampled at `frequencies_hz`, each its own output of
    /// one reference) on the band [fmin_hz, fmax_hz], for orders up to `max_order`.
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
        let rows: Vec<Vec<&[Complex64]>> = frfs.iter().map(|h| vec![*h]).collect();
        Lscf::poly_reference(frequencies_hz, &rows, fmin_hz, fmax_hz, max_order)
    }

    /// As [`Lscf::new`] for an FRF matrix: `rows[o][p]` the FRF of output o and reference p
    /// (every row as long as the first).
    ///
    /// # Errors
    /// As [`Lscf::new`], and [`LscfError::Data`] for rows of different lengths.
    pub fn poly_reference(
        frequencies_hz: &[f64],
        rows: &[Vec<&[Complex64]>],
        fmin_hz: f64,
        fmax_hz: f64,
        max_order: usize,
    ) -> Result<Lscf, LscfError> {
        let refs = rows.first().map_or(0, Vec::len);
        if refs == 0
            || rows.iter().any(|r| r.len() != refs)
            || rows
                .iter()
                .flatten()
                .any(|h| h.len() != frequencies_hz.len())
        {
            return Err(LscfError::Data(
                "expected one or more FRFs, each as long as the frequency axis, and as many references in every output".into(),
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
        let (r, g, t) = toeplitz_sums(frequencies_hz, rows, &lines, dt_s, max_order);
        Ok(Lscf {
            dt_s,
            fmin_hz,
            fmax_hz,
            max_order,
            refs,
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
        Ok(self
            .poles_with_participation(order)?
            .into_iter()
            .map(|(p, _)| p)
            .collect())
    }

    /// As [`Lscf::poles`], each with its participation over the references: the left null
    /// vector w of A(z) at the pole (wᵀ A(z) = 0: near a pole A⁻¹ ≈ v wᵀ / (z − z_r), so the
    /// FRF matrix's residue there is (B v) wᵀ, shape times participation). `[1]` with one
    /// reference.
    ///
    /// # Errors
    /// As [`Lscf::poles`].
    pub fn poles_with_participation(
        &self,
        order: usize,
    ) -> Result<Vec<(Pole, Vec<Complex64>)>, LscfError> {
        let n = order.min(self.max_order);
        if n == 0 {
            return Ok(Vec::new());
        }
        let big = self.max_order;
        let ni = self.refs;
        let size = n + 1;
        // R[j][l] = Re r(l − j); S_o[j][(l, p)] = −Re g_op(l − j);
        // T_o[(j, p)][(l, q)] = Re t_opq(l − j); unknowns of α ordered (power, reference).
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
        let l = chol.l();
        let lag = |v: &Vec<Complex64>, d: isize| v[(big as isize + d) as usize].re;
        let mut m = DMatrix::<f64>::zeros(size * ni, size * ni);
        for o in 0..self.g.len() {
            let s = DMatrix::from_fn(size, size * ni, |j, c| {
                let (l, p) = (c / ni, c % ni);
                -lag(&self.g[o][p], l as isize - j as isize)
            });
            let t = DMatrix::from_fn(size * ni, size * ni, |a, c| {
                let (j, p, l, q) = (a / ni, a % ni, c / ni, c % ni);
                lag(&self.t[o][p][q], l as isize - j as isize)
            });
            // Sᵀ R⁻¹ S = (L⁻¹S)ᵀ (L⁻¹S) with R = L Lᵀ: one triangular solve, not two.
            let ls = l.solve_lower_triangular(&s).ok_or_else(|| {
                LscfError::Numerical(format!("the order-{n} basis factor is singular"))
            })?;
            m += t - ls.tr_mul(&ls);
        }
        // α_n = I: M[..nN, ..nN] α = −M[..nN, nN..].
        let k = n * ni;
        let a = m.view((0, 0), (k, k)).into_owned();
        let b = -m.view((0, k), (k, ni)).into_owned();
        let alpha = a.lu().solve(&b).ok_or_else(|| {
            LscfError::Numerical(format!("the order-{n} normal equations are singular"))
        })?;
        self.roots(&alpha, n)
    }

    /// The poles in the band of the monic matrix polynomial whose lower coefficients are the
    /// blocks of `alpha` (order `n`).
    ///
    /// # Errors
    /// [`LscfError::Numerical`] when the companion matrix's Schur form does not converge.
    fn roots(
        &self,
        alpha: &DMatrix<f64>,
        n: usize,
    ) -> Result<Vec<(Pole, Vec<Complex64>)>, LscfError> {
        let ni = self.refs;
        let k = n * ni;
        // Block companion matrix of A(z) = z^n I + α_{n−1} z^{n−1} + … + α_0 (α_j the rows
        // j·N … j·N + N of `alpha`): identities below the diagonal, −α_j in the last block
        // column; its eigenvalues are the z where A(z) u = 0 for some u (u: the pole's
        // participation over the references).
        let mut c = DMatrix::<f64>::zeros(k, k);
        for i in ni..k {
            c[(i, i - ni)] = 1.0;
        }
        for i in 0..k {
            for q in 0..ni {
                c[(i, k - ni + q)] = -alpha[(i, q)];
            }
        }
        // nalgebra's shifted QR stalls on an occasional matrix (1 realisation in 100 of one
        // damped sinusoid at 30 dB, `tests/lscf_cramer_rao.rs`, at order 8): the transpose has
        // the same eigenvalues and takes another path through the iteration, so it is tried
        // before the order is given up.
        let limit = 100 * k.max(1);
        let schur = Schur::try_new(c.clone(), f64::EPSILON, limit)
            .or_else(|| Schur::try_new(c.transpose(), f64::EPSILON, limit))
            .ok_or_else(|| {
                LscfError::Numerical(format!("the order-{n} companion matrix did not converge"))
            })?;
        // Only reads the converged quasi-triangular factor: the iteration, with its limit, is
        // `try_new` above.
        let roots: DVector<Complex64> = schur.complex_eigenvalues();
        let mut poles: Vec<(Pole, Complex64)> = roots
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
                    .then_some((p, *z))
            })
            .collect();
        poles.sort_by(|a, b| a.0.frequency_hz.total_cmp(&b.0.frequency_hz));
        Ok(poles
            .into_iter()
            .map(|(p, z)| (p, self.participation(alpha, n, z)))
            .collect())
    }

    /// The left null vector of A(z) = z^n I + Σ_j α_j z^j (unit norm; `[1]` for one reference),
    /// from its smallest singular triple. (A singular value decomposition that does not
    /// converge, bounded at 100 sweeps, leaves the first unit vector.)
    fn participation(&self, alpha: &DMatrix<f64>, n: usize, z: Complex64) -> Vec<Complex64> {
        let ni = self.refs;
        if ni == 1 {
            return vec![Complex64::new(1.0, 0.0)];
        }
        let mut a = DMatrix::<Complex64>::identity(ni, ni) * z.powu(n as u32);
        let mut zj = Complex64::new(1.0, 0.0);
        for j in 0..n {
            for p in 0..ni {
                for q in 0..ni {
                    a[(p, q)] += alpha[(j * ni + p, q)] * zj;
                }
            }
            zj *= z;
        }
        let fallback = || {
            let mut e = vec![Complex64::new(0.0, 0.0); ni];
            e[0] = Complex64::new(1.0, 0.0);
            e
        };
        let Some(svd) = nalgebra::SVD::try_new(a, true, false, f64::EPSILON, 100) else {
            return fallback();
        };
        let (Some(u), k) = (svd.u, svd.singular_values.imin()) else {
            return fallback();
        };
        // uᴴ A = σ vᴴ ≈ 0: w = conj(u).
        u.column(k).iter().map(|c| c.conj()).collect()
    }
}
