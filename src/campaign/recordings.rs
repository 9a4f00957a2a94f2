//! The campaign's recordings through the signal chain: each read with its own channel
//! settings, then analysed with the band and window of `[signal]` and, for the modal
//! estimator, one record length for all (their FRFs must share one frequency axis).

use super::spec::{EstimationMethod, RecordingSpec, SignalSpec};
use super::{CampaignError, RecordingOutcome};
use crate::signal::analysis::{analyze_input, ChainOptions};
use crate::signal::io::{read, ForceChannel, ReadOptions, Selector};
use crate::signal::spectrum::Analyzer;
use crate::signal::window::WindowKind;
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
