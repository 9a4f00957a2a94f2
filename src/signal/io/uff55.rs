//! Universal File Format dataset 55 (ASCII): data at nodes, read here for mode shapes. Records
//! 1–5 are ID lines; record 6 gives the model type, the analysis type (2 normal mode, 3
//! complex eigenvalue), the data characteristic, the specific data type, the data type (2, 4
//! real; 5, 6 complex) and the number of values per node; records 7 and 8 the mode's integers
//! (its number fourth) and reals (normal mode: frequency Hz, modal mass, viscous damping ratio,
//! hysteretic damping; complex eigenvalue: Re λ, Im λ in rad/s, modal A and B); then a node
//! number and its values for each node, to the closing `-1`.

use super::uff::{fortran_number, read_text};
use crate::signal::error::SignalError;
use num_complex::Complex64;
use std::path::Path;

/// One mode of a dataset 55.
#[derive(Debug, Clone, PartialEq)]
pub struct UffMode {
    /// Its mode number (record 7).
    pub number: i64,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Viscous damping ratio (0 where the dataset gives none).
    pub damping_ratio: f64,
    /// Per node: its number and its values (one per direction; real data have Im 0).
    pub nodes: Vec<Node>,
}

/// A node's number and its values.
pub type Node = (i64, Vec<Complex64>);

fn numbers(line: &str, name: &str, at: usize) -> Result<Vec<f64>, SignalError> {
    line.split_whitespace()
        .map(|t| {
            fortran_number(t).ok_or_else(|| {
                SignalError::line(name, at + 1, format!("expected a number, found `{t}`"))
            })
        })
        .collect()
}

/// The modes of every ASCII dataset 55 of a UFF file (other datasets are skipped).
///
/// # Errors
/// [`SignalError`] naming the file and line: an unreadable file, a truncated dataset, an
/// analysis type other than normal modes (2) or complex eigenvalues (3), no dataset 55.
pub fn read_uff_modes(path: &Path) -> Result<Vec<UffMode>, SignalError> {
    let name = path.display().to_string();
    let (text, _) = read_text(path, &name)?;
    let lines: Vec<&str> = text.lines().collect();
    let mut modes = Vec::new();
    let mut i = 0;
    while i + 1 < lines.len() {
        if lines[i].trim() == "-1" && lines[i + 1].trim() == "55" {
            let (m, end) = dataset55(&lines, i + 2, &name)?;
            modes.push(m);
            i = end + 1;
        } else {
            i += 1;
        }
    }
    if modes.is_empty() {
        return Err(SignalError::format(
            &name,
            "no UFF dataset 55 found (expected blocks of `-1`, `55`, …, `-1`)",
        ));
    }
    Ok(modes)
}

/// The dataset 55 whose record 1 is `lines[h]`, and the index of its closing `-1`.
fn dataset55(lines: &[&str], h: usize, name: &str) -> Result<(UffMode, usize), SignalError> {
    let rec = |k: usize| {
        lines
            .get(h + k - 1)
            .copied()
            .ok_or_else(|| SignalError::line(name, h + k, "truncated dataset 55 header"))
    };
    let r6 = numbers(rec(6)?, name, h + 5)?;
    let r7 = numbers(rec(7)?, name, h + 6)?;
    let r8 = numbers(rec(8)?, name, h + 7)?;
    if r6.len() < 6 || r7.len() < 4 {
        return Err(SignalError::line(
            name,
            h + 6,
            "dataset 55: expected six integers in record 6 and four in record 7",
        ));
    }
    let (analysis, data_type, per_node) = (r6[1] as i64, r6[4] as i64, r6[5] as usize);
    let complex = matches!(data_type, 5 | 6);
    let (frequency_hz, damping_ratio) = match (analysis, r8.as_slice()) {
        (2, [f, _, z, ..]) => (*f, *z),
        (3, [re, im, ..]) => {
            let w = re.hypot(*im);
            (w / (2.0 * std::f64::consts::PI), -re / w)
        }
        _ => {
            return Err(SignalError::line(
                name,
                h + 5,
                format!("dataset 55: analysis type {analysis}; expected normal modes (2) or complex eigenvalues (3) with their frequency in record 8"),
            ))
        }
    };
    let (nodes, j) = node_values(lines, h + 8, per_node, complex, name)?;
    Ok((
        UffMode {
            number: r7[3] as i64,
            frequency_hz,
            damping_ratio,
            nodes,
        },
        j,
    ))
}

/// The node blocks of a dataset 55 from `lines[from]` to its closing `-1`: each a node number
/// and `per_node` values (pairs where `complex`); the nodes and the index of the `-1`.
fn node_values(
    lines: &[&str],
    from: usize,
    per_node: usize,
    complex: bool,
    name: &str,
) -> Result<(Vec<Node>, usize), SignalError> {
    let mut nodes = Vec::new();
    let mut j = from;
    let width = per_node * if complex { 2 } else { 1 };
    while j < lines.len() && lines[j].trim() != "-1" {
        let node = numbers(lines[j], name, j)?;
        let mut values = Vec::with_capacity(width);
        j += 1;
        while values.len() < width {
            let row = lines.get(j).filter(|l| l.trim() != "-1").ok_or_else(|| {
                SignalError::line(
                    name,
                    j + 1,
                    format!(
                        "dataset 55: node {:?} has fewer than {width} values",
                        node.first()
                    ),
                )
            })?;
            values.extend(numbers(row, name, j)?);
            j += 1;
        }
        if values.len() != width {
            return Err(SignalError::line(
                name,
                j,
                format!(
                    "dataset 55: node {:?} has {} values; record 6 says {width}",
                    node.first(),
                    values.len()
                ),
            ));
        }
        let v: Vec<Complex64> = if complex {
            values
                .chunks(2)
                .map(|c| Complex64::new(c[0], c[1]))
                .collect()
        } else {
            values.iter().map(|x| Complex64::new(*x, 0.0)).collect()
        };
        nodes.push((node.first().copied().unwrap_or(0.0) as i64, v));
    }
    Ok((nodes, j))
}
