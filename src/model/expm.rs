//! The matrix exponential of a small fixed-size real matrix, by scaling and squaring with a
//! truncated Taylor series. Used for zone transfer matrices exp(A l): it needs no eigenvector
//! basis, so it stays exact where A is defective (the spurious zeros of the paper's h(ω)).

use nalgebra::{ComplexField, SMatrix};

/// exp(A) for a real or complex matrix (complex for damped whirl).
pub(crate) fn expm<T: ComplexField<RealField = f64> + Copy, const N: usize>(
    a: &SMatrix<T, N, N>,
) -> SMatrix<T, N, N> {
    // 1-norm; after scaling to <= 1/4 a degree-10 Taylor polynomial is exact to ~6e-15.
    let norm = (0..N)
        .map(|j| a.column(j).iter().map(|x| x.modulus()).sum::<f64>())
        .fold(0.0, f64::max);
    let squarings = if norm > 0.25 {
        (norm / 0.25).log2().ceil() as i32
    } else {
        0
    };
    let b = a * T::from_real(0.5f64.powi(squarings));
    let id = SMatrix::<T, N, N>::identity();
    // Horner: I + B(I + B/2(I + B/3(...))).
    let mut e = id;
    for k in (1..=10).rev() {
        e = id + (b * e) / T::from_real(k as f64);
    }
    for _ in 0..squarings {
        e = e * e;
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix2;

    #[test]
    fn rotation_generator_exponentiates_to_rotation() {
        let t = 7.3;
        let a = Matrix2::new(0.0, -t, t, 0.0);
        let e = expm(&a);
        assert!((e[(0, 0)] - t.cos()).abs() < 1e-13);
        assert!((e[(1, 0)] - t.sin()).abs() < 1e-13);
    }

    #[test]
    fn defective_jordan_block_is_exact() {
        let a = Matrix2::new(2.0, 1.0, 0.0, 2.0);
        let e = expm(&a);
        let x = 2f64.exp();
        assert!((e[(0, 0)] - x).abs() < 1e-13 * x);
        assert!((e[(0, 1)] - x).abs() < 1e-13 * x);
        assert!(e[(1, 0)].abs() < 1e-14);
    }
}
