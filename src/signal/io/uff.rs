//! Universal File Format dataset 58 (ASCII): measured functions such as FRFs. Each dataset is
//! `-1`, `58`, eleven header records, the data, `-1`. Record 7 gives the ordinate type (2, 4
//! real; 5, 6 complex), the number of points, and even or uneven abscissa spacing. Binary 58b
//! datasets are recognised and refused with a message.

use crate::signal::error::SignalError;
use crate::signal::recording::MeasuredFrf;
use num_complex::Complex64;
use std::path::Path;

pub(crate) fn read(path: &Path, name: &str) -> Result<Vec<MeasuredFrf>, SignalError> {
    let text = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
    let text = String::from_utf8_lossy(&text);
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim() != "-1" {
            i += 1;
            continue;
        }
        let Some(id_line) = lines.get(i + 1) else {
            break;
        };
        let id = id_line.split_whitespace().next().unwrap_or("");
        if id == "58b" {
            return Err(SignalError::line(
                name,
                i + 2,
                "binary UFF dataset 58b is not supported; export the FRFs as ASCII dataset 58",
            ));
        }
        if id != "58" {
            // Skip other datasets to their closing -1.
            let mut j = i + 2;
            while j < lines.len() && lines[j].trim() != "-1" {
                j += 1;
            }
            i = j + 1;
            continue;
        }
        let h = i + 2; // first header record
        let rec = |k: usize| {
            lines
                .get(h + k - 1)
                .copied()
                .ok_or_else(|| SignalError::line(name, h + k, "truncated dataset 58 header"))
        };
        let title = rec(1)?.trim().to_string();
        let r7: Vec<&str> = rec(7)?.split_whitespace().collect();
        let parse = |s: Option<&&str>, what: &str, line: usize| -> Result<f64, SignalError> {
            s.and_then(|v| v.replace(['D', 'd'], "E").parse::<f64>().ok())
                .ok_or_else(|| SignalError::line(name, line, format!("record 7: expected {what}")))
        };
        let ord = parse(r7.first(), "the ordinate data type", h + 6)? as i64;
        let n = parse(r7.get(1), "the number of points", h + 6)? as usize;
        let even = parse(r7.get(2), "the abscissa spacing flag", h + 6)? as i64 == 1;
        let xmin = parse(r7.get(3), "the abscissa minimum", h + 6)?;
        let dx = parse(r7.get(4), "the abscissa increment", h + 6)?;
        let complex = matches!(ord, 5 | 6);
        if !matches!(ord, 2 | 4 | 5 | 6) {
            return Err(SignalError::line(
                name,
                h + 6,
                format!(
                    "record 7: ordinate data type {ord}; expected 2, 4 (real) or 5, 6 (complex)"
                ),
            ));
        }
        let mut values: Vec<f64> = Vec::new();
        let mut j = h + 11;
        while j < lines.len() && lines[j].trim() != "-1" {
            for tok in lines[j].split_whitespace() {
                let v: f64 = tok.replace(['D', 'd'], "E").parse().map_err(|_| {
                    SignalError::line(name, j + 1, format!("expected a number, found `{tok}`"))
                })?;
                values.push(v);
            }
            j += 1;
        }
        let per = usize::from(!even) + if complex { 2 } else { 1 };
        if values.len() < n * per {
            return Err(SignalError::line(
                name,
                j,
                format!(
                    "dataset 58 `{title}`: expected {n} points, found {}",
                    values.len() / per
                ),
            ));
        }
        let mut f = Vec::with_capacity(n);
        let mut v = Vec::with_capacity(n);
        for k in 0..n {
            let row = &values[k * per..(k + 1) * per];
            let (x, rest) = if even {
                (xmin + dx * k as f64, row)
            } else {
                (row[0], &row[1..])
            };
            f.push(x);
            v.push(if complex {
                Complex64::new(rest[0], rest[1])
            } else {
                Complex64::new(rest[0], 0.0)
            });
        }
        out.push(MeasuredFrf {
            name: if title.is_empty() {
                format!("dataset {}", out.len() + 1)
            } else {
                title
            },
            frequencies_hz: f,
            values: v,
        });
        i = j + 1;
    }
    if out.is_empty() {
        return Err(SignalError::format(
            name,
            "no UFF dataset 58 found (expected blocks of `-1`, `58`, …, `-1`)",
        ));
    }
    Ok(out)
}
