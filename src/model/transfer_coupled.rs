//! The transfer matrix exp(Â) of a coupled (shaft and sleeve) zone without the Taylor series
//! of [`super::expm`]: the coupled zone's 8×8 exponential was 12–17 % of an identification's
//! CPU (issue 29), inside every Sturm count and every deflection at a point.
//!
//! The scaled system matrix (see [`super::field::system_coupled`]; state [Ŵs, Φs, Ŵa, Φa,
//! V̂s, M̂s, V̂a, M̂a]) is two single-beam patterns (s, e, c, d per beam, as in
//! [`super::transfer`]) joined by the contact springs k = k_w l⁴/EI_r and t = k_θ l²/EI_r in
//! its lower-left block. It is Hamiltonian, so its characteristic polynomial is even,
//! p(λ²) with the quartic
//!
//! ```text
//! p(μ) = μ⁴ − e₁μ³ + e₂μ² − e₃μ + e₄,
//! e₁ = σ_s + σ_a,                  σ_i = e_i d_i + s_i c_i,  q_i = e_i c_i (1 + s_i d_i),
//! e₂ = σ_s σ_a + q_s + q_a − e_s e_a t² − s_s s_a k²,
//! e₃ = σ_s q_a + σ_a q_s − e_s e_a t² (s_s c_s + s_a c_a) − s_s s_a k² (e_s d_s + e_a d_a)
//!      − 2 e_s e_a k t − k² (e_a s_s + e_s s_a),
//! e₄ = e_s e_a (c_s c_a − k²) ((1 + s_s d_s)(1 + s_a d_a) − s_s s_a t²)
//! ```
//!
//! (expanded symbolically from det(λI − Â); with k = t = 0 it is the product of the two beams'
//! λ⁴ − σλ² + q). By Cayley–Hamilton p(Â²) = 0, and with C(μ) = cosh √μ, S(μ) = sinh √μ/√μ,
//! exp(Â) = C(Â²) + Â S(Â²) = P(B) + Â Q(B), B = Â², where P and Q are C and S reduced modulo
//! p: cubics whose coefficients are Σ_n α_n/(2n)! and Σ_n α_n/(2n+1)! over the coefficients
//! α_n of μⁿ mod p (μ⁴ ≡ e₁μ³ − e₂μ² + e₃μ − e₄). No root is formed, so repeated and complex
//! roots (the contact's relative motion below its own frequency) need no special case. The
//! series has the terms of C and S at the roots' modulus, so it is summed only where that is
//! moderate ([`ROOT_LIMIT`]); beyond, the caller falls back on the Taylor series.

use super::field::Scalar;
use nalgebra::SMatrix;

/// Largest bound on the roots' modulus (Fujiwara's, from e₁..e₄) for which the series is
/// summed: there the largest term of C and S is at most cosh 6 ≈ 200 times the first, so the
/// sums keep all but two or three digits, and the mesh's stretches (growth at most e² and no
/// clamped-clamped mode: |μ| up to about 25) stay inside it.
pub(crate) const ROOT_LIMIT: f64 = 36.0;
/// Most terms of the series: at |μ| ≤ 36, 36ⁿ/(2n)! · (n+3)³/6 < 1e-22 for n = 30.
const MAX_TERMS: usize = 30;

/// The contact-coupled pattern's entries (s, e, c, d of each beam, shaft first, and k, t).
struct Entries<T> {
    beam: [[T; 4]; 2],
    k: T,
    t: T,
}

fn entries<T: Scalar>(a: &SMatrix<T, 8, 8>) -> Entries<T> {
    let beam =
        |w: usize, phi: usize, v: usize, m: usize| [a[(w, v)], a[(phi, m)], a[(v, w)], a[(m, phi)]];
    Entries {
        beam: [beam(0, 1, 4, 5), beam(2, 3, 6, 7)],
        k: -a[(4, 2)],
        t: -a[(5, 3)],
    }
}

