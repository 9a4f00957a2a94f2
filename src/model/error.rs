use thiserror::Error;

/// Everything that can be wrong with a rotor description or a model computation.
///
/// Input errors name the field by its dotted path (`shaft.sections[2].length`) and say what was
/// expected and what was found.
#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{path}: cannot read the file: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: {message}")]
    Parse { path: String, message: String },
    #[error("field `{field}`: expected {expected}, found {found}")]
    Invalid {
        field: String,
        expected: String,
        found: String,
    },
    #[error("--set {path}: {message}")]
    BadSet { path: String, message: String },
    /// A free parameter of an identification that names no number of the rotor file.
    #[error("free parameter {path}: {message}")]
    BadParameter { path: String, message: String },
    #[error("{0}")]
    Unsupported(String),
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

    /// True when the error is the user's input (exit code 2), false for internal failures.
    pub fn is_input_error(&self) -> bool {
        !matches!(self, ModelError::Numerical(_))
    }
}
