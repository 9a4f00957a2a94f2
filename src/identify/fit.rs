use super::evaluate::{Evaluator, Problem};
use super::lm::{minimise, Outcome};
use super::objective::{model_frequencies, pair, Objective, Pairing, EXTRA_MODES};
use super::parameters::Parameter;
use crate::model::{ModelError, RotorSpec};
use nalgebra::DMatrix;
use serde::Serialize;
use std::sync::atomic::AtomicUsize;

/// Identification options.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifyOptions {
    pub objective: Objective,
    pub pairing: Pairing,
    /// Number of starts: the file's values, then seeded random points in the log bounds.
    pub starts: usize,
    pub seed: u64,
    pub max_iterations: usize,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        IdentifyOptions {
            objective: Objective::Frequency,
            pairing: Pairing::Order,
            starts: 8,
            seed: 2026,
            max_iterations: 200,
        }
    }
}

/// A measured frequency and its model mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pair {
    pub measured_hz: f64,
    pub model_hz: f64,
    pub error_pct: f64,
    /// 1-based flexible model mode.
    pub model_mode: usize,
}

/// Another local optimum that a start reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alternative {
    pub values: Vec<f64>,
    pub rms_error_pct: f64,
    pub objective: f64,
    pub starts: usize,
}

/// How one start of the multi-start fit ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartSummary {
    /// ln-space start point, as values in the file's units.
    pub start: Vec<f64>,
    pub values: Vec<f64>,
    pub objective: f64,
    pub converged: bool,
    pub iterations: usize,
}

/// The identified parameters and how far to trust them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identification {
    pub paths: Vec<String>,
    pub values: Vec<f64>,
    /// Standard errors (delta method on the log-space covariance, scaled by the residual).
    pub standard_errors: Vec<f64>,
    pub correlation: Vec<Vec<f64>>,
    /// Singular values of the Jacobian of the residuals with respect to ln(parameters).
    pub singular_values: Vec<f64>,
    pub pairs: Vec<Pair>,
    pub rms_error_pct: f64,
    pub max_error_pct: f64,
    /// The minimised sum of squares (relative errors, or h values).
    pub objective: f64,
    pub at_bound: Vec<bool>,
    pub converged: bool,
    /// Distinct optima, best first (the first is this one).
    pub alternatives: Vec<Alternative>,
    pub warnings: Vec<String>,
    pub evaluations: usize,
    /// Every start in order (the first from the file's values); failed starts are left out.
    pub starts: Vec<StartSummary>,
}

/// The starting points: the file's values, then seeded uniform points in the log bounds.
fn starting_points(
    first: &[f64],
    lo: &[f64],
    hi: &[f64],
    starts: usize,
    seed: u64,
) -> Vec<Vec<f64>> {
    let mut rng = crate::rng::XorShift64::from_seed(seed);
    (0..starts)
        .map(|s| {
            if s == 0 {
                first.to_vec()
            } else {
                lo.iter()
                    .zip(hi)
                    .map(|(a, b)| a + (b - a) * rng.next_f64())
                    .collect()
            }
        })
        .collect()
}

/// Runs every start, in parallel over the machine's cores; the results are in start order and
/// do not depend on the number of threads (each start is deterministic and independent).
fn run_starts(
    p: &Problem,
    points: &[Vec<f64>],
    lo: &[f64],
    hi: &[f64],
    max_iterations: usize,
    progress: &mut dyn FnMut(usize, usize),
) -> Vec<Result<Outcome, ModelError>> {
    use rayon::prelude::*;
    let total = points.len();
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|scope| {
        let work = scope.spawn(move || {
            points
                .par_iter()
                .map_with(tx, |tx, u0| {
                    let mut ev = Evaluator::new(p);
                    let out = minimise(&mut ev, u0, lo, hi, max_iterations);
                    let _ = tx.send(());
                    out
                })
                .collect::<Vec<_>>()
        });
        let mut done = 0;
        while rx.recv().is_ok() {
            done += 1;
            progress(done, total);
        }
        work.join().unwrap_or_else(|e| std::panic::resume_unwind(e))
    })
}

