//! Symmetric banded storage for the exact solver's dynamic stiffness K(ω): the lower band
//! only, column by column, so that assembling and factorising cost O(n · b²) for n dofs and
//! half-bandwidth b (the dofs are numbered node by node along the rotor, so b does not grow
//! with the number of sections).

use super::field::Scalar;
use nalgebra::DMatrix;

/// A symmetric (complex symmetric when damped) matrix of order `n` with entries only where
/// |i − j| ≤ `bandwidth`; entry (i, j), i ≥ j, is stored at `j·(b+1) + (i − j)`.
#[derive(Debug, Clone)]
pub(crate) struct SymmetricBand<T: Scalar> {
    n: usize,
    bandwidth: usize,
    data: Vec<T>,
}

impl<T: Scalar> SymmetricBand<T> {
    pub fn zeros(n: usize, bandwidth: usize) -> Self {
        SymmetricBand {
            n,
            bandwidth,
            data: vec![T::zero(); n * (bandwidth + 1)],
        }
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        debug_assert!(i >= j && i - j <= self.bandwidth && i < self.n);
        j * (self.bandwidth + 1) + (i - j)
    }

    /// Adds `v` at (i, j) and, by symmetry, (j, i); both must lie inside the band.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: T) {
        let k = if i >= j {
            self.index(i, j)
        } else {
            self.index(j, i)
        };
        self.data[k] += v;
    }

    /// Adds `v` at position `at` of the stored band (`j·(b+1) + (i − j)` for entry (i, j),
    /// i ≥ j).
    #[inline]
    pub fn add_at(&mut self, at: usize, v: T) {
        self.data[at] += v;
    }

    /// The full matrix (both triangles).
    pub fn to_dense(&self) -> DMatrix<T> {
        DMatrix::from_fn(self.n, self.n, |i, j| {
            let (a, b) = if i >= j { (i, j) } else { (j, i) };
            if a - b <= self.bandwidth {
                self.data[self.index(a, b)]
            } else {
                T::zero()
            }
        })
    }

    /// LDLᵀ elimination in place without pivoting; `pivot` sees each pivot D_kk in order.
    pub fn eliminate(&mut self, mut pivot: impl FnMut(T)) {
        let (n, bw) = (self.n, self.bandwidth);
        let stride = bw + 1;
        for k in 0..n {
            let mut d = self.data[k * stride];
            if d == T::zero() {
                // An exactly zero pivot has measure zero; nudge it rather than divide by zero.
                d = T::from_real(f64::MIN_POSITIVE);
            }
            pivot(d);
            let end = (k + bw + 1).min(n);
            for i in k + 1..end {
                let l = self.data[k * stride + (i - k)] / d;
                if l == T::zero() {
                    continue;
                }
                for j in k + 1..=i {
                    let v = self.data[k * stride + (j - k)];
                    if v != T::zero() {
                        self.data[j * stride + (i - j)] -= l * v;
                    }
                }
            }
        }
    }
}

/// The LDLᵀ factors of a [`SymmetricBand`] (unpivoted, as [`SymmetricBand::eliminate`]),
/// for solving K x = b in O(n · b) per right-hand side.
#[derive(Debug, Clone)]
pub(crate) struct BandLdlt<T: Scalar> {
    /// Column k below the diagonal holds L_ik · D_kk (what the elimination leaves there).
    band: SymmetricBand<T>,
    pivots: Vec<T>,
}

impl<T: Scalar> SymmetricBand<T> {
    /// Order n.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Entry (i, i).
    pub fn diagonal(&self, i: usize) -> T {
        self.data[i * (self.bandwidth + 1)]
    }

    /// K x for a vector of order n.
    pub fn mul_vec(&self, x: &[T]) -> Vec<T> {
        let (n, stride) = (self.n, self.bandwidth + 1);
        let mut y = vec![T::zero(); n];
        for j in 0..n {
            y[j] += self.data[j * stride] * x[j];
            for i in j + 1..(j + stride).min(n) {
                let a = self.data[j * stride + (i - j)];
                y[i] += a * x[j];
                y[j] += a * x[i];
            }
        }
        y
    }

