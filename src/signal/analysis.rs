//! The signal chain end to end for one file: read, cut hits, transform, pick peaks.

use super::error::SignalError;
use super::hits::{find_hits, Hit, HitOptions};
use super::io::{read, Input, ReadOptions};
use super::peaks::{pick, Peak, PeakOptions, PoleModel};
use super::recording::{MeasuredFrf, Recording};
use super::spectrum::{Analyzer, Spectra, SpectrumOptions};
use crate::setting::Setting;
use std::path::Path;

/// Everything the chain needs to know.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ChainOptions {
    /// Hit detection.
    pub hits: HitOptions,
    /// Spectra, windows and FRFs.
    pub spectrum: SpectrumOptions,
    /// Peak picking.
    pub peaks: PeakOptions,
}

/// What was picked on one response channel (or one measured FRF).
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelPeaks {
    /// The channel's name.
    pub channel: String,
    /// "H1" with a force channel, "spectrum" without, "FRF" for measured FRFs.
    pub kind: &'static str,
    /// Its peaks, ascending in frequency.
    pub peaks: Vec<Peak>,
}

/// The data behind the peaks, for plots and exports.
#[derive(Debug, Clone, PartialEq)]
pub enum ChainData {
    /// Spectra computed from time histories.
    Spectra(Spectra),
    /// FRFs read from a UFF file.
    Frf(Vec<MeasuredFrf>),
}

/// The result of the chain on one file.
#[derive(Debug, Clone, PartialEq)]
pub struct FileResult {
    /// The file.
    pub source: String,
    /// Sample rate, Hz (none for measured FRFs).
    pub sample_rate_hz: Option<f64>,
    /// Hits found (empty for FRFs).
    pub hits: Vec<Hit>,
    /// Per response channel, its peaks.
    pub channels: Vec<ChannelPeaks>,
    /// The spectra or FRFs the peaks were picked on.
    pub data: ChainData,
    /// What the user should be warned about (weak hits, clipping, no peak).
    pub warnings: Vec<String>,
    /// What was decided for the user (channels taken, band limited).
    pub notes: Vec<String>,
    /// The quiet stretch before the first hit and the decay tails (none for FRFs, or without
    /// a quiet stretch): what the modal estimator's screens compare the poles with.
    pub background: Option<super::background::Background>,
}

/// Runs the chain on `path`; `analyzer` keeps FFT plans across files.
///
/// # Errors
/// [`SignalError`] naming the file and the line, field or channel: unreadable or malformed
/// files, contradictory options, no usable hit.
pub fn analyze_file(
    path: &Path,
    read_options: &ReadOptions,
    o: &ChainOptions,
    analyzer: &mut Analyzer,
) -> Result<FileResult, SignalError> {
    analyze_input(path, read(path, read_options)?, o, analyzer)
}

/// The chain on what a file held: peaks of measured FRFs as read, or hits, spectra and peaks
/// of time histories.
///
/// # Errors
/// As [`analyze_recording`].
pub fn analyze_input(
    path: &Path,
    input: Input,
    o: &ChainOptions,
    analyzer: &mut Analyzer,
) -> Result<FileResult, SignalError> {
    match input {
        Input::Frf(frfs) => {
            let top = frfs
                .iter()
                .filter_map(|f| f.frequencies_hz.last().copied())
                .fold(f64::NEG_INFINITY, f64::max);
            let what = format!("the measured FRFs' last line, {top} Hz");
            band_below_top(&path.display().to_string(), top, &what, o)?;
            Ok(measured_frfs(path, frfs, o))
        }
        Input::Time(rec) => analyze_recording(rec, o, analyzer),
    }
}

/// A band that starts at or above the highest frequency the input holds (the Nyquist
/// frequency of a recording, the last line of measured FRFs) is refused: nothing could be
/// found in it, and a warning that no peak was found would hide the mistyped flag.
fn band_below_top(source: &str, top: f64, what: &str, o: &ChainOptions) -> Result<(), SignalError> {
    let Some(fmin) = o.peaks.fmin_hz else {
        return Ok(());
    };
    if fmin < top {
        return Ok(());
    }
    let band = match o.peaks.fmax_hz {
        Some(fmax) => format!("{fmin} to {fmax} Hz"),
        None => format!("from {fmin} Hz up"),
    };
    Err(SignalError::Options(format!(
        "{source}: {} {fmin}: the band {band} lies wholly above {what}; give a {} below it",
        Setting::Fmin,
        Setting::Fmin
    )))
}