/// Distinct optima among the converged starts, best first: more than 5 % apart in some
/// parameter. Each with its cost and how many starts reached it.
fn distinct_optima(converged: &[&Outcome]) -> Vec<(Vec<f64>, f64, usize)> {
    let mut optima: Vec<(Vec<f64>, f64, usize)> = Vec::new();
    for o in converged {
        let u = &o.point.u;
        match optima
            .iter_mut()
            .find(|(v, _, _)| v.iter().zip(u).all(|(a, b)| (a - b).abs() < 0.05))
        {
            Some(x) => x.2 += 1,
            None => optima.push((u.clone(), o.point.cost(), 1)),
        }
    }
    optima
}

/// Standard errors, correlations and singular values from the Jacobian at the optimum.
struct Covariance {
    standard_errors: Vec<f64>,
    correlation: Vec<Vec<f64>>,
    singular_values: Vec<f64>,
}

fn covariance(j: &DMatrix<f64>, r: &[f64], values: &[f64]) -> Result<Covariance, ModelError> {
    let (m, n) = (r.len(), values.len());
    let dof = if m > n { (m - n) as f64 } else { m as f64 };
    let s2 = cost(r) / dof;
    let jtj = j.transpose() * j;
    let cov = jtj.try_inverse().map(|i| i * s2);
    let standard_errors: Vec<f64> = (0..n)
        .map(|k| {
            cov.as_ref()
                .map_or(f64::INFINITY, |cv| values[k] * cv[(k, k)].max(0.0).sqrt())
        })
        .collect();
    let correlation: Vec<Vec<f64>> = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    cov.as_ref()
                        .map_or(f64::NAN, |cv| cv[(a, b)] / (cv[(a, a)] * cv[(b, b)]).sqrt())
                })
                .collect()
        })
        .collect();
    let mut singular_values: Vec<f64> =
        crate::model::eigen::singular_values(j).ok_or_else(|| {
            ModelError::Numerical("the SVD of the identification Jacobian did not converge".into())
        })?;
    singular_values.sort_by(|a, b| b.total_cmp(a));
    Ok(Covariance {
        standard_errors,
        correlation,
        singular_values,
    })
}

fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Identifies `params` of `base` from the `measured` frequencies (Hz). `progress` is called
/// after each start with (done, total).
pub fn identify(
    base: &RotorSpec,
    params: &[Parameter],
    measured: &[f64],
    o: &IdentifyOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Identification, ModelError> {
    if params.is_empty() {
        return Err(ModelError::invalid(
            "--free",
            "at least one parameter path",
            "none",
        ));
    }
    if measured.is_empty() {
        return Err(ModelError::invalid(
            "--measured",
            "at least one measured frequency",
            "none",
        ));
    }
    let evaluations = AtomicUsize::new(0);
    let p = Problem {
        base,
        paths: params.iter().map(|x| x.path.clone()).collect(),
        measured,
        objective: o.objective,
        pairing: o.pairing,
        evaluations: &evaluations,
    };
    let lo: Vec<f64> = params.iter().map(|x| x.lower.ln()).collect();
    let hi: Vec<f64> = params.iter().map(|x| x.upper.ln()).collect();
    let mut spec = base.clone();
    let first: Vec<f64> = params.iter().map(|x| x.start(&mut spec).ln()).collect();
    let starts = o.starts.max(1);
    let points = starting_points(&first, &lo, &hi, starts, o.seed);
    let outcomes = run_starts(&p, &points, &lo, &hi, o.max_iterations, progress);
    let from_file: Option<Vec<f64>> = outcomes[0].as_ref().ok().map(|x| x.point.u.clone());
    let failures: Vec<String> = outcomes
        .iter()
        .filter_map(|x| x.as_ref().err().map(|e| e.to_string()))
        .collect();
    let mut results: Vec<&Outcome> = outcomes.iter().filter_map(|x| x.as_ref().ok()).collect();
    if results.is_empty() {
        return Err(ModelError::Numerical(format!(
            "every start of the identification failed: {}",
            failures.join("; ")
        )));
    }
    results.sort_by(|a, b| a.point.cost().total_cmp(&b.point.cost()));
    let unconverged = results.iter().filter(|x| !x.converged).count();
    let converged_results: Vec<&Outcome> =
        results.iter().copied().filter(|x| x.converged).collect();
    let optima = distinct_optima(&converged_results);
    // The best converged start; an unconverged one only when no start converged.
    let best = converged_results.first().copied().unwrap_or(results[0]);
    let (u, c, converged) = (best.point.u.clone(), best.point.cost(), best.converged);
    let mut ev = Evaluator::new(&p);
    let x = ev.point(&u)?;
    let j = ev.jacobian(&x)?;
    let r = x.residuals.clone();
    let (m, n) = (r.len(), u.len());
    let values: Vec<f64> = u.iter().map(|x| x.exp()).collect();
    let Covariance {
        standard_errors,
        correlation,
        singular_values,
    } = covariance(&j, &r, &values)?;
    // Frequencies and pairs at the optimum (for either objective).
    let extra = if o.pairing == Pairing::Auto || o.objective == Objective::Condition {
        EXTRA_MODES
    } else {
        0
    };
    let f = model_frequencies(base, &p.paths, &values, measured.len() + extra)?;
    let pairing = if o.objective == Objective::Condition {
        Pairing::Auto
    } else {
        o.pairing
    };
    let idx =
        pair(measured, &f, pairing).unwrap_or_else(|| (0..measured.len().min(f.len())).collect());
    let pairs: Vec<Pair> = measured
        .iter()
        .zip(&idx)
        .map(|(mf, &j)| Pair {
            measured_hz: *mf,
            model_hz: f[j],
            error_pct: 100.0 * (f[j] - mf) / mf,
            model_mode: j + 1,
        })
        .collect();
    let rms = |pr: &[Pair]| {
        (pr.iter().map(|x| x.error_pct * x.error_pct).sum::<f64>() / pr.len() as f64).sqrt()
    };
    let rms_error_pct = rms(&pairs);
    let max_error_pct = pairs.iter().map(|x| x.error_pct.abs()).fold(0.0, f64::max);
    let at_bound: Vec<bool> = (0..n)
        .map(|k| (u[k] - lo[k]).abs() < 1e-6 || (hi[k] - u[k]).abs() < 1e-6)
        .collect();
    let mut warnings = Vec::new();
    for k in (0..n).filter(|&k| at_bound[k]) {
        warnings.push(format!(
            "{} ended at a bound ({:.6e}); widen --bounds if that bound is not physical",
            p.paths[k], values[k]
        ));
    }
    if !converged {
        warnings.push(format!("no start converged in {} iterations; the values are the best point reached, not an optimum", o.max_iterations));
    } else if unconverged > 0 {
        warnings.push(format!(
            "{unconverged} of {starts} starts did not converge in {} iterations and are left out of the optima",
            o.max_iterations
        ));
    }
    let cond = singular_values.first().copied().unwrap_or(0.0)
        / singular_values.last().copied().unwrap_or(0.0).max(1e-300);
    if m < n {
        warnings.push(format!(
            "{m} measured frequencies for {n} parameters: the problem is under-determined"
        ));
    }
    let loose: Vec<String> = (0..n)
        .filter(|&k| !(standard_errors[k] <= 0.5 * values[k]))
        .map(|k| {
            format!(
                "{} (±{:.0} %)",
                p.paths[k],
                100.0 * standard_errors[k] / values[k]
            )
        })
        .collect();
    if !loose.is_empty() && cond <= 1e3 && m >= n {
        warnings.push(format!(
            "poorly determined by these frequencies: {}",
            loose.join(", ")
        ));
    }
    if cond > 1e3 || m < n {
        let weak: Vec<&str> = (0..n)
            .filter(|&k| standard_errors[k] > 0.2 * values[k] || !standard_errors[k].is_finite())
            .map(|k| p.paths[k].as_str())
            .collect();
        warnings.push(format!(
            "ill-conditioned: the Jacobian's singular values span a ratio of {cond:.1e}{}",
            if weak.is_empty() {
                String::new()
            } else {
                format!("; poorly determined: {}", weak.join(", "))
            }
        ));
    }
    for (a, row) in correlation.iter().enumerate() {
        for (b, &rho) in row.iter().enumerate().skip(a + 1) {
            if rho.abs() > 0.95 {
                warnings.push(format!("{} and {} are strongly correlated (ρ = {rho:.3}): the data fix a combination of them, not each", p.paths[a], p.paths[b]));
            }
        }
    }
    let alternatives: Vec<Alternative> = optima
        .iter()
        .map(|(uu, cc, count)| {
            let v: Vec<f64> = uu.iter().map(|x| x.exp()).collect();
            let rms_alt = model_frequencies(base, &p.paths, &v, measured.len() + EXTRA_MODES)
                .ok()
                .and_then(|f| {
                    pair(measured, &f, pairing).map(|idx| {
                        measured
                            .iter()
                            .zip(idx)
                            .map(|(mf, j)| 100.0 * (f[j] - mf) / mf)
                            .collect::<Vec<f64>>()
                    })
                })
                .map_or(f64::NAN, |e| {
                    (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt()
                });
            Alternative {
                values: v,
                rms_error_pct: rms_alt,
                objective: *cc,
                starts: *count,
            }
        })
        .collect();
    if let Some(ff) = &from_file {
        let differs = ff.iter().zip(&u).any(|(a, b)| (a - b).abs() > 0.2);
        if differs {
            let here = alternatives.iter().find(|a| {
                a.values
                    .iter()
                    .zip(ff)
                    .all(|(v, w)| (v.ln() - w).abs() < 0.05)
            });
            warnings.push(format!(
                "the best fit (RMS {:.2} %) is not the optimum reached from the file's values{}: {}; check which is physically plausible and narrow --bounds to exclude the other",
                rms_error_pct,
                here.map_or(String::new(), |h| format!(" (RMS {:.2} %)", h.rms_error_pct)),
                p.paths.iter().zip(&values).map(|(n, v)| format!("{n} = {v:.4e}")).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    for alt in alternatives.iter().skip(1) {
        if alt.objective <= 1.1 * c.max(1e-300) || alt.rms_error_pct <= 1.1 * rms_error_pct {
            warnings.push(format!(
                "another start reached a different parameter set with a similar fit (RMS {:.2} % vs {:.2} %): {}",
                alt.rms_error_pct,
                rms_error_pct,
                p.paths.iter().zip(&alt.values).map(|(n, v)| format!("{n} = {v:.4e}")).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    Ok(Identification {
        paths: p.paths.clone(),
        values,
        standard_errors,
        correlation,
        singular_values,
        pairs,
        rms_error_pct,
        max_error_pct,
        objective: c,
        at_bound,
        converged,
        alternatives,
        warnings,
        evaluations: evaluations.load(std::sync::atomic::Ordering::Relaxed),
        starts: points
            .iter()
            .zip(&outcomes)
            .filter_map(|(u0, o)| {
                o.as_ref().ok().map(|o| StartSummary {
                    start: u0.iter().map(|x| x.exp()).collect(),
                    values: o.point.u.iter().map(|x| x.exp()).collect(),
                    objective: o.point.cost(),
                    converged: o.converged,
                    iterations: o.iterations,
                })
            })
            .collect(),
    })
}
