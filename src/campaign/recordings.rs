//! The campaign's recordings through the signal chain: each read with its own channel
//! settings, then analysed with the band and window of `[signal]` and, for the modal
//! estimator, one record length for all (their FRFs must share one frequency axis).

use super::spec::{EstimationMethod, RecordingSpec, SignalSpec};
use super::{CampaignError, RecordingOutcome};
use crate::signal::analysis::{analyze_input, ChainOptions};
use crate::signal::io::{read, ForceChannel, ReadOptions, Selector};
use crate::signal::spectrum::Analyzer;
use crate::signal::window::WindowKind;
use crate::signal::SignalError;
use std::path::Path;
use std::sync::Arc;

/// Every recording through the signal chain, in file order; with `keep_going` a recording
/// that fails is kept with its error and a warning, else the first failure ends the campaign.
pub(super) fn analyze_recordings(
    spec: &super::CampaignSpec,
    dir: &Path,
    keep_going: bool,
    warnings: &mut Vec<String>,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<RecordingOutcome>, CampaignError> {
    let mut read_in = Vec::new();
    for r in &spec.recordings {
        let path = dir.join(&r.file);
        progress(&format!(
            "signal: {} (hit {}, response {})",
            r.file, r.hit, r.response
        ));
        read_in.push((path.clone(), read(&path, &read_options(r))));
    }
    warn_identical(&read_in, spec, warnings);
    let mut chain = chain_options(&spec.signal);
    if spec.signal.method == EstimationMethod::Lscf {
        let good = read_in.iter().filter_map(|(_, i)| i.as_ref().ok());
        let (common, limit) = crate::modal::common_record(good, &chain);
        chain = common;
        warnings.extend(limit);
    }
    let mut analyzer = Analyzer::new();
    let mut outcomes = Vec::new();
    for ((path, input), r) in read_in.into_iter().zip(&spec.recordings) {
        let result = input
            .and_then(|i| analyze_input(&path, i, &chain, &mut analyzer))
            .map_err(Arc::new);
        match &result {
            Ok(f) => warnings.extend(f.warnings.iter().cloned()),
            Err(e) if keep_going => warnings.push(format!("recording {} left out: {e}", r.file)),
            Err(e) => {
                return Err(CampaignError::Recording {
                    file: r.file.clone(),
                    hit: r.hit.clone(),
                    response: r.response.to_string(),
                    source: Arc::clone(e),
                })
            }
        }
        outcomes.push(RecordingOutcome {
            spec: r.clone(),
            path,
            result,
        });
    }
    Ok(outcomes)
}

/// A warning for each pair of recordings whose samples are the same: a file copied for
/// another hit (the same path twice is refused by the campaign file's check) would give two
/// points one shape component.
fn warn_identical(
    read_in: &[(
        std::path::PathBuf,
        Result<crate::signal::io::Input, SignalError>,
    )],
    spec: &super::CampaignSpec,
    warnings: &mut Vec<String>,
) {
    use crate::signal::io::Input;
    let all: Vec<Option<Vec<&Vec<f64>>>> = read_in
        .iter()
        .map(|(_, i)| match i {
            Ok(Input::Time(r)) => Some(r.channels.iter().map(|c| &c.samples).collect()),
            _ => None,
        })
        .collect();
    for j in 0..all.len() {
        let Some(b) = &all[j] else { continue };
        if let Some(i) = (0..j).find(|&i| all[i].as_ref() == Some(b)) {
            warnings.push(format!(
                "recordings {} (hit {}) and {} (hit {}) hold the same samples: a copy given for another hit gives both points the same shape component",
                spec.recordings[i].file, spec.recordings[i].hit, spec.recordings[j].file, spec.recordings[j].hit
            ));
        }
    }
}

fn read_options(r: &RecordingSpec) -> ReadOptions {
    ReadOptions {
        time_unit: None,
        sample_rate_hz: r.sample_rate,
        force: r
            .force_channel
            .as_deref()
            .map_or(ForceChannel::Auto, ForceChannel::parse),
        // Channels named in the `response` list are the response channels where
        // `response_channel` does not say.
        response: if r.response_channel.is_empty() {
            r.response
                .named_channels()
                .into_iter()
                .map(|c| Selector::Name(c.to_string()))
                .collect()
        } else {
            r.response_channel
                .iter()
                .map(|s| Selector::parse(s))
                .collect()
        },
        scale: Vec::new(),
    }
}

fn chain_options(s: &SignalSpec) -> ChainOptions {
    let mut o = ChainOptions::default();
    o.peaks.fmin_hz = s.fmin;
    o.peaks.fmax_hz = s.fmax;
    if let Some(p) = s.min_prominence {
        o.peaks.min_prominence_db = p;
    }
    if let Some(h) = s.min_height {
        o.peaks.min_height_db = h;
    }
    if let Some(e) = s.exp_end {
        o.spectrum.window = WindowKind::Exponential { end_value: e };
    }
    o
}