/// A band whose upper end lies above the highest frequency the input holds ends there: said,
/// so that a `--fmax` past the Nyquist frequency is not taken as searched.
fn band_above_top(source: &str, top: f64, what: &str, o: &ChainOptions) -> Option<String> {
    let fmax = o.peaks.fmax_hz.filter(|f| *f > top)?;
    Some(format!(
        "{source}: {} {fmax} Hz lies above {what}: the band ends there",
        Setting::Fmax
    ))
}

/// Peaks of FRFs measured elsewhere, picked on the FRFs as read.
fn measured_frfs(path: &Path, frfs: Vec<MeasuredFrf>, o: &ChainOptions) -> FileResult {
    let top = frfs
        .iter()
        .filter_map(|f| f.frequencies_hz.last().copied())
        .fold(0.0, f64::max);
    let channels = frfs
        .iter()
        .map(|f| {
            let mag: Vec<f64> = f.values.iter().map(|v| v.norm()).collect();
            ChannelPeaks {
                channel: f.name.clone(),
                kind: "FRF",
                peaks: pick(
                    &f.frequencies_hz,
                    &mag,
                    &f.values,
                    PoleModel::Continuous,
                    0.0,
                    None,
                    &o.peaks,
                ),
            }
        })
        .collect();
    FileResult {
        source: path.display().to_string(),
        sample_rate_hz: None,
        hits: Vec::new(),
        channels,
        data: ChainData::Frf(frfs),
        warnings: band_above_top(
            &path.display().to_string(),
            top,
            &format!("the FRFs' last line, {top} Hz"),
            o,
        )
        .into_iter()
        .collect(),
        notes: Vec::new(),
        background: None,
    }
}

/// Without a given upper band limit, where the hammer's force spectrum has fallen 20 dB: above
/// that H1 divides noise by next to nothing.
pub fn force_band_limit(spectra: &Spectra) -> Option<f64> {
    let sff = spectra.force_power.as_ref()?;
    let n = sff.len();
    let k0 = (n / 200).max(1);
    let reference = sff[1..=k0.min(n - 1)].iter().sum::<f64>() / k0 as f64;
    (k0..n)
        .find(|&k| sff[k] < 0.01 * reference)
        .map(|k| spectra.frequencies_hz[k])
}

/// Hits, spectra and peaks of a recording of time histories (read from a file or made from
/// arrays by [`recording_from_arrays`](super::io::recording_from_arrays)).
///
/// # Errors
/// [`SignalError::Analysis`] when no usable hit is found; [`SignalError::Options`] for a band
/// wholly above the Nyquist frequency.
pub fn analyze_recording(
    rec: Recording,
    o: &ChainOptions,
    analyzer: &mut Analyzer,
) -> Result<FileResult, SignalError> {
    let nyquist = rec.sample_rate_hz / 2.0;
    // A rate measured from a time column rounded to µs is off its nominal value in the
    // seventh digit: shown to 1 mHz.
    let shown = |hz: f64| (hz * 1e3).round() / 1e3;
    let what = format!(
        "the Nyquist frequency {} Hz (sample rate {} Hz)",
        shown(nyquist),
        shown(rec.sample_rate_hz)
    );
    band_below_top(&rec.source, nyquist, &what, o)?;
    let hits = find_hits(&rec, &o.hits)?;
    let mut warnings: Vec<String> = hits
        .hits
        .iter()
        .flat_map(|h| h.warnings.iter().cloned())
        .collect();
    warnings.extend(hits.warnings.iter().cloned());
    warnings.extend(band_above_top(&rec.source, nyquist, &what, o));
    let spectra = analyzer.spectra(&rec, &hits, &o.spectrum);
    let mut peak_options = o.peaks;
    let mut notes = rec.notes.clone();
    if o.peaks.fmax_hz.is_none() {
        if let Some(f) = force_band_limit(&spectra) {
            peak_options.fmax_hz = Some(f);
            notes.push(format!("band limited to {f:.1} Hz, where the force spectrum has fallen 20 dB (give {} to override)", Setting::Fmax));
        }
    }
    let delay = hits.accepted().next().map_or(0, |h| h.trigger - h.start);
    let window = o
        .spectrum
        .window
        .values_from_trigger(hits.record_len, rec.sample_rate_hz, delay);
    let background = super::background::Background::of(&rec, &hits, &window);
    let channels = channel_peaks(&spectra, 1.0 / rec.sample_rate_hz, delay, &peak_options);
    for c in &channels {
        if c.peaks.is_empty() {
            warnings.push(format!(
                "{}: no peak found on `{}` in the band; lower {} or widen {}/{}",
                rec.source,
                c.channel,
                Setting::MinProminence,
                Setting::Fmin,
                Setting::Fmax
            ));
        }
        for p in c
            .peaks
            .iter()
            .filter(|p| p.coherence.is_some_and(|g| g < 0.8))
        {
            warnings.push(format!(
                "{}: `{}` peak at {:.2} Hz has a low coherence {:.2}",
                rec.source,
                c.channel,
                p.frequency_hz,
                p.coherence.unwrap_or(0.0)
            ));
        }
    }
    Ok(FileResult {
        source: rec.source.clone(),
        sample_rate_hz: Some(rec.sample_rate_hz),
        hits: hits.hits,
        channels,
        data: ChainData::Spectra(spectra),
        warnings,
        notes,
        background,
    })
}

