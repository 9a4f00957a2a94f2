use thiserror::Error;

/// Errors of reading and processing recordings. Each names the file and, where it applies, the
/// line, field or channel, what was expected and what was found.
#[derive(Debug, Error)]
pub enum SignalError {
    #[error("{path}: cannot read the file: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: {message}")]
    Format { path: String, message: String },
    #[error("cannot write {path}: {source}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}, line {line}: {message}")]
    Line {
        path: String,
        line: usize,
        message: String,
    },
    #[error("{path}, channel `{channel}`: {message}")]
    Channel {
        path: String,
        channel: String,
        message: String,
    },
    #[error("{0}")]
    Options(String),
    #[error("{path}: {message}")]
    Analysis { path: String, message: String },
}

impl SignalError {
    /// True when the input is at fault (every error but a failed write).
    pub fn is_input_error(&self) -> bool {
        !matches!(self, SignalError::Write { .. })
    }

    pub(crate) fn format(path: &str, message: impl Into<String>) -> SignalError {
        SignalError::Format {
            path: path.to_string(),
            message: message.into(),
        }
    }
    pub(crate) fn line(path: &str, line: usize, message: impl Into<String>) -> SignalError {
        SignalError::Line {
            path: path.to_string(),
            line,
            message: message.into(),
        }
    }
    pub(crate) fn channel(path: &str, channel: &str, message: impl Into<String>) -> SignalError {
        SignalError::Channel {
            path: path.to_string(),
            channel: channel.to_string(),
            message: message.into(),
        }
    }
}
