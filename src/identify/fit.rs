use super::objective::{
    condition_residuals, model_frequencies, pair, Objective, Pairing, EXTRA_MODES,
};
use super::parameters::Parameter;
use crate::model::{ModelError, RotorSpec};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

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
}

struct Problem<'a> {
    base: &'a RotorSpec,
    paths: Vec<String>,
    measured: &'a [f64],
    o: &'a IdentifyOptions,
    evaluations: std::cell::Cell<usize>,
}

impl Problem<'_> {
    fn residuals(&self, u: &[f64]) -> Result<Vec<f64>, ModelError> {
        self.evaluations.set(self.evaluations.get() + 1);
        let v: Vec<f64> = u.iter().map(|x| x.exp()).collect();
        match self.o.objective {
            Objective::Condition => condition_residuals(self.base, &self.paths, &v, self.measured),
            Objective::Frequency => {
                let extra = if self.o.pairing == Pairing::Auto {
                    EXTRA_MODES
                } else {
                    0
                };
                let f = model_frequencies(self.base, &self.paths, &v, self.measured.len() + extra)?;
                let idx = pair(self.measured, &f, self.o.pairing).ok_or_else(|| {
                    ModelError::Numerical("fewer model modes than measured frequencies".into())
                })?;
                Ok(self
                    .measured
                    .iter()
                    .zip(idx)
                    .map(|(m, j)| (f[j] - m) / m)
                    .collect())
            }
        }
    }

    fn jacobian(&self, u: &[f64], r0: &[f64]) -> Result<DMatrix<f64>, ModelError> {
        let h = 1e-6;
        let mut j = DMatrix::zeros(r0.len(), u.len());
        for k in 0..u.len() {
            let mut up = u.to_vec();
            up[k] += h;
            let r = self.residuals(&up)?;
            for i in 0..r0.len() {
                j[(i, k)] = (r[i] - r0[i]) / h;
            }
        }
        Ok(j)
    }
}

fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Levenberg–Marquardt in log space, projected onto the bounds.
fn levenberg_marquardt(
    p: &Problem,
    u0: Vec<f64>,
    lo: &[f64],
    hi: &[f64],
) -> Result<(Vec<f64>, f64, bool), ModelError> {
    let clamp = |u: &mut Vec<f64>| {
        u.iter_mut()
            .zip(lo.iter().zip(hi))
            .for_each(|(x, (a, b))| *x = x.clamp(*a, *b))
    };
    let mut u = u0;
    clamp(&mut u);
    let mut r = p.residuals(&u)?;
    let mut c = cost(&r);
    let mut lambda = 1e-3;
    let n = u.len();
    for _ in 0..p.o.max_iterations {
        let j = p.jacobian(&u, &r)?;
        let jt = j.transpose();
        let a = &jt * &j;
        let g = &jt * DVector::from_vec(r.clone());
        let mut improved = false;
        while lambda < 1e12 {
            let mut m = a.clone();
            for k in 0..n {
                m[(k, k)] += lambda * a[(k, k)].max(1e-12);
            }
            let Some(step) = m.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let mut un: Vec<f64> = u.iter().zip(step.iter()).map(|(x, d)| x + d).collect();
            clamp(&mut un);
            let rn = match p.residuals(&un) {
                Ok(r) => r,
                Err(_) => {
                    lambda *= 10.0;
                    continue;
                }
            };
            let cn = cost(&rn);
            if cn < c {
                let moved = un
                    .iter()
                    .zip(&u)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                let rel = (c - cn) / c.max(1e-300);
                u = un;
                r = rn;
                c = cn;
                lambda = (lambda / 3.0).max(1e-12);
                improved = true;
                if moved < 1e-7 || rel < 1e-10 {
                    return Ok((u, c, true));
                }
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            // No step lowers the cost: a (possibly bounded) minimum.
            return Ok((u, c, true));
        }
    }
    Ok((u, c, false))
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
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
    let p = Problem {
        base,
        paths: params.iter().map(|x| x.path.clone()).collect(),
        measured,
        o,
        evaluations: std::cell::Cell::new(0),
    };
    let lo: Vec<f64> = params.iter().map(|x| x.lower.ln()).collect();
    let hi: Vec<f64> = params.iter().map(|x| x.upper.ln()).collect();
    let mut spec = base.clone();
    let first: Vec<f64> = params.iter().map(|x| x.start(&mut spec).ln()).collect();
    let mut rng = Rng(o.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut results: Vec<(Vec<f64>, f64, bool)> = Vec::new();
    let mut from_file: Option<Vec<f64>> = None;
    let starts = o.starts.max(1);
    let mut failures = Vec::new();
    for s in 0..starts {
        let u0: Vec<f64> = if s == 0 {
            first.clone()
        } else {
            lo.iter()
                .zip(&hi)
                .map(|(a, b)| a + (b - a) * rng.next())
                .collect()
        };
        match levenberg_marquardt(&p, u0, &lo, &hi) {
            Ok(r) => {
                if s == 0 {
                    from_file = Some(r.0.clone());
                }
                results.push(r)
            }
            Err(e) => failures.push(e.to_string()),
        }
        progress(s + 1, starts);
    }
    if results.is_empty() {
        return Err(ModelError::Numerical(format!(
            "every start of the identification failed: {}",
            failures.join("; ")
        )));
    }
    results.sort_by(|a, b| a.1.total_cmp(&b.1));
    // Distinct optima: more than 5 % apart in some parameter.
    let mut optima: Vec<(Vec<f64>, f64, usize)> = Vec::new();
    for (u, c, _) in &results {
        match optima
            .iter_mut()
            .find(|(v, _, _)| v.iter().zip(u).all(|(a, b)| (a - b).abs() < 0.05))
        {
            Some(o) => o.2 += 1,
            None => optima.push((u.clone(), *c, 1)),
        }
    }
    let (u, c, converged) = results[0].clone();
    let r = p.residuals(&u)?;
    let j = p.jacobian(&u, &r)?;
    let (m, n) = (r.len(), u.len());
    let dof = if m > n { (m - n) as f64 } else { m as f64 };
    let s2 = cost(&r) / dof;
    let jtj = j.transpose() * &j;
    let cov = jtj.clone().try_inverse().map(|i| i * s2);
    let values: Vec<f64> = u.iter().map(|x| x.exp()).collect();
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
    let mut singular_values: Vec<f64> = j.clone().singular_values().iter().copied().collect();
    singular_values.sort_by(|a, b| b.total_cmp(a));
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
        warnings.push(format!("the best start did not converge in {} iterations; raise the iteration limit or add --starts", o.max_iterations));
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
    for a in 0..n {
        for b in a + 1..n {
            let rho = correlation[a][b];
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
        evaluations: p.evaluations.get(),
    })
}
