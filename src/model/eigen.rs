//! Dense eigenvalue and singular-value routines with an iteration limit.
//!
//! nalgebra's `complex_eigenvalues`, `svd` and `symmetric_eigen` iterate without a limit and
//! can loop forever on some matrices (nalgebra issues #611, #764, #1528; a rotor with
//! ρ_a = 9000.000000000004 kg/m³ hung `modes` in the Schur iteration of one zone matrix). Every
//! call here goes through the `try_` constructors with a limit proportional to the size, and
//! where an answer only has to be an upper bound, a bound that needs no iteration is the
//! fallback.

use nalgebra::{DMatrix, SMatrix, Schur, SymmetricEigen, SVD};
use num_complex::Complex64;

/// Iterations allowed per row: Francis QR and Golub–Kahan take 2–4 sweeps per eigenvalue on
/// ordinary matrices, so 100 per row only stops a stagnating iteration.
const ITERATIONS_PER_ROW: usize = 100;

fn limit(n: usize) -> usize {
    ITERATIONS_PER_ROW * n.max(1)
}

/// Eigenvalues of a real square matrix, or `None` when the Schur iteration does not converge
/// within its limit.
pub(crate) fn complex_eigenvalues(a: &DMatrix<f64>) -> Option<Vec<Complex64>> {
    // `Schur::complex_eigenvalues` only reads the converged quasi-triangular factor; the
    // iteration is the `try_new` above it, with its limit.
    // Where the shifted QR stalls, the transpose (the same eigenvalues) takes another path
    // through the iteration (the LSCF sweep met one such 8×8 matrix in 300 noise draws).
    Schur::try_new(a.clone(), f64::EPSILON, limit(a.nrows()))
        .or_else(|| Schur::try_new(a.transpose(), f64::EPSILON, limit(a.nrows())))
        .map(|s| s.complex_eigenvalues().iter().copied().collect())
}

/// Singular values (any order), or `None` past the iteration limit.
pub(crate) fn singular_values<T>(a: &DMatrix<T>) -> Option<Vec<f64>>
where
    T: nalgebra::ComplexField<RealField = f64>,
{
    SVD::try_new_unordered(
        a.clone(),
        false,
        false,
        f64::EPSILON,
        limit(a.nrows().max(a.ncols())),
    )
    .map(|s| s.singular_values.iter().copied().collect())
}

/// The SVD with V* (for null vectors), or `None` past the iteration limit.
pub(crate) fn svd_with_v(
    a: &DMatrix<Complex64>,
) -> Option<SVD<Complex64, nalgebra::Dyn, nalgebra::Dyn>> {
    SVD::try_new_unordered(a.clone(), false, true, f64::EPSILON, limit(a.nrows()))
}

/// The symmetric eigendecomposition, or `None` past the iteration limit.
pub(crate) fn symmetric_eigen(a: &DMatrix<f64>) -> Option<SymmetricEigen<f64, nalgebra::Dyn>> {
    SymmetricEigen::try_new(a.clone(), f64::EPSILON, limit(a.nrows()))
}

/// An upper bound on the spectral radius of `a` that needs no eigenvalues: the ∞-norm of
/// D A D⁻¹ after Osborne's balancing (powers of two, a fixed number of sweeps). Any diagonal
/// similarity keeps the eigenvalues, and every induced norm bounds the spectral radius; the
/// balancing brings the bound close to it for the graded matrices of the field equations
/// (the cyclic beam matrix balances to exactly its spectral radius).
pub(crate) fn spectral_radius_bound<const N: usize>(a: &SMatrix<f64, N, N>) -> f64 {
    let mut b = *a;
    for _ in 0..16 {
        let mut changed = false;
        for i in 0..N {
            let c: f64 = (0..N).filter(|&j| j != i).map(|j| b[(j, i)].abs()).sum();
            let r: f64 = (0..N).filter(|&j| j != i).map(|j| b[(i, j)].abs()).sum();
            if !(c > 0.0 && r > 0.0 && c.is_finite() && r.is_finite()) {
                continue;
            }
            // The power of two f closest to sqrt(r / c) equalises column i and row i.
            let f = 2f64.powi(((r / c).log2() / 2.0).round() as i32);
            if f != 1.0 && (c * f + r / f) < 0.95 * (c + r) {
                for j in 0..N {
                    b[(j, i)] *= f;
                    b[(i, j)] /= f;
                }
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    (0..N)
        .map(|i| (0..N).map(|j| b[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The largest |Re λ| over the eigenvalues of `a`: exact where the Schur iteration converges,
/// else the balanced-norm bound (never smaller than the exact value).
pub(crate) fn largest_real_part<const N: usize>(a: &SMatrix<f64, N, N>) -> f64 {
    let d = DMatrix::from_fn(N, N, |i, j| a[(i, j)]);
    match complex_eigenvalues(&d) {
        Some(l) => l.iter().map(|e| e.re.abs()).fold(0.0, f64::max),
        None => spectral_radius_bound(a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;

    #[test]
    fn balanced_bound_of_the_cyclic_beam_matrix_is_its_spectral_radius() {
        // W' = Φ, Φ' = M, M' = −V, V' = −β⁴ W: λ⁴ = β⁴, so λ = ±β, ±iβ.
        let beta4: f64 = 1e8;
        let mut a = Matrix4::zeros();
        a[(0, 1)] = 1.0;
        a[(1, 3)] = 1.0;
        a[(3, 2)] = -1.0;
        a[(2, 0)] = -beta4;
        let beta = beta4.powf(0.25);
        let bound = spectral_radius_bound(&a);
        assert!(bound >= beta * (1.0 - 1e-12), "{bound} < {beta}");
        assert!(bound <= 2.0 * beta, "{bound} > 2 {beta}");
        // Four eigenvalues of one modulus: the Schur iteration resolves them to ~1e-9 (or,
        // past its limit, the bound is returned); either way within 1e-6 of β or above it.
        let r = largest_real_part(&a);
        assert!(r >= beta * (1.0 - 1e-6) && r <= bound, "{r}");
    }

    #[test]
    fn bound_is_never_below_the_largest_real_part() {
        // A seeded family of graded matrices like the coupled field matrix.
        let mut rng = crate::rng::XorShift64::from_state(0x2545_f491_4f6c_dd1d);
        let mut next = || rng.next_f64();
        for _ in 0..200 {
            let a = nalgebra::Matrix6::from_fn(|_, _| {
                let x = next();
                if x < 0.5 {
                    0.0
                } else {
                    (next() - 0.5) * 10f64.powf(8.0 * next() - 4.0)
                }
            });
            let bound = spectral_radius_bound(&a);
            let exact = largest_real_part(&a);
            assert!(bound >= exact * (1.0 - 1e-12), "{bound} < {exact}");
        }
    }
}
