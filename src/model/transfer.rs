//! The transfer matrix exp(Â) of a single-beam zone in closed form, in place of the Taylor
//! series of [`super::expm`] on the hot path of every Sturm count.
//!
//! The scaled system matrix of one beam (see [`super::field`]) has six entries,
//!
//! ```text
//!       ⎡ 0  1  s  0 ⎤      s = EI_r/(κGA l²),  e = EI_r/EI,
//! Â  =  ⎢ 0  0  0  e ⎥      c = (k_w − ρAω²) l⁴/EI_r,
//!       ⎢ c  0  0  0 ⎥      d = (k_θ − ρI(ω² − 2γω)) l²/EI_r,
//!       ⎣ 0  d −1  0 ⎦
//! ```
//!
//! and its characteristic polynomial is even, λ⁴ − σλ² + q with σ = ed + sc and
//! q = ec(1 + sd) (the Timoshenko beam's frequency equation, eq. 1 of the paper, at Ω = 0).
//! So Â² has the two eigenvalues μ₁,₂ (the roots of μ² − σμ + q) and, by Cayley–Hamilton,
//! (Â² − μ₁)(Â² − μ₂) = 0. With the entire functions C(μ) = cosh √μ and S(μ) = sinh √μ / √μ
//! (cos and sin/· for μ < 0), exp(λ) = C(λ²) + λ S(λ²), and a function of Â² is its linear
//! interpolant at μ₁, μ₂ (Lagrange–Sylvester):
//!
//! ```text
//! exp(Â) = C(Â²) + Â S(Â²) = c₀ I + s₀ Â + c₁ Â² + s₁ Â³,
//! c₁ = C[μ₁, μ₂],  c₀ = C(μ₁) − μ₁ c₁   (divided differences; likewise s₀, s₁ from S).
//! ```
//!
//! The divided differences cancel where the μ are small (low frequency, short stretch): there
//! they are summed as series in σ and q alone, C[μ₁, μ₂] = Σ_{k≥1} h_{k−1}/(2k)! with the
//! complete symmetric polynomials h_m = σh_{m−1} − q h_{m−2}, so no root and no difference is
//! formed. Where the roots are large but close (never for a real beam at a real frequency: the
//! discriminant is (ed − sc)² − 4ec ≥ 0 with c ≤ 0, and its square root is at least the larger
//! root's fraction computed below) the caller falls back on the Taylor series.

use super::field::Scalar;
use nalgebra::SMatrix;

/// Largest root modulus |μ| summed by the series (then |h_m| ≤ m + 1).
const SERIES_LIMIT: f64 = 1.0;
/// Terms of the series (k = 1..=TERMS): the first left out is at most 10/20! = 4e-18, and
/// the rest shrink faster, against c₀ ≈ 1, c₁ ≈ 1/2, s₁ ≈ 1/6.
const TERMS: usize = 9;
/// Smallest |μ₁ − μ₂| / max |μ| for the divided differences: each loses at most a factor
/// 1/SEPARATION of digits relative to the terms it multiplies.
const SEPARATION: f64 = 0.01;

/// 1/k! for k = 0..2·TERMS+2.
const INV_FACTORIAL: [f64; 2 * TERMS + 2] = {
    let mut c = [1.0; 2 * TERMS + 2];
    let mut k = 1;
    while k < 2 * TERMS + 2 {
        c[k] = c[k - 1] / k as f64;
        k += 1;
    }
    c
};

