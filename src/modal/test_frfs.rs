//! The FRFs of a whole test, gathered from the signal chain's results for the estimator: H1 of
//! every response channel of every recording (or the FRFs a UFF file holds), on one
//! frequency axis, each labelled by its recording and channel.

use super::lscf::{Lscf, LscfError};
use super::lsfd::residues;
use super::stabilization::{select, stabilization, StabilityOptions, StablePole};
use crate::signal::analysis::{force_band_limit, ChainData, FileResult};
use num_complex::Complex64;

/// FRFs on one frequency axis.
#[derive(Debug, Clone, PartialEq)]
pub struct TestFrfs {
    /// The common frequency lines, Hz.
    pub frequencies_hz: Vec<f64>,
    /// One FRF per (recording, channel).
    pub frfs: Vec<Vec<Complex64>>,
    /// (recording, channel) of each FRF.
    pub labels: Vec<(String, String)>,
    /// The highest frequency every recording's force still excites (20 dB below its low
    /// end), Hz; the axis's top for measured FRFs.
    pub band_top_hz: f64,
    /// The decay rate the exponential response window adds to every pole, 1/s (the same for
    /// every recording on a common record; 0 for measured FRFs).
    pub added_decay_rate: f64,
}

/// One component of an estimated mode shape.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShapeComponent {
    /// The recording as given.
    pub recording: String,
    /// Its response channel.
    pub channel: String,
    /// Real part of the normalised shape.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// A mode estimated from the whole test.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EstimatedMode {
    /// Median over the orders where it is stable, Hz.
    pub frequency_hz: f64,
    /// Median damping ratio.
    pub damping_ratio: f64,
    /// Spread of the frequency across orders (standard deviation), Hz.
    pub frequency_spread_hz: f64,
    /// Spread of the damping ratio across orders.
    pub damping_spread: f64,
    /// Orders in which it is stable.
    pub orders: usize,
    /// Modal phase collinearity of its shape.
    pub mpc: f64,
    /// The shape over the test's FRFs: largest component 1, its phase 0.
    pub shape: Vec<ShapeComponent>,
}

/// The estimator's result for a test.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModalEstimate {
    /// The band fitted, Hz.
    pub band_hz: (f64, f64),
    /// The selected modes, ascending.
    pub modes: Vec<EstimatedMode>,
    /// Every pole of every order, for a stabilization diagram or one's own selection.
    pub diagram: Vec<StablePole>,
}

/// The recordings of one test analysed on common frequency lines: each file read once, and
/// where their records would come out of different lengths (the record is cut where each
/// response has decayed), all analysed with the shortest, so that their FRFs share one axis.
/// Files with measured FRFs are taken as they are.
///
/// # Errors
/// As [`analyze_file`](crate::signal::analysis::analyze_file).
pub fn analyze_test(
    paths: &[std::path::PathBuf],
    read: &crate::signal::io::ReadOptions,
    chain: &crate::signal::analysis::ChainOptions,
) -> Result<Vec<FileResult>, crate::signal::SignalError> {
    use crate::signal::analysis::analyze_input;
    use crate::signal::hits::find_hits;
    use crate::signal::io::{read as read_file, Input};
    use crate::signal::spectrum::Analyzer;
    let inputs: Vec<Input> = paths
        .iter()
        .map(|p| read_file(p, read))
        .collect::<Result<_, _>>()?;
    // The record after the pre-trigger that each recording's hits would get, s.
    let mut records = Vec::new();
    for input in &inputs {
        if let Input::Time(rec) = input {
            let fs = rec.sample_rate_hz;
            let pre = (chain.hits.pretrigger_s * fs).round();
            records.push((find_hits(rec, &chain.hits)?.record_len as f64 - pre) / fs);
        }
    }
    let shortest = records.iter().copied().fold(f64::INFINITY, f64::min);
    let mut common = *chain;
    if chain.hits.record_s.is_none() && records.iter().any(|r| (r - shortest).abs() >= 1e-12) {
        common.hits.record_s = Some(shortest);
    }
    let mut analyzer = Analyzer::new();
    paths
        .iter()
        .zip(inputs)
        .map(|(p, input)| analyze_input(p, input, &common, &mut analyzer))
        .collect()
}

