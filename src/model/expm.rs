//! The matrix exponential of a small fixed-size real or complex matrix, by scaling and
//! squaring with a truncated Taylor series. Used for zone transfer matrices exp(A l): it needs
//! no eigenvector basis, so it stays exact where A is defective (the spurious zeros of the
//! paper's h(ω)).
//!
//! The Taylor polynomial has degree 19 and is evaluated by the Paterson–Stockmeyer scheme
//! (B², B³, B⁴, then Horner in B⁴ over blocks of four terms): seven matrix products, where
//! Horner's rule would need nineteen. After scaling to ‖B‖₁ ≤ 1 the truncation error is at
//! most Σ_{k≥20} 1/k! < 4.2e-19 relative to ‖exp(B)‖ ≥ e^{−1}, far below the rounding of the
//! products; Al-Mohy and Higham (2011, Table 3.1) allow ‖B‖ up to about 1.4 for degree 20 at
//! double precision, so θ = 1 keeps a margin. Against the former degree-10 Horner scheme
//! scaled to 1/4 this saves two squarings and three products per exponential, and the fewer
//! squarings round less.

use nalgebra::{ComplexField, SMatrix};

/// Largest 1-norm of the scaled matrix B = A/2^s.
const THETA: f64 = 1.0;
/// 1/k! for k = 0..=19.
const INV_FACTORIAL: [f64; 20] = {
    let mut c = [1.0; 20];
    let mut k = 1;
    while k < 20 {
        c[k] = c[k - 1] / k as f64;
        k += 1;
    }
    c
};

/// exp(A) for a real or complex matrix (complex for damped whirl).
pub(crate) fn expm<T: ComplexField<RealField = f64> + Copy, const N: usize>(
    a: &SMatrix<T, N, N>,
) -> SMatrix<T, N, N> {
    let norm = (0..N)
        .map(|j| a.column(j).iter().map(|x| x.modulus()).sum::<f64>())
        .fold(0.0, f64::max);
    let squarings = if norm > THETA {
        (norm / THETA).log2().ceil() as i32
    } else {
        0
    };
    let b = a * T::from_real(0.5f64.powi(squarings));
    let id = SMatrix::<T, N, N>::identity();
    let b2 = b * b;
    let b3 = b2 * b;
    let b4 = b2 * b2;
    // Block j of the polynomial: Σ_{i<4} B^i / (4j + i)!.
    let block = |j: usize| {
        let c = |i: usize| T::from_real(INV_FACTORIAL[4 * j + i]);
        id * c(0) + b * c(1) + b2 * c(2) + b3 * c(3)
    };
    let mut e = block(4);
    for j in (0..4).rev() {
        e = block(j) + b4 * e;
    }
    for _ in 0..squarings {
        e = e * e;
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix4, Vector4};
    use num_complex::Complex64;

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

    #[test]
    fn similar_diagonal_matrices_exponentiate_through_their_eigenvalues() {
        // A = V D V⁻¹ with real eigenvalues of both signs and sizes (a beam's field matrix has
        // a growing and a decaying pair): exp(A) = V e^D V⁻¹ to 1e-13 of its norm.
        let v = Matrix4::new(
            1.0, 0.3, -0.2, 0.1, 0.2, 1.0, 0.4, -0.3, -0.1, 0.5, 1.0, 0.2, 0.3, -0.2, 0.1, 1.0,
        );
        let vi = v.try_inverse().unwrap();
        for scale in [0.01, 0.3, 1.0, 3.0, 12.0] {
            let d = Vector4::new(2.5, -2.5, 0.7, -1.9) * scale;
            let a = v * Matrix4::from_diagonal(&d) * vi;
            let exact = v * Matrix4::from_diagonal(&d.map(f64::exp)) * vi;
            let err = (expm(&a) - exact).norm() / exact.norm();
            assert!(err < 1e-13, "scale {scale}: relative error {err:e}");
        }
    }

    #[test]
    fn complex_arguments_follow_euler() {
        let z = Complex64::new(-0.4, 5.1);
        let a = Matrix2::new(z, Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0), -z);
        let e = expm(&a);
        assert!((e[(0, 0)] - z.exp()).norm() < 1e-13 * z.exp().norm());
        assert!((e[(1, 1)] - (-z).exp()).norm() < 1e-13 * (-z).exp().norm());
    }
}
