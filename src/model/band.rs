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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pivots_give_the_determinant_and_inertia_of_the_dense_matrix() {
        let n = 9;
        let bw = 3;
        let mut a = SymmetricBand::<f64>::zeros(n, bw);
        for i in 0..n {
            for j in i.saturating_sub(bw)..=i {
                let v = if i == j {
                    (i as f64 - 3.5) * 2.0
                } else {
                    1.0 / (1.0 + (i + 2 * j) as f64)
                };
                a.add(i, j, v);
            }
        }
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
}
