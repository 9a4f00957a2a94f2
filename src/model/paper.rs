//! The paper's coefficient matrix Q(ω) (eq. 18-19) and its two indicators: the determinant
//! q(ω) = det Q (eq. 20) and h(ω) = 1/cond(Q) (eq. 21).
//!
//! Each zone's field is written as z(ξ) = Σ C_n b_n e^{λ_n ξ} over the eigenpairs (λ_n, b_n) of
//! its system matrix (eq. 17-18). Every exponential is referred to the zone end where it is
//! largest (e^{λ(ξ−1)} for Re λ > 0), so no entry of Q overflows on long zones or at high
//! frequency. The rows are the end conditions (eq. 25-26, A3-A6) and the continuity of W, Φ, M
//! and V at every zone boundary (eq. A7-A9), with station springs and masses as jumps of V and
//! M, written in one global scaling so that h is a dimensionless property of the rotor.
//!
//! Where a zone's matrix is defective (two exponents coalesce: at a section's Timoshenko
//! cut-off, or in a coupled zone where two real exponents meet) the eigenvector basis
//! collapses and h(ω) drops to zero although ω is not a natural frequency. The exact solver
//! (`exact`) does not use this basis; this module is the paper's indicator, reported beside it.

use super::eigen;
use super::error::ModelError;
use super::field::{system_coupled, system_single, Harmonic};
use super::rotor::Rotor;
use super::zone::{Layout, PointTerms};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// The two indicators at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Indicators {
    /// h(ω) = σ_min/σ_max of Q (eq. 21), in [0, 1].
    pub h: f64,
    /// |q(ω)| = |det Q| (eq. 20), in the global scaling described above.
    pub q_abs: f64,
}

/// Q(ω) for one rotor; plan once, evaluate at many frequencies.
#[derive(Debug, Clone)]
pub struct PaperMatrix<'r> {
    rotor: &'r Rotor,
    layout: Layout,
    ei_global: f64,
    /// Per zone: first column of its constants in Q.
    offsets: Vec<usize>,
    size: usize,
}

/// Field indices of one body's (W, Φ, V, M) in a zone's state vector.
fn fields(coupled: bool, sleeve: bool) -> [usize; 4] {
    match (coupled, sleeve) {
        (false, _) => [0, 1, 2, 3],
        (true, false) => [0, 1, 4, 5],
        (true, true) => [2, 3, 6, 7],
    }
}

struct ZoneBasis {
    lambda: Vec<Complex64>,
    vectors: Vec<DVector<Complex64>>,
    /// Physical-to-global factors of the zone's scaled state components.
    to_global: Vec<f64>,
}

impl ZoneBasis {
    /// Global-scaled state component `i` of basis function `n` at ξ ∈ {0, 1}.
    fn value(&self, n: usize, i: usize, xi: f64) -> Complex64 {
        let l = self.lambda[n];
        let reference = if l.re > 0.0 { 1.0 } else { 0.0 };
        self.vectors[n][i] * (l * (xi - reference)).exp() * self.to_global[i]
    }
}

