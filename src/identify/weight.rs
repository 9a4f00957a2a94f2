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
}

/// The weights an estimate may take: a group whose residuals vanish (exact data) would
/// otherwise weigh infinitely.
pub const WEIGHT_RANGE: (f64, f64) = (1e-4, 1e2);

/// Refits at most this many times while the weight moves by more than 10 %.
pub const MAX_REFITS: usize = 4;

/// The scatter of the `m` frequency rows and the shape rows (divided by `weight`) of the
/// residuals `r` with Jacobian `j`; `None` where a group has no degree of freedom.
pub(super) fn scatter(
    j: &DMatrix<f64>,
    r: &[f64],
    m: usize,
    weight: f64,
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
    let (frequency, shape) = ((ss_f / dof_f).sqrt(), (ss_s / dof_s).sqrt());
    let w = (frequency / shape.max(1e-300)).clamp(WEIGHT_RANGE.0, WEIGHT_RANGE.1);
    Some(ResidualScatter {
        frequency,
        shape,
        weight: if w.is_finite() { w } else { weight },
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
