//! The multi-start fit's starts: the seeded starting points, every start run in parallel,
//! and the refits at a changed shape weight, each start going on from where it ended.

use super::evaluate::{Evaluator, Problem};
use super::lm::{minimise, Outcome};
use super::result::StartSummary;
use crate::model::ModelError;
use crate::progress::{watch, Counter, Progress};

/// The starting points: the file's values, then seeded uniform points in the log bounds.
pub(super) fn starting_points(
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
/// `progress` gets the starts finished and the Levenberg–Marquardt iterations so far.
pub(super) fn run_starts(
    p: &Problem,
    points: &[Vec<f64>],
    lo: &[f64],
    hi: &[f64],
    max_iterations: usize,
    progress: &mut dyn Progress,
) -> Vec<Result<Outcome, ModelError>> {
    use rayon::prelude::*;
    let total = points.len();
    let (done, iterations) = (Counter::default(), Counter::default());
    progress.advance(0, total, "starts");
    watch(
        || {
            points
                .par_iter()
                .map(|u0| {
                    let mut ev = Evaluator::new(p);
                    let out = minimise(&mut ev, u0, lo, hi, max_iterations, &iterations);
                    done.tick();
                    out
                })
                .collect::<Vec<_>>()
        },
        || {
            progress.advance(done.get(), total, "starts");
            progress.tally(iterations.get(), "LM iterations");
        },
    )
}

/// Runs every start again from where it ended (`previous`, in start order), for a refit at a
/// changed shape weight: the weight moves each optimum within its basin, so a few iterations
/// take a start to the new bottom where the first fit's random points took tens to a hundred.
/// A start that failed stays failed with its error (as in the first fit); a start that ran
/// reports the iterations of both fits together.
pub(super) fn refit_starts(
    p: &Problem,
    previous: Starts,
    lo: &[f64],
    hi: &[f64],
    max_iterations: usize,
    progress: &mut dyn Progress,
) -> Starts {
    let ended: Vec<Vec<f64>> = previous
        .outcomes
        .iter()
        .filter_map(|o| o.as_ref().ok().map(|o| o.point.u.clone()))
        .collect();
    let mut again = run_starts(p, &ended, lo, hi, max_iterations, progress).into_iter();
    let outcomes = previous
        .outcomes
        .into_iter()
        .map(|before| {
            let before = before?;
            let after = again
                .next()
                .ok_or_else(|| ModelError::Numerical("a refit lost one of its starts".into()))?;
            after.map(|mut o| {
                o.iterations += before.iterations;
                o
            })
        })
        .collect();
    Starts {
        points: previous.points,
        outcomes,
    }
}

/// The multi-start fit's outcome: every start's result in start order, and the best.
pub(super) struct Starts {
    pub points: Vec<Vec<f64>>,
    pub outcomes: Vec<Result<Outcome, ModelError>>,
}

impl Starts {
    /// The successful outcomes, best (lowest cost) first.
    pub(super) fn ranked(&self) -> Result<Vec<&Outcome>, ModelError> {
        let mut results: Vec<&Outcome> = self
            .outcomes
            .iter()
            .filter_map(|x| x.as_ref().ok())
            .collect();
        if results.is_empty() {
            let failures: Vec<String> = self
                .outcomes
                .iter()
                .filter_map(|x| x.as_ref().err().map(|e| e.to_string()))
                .collect();
            return Err(ModelError::Numerical(format!(
                "every start of the identification failed: {}",
                failures.join("; ")
            )));
        }
        results.sort_by(|a, b| a.point.cost().total_cmp(&b.point.cost()));
        Ok(results)
    }

    pub(super) fn summaries(&self) -> Vec<StartSummary> {
        self.points
            .iter()
            .zip(&self.outcomes)
            .map(|(u0, o)| {
                let start = u0.iter().map(|x| x.exp()).collect();
                match o {
                    Ok(o) => StartSummary {
                        start,
                        values: o.point.u.iter().map(|x| x.exp()).collect(),
                        objective: o.point.cost(),
                        converged: o.converged,
                        iterations: o.iterations,
                        error: None,
                    },
                    Err(e) => StartSummary {
                        start,
                        values: Vec::new(),
                        objective: f64::NAN,
                        converged: false,
                        iterations: 0,
                        error: Some(e.to_string()),
                    },
                }
            })
            .collect()
    }

    /// The first start that ran (1-based) and where it ended, ln space.
    pub(super) fn first_that_ran(&self) -> Option<(usize, &[f64])> {
        self.outcomes
            .iter()
            .enumerate()
            .find_map(|(k, o)| o.as_ref().ok().map(|o| (k + 1, o.point.u.as_slice())))
    }

    /// The failed starts' count and the first one's message.
    pub(super) fn failures(&self) -> Option<(usize, String)> {
        let errors: Vec<&ModelError> = self
            .outcomes
            .iter()
            .filter_map(|o| o.as_ref().err())
            .collect();
        errors.first().map(|e| (errors.len(), e.to_string()))
    }
}