impl<'r> PaperMatrix<'r> {
    /// The paper's matrix Q(ω) of `rotor`.
    pub fn new(rotor: &'r Rotor) -> PaperMatrix<'r> {
        let layout = Layout::new(rotor);
        let mut offsets = Vec::new();
        let mut size = 0;
        for z in &layout.zones {
            offsets.push(size);
            size += if z.sleeve.is_some() { 8 } else { 4 };
        }
        let ei_global = layout
            .zones
            .iter()
            .map(|z| z.shaft.props.ei)
            .fold(0.0, f64::max);
        PaperMatrix {
            rotor,
            layout,
            ei_global,
            offsets,
            size,
        }
    }

    /// Number of constants C_n (the order of Q): 4 per single zone, 8 per coupled zone.
    pub fn order(&self) -> usize {
        self.size
    }

    fn basis(&self, zi: usize, omega: f64) -> Result<ZoneBasis, ModelError> {
        let z = &self.layout.zones[zi];
        let l = z.length_m();
        let ei_ref = z.shaft.props.ei;
        let a: DMatrix<f64> = match &z.sleeve {
            None => {
                let m = system_single(&z.shaft.props, l, ei_ref, Harmonic::still(omega));
                DMatrix::from_fn(4, 4, |i, j| m[(i, j)])
            }
            Some((_, s, c)) => {
                let m = system_coupled(
                    &z.shaft.props,
                    &s.props,
                    *c,
                    l,
                    ei_ref,
                    Harmonic::still(omega),
                );
                DMatrix::from_fn(8, 8, |i, j| m[(i, j)])
            }
        };
        let n = a.nrows();
        let hz = omega / (2.0 * std::f64::consts::PI);
        let lambda: Vec<Complex64> = eigen::complex_eigenvalues(&a).ok_or_else(|| {
            ModelError::Numerical(format!(
                "the eigenvalues of zone {zi}'s matrix did not converge at {hz:.6} Hz (the paper's indicator needs its eigenvector basis)"
            ))
        })?;
        let ac = a.map(|x| Complex64::new(x, 0.0));
        let vectors = lambda
            .iter()
            .map(|&lam| {
                let mut m = ac.clone();
                for i in 0..n {
                    m[(i, i)] -= lam;
                }
                let svd = eigen::svd_with_v(&m).ok_or_else(|| {
                    ModelError::Numerical(format!(
                        "the SVD for an eigenvector of zone {zi} did not converge at {hz:.6} Hz"
                    ))
                })?;
                let v_t = svd.v_t.expect("requested V^T");
                let k = (0..n)
                    .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
                    .unwrap_or(0);
                // The right singular vector of the smallest singular value spans the null space.
                Ok(DVector::from_fn(n, |i, _| v_t[(k, i)].conj()))
            })
            .collect::<Result<Vec<_>, ModelError>>()?;
        let lg = self.rotor.length_m();
        let h = n / 2;
        let to_global = (0..n)
            .map(|i| {
                let within = i % h;
                let w = within % 2 == 0;
                if i < h {
                    if w {
                        l / lg
                    } else {
                        1.0
                    }
                } else if w {
                    (ei_ref / (l * l)) * (lg * lg / self.ei_global)
                } else {
                    (ei_ref / l) * (lg / self.ei_global)
                }
            })
            .collect();
        Ok(ZoneBasis {
            lambda,
            vectors,
            to_global,
        })
    }

    /// Q(ω) in the global scaling.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when a zone's eigenvalues or eigenvectors do not converge
    /// within their iteration limit.
    pub fn matrix(&self, omega_rad_s: f64) -> Result<DMatrix<Complex64>, ModelError> {
        let omega = omega_rad_s;
        let bases: Vec<ZoneBasis> = (0..self.layout.zones.len())
            .map(|z| self.basis(z, omega))
            .collect::<Result<_, _>>()?;
        let mut q = DMatrix::<Complex64>::zeros(self.size, self.size);
        let mut row = 0usize;
        let lg = self.rotor.length_m();
        let w2 = omega * omega;
        // Global-scaled spring coefficients of point terms.
        let kw_hat = |t: &PointTerms| (t.k_w - t.mass * w2) * lg.powi(3) / self.ei_global;
        let kt_hat = |t: &PointTerms| (t.k_theta - t.inertia * w2) * lg / self.ei_global;
        let zones = &self.layout.zones;
        // Which zone of `body` (None = shaft, Some(s) = sleeve s) touches node k on each side.
        let body_in = |zi: usize, body: Option<usize>| -> Option<[usize; 4]> {
            let z = &zones[zi];
            match body {
                None => Some(fields(z.sleeve.is_some(), false)),
                Some(s) => match &z.sleeve {
                    Some((i, _, _)) if *i == s => Some(fields(true, true)),
                    _ => None,
                },
            }
        };
        for (k, node) in self.layout.nodes.iter().enumerate() {
            let mut bodies: Vec<(Option<usize>, PointTerms)> = vec![(None, node.shaft)];
            bodies.extend(node.sleeves.iter().map(|(s, t)| (Some(*s), *t)));
            for (body, t) in bodies {
                let left = (k > 0)
                    .then(|| body_in(k - 1, body).map(|f| (k - 1, f)))
                    .flatten();
                let right = (k < zones.len())
                    .then(|| body_in(k, body).map(|f| (k, f)))
                    .flatten();
                let put = |q: &mut DMatrix<Complex64>,
                           row: usize,
                           side: (usize, [usize; 4]),
                           xi: f64,
                           field: usize,
                           coef: f64| {
                    let (zi, f) = side;
                    let b = &bases[zi];
                    for n in 0..b.lambda.len() {
                        q[(row, self.offsets[zi] + n)] += b.value(n, f[field], xi) * coef;
                    }
                };
                match (left, right) {
                    (Some(l), Some(r)) => {
                        // Continuity of W and Φ; jumps of V and M by the point terms.
                        put(&mut q, row, l, 1.0, 0, 1.0);
                        put(&mut q, row, r, 0.0, 0, -1.0);
                        put(&mut q, row + 1, l, 1.0, 1, 1.0);
                        put(&mut q, row + 1, r, 0.0, 1, -1.0);
                        put(&mut q, row + 2, r, 0.0, 2, 1.0);
                        put(&mut q, row + 2, l, 1.0, 2, -1.0);
                        put(&mut q, row + 2, l, 1.0, 0, -kw_hat(&t));
                        put(&mut q, row + 3, r, 0.0, 3, 1.0);
                        put(&mut q, row + 3, l, 1.0, 3, -1.0);
                        put(&mut q, row + 3, l, 1.0, 1, -kt_hat(&t));
                        row += 4;
                    }
                    (None, Some(r)) => {
                        // Left end: V = k_w W, M = k_θ Φ (eq. 25), or held dofs.
                        if t.hold_w {
                            put(&mut q, row, r, 0.0, 0, 1.0);
                        } else {
                            put(&mut q, row, r, 0.0, 2, 1.0);
                            put(&mut q, row, r, 0.0, 0, -kw_hat(&t));
                        }
                        if t.hold_theta {
                            put(&mut q, row + 1, r, 0.0, 1, 1.0);
                        } else {
                            put(&mut q, row + 1, r, 0.0, 3, 1.0);
                            put(&mut q, row + 1, r, 0.0, 1, -kt_hat(&t));
                        }
                        row += 2;
                    }
                    (Some(l), None) => {
                        // Right end: V + k_w W = 0, M + k_θ Φ = 0 (eq. 26), or held dofs.
                        if t.hold_w {
                            put(&mut q, row, l, 1.0, 0, 1.0);
                        } else {
                            put(&mut q, row, l, 1.0, 2, 1.0);
                            put(&mut q, row, l, 1.0, 0, kw_hat(&t));
                        }
                        if t.hold_theta {
                            put(&mut q, row + 1, l, 1.0, 1, 1.0);
                        } else {
                            put(&mut q, row + 1, l, 1.0, 3, 1.0);
                            put(&mut q, row + 1, l, 1.0, 1, kt_hat(&t));
                        }
                        row += 2;
                    }
                    (None, None) => {}
                }
            }
        }
        debug_assert_eq!(row, self.size, "Q must be square");
        Ok(q)
    }

    /// h(ω) and |q(ω)| at `omega_rad_s`.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when an eigenvalue or singular-value iteration does not
    /// converge within its limit.
    pub fn indicators(&self, omega_rad_s: f64) -> Result<Indicators, ModelError> {
        let q = self.matrix(omega_rad_s)?;
        let sv = eigen::singular_values(&q).ok_or_else(|| {
            ModelError::Numerical(format!(
                "the singular values of Q did not converge at {:.6} Hz",
                omega_rad_s / (2.0 * std::f64::consts::PI)
            ))
        })?;
        let max = sv.iter().copied().fold(0.0, f64::max);
        let min = sv.iter().copied().fold(f64::INFINITY, f64::min);
        let h = if max > 0.0 { min / max } else { 0.0 };
        Ok(Indicators {
            h,
            q_abs: q.determinant().norm(),
        })
    }
}
