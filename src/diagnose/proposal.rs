//! Where further measuring points would separate the zones a localisation cannot: for each
//! candidate position along the shaft, the Fisher information the shifts and the shapes at
//! the current points and the candidate would give at the baseline (no change), and the
//! candidate that brings the worst zone's standard error of ln k down most; greedily, one
//! point at a time, as `rotormodal points` places points for modes.

use super::locate::{jacobian, model_at, residuals, LocateInput};
use crate::identify::PointShapes;
use crate::model::{ModelError, RotorPoint};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// One proposed point.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PointProposal {
    /// The point: on the shaft or on the sleeve itself, x from the shaft's left end.
    pub point: RotorPoint,
    /// The worst zone's standard error of ln k before it.
    pub worst_se_before: f64,
    /// And with it (and the points proposed before it).
    pub worst_se_after: f64,
}

/// The worst (largest) standard error of ln θ over the zones, from the information `f`
/// (a tiny ridge keeps a singular one finite: huge).
fn worst_se(f: &DMatrix<f64>, zones: usize) -> f64 {
    let n = f.nrows();
    let ridge = 1e-10 * f.trace().max(1e-300) / n as f64;
    let a = f + DMatrix::identity(n, n) * ridge;
    if a.iter().any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    a.try_inverse().map_or(f64::INFINITY, |m| {
        (0..zones)
            .map(|i| m[(i, i)].max(0.0).sqrt())
            .fold(0.0, f64::max)
    })
}

/// The Fisher information at no change with shapes at `points`.
fn information(inp: &LocateInput, points: &[RotorPoint]) -> Result<DMatrix<f64>, ModelError> {
    let zero = vec![0.0; inp.parameters()];
    // Measured shapes equal to the model's at no change: only the Jacobian matters here.
    let mut probe = inp.clone();
    probe.shapes = None;
    probe.shape_sigma = None;
    let (f0, _) = model_at(&probe, &zero)?;
    let pts = PointShapes {
        points: points.to_vec(),
        shapes: Vec::new(),
    };
    probe.shapes = Some((pts.clone(), pts));
    let (_, w0) = model_at(&probe, &zero)?;
    let shapes: Vec<Vec<Complex64>> = inp
        .shifts
        .iter()
        .map(|(j, _, _)| w0[*j].iter().map(|x| Complex64::new(*x, 0.0)).collect())
        .collect();
    let pts = PointShapes {
        points: points.to_vec(),
        shapes,
    };
    probe.shapes = Some((pts.clone(), pts));
    let r = residuals(&probe, &f0, &w0, &zero)?;
    let j = jacobian(&probe, &f0, &w0, &zero, &r)?;
    Ok(j.transpose() * j)
}

/// Up to `count` points among `candidates` (on the shaft or a sleeve), each the one that
/// lowers the worst zone's standard error most, while it stays above `target`.
///
/// # Errors
/// [`ModelError`] when the model cannot be solved.
pub fn propose(
    inp: &LocateInput,
    candidates: &[RotorPoint],
    count: usize,
    target: f64,
) -> Result<Vec<PointProposal>, ModelError> {
    let Some((a, _)) = &inp.shapes else {
        return Ok(Vec::new());
    };
    let mut points = a.points.clone();
    let mut worst = worst_se(&information(inp, &points)?, inp.zones);
    let mut out = Vec::new();
    while out.len() < count && worst > target {
        let mut best: Option<(&RotorPoint, f64)> = None;
        for c in candidates {
            if points
                .iter()
                .any(|p| p.on == c.on && (p.x_m - c.x_m).abs() < 1e-3)
            {
                continue;
            }
            let mut with = points.clone();
            with.push(c.clone());
            let se = worst_se(&information(inp, &with)?, inp.zones);
            if best.is_none_or(|b| se < b.1) {
                best = Some((c, se));
            }
        }
        let Some((c, se)) = best else { break };
        if se >= worst {
            break;
        }
        out.push(PointProposal {
            point: c.clone(),
            worst_se_before: worst,
            worst_se_after: se,
        });
        points.push(c.clone());
        worst = se;
    }
    Ok(out)
}
