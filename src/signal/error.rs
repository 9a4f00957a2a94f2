use thiserror::Error;

/// Errors of reading and processing recordings. Each names the file and, where it applies, the
/// line, field or channel, what was expected and what was found.
#[derive(Debug, Error)]
pub enum SignalError {
    /// The file cannot be read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The recording.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The file is not what its extension says, or its header is wrong.
    #[error("{path}: {message}")]
    Format {
        /// The recording.
        path: String,
        /// What was expected and found.
        message: String,
    },
    /// A recording that cannot be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A line of a text file that cannot be read.
    #[error("{path}, line {line}: {message}")]
    Line {
        /// The recording.
        path: String,
        /// 1-based line number.
        line: usize,
        /// What was expected and found.
        message: String,
    },
    /// A channel that is missing or unusable.
    #[error("{path}, channel `{channel}`: {message}")]
    Channel {
        /// The recording.
        path: String,
        /// The channel as named or selected.
        channel: String,
        /// What is wrong with it.
        message: String,
    },
    /// Options that contradict each other or the file.
    #[error("{0}")]
    Options(String),
    /// A recording that reads but cannot be analysed (no hit, too short).
    #[error("{path}: {message}")]
    Analysis {
        /// The recording.
        path: String,
        /// Why.
        message: String,
    },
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
