//! The FRFs of a whole test, gathered from the signal chain's results for the estimator: H1 of
//! every response channel of every recording (the free-decay spectra of response-only ones,
//! or the FRFs a UFF file holds), on one frequency axis, each labelled by its recording and
//! channel.

use super::lscf::LscfError;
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
    /// True when the recordings have no force: the "FRFs" are free-decay spectra, whose
    /// residues carry each hit's unknown force, so shape components compare only within one
    /// recording.
    pub response_only: bool,
    /// The coherence γ² of each H1 (none for free decays and measured FRFs).
    pub coherence: Vec<Option<Vec<f64>>>,
    /// The FRF matrix the poles are fitted on: each row an output, its FRF indices over the
    /// references ([`Lscf::poly_reference`](super::Lscf::poly_reference)). Where every
    /// recording with a force has the same two or more response channels, the smaller of
    /// recordings and channels are the references (a roving hammer read by two accelerometers:
    /// by reciprocity the accelerometers); otherwise each FRF is its own row of one reference.
    pub rows: Vec<Vec<usize>>,
}

/// Fewest frequency lines (to the Nyquist frequency) the estimator's records give, where the
/// hits allow.
pub const MIN_LINES: usize = 4096;

/// Longest record the estimator takes after each hit, s.
pub const RECORD_CAP_S: f64 = 30.0;

/// The recordings of one test analysed on common frequency lines: each file read once, one
/// record length for all hits of all recordings, so that their FRFs share one axis: 1.5
/// times the ringing time of the longest-ringing component of any recording
/// ([`ringing_time_s`](crate::signal::ringing::ringing_time_s)), within what the hits allow
/// and [`RECORD_CAP_S`]. (The peak picker's record ends where the response's envelope has
/// decayed into the noise; the envelope follows the strongest modes, often the quickest to
/// decay, and can leave too few lines for the lowest.) Files with measured FRFs are taken as
/// they are.
///
/// # Errors
/// As [`analyze_file`](crate::signal::analysis::analyze_file).
pub fn analyze_test(
    paths: &[std::path::PathBuf],
    read: &crate::signal::io::ReadOptions,
    chain: &crate::signal::analysis::ChainOptions,
) -> Result<Vec<FileResult>, crate::signal::SignalError> {
    let inputs = paths
        .iter()
        .map(|p| Ok((p.clone(), crate::signal::io::read(p, read)?)))
        .collect::<Result<Vec<_>, crate::signal::SignalError>>()?;
    analyze_inputs(inputs, chain)
}

/// As [`analyze_test`], on what the files held (or recordings made from arrays), each with the
/// path it is reported under.
///
/// # Errors
/// As [`analyze_input`](crate::signal::analysis::analyze_input).
pub fn analyze_inputs(
    inputs: Vec<(std::path::PathBuf, crate::signal::io::Input)>,
    chain: &crate::signal::analysis::ChainOptions,
) -> Result<Vec<FileResult>, crate::signal::SignalError> {
    use crate::signal::analysis::analyze_input;
    use crate::signal::spectrum::Analyzer;
    let (common, limit) = common_record(inputs.iter().map(|(_, i)| i), chain);
    let mut analyzer = Analyzer::new();
    let mut files = inputs
        .into_iter()
        .map(|(p, input)| analyze_input(&p, input, &common, &mut analyzer))
        .collect::<Result<Vec<_>, _>>()?;
    if let (Some(note), Some(first)) = (limit, files.first_mut()) {
        first.notes.push(note);
    }
    Ok(files)
}

/// `chain` with the one record length [`analyze_test`] gives every hit of every recording of
/// `inputs` (unchanged where the user gave one, or where no input is a time recording), and,
/// where the time between hits keeps the records shorter than the ringing asks for, a note
/// saying so with the line spacing it leaves. An input whose hits cannot be found is passed
/// over: its own analysis says why.
pub fn common_record<'a>(
    inputs: impl IntoIterator<Item = &'a crate::signal::io::Input>,
    chain: &crate::signal::analysis::ChainOptions,
) -> (crate::signal::analysis::ChainOptions, Option<String>) {
    use crate::signal::hits::find_hits;
    use crate::signal::io::Input;
    use crate::signal::ringing::ringing_time_s;
    // The record after the pre-trigger, s: as long as the longest-ringing component of any
    // recording needs (1.5 times its ringing time: the lowest modes, which the response's
    // envelope does not follow), at most as long as the hits of every recording allow (and
    // RECORD_CAP_S), unless the user gave it.
    let mut available = f64::INFINITY;
    let mut needed: f64 = 0.0;
    let mut hits = chain.hits;
    hits.record_s = Some(hits.record_s.unwrap_or(RECORD_CAP_S));
    for input in inputs {
        if let Input::Time(rec) = input {
            let fs = rec.sample_rate_hz;
            let Ok(found) = find_hits(rec, &hits) else {
                continue;
            };
            let pre = (chain.hits.pretrigger_s * fs).round() as usize;
            let length = found.record_len.saturating_sub(pre) as f64 / fs;
            available = available.min(length);
            let first = found.accepted().next().or(found.hits.first());
            let ring = first.zip(rec.responses().next()).and_then(|(h, r)| {
                let end = h.start + found.record_len;
                ringing_time_s(&r.samples[h.trigger..end], fs)
            });
            // At least MIN_LINES lines to the Nyquist frequency: the window's added decay
            // (ln 20 over the record) stays small against the modes' own.
            let floor = (2 * MIN_LINES) as f64 / fs;
            needed = needed.max(ring.map_or(length, |t| (1.5 * t).max(floor)));
        }
    }
    let mut common = *chain;
    let mut limit = None;
    if available.is_finite() && chain.hits.record_s.is_none() {
        common.hits.record_s = Some(needed.min(available));
        if needed > 1.05 * available {
            limit = Some(format!(
                "the records are {available:.2} s long, as the time between hits allows ({needed:.2} s would let the longest-ringing mode decay): frequency lines {:.3} Hz apart; two modes closer than about their half-power bandwidth come out as one, with a spread that covers both",
                1.0 / available
            ));
        }
    }
    (common, limit)
}

