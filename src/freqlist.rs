//! Lists of reference frequencies (a published table, a measured list): CSV or plain text with
//! one frequency per line or a `frequency_hz` column, or JSON (an array of numbers, or an object
//! with `frequencies_hz`, as `peaks` and `modes` print).

use std::path::Path;

/// A list of frequencies that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum FrequencyListError {
    /// The file cannot be read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The file is not a list of positive frequencies in Hz.
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What is wrong, naming the line or the JSON field.
        message: String,
    },
}

fn fail(path: &Path, message: impl Into<String>) -> FrequencyListError {
    FrequencyListError::Format {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// Reads frequencies in Hz, in file order; each must be positive and finite.
///
/// # Errors
/// [`FrequencyListError`] when the file cannot be read or holds anything but positive,
/// finite frequencies.
pub fn read(path: &Path) -> Result<Vec<f64>, FrequencyListError> {
    let text = std::fs::read_to_string(path).map_err(|e| FrequencyListError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    let trimmed = text.trim_start();
    let values = if trimmed.starts_with('[') || trimmed.starts_with('{') {
        from_json(&text, path)?
    } else {
        from_text(&text, path)?
    };
    if values.is_empty() {
        return Err(fail(path, "no frequencies in the file"));
    }
    for (i, v) in values.iter().enumerate() {
        if !(v.is_finite() && *v > 0.0) {
            return Err(fail(
                path,
                format!(
                    "frequency {}: expected a positive number of Hz, found {v}",
                    i + 1
                ),
            ));
        }
    }
    Ok(values)
}

/// A JSON array of numbers, or an object with a `frequencies_hz` array (as `modes` and
/// `peaks` print).
fn from_json(text: &str, path: &Path) -> Result<Vec<f64>, FrequencyListError> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| fail(path, format!("invalid JSON: {e}")))?;
    let arr = match &v {
        serde_json::Value::Array(a) => a,
        serde_json::Value::Object(o) => o
            .get("frequencies_hz")
            .and_then(|x| x.as_array())
            .ok_or_else(|| {
                fail(
                    path,
                    "expected a JSON array of numbers or an object with a `frequencies_hz` array",
                )
            })?,
        _ => return Err(fail(path, "expected a JSON array or object")),
    };
    arr.iter()
        .enumerate()
        .map(|(i, x)| {
            x.as_f64().ok_or_else(|| {
                fail(
                    path,
                    format!("frequencies_hz[{i}]: expected a number, found {x}"),
                )
            })
        })
        .collect()
}

/// One frequency per line (or the `frequency_hz` column under a header row), `#` comments.
fn from_text(text: &str, path: &Path) -> Result<Vec<f64>, FrequencyListError> {
    let mut column = 0usize;
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|c| !c.is_empty())
            .collect();
        if out.is_empty() && cells.iter().any(|c| c.parse::<f64>().is_err()) {
            // A header row: use the `frequency_hz` (or `frequency`, `f_hz`) column.
            column = cells
                .iter()
                .position(|c| {
                    matches!(
                        c.to_ascii_lowercase().as_str(),
                        "frequency_hz" | "frequency" | "f_hz" | "measured_hz"
                    )
                })
                .ok_or_else(|| {
                    fail(
                        path,
                        format!(
                            "line {}: a header row needs a `frequency_hz` column, found {}",
                            n + 1,
                            cells.join(", ")
                        ),
                    )
                })?;
            continue;
        }
        let cell = cells.get(column).ok_or_else(|| {
            fail(
                path,
                format!(
                    "line {}: expected a value in column {}, found {} columns",
                    n + 1,
                    column + 1,
                    cells.len()
                ),
            )
        })?;
        out.push(cell.parse::<f64>().map_err(|_| {
            fail(
                path,
                format!("line {}: expected a frequency in Hz, found `{cell}`", n + 1),
            )
        })?);
    }
    Ok(out)
}