impl TestFrfs {
    /// The H1s (or measured FRFs) of `files`.
    ///
    /// # Errors
    /// [`LscfError::Data`] when a recording has no force (no FRF to fit; response-only
    /// estimation is not built yet) or the recordings' frequency lines differ.
    pub fn gather(files: &[FileResult]) -> Result<TestFrfs, LscfError> {
        let mut axis: Option<Vec<f64>> = None;
        let mut frfs = Vec::new();
        let mut labels = Vec::new();
        let mut top = f64::INFINITY;
        let mut decay: Option<f64> = None;
        for f in files {
            let (freq, items): (&[f64], Vec<(String, Vec<Complex64>)>) = match &f.data {
                ChainData::Frf(m) => {
                    let axis0 = m.first().map_or(&[][..], |x| x.frequencies_hz.as_slice());
                    top = top.min(axis0.last().copied().unwrap_or(0.0));
                    (
                        axis0,
                        m.iter()
                            .map(|x| (x.name.clone(), x.values.clone()))
                            .collect(),
                    )
                }
                ChainData::Spectra(s) => {
                    top = top.min(force_band_limit(s).unwrap_or(s.sample_rate_hz / 2.0));
                    match decay {
                        Some(d) if (d - s.added_decay_rate).abs() > 1e-9 * d.abs().max(1.0) => {
                            return Err(LscfError::Data(format!(
                                "{}: its response window adds another decay rate ({} 1/s, the first recording's {d} 1/s); give every recording the same record length",
                                f.source, s.added_decay_rate
                            )))
                        }
                        _ => decay = Some(s.added_decay_rate),
                    }
                    let items = s
                        .responses
                        .iter()
                        .map(|c| {
                            c.h1.clone().map(|h| (c.name.clone(), h)).ok_or_else(|| {
                                LscfError::Data(format!(
                                    "{}: no force channel, so no FRF; the modal estimator needs one (response-only estimation is not built yet)",
                                    f.source
                                ))
                            })
                        })
                        .collect::<Result<_, _>>()?;
                    (s.frequencies_hz.as_slice(), items)
                }
            };
            match &axis {
                None => axis = Some(freq.to_vec()),
                Some(a) if a.len() == freq.len()
                    && a.iter().zip(freq).all(|(x, y)| (x - y).abs() <= 1e-9 * y.abs().max(1.0)) => {}
                Some(_) => {
                    return Err(LscfError::Data(format!(
                        "{}: its frequency lines differ from the first recording's; give every recording the same sample rate and record length",
                        f.source
                    )))
                }
            }
            for (channel, h) in items {
                labels.push((f.source.clone(), channel));
                frfs.push(h);
            }
        }
        Ok(TestFrfs {
            frequencies_hz: axis.unwrap_or_default(),
            frfs,
            labels,
            band_top_hz: top,
            added_decay_rate: decay.unwrap_or(0.0),
        })
    }

    /// Poles over the orders of `o`, the selected modes and their shapes, on
    /// [fmin_hz, fmax_hz] (default: the first line above 0 to the band top).
    ///
    /// # Errors
    /// As [`Lscf::new`], [`Lscf::poles`] and [`residues`].
    pub fn estimate(
        &self,
        fmin_hz: Option<f64>,
        fmax_hz: Option<f64>,
        o: &StabilityOptions,
    ) -> Result<ModalEstimate, LscfError> {
        let first = self
            .frequencies_hz
            .iter()
            .copied()
            .find(|f| *f > 0.0)
            .unwrap_or(0.0);
        let lo = fmin_hz.unwrap_or(first).max(first);
        let hi = fmax_hz
            .unwrap_or(self.band_top_hz)
            .min(self.band_top_hz.max(lo));
        let refs: Vec<&[Complex64]> = self.frfs.iter().map(|h| h.as_slice()).collect();
        let max_order = o.orders.iter().copied().max().unwrap_or(2);
        let lscf = Lscf::new(&self.frequencies_hz, &refs, lo, hi, max_order)?;
        let diagram = stabilization(&lscf, o)?;
        let selected = select(&diagram, o);
        let poles: Vec<_> = selected.iter().map(|m| m.pole).collect();
        let shapes = residues(&self.frequencies_hz, &refs, &poles, lo, hi)?;
        // The window's decay is in the data (and so in the poles LSFD fits with); the modes
        // report the structure's: σ = ζω_n less the added rate.
        let corrected = |p: super::lscf::Pole| {
            let l = p.lambda();
            let true_l = num_complex::Complex64::new(l.re + self.added_decay_rate, l.im);
            let w = true_l.norm();
            (w / (2.0 * std::f64::consts::PI), -true_l.re / w)
        };
        let modes = selected
            .iter()
            .zip(shapes)
            .map(|(m, s)| (m, s, corrected(m.pole)))
            .map(|(m, s, (frequency_hz, damping_ratio))| EstimatedMode {
                frequency_hz,
                damping_ratio,
                frequency_spread_hz: m.frequency_spread_hz,
                damping_spread: m.damping_spread,
                orders: m.orders,
                mpc: s.mpc,
                shape: self
                    .labels
                    .iter()
                    .zip(&s.shape)
                    .map(|((rec, ch), c)| ShapeComponent {
                        recording: rec.clone(),
                        channel: ch.clone(),
                        re: c.re,
                        im: c.im,
                    })
                    .collect(),
            })
            .collect();
        Ok(ModalEstimate {
            band_hz: (lo, hi),
            modes,
            diagram,
        })
    }
}
