//! Maximum-likelihood refinement of the selected poles: the rational model of [`residues`]
//! (poles, residues, lower and upper residuals) fitted to every FRF at once by nonlinear least
//! squares in the poles alone, the residues eliminated by variable projection (Golub and
//! Pereyra 1973, Kaufman's Jacobian 1975), Levenberg–Marquardt steps with a fixed limit.
//!
//! LSCF's linearised error B − HA weights each line by |A(z)|², so its poles are not the
//! least-squares ones and the noise of the whole band enters them; the output-error fit here
//! is the maximum-likelihood estimate for independent complex Gaussian noise on each line
//! (each FRF weighted by the inverse of its own residual variance at the start), and so
//! reaches the Cramér–Rao bound of a damped sinusoid in white noise (`tests/lscf_cramer_rao.rs`).
//!
//! [`residues`]: super::lsfd::residues

use super::lscf::{LscfError, Pole};
use super::lsfd::{band_lines, design_matrix, stacked, RESIDUAL_TERMS};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Levenberg–Marquardt iterations at most; a fit of well-started poles needs 3–8.
pub const MAX_ITERATIONS: usize = 40;

/// How a refinement ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    /// The refined poles, in the order given (the input's where the fit could not improve).
    pub poles: Vec<Pole>,
    /// Weighted squared residual before and after.
    pub cost_before: f64,
    /// … after.
    pub cost_after: f64,
    /// Iterations taken.
    pub iterations: usize,
}

/// The projection of the FRFs on the model of `lambdas`: per FRF the residual (stacked real
/// and imaginary parts) and the linear parameters, with the thin QR that made them.
struct Projection {
    q: DMatrix<f64>,
    residuals: Vec<DVector<f64>>,
    /// Linear parameters in the unscaled basis, per FRF.
    linear: Vec<DVector<f64>>,
}

fn project(s: &[Complex64], lambdas: &[Complex64], data: &[DVector<f64>]) -> Option<Projection> {
    let mut a = design_matrix(s, lambdas);
    let p = a.ncols();
    let scale: Vec<f64> = (0..p).map(|c| a.column(c).norm().max(1e-300)).collect();
    for (c, sc) in scale.iter().enumerate() {
        a.column_mut(c).unscale_mut(*sc);
    }
    let (q, r) = cholesky_qr2(&a).unwrap_or_else(|| {
        let qr = a.qr();
        (qr.q(), qr.r())
    });
    // A nearly singular R: two poles have met, or a pole left the band; stop there.
    let diag: Vec<f64> = (0..p).map(|i| r[(i, i)].abs()).collect();
    let big = diag.iter().copied().fold(0.0, f64::max);
    if diag.iter().any(|d| *d <= 1e-10 * big) {
        return None;
    }
    let qt = q.transpose();
    let mut residuals = Vec::with_capacity(data.len());
    let mut linear = Vec::with_capacity(data.len());
    for b in data {
        let qtb = &qt * b;
        let mut x = r.solve_upper_triangular(&qtb)?;
        for (i, sc) in scale.iter().enumerate() {
            x[i] /= sc;
        }
        residuals.push(b - &q * qtb);
        linear.push(x);
    }
    Some(Projection {
        q,
        residuals,
        linear,
    })
}

/// The thin QR of the tall `a` by Cholesky QR twice (Fukaya et al. 2014): R₁ from the
/// Cholesky factor of AᵀA, Q₁ = A R₁⁻¹, and once more on Q₁, which makes Q orthonormal to
/// rounding where cond(A) is below about 1e7 (checked: QᵀQ within 1e-11 of I). Its products are matrix products (blocked,
/// vectorised), where Householder reflections go column by column: on the 50 000 stacked lines
/// of a 30 s record this was most of the estimator's time. `None` where a Cholesky factor
/// does not exist (A too ill-conditioned): Householder QR then.
pub(crate) fn cholesky_qr2(a: &DMatrix<f64>) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let once = |m: &DMatrix<f64>| -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        let gram = m.transpose() * m;
        let r = gram.cholesky()?.l().transpose();
        let r_inv = r.clone().try_inverse()?;
        Some((m * r_inv, r))
    };
    let (q1, r1) = once(a)?;
    let (q, r2) = once(&q1)?;
    let r = r2 * r1;
    // Orthonormal to rounding, or Householder: an A near the bound leaves Q₁ far from it.
    let gram = q.transpose() * &q;
    let orthonormal = (0..gram.nrows()).all(|i| {
        (0..gram.ncols()).all(|j| (gram[(i, j)] - f64::from(u8::from(i == j))).abs() <= 1e-11)
    });
    (orthonormal && r.iter().all(|v| v.is_finite())).then_some((q, r))
}

