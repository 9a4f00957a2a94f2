//! Lists of reference frequencies (a published table, a measured list): CSV or plain text with
//! one frequency per line or a `frequency_hz` column, or JSON (an array of numbers, or an object
//! with `frequencies_hz`, as `peaks` and `modes` print), or a Universal File's datasets 55
//! (modes, as `run`'s test.uff and other modal tools write them).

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
    let bytes = std::fs::read(path).map_err(|e| FrequencyListError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    let text = String::from_utf8_lossy(&bytes);
    let trimmed = text.trim_start();
    let values = if trimmed.starts_with("-1") && trimmed.lines().next().map(str::trim) == Some("-1")
    {
        // A Universal File: its modes' frequencies (datasets 55).
        crate::signal::io::read_uff_modes(path)
            .map_err(|e| fail(path, strip_path(&e.to_string(), path)))?
            .iter()
            .map(|m| m.frequency_hz)
            .collect()
    } else if trimmed.starts_with('[') || trimmed.starts_with('{') {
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

/// `message` without a leading `path: ` (the error adds it again).
fn strip_path(message: &str, path: &Path) -> String {
    let p = format!("{}: ", path.display());
    message.strip_prefix(&p).unwrap_or(message).to_string()
}

/// A JSON array of numbers, or an object with a `frequencies_hz` array (as `modes` and
/// `peaks` print).
fn from_json(text: &str, path: &Path) -> Result<Vec<f64>, FrequencyListError> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| fail(path, format!("invalid JSON: {e}")))?;
    // Measured modes with shapes (a campaign's report.json, or its `modal.shapes`): their
    // frequencies.
    if let Some(modes) = v
        .pointer("/modal/shapes/modes")
        .or_else(|| v.get("locations").and(v.get("modes")))
        .and_then(|m| m.as_array())
    {
        return modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                m.get("frequency_hz")
                    .and_then(|x| x.as_f64())
                    .ok_or_else(|| {
                        fail(path, format!("modes[{i}].frequency_hz: expected a number"))
                    })
            })
            .collect();
    }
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

#[derive(serde::Deserialize)]
struct ShapeLocation {
    body: String,
    x_m: f64,
}

#[derive(serde::Deserialize)]
struct ShapeMode {
    frequency_hz: f64,
    shape: Vec<[f64; 2]>,
}

/// A campaign's `modal.shapes`, as far as an identification needs it.
#[derive(serde::Deserialize)]
struct ShapesJson {
    locations: Vec<ShapeLocation>,
    modes: Vec<ShapeMode>,
}

/// Measured modes with their shapes at points: a campaign's `report.json` (its
/// `modal.shapes`), or that object alone: `{"locations": [{"body": "shaft" | sleeve, "x_m"}],
/// "modes": [{"frequency_hz", "shape": [[re, im], …]}]}`. Frequencies in Hz, ascending as
/// the campaign lists them; one shape component per location.
///
/// # Errors
/// [`FrequencyListError`] naming the field that is missing or wrong.
pub fn read_with_shapes(
    path: &Path,
) -> Result<(Vec<f64>, crate::identify::PointShapes), FrequencyListError> {
    let text = std::fs::read_to_string(path).map_err(|e| FrequencyListError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    if !text.trim_start().starts_with('{') {
        return Err(fail(path, "expected measured shapes (a campaign's report.json, or an object with `locations` and `modes`), found a list of frequencies, which has none"));
    }
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| fail(path, format!("invalid JSON: {e}")))?;
    let (field, object) = match v.pointer("/modal/shapes") {
        Some(s) => ("modal.shapes", s.clone()),
        None if v.get("locations").is_some() => ("the object", v),
        None => {
            let why = v
                .pointer("/modal/no_shapes_because")
                .and_then(|x| x.as_str());
            return Err(fail(
                path,
                match why {
                    Some(w) => format!("expected measured shapes (`modal.shapes`), found none: {w}"),
                    None => "expected measured shapes: a campaign's report.json (`modal.shapes`) or an object with `locations` and `modes`".into(),
                },
            ));
        }
    };
    let s: ShapesJson =
        serde_json::from_value(object).map_err(|e| fail(path, format!("{field}: {e}")))?;
    point_shapes(&s, field, path)
}

/// The frequencies and shapes of `s`, each checked.
fn point_shapes(
    s: &ShapesJson,
    field: &str,
    path: &Path,
) -> Result<(Vec<f64>, crate::identify::PointShapes), FrequencyListError> {
    let points: Vec<crate::model::RotorPoint> = s
        .locations
        .iter()
        .map(|l| match l.body.as_str() {
            "shaft" => crate::model::RotorPoint::shaft(l.x_m),
            name => crate::model::RotorPoint::sleeve(name, l.x_m),
        })
        .collect();
    let mut freqs = Vec::with_capacity(s.modes.len());
    let mut shapes = Vec::with_capacity(s.modes.len());
    for (i, m) in s.modes.iter().enumerate() {
        if !(m.frequency_hz.is_finite() && m.frequency_hz > 0.0) {
            return Err(fail(
                path,
                format!(
                    "{field}.modes[{i}].frequency_hz: expected a positive number of Hz, found {}",
                    m.frequency_hz
                ),
            ));
        }
        if m.shape.len() != points.len() || m.shape.iter().flatten().any(|x| !x.is_finite()) {
            return Err(fail(
                path,
                format!(
                    "{field}.modes[{i}].shape: expected {} finite [re, im] pairs (one per location), found {}",
                    points.len(),
                    m.shape.len()
                ),
            ));
        }
        freqs.push(m.frequency_hz);
        shapes.push(
            m.shape
                .iter()
                .map(|c| num_complex::Complex64::new(c[0], c[1]))
                .collect(),
        );
    }
    if freqs.is_empty() {
        return Err(fail(
            path,
            format!("{field}.modes: expected at least one mode, found none"),
        ));
    }
    Ok((freqs, crate::identify::PointShapes { points, shapes }))
}
