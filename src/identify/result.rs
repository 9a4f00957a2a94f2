//! What an identification gives back, and its one JSON form (`identify --format json`, the
//! campaign's `report.json` and the Python package all serialise this).

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;
use std::fmt;

/// One identified parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedParameter {
    /// Its dotted path in the rotor file, e.g. `materials.armature.density`.
    pub path: String,
    /// The identified value, in the file's units.
    pub value: f64,
    /// Standard error (delta method on the log-space covariance, scaled by the residual);
    /// infinite where the Jacobian is singular.
    pub standard_error: f64,
    /// True when the value ended on one of its bounds.
    pub at_bound: bool,
}

impl FittedParameter {
    /// The standard error relative to the value, in %.
    pub fn relative_se_pct(&self) -> f64 {
        100.0 * self.standard_error / self.value
    }
}

/// A measured frequency and its model mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pair {
    /// The measured frequency, Hz.
    pub measured_hz: f64,
    /// The paired model frequency, Hz.
    pub model_hz: f64,
    /// 100 (model − measured) / measured.
    pub error_pct: f64,
    /// 1-based flexible model mode.
    pub model_mode: usize,
}

/// Another local optimum that a start reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alternative {
    /// Its parameter values, in the order of [`Identification::parameters`].
    pub values: Vec<f64>,
    /// RMS of the relative frequency errors there, %.
    pub rms_error_pct: f64,
    /// The minimised sum of squares there.
    pub objective: f64,
    /// How many starts reached it.
    pub starts: usize,
}

/// How one start of the multi-start fit ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StartSummary {
    /// ln-space start point, as values in the file's units.
    pub start: Vec<f64>,
    /// Where it ended.
    pub values: Vec<f64>,
    /// The sum of squares where it ended.
    pub objective: f64,
    /// True when it met the convergence test within the iteration limit.
    pub converged: bool,
    /// Levenberg–Marquardt iterations used: with the shape weight estimated from the residuals,
    /// those of the first fit and of every refit together (a refit goes on from where the
    /// start ended).
    pub iterations: usize,
    /// Why the start failed (the model could not be solved on its path), if it did: then
    /// `values` is empty and `objective` NaN (`null` in JSON).
    pub error: Option<String>,
}

/// Something the user should know about an identification; `Display` gives the sentence.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Warning {
    /// A parameter ended on a bound.
    AtBound {
        /// The parameter.
        path: String,
        /// Its value there.
        value: f64,
    },
    /// No start converged; the values are the best point reached.
    NoStartConverged {
        /// The iteration limit per start.
        max_iterations: usize,
    },
    /// Some starts did not converge and are left out of the optima.
    StartsUnconverged {
        /// How many did not.
        unconverged: usize,
        /// How many there were.
        starts: usize,
        /// The iteration limit per start.
        max_iterations: usize,
    },
    /// Starts that failed with an error, kept in `starts` but out of the ranking.
    StartsFailed {
        /// How many failed.
        failed: usize,
        /// How many there were.
        starts: usize,
        /// The first failure's message.
        first: String,
    },
    /// Measured modes left out of the objective: no model mode pairs with them by MAC at the
    /// file's values.
    LeftOut {
        /// Each as (1-based measured mode, its frequency in Hz).
        modes: Vec<(usize, f64)>,
    },
    /// With shapes in the objective, parameters whose standard error is larger than the
    /// frequencies alone give at the same optimum: the shapes disagree with the frequencies
    /// (a shape_weight too high for the shapes' real noise, or a model error the shapes see).
    ShapesRaiseSe {
        /// Each as (path, se with shapes, se from the frequencies alone), relative %.
        parameters: Vec<(String, f64, f64)>,
    },
    /// Fewer measured frequencies than parameters.
    UnderDetermined {
        /// Measured frequencies.
        measured: usize,
        /// Free parameters.
        parameters: usize,
    },
    /// Parameters whose standard error exceeds half their value.
    PoorlyDetermined {
        /// Each with its relative standard error, %.
        parameters: Vec<(String, f64)>,
    },
    /// The Jacobian's singular values span more than 10³ (or the problem is
    /// under-determined).
    IllConditioned {
        /// Largest over smallest singular value.
        ratio: f64,
        /// The parameters with a standard error above 20 % (or unbounded).
        weak: Vec<String>,
    },
    /// Two parameters correlated beyond |ρ| = 0.95.
    Correlated {
        /// One parameter.
        a: String,
        /// The other.
        b: String,
        /// Their correlation coefficient.
        rho: f64,
    },
    /// The best optimum is not the one reached from the file's values (or, where that start
    /// failed, from the first start that ran).
    BestNotFromFile {
        /// The start compared with, 1-based (1: the file's values).
        start: usize,
        /// RMS error of the best optimum, %.
        rms_error_pct: f64,
        /// RMS error of the optimum reached from the file's values, % (if it converged).
        from_file_rms_pct: Option<f64>,
        /// The best optimum's values.
        values: Vec<(String, f64)>,
    },
    /// Another optimum fits about as well.
    SimilarOptimum {
        /// Its RMS error, %.
        rms_error_pct: f64,
        /// The best optimum's RMS error, %.
        best_rms_pct: f64,
        /// Its values.
        values: Vec<(String, f64)>,
    },
}