/// (e₁, e₂, e₃, e₄) of the quartic p above.
fn invariants<T: Scalar>(x: &Entries<T>) -> [T; 4] {
    let [[ss, es, cs, ds], [sa, ea, ca, da]] = x.beam;
    let (k, t) = (x.k, x.t);
    let one = T::one();
    let (sig_s, sig_a) = (es * ds + ss * cs, ea * da + sa * ca);
    let (q_s, q_a) = (es * cs * (one + ss * ds), ea * ca * (one + sa * da));
    let (et2, sk2) = (es * ea * t * t, ss * sa * k * k);
    let e1 = sig_s + sig_a;
    let e2 = sig_s * sig_a + q_s + q_a - et2 - sk2;
    let e3 = sig_s * q_a + sig_a * q_s
        - et2 * (ss * cs + sa * ca)
        - sk2 * (es * ds + ea * da)
        - es * ea * k * t * T::from_real(2.0)
        - k * k * (ea * ss + es * sa);
    let e4 = es * ea * (cs * ca - k * k) * ((one + ss * ds) * (one + sa * da) - ss * sa * t * t);
    [e1, e2, e3, e4]
}

/// Fujiwara's bound on the moduli of the roots of μ⁴ − e₁μ³ + e₂μ² − e₃μ + e₄.
fn root_bound<T: Scalar>(e: &[T; 4]) -> f64 {
    let m = |x: T| x.modulus();
    2.0 * m(e[0])
        .max(m(e[1]).sqrt())
        .max(m(e[2]).cbrt())
        .max((0.5 * m(e[3])).powf(0.25))
}

/// The coefficients of P and Q (C and S modulo p), lowest power first, or `None` where the
/// roots are beyond [`ROOT_LIMIT`].
fn reduced<T: Scalar>(e: &[T; 4]) -> Option<([T; 4], [T; 4])> {
    let bound = root_bound(e);
    if !(bound <= ROOT_LIMIT) {
        return None;
    }
    let zero = T::zero();
    let mut alpha = [T::one(), zero, zero, zero];
    let (mut p, mut q) = ([zero; 4], [zero; 4]);
    // 1/(2n)! and 1/(2n+1)! as the terms go.
    let mut f = 1.0;
    // μ⁴ mod p.
    let top = [-e[3], e[2], -e[1], e[0]];
    for n in 0..MAX_TERMS {
        let g = f / (2 * n + 1) as f64;
        for j in 0..4 {
            p[j] += alpha[j] * T::from_real(f);
            q[j] += alpha[j] * T::from_real(g);
        }
        let size = alpha.iter().map(|x| x.modulus()).fold(0.0, f64::max);
        // Past the largest term (n > √bound) the terms fall faster than geometrically.
        if n as f64 > bound.sqrt() + 2.0 && size * f < 1e-18 {
            break;
        }
        let a3 = alpha[3];
        alpha = [
            top[0] * a3,
            alpha[0] + top[1] * a3,
            alpha[1] + top[2] * a3,
            alpha[2] + top[3] * a3,
        ];
        f = g / (2 * n + 2) as f64;
    }
    Some((p, q))
}

/// exp(Â) of a coupled zone's scaled system matrix ([`super::field::system_coupled`]: only
/// the entries of its pattern are read), or `None` where the roots are too large for the
/// series (use [`super::expm::expm`] there).
pub(crate) fn transfer_coupled<T: Scalar>(a: &SMatrix<T, 8, 8>) -> Option<SMatrix<T, 8, 8>> {
    let x = entries(a);
    let (p, q) = reduced(&invariants(&x))?;
    // Â has 16 nonzero entries and B = Â² 28 (in fixed places), so every product below is a
    // sparse one times a dense one, row by row (rows kept contiguous): B² = B B, B³ = B B²,
    // Â Q(B).
    let a: Rows<T> = std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)]));
    let b = times_sparse(&a, &PATTERN, &a);
    let b2 = times_sparse(&b, &SQUARE_PATTERN, &b);
    let b3 = times_sparse(&b, &SQUARE_PATTERN, &b2);
    let poly = |c: &[T; 4]| -> Rows<T> {
        let mut m = [[T::zero(); 8]; 8];
        for i in 0..8 {
            for j in 0..8 {
                m[i][j] = c[1] * b[i][j] + c[2] * b2[i][j] + c[3] * b3[i][j];
            }
            m[i][i] += c[0];
        }
        m
    };
    let aq = times_sparse(&a, &PATTERN, &poly(&q));
    let pb = poly(&p);
    let t = SMatrix::<T, 8, 8>::from_fn(|i, j| pb[i][j] + aq[i][j]);
    t.iter().all(|v| v.is_finite()).then_some(t)
}