fn lambdas_of(theta: &[f64]) -> Vec<Complex64> {
    theta
        .chunks(2)
        .map(|c| Complex64::new(-c[0], c[1]))
        .collect()
}

fn cost(p: &Projection, weights: &[f64]) -> f64 {
    p.residuals
        .iter()
        .zip(weights)
        .map(|(r, w)| w * r.norm_squared())
        .sum()
}

/// The Gauss–Newton normal equations JᵀJ and Jᵀr of the weighted, stacked residuals r in
/// θ = (σ_r, ω_r) per mode (λ_r = −σ_r + iω_r), with Kaufman's Jacobian: FRF o's block is
/// −√w_o P⊥ (∂A/∂θ) x_o. ∂A/∂θ x_o = D T_o, D the stacked a² + b² and i(a² − b²) of each
/// mode (a = 1/(s − λ), b = 1/(s − λ*)) and T_o 2 × 2 blocks of x_o's residue, so
/// JᵀJ = Σ_o w_o T_oᵀ (P⊥D)ᵀ(P⊥D) T_o and Jᵀr = −Σ_o w_o T_oᵀ (P⊥D)ᵀ r_o: one projection of
/// D for all FRFs, where projecting each FRF's columns costs FRFs times as much.
fn normal_equations(
    s: &[Complex64],
    lambdas: &[Complex64],
    proj: &Projection,
    weights: &[f64],
) -> (DMatrix<f64>, DVector<f64>) {
    let n = s.len();
    let nm = lambdas.len();
    let i = Complex64::new(0.0, 1.0);
    let mut d = DMatrix::<f64>::zeros(2 * n, 2 * nm);
    for (r, l) in lambdas.iter().enumerate() {
        for (k, sk) in s.iter().enumerate() {
            let a = 1.0 / (sk - l);
            let b = 1.0 / (sk - l.conj());
            let (a2, b2) = (a * a, b * b);
            let (u, v) = (a2 + b2, i * (a2 - b2));
            d[(k, 2 * r)] = u.re;
            d[(k + n, 2 * r)] = u.im;
            d[(k, 2 * r + 1)] = v.re;
            d[(k + n, 2 * r + 1)] = v.im;
        }
    }
    let perp = &d - &proj.q * (proj.q.transpose() * &d);
    let gram = perp.transpose() * &perp;
    let mut jtj = DMatrix::<f64>::zeros(2 * nm, 2 * nm);
    let mut g = DVector::<f64>::zeros(2 * nm);
    for ((x, res), w) in proj.linear.iter().zip(&proj.residuals).zip(weights) {
        // ∂/∂σ (dλ = dλ* = −1): −(a² + b²) Re R − i(a² − b²) Im R;
        // ∂/∂ω (dλ = i, dλ* = −i): i(a² − b²) Re R − (a² + b²) Im R.
        let mut t = DMatrix::<f64>::zeros(2 * nm, 2 * nm);
        for r in 0..nm {
            let (xr, xi) = (x[2 * r], x[2 * r + 1]);
            t[(2 * r, 2 * r)] = -xr;
            t[(2 * r + 1, 2 * r)] = -xi;
            t[(2 * r, 2 * r + 1)] = -xi;
            t[(2 * r + 1, 2 * r + 1)] = xr;
        }
        jtj += (t.tr_mul(&gram) * &t) * *w;
        g -= t.tr_mul(&perp.tr_mul(res)) * *w;
    }
    (jtj, g)
}

