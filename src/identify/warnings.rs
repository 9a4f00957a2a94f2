//! The warnings about a finished identification: failed and unconverged starts, bounds,
//! how well the data determine the parameters, what the shapes add, and other optima.

use super::options::IdentifyOptions;
use super::result::{Identification, Warning};

/// The warnings about a finished identification, in the order a reader needs them: bounds and
/// convergence, then how well the data determine the parameters, then other optima.
pub(super) fn diagnose(
    id: &Identification,
    unconverged: usize,
    o: &IdentifyOptions,
    failures: Option<(usize, String)>,
    from_file: Option<(usize, &[f64])>,
) -> Vec<Warning> {
    let mut w = Vec::new();
    if let Some((failed, first)) = failures {
        w.push(Warning::StartsFailed {
            failed,
            starts: o.starts.max(1),
            first,
        });
    }
    convergence(id, unconverged, o, &mut w);
    determination(id, &mut w);
    other_optima(id, from_file, &mut w);
    w
}

/// Parameters on a bound, starts that did not converge.
fn convergence(id: &Identification, unconverged: usize, o: &IdentifyOptions, w: &mut Vec<Warning>) {
    let params = &id.parameters;
    for q in params.iter().filter(|q| q.at_bound) {
        w.push(Warning::AtBound {
            path: q.path.clone(),
            value: q.value,
        });
    }
    if !id.converged {
        w.push(Warning::NoStartConverged {
            max_iterations: o.max_iterations,
        });
    } else if unconverged > 0 {
        w.push(Warning::StartsUnconverged {
            unconverged,
            starts: o.starts.max(1),
            max_iterations: o.max_iterations,
        });
    }
}

/// How well the data determine the parameters: the count, the standard errors, the
/// conditioning, the correlations.
fn determination(id: &Identification, w: &mut Vec<Warning>) {
    let params = &id.parameters;
    let (m, n) = (id.pairs.len(), params.len());
    let sv = &id.singular_values;
    let cond = sv.first().copied().unwrap_or(0.0) / sv.last().copied().unwrap_or(0.0).max(1e-300);
    if m < n {
        w.push(Warning::UnderDetermined {
            measured: m,
            parameters: n,
        });
    }
    let loose: Vec<(String, f64)> = params
        .iter()
        .filter(|q| !(q.standard_error <= 0.5 * q.value))
        .map(|q| (q.path.clone(), q.relative_se_pct()))
        .collect();
    if !loose.is_empty() && cond <= 1e3 && m >= n {
        w.push(Warning::PoorlyDetermined { parameters: loose });
    }
    if cond > 1e3 || m < n {
        let weak = params
            .iter()
            .filter(|q| q.standard_error > 0.2 * q.value || !q.standard_error.is_finite())
            .map(|q| q.path.clone())
            .collect();
        w.push(Warning::IllConditioned { ratio: cond, weak });
    }
    if let Some(fo) = &id.frequencies_only {
        let raised: Vec<(String, f64, f64)> = params
            .iter()
            .zip(&fo.standard_errors)
            .filter(|(q, e)| q.standard_error > **e)
            .map(|(q, e)| (q.path.clone(), q.relative_se_pct(), 100.0 * e / q.value))
            .collect();
        if !raised.is_empty() {
            w.push(Warning::ShapesRaiseSe { parameters: raised });
        }
    }
    for (a, row) in id.correlation.iter().enumerate() {
        for (b, &rho) in row.iter().enumerate().skip(a + 1) {
            if rho.abs() > 0.95 {
                w.push(Warning::Correlated {
                    a: params[a].path.clone(),
                    b: params[b].path.clone(),
                    rho,
                });
            }
        }
    }
}

/// Optima other than the best: the one reached from the file's values, and any that fit
/// about as well.
fn other_optima(id: &Identification, from_file: Option<(usize, &[f64])>, w: &mut Vec<Warning>) {
    let params = &id.parameters;
    let named = |values: &[f64]| -> Vec<(String, f64)> {
        params
            .iter()
            .zip(values)
            .map(|(q, v)| (q.path.clone(), *v))
            .collect()
    };
    let best: Vec<f64> = params.iter().map(|q| q.value).collect();
    if let Some((start, ff)) = from_file {
        if ff.iter().zip(&best).any(|(a, b)| (a - b.ln()).abs() > 0.2) {
            let here = id.alternatives.iter().find(|a| {
                a.values
                    .iter()
                    .zip(ff)
                    .all(|(v, w)| (v.ln() - w).abs() < 0.05)
            });
            w.push(Warning::BestNotFromFile {
                start,
                rms_error_pct: id.rms_error_pct,
                from_file_rms_pct: here.map(|h| h.rms_error_pct),
                values: named(&best),
            });
        }
    }
    for alt in id.alternatives.iter().skip(1) {
        if alt.objective <= 1.1 * id.objective.max(1e-300)
            || alt.rms_error_pct <= 1.1 * id.rms_error_pct
        {
            w.push(Warning::SimilarOptimum {
                rms_error_pct: alt.rms_error_pct,
                best_rms_pct: id.rms_error_pct,
                values: named(&alt.values),
            });
        }
    }
}