    /// Row and column `m` replaced by those of the identity (Nelson's method fixes one
    /// component of a null-vector derivative this way, leaving a regular system).
    pub fn pin(&mut self, m: usize) {
        let stride = self.bandwidth + 1;
        for i in m..(m + stride).min(self.n) {
            self.data[m * stride + (i - m)] = T::zero();
        }
        for j in m.saturating_sub(self.bandwidth)..m {
            self.data[j * stride + (m - j)] = T::zero();
        }
        self.data[m * stride] = T::from_real(1.0);
    }

    /// The LDLᵀ factors, for solves.
    pub fn ldlt(mut self) -> BandLdlt<T> {
        let mut pivots = Vec::with_capacity(self.n);
        self.eliminate(|d| pivots.push(d));
        BandLdlt { band: self, pivots }
    }
}

impl<T: Scalar> BandLdlt<T> {
    /// Solves K x = b in place (b becomes x).
    pub fn solve(&self, b: &mut [T]) {
        let a = &self.band;
        let (n, stride) = (a.n, a.bandwidth + 1);
        // Column k of L below the diagonal, times D_kk.
        let below = |k: usize| {
            let end = (k + stride).min(n);
            (&a.data[k * stride + 1..k * stride + (end - k)], end)
        };
        for k in 0..n {
            let bk = b[k] / self.pivots[k];
            let (col, end) = below(k);
            for (x, l) in b[k + 1..end].iter_mut().zip(col) {
                *x -= *l * bk;
            }
        }
        for (x, d) in b.iter_mut().zip(&self.pivots) {
            *x /= *d;
        }
        for k in (0..n).rev() {
            let (col, end) = below(k);
            let p = self.pivots[k];
            b[k] = col
                .iter()
                .zip(&b[k + 1..end])
                .fold(b[k], |s, (l, x)| s - *l / p * *x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An indefinite band matrix: `diagonal(i)` on the diagonal, `off / (1 + i + 2j)` off it.
    fn sample(
        n: usize,
        bw: usize,
        diagonal: impl Fn(usize) -> f64,
        off: f64,
    ) -> SymmetricBand<f64> {
        let mut a = SymmetricBand::<f64>::zeros(n, bw);
        for i in 0..n {
            for j in i.saturating_sub(bw)..=i {
                let v = if i == j {
                    diagonal(i)
                } else {
                    off / (1.0 + (i + 2 * j) as f64)
                };
                a.add(i, j, v);
            }
        }
        a
    }

    #[test]
    fn pivots_give_the_determinant_and_inertia_of_the_dense_matrix() {
        let mut a = sample(9, 3, |i| (i as f64 - 3.5) * 2.0, 1.0);
        let dense = a.to_dense();
        let det = dense.determinant();
        let negatives = crate::model::eigen::symmetric_eigen(&dense)
            .unwrap()
            .eigenvalues
            .iter()
            .filter(|v| **v < 0.0)
            .count();
        let (mut prod, mut neg) = (1.0, 0);
        a.eliminate(|d| {
            prod *= d;
            neg += usize::from(d < 0.0);
        });
        assert!((prod - det).abs() < 1e-10 * det.abs());
        assert_eq!(neg, negatives);
    }

    #[test]
    fn the_band_solve_and_product_agree_with_the_dense_matrix() {
        let n = 11;
        let a = sample(n, 3, |i| (i as f64 - 4.5) * 3.0, 0.7);
        let dense = a.to_dense();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() + 0.2).collect();
        let b = a.mul_vec(&x);
        let db = &dense * nalgebra::DVector::from_column_slice(&x);
        assert!(b.iter().zip(db.iter()).all(|(p, q)| (p - q).abs() < 1e-13));
        let mut y = b.clone();
        a.ldlt().solve(&mut y);
        assert!(
            y.iter().zip(&x).all(|(p, q)| (p - q).abs() < 1e-11),
            "{y:?}"
        );
    }
}
