//! The maximum-likelihood refinement of [`mod@super::refine`] pole by pole on local bands, so that
//! its cost follows the modes' bandwidths and not the record's length.
//!
//! A joint refinement of every pole over the whole band costs lines × (2 × poles)² per
//! step: the 30 s records of the real ARTS cantilever (24 778 lines) with the 26 poles its
//! sweep first selects took 9 s for one refinement, three quarters of the estimator's time.
//! A pole's Fisher information comes from the lines near its resonance (the derivative of
//! R/(iω − λ) falls as 1/Δω², so the lines beyond ±[`LOCAL_HALF_WIDTHS`] half-power
//! half-widths hold under 0.1 % of it). So each pole is refined on its own band of
//! ±[`LOCAL_HALF_WIDTHS`] half-widths (at least [`LOCAL_MIN_LINES`] lines either side), with
//! the poles inside that band refined beside it and the modes outside it subtracted at
//! their LSFD residues (the lower and upper residual terms of the local fit take what that
//! leaves), as the split trial ([`mod@super::split`]) fits its local bands. The other poles'
//! values from a band are not used: each pole is taken from the band centred on it.

use super::lscf::{LscfError, Pole};
use super::lsfd::{band_lines, fit, RESIDUAL_TERMS};
use super::refine::refine;
use num_complex::Complex64;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Lines × columns² of the joint refinement up to which it is kept (each step's products
/// cost about that many multiplications): the joint fit is the maximum-likelihood estimate
/// itself, and the local bands only its approximation where the joint one costs too much.
/// The hammer tests of a few modes on a few thousand lines, the Cramér–Rao test and measured
/// FRFs of 1 Hz lines stay under it (Table 2's recordings: 0.7e6); the 30 s cantilever record
/// (24 778 lines, 26 poles first: 83e6) and the 1 s pyFRF records (15 poles) are over it.
pub const JOINT_BUDGET: f64 = 5e6;

/// A pole's local band reaches this many half-power half-widths (σ/2π, window included)
/// either side of it.
pub const LOCAL_HALF_WIDTHS: f64 = 12.0;

/// A local band reaches at most this fraction of the pole's frequency either side: a pole
/// damped to ζ 0.2 (the screen's bound) would otherwise span the band from 0 to 3.4 times
/// its frequency with every mode in it, the whole band's cost again (the 30 s cantilever
/// record's spurious poles of the first selection). A mode of ζ 4 % keeps its
/// ±12 half-widths; one of 10 % keeps ±5, where its pole's information is 96 % inside.
pub const MAX_REACH: f64 = 0.5;

/// Lines either side of a pole at least, in its local band.
pub const LOCAL_MIN_LINES: f64 = 40.0;

/// `poles` refined by maximum likelihood over [lo, hi], each on its local band (see the
/// module), in the order given. A pole whose local band holds too few lines, or whose
/// refinement leaves the middle half of its band, keeps its start.
///
/// # Errors
/// As [`fit`] over [lo, hi] (for the residues of the modes subtracted).
pub(crate) fn refine_local(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    poles: &[Pole],
    lo: f64,
    hi: f64,
) -> Result<Vec<Pole>, LscfError> {
    let lines = band_lines(frequencies_hz, lo, hi).len();
    let columns = (2 * poles.len() + RESIDUAL_TERMS) as f64;
    if lines as f64 * columns * columns <= JOINT_BUDGET {
        return Ok(refine(frequencies_hz, frfs, poles, lo, hi)?.poles);
    }
    let mut current = poles.to_vec();
    // Twice: the modes subtracted in the second pass are at their refined poles and
    // residues (a sharp mode's residue fitted at LSCF's pole, a fraction of its bandwidth
    // off, misstates its skirt under a weak neighbour: the pyuff record's 901 Hz mode beside
    // the 958 Hz one, ζ 0.01 %).
    for _ in 0..2 {
        current = one_pass(frequencies_hz, frfs, &current, lo, hi)?;
    }
    Ok(current)
}

/// One pass of [`refine_local`] from `poles`.
fn one_pass(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    poles: &[Pole],
    lo: f64,
    hi: f64,
) -> Result<Vec<Pole>, LscfError> {
    if poles.is_empty() || frfs.is_empty() {
        return Ok(poles.to_vec());
    }
    let (shapes, _) = fit(frequencies_hz, frfs, poles, lo, hi)?;
    let df = super::screen::line_spacing(frequencies_hz);
    let lambdas: Vec<Complex64> = poles.iter().map(|p| p.lambda()).collect();
    let residues: Vec<&[Complex64]> = shapes.iter().map(|s| s.residues.as_slice()).collect();
    let local = |r: usize| -> Pole {
        let p = poles[r];
        let reach = (LOCAL_HALF_WIDTHS * -lambdas[r].re / (2.0 * PI))
            .min(MAX_REACH * p.frequency_hz)
            .max(LOCAL_MIN_LINES * df);
        let (a, b) = (
            (p.frequency_hz - reach).max(lo),
            (p.frequency_hz + reach).min(hi),
        );
        let lines = band_lines(frequencies_hz, a, b);
        let (Some(&k0), Some(&k1)) = (lines.first(), lines.last()) else {
            return p;
        };
        let inside: Vec<usize> = (0..poles.len())
            .filter(|&q| q == r || (poles[q].frequency_hz > a && poles[q].frequency_hz < b))
            .collect();
        let f = &frequencies_hz[k0..=k1];
        // The data less the modes outside the band, at their residues.
        let data: Vec<Vec<Complex64>> = frfs
            .iter()
            .enumerate()
            .map(|(o, h)| {
                f.iter()
                    .zip(&h[k0..=k1])
                    .map(|(fk, hk)| {
                        let s = Complex64::new(0.0, 2.0 * PI * fk);
                        let outside: Complex64 = (0..poles.len())
                            .filter(|q| !inside.contains(q))
                            .map(|q| {
                                let (l, x) = (lambdas[q], residues[q][o]);
                                x / (s - l) + x.conj() / (s - l.conj())
                            })
                            .sum();
                        hk - outside
                    })
                    .collect()
            })
            .collect();
        let views: Vec<&[Complex64]> = data.iter().map(Vec::as_slice).collect();
        let start: Vec<Pole> = inside.iter().map(|&q| poles[q]).collect();
        let Ok(refined) = refine(f, &views, &start, a, b) else {
            return p;
        };
        let at = inside.iter().position(|&q| q == r).unwrap_or(0);
        let new = refined.poles[at];
        // A pole that ran to its band's edge has left the data that determine it.
        let (m_lo, m_hi) = (0.5 * (a + p.frequency_hz), 0.5 * (b + p.frequency_hz));
        if new.frequency_hz > m_lo && new.frequency_hz < m_hi && new.damping_ratio.is_finite() {
            new
        } else {
            p
        }
    };
    Ok((0..poles.len()).into_par_iter().map(local).collect())
}