/// exp(Â) of a single beam's scaled system matrix, or `None` where its two μ are too close
/// to interpolate between (use [`super::expm::expm`] there). Only the six entries of the
/// layout above are read: `a` must be a [`super::field::system_single`] matrix.
pub(crate) fn transfer_single<T: Scalar>(a: &SMatrix<T, 4, 4>) -> Option<SMatrix<T, 4, 4>> {
    let (sigma, q) = invariants(a);
    let (c0, s0, c1, s1) = if by_series(sigma, q) {
        series(sigma, q)
    } else {
        let root = (sigma * sigma - q * T::from_real(4.0)).try_sqrt()?;
        // The larger root without cancellation, the other from the product.
        let half = T::from_real(0.5);
        let m1 = if (sigma + root).modulus() >= (sigma - root).modulus() {
            (sigma + root) * half
        } else {
            (sigma - root) * half
        };
        if m1.modulus() == 0.0 {
            return None;
        }
        let m2 = q / m1;
        let gap = m1 - m2;
        if gap.modulus() < SEPARATION * m1.modulus().max(m2.modulus()) {
            return None;
        }
        let (cm1, sm1) = m1.even_pair();
        let (cm2, sm2) = m2.even_pair();
        let c1 = (cm1 - cm2) / gap;
        let s1 = (sm1 - sm2) / gap;
        (
            (m1 * cm2 - m2 * cm1) / gap,
            (m1 * sm2 - m2 * sm1) / gap,
            c1,
            s1,
        )
    };
    // c₀ I + s₀ Â + c₁ Â² + s₁ Â³ entry by entry: Â², Â³ of the six-entry pattern above
    // (even i + j from I and Â², odd from Â and Â³).
    let (s, e, c, d) = (a[(0, 2)], a[(1, 3)], a[(2, 0)], a[(3, 1)]);
    let (sc, ed) = (s * c, e * d);
    let t = SMatrix::<T, 4, 4>::new(
        c0 + c1 * sc,
        s0 + s1 * (sc + ed),
        s0 * s + s1 * (s * sc - e),
        c1 * e,
        -(s1 * e * c),
        c0 + c1 * ed,
        -(c1 * e),
        e * (s0 + s1 * ed),
        c * (s0 + s1 * sc),
        c1 * c,
        c0 + c1 * sc,
        s1 * c * e,
        -(c1 * c),
        s0 * d + s1 * (d * ed - c),
        -(s0 + s1 * (sc + ed)),
        c0 + c1 * ed,
    );
    t.iter().all(|x| x.is_finite()).then_some(t)
}

/// The largest |Re λ| over the eigenvalues λ = ±√μ₁, ±√μ₂ of a single beam's scaled system
/// matrix (the growth exponent of the mesh's stretch counts), from μ² − σμ + q = 0 in place of
/// a Schur decomposition; `None` where the roots are not finite.
pub(crate) fn largest_real_part_single(a: &SMatrix<f64, 4, 4>) -> Option<f64> {
    use num_complex::Complex64;
    let (sigma, q) = invariants(a);
    let root = Complex64::new(sigma * sigma - 4.0 * q, 0.0).sqrt();
    // The larger root without cancellation, the other from the product.
    let m1 = if sigma >= 0.0 {
        (sigma + root) * 0.5
    } else {
        (sigma - root) * 0.5
    };
    let m2 = if m1.norm() > 0.0 {
        q / m1
    } else {
        Complex64::new(0.0, 0.0)
    };
    let g = m1.sqrt().re.abs().max(m2.sqrt().re.abs());
    g.is_finite().then_some(g)
}

/// σ = μ₁ + μ₂ and q = μ₁μ₂ of a single beam's scaled system matrix.
fn invariants<T: Scalar>(a: &SMatrix<T, 4, 4>) -> (T, T) {
    let (s, e, c, d) = (a[(0, 2)], a[(1, 3)], a[(2, 0)], a[(3, 1)]);
    (e * d + s * c, e * c * (T::one() + s * d))
}

/// Whether both roots are within [`SERIES_LIMIT`] (|μ| ≤ |σ| + √|q| bounds them).
fn by_series<T: Scalar>(sigma: T, q: T) -> bool {
    sigma.modulus() + q.modulus().sqrt() <= SERIES_LIMIT
}

