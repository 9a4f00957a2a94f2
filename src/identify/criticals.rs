//! Measured critical speeds against the model, and as data for identification: the model's
//! critical speeds (the order lines of `campbell`), each measured critical paired with the
//! model's of its order and whirl, the model's unbalance response fitted to a measured Bode
//! plot, and bearing stiffness (and damping) fitted to measured criticals (and amplification
//! factors) by Levenberg–Marquardt in log space.
//!
//! The model's amplification factor is the half-power AF of its own unbalance response at
//! the probe, as the run-up measures it (`criticals_af`); 1/(2ζ) of its damped root only
//! where the run-up's JSON does not say where the unbalance and the probe sat, with a note.

use super::criticals_af::{grid_af, half_power_af, model_af};
use super::parameters::Parameter;
use super::probe_scatter::with_probe_scatter;
use crate::model::campbell::{critical_speeds, CriticalSpeed, RAD_S_PER_RPM};
use crate::model::unbalance::response_peak;
use crate::model::{ModelError, Rotor, RotorSpec, Whirl};
use crate::setting::Setting;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// A measured critical speed as identification data.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredCriticalSpeed {
    /// Excitation order (1 = synchronous).
    pub order: f64,
    /// Peak speed, rpm.
    pub speed_rpm: f64,
    /// Its standard error, rpm.
    pub speed_se_rpm: f64,
    /// API 684 amplification factor, where both half-power points were measured.
    pub amplification_factor: Option<f64>,
    /// Its standard error.
    pub amplification_factor_se: Option<f64>,
    /// The whirl direction: backward only where a probe pair showed it.
    pub whirl: Whirl,
    /// Where the probe measured, m from the shaft's left end (its name `NAME@M`, or the
    /// run-up's model comparison).
    pub position_m: Option<f64>,
    /// Where the unbalance sat, m (`runup --against --unbalance M`): with it and a position,
    /// the model's critical is its unbalance-response peak at the probe, like the measured one.
    pub unbalance_m: Option<f64>,
    /// Time derivatives of displacement the probe measured (0 displacement, 1 velocity, 2
    /// acceleration; from the run-up's `quantity`, or its channel's unit), `None` when not
    /// known: the model's response peak is then not used.
    pub derivatives: Option<u32>,
    /// The speeds of the run-up's points around the critical (its half-power band and half
    /// of it each side), rpm, increasing: the model's AF is taken on them by the run-up's
    /// own steps (`criticals_af::grid_af`). Empty where the JSON holds no points.
    #[serde(skip)]
    pub grid_rpm: Vec<f64>,
}

/// Where the unbalance and the probe of measured `m` sat and what the probe measured, where
/// all three are known and `m` is a forward 1× critical: the model's response at the probe
/// is then what the run-up measured.
fn probe_of(m: &MeasuredCriticalSpeed) -> Option<((f64, f64), u32)> {
    let (Some(u), Some(x), Whirl::Forward, Some(n)) =
        (m.unbalance_m, m.position_m, m.whirl, m.derivatives)
    else {
        return None;
    };
    ((m.order - 1.0).abs() <= 1e-12).then_some(((u, x), n))
}

/// The model's critical speed to set beside measured `m`, rpm, from the crossing `c` of its
/// order and whirl: with the unbalance's and the probe's positions known, the peak of the
/// model's unbalance response at the probe near the crossing (what the probe measures), else
/// the crossing; and whether it is the response peak.
pub fn model_peak_rpm(
    rotor: &Rotor,
    m: &MeasuredCriticalSpeed,
    c: &CriticalSpeed,
) -> Result<(f64, bool), ModelError> {
    let Some((at, n)) = probe_of(m) else {
        return Ok((c.speed_rpm, false));
    };
    Ok(match response_peak(rotor, at, n, c.speed_rad_s, 0.03)? {
        Some(w) => (w / RAD_S_PER_RPM, true),
        None => (c.speed_rpm, false),
    })
}