/// An 8×8 matrix by rows.
type Rows<T> = [[T; 8]; 8];

/// The largest |Re λ| over the eigenvalues λ = ±√μ of a coupled zone's scaled system matrix
/// (the growth exponent the mesh's stretch counts come from), from the roots μ of its quartic:
/// the eigenvalues of p's 4×4 companion matrix, scaled by the roots' bound, in place of a
/// Schur decomposition of the 8×8 matrix. `None` where that iteration does not converge.
pub(crate) fn largest_real_part_coupled(a: &SMatrix<f64, 8, 8>) -> Option<f64> {
    let e = invariants(&entries(a));
    let r = root_bound(&e);
    if !(r.is_finite() && r > 0.0) {
        return (r == 0.0).then_some(0.0);
    }
    // p(r ν)/r⁴ = ν⁴ − (e₁/r)ν³ + (e₂/r²)ν² − (e₃/r³)ν + e₄/r⁴.
    let c = nalgebra::Matrix4::new(
        e[0] / r,
        -e[1] / (r * r),
        e[2] / (r * r * r),
        -e[3] / (r * r * r * r),
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
    );
    let schur = nalgebra::Schur::try_new(c, f64::EPSILON, 400)?;
    let nu = schur.complex_eigenvalues();
    Some(
        nu.iter()
            .map(|v| (v * r).sqrt().re.abs())
            .fold(0.0, f64::max),
    )
}

/// The nonzero entries of the coupled pattern: (row, column).
const PATTERN: [(usize, usize); 16] = [
    (0, 1),
    (0, 4),
    (1, 5),
    (4, 0),
    (4, 2),
    (5, 1),
    (5, 3),
    (5, 4),
    (2, 3),
    (2, 6),
    (3, 7),
    (6, 2),
    (6, 0),
    (7, 3),
    (7, 1),
    (7, 6),
];

/// The nonzero entries of B = Â² for Â of the coupled pattern (row i of B from the rows of
/// Â that row i of Â reaches).
const SQUARE_PATTERN: [(usize, usize); 28] = [
    (0, 5),
    (0, 0),
    (0, 2),
    (1, 1),
    (1, 3),
    (1, 4),
    (2, 7),
    (2, 2),
    (2, 0),
    (3, 3),
    (3, 1),
    (3, 6),
    (4, 1),
    (4, 4),
    (4, 3),
    (4, 6),
    (5, 5),
    (5, 7),
    (5, 0),
    (5, 2),
    (6, 3),
    (6, 6),
    (6, 1),
    (6, 4),
    (7, 7),
    (7, 5),
    (7, 2),
    (7, 0),
];

/// S M for S whose nonzero entries are at most those listed in `pattern` (row by row).
fn times_sparse<T: Scalar>(s: &Rows<T>, pattern: &[(usize, usize)], m: &Rows<T>) -> Rows<T> {
    let mut out = [[T::zero(); 8]; 8];
    for &(i, k) in pattern {
        let x = s[i][k];
        let (row, from) = (&mut out[i], &m[k]);
        for j in 0..8 {
            row[j] += x * from[j];
        }
    }
    out
}

#[cfg(test)]
#[path = "transfer_coupled_tests.rs"]
mod tests;
