//! Measured modes without a model partner stay out of the objective: a mode whose shape at
//! the points no model mode has (MAC below
//! [`DEFAULT_MAC_THRESHOLD`](crate::correlate::DEFAULT_MAC_THRESHOLD) against every model
//! mode at the file's values: a spurious pole, common-mode noise, a mode of the suspension)
//! would otherwise be paired by frequency or by order with some model mode and pull the fit
//! towards absurd values. The rule is decided once, at the file's values, for every pairing
//! and objective, so that it is the same in `identify`, `run` and `diagnose` and does not
//! move with the parameters.

use super::objective::{model_frequencies, pair_by_shape, EXTRA_MODES};
use super::options::IdentifyOptions;
use super::result::{Identification, Pair, Warning};
use crate::model::{ModelError, RotorSpec};

/// The measured modes (0-based) that no model mode of `base` pairs with by MAC (none where
/// the options carry no shapes).
///
/// # Errors
/// [`ModelError`] where the model at the file's values cannot be solved.
pub(super) fn partnerless(
    base: &RotorSpec,
    measured: &[f64],
    o: &IdentifyOptions,
) -> Result<Vec<usize>, ModelError> {
    let Some(shapes) = &o.shapes else {
        return Ok(Vec::new());
    };
    let f = model_frequencies(base, &[], &[], measured.len() + EXTRA_MODES)?;
    let (pairs, _) = pair_by_shape(&base.build()?, &f, measured, shapes)?;
    Ok((0..measured.len())
        .filter(|&i| pairs[i].is_none())
        .collect())
}

/// The measured frequencies and options with the modes `left_out` removed.
pub(super) fn without(
    measured: &[f64],
    o: &IdentifyOptions,
    left_out: &[usize],
) -> (Vec<f64>, IdentifyOptions) {
    let keep = |i: &usize| !left_out.contains(i);
    let hz = (0..measured.len())
        .filter(keep)
        .map(|i| measured[i])
        .collect();
    let mut kept = o.clone();
    if let Some(s) = &mut kept.shapes {
        s.shapes = (0..s.shapes.len())
            .filter(keep)
            .map(|i| s.shapes[i].clone())
            .collect();
    }
    (hz, kept)
}

/// `id` (fitted to the kept modes) with a pair for every measured mode again, the left-out
/// ones unpaired (model mode 0), and the warning that names them.
pub(super) fn restore(id: &mut Identification, measured: &[f64], left_out: &[usize]) {
    let unpaired = |i: usize| Pair {
        measured_hz: measured[i],
        model_hz: f64::NAN,
        error_pct: f64::NAN,
        model_mode: 0,
    };
    let mut kept = id.pairs.drain(..);
    let pairs: Vec<Pair> = (0..measured.len())
        .map(|i| {
            if left_out.contains(&i) {
                unpaired(i)
            } else {
                kept.next().unwrap_or_else(|| unpaired(i))
            }
        })
        .collect();
    drop(kept);
    id.pairs = pairs;
    id.left_out = left_out.iter().map(|i| i + 1).collect();
    id.warnings.insert(
        0,
        Warning::LeftOut {
            modes: left_out.iter().map(|&i| (i + 1, measured[i])).collect(),
        },
    );
}