/// The model's critical speeds of `orders` from rest to 1.15 × `top_rpm` (a 25-speed grid, the
/// band up to the highest order line at the top speed).
///
/// # Errors
/// As [`critical_speeds`].
pub fn model_criticals(
    rotor: &Rotor,
    orders: &[f64],
    top_rpm: f64,
) -> Result<Vec<CriticalSpeed>, ModelError> {
    let top = 1.15 * top_rpm * RAD_S_PER_RPM;
    let speeds: Vec<f64> = (0..=24).map(|k| top * k as f64 / 24.0).collect();
    let n_max = orders.iter().fold(1.0_f64, |a, &b| a.max(b));
    critical_speeds(rotor, &speeds, orders, 1.05 * n_max * top / (2.0 * PI))
}

/// The model critical of `order` and `whirl` nearest `speed_rpm`.
pub fn nearest_critical(
    model: &[CriticalSpeed],
    order: f64,
    whirl: Whirl,
    speed_rpm: f64,
) -> Option<&CriticalSpeed> {
    model
        .iter()
        .filter(|c| (c.order - order).abs() < 1e-9 && c.whirl == whirl)
        .min_by(|a, b| {
            (a.speed_rpm - speed_rpm)
                .abs()
                .total_cmp(&(b.speed_rpm - speed_rpm).abs())
        })
}

/// A fitted parameter.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriticalParameter {
    /// Its path.
    pub path: String,
    /// The fitted value, in the file's units.
    pub value: f64,
    /// Its standard error from the measured criticals' standard errors (linearised).
    pub se: f64,
    /// True where the fit ended on a bound (the standard error then means little).
    pub at_bound: bool,
    /// Whether the linearised standard error describes the fit: one standard error along
    /// each principal direction of the covariance (both ways) raised the χ² by between
    /// 0.5 and 2 times the 1 a linear model gives. Where not, the
    /// criticals do not determine this parameter as its SE says (typically several
    /// parameters that move the criticals alike, determined only in combination).
    pub se_linear: bool,
}

/// One measured critical against the fitted model.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriticalPair {
    /// The measured critical.
    pub measured: MeasuredCriticalSpeed,
    /// The model's of the same order and whirl nearest it, rpm: its unbalance-response
    /// peak at the probe where the unbalance's and the probe's positions are known
    /// (`response_peak`), else the crossing of its order line.
    pub model_rpm: f64,
    /// Whether `model_rpm` is the unbalance-response peak at the probe.
    pub response_peak: bool,
    /// (model − measured)/measured, %.
    pub error_pct: f64,
    /// The model's amplification factor there (damped supports): the half-power AF of its
    /// unbalance response at the probe where `af_half_power`, else 1/(2ζ) of its root.
    pub model_af: Option<f64>,
    /// Whether `model_af` is the half-power AF of the model's response at the probe (what
    /// the run-up measured), not 1/(2ζ).
    pub af_half_power: bool,
}

/// The identification from measured critical speeds.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriticalFit {
    /// The parameters.
    pub parameters: Vec<CriticalParameter>,
    /// Each measured critical against the fitted model.
    pub pairs: Vec<CriticalPair>,
    /// χ² of the residuals weighted by their standard errors.
    pub chi_squared: f64,
    /// Its degrees of freedom (residuals − parameters).
    pub degrees_of_freedom: usize,
    /// Whether the amplification factors took part (a damping parameter is free).
    pub uses_af: bool,
    /// Iterations used; converged when a step moved every ln(parameter) by less than 1e-7.
    pub iterations: usize,
    /// True when converged within the iteration limit.
    pub converged: bool,
    /// What the fit could not use as given, and what it did instead.
    pub notes: Vec<String>,
}

/// Least share of the linear model's χ² rise that one standard error must give (and at most
/// its reciprocal) for the linearised standard errors to stand: a factor 2 either way is a
/// standard error wrong by √2 or more.
pub const LINEAR_RISE: f64 = 0.5;

