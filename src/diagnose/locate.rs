//! Where along a sleeve the contact changed: the contact split into N equal zones, one
//! looseness factor θ_i per zone scaling both k_w and k_θ there (or, `separate`, one factor
//! each), fitted to the later campaign's changes against the baseline (relative frequency
//! shifts and the change of the unit shapes at the points, each over its standard
//! uncertainty), from the baseline's model.
//!
//! Zone factors are not all determined by a few frequencies and shapes at shaft points, so the
//! fit is regularised towards "no change" (Tikhonov: λ²‖ln θ‖² added), λ chosen from the data
//! at the corner of the L-curve (largest curvature of log‖data residual‖ against log‖ln θ‖
//! over a grid of 13 λ from 1e-3 to 10). Each zone's identifiability is the unregularised
//! Fisher information's standard error of ln θ_i: above 0.3 the zone is reported not
//! separable (its value is then the regularisation's, not the data's); zones whose estimates
//! correlate beyond 0.9 cannot be told apart by these points.

use crate::identify::PointShapes;
use crate::model::{ExactSolver, ModelError, RotorSpec, SearchLimit};
use nalgebra::{DMatrix, DVector};

/// What the fit is given.
#[derive(Debug, Clone)]
pub struct LocateInput<'a> {
    /// The baseline's model, file units, its contact already in zones.
    pub model: &'a RotorSpec,
    /// The sleeve, e.g. `armature`.
    pub sleeve: &'a str,
    /// Number of zones.
    pub zones: usize,
    /// One factor each for k_w and k_θ.
    pub separate: bool,
    /// Measured relative frequency shifts (later/baseline − 1) of the model's modes
    /// `model_modes[i]` (0-based), with their standard uncertainties.
    pub shifts: Vec<(usize, f64, f64)>,
    /// The shapes of those modes at the points in the baseline and in the later campaign
    /// (same points, same order as `shifts`), if measured.
    pub shapes: Option<(PointShapes, PointShapes)>,
    /// Standard uncertainty of a unit-shape component (0.01: 1 % of the shape's norm).
    pub shape_noise: f64,
}

/// One zone's result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ZoneChange {
    /// 0-based zone, from the sleeve's left end.
    pub zone: usize,
    /// Where it lies, m from the shaft's left end.
    pub from_m: f64,
    /// To.
    pub to_m: f64,
    /// k_w / k_w of the baseline.
    pub k_w_ratio: f64,
    /// Its standard error.
    pub k_w_ratio_se: f64,
    /// k_θ / k_θ of the baseline (equal to the k_w ratio with one factor per zone).
    pub k_theta_ratio: f64,
    /// Its standard error.
    pub k_theta_ratio_se: f64,
    /// The data determine the zone (unregularised standard error of ln k_w at most 0.3).
    pub separable: bool,
    /// Unregularised standard error of ln k_w (infinite where not determined at all).
    pub identifiability_se: f64,
    /// Changed beyond twice its standard error, and separable.
    pub changed: bool,
}

/// The localisation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Localisation {
    /// The zones.
    pub zones: Vec<ZoneChange>,
    /// The λ the L-curve chose.
    pub lambda: f64,
    /// Pairs of zones (0-based) whose estimates correlate beyond 0.9: not told apart.
    pub confused: Vec<(usize, usize)>,
    /// Data rows fitted (frequencies and shape components).
    pub data_rows: usize,
    /// Where further points on the shaft would separate the zones (when some are not).
    pub proposed_points: Vec<super::proposal::PointProposal>,
}

/// The data residuals at `u` (whitened), their count fixed by the input.
pub(super) fn residuals(
    inp: &LocateInput,
    base_f: &[f64],
    base_w: &[Vec<f64>],
    u: &[f64],
) -> Result<Vec<f64>, ModelError> {
    let (f, w) = model_at(inp, u)?;
    let mut r = Vec::new();
    for (j, s, sigma) in &inp.shifts {
        r.push((f[*j] / base_f[*j] - 1.0 - s) / sigma);
    }
    if let Some((a, b)) = &inp.shapes {
        let noise = inp.shape_noise * 2f64.sqrt();
        for (k, (j, _, _)) in inp.shifts.iter().enumerate() {
            let ma = crate::identify::unit_real(&a.shapes[k]);
            let mb = crate::identify::unit_real(&b.shapes[k]);
            let w0 = aligned_unit(&base_w[*j], &ma);
            let w1 = aligned_unit(&w[*j], &ma);
            let mb = aligned_unit(&mb, &ma);
            for i in 0..ma.len() {
                r.push(((w1[i] - w0[i]) - (mb[i] - ma[i])) / noise);
            }
        }
    }
    Ok(r)
}

/// `w` as a unit vector with the sign that agrees with `like`.
fn aligned_unit(w: &[f64], like: &[f64]) -> Vec<f64> {
    let n = w.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
    let s = if w.iter().zip(like).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
        -1.0
    } else {
        1.0
    };
    w.iter().map(|x| s * x / n).collect()
}