/// Peaks are found on the averaged response spectrum (whose noise floor is the sensor's) and
/// refined on H1 where there is a force, else on the synchronous average of the spectra (whose
/// response starts `delay` samples into the record).
fn channel_peaks(
    spectra: &Spectra,
    dt_s: f64,
    delay: usize,
    options: &PeakOptions,
) -> Vec<ChannelPeaks> {
    spectra
        .responses
        .iter()
        .map(|c| {
            let mag: Vec<f64> = c.power.iter().map(|v| v.sqrt()).collect();
            let (kind, values, model, coherence) = match &c.h1 {
                Some(h1) => (
                    "H1",
                    h1,
                    PoleModel::Discrete {
                        dt_s,
                        delay_samples: 0,
                    },
                    c.coherence.as_deref(),
                ),
                None => (
                    "spectrum",
                    &c.mean,
                    PoleModel::Discrete {
                        dt_s,
                        delay_samples: delay,
                    },
                    None,
                ),
            };
            ChannelPeaks {
                channel: c.name.clone(),
                kind,
                peaks: pick(
                    &spectra.frequencies_hz,
                    &mag,
                    values,
                    model,
                    spectra.added_decay_rate,
                    coherence,
                    options,
                ),
            }
        })
        .collect()
}

/// The peaks of several files combined into one list of measured modes (Table 2).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredModes {
    /// Natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Same order; null where no recording gave a damping estimate.
    pub damping_ratios: Vec<Option<f64>>,
    /// Standard deviation across recordings, Hz.
    pub spread_hz: Vec<f64>,
    /// Each mode with its sources.
    pub modes: Vec<super::peaks::CombinedMode>,
    /// Per (file, channel) source, in the order of `CombinedMode::found_in`.
    pub sources: Vec<String>,
}

/// Clusters the peaks of all files' channels into one list: a mode at a node of one
/// excitation point is still found from another.
pub fn combine_files(files: &[FileResult], count: Option<usize>) -> MeasuredModes {
    let mut lists = Vec::new();
    let mut sources = Vec::new();
    let mut df: f64 = 0.0;
    for f in files {
        if let ChainData::Spectra(s) = &f.data {
            df = df.max(s.df_hz);
        }
        for c in &f.channels {
            lists.push(c.peaks.clone());
            sources.push(format!("{} [{}]", f.source, c.channel));
        }
    }
    let mut modes = super::peaks::combine(&lists, 0.005, 2.0 * df);
    if let Some(n) = count {
        // The modes seen in most sources, then the strongest.
        modes.sort_by(|a, b| {
            b.found_in.len().cmp(&a.found_in.len()).then(
                b.height_db
                    .iter()
                    .copied()
                    .fold(0.0, f64::max)
                    .total_cmp(&a.height_db.iter().copied().fold(0.0, f64::max)),
            )
        });
        modes.truncate(n);
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    }
    MeasuredModes {
        frequencies_hz: modes.iter().map(|m| m.frequency_hz).collect(),
        damping_ratios: modes.iter().map(|m| m.damping_ratio).collect(),
        spread_hz: modes.iter().map(|m| m.spread_hz).collect(),
        modes,
        sources,
    }
}