/// (c₀, s₀, c₁, s₁) summed from σ = μ₁ + μ₂ and q = μ₁μ₂: with h₋₁ = 0, h₀ = 1 and
/// h_m = σh_{m−1} − q h_{m−2}, (μ₁^k − μ₂^k)/(μ₁ − μ₂) = h_{k−1} and
/// (μ₁μ₂^k − μ₂μ₁^k)/(μ₁ − μ₂) = −q h_{k−2}.
fn series<T: Scalar>(sigma: T, q: T) -> (T, T, T, T) {
    let f = |k: usize| T::from_real(INV_FACTORIAL[k]);
    let (mut c0, mut s0, mut c1, mut s1) = (T::zero(), T::zero(), T::zero(), T::zero());
    // h[k−2], h[k−1] entering term k.
    let (mut h_prev, mut h) = (T::zero(), T::one());
    for k in 1..=TERMS {
        // Term k: c₁ += h_{k−1}/(2k)!, c₀ −= q h_{k−2}/(2k)! (h_{k−2} = h_prev).
        c1 += h * f(2 * k);
        s1 += h * f(2 * k + 1);
        c0 -= q * h_prev * f(2 * k);
        s0 -= q * h_prev * f(2 * k + 1);
        let next = sigma * h - q * h_prev;
        h_prev = h;
        h = next;
    }
    (c0 + T::one(), s0 + T::one(), c1, s1)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::eigen::largest_real_part;
    use super::super::expm::expm;
    use super::super::field::{system_single, ComplexHarmonic, Harmonic};
    use super::super::section::BeamProperties;
    use super::*;
    use num_complex::Complex64;

    /// A deterministic stream of uniform numbers in [0, 1) (a 64-bit LCG; its top bits).
    pub(crate) struct Draws(pub(crate) u64);
    impl Draws {
        pub(crate) fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        pub(crate) fn between(&mut self, lo: f64, hi: f64) -> f64 {
            lo * (hi / lo).powf(self.next())
        }
    }

    /// A steel or aluminium section of 10-300 mm diameter, solid or hollow, Timoshenko or
    /// Euler–Bernoulli, and one of its stretches: 1 mm to 1 m long.
    fn section(r: &mut Draws) -> (BeamProperties, f64) {
        let (e, rho) = if r.next() < 0.5 {
            (210e9, 7800.0)
        } else {
            (70e9, 2700.0)
        };
        let d = r.between(0.01, 0.3);
        let di = if r.next() < 0.5 {
            0.0
        } else {
            d * r.between(0.1, 0.9)
        };
        let area = std::f64::consts::PI / 4.0 * (d * d - di * di);
        let inertia = std::f64::consts::PI / 64.0 * (d.powi(4) - di.powi(4));
        let timoshenko = r.next() < 0.75;
        let b = BeamProperties {
            ei: e * inertia,
            kga: if timoshenko {
                0.85 * e / 2.6 * area
            } else {
                f64::INFINITY
            },
            rho_a: rho * area,
            rho_i: if timoshenko { rho * inertia } else { 0.0 },
        };
        (b, d * r.between(0.05, 20.0))
    }

    /// ‖Â‖₁ up to which the Taylor series scales by at most 2⁶ and keeps 1e-13 itself.
    const MODERATE: f64 = 64.0;

    /// ‖a‖₁ (the largest column sum of moduli), for the 4×4 and the coupled 8×8 tests.
    pub(crate) fn norm1<T: Scalar, const N: usize>(a: &SMatrix<T, N, N>) -> f64 {
        (0..N)
            .map(|j| a.column(j).iter().map(|x| x.modulus()).sum::<f64>())
            .fold(0.0, f64::max)
    }

    /// ‖x − y‖_F / ‖y‖_F of the moduli.
    pub(crate) fn relative<T: Scalar, const N: usize>(
        x: &SMatrix<T, N, N>,
        y: &SMatrix<T, N, N>,
    ) -> f64 {
        (x - y).map(|v| v.modulus()).norm() / y.map(|v| v.modulus()).norm()
    }

    #[test]
    fn closed_form_agrees_with_the_taylor_series_over_random_sections_and_frequencies() {
        // The zone's own reference stiffness (as element_stiffness uses), frequencies from 0
        // (the small-argument limit, where the divided differences would cancel) through
        // the band a mesh allows (no growth beyond e² and no clamped-clamped mode in a
        // stretch: |μ| up to about 25), spinning both ways.
        let mut r = Draws(29);
        let (mut worst, mut direct, mut series_used, mut fallbacks) = (0.0f64, 0, 0, 0);
        let (mut worst_large, mut large) = (0.0f64, 0);
        for _ in 0..4000 {
            let (b, l) = section(&mut r);
            // ω up to where (ρA/EI)ω²l⁴ = 25 (|μ| ≈ 25), a third of the draws tiny.
            let top = (25.0 * b.ei / (b.rho_a * l.powi(4))).sqrt();
            let omega = if r.next() < 0.33 {
                top * r.between(1e-9, 1e-2)
            } else {
                top * r.next()
            };
            let gyro = (r.next() - 0.5) * 2.0 * omega;
            let h = Harmonic { omega, gyro };
            // Cut as the mesh cuts: no exponential grows by more than e² across a stretch.
            let growth = largest_real_part(&system_single(&b, l, b.ei, h));
            let l = l / (growth / 2.0).ceil().max(1.0);
            let a = system_single(&b, l, b.ei, h);
            let reference = expm(&a);
            match transfer_single(&a) {
                Some(t) => {
                    let (sigma, q) = invariants(&a);
                    if by_series(sigma, q) {
                        series_used += 1;
                    } else {
                        direct += 1;
                    }
                    let rr = relative(&t, &reference);
                    if norm1(&a) <= MODERATE {
                        worst = worst.max(rr);
                    } else {
                        large += 1;
                        worst_large = worst_large.max(rr);
                    }
                }
                None => fallbacks += 1,
            }
        }
        // Beyond ‖Â‖₁ = 64 the Taylor series squares eight times or more and drifts to ~1e-12
        // (the closed form is the nearer there: the next test); the two still agree to 1e-11.
        assert!(worst <= 1e-13, "largest relative difference {worst:e}");
        assert!(
            large > 100 && worst_large <= 1e-11,
            "{large} large: {worst_large:e}"
        );
        assert!(
            series_used > 500 && direct > 1500,
            "{series_used} series, {direct} direct"
        );
        assert_eq!(fallbacks, 0, "no real stretch here needs the Taylor series");
    }

    #[test]
    fn complex_frequencies_of_damped_whirl_agree_too() {
        // Damped roots μ = ω_d + iσ with |σ| up to a tenth of ω_d, spinning both ways.
        let mut r = Draws(31);
        let (mut worst, mut fallbacks) = (0.0f64, 0);
        for _ in 0..1000 {
            let (b, l) = section(&mut r);
            let top = (25.0 * b.ei / (b.rho_a * l.powi(4))).sqrt();
            let re = top * r.next();
            let h = ComplexHarmonic {
                mu: Complex64::new(re, (r.next() - 0.5) * 0.2 * re),
                gyro: (r.next() - 0.5) * 2.0 * re,
            };
            let growth = largest_real_part(&system_single(&b, l, b.ei, Harmonic::still(re)));
            let l = l / (growth / 2.0).ceil().max(1.0);
            let a = system_single(&b, l, b.ei, h);
            match transfer_single(&a) {
                Some(t) if norm1(&a) <= MODERATE => worst = worst.max(relative(&t, &expm(&a))),
                Some(_) => {}
                None => fallbacks += 1,
            }
        }
        assert!(worst <= 1e-13, "largest relative difference {worst:e}");
        assert!(
            fallbacks <= 10,
            "{fallbacks} of 1000 fell back on the Taylor series"
        );
    }

    #[test]
    #[allow(clippy::excessive_precision)] // the 50-digit reference rounded to 17 digits
    fn where_the_two_differ_most_the_closed_form_is_the_exact_exponential() {
        // The three draws above where the Taylor series strays most from the closed form
        // (stubby stretches far above the shear cutoff: ‖Â‖₁ ≈ 7e3, s ≈ 7e3): against exp(Â)
        // evaluated with 50 digits (mpmath.expm), the closed form is within 1.4e-15, the
        // Taylor series 5e-13 to 1.1e-12 off.
        // ((s, e, c, d) of Â, exp(Â) column by column to 17 digits from 50.)
        #[rustfmt::skip]
        let cases: [([f64; 4], [f64; 16]); 3] = [
            (
                [7225.085157732269, 1.0, -0.0033933231101802457, 3.7067538837443377],
                [
                    2.3683492876917678e-1, 2.3314384120680075e-4, 6.6579173911981942e-4, 3.925182658256671e-4,
                    5.8472209483765615e-2, 3.501586790858935, -3.925182658256671e-4, 6.4609432381260353,
                    -1.4176767139752391e+3, -1.1567370777279662e-1, 2.3683492876917678e-1, -5.8472209483765615e-2,
                    1.1567370777279662e-1, 1.7429563162037107, -2.3314384120680075e-4, 3.501586790858935,
                ],
            ),
            (
                [7186.908191954141, 1.0, -0.0014826975984167468, 3.201941169545859],
                [
                    -9.9244077868922966e-1, 1.7797366813282151e-4, 5.5607674625568571e-5, 4.3534702647531728e-4,
                    3.4683642909594943e-1, 3.0765065921299651, -4.3534702647531728e-4, 5.2062680500929201,
                    -2.6966066876825939e+2, -2.9361821786194924e-1, -9.9244077868922966e-1, -3.4683642909594943e-1,
                    2.9361821786194924e-1, 1.6259168425518521, -1.7797366813282151e-4, 3.0765065921299651,
                ],
            ),
            (
                [7504.263733965272, 1.0, -0.0024169761194901165, 3.5911459900800304],
                [
                    -4.3813676126739458e-1, 2.1431760973716991e-4, 5.101187448433638e-4, 4.271103396568284e-4,
                    1.0737676631350435e-1, 3.4016129211562192, -4.271103396568284e-4, 6.1614452125125256,
                    -1.5839130075316124e+3, -1.767126850003513e-1, -4.3813676126739458e-1, -1.0737676631350435e-1,
                    1.767126850003513e-1, 1.715672632614271, -2.1431760973716991e-4, 3.4016129211562192,
                ],
            ),
        ];
        for ([s, e, c, d], exact) in cases {
            let a = SMatrix::<f64, 4, 4>::new(
                0.0, 1.0, s, 0.0, 0.0, 0.0, 0.0, e, c, 0.0, 0.0, 0.0, 0.0, d, -1.0, 0.0,
            );
            let exact = SMatrix::<f64, 4, 4>::from_column_slice(&exact);
            let t = transfer_single(&a).expect("well separated roots");
            assert!(relative(&t, &exact) <= 1e-14, "{:e}", relative(&t, &exact));
            assert!(
                relative(&expm(&a), &exact) >= 1e-13,
                "the Taylor series is off here"
            );
        }
    }

    #[test]
    fn at_rest_the_transfer_matrix_is_the_static_beam_polynomial() {
        // ω = 0, no shear flexibility: W(ξ) from V̂, M̂ at the left end by the cubic of statics;
        // the series path gives it to rounding (the exact values are finite sums).
        let b = BeamProperties {
            ei: 2.0,
            kga: f64::INFINITY,
            rho_a: 1.0,
            rho_i: 0.0,
        };
        let a = system_single(&b, 1.0, 2.0, Harmonic::still(0.0));
        let t = transfer_single(&a).expect("series");
        // M̂(1) = M̂(0) − V̂(0); W(1) = W + Φ + M̂/2 − V̂/6 (e = 1).
        let expected = [
            [1.0, 1.0, -1.0 / 6.0, 0.5],
            [0.0, 1.0, -0.5, 1.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, -1.0, 1.0],
        ];
        for (i, row) in expected.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                assert!(
                    (t[(i, j)] - x).abs() < 1e-15,
                    "({i},{j}) {} vs {x}",
                    t[(i, j)]
                );
            }
        }
    }
}