impl TestFrfs {
    /// The H1s (or measured FRFs) of `files`.
    ///
    /// # Errors
    /// [`LscfError::Data`] when some recordings have a force and others not, or the
    /// recordings' frequency lines differ.
    pub fn gather(files: &[FileResult]) -> Result<TestFrfs, LscfError> {
        let mut axis: Option<Vec<f64>> = None;
        let mut frfs = Vec::new();
        let mut coherence = Vec::new();
        let mut labels = Vec::new();
        let mut top = f64::INFINITY;
        let mut decay: Option<f64> = None;
        // Whether the recordings have a force (they must agree).
        let mut kind: Option<bool> = None;
        for f in files {
            let (freq, items): (&[f64], Vec<Item>) = match &f.data {
                ChainData::Frf(m) => {
                    let axis0 = m.first().map_or(&[][..], |x| x.frequencies_hz.as_slice());
                    top = top.min(axis0.last().copied().unwrap_or(0.0));
                    (
                        axis0,
                        m.iter()
                            .map(|x| (x.name.clone(), x.values.clone(), None))
                            .collect(),
                    )
                }
                ChainData::Spectra(s) => {
                    top = top.min(force_band_limit(s).unwrap_or(s.sample_rate_hz / 2.0));
                    (
                        s.frequencies_hz.as_slice(),
                        spectra_items(&f.source, s, &mut decay, &mut kind)?,
                    )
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
            for (channel, h, g) in items {
                labels.push((f.source.clone(), channel));
                frfs.push(h);
                coherence.push(g);
            }
        }
        let rows = frf_matrix(&labels, kind == Some(true));
        Ok(TestFrfs {
            rows,
            frequencies_hz: axis.unwrap_or_default(),
            frfs,
            labels,
            band_top_hz: top,
            added_decay_rate: decay.unwrap_or(0.0),
            response_only: kind == Some(false),
            coherence,
        })
    }
}

/// The rows of the FRF matrix of FRFs labelled (recording, channel), as [`TestFrfs::rows`].
fn frf_matrix(labels: &[(String, String)], forced: bool) -> Vec<Vec<usize>> {
    let single = || (0..labels.len()).map(|k| vec![k]).collect();
    if labels.is_empty() {
        return Vec::new();
    }
    let mut recordings: Vec<&str> = Vec::new();
    for (r, _) in labels {
        if !recordings.contains(&r.as_str()) {
            recordings.push(r);
        }
    }
    let channels: Vec<&str> = labels
        .iter()
        .filter(|(r, _)| r == recordings[0])
        .map(|(_, c)| c.as_str())
        .collect();
    let index = |r: &str, c: &str| labels.iter().position(|(a, b)| a == r && b == c);
    let full = recordings.len() * channels.len() == labels.len()
        && recordings
            .iter()
            .all(|r| channels.iter().all(|c| index(r, c).is_some()));
    if !forced || !full || channels.len() < 2 || recordings.len() < 2 {
        return single();
    }
    if channels.len() <= recordings.len() {
        recordings
            .iter()
            .map(|r| channels.iter().filter_map(|c| index(r, c)).collect())
            .collect()
    } else {
        channels
            .iter()
            .map(|c| recordings.iter().filter_map(|r| index(r, c)).collect())
            .collect()
    }
}

/// A response channel's name, its FRF (or free-decay spectrum) and coherence.
type Item = (String, Vec<Complex64>, Option<Vec<f64>>);

/// The FRFs of one recording's spectra: H1 with a force, the free decays without; checked
/// against the recordings before for the window's decay rate and for having a force.
fn spectra_items(
    source: &str,
    s: &crate::signal::spectrum::Spectra,
    decay: &mut Option<f64>,
    kind: &mut Option<bool>,
) -> Result<Vec<Item>, LscfError> {
    match *decay {
        Some(d) if (d - s.added_decay_rate).abs() > 1e-9 * d.abs().max(1.0) => {
            return Err(LscfError::Data(format!(
                "{source}: its response window adds another decay rate ({} 1/s, the first recording's {d} 1/s); give every recording the same record length",
                s.added_decay_rate
            )))
        }
        _ => *decay = Some(s.added_decay_rate),
    }
    let forced = s.responses.iter().any(|c| c.h1.is_some());
    match *kind {
        Some(k) if k != forced => {
            return Err(LscfError::Data(format!(
                "{source}: {} a force channel and {} not; fit recordings with a force and response-only recordings separately",
                if forced { "has" } else { "has no" },
                if forced { "the first recording does" } else { "the first recording has" }
            )))
        }
        _ => *kind = Some(forced),
    }
    // Without a force, the free decays: the same poles, shapes within a hit.
    Ok(s.responses
        .iter()
        .filter_map(|c| {
            c.h1.clone()
                .or_else(|| c.free_decay.clone())
                .map(|h| (c.name.clone(), h, c.coherence.clone()))
        })
        .collect())
}
