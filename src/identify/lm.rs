//! Levenberg–Marquardt within box bounds, in log space.
//!
//! Each iteration holds the coordinates that sit on a bound with the gradient pushing outward
//! (the active set) and solves the damped normal equations for the others only, so a step is
//! never computed as if there were no bounds and then cut off. The step is also capped in the
//! ∞-norm by a trust radius Δ in ln(parameter) (Δ = 1: a factor e), which grows after steps
//! that the linear model predicted well and shrinks after rejected ones (Moré 1978; Nocedal and
//! Wright, ch. 10 and 16.7). A free coordinate that reaches its bound is clamped there and
//! joins the active set at the next iteration.

use super::evaluate::{Evaluator, Point};
use crate::model::ModelError;
use nalgebra::{DMatrix, DVector};

/// How one start ended.
#[derive(Debug, Clone)]
pub(crate) struct Outcome {
    pub point: Point,
    pub converged: bool,
    pub iterations: usize,
}

const FIRST_RADIUS: f64 = 10.0;
const LARGEST_RADIUS: f64 = 30.0;
/// Converged when an accepted step moves every ln(parameter) by less than this…
const STEP_TOLERANCE: f64 = 1e-9;
/// …or lowers the cost by less than this fraction of it…
const COST_TOLERANCE: f64 = 1e-14;
/// …or the projected gradient is this small relative to |J|·|r|.
const GRADIENT_TOLERANCE: f64 = 1e-12;
/// Trial steps per iteration before the cost is declared unimprovable.
const TRIALS: usize = 80;

fn on_bound(u: f64, lo: f64, hi: f64) -> (bool, bool) {
    let tol = 1e-12 * (hi - lo).max(1.0);
    (u - lo <= tol, hi - u <= tol)
}

