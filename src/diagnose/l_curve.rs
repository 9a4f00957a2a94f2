//! The localisation's regularised fits: Gauss–Newton on the whitened data rows and the
//! Tikhonov rows λ‖P ln θ‖ (some parameters held, for the nested models of `nested.rs`),
//! over a grid of λ, and the L-curve's corner (largest Menger curvature of log‖r‖ against
//! log‖P ln θ‖; Hansen, *Rank-Deficient and Discrete Ill-Posed Problems*, 1998, §7.5).

use super::locate::{residuals, zone_norm, LocateInput};
use crate::model::ModelError;
use crate::progress::Progress;
use nalgebra::{DMatrix, DVector};

/// As [`super::locate::jacobian`], the columns of the parameters not `free` left zero (not evaluated).
pub(super) fn jacobian_of(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u: &[f64],
    r: &[f64],
    free: &[bool],
) -> Result<DMatrix<f64>, ModelError> {
    const H: f64 = 1e-3;
    // A column per task: both cores, the same numbers as on one.
    use rayon::prelude::*;
    let cols = (0..u.len())
        .into_par_iter()
        .filter(|&k| free[k])
        .map(|k| {
            let mut up = u.to_vec();
            up[k] += H;
            residuals(inp, bf, bw, &up).map(|rp| (k, rp))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut j = DMatrix::zeros(r.len(), u.len());
    for (k, rp) in &cols {
        for i in 0..r.len() {
            j[(i, *k)] = (rp[i] - r[i]) / H;
        }
    }
    Ok(j)
}

/// A fit's ln θ, whitened residuals and Jacobian.
pub(super) type Fit = (Vec<f64>, Vec<f64>, DMatrix<f64>);

/// One point of the L-curve: λ, ln‖r‖, ln‖u‖, the fit's u and Jacobian.
pub(super) type LPoint = (f64, f64, f64, Vec<f64>, DMatrix<f64>);

/// Largest |ln θ|: factors from 1/20 to 20.
pub(super) const U_MAX: f64 = 3.0;
const LN2: f64 = std::f64::consts::LN_2;

/// Gauss–Newton on the data and λ‖u‖ rows from `u0`, at most 20 steps.
pub(super) fn solve(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u0: &[f64],
    lambda: f64,
) -> Result<Fit, ModelError> {
    solve_free(inp, bf, bw, u0, lambda, &vec![true; u0.len()])
}

/// As [`solve`], only the parameters `free` moving (the others held at `u0`'s values): a
/// nested model's fit. The Jacobian returned has the held parameters' columns zero.
pub(super) fn solve_free(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u0: &[f64],
    lambda: f64,
    free: &[bool],
) -> Result<Fit, ModelError> {
    let mut pen = inp.penalty() * (lambda * lambda);
    // A held parameter's row and column are the identity's, its gradient 0: its step is 0.
    for (k, _) in free.iter().enumerate().filter(|(_, f)| !**f) {
        pen[(k, k)] = 1.0;
    }
    let mut u = u0.to_vec();
    let mut r = residuals(inp, bf, bw, &u)?;
    // The penalised misfit; the held parameters' rows are the identity's, a constant (they
    // do not move).
    let cost = |r: &[f64], u: &[f64]| {
        let u = DVector::from_column_slice(u);
        r.iter().map(|x| x * x).sum::<f64>() + u.dot(&(&pen * &u))
    };
    for _ in 0..20 {
        let j = jacobian_of(inp, bf, bw, &u, &r, free)?;
        let a = j.transpose() * &j + &pen;
        let mut g =
            j.transpose() * DVector::from_vec(r.clone()) + &pen * DVector::from_vec(u.clone());
        for (k, _) in free.iter().enumerate().filter(|(_, f)| !**f) {
            g[k] = 0.0;
        }
        let Some(step) = a.lu().solve(&(-g)) else {
            break;
        };
        // A step of at most a factor 2, the factors within 1/20 to 20 of the baseline's
        // (beyond, a zone is as good as detached or welded, and the contact's stiffness
        // ratios make the model slow and ill-conditioned). A step that does not lower the
        // misfit is halved (at most 8 times) and the fit stops where none does: an undamped
        // Gauss–Newton step can climb, and did (one spring of a zone halved, `--separate`,
        // 40 dB, seed offset 8888: the λ path went from χ² = 2.0 at λ = 0.215 to 3 797 at
        // 10⁻³, read as "every modulus changed uniformly to 96 %").
        // The whole step scaled, so that it keeps the Gauss–Newton direction (a descent
        // direction: A is positive definite), which clipping each component would not.
        let before = cost(&r, &u);
        let largest = step.iter().fold(0f64, |m, d| m.max(d.abs()));
        let mut accepted = None;
        let mut t = (LN2 / largest.max(1e-300)).min(1.0);
        for _ in 0..8 {
            let trial: Vec<f64> = (u.iter().zip(step.iter()))
                .map(|(x, d)| (x + t * d).clamp(-U_MAX, U_MAX))
                .collect();
            let rt = residuals(inp, bf, bw, &trial)?;
            if cost(&rt, &trial) < before {
                accepted = Some((trial, rt));
                break;
            }
            t *= 0.5;
        }
        let Some((next, rn)) = accepted else {
            break;
        };
        let moved = u.iter().zip(&next).any(|(a, b)| (a - b).abs() >= 1e-6);
        (u, r) = (next, rn);
        if !moved {
            break;
        }
    }
    let j = jacobian_of(inp, bf, bw, &u, &r, free)?;
    Ok((u, r, j))
}

/// Menger curvature of three points.
fn curvature(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let area2 = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    let d = |p: (f64, f64), q: (f64, f64)| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt();
    2.0 * area2 / (d(a, b) * d(b, c) * d(a, c)).max(1e-300)
}

/// The regularised fits over 13 λ from 10 down to 1e-3, each warm from the previous.
pub(super) fn l_curve(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    zero: &[f64],
    progress: &mut dyn Progress,
) -> Result<Vec<LPoint>, ModelError> {
    let grid: Vec<f64> = (0..13).map(|k| 10f64.powf(-3.0 + k as f64 / 3.0)).collect();
    let mut path = Vec::new();
    let mut u = zero.to_vec();
    for (k, &l) in grid.iter().rev().enumerate() {
        progress.advance(k, grid.len(), "fits");
        let (x, r, j) = solve(inp, bf, bw, &u, l)?;
        let rho = r.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-300);
        let eta = zone_norm(inp, &x).max(1e-300);
        path.push((l, rho.ln(), eta.ln(), x.clone(), j));
        u = x;
    }
    Ok(path)
}

/// The corner: the largest curvature (the curve turning from "fits the data" to "stays near
/// no change"), among the solutions inside the factors' bounds (one on a bound is the data
/// pulling a zone the points cannot see to an extreme).
pub(super) fn corner(path: &[LPoint]) -> usize {
    let inside: Vec<usize> = (0..path.len())
        .filter(|&i| path[i].3.iter().all(|x| x.abs() < U_MAX - 1e-3))
        .collect();
    if inside.len() < 3 {
        // The most regularised inside the bounds (the path runs from the largest λ).
        return inside.first().copied().unwrap_or(0);
    }
    let p = |i: usize| (path[inside[i]].1, path[inside[i]].2);
    (1..inside.len() - 1)
        .max_by(|&a, &b| {
            let c = |k: usize| curvature(p(k - 1), p(k), p(k + 1)).abs();
            c(a).total_cmp(&c(b))
        })
        .map_or(inside[0], |k| inside[k])
}