/// Finite-difference step in ln(parameter). The model's response peak is found to about
/// 1e-8 of its speed (a flat maximum located by comparing amplitudes), 2e-5 rpm on the
/// exciter; a step of 1e-4 moved it by only 1e-3 rpm, and with two bearings' stiffness free
/// (columns within 2 % of parallel) that noise made JᵀJ singular: standard errors of 4e12 N/m
/// and steps that stalled in the valley. At 2e-3 the peak moves 0.02 rpm, 1000 times its
/// noise, and central differences keep the curvature's error at O(h²).
const JACOBIAN_STEP: f64 = 2e-3;

pub(super) struct CriticalProblem<'a> {
    spec: RotorSpec,
    params: &'a [Parameter],
    measured: &'a [MeasuredCriticalSpeed],
    uses_af: bool,
    top_rpm: f64,
}

impl CriticalProblem<'_> {
    fn rotor(&self, u: &[f64]) -> Result<Rotor, ModelError> {
        let mut spec = self.spec.clone();
        for (p, v) in self.params.iter().zip(u) {
            spec.set(&p.path, &format!("{:?}", v.exp()))?;
        }
        spec.build()
    }

    /// Weighted residuals and the pairs at `u`.
    pub(super) fn residuals(&self, u: &[f64]) -> Result<(Vec<f64>, Vec<CriticalPair>), ModelError> {
        let rotor = self.rotor(u)?;
        let mut orders: Vec<f64> = self.measured.iter().map(|m| m.order).collect();
        orders.sort_by(f64::total_cmp);
        orders.dedup();
        let model = model_criticals(&rotor, &orders, self.top_rpm)?;
        let (mut r, mut pairs) = (Vec::new(), Vec::new());
        for m in self.measured {
            let c = nearest_critical(&model, m.order, m.whirl, m.speed_rpm).ok_or_else(|| {
                ModelError::Numerical(format!(
                    "the model has no {:?} critical speed of order {} below {:.0} rpm to pair with the measured one at {:.1} rpm",
                    m.whirl, m.order, 1.15 * self.top_rpm, m.speed_rpm
                ))
            })?;
            let (model_rpm, response_peak) = model_peak_rpm(&rotor, m, c)?;
            r.push((model_rpm - m.speed_rpm) / m.speed_se_rpm);
            // Like with like: the half-power AF of the model's response at the probe, around
            // its response peak; 1/(2ζ) only where the run-up did not say where they sat.
            let (af, af_half_power) = match (self.uses_af, probe_of(m)) {
                (false, _) => (None, false),
                (true, Some((at, n))) if response_peak => {
                    let scale = model_rpm / m.speed_rpm;
                    let af = match grid_af(&rotor, at, n, &m.grid_rpm, scale)? {
                        Some(a) => Some(a),
                        None => half_power_af(&rotor, at, n, model_rpm * RAD_S_PER_RPM)?
                            .map(|h| h.amplification_factor),
                    };
                    (af, true)
                }
                (true, _) => (model_af(&rotor, c)?, false),
            };
            if let (Some(a), Some(ma), Some(se)) =
                (af, m.amplification_factor, m.amplification_factor_se)
            {
                r.push((a - ma) / se.max(1e-6 * ma));
            }
            pairs.push(CriticalPair {
                measured: m.clone(),
                model_rpm,
                error_pct: 100.0 * (model_rpm / m.speed_rpm - 1.0),
                model_af: af,
                af_half_power,
                response_peak,
            });
        }
        Ok((r, pairs))
    }

    /// Central differences in ln(parameter), step [`JACOBIAN_STEP`].
    fn jacobian(&self, u: &[f64], r0: &[f64]) -> Result<DMatrix<f64>, ModelError> {
        let h = JACOBIAN_STEP;
        let mut j = DMatrix::zeros(r0.len(), u.len());
        for k in 0..u.len() {
            let at = |d: f64| -> Result<Vec<f64>, ModelError> {
                let mut v = u.to_vec();
                v[k] += d;
                let (r, _) = self.residuals(&v)?;
                if r.len() != r0.len() {
                    return Err(ModelError::Numerical(
                        "the model's amplification factors appear or vanish within a finite-difference step".into(),
                    ));
                }
                Ok(r)
            };
            let (rp, rm) = (at(h)?, at(-h)?);
            for i in 0..r0.len() {
                j[(i, k)] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        Ok(j)
    }
}

/// The state of the fit: ln(parameters), weighted residuals, their Jacobian.
pub(super) struct Iterate {
    pub(super) u: Vec<f64>,
    pub(super) r: Vec<f64>,
    pub(super) j: DMatrix<f64>,
}

pub(super) fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Levenberg–Marquardt from `x` within [lo, hi]: (iterations, converged).
fn minimise(
    problem: &CriticalProblem,
    x: &mut Iterate,
    (lo, hi): (&[f64], &[f64]),
    max_iterations: usize,
) -> Result<(usize, bool), ModelError> {
    let n = x.u.len();
    let mut lambda = 1e-3;
    for it in 1..=max_iterations {
        let jtj = x.j.transpose() * &x.j;
        let g = x.j.transpose() * DVector::from_column_slice(&x.r);
        let mut accepted = None;
        // At most 30 trial steps, each with four times the damping of the last.
        for _ in 0..30 {
            let mut a = jtj.clone();
            for k in 0..n {
                a[(k, k)] += lambda * jtj[(k, k)].max(1e-12);
            }
            let Some(step) = a.lu().solve(&(-&g)) else {
                break;
            };
            let v: Vec<f64> = (0..n)
                .map(|k| (x.u[k] + step[k].clamp(-2.0, 2.0)).clamp(lo[k], hi[k]))
                .collect();
            let (rv, _) = problem.residuals(&v)?;
            if rv.len() == x.r.len() && cost(&rv) <= cost(&x.r) {
                accepted = Some((v, rv));
                break;
            }
            lambda *= 4.0;
        }
        let Some((v, rv)) = accepted else {
            return Ok((it, true));
        };
        let moved = (0..n).map(|k| (v[k] - x.u[k]).abs()).fold(0.0, f64::max);
        let done = moved < 1e-7 || cost(&x.r) - cost(&rv) <= 1e-12 * cost(&x.r);
        lambda /= 3.0;
        x.j = problem.jacobian(&v, &rv)?;
        (x.u, x.r) = (v, rv);
        if done {
            return Ok((it, true));
        }
    }
    Ok((max_iterations, false))
}

/// Fits `params` of `spec` to the measured critical speeds (and, when a damping parameter —
/// a path ending in `c_w` or `c_theta` — is free, the amplification factors): weighted least
/// squares, r = (model − measured)/SE, in ln(parameter) within the bounds, from the file's
/// values; at most `max_iterations` Levenberg–Marquardt steps. Each measured critical is
/// paired, at every step, with the model's of its order and whirl nearest it. The standard
/// errors are the linearised ones, scaled by √(χ²/dof) where that exceeds 1 (the measured
/// criticals' standard errors cover their noise, not the differences between probes that
/// see other modes beside the critical one).
///
/// # Errors
/// [`ModelError`] for a path that is not a number of the file, no measured critical, more
/// parameters than residuals, or a model with no critical to pair a measured one with.
pub fn identify_from_criticals(
    spec: &RotorSpec,
    params: &[Parameter],
    measured: &[MeasuredCriticalSpeed],
    max_iterations: usize,
) -> Result<CriticalFit, ModelError> {
    let uses_af = params
        .iter()
        .any(|p| p.path.ends_with("c_w") || p.path.ends_with("c_theta"));
    let (measured, notes) = with_probe_scatter(measured);
    let measured = measured.as_slice();
    let top_rpm = measured.iter().fold(0.0_f64, |a, m| a.max(m.speed_rpm));
    let mut spec = spec.clone();
    let u: Vec<f64> = params.iter().map(|p| p.start(&mut spec).ln()).collect();
    let (lo, hi): (Vec<f64>, Vec<f64>) =
        params.iter().map(|p| (p.lower.ln(), p.upper.ln())).unzip();
    let problem = CriticalProblem {
        spec,
        params,
        measured,
        uses_af,
        top_rpm,
    };
    let (r, _) = problem.residuals(&u)?;
    if r.len() < params.len() {
        return Err(ModelError::setting(
            Setting::Free,
            "",
            format!("at most {} parameter(s): one per measured critical speed (and amplification factor)", r.len()),
            params.len(),
        ));
    }
    let j = problem.jacobian(&u, &r)?;
    let mut x = Iterate { u, r, j };
    let (iterations, converged) = minimise(&problem, &mut x, (&lo, &hi), max_iterations)?;
    let (_, pairs) = problem.residuals(&x.u)?;
    let dof = x.r.len() - params.len();
    let chi2 = cost(&x.r);
    let birge = if dof > 0 {
        (chi2 / dof as f64).max(1.0)
    } else {
        1.0
    };
    let cov = (x.j.transpose() * &x.j).try_inverse();
    let (linear, nonlinear) =
        super::critical_linearity::linear_directions(&problem, &x, (&lo, &hi));
    let parameters = params
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let value = x.u[k].exp();
            CriticalParameter {
                path: p.path.clone(),
                value,
                se: cov
                    .as_ref()
                    .map_or(f64::NAN, |c| value * (birge * c[(k, k)]).max(0.0).sqrt()),
                at_bound: (x.u[k] - lo[k]).abs() < 1e-9 || (hi[k] - x.u[k]).abs() < 1e-9,
                se_linear: linear[k],
            }
        })
        .collect::<Vec<CriticalParameter>>();
    let notes = fit_notes(notes, (&parameters, &pairs), params, nonlinear.as_deref());
    Ok(CriticalFit {
        parameters,
        pairs,
        chi_squared: chi2,
        degrees_of_freedom: dof,
        uses_af,
        iterations,
        converged,
        notes,
    })
}

