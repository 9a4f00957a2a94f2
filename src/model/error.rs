use crate::setting::Setting;
use thiserror::Error;

/// Everything that can be wrong with a rotor description or a model computation.
///
/// Input errors name the field by its dotted path (`shaft.sections[2].length`) and say what was
/// expected and what was found.
#[derive(Debug, Error)]
pub enum ModelError {
    /// A rotor file that cannot be read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The rotor file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A rotor file that is not a rotor description (TOML syntax, unknown or missing fields).
    #[error("{path}: {message}")]
    Parse {
        /// The rotor file (or `<rotor>` for text).
        path: String,
        /// The parser's message: line, column and field.
        message: String,
    },
    /// A number of the rotor description out of its range.
    #[error("field `{field}`: expected {expected}, found {found}")]
    Invalid {
        /// Dotted path of the field.
        field: String,
        /// What the field must hold.
        expected: String,
        /// What it holds.
        found: String,
    },
    /// A value given to a computation (not in the rotor file) that is out of range;
    /// `subject` narrows it down (e.g. the parameter a bound belongs to), empty or starting
    /// with a space.
    #[error("{setting}{subject}: expected {expected}, found {found}")]
    BadSetting {
        /// The setting.
        setting: Setting,
        /// What it was given for, if it narrows the setting down.
        subject: String,
        /// What it must be.
        expected: String,
        /// What it was.
        found: String,
    },
    /// A `PATH=VALUE` override whose path names no number of the file, or whose value does
    /// not fit.
    #[error("{} {path}: {message}", Setting::Set)]
    BadSet {
        /// The path as given.
        path: String,
        /// What is wrong with it, and what the file has instead.
        message: String,
    },
    /// A free parameter of an identification that names no number of the rotor file.
    #[error("free parameter {path}: {message}")]
    BadParameter {
        /// The path as given.
        path: String,
        /// What is wrong with it.
        message: String,
    },
    /// A rotor the solvers do not handle (overlapping sleeves).
    #[error("{0}")]
    Unsupported(String),
    /// A computation that failed (not the user's input).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

impl ModelError {
    pub(crate) fn invalid(
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl std::fmt::Display,
    ) -> Self {
        ModelError::Invalid {
            field: field.into(),
            expected: expected.into(),
            found: found.to_string(),
        }
    }

    pub(crate) fn setting(
        setting: Setting,
        subject: impl Into<String>,
        expected: impl Into<String>,
        found: impl std::fmt::Display,
    ) -> Self {
        ModelError::BadSetting {
            setting,
            subject: subject.into(),
            expected: expected.into(),
            found: found.to_string(),
        }
    }

    /// True when the error is the user's input (exit code 2), false for internal failures.
    pub fn is_input_error(&self) -> bool {
        !matches!(self, ModelError::Numerical(_))
    }
}
