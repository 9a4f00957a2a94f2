//! Binary UFF datasets 58b (what Simcenter Testlab and pyuff write for large files): the
//! dataset-type line `58b` carries the byte order (1 little, 2 big endian), the floating
//! point format (2 IEEE 754), the number of ASCII header lines that follow (11) and the
//! number of bytes of data; then the 11 header records of a dataset 58, then the ordinates as
//! raw 4- or 8-byte floats (record 7's ordinate data type: 2, 5 single; 4, 6 double), then the
//! closing `-1`.
//!
//! [`split_binary`] turns a file into text the ASCII readers parse, each 58b's data replaced
//! by one line `BINARY k` that points at its decoded values.

use crate::signal::error::SignalError;

/// The line that stands for the `k`-th binary block.
pub(super) const MARK: &str = "BINARY ";

/// The file as text (every 58b's data replaced by `BINARY k`) and the decoded blocks.
///
/// # Errors
/// [`SignalError::Line`] for a 58b header that does not give its sizes, a floating point
/// format other than IEEE, or data shorter than the header says.
pub(super) fn split_binary(
    bytes: &[u8],
    name: &str,
) -> Result<(String, Vec<Vec<f64>>), SignalError> {
    let mut text = String::with_capacity(bytes.len().min(1 << 24));
    let mut blocks = Vec::new();
    let mut pos = 0;
    let mut line_no = 0;
    let mut prev_minus_one = false;
    while pos < bytes.len() {
        let end = bytes[pos..]
            .iter()
            .position(|b| *b == b'\n')
            .map_or(bytes.len(), |p| pos + p + 1);
        let line = String::from_utf8_lossy(&bytes[pos..end]);
        line_no += 1;
        let t = line.trim();
        pos = end;
        if prev_minus_one && t.starts_with("58b") {
            text.push_str(&line);
            let (data, next, lines) = binary_block(bytes, pos, t, name, line_no)?;
            // The 11 header lines as text, then the mark.
            text.push_str(&String::from_utf8_lossy(&bytes[pos..data.0]));
            text.push_str(&format!("{MARK}{}\n", blocks.len()));
            blocks.push(data.1);
            line_no += lines;
            pos = next;
            prev_minus_one = false;
            continue;
        }
        prev_minus_one = t == "-1";
        text.push_str(&line);
    }
    Ok((text, blocks))
}

/// ((offset of the data, values), offset after the data, header lines read).
type Block = ((usize, Vec<f64>), usize, usize);

/// The 58b block whose header lines start at `pos`: ((offset of the data, values), offset
/// after the data, header lines read).
fn binary_block(
    bytes: &[u8],
    pos: usize,
    type_line: &str,
    name: &str,
    line_no: usize,
) -> Result<Block, SignalError> {
    let fields: Vec<i64> = type_line[3..]
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    let [order, format, ascii_lines, n_bytes, ..] = fields[..] else {
        return Err(SignalError::line(name, line_no, format!("dataset 58b: expected the byte order, floating point format, header lines and bytes after `58b`, found `{type_line}`")));
    };
    if format != 2 {
        return Err(SignalError::line(
            name,
            line_no,
            format!("dataset 58b: floating point format {format}; expected 2 (IEEE 754)"),
        ));
    }
    let mut p = pos;
    let mut record7 = String::new();
    for k in 0..ascii_lines.max(0) as usize {
        let end = bytes[p..]
            .iter()
            .position(|b| *b == b'\n')
            .map(|e| p + e + 1)
            .ok_or_else(|| SignalError::line(name, line_no + k, "dataset 58b: truncated header"))?;
        if k == 6 {
            record7 = String::from_utf8_lossy(&bytes[p..end]).into_owned();
        }
        p = end;
    }
    let ord: i64 = record7
        .split_whitespace()
        .next()
        .and_then(|t| t.parse().ok())
        .unwrap_or(0);
    let width = match ord {
        2 | 5 => 4,
        4 | 6 => 8,
        _ => {
            return Err(SignalError::line(
                name,
                line_no + 7,
                format!("dataset 58b, record 7: ordinate data type {ord}; expected 2, 4 (real) or 5, 6 (complex)"),
            ))
        }
    };
    let n = data_bytes(
        bytes,
        p,
        usize::try_from(n_bytes).unwrap_or(0),
        &record7,
        width,
    );
    let data = bytes.get(p..p + n).ok_or_else(|| {
        SignalError::line(
            name,
            line_no + ascii_lines as usize,
            format!(
                "dataset 58b: the header says {n} bytes of data, the file has {} left",
                bytes.len() - p
            ),
        )
    })?;
    let values = decode(data, width, order != 2);
    // The closing `-1` follows the data directly (pyuff) or after a line break (Testlab):
    // resume at the next line start so either is read.
    let mut next = p + n;
    while next < bytes.len() && (bytes[next] == b'\n' || bytes[next] == b'\r') {
        next += 1;
    }
    Ok(((p, values), next, ascii_lines as usize))
}

/// The data's length in bytes: the type line's count, unless record 7's points and spacing
/// give another length that the file's closing `-1` follows and the count's does not. pyuff's
/// writer gives points × 8 for complex ordinates too (half their length), and its reader
/// ignores the count; Testlab's count is right, and kept.
fn data_bytes(bytes: &[u8], p: usize, stated: usize, record7: &str, width: usize) -> usize {
    let ends_there = |n: usize| {
        let Some(rest) = p.checked_add(n).and_then(|e| bytes.get(e..)) else {
            return false;
        };
        let start = rest
            .iter()
            .position(|b| !matches!(b, b' ' | b'\n' | b'\r'))
            .unwrap_or(rest.len());
        rest[start..].starts_with(b"-1")
    };
    if ends_there(stated) {
        return stated;
    }
    let f: Vec<i64> = record7
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    let (Some(&ord), Some(&points), Some(&even)) = (f.first(), f.get(1), f.get(2)) else {
        return stated;
    };
    let per_point = match (matches!(ord, 5 | 6), even == 1) {
        (false, true) => 1,
        (true, true) | (false, false) => 2,
        (true, false) => 3,
    };
    let expected = usize::try_from(points)
        .ok()
        .and_then(|n| n.checked_mul(per_point * width));
    match expected {
        Some(n) if ends_there(n) => n,
        _ => stated,
    }
}

/// The raw floats of a 58b block, `width` 4 or 8 bytes, little or big endian.
fn decode(data: &[u8], width: usize, little: bool) -> Vec<f64> {
    data.chunks_exact(width)
        .map(|c| match (width, little) {
            (4, true) => f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])),
            (4, false) => f64::from(f32::from_be_bytes([c[0], c[1], c[2], c[3]])),
            (_, true) => f64::from_le_bytes(c.try_into().unwrap_or([0; 8])),
            (_, false) => f64::from_be_bytes(c.try_into().unwrap_or([0; 8])),
        })
        .collect()
}