/// The fit's notes: `notes` (the probe scatter's), one where AFs were set against 1/(2ζ), a
/// sentence where the linearised standard
/// errors do not describe the fit (`nonlinear`, why), and one per parameter on a bound.
fn fit_notes(
    mut notes: Vec<String>,
    (parameters, pairs): (&[CriticalParameter], &[CriticalPair]),
    params: &[Parameter],
    nonlinear: Option<&str>,
) -> Vec<String> {
    let by_root = pairs
        .iter()
        .filter(|p| p.model_af.is_some() && !p.af_half_power)
        .count();
    if by_root > 0 {
        // 1/(2ζ) is not what a probe beside other modes measures (3.5 % of stiffness on the
        // two-disk rotor when it was used for all): say so rather than fit it silently.
        notes.push(format!(
            "{by_root} measured amplification factor(s) set against the model's 1/(2ζ), not the half-power AF of its response at the probe (the run-up JSON does not say where the unbalance and the probe sat, or what the probe measured: run `runup --rotor R --against --unbalance M` with channels named NAME@M and a unit); a damping fitted to them may be off"
        ));
    }
    if let Some(why) = nonlinear {
        notes.push(format!(
            "the linearised standard errors of {} do not describe this fit: {why}; the criticals determine these parameters only in combination (or not at all), and the SEs printed are no confidence intervals",
            parameters
                .iter()
                .filter(|q| !q.se_linear)
                .map(|q| q.path.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    for (q, p) in parameters.iter().zip(params).filter(|(q, _)| q.at_bound) {
        // A value on its bound is where the search stopped, not where the data put it: its
        // standard error is that of a constrained point.
        notes.push(format!(
            "{} ended on its search bound ({:.6e}; bounds {:.6e} to {:.6e}): the data may put it beyond; widen them with --bounds {}=LOW:HIGH",
            q.path, q.value, p.lower, p.upper, q.path
        ));
    }
    notes
}
