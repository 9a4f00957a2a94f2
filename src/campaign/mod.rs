//! A test campaign end to end (paper sections 2 to 5): recordings through the signal chain,
//! their peaks combined into the measured list (Table 2), the free parameters identified
//! (Table 5) and measured and model frequencies compared (Table 6).

mod spec;

pub use spec::{CampaignSpec, IdentifySpec, RecordingSpec, SignalSpec};

use crate::identify::{identify, Identification, IdentifyOptions, Parameter};
use crate::model::analysis::scan_for_plot;
use crate::model::{ExactSolver, ModeShape, ModelError, Rotor, RotorSpec, ScanPoint, SearchLimit};
use crate::signal::analysis::{
    analyze_file, combine_files, ChainOptions, FileResult, MeasuredModes,
};
use crate::signal::io::{ForceChannel, ReadOptions, Selector};
use crate::signal::spectrum::Analyzer;
use crate::signal::window::WindowKind;
use crate::signal::SignalError;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Errors of a campaign as a whole (a recording's own error is kept per recording).
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// The campaign file cannot be read.
    #[error("{path}: cannot read the campaign file: {source}")]
    Io {
        /// The campaign file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The campaign file is not a campaign, or a value in it is out of range.
    #[error("{path}: {message}")]
    Invalid {
        /// The campaign file.
        path: String,
        /// What is wrong, naming the key.
        message: String,
    },
    /// A recording that cannot be analysed (without `keep_going`).
    #[error("recording {file} ({hit} → {response}): {source}")]
    Recording {
        /// The recording as the campaign names it.
        file: String,
        /// Its hit point.
        hit: String,
        /// Its response point.
        response: String,
        /// The signal chain's error.
        #[source]
        source: Arc<SignalError>,
    },
    /// The rotor file, its overrides or the identification.
    #[error(transparent)]
    Model(#[from] crate::model::ModelError),
}

impl CampaignError {
    /// True when the campaign's input is at fault (all but a model's numerical failure).
    pub fn is_input_error(&self) -> bool {
        match self {
            CampaignError::Model(m) => m.is_input_error(),
            CampaignError::Recording { source, .. } => source.is_input_error(),
            _ => true,
        }
    }
}

/// One recording's outcome.
#[derive(Debug, Clone)]
pub struct RecordingOutcome {
    /// The campaign file's entry for it.
    pub spec: RecordingSpec,
    /// The file, relative to the working directory.
    pub path: PathBuf,
    /// Its analysis, or why it could not be analysed (shared: the outcome is cloned into
    /// reports).
    pub result: Result<FileResult, Arc<SignalError>>,
}

/// The campaign's results.
#[derive(Debug, Clone)]
pub struct CampaignResult {
    /// The campaign's `name`.
    pub name: String,
    /// The rotor file.
    pub rotor_path: PathBuf,
    /// The rotor file with the campaign's `set` overrides (before identification).
    pub rotor: RotorSpec,
    /// Every recording in file order.
    pub recordings: Vec<RecordingOutcome>,
    /// Table 2: the peaks of the recordings combined.
    pub measured: MeasuredModes,
    /// Tables 5 and 6, when the campaign has an `[identify]` table.
    pub identification: Option<Identification>,
    /// The model the campaign ends with, solved.
    pub model: VerifiedModel,
    /// What the reader should know: weak modes, recordings left out, the identification's warnings.
    pub warnings: Vec<String>,
}

/// The model a campaign ends with: the rotor file with the identified values (as written
/// without an identification), its natural frequencies and first mode shapes.
#[derive(Debug, Clone)]
pub struct VerifiedModel {
    /// The validated rotor.
    pub rotor: Rotor,
    /// Natural frequencies from 0 to `top_hz`, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The band solved: 1.25 × the highest measured frequency (500 Hz without one).
    pub top_hz: f64,
    /// Mode shapes of the first modes, as many as were measured (at least one), 300 points.
    pub shapes: Vec<ModeShape>,
}

impl VerifiedModel {
    fn solve(
        spec: &RotorSpec,
        id: Option<&Identification>,
        measured: &MeasuredModes,
    ) -> Result<VerifiedModel, ModelError> {
        let mut spec = spec.clone();
        for p in id.map_or(&[][..], |i| &i.parameters) {
            spec.set_number(&p.path, p.value)?;
        }
        let rotor = spec.build()?;
        let top_hz = measured.frequencies_hz.last().copied().unwrap_or(500.0) * 1.25;
        let solver = ExactSolver::new(&rotor);
        let frequencies_hz = solver
            .natural_frequencies(SearchLimit::Band {
                fmin_hz: 0.0,
                fmax_hz: top_hz,
            })?
            .frequencies_hz;
        let shapes = frequencies_hz
            .iter()
            .take(measured.frequencies_hz.len().max(1))
            .map(|f| solver.mode_shape(*f, 300))
            .collect::<Result<_, _>>()?;
        Ok(VerifiedModel {
            rotor,
            frequencies_hz,
            top_hz,
            shapes,
        })
    }

    /// h(ω) and q(ω) from 1 Hz to `top_hz`, sampled for a plot (paper Fig. 6/7).
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when an indicator cannot be computed.
    pub fn indicator_scan(&self) -> Result<Vec<ScanPoint>, ModelError> {
        scan_for_plot(&self.rotor, 1.0, self.top_hz, &self.frequencies_hz, 400)
    }
}

/// Runs `campaign` (paths in it relative to its folder). With `keep_going` a broken recording
/// is reported and left out; without, it stops the campaign. `progress` gets stage messages.
///
/// # Errors
/// [`CampaignError`]: the campaign or rotor file is wrong, a recording cannot be analysed
/// (without `keep_going`), or the identification fails.
pub fn run(
    campaign: &Path,
    keep_going: bool,
    progress: &mut dyn FnMut(&str),
) -> Result<CampaignResult, CampaignError> {
    let spec = CampaignSpec::from_file(campaign)?;
    let dir = campaign.parent().unwrap_or(Path::new("."));
    let rotor_path = dir.join(&spec.rotor);
    let rotor = rotor_with_points(&spec, &rotor_path, campaign)?;
    let mut warnings = Vec::new();
    let outcomes = analyze_recordings(&spec, dir, keep_going, &mut warnings, progress)?;
    let good: Vec<FileResult> = outcomes
        .iter()
        .filter_map(|o| o.result.as_ref().ok().cloned())
        .collect();
    if good.is_empty() {
        return Err(CampaignError::Invalid {
            path: campaign.display().to_string(),
            message: "no recording could be analysed".into(),
        });
    }
    progress("combining peaks into the measured list");
    let measured = combine_files(&good, spec.signal.count);
    for (i, m) in measured.modes.iter().enumerate() {
        if m.found_in.len() * 2 < measured.sources.len() {
            warnings.push(format!(
                "mode {} ({:.2} Hz) is weak: found in {} of {} recordings",
                i + 1,
                m.frequency_hz,
                m.found_in.len(),
                measured.sources.len()
            ));
        }
    }
    let identification = match &spec.identify {
        None => None,
        Some(id) => {
            let r = identify_step(id, &rotor, &measured, progress)?;
            warnings.extend(r.warnings.iter().map(ToString::to_string));
            Some(r)
        }
    };
    progress("solving the verified model");
    let model = VerifiedModel::solve(&rotor, identification.as_ref(), &measured)?;
    Ok(CampaignResult {
        model,
        name: spec.name.clone(),
        rotor_path,
        rotor,
        recordings: outcomes,
        measured,
        identification,
        warnings,
    })
}

/// The campaign's rotor file with its `set` overrides, checked to build and to hold every
/// point of `[points]`.
fn rotor_with_points(
    spec: &CampaignSpec,
    rotor_path: &Path,
    campaign: &Path,
) -> Result<RotorSpec, CampaignError> {
    let mut rotor = RotorSpec::from_file(rotor_path)?;
    for (k, v) in &spec.set {
        rotor.set(k, &v.to_string())?;
    }
    let length = rotor.build()?.length_m();
    for (name, x) in &spec.points {
        if !(x.is_finite() && *x >= 0.0 && *x <= length) {
            return Err(CampaignError::Invalid {
                path: campaign.display().to_string(),
                message: format!(
                    "points.{name}: expected a position on the shaft, 0 to {length:.4} m from its left end, found {x} m"
                ),
            });
        }
    }
    Ok(rotor)
}

/// Every recording through the signal chain, in file order; with `keep_going` a recording
/// that fails is kept with its error and a warning, else the first failure ends the campaign.
fn analyze_recordings(
    spec: &CampaignSpec,
    dir: &Path,
    keep_going: bool,
    warnings: &mut Vec<String>,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<RecordingOutcome>, CampaignError> {
    let chain = chain_options(&spec.signal);
    let mut analyzer = Analyzer::new();
    let mut outcomes = Vec::new();
    for r in &spec.recordings {
        let path = dir.join(&r.file);
        progress(&format!(
            "signal: {} (hit {}, response {})",
            r.file, r.hit, r.response
        ));
        let read = ReadOptions {
            time_unit: None,
            sample_rate_hz: r.sample_rate,
            force: r
                .force_channel
                .as_deref()
                .map_or(ForceChannel::Auto, ForceChannel::parse),
            response: r
                .response_channel
                .iter()
                .map(|s| Selector::parse(s))
                .collect(),
            scale: Vec::new(),
        };
        let result = analyze_file(&path, &read, &chain, &mut analyzer).map_err(Arc::new);
        match &result {
            Ok(f) => warnings.extend(f.warnings.iter().cloned()),
            Err(e) if keep_going => warnings.push(format!("recording {} left out: {e}", r.file)),
            Err(e) => {
                return Err(CampaignError::Recording {
                    file: r.file.clone(),
                    hit: r.hit.clone(),
                    response: r.response.clone(),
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

/// The `[identify]` table's parameters fitted to the measured frequencies.
fn identify_step(
    id: &IdentifySpec,
    rotor: &RotorSpec,
    measured: &MeasuredModes,
    progress: &mut dyn FnMut(&str),
) -> Result<Identification, CampaignError> {
    progress(&format!(
        "identify: {} parameter(s) from {} frequencies, {} starts",
        id.free.len(),
        measured.frequencies_hz.len(),
        id.starts
    ));
    let mut s = rotor.clone();
    let params: Vec<Parameter> = id
        .free
        .iter()
        .map(|p| Parameter::new(&mut s, p, id.bounds.get(p).map(|b| (b[0], b[1]))))
        .collect::<Result<_, _>>()?;
    let o = IdentifyOptions {
        objective: id.objective,
        pairing: id.pairing,
        starts: id.starts,
        ..IdentifyOptions::default()
    };
    Ok(identify(
        rotor,
        &params,
        &measured.frequencies_hz,
        &o,
        &mut |_, _| {},
    )?)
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
