//! A test campaign end to end (paper sections 2 to 5): recordings through the signal chain,
//! their peaks combined into the measured list (Table 2), the free parameters identified
//! (Table 5) and measured and model frequencies compared (Table 6).

mod correlation;
mod cross;
mod modal;
mod recordings;
mod shape_uncertainty;
mod shapes;
mod spec;

pub use correlation::{Correlation, AUTO_MAC_WARNING};
pub use cross::CrossMac;
pub use modal::CampaignModal;
pub use shape_uncertainty::frequency_sigma_hz;
pub use shapes::{shapes_at_points, FrfPoints, MeasuredShapes, PointShape};
pub use spec::{
    CampaignSpec, Condition, EstimationMethod, IdentifySpec, RecordingSpec, SignalSpec, Support,
};

// The identification with its starts and iterations reported (as `run_with_progress` shows).
use crate::identify::identify_with_progress as identify;
use crate::identify::{Identification, IdentifyOptions, Objective, Pairing, Parameter};
use crate::model::analysis::scan_for_plot;
use crate::model::{ExactSolver, ModeShape, ModelError, Rotor, RotorSpec, ScanPoint, SearchLimit};
use crate::progress::Progress;
use crate::signal::analysis::{combine_files, FileResult, MeasuredModes};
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
    /// A localisation (`--locate sleeves.NAME.contact`) names a sleeve the baseline's rotor
    /// has not.
    #[error(
        "{path}: locate sleeves.{sleeve}.contact: {}",
        no_such_sleeve(.sleeve, .sleeves, .suggestion)
    )]
    NoSuchSleeve {
        /// The baseline campaign file.
        path: String,
        /// The sleeve named.
        sleeve: String,
        /// The sleeves the baseline's rotor has.
        sleeves: Vec<String>,
        /// The nearest name, as a clause (`, did you mean …?`), or empty.
        suggestion: String,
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

/// What [`CampaignError::NoSuchSleeve`] says after the file and the parameter: the sleeve is
/// not the rotor's, the nearest name (`suggestion`), and the `--locate` values the rotor's
/// `sleeves` accept.
pub fn no_such_sleeve(sleeve: &str, sleeves: &[String], suggestion: &str) -> String {
    let expected = if sleeves.is_empty() {
        "(none: the rotor has no sleeve)".to_string()
    } else {
        let paths: Vec<String> = sleeves
            .iter()
            .map(|n| format!("sleeves.{n}.contact"))
            .collect();
        paths.join(", ")
    };
    format!("the baseline's rotor has no sleeve named `{sleeve}`{suggestion}; expected one of: {expected}")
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
    /// How the measured modes were found (the peak picker where the estimator could not run).
    pub method: EstimationMethod,
    /// Table 2: the measured natural frequencies, ascending, Hz (the estimator's modes, or the
    /// picked peaks combined): what the identification fits.
    pub measured_hz: Vec<f64>,
    /// The modal estimator's result, with the shapes at the points.
    pub modal: Option<CampaignModal>,
    /// The peaks of the recordings combined (the measured list with `method = "peak"`).
    pub picked: MeasuredModes,
    /// Tables 5 and 6, when the campaign has an `[identify]` table.
    pub identification: Option<Identification>,
    /// The model the campaign ends with, solved.
    pub model: VerifiedModel,
    /// The measured shapes at the points against the verified model's (MAC), where the
    /// estimator gave shapes at the points.
    pub correlation: Option<Correlation>,
    /// What the reader should know: weak modes, recordings left out, the identification's warnings.
    pub warnings: Vec<String>,
    /// How this test was done (`condition` in the campaign file).
    pub condition: Condition,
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
    /// Mode shapes of the first modes, as many as were measured and as far as the highest
    /// paired one (at least one), 300 points.
    pub shapes: Vec<ModeShape>,
}

impl VerifiedModel {
    fn solve(
        spec: &RotorSpec,
        id: Option<&Identification>,
        measured_hz: &[f64],
    ) -> Result<VerifiedModel, ModelError> {
        let mut spec = spec.clone();
        for p in id.map_or(&[][..], |i| &i.parameters) {
            spec.set_number(&p.path, p.value)?;
        }
        let rotor = spec.build()?;
        // As many shapes as were measured, and every model mode a measured one is paired with.
        let paired = id.map_or(0, |i| {
            i.pairs.iter().map(|p| p.model_mode).max().unwrap_or(0)
        });
        let shape_count = measured_hz.len().max(paired).max(1);
        let top_hz = measured_hz.last().copied().unwrap_or(500.0) * 1.25;
        let solver = ExactSolver::new(&rotor);
        let frequencies_hz = solver
            .natural_frequencies(SearchLimit::Band {
                fmin_hz: 0.0,
                fmax_hz: top_hz,
            })?
            .frequencies_hz;
        let shapes = frequencies_hz
            .iter()
            .take(shape_count)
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
    run_with_progress(campaign, keep_going, &mut &mut *progress)
}

/// As [`run`], with the identification's starts reported to `progress` as they finish.
///
/// # Errors
/// As [`run`].
pub fn run_with_progress(
    campaign: &Path,
    keep_going: bool,
    progress: &mut dyn Progress,
) -> Result<CampaignResult, CampaignError> {
    let Measured {
        spec,
        rotor_path,
        rotor,
        recordings: outcomes,
        picked,
        modal,
        method,
        measured_hz,
        mut warnings,
    } = measure_with_progress(campaign, keep_going, progress)?;
    let identification = match &spec.identify {
        None => None,
        Some(id) => {
            let shapes = modal.as_ref().and_then(|m| m.shapes.as_ref().ok());
            let measured = measured_uncertainty(modal.as_ref());
            let step = IdentifyStep {
                id,
                rotor: &rotor,
                measured_hz: &measured_hz,
                shapes,
                measured,
            };
            let mut r = identify_step(campaign, &step, progress)?;
            r.measured_uncertainty = measured;
            warnings.extend(r.warnings.iter().map(ToString::to_string));
            Some(r)
        }
    };
    progress.stage("solving the verified model");
    let model = VerifiedModel::solve(&rotor, identification.as_ref(), &measured_hz)?;
    let correlation = match modal.as_ref().map(|m| &m.shapes) {
        Some(Ok(shapes)) => {
            progress.stage("correlating measured and model shapes (MAC)");
            let c = Correlation::new(shapes, &model)?;
            // Model mode 0: a measured mode pairing by MAC left unpaired.
            let by_frequency: Option<Vec<Option<usize>>> = identification.as_ref().map(|id| {
                id.pairs
                    .iter()
                    .map(|p| p.model_mode.checked_sub(1))
                    .collect()
            });
            warnings.extend(c.warnings(by_frequency.as_deref()));
            Some(c)
        }
        _ => None,
    };
    Ok(CampaignResult {
        model,
        correlation,
        name: spec.name.clone(),
        rotor_path,
        rotor,
        recordings: outcomes,
        method,
        measured_hz,
        modal,
        picked,
        identification,
        warnings,
        condition: spec.condition,
    })
}

/// A campaign's measured modes, before any identification.
#[derive(Debug)]
pub struct Measured {
    /// The campaign file.
    pub spec: CampaignSpec,
    /// Its rotor file.
    pub rotor_path: PathBuf,
    /// The rotor with the campaign's overrides.
    pub rotor: RotorSpec,
    /// Every recording's analysis (or why it failed, with `keep_going`).
    pub recordings: Vec<RecordingOutcome>,
    /// The peak picker's combined list.
    pub picked: MeasuredModes,
    /// The modal estimator's result, where it ran.
    pub modal: Option<CampaignModal>,
    /// Which of the two the measured list is.
    pub method: EstimationMethod,
    /// The measured natural frequencies, Hz.
    pub measured_hz: Vec<f64>,
    /// What the reader should know so far.
    pub warnings: Vec<String>,
}

/// Runs `campaign` up to its measured modes (recordings, modal estimation, shapes at the
/// points), without identification or model: what comparing campaigns needs.
///
/// # Errors
/// As [`run`], less the identification.
pub fn measure(
    campaign: &Path,
    keep_going: bool,
    progress: &mut dyn FnMut(&str),
) -> Result<Measured, CampaignError> {
    measure_with_progress(campaign, keep_going, &mut |m: &str| progress(m))
}

/// As [`measure`], with the estimator's model orders counted to `progress` too.
///
/// # Errors
/// As [`measure`].
pub fn measure_with_progress(
    campaign: &Path,
    keep_going: bool,
    progress: &mut dyn Progress,
) -> Result<Measured, CampaignError> {
    let spec = CampaignSpec::from_file(campaign)?;
    let dir = campaign.parent().unwrap_or(Path::new("."));
    let rotor_path = dir.join(&spec.rotor);
    let rotor = rotor_with_points(&spec, &rotor_path, campaign)?;
    let mut warnings = Vec::new();
    let mut stage = |m: &str| progress.stage(m);
    let outcomes =
        recordings::analyze_recordings(&spec, dir, keep_going, &mut warnings, &mut stage)?;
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
    let picked = combine_files(&good, spec.signal.count);
    let modal = match spec.signal.method {
        EstimationMethod::Lscf => {
            progress.stage("modal estimation: poles, stabilization, shapes at the points");
            let points = spec.rotor_points();
            modal::estimate_step(&outcomes, &points, &spec.signal, &mut warnings, progress)
        }
        EstimationMethod::Peak => None,
    };
    let (method, measured_hz) = match &modal {
        Some(m) => (EstimationMethod::Lscf, m.frequencies_hz()),
        None => {
            progress.stage("combining peaks into the measured list");
            warn_weak_peaks(&picked, &mut warnings);
            (EstimationMethod::Peak, picked.frequencies_hz.clone())
        }
    };
    Ok(Measured {
        spec,
        rotor_path,
        rotor,
        recordings: outcomes,
        picked,
        modal,
        method,
        measured_hz,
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
    let built = rotor.build()?;
    let length = built.length_m();
    for (name, point) in spec.rotor_points() {
        let x = point.x_m;
        let message = match built.locate(&point) {
            _ if !x.is_finite() => Some(format!("expected a finite position in m, found {x}")),
            Ok(_) => None,
            Err(_) if point.sleeve_name().is_none() => Some(format!(
                "expected a position on the shaft, 0 to {length:.4} m from its left end, found {x} m"
            )),
            Err(crate::model::ModelError::BadSetting {
                expected, found, ..
            }) => Some(format!("expected {expected}, found {found}")),
            Err(e) => Some(e.to_string()),
        };
        if let Some(message) = message {
            return Err(CampaignError::Invalid {
                path: campaign.display().to_string(),
                message: format!("points.{name}: {message}"),
            });
        }
    }
    Ok(rotor)
}

/// A picked mode seen in fewer than half the recordings' channels.
fn warn_weak_peaks(picked: &MeasuredModes, warnings: &mut Vec<String>) {
    for (i, m) in picked.modes.iter().enumerate() {
        if m.found_in.len() * 2 < picked.sources.len() {
            warnings.push(format!(
                "mode {} ({:.2} Hz) is weak: found in {} of {} recordings",
                i + 1,
                m.frequency_hz,
                m.found_in.len(),
                picked.sources.len()
            ));
        }
    }
}

/// The recordings' standard uncertainties of the measured frequencies (relative: the
/// least-squares pole's) and of the shapes' unit components, where both were measured.
fn measured_uncertainty(
    modal: Option<&CampaignModal>,
) -> Option<crate::identify::MeasuredUncertainty> {
    let shapes = modal?.shapes.as_ref().ok()?;
    let m = modal?;
    let f: Vec<f64> = m
        .estimate
        .modes
        .iter()
        .map(|e| frequency_sigma_hz(&m.test, &m.estimate.misfit, e) / e.frequency_hz)
        .collect();
    let s: Vec<f64> = shapes.modes.iter().flat_map(|m| m.sigma.clone()).collect();
    crate::identify::MeasuredUncertainty::new(&f, &s)
}

/// What the identification of a campaign is given.
struct IdentifyStep<'a> {
    id: &'a IdentifySpec,
    rotor: &'a RotorSpec,
    measured_hz: &'a [f64],
    shapes: Option<&'a MeasuredShapes>,
    /// The recordings' uncertainties: the standard errors follow from them.
    measured: Option<crate::identify::MeasuredUncertainty>,
}

/// The `[identify]` table's parameters fitted to the measured frequencies.
fn identify_step(
    campaign: &Path,
    step: &IdentifyStep,
    progress: &mut dyn Progress,
) -> Result<Identification, CampaignError> {
    let IdentifyStep {
        id,
        rotor,
        measured_hz,
        shapes,
        measured,
    } = *step;
    let shapes = shapes.map(|s| crate::identify::PointShapes {
        points: s.locations.clone(),
        shapes: s.modes.iter().map(PointShape::complex).collect(),
    });
    // Shapes where the campaign has them: pairs by MAC inside the loop, and the shapes in the
    // objective (by frequency alone the shipped campaign's best fit leaves out a model mode
    // whose shape no measured mode has: see the README).
    let pairing = id.pairing.unwrap_or(if shapes.is_some() {
        Pairing::Mac
    } else {
        Pairing::Order
    });
    let objective = id.objective.unwrap_or(if shapes.is_some() {
        Objective::FrequencyShape
    } else {
        Objective::Frequency
    });
    for (needs, what) in [
        (pairing == Pairing::Mac, "pairing = \"mac\""),
        (
            objective == Objective::FrequencyShape,
            "objective = \"frequency+shape\"",
        ),
    ] {
        if needs && shapes.is_none() {
            return Err(CampaignError::Invalid {
                path: campaign.display().to_string(),
                message: format!("identify: expected shapes at the campaign's points for {what} (recordings with a force, hit and response at named [points]), found none"),
            });
        }
    }
    progress.stage(&format!(
        "identify: {} parameter(s) from {} frequencies{}, {} starts, pairing by {}",
        id.free.len(),
        measured_hz.len(),
        if objective == Objective::FrequencyShape {
            " and shapes"
        } else {
            ""
        },
        id.starts,
        match pairing {
            Pairing::Order => "order",
            Pairing::Auto => "nearest frequency",
            Pairing::Mac => "MAC",
        }
    ));
    let mut s = rotor.clone();
    let params: Vec<Parameter> = id
        .free
        .iter()
        .map(|p| Parameter::new(&mut s, p, id.bounds.get(p).map(|b| (b[0], b[1]))))
        .collect::<Result<_, _>>()?;
    let o = IdentifyOptions {
        objective,
        pairing,
        starts: id.starts,
        shapes,
        // The file's weight, else each group's scatter's (`identify/weight.rs`), from 1.
        shape_weight: id
            .shape_weight
            .unwrap_or(IdentifyOptions::default().shape_weight),
        estimate_shape_weight: id.shape_weight.is_none(),
        measured,
        ..IdentifyOptions::default()
    };
    Ok(identify(rotor, &params, measured_hz, &o, progress)?)
}
