use thiserror::Error;

/// Errors of order tracking: an unusable tachometer, options that do not fit the recording.
/// All are the input's fault (exit code 2).
#[derive(Debug, Error)]
pub enum OrderError {
    /// The tachometer channel gives no usable speed profile.
    #[error("tachometer channel `{channel}`: unusable: {message}")]
    Tachometer {
        /// The channel.
        channel: String,
        /// What was expected and what was found.
        message: String,
    },
    /// An option out of range or not fitting the recording.
    #[error("{field}: expected {expected}, found {found}")]
    Invalid {
        /// The option or field.
        field: String,
        /// What is allowed.
        expected: String,
        /// What was given.
        found: String,
    },
}

impl OrderError {
    pub(crate) fn tach(channel: &str, message: impl Into<String>) -> OrderError {
        OrderError::Tachometer {
            channel: channel.to_string(),
            message: message.into(),
        }
    }

    pub(crate) fn invalid(
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl std::fmt::Display,
    ) -> OrderError {
        OrderError::Invalid {
            field: field.into(),
            expected: expected.into(),
            found: found.to_string(),
        }
    }
}