fn assignments(values: &[(String, f64)]) -> String {
    values
        .iter()
        .map(|(n, v)| format!("{n} = {v:.4e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl Warning {
    /// The sentences of the warnings about what entered the fit.
    fn fmt_inputs(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Warning::StartsFailed { failed, starts, first } => write!(
                f,
                "{failed} of {starts} starts failed and are left out of the ranking (first: {first})"
            ),
            Warning::LeftOut { modes } => write!(
                f,
                "measured mode(s) {} left out of the objective: no model mode has their shape at the points (MAC below {:.1} against every model mode at the file's values)",
                modes
                    .iter()
                    .map(|(i, hz)| format!("{i} ({hz:.2} Hz)"))
                    .collect::<Vec<_>>()
                    .join(", "),
                crate::correlate::DEFAULT_MAC_THRESHOLD
            ),
            Warning::ShapesRaiseSe { parameters } => write!(
                f,
                "adding the shapes raises the standard error of {}: the shapes disagree with the frequencies (their weight may be too high for their noise); compare with objective = \"frequency\"",
                parameters
                    .iter()
                    .map(|(p, a, b)| format!("{p} (±{a:.2} % with shapes, ±{b:.2} % without)"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            _ => Ok(()),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Warning::AtBound { path, value } => write!(
                f,
                "{path} ended at a bound ({value:.6e}); widen its bounds if that bound is not physical"
            ),
            Warning::NoStartConverged { max_iterations } => write!(
                f,
                "no start converged in {max_iterations} iterations; the values are the best point reached, not an optimum"
            ),
            Warning::StartsUnconverged {
                unconverged,
                starts,
                max_iterations,
            } => write!(
                f,
                "{unconverged} of {starts} starts did not converge in {max_iterations} iterations and are left out of the optima"
            ),
            Warning::StartsFailed { .. } | Warning::LeftOut { .. } | Warning::ShapesRaiseSe { .. } => {
                self.fmt_inputs(f)
            }
            Warning::UnderDetermined {
                measured,
                parameters,
            } => write!(
                f,
                "{measured} measured frequencies for {parameters} parameters: the problem is under-determined"
            ),
            Warning::PoorlyDetermined { parameters } => write!(
                f,
                "poorly determined by these data: {}",
                parameters
                    .iter()
                    .map(|(p, pct)| format!("{p} (±{pct:.0} %)"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Warning::IllConditioned { ratio, weak } => {
                write!(
                    f,
                    "ill-conditioned: the Jacobian's singular values span a ratio of {ratio:.1e}"
                )?;
                if !weak.is_empty() {
                    write!(f, "; poorly determined: {}", weak.join(", "))?;
                }
                Ok(())
            }
            Warning::Correlated { a, b, rho } => write!(
                f,
                "{a} and {b} are strongly correlated (ρ = {rho:.3}): the data fix a combination of them, not each"
            ),
            Warning::BestNotFromFile {
                start,
                rms_error_pct,
                from_file_rms_pct,
                values,
            } => write!(
                f,
                "the best fit (RMS {rms_error_pct:.2} %) is not the optimum reached from {}{}: {}; check which is physically plausible and narrow the bounds to exclude the other",
                if *start == 1 {
                    "the file's values".to_string()
                } else {
                    format!("start {start}, the first that ran (the file's values failed)")
                },
                from_file_rms_pct.map_or(String::new(), |h| format!(" (RMS {h:.2} %)")),
                assignments(values)
            ),
            Warning::SimilarOptimum {
                rms_error_pct,
                best_rms_pct,
                values,
            } => write!(
                f,
                "another start reached a different parameter set with a similar fit (RMS {rms_error_pct:.2} % vs {best_rms_pct:.2} %): {}",
                assignments(values)
            ),
        }
    }
}

/// With shapes in the objective: what the frequencies alone would say at the same optimum
/// (their rows of the Jacobian, their own residual variance), to show what the shapes add.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequenciesOnly {
    /// Standard error of each parameter, in parameter order (infinite where singular).
    pub standard_errors: Vec<f64>,
    /// Singular values of the frequency rows, largest first.
    pub singular_values: Vec<f64>,
}

/// The identified parameters and how far to trust them.
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    /// The free parameters in the order given.
    pub parameters: Vec<FittedParameter>,
    /// Correlation matrix of the parameters (NaN where the Jacobian is singular).
    pub correlation: Vec<Vec<f64>>,
    /// Singular values of the Jacobian of the residuals with respect to ln(parameters),
    /// largest first.
    pub singular_values: Vec<f64>,
    /// With shapes in the objective: the frequencies' own standard errors and singular values.
    pub frequencies_only: Option<FrequenciesOnly>,
    /// What was minimised.
    pub minimised: super::Objective,
    /// How the pairs below were formed.
    pub pairing: super::Pairing,
    /// Each measured frequency with its model mode at the optimum.
    pub pairs: Vec<Pair>,
    /// RMS of the pairs' relative errors, %.
    pub rms_error_pct: f64,
    /// Largest |relative error| of the pairs, %.
    pub max_error_pct: f64,
    /// The minimised sum of squares (relative errors, or h values).
    pub objective: f64,
    /// True when the reported optimum met the convergence test.
    pub converged: bool,
    /// Distinct optima, best first (the first is this one).
    pub alternatives: Vec<Alternative>,
    /// What the user should know, in the order found.
    pub warnings: Vec<Warning>,
    /// Model evaluations used over all starts.
    pub evaluations: usize,
    /// Every start in order (the first from the file's values), failed ones with their error.
    pub starts: Vec<StartSummary>,
    /// Measured modes (1-based) left out of the objective: no model partner by MAC.
    pub left_out: Vec<usize>,
    /// The shape weight of the final fit (with shapes in the objective).
    pub shape_weight: f64,
    /// With shapes in the objective: the residuals' scatter per group at the optimum.
    pub residual_scatter: Option<super::weight::ResidualScatter>,
    /// The recordings' standard uncertainties the shape weight followed from, where it did
    /// (a campaign with no `shape_weight` of its own).
    pub measured_uncertainty: Option<super::weight::MeasuredUncertainty>,
}

impl Identification {
    /// "paired by MAC; fitted to frequencies and shapes": the rule behind Table 6.
    pub fn method(&self) -> String {
        use super::{Objective, Pairing};
        format!(
            "paired by {}; fitted to {}",
            match self.pairing {
                Pairing::Order => "order",
                Pairing::Auto => "nearest frequency",
                Pairing::Mac => "MAC",
            },
            match self.minimised {
                Objective::Frequency => "frequencies",
                Objective::FrequencyShape => "frequencies and shapes",
                Objective::Condition => "h(ω), eq. 24",
            }
        )
    }

    /// The parameters' paths.
    pub fn paths(&self) -> Vec<&str> {
        self.parameters.iter().map(|p| p.path.as_str()).collect()
    }

    /// The identified values, in parameter order.
    pub fn values(&self) -> Vec<f64> {
        self.parameters.iter().map(|p| p.value).collect()
    }
}

/// Non-finite numbers are written as `null` (JSON has no NaN or infinity).
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// `parameters` and `standard_errors` are objects keyed by path (the form a script indexes);
/// `at_bound` a list in parameter order; `warnings` the sentences.
impl Serialize for Identification {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        struct ByPath<'a>(&'a [FittedParameter], fn(&FittedParameter) -> Option<f64>);
        impl Serialize for ByPath<'_> {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.collect_map(self.0.iter().map(|p| (&p.path, (self.1)(p))))
            }
        }
        let correlation: Vec<Vec<Option<f64>>> = self
            .correlation
            .iter()
            .map(|row| row.iter().map(|x| finite(*x)).collect())
            .collect();
        let at_bound: Vec<bool> = self.parameters.iter().map(|p| p.at_bound).collect();
        let warnings: Vec<String> = self.warnings.iter().map(ToString::to_string).collect();
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("parameters", &ByPath(&self.parameters, |p| Some(p.value)))?;
        m.serialize_entry(
            "standard_errors",
            &ByPath(&self.parameters, |p| finite(p.standard_error)),
        )?;
        m.serialize_entry("correlation", &correlation)?;
        m.serialize_entry("singular_values", &self.singular_values)?;
        if let Some(f) = &self.frequencies_only {
            let se: serde_json::Map<String, serde_json::Value> = self
                .parameters
                .iter()
                .zip(&f.standard_errors)
                .map(|(p, e)| (p.path.clone(), serde_json::json!(finite(*e))))
                .collect();
            m.serialize_entry(
                "frequencies_only",
                &serde_json::json!({ "standard_errors": se, "singular_values": f.singular_values }),
            )?;
        }
        m.serialize_entry("minimised", &self.minimised)?;
        m.serialize_entry("pairing", &self.pairing)?;
        m.serialize_entry("pairs", &self.pairs)?;
        m.serialize_entry("rms_error_pct", &self.rms_error_pct)?;
        m.serialize_entry("max_error_pct", &self.max_error_pct)?;
        m.serialize_entry("objective", &self.objective)?;
        m.serialize_entry("at_bound", &at_bound)?;
        m.serialize_entry("converged", &self.converged)?;
        m.serialize_entry("alternatives", &self.alternatives)?;
        m.serialize_entry("warnings", &warnings)?;
        m.serialize_entry("evaluations", &self.evaluations)?;
        m.serialize_entry("starts", &self.starts)?;
        m.serialize_entry("left_out", &self.left_out)?;
        if self.minimised == super::Objective::FrequencyShape {
            m.serialize_entry("shape_weight", &self.shape_weight)?;
            m.serialize_entry("residual_scatter", &self.residual_scatter)?;
            m.serialize_entry("measured_uncertainty", &self.measured_uncertainty)?;
        }
        m.end()
    }
}