/// The model's first frequencies and their W at the points, zone factors e^u.
pub(super) fn model_at(
    inp: &LocateInput,
    u: &[f64],
) -> Result<(Vec<f64>, Vec<Vec<f64>>), ModelError> {
    let mut spec = inp.model.clone();
    for i in 0..inp.zones {
        let (uw, ut) = if inp.separate {
            (u[i], u[inp.zones + i])
        } else {
            (u[i], u[i])
        };
        for (field, x) in [("k_w", uw), ("k_theta", ut)] {
            let p = format!("sleeves.{}.contact.{i}.{field}", inp.sleeve);
            // Each path is set once, so the copy still holds the baseline's value.
            let v = spec.get(&p)?.unwrap_or(0.0);
            spec.set_number(&p, v * x.exp())?;
        }
    }
    let rotor = spec.build()?;
    let solver = ExactSolver::new(&rotor);
    let n = inp.shifts.iter().map(|s| s.0 + 1).max().unwrap_or(1);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })?
        .frequencies_hz;
    if f.len() < n {
        return Err(ModelError::Numerical(
            "fewer model modes than paired".into(),
        ));
    }
    let w = match &inp.shapes {
        Some((a, _)) => f
            .iter()
            .map(|x| solver.deflections_at(*x, &a.points))
            .collect::<Result<Vec<_>, _>>()?,
        None => vec![Vec::new(); f.len()],
    };
    Ok((f, w))
}

/// Forward-difference Jacobian of the whitened residuals.
pub(super) fn jacobian(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u: &[f64],
    r: &[f64],
) -> Result<DMatrix<f64>, ModelError> {
    const H: f64 = 1e-3;
    let mut j = DMatrix::zeros(r.len(), u.len());
    for k in 0..u.len() {
        let mut up = u.to_vec();
        up[k] += H;
        let rp = residuals(inp, bf, bw, &up)?;
        for i in 0..r.len() {
            j[(i, k)] = (rp[i] - r[i]) / H;
        }
    }
    Ok(j)
}

/// A fit's ln θ, whitened residuals and Jacobian.
type Fit = (Vec<f64>, Vec<f64>, DMatrix<f64>);

/// One point of the L-curve: λ, ln‖r‖, ln‖u‖, the fit's u and Jacobian.
type LPoint = (f64, f64, f64, Vec<f64>, DMatrix<f64>);

/// Largest |ln θ|: factors from 1/20 to 20.
const U_MAX: f64 = 3.0;
const LN2: f64 = std::f64::consts::LN_2;

/// Gauss–Newton on the data and λ‖u‖ rows from `u0`, at most 20 steps.
fn solve(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u0: &[f64],
    lambda: f64,
) -> Result<Fit, ModelError> {
    let n = u0.len();
    let mut u = u0.to_vec();
    for _ in 0..20 {
        let r = residuals(inp, bf, bw, &u)?;
        let j = jacobian(inp, bf, bw, &u, &r)?;
        let a = j.transpose() * &j + DMatrix::identity(n, n) * (lambda * lambda);
        let g = j.transpose() * DVector::from_vec(r.clone())
            + DVector::from_vec(u.clone()) * (lambda * lambda);
        let Some(step) = a.lu().solve(&(-g)) else {
            break;
        };
        // A step of at most a factor 2, the factors within 1/20 to 20 of the baseline's
        // (beyond, a zone is as good as detached or welded, and the contact's stiffness
        // ratios make the model slow and ill-conditioned).
        let before = u.clone();
        u.iter_mut()
            .zip(step.iter())
            .for_each(|(x, d)| *x = (*x + d.clamp(-LN2, LN2)).clamp(-U_MAX, U_MAX));
        if u.iter().zip(&before).all(|(a, b)| (a - b).abs() < 1e-6) {
            break;
        }
    }
    let r = residuals(inp, bf, bw, &u)?;
    let j = jacobian(inp, bf, bw, &u, &r)?;
    Ok((u, r, j))
}

/// Menger curvature of three points.
fn curvature(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let area2 = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    let d = |p: (f64, f64), q: (f64, f64)| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt();
    2.0 * area2 / (d(a, b) * d(b, c) * d(a, c)).max(1e-300)
}

/// The regularised fits over 13 λ from 10 down to 1e-3, each warm from the previous.
fn l_curve(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    zero: &[f64],
) -> Result<Vec<LPoint>, ModelError> {
    let grid: Vec<f64> = (0..13).map(|k| 10f64.powf(-3.0 + k as f64 / 3.0)).collect();
    let mut path = Vec::new();
    let mut u = zero.to_vec();
    for &l in grid.iter().rev() {
        let (x, r, j) = solve(inp, bf, bw, &u, l)?;
        let rho = r.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-300);
        let eta = x.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-300);
        path.push((l, rho.ln(), eta.ln(), x.clone(), j));
        u = x;
    }
    Ok(path)
}