/// Minimises the sum of squared residuals from `u0` within [lo, hi]; `iterations` is ticked
/// once per iteration (for a progress display).
pub(crate) fn minimise(
    ev: &mut Evaluator,
    u0: &[f64],
    lo: &[f64],
    hi: &[f64],
    max_iterations: usize,
    iterations: &crate::progress::Counter,
) -> Result<Outcome, ModelError> {
    let n = u0.len();
    let clamp = |u: &mut [f64]| (0..n).for_each(|k| u[k] = u[k].clamp(lo[k], hi[k]));
    let mut u = u0.to_vec();
    clamp(&mut u);
    let mut x = ev.point(&u)?;
    let mut c = x.cost();
    let mut lambda = 1e-3;
    let mut radius = FIRST_RADIUS;
    // The residuals' second-order term S ≈ Σ rᵢ∇²rᵢ, which Gauss–Newton leaves out: with a 5 %
    // residual and a poorly determined direction it is as large as JᵀJ there, and LM alone
    // converges linearly. Estimated by the Dennis–Gay–Welsch secant update with NL2SOL's
    // sizing (Dennis, Gay and Welsch 1981), from the last accepted step.
    // It is used only once plain LM crawls (three accepted steps in a row that gain less than
    // 1e-3 of the cost): the path to a basin is LM's, the approach to its bottom is faster.
    let mut second = DMatrix::<f64>::zeros(n, n);
    let mut last: Option<(DVector<f64>, DMatrix<f64>, DVector<f64>)> = None;
    let mut crawling = 0usize;
    for it in 0..max_iterations {
        iterations.tick();
        if c == 0.0 {
            return Ok(Outcome {
                point: x,
                converged: true,
                iterations: it,
            });
        }
        let j = ev.jacobian(&x)?;
        let r = DVector::from_column_slice(&x.residuals);
        let g = j.transpose() * &r;
        if let Some((step, j_old, g_old)) = last.take() {
            secant_update(
                &mut second,
                &step,
                &(&g - g_old),
                &((&j - j_old).transpose() * &r),
            );
        }
        // Active set: on a bound with the descent direction −g pointing out of the box.
        let free: Vec<usize> = (0..n)
            .filter(|&k| {
                let (at_lo, at_hi) = on_bound(x.u[k], lo[k], hi[k]);
                !((at_lo && g[k] > 0.0) || (at_hi && g[k] < 0.0))
            })
            .collect();
        let scale = j.norm() * r.norm();
        let pg = free.iter().map(|&k| g[k].abs()).fold(0.0, f64::max);
        if free.is_empty() || pg <= GRADIENT_TOLERANCE * scale {
            return Ok(Outcome {
                point: x,
                converged: true,
                iterations: it,
            });
        }
        let jf = DMatrix::from_fn(j.nrows(), free.len(), |i, a| j[(i, free[a])]);
        let gn = jf.transpose() * &jf;
        let use_second = crawling >= 3;
        let a = if use_second {
            &gn + DMatrix::from_fn(free.len(), free.len(), |p, q| second[(free[p], free[q])])
        } else {
            gn.clone()
        };
        let gf = DVector::from_iterator(free.len(), free.iter().map(|&k| g[k]));
        let mut accepted = None;
        for _ in 0..TRIALS {
            let mut m = a.clone();
            for k in 0..free.len() {
                m[(k, k)] += lambda * gn[(k, k)].max(1e-12);
            }
            // Only a positive definite model gives a descent step: otherwise damp more.
            let Some(ch) = m.cholesky() else {
                lambda = (lambda * 10.0).max(1e-6);
                continue;
            };
            let step = ch.solve(&(-&gf));
            // A step longer than the trust radius is not cut back along its own direction
            // (in a curved valley that direction is the poorly determined one, and the cut
            // step zig-zags across the valley); more damping bends it toward the gradient
            // and shortens it, as Moré's hook step does.
            if step.amax() > radius && lambda < 1e14 {
                lambda *= 4.0;
                continue;
            }
            let mut un = x.u.clone();
            for (a, &k) in free.iter().enumerate() {
                un[k] += step[a];
            }
            clamp(&mut un);
            let moved = (0..n).map(|k| (un[k] - x.u[k]).abs()).fold(0.0, f64::max);
            if moved == 0.0 {
                break;
            }
            let trial = match ev.point(&un) {
                Ok(t) => t,
                Err(_) => {
                    // Outside where the model can be solved: a shorter step.
                    radius = 0.25 * moved;
                    lambda *= 4.0;
                    continue;
                }
            };
            let cn = trial.cost();
            if cn < c {
                // Gain ratio: actual over predicted reduction of the linear model.
                let du = DVector::from_iterator(n, (0..n).map(|k| un[k] - x.u[k]));
                let jd = &j * &du;
                let curvature = if use_second {
                    du.dot(&(&second * &du))
                } else {
                    0.0
                };
                let predicted = -(2.0 * g.dot(&du) + jd.dot(&jd) + curvature);
                let rho = if predicted > 0.0 {
                    (c - cn) / predicted
                } else {
                    0.0
                };
                if rho > 0.75 {
                    radius = (2.0 * moved).max(radius).min(LARGEST_RADIUS);
                    lambda = (lambda / 3.0).max(1e-12);
                } else if rho < 0.25 {
                    // Accepted, but the linear model was poor here: a step this long
                    // overshoots (it zig-zags across a curved valley); shorten the next.
                    lambda *= 2.0;
                    radius = 0.5 * moved;
                } else {
                    lambda = (lambda / 2.0).max(1e-12);
                }
                accepted = Some((trial, cn, moved, du));
                break;
            }
            lambda *= 4.0;
            radius = (0.5 * moved).max(1e-14);
            if lambda > 1e14 {
                break;
            }
        }
        match accepted {
            None if crawling >= 3 => {
                // The secant term may be what stalls the step: judge with Gauss–Newton alone.
                second.fill(0.0);
                last = None;
                crawling = 0;
                lambda = lambda.min(1e-3);
                radius = radius.max(FIRST_RADIUS);
            }
            None => {
                // No step lowers the cost: a (possibly bounded) minimum to rounding level.
                return Ok(Outcome {
                    point: x,
                    converged: true,
                    iterations: it + 1,
                });
            }
            Some((trial, cn, moved, du)) => {
                last = Some((du, j.clone(), g.clone()));
                let rel = (c - cn) / c;
                x = trial;
                c = cn;
                crawling = if rel < 1e-3 { crawling + 1 } else { 0 };
                if moved < STEP_TOLERANCE || rel < COST_TOLERANCE {
                    if use_second {
                        // Converged only where the Gauss–Newton model agrees: a wrong secant
                        // term can shrink the steps away from a minimum (an exact fit, say).
                        second.fill(0.0);
                        last = None;
                        crawling = 0;
                        lambda = lambda.min(1e-3);
                        radius = radius.max(FIRST_RADIUS);
                        continue;
                    }
                    return Ok(Outcome {
                        point: x,
                        converged: true,
                        iterations: it + 1,
                    });
                }
            }
        }
    }
    Ok(Outcome {
        point: x,
        converged: false,
        iterations: max_iterations,
    })
}

/// The Dennis–Gay–Welsch update of S from step s, gradient change y and y# = (J₊ − J)ᵀr₊ (what
/// S·s should be), after sizing S by min(1, |sᵀy#| / |sᵀSs|) as NL2SOL does; skipped when
/// sᵀy is not positive (no curvature information along s).
fn secant_update(
    second: &mut DMatrix<f64>,
    s: &DVector<f64>,
    y: &DVector<f64>,
    y_sharp: &DVector<f64>,
) {
    let sy = s.dot(y);
    if !(sy > 0.0 && sy.is_finite()) {
        return;
    }
    let sss = s.dot(&(&*second * s));
    if sss != 0.0 {
        let tau = (s.dot(y_sharp) / sss).abs().min(1.0);
        *second *= tau;
    }
    let z = y_sharp - &*second * s;
    let zs = z.dot(s);
    let update =
        (&z * y.transpose() + y * z.transpose()) / sy - (y * y.transpose()) * (zs / (sy * sy));
    *second += update;
}
