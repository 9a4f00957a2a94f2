//! A symmetric banded matrix with an LDLᵀ factorisation without pivoting: solves for the
//! shift-invert subspace iteration and negative-pivot counts (Sylvester's inertia) for the
//! completeness check.

#[derive(Debug, Clone)]
pub(crate) struct Banded {
    pub n: usize,
    pub bw: usize,
    /// Row i holds A[i][i−bw..=i] (lower band, diagonal last).
    data: Vec<f64>,
}

impl Banded {
    pub fn zeros(n: usize, bw: usize) -> Banded {
        Banded {
            n,
            bw,
            data: vec![0.0; n * (bw + 1)],
        }
    }

    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(j <= i && i - j <= self.bw);
        i * (self.bw + 1) + (self.bw - (i - j))
    }

    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.bw {
            0.0
        } else {
            self.data[self.idx(i, j)]
        }
    }

    /// Adds to A[i][j] (and so to A[j][i]).
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        let k = self.idx(i, j);
        self.data[k] += v;
    }

    /// a·self + b·other (same shape).
    pub fn combine(&self, a: f64, other: &Banded, b: f64) -> Banded {
        let data = self
            .data
            .iter()
            .zip(&other.data)
            .map(|(x, y)| a * x + b * y)
            .collect();
        Banded {
            n: self.n,
            bw: self.bw,
            data,
        }
    }

    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        for v in y.iter_mut() {
            *v = 0.0;
        }
        for i in 0..self.n {
            let lo = i.saturating_sub(self.bw);
            for j in lo..=i {
                let a = self.data[self.idx(i, j)];
                y[i] += a * x[j];
                if j != i {
                    y[j] += a * x[i];
                }
            }
        }
    }

    /// LDLᵀ in place (L unit lower, stored below the diagonal; D on it).
    pub fn factor(mut self) -> Ldl {
        let (n, bw) = (self.n, self.bw);
        let mut negatives = 0;
        for k in 0..n {
            let kk = self.idx(k, k);
            let mut d = self.data[kk];
            if d == 0.0 {
                d = f64::MIN_POSITIVE;
                self.data[kk] = d;
            }
            if d < 0.0 {
                negatives += 1;
            }
            let end = (k + bw + 1).min(n);
            // Column k of A below the diagonal, before it is overwritten by L.
            let col: Vec<f64> = (k + 1..end).map(|i| self.data[self.idx(i, k)]).collect();
            for (a, i) in (k + 1..end).enumerate() {
                let lik = col[a] / d;
                if lik != 0.0 {
                    for (b, j) in (k + 1..=i).enumerate() {
                        let ij = self.idx(i, j);
                        self.data[ij] -= lik * col[b];
                    }
                }
                let ik = self.idx(i, k);
                self.data[ik] = lik;
            }
        }
        Ldl { m: self, negatives }
    }
}

pub(crate) struct Ldl {
    m: Banded,
    pub negatives: usize,
}

impl Ldl {
    /// (ln |det A|, sign of det A) from the pivots.
    pub fn log_det(&self) -> (f64, f64) {
        let mut sign = 1.0;
        let mut log = 0.0;
        for i in 0..self.m.n {
            let d = self.m.data[self.m.idx(i, i)];
            if d < 0.0 {
                sign = -sign;
            }
            log += d.abs().max(f64::MIN_POSITIVE).ln();
        }
        (log, sign)
    }

    // Index loops: the triangular solves read as their formulas, b_i −= L_ij b_j.
    #[allow(clippy::needless_range_loop)]
    pub fn solve(&self, b: &mut [f64]) {
        let (n, bw) = (self.m.n, self.m.bw);
        for i in 0..n {
            let lo = i.saturating_sub(bw);
            let mut s = b[i];
            for j in lo..i {
                s -= self.m.data[self.m.idx(i, j)] * b[j];
            }
            b[i] = s;
        }
        for (i, v) in b.iter_mut().enumerate() {
            *v /= self.m.data[self.m.idx(i, i)];
        }
        for i in (0..n).rev() {
            let end = (i + bw + 1).min(n);
            let mut s = b[i];
            for j in i + 1..end {
                s -= self.m.data[self.m.idx(j, i)] * b[j];
            }
            b[i] = s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_and_counts_inertia() {
        let mut a = Banded::zeros(4, 1);
        for i in 0..4 {
            a.add(i, i, [4.0, -3.0, 5.0, 2.0][i]);
        }
        for i in 1..4 {
            a.add(i, i - 1, 1.0);
        }
        let x = [1.0, 2.0, 3.0, 4.0];
        let mut b = vec![0.0; 4];
        a.mul(&x, &mut b);
        let f = a.clone().factor();
        f.solve(&mut b);
        for i in 0..4 {
            assert!((b[i] - x[i]).abs() < 1e-12);
        }
        let dense = nalgebra::DMatrix::from_fn(4, 4, |i, j| a.get(i, j));
        let neg = dense
            .symmetric_eigenvalues()
            .iter()
            .filter(|v| **v < 0.0)
            .count();
        assert_eq!(f.negatives, neg);
    }
}
