//! Stabilization and selection over sub-bands of a wide band.

use super::lscf::{Lscf, LscfError};
use super::stabilization::{
    select, stabilization_counted, SelectedMode, StabilityOptions, StablePole,
};
use crate::progress::Counter;
use num_complex::Complex64;
use rayon::prelude::*;

/// Sub-bands wider than this frequency ratio are split: the modes of a wide band differ in
/// level by decades (an accelerance rises with ω²), and one common denominator over them all
/// needs orders far above the number of modes before the weakest settle.
const MAX_BAND_RATIO: f64 = 3.0;
/// Neighbouring sub-bands overlap by this factor on each side; a sub-band keeps only the modes
/// of its middle (its edges are fitted by residual terms, not by the modes beside them).
const BAND_OVERLAP: f64 = 1.25;
/// Sub-bands with fewer lines than this are not fitted (below the lowest line of a record, a
/// mode cannot be resolved).
const MIN_BAND_LINES: usize = 24;

/// Stabilization and selection in sub-bands of ratio about [`MAX_BAND_RATIO`] that tile
/// the band asked for, [lo, hi], their inner edges moved to the lowest Σ|H| nearby: each
/// fitted over its middle widened by [`BAND_OVERLAP`], the outer two out to the band fitted
/// [fit_lo, fit_hi] ⊇ [lo, hi], with the orders of `o` that its lines allow; the modes of its
/// middle (the outer two's out to the fitted edges) kept, and every pole of every sub-band in
/// the diagram. The tiling follows the asked band alone: the margins past its edges are
/// there for the edge modes' skirts, and (a 20 Hz edge widened to 1 Hz) must not re-tile
/// the interior. `rows` is the FRF matrix (each row an output's FRF indices over the
/// references: [`Lscf::poly_reference`]). `orders` counts the orders solved of those to
/// solve (done, total), for a progress display.
pub(crate) fn sub_band_modes(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    rows: &[Vec<usize>],
    (lo, hi): (f64, f64),
    (fit_lo, fit_hi): (f64, f64),
    o: &StabilityOptions,
    orders: (&Counter, &Counter),
) -> Result<(Vec<StablePole>, Vec<SelectedMode>), LscfError> {
    // The margins past the asked edges are for its edge modes' skirts: a band asked for that
    // holds too few lines is refused as it was before the margins (it gave no mode, silently).
    let asked = frequencies_hz
        .iter()
        .filter(|f| (lo..=hi).contains(*f))
        .count();
    if asked < MIN_BAND_LINES {
        return Err(too_few_lines(lo, hi));
    }
    let count = ((hi / lo.max(f64::MIN_POSITIVE)).ln() / MAX_BAND_RATIO.ln())
        .ceil()
        .max(1.0) as usize;
    let ratio = (hi / lo).powf(1.0 / count as f64);
    let mut edges = inner_edges(frequencies_hz, frfs, lo, ratio, count);
    edges.push(hi);
    let matrix: Vec<Vec<&[Complex64]>> = rows
        .iter()
        .map(|r| r.iter().map(|&k| frfs[k]).collect())
        .collect();
    // The sub-bands are independent: both cores.
    let results: Vec<Option<(Vec<StablePole>, Vec<SelectedMode>)>> = (0..count)
        .into_par_iter()
        .map(|b| {
            let (first, last) = (b == 0, b + 1 == count);
            let mid_lo = if first { fit_lo } else { edges[b] };
            let mid_hi = if last { fit_hi } else { edges[b + 1] };
            let (band_lo, band_hi) = (
                (mid_lo / BAND_OVERLAP).max(fit_lo),
                (mid_hi * BAND_OVERLAP).min(fit_hi),
            );
            let lines = frequencies_hz
                .iter()
                .filter(|f| **f >= band_lo && **f <= band_hi)
                .count();
            let top = o
                .orders
                .iter()
                .copied()
                .filter(|n| 2 * n + 2 <= lines)
                .max();
            let Some(top) = top.filter(|_| lines >= MIN_BAND_LINES) else {
                return Ok(None);
            };
            let mut band_o = o.clone();
            band_o.orders.retain(|n| *n <= top);
            let lscf = Lscf::poly_reference(frequencies_hz, &matrix, band_lo, band_hi, top)?;
            let d = stabilization_counted(&lscf, &band_o, orders)?;
            let modes: Vec<SelectedMode> = select(&d, &band_o)
                .into_iter()
                .filter(|m| {
                    let f = m.pole.frequency_hz;
                    f >= mid_lo && (f < mid_hi || (last && f <= mid_hi))
                })
                .collect();
            Ok(Some((d, modes)))
        })
        .collect::<Result<_, LscfError>>()?;
    let fitted = results.iter().flatten().count();
    let (mut diagram, mut modes) = (Vec::new(), Vec::new());
    for (d, m) in results.into_iter().flatten() {
        diagram.extend(d);
        modes.extend(m);
    }
    if fitted == 0 {
        return Err(too_few_lines(lo, hi));
    }
    modes.sort_by(|a, b| a.pole.frequency_hz.total_cmp(&b.pole.frequency_hz));
    Ok((diagram, modes))
}

/// `lo` and the inner edges of `count` sub-bands of `ratio`: where Σ|H| is lowest within ±15 %
/// of the geometric ones (an edge through a strong mode leaves its skirt to be fitted by
/// spurious poles beside it).
fn inner_edges(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    lo: f64,
    ratio: f64,
    count: usize,
) -> Vec<f64> {
    let sum: Vec<f64> = (0..frequencies_hz.len())
        .map(|k| frfs.iter().map(|h| h[k].norm()).sum())
        .collect();
    let mut edges = vec![lo];
    for b in 1..count {
        let e = lo * ratio.powi(b as i32);
        let low = (0..frequencies_hz.len())
            .filter(|&k| frequencies_hz[k] >= e / 1.15 && frequencies_hz[k] <= e * 1.15)
            .min_by(|&a, &b| sum[a].total_cmp(&sum[b]))
            .map_or(e, |k| frequencies_hz[k]);
        edges.push(low);
    }
    edges
}

/// The refusal of a band [lo, hi] that holds too few lines to fit, naming the flags.
fn too_few_lines(lo: f64, hi: f64) -> LscfError {
    LscfError::Data(format!(
        "the band {lo:.2} to {hi:.2} Hz holds too few lines to fit (at least {MIN_BAND_LINES} needed); widen the band ({} / {}) or lengthen the records",
        crate::setting::Setting::Fmin,
        crate::setting::Setting::Fmax
    ))
}
