//! The shape weight from the data: σ_frequency / σ_shape estimated from the fit's own
//! residuals, group by group (iterated variance-component estimation, Helmert's method in
//! its simplest form: Koch, *Parameter Estimation and Hypothesis Testing in Linear Models*,
//! 1999, §3.6). Each group's variance is its residual sum of squares over its share of the
//! degrees of freedom, rows − Σ_{i∈group} H_ii with H = J (JᵀJ)⁻¹ Jᵀ the influence matrix, so
//! that a group's share of the fitted parameters is charged to it. Refitting with the
//! weight σ̂_f/σ̂_s until it settles weighs each residual by its measured scatter rather than
//! a constant: shapes noisier than assumed no longer pull a parameter the frequencies fix.

use nalgebra::DMatrix;

/// The residuals' scatter, group by group, at an optimum.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ResidualScatter {
    /// Standard deviation of a relative frequency residual.
    pub frequency: f64,
    /// Standard deviation of a unit-shape component's residual.
    pub shape: f64,
    /// The weight those give, σ_frequency/σ_shape (within [`WEIGHT_RANGE`]).
    pub weight: f64,
    /// The frequency group's degrees of freedom: its rows less its share Σ H_ii of the
    /// parameters.
    pub frequency_dof: f64,
    /// The shape group's.
    pub shape_dof: f64,
}

/// The weights an estimate may take: a group whose residuals vanish (exact data) would
/// otherwise weigh infinitely.
pub const WEIGHT_RANGE: (f64, f64) = (1e-4, 1e2);

/// Refits at most this many times while the weight moves by more than 10 %.
pub const MAX_REFITS: usize = 4;

/// The scatter of the `m` frequency rows and the shape rows (divided by `weight`) of the
/// residuals `r` with Jacobian `j`, each at least the recordings' `floor` where measured (a
/// group's residuals may be smaller than its noise by chance, or where the fit absorbs them:
/// the measured uncertainty is the honest lower bound); `None` where a group has no degree
/// of freedom.
pub(super) fn scatter(
    j: &DMatrix<f64>,
    r: &[f64],
    m: usize,
    weight: f64,
    floor: Option<MeasuredUncertainty>,
) -> Option<ResidualScatter> {
    let rows = r.len();
    if rows <= m {
        return None;
    }
    let jtj = j.transpose() * j;
    let inv = jtj.try_inverse()?;
    let h = |i: usize| (j.row(i) * &inv * j.row(i).transpose())[(0, 0)];
    let p_f: f64 = (0..m).map(h).sum();
    let p_s: f64 = (m..rows).map(h).sum();
    let (dof_f, dof_s) = (m as f64 - p_f, (rows - m) as f64 - p_s);
    if dof_f < 0.5 || dof_s < 0.5 {
        return None;
    }
    let ss_f: f64 = r[..m].iter().map(|x| x * x).sum();
    let ss_s: f64 = r[m..].iter().map(|x| (x / weight).powi(2)).sum();
    let (lo_f, lo_s) = floor.map_or((0.0, 0.0), |u| (u.frequency, u.shape));
    let (frequency, shape) = (
        (ss_f / dof_f).sqrt().max(lo_f),
        (ss_s / dof_s).sqrt().max(lo_s),
    );
    let w = (frequency / shape.max(1e-300)).clamp(WEIGHT_RANGE.0, WEIGHT_RANGE.1);
    Some(ResidualScatter {
        frequency,
        shape,
        weight: if w.is_finite() { w } else { weight },
        frequency_dof: dof_f,
        shape_dof: dof_s,
    })
}

/// The recordings' own standard uncertainties, as the shape weight's default takes them:
/// the shape weight σ_frequency/σ_shape from what the recordings measured, not from a fit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeasuredUncertainty {
    /// RMS over the modes of each frequency's relative standard uncertainty.
    pub frequency: f64,
    /// RMS over the modes and points of each unit-shape component's standard uncertainty.
    pub shape: f64,
}

impl MeasuredUncertainty {
    /// From each frequency's relative standard uncertainty and each shape component's;
    /// `None` where either group is empty or not positive and finite (a weight cannot follow).
    pub fn new(frequency_rel: &[f64], shape: &[f64]) -> Option<Self> {
        let rms = |x: &[f64]| {
            let ok = !x.is_empty() && x.iter().all(|v| v.is_finite() && *v >= 0.0);
            let r = (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt();
            (ok && r > 0.0).then_some(r)
        };
        Some(MeasuredUncertainty {
            frequency: rms(frequency_rel)?,
            shape: rms(shape)?,
        })
    }

    /// σ_frequency / σ_shape, within [`WEIGHT_RANGE`].
    pub fn weight(&self) -> f64 {
        (self.frequency / self.shape).clamp(WEIGHT_RANGE.0, WEIGHT_RANGE.1)
    }
}

/// Each row's variance `v` (the recordings' measured ones) scaled, group by group (the
/// first `m` rows the frequencies, the rest the shapes), by that group's max(1, χ²_g/ν_g):
/// χ²_g the group's sum of r²/v, ν_g its rows less its share Σ H_ii of the fitted parameters
/// (as in [`scatter`]). Where a group's residuals exceed what its measured uncertainty allows
/// (a model error, or noise the recordings did not show) its rows carry the residuals' own
/// scatter; where they do not, the measured uncertainty stands (a floor that a few residuals
/// cannot talk down). A group without a degree of freedom takes the whole fit's ratio.
pub(super) fn group_scaled(j: &DMatrix<f64>, r: &[f64], v: &[f64], m: usize) -> Vec<f64> {
    let rows = r.len();
    let n = j.ncols();
    let h: Vec<f64> = match (j.transpose() * j).try_inverse() {
        Some(inv) => (0..rows)
            .map(|i| (j.row(i) * &inv * j.row(i).transpose())[(0, 0)])
            .collect(),
        None => vec![n as f64 / rows.max(1) as f64; rows],
    };
    let chi2 = |a: usize, b: usize| (a..b).map(|i| r[i] * r[i] / v[i]).sum::<f64>();
    let dof = |a: usize, b: usize| (b - a) as f64 - h[a..b].iter().sum::<f64>();
    let whole = if rows > n {
        (chi2(0, rows) / (rows - n) as f64).max(1.0)
    } else {
        1.0
    };
    let factor = |a: usize, b: usize| {
        let d = dof(a, b);
        if d >= 0.5 {
            (chi2(a, b) / d).max(1.0)
        } else {
            whole
        }
    };
    let m = m.min(rows);
    let (ff, fs) = (factor(0, m), factor(m, rows));
    (0..rows)
        .map(|i| v[i] * if i < m { ff } else { fs })
        .collect()
}