/// Refines `poles` on the FRFs' lines in [fmin_hz, fmax_hz] (the band [`residues`] uses).
/// Poles that would leave 0 < ζ < 1 or move further than 0.4 of the way to a neighbour
/// end the refinement at the last good step.
///
/// # Errors
/// [`LscfError::Data`] for fewer lines than unknowns.
///
/// [`residues`]: super::lsfd::residues
pub fn refine(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    poles: &[Pole],
    fmin_hz: f64,
    fmax_hz: f64,
) -> Result<Refined, LscfError> {
    let lines = band_lines(frequencies_hz, fmin_hz, fmax_hz);
    let unchanged = |c: f64| Refined {
        poles: poles.to_vec(),
        cost_before: c,
        cost_after: c,
        iterations: 0,
    };
    if poles.is_empty() || frfs.is_empty() {
        return Ok(unchanged(0.0));
    }
    if 2 * lines.len() < 4 * poles.len() + RESIDUAL_TERMS {
        return Err(LscfError::Data(format!(
            "{} lines for {} modes: too few to refine the poles",
            lines.len(),
            poles.len()
        )));
    }
    let s: Vec<Complex64> = lines
        .iter()
        .map(|&k| Complex64::new(0.0, 2.0 * PI * frequencies_hz[k]))
        .collect();
    let data: Vec<DVector<f64>> = frfs.iter().map(|h| stacked(h, &lines)).collect();
    let theta: Vec<f64> = poles
        .iter()
        .flat_map(|p| {
            let l = p.lambda();
            [-l.re, l.im]
        })
        .collect();
    let Some(proj) = project(&s, &lambdas_of(&theta), &data) else {
        return Ok(unchanged(f64::NAN));
    };
    // Each FRF weighted by the inverse of its residual variance: FRFs of different units or
    // noise count by their information, not their size.
    let dof = (data[0].len() as f64 - proj.q.ncols() as f64).max(1.0);
    let weights: Vec<f64> = proj
        .residuals
        .iter()
        .map(|r| dof / r.norm_squared().max(1e-300))
        .collect();
    let start = cost(&proj, &weights);
    let reach = reach(poles);
    let problem = Problem {
        s: &s,
        data: &data,
        weights: &weights,
    };
    let (theta, current, iterations) = problem.levenberg_marquardt(theta, proj, start, &reach);
    Ok(Refined {
        poles: lambdas_of(&theta)
            .iter()
            .map(|l| {
                let w = l.norm();
                Pole {
                    frequency_hz: w / (2.0 * PI),
                    damping_ratio: -l.re / w,
                }
            })
            .collect(),
        cost_before: start,
        cost_after: current,
        iterations,
    })
}

/// How far each pole may move, rad/s: 0.4 of the distance to its nearest neighbour (and a
/// tenth of its own frequency where that is nearer), so that refinement never swaps or
/// merges modes.
fn reach(poles: &[Pole]) -> Vec<f64> {
    poles
        .iter()
        .enumerate()
        .map(|(r, p)| {
            let w = 2.0 * PI * p.frequency_hz;
            poles
                .iter()
                .enumerate()
                .filter(|(q, _)| *q != r)
                .map(|(_, o)| (2.0 * PI * o.frequency_hz - w).abs())
                .fold(0.25 * w, f64::min)
                * 0.4
        })
        .collect()
}

/// The data of one refinement: Laplace variables of the lines, stacked FRFs, their weights.
struct Problem<'a> {
    s: &'a [Complex64],
    data: &'a [DVector<f64>],
    weights: &'a [f64],
}

impl Problem<'_> {
    /// Levenberg–Marquardt on θ from `theta` (projection `proj`, cost `start`), at most
    /// [`MAX_ITERATIONS`] steps and 12 damping increases per step, each pole kept within its
    /// `reach` of the start and at 0 < ζ < 1: the final θ, its cost and the steps taken.
    fn levenberg_marquardt(
        &self,
        mut theta: Vec<f64>,
        mut proj: Projection,
        start: f64,
        reach: &[f64],
    ) -> (Vec<f64>, f64, usize) {
        let origin = theta.clone();
        let mut current = start;
        let mut mu = 1e-3;
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            let (jtj, g) = normal_equations(self.s, &lambdas_of(&theta), &proj, self.weights);
            let mut improved = false;
            for _ in 0..12 {
                let mut m = jtj.clone();
                for d in 0..m.nrows() {
                    m[(d, d)] += mu * jtj[(d, d)].max(1e-300);
                }
                let Some(step) = m.cholesky().map(|c| c.solve(&(-&g))) else {
                    mu *= 10.0;
                    continue;
                };
                let trial: Vec<f64> = theta.iter().zip(step.iter()).map(|(t, d)| t + d).collect();
                let inside =
                    trial
                        .chunks(2)
                        .zip(origin.chunks(2))
                        .zip(reach)
                        .all(|((t, o), reach)| {
                            t[0] > 0.0 && t[1] > t[0] * 1e-3 && (t[1] - o[1]).abs() <= *reach
                        });
                let candidate = inside
                    .then(|| project(self.s, &lambdas_of(&trial), self.data))
                    .flatten();
                match candidate {
                    Some(p) if cost(&p, self.weights) < current => {
                        let c = cost(&p, self.weights);
                        // Converged when a step gains less than 1e-7 of the cost (the poles
                        // then sit within a thousandth of their standard error of the
                        // optimum) or moves them by less than 1e-12 of themselves.
                        let size = step.norm() / theta.iter().map(|t| t * t).sum::<f64>().sqrt();
                        improved = (current - c) / current > 1e-7 && size > 1e-12;
                        theta = trial;
                        proj = p;
                        current = c;
                        mu = (mu / 3.0).max(1e-12);
                        break;
                    }
                    _ => mu *= 10.0,
                }
            }
            if !improved {
                break;
            }
        }
        (theta, current, iterations)
    }
}