/// The corner: the largest curvature (the curve turning from "fits the data" to "stays near
/// no change"), among the solutions inside the factors' bounds (one on a bound is the data
/// pulling a zone the points cannot see to an extreme).
fn corner(path: &[LPoint]) -> usize {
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

/// Zone pairs whose estimates correlate beyond 0.9 in the covariance `m`.
fn confused(m: &DMatrix<f64>, zones: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for a in 0..zones {
        for b in a + 1..zones {
            if (m[(a, b)] / (m[(a, a)] * m[(b, b)]).sqrt()).abs() > 0.9 {
                out.push((a, b));
            }
        }
    }
    out
}

/// Where further points would separate the zones, when some are not (`proposal.rs`):
/// candidates every 1/40 of the shaft and every 1/10 of the sleeve on the sleeve itself.
fn proposals(
    inp: &LocateInput,
    rotor: &crate::model::Rotor,
    cuts: &[f64],
    zones: &[ZoneChange],
    confused: &[(usize, usize)],
) -> Result<Vec<super::proposal::PointProposal>, ModelError> {
    if zones.iter().all(|z| z.separable) && confused.is_empty() {
        return Ok(Vec::new());
    }
    let l = rotor.length_m();
    let mut grid: Vec<crate::model::RotorPoint> = (1..40)
        .map(|k| crate::model::RotorPoint::shaft(l * k as f64 / 40.0))
        .collect();
    if let (Some(a), Some(b)) = (cuts.first(), cuts.last()) {
        grid.extend((0..10).map(|k| {
            crate::model::RotorPoint::sleeve(inp.sleeve, a + (b - a) * (k as f64 + 0.5) / 10.0)
        }));
    }
    super::proposal::propose(inp, &grid, 2, 0.3)
}

/// Fits the zone factors (see the module's doc).
///
/// # Errors
/// [`ModelError`] when the model cannot be solved or has too few modes.
pub fn locate(inp: &LocateInput) -> Result<Localisation, ModelError> {
    let n = if inp.separate {
        2 * inp.zones
    } else {
        inp.zones
    };
    let zero = vec![0.0; n];
    let (bf, bw) = model_at(inp, &zero)?;
    let mut path = l_curve(inp, &bf, &bw, &zero)?;
    let pick = corner(&path);
    let (lambda, _, _, u, j) = path.swap_remove(pick);
    // Identifiability is the points' and modes' property at the baseline (no change).
    let r0 = residuals(inp, &bf, &bw, &zero)?;
    let j0 = jacobian(inp, &bf, &bw, &zero, &r0)?;
    let f0 = j0.transpose() * &j0;
    let f = j.transpose() * &j;
    let a = &f + DMatrix::identity(n, n) * (lambda * lambda);
    let ai = a
        .clone()
        .try_inverse()
        .unwrap_or_else(|| DMatrix::from_element(n, n, f64::INFINITY));
    let cov = &ai * &f * &ai;
    let fi = f0
        .clone()
        .pseudo_inverse(1e-12 * f0.norm().max(1e-300))
        .ok();
    let unreg = |i: usize| {
        fi.as_ref().map_or(f64::INFINITY, |m| {
            let v = m[(i, i)];
            if v > 0.0 && f0[(i, i)] > 1e-12 * f0.norm() {
                v.sqrt()
            } else {
                f64::INFINITY
            }
        })
    };
    let rotor = inp.model.build()?;
    let cuts = {
        let s = rotor.sleeves().iter().find(|s| s.name == inp.sleeve);
        s.map(|s| s.contact_cuts()).unwrap_or_default()
    };
    let confused = fi.as_ref().map_or(Vec::new(), |m| confused(m, inp.zones));
    let zones = (0..inp.zones)
        .map(|i| {
            let it = if inp.separate { inp.zones + i } else { i };
            let (rw, rt) = (u[i].exp(), u[it].exp());
            let id_se = unreg(i);
            let separable = id_se <= 0.3;
            let se_w = rw * cov[(i, i)].max(0.0).sqrt();
            ZoneChange {
                zone: i,
                from_m: cuts.get(i).copied().unwrap_or(f64::NAN),
                to_m: cuts.get(i + 1).copied().unwrap_or(f64::NAN),
                k_w_ratio: rw,
                k_w_ratio_se: se_w,
                k_theta_ratio: rt,
                k_theta_ratio_se: rt * cov[(it, it)].max(0.0).sqrt(),
                separable,
                identifiability_se: id_se,
                changed: separable && (u[i].abs() > 2.0 * cov[(i, i)].max(0.0).sqrt()),
            }
        })
        .collect();
    let zones: Vec<ZoneChange> = zones;
    let proposed_points = proposals(inp, &rotor, &cuts, &zones, &confused)?;
    Ok(Localisation {
        zones,
        lambda,
        confused,
        data_rows: j.nrows(),
        proposed_points,
    })
}
