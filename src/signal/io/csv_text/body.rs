//! The numeric body of delimited text: streamed in blocks cut at line ends, each block split
//! by hand and parsed with `fast-float2` on every core.

use super::cells::{parse_cell, CellRules};
use super::{io_err, read_full, split, trim, Delim, BLOCK};
use crate::signal::error::SignalError;

/// Reads the body from `start` in blocks cut at line ends and parses each block.
#[allow(clippy::too_many_arguments)]
pub(super) fn stream_body(
    file: &mut std::fs::File,
    start: usize,
    size: usize,
    (delim, rules): (Delim, CellRules),
    ncol: usize,
    first_line: usize,
    path: &str,
    names: &[String],
) -> Result<Vec<Vec<f64>>, SignalError> {
    use std::io::{Seek, SeekFrom};
    file.seek(SeekFrom::Start(start as u64))
        .map_err(|e| io_err(path, e))?;
    let read_len = BLOCK.min(size.saturating_sub(start).max(1));
    // The block holds the unfinished last line of the previous read, then the new bytes: read
    // in place, so no byte is copied but that tail.
    let mut block: Vec<u8> = Vec::with_capacity(read_len + 4096);
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); ncol];
    let mut line = first_line;
    loop {
        let keep = block.len();
        block.resize(keep + read_len, 0);
        let n = read_full(file, &mut block[keep..]).map_err(|e| io_err(path, e))?;
        block.truncate(keep + n);
        if block.is_empty() {
            break;
        }
        let end = if n == 0 {
            block.len()
        } else {
            match block.iter().rposition(|b| *b == b'\n') {
                Some(p) => p + 1,
                None => continue,
            }
        };
        if block[..end].contains(&0) {
            return Err(SignalError::format(
                path,
                "the file holds binary data (NUL bytes), not delimited text",
            ));
        }
        if columns[0].capacity() == 0 {
            // Reserve once, from the bytes per row of the first block.
            let rows_here = block[..end]
                .iter()
                .take(1 << 16)
                .filter(|b| **b == b'\n')
                .count();
            let per_row = (end.min(1 << 16) / rows_here.max(1)).max(1);
            let rows = (size - start) / per_row + 16;
            columns.iter_mut().for_each(|c| c.reserve(rows));
        }
        line += parse_body(
            &block[..end],
            (delim, rules),
            ncol,
            line,
            path,
            names,
            &mut columns,
        )?;
        block.drain(..end);
        if n == 0 {
            break;
        }
    }
    Ok(columns)
}

/// Parses the numeric rows and appends them to `out`, in parallel chunks split at line
/// boundaries (the first chunk straight into `out`); returns the number of lines.
pub(super) fn parse_body(
    body: &[u8],
    (delim, rules): (Delim, CellRules),
    ncol: usize,
    first_line: usize,
    path: &str,
    names: &[String],
    out: &mut [Vec<f64>],
) -> Result<usize, SignalError> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(8);
    let threads = if body.len() < (1 << 20) { 1 } else { threads };
    let mut bounds = vec![0];
    for k in 1..threads {
        let mut p = body.len() * k / threads;
        while p < body.len() && body[p] != b'\n' {
            p += 1;
        }
        bounds.push((p + 1).min(body.len()));
    }
    bounds.push(body.len());
    let chunks: Vec<&[u8]> = bounds.windows(2).map(|w| &body[w[0]..w[1]]).collect();
    let (first, rest) = chunks.split_first().expect("at least one chunk");
    let (head, tail) = std::thread::scope(|s| {
        let handles: Vec<_> = rest
            .iter()
            .map(|c| {
                s.spawn(move || {
                    let mut cols: Vec<Vec<f64>> =
                        vec![Vec::with_capacity(c.len() / (ncol * 10).max(1)); ncol];
                    parse_chunk_into(c, (delim, rules), ncol, names, &mut cols).map(|n| (n, cols))
                })
            })
            .collect();
        let head = parse_chunk_into(first, (delim, rules), ncol, names, out);
        let tail: Vec<_> = handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err((0, "parser thread failed".into())))
            })
            .collect();
        (head, tail)
    });
    let at = |k: usize, line_in_chunk: usize, msg: String| {
        let before: usize = chunks[..k]
            .iter()
            .map(|c| c.iter().filter(|b| **b == b'\n').count())
            .sum();
        SignalError::line(path, first_line + before + line_in_chunk, msg)
    };
    let mut lines = head.map_err(|(i, m)| at(0, i, m))?;
    for (k, r) in tail.into_iter().enumerate() {
        let (n, cols) = r.map_err(|(i, m)| at(k + 1, i, m))?;
        for (o, c) in out.iter_mut().zip(cols) {
            o.extend(c);
        }
        lines += n;
    }
    Ok(lines)
}

/// Appends the rows of `chunk` to `cols` and returns its number of lines: the one-pass parser,
/// and where it gives up, the careful one that names the line and the problem.
fn parse_chunk_into(
    chunk: &[u8],
    (delim, rules): (Delim, CellRules),
    ncol: usize,
    names: &[String],
    cols: &mut [Vec<f64>],
) -> Result<usize, (usize, String)> {
    if let Delim::Byte(d) = delim {
        let lens: Vec<usize> = cols.iter().map(Vec::len).collect();
        if let Some(lines) = parse_chunk_fast(chunk, d, cols) {
            return Ok(lines);
        }
        for (c, l) in cols.iter_mut().zip(lens) {
            c.truncate(l);
        }
    }
    parse_chunk(chunk, (delim, rules), ncol, names, cols)?;
    Ok(chunk.iter().filter(|b| **b == b'\n').count())
}

/// The common case in one pass: a byte delimiter, every line `cols.len()` finite numbers
/// (blanks around them allowed), blank and `#` lines skipped; returns the number of lines.
/// `None` at the first anything-else (values already appended are the caller's to drop).
/// Scanning for the delimiter and then parsing each cell read every byte twice; parsing each
/// number in place and stepping over the delimiter after it reads it once.
pub(super) fn parse_chunk_fast(chunk: &[u8], d: u8, cols: &mut [Vec<f64>]) -> Option<usize> {
    let ncol = cols.len();
    let n = chunk.len();
    let blank = |c: u8| c == b' ' || (c == b'\t' && d != b'\t');
    let mut p = 0;
    let mut lines = 0;
    while p < n {
        match chunk[p] {
            b'\n' => {
                p += 1;
                lines += 1;
                continue;
            }
            b'\r' if chunk.get(p + 1) == Some(&b'\n') => {
                p += 2;
                lines += 1;
                continue;
            }
            b'#' => {
                match chunk[p..].iter().position(|c| *c == b'\n') {
                    Some(e) => {
                        p += e + 1;
                        lines += 1;
                    }
                    None => p = n,
                }
                continue;
            }
            _ => {}
        }
        for (k, col) in cols.iter_mut().enumerate() {
            while p < n && blank(chunk[p]) {
                p += 1;
            }
            let (v, used) = fast_float2::parse_partial::<f64, _>(&chunk[p..]).ok()?;
            if used == 0 || !v.is_finite() {
                return None;
            }
            col.push(v);
            p += used;
            while p < n && blank(chunk[p]) {
                p += 1;
            }
            if k + 1 < ncol {
                if p < n && chunk[p] == d {
                    p += 1;
                } else {
                    return None;
                }
            }
        }
        // An empty last field after a trailing delimiter.
        if p < n && chunk[p] == d {
            p += 1;
            while p < n && blank(chunk[p]) {
                p += 1;
            }
        }
        if p < n && chunk[p] == b'\r' {
            p += 1;
        }
        if p < n {
            if chunk[p] != b'\n' {
                return None;
            }
            p += 1;
            lines += 1;
        }
    }
    Some(lines)
}

pub(super) fn parse_chunk(
    chunk: &[u8],
    (delim, rules): (Delim, CellRules),
    ncol: usize,
    names: &[String],
    cols: &mut [Vec<f64>],
) -> Result<(), (usize, String)> {
    for (i, raw) in chunk.split(|b| *b == b'\n').enumerate() {
        let line = raw.strip_suffix(b"\r").unwrap_or(raw);
        let t = trim(line);
        if t.is_empty() || t[0] == b'#' {
            continue;
        }
        let mut k = 0;
        let count = split(line, delim).count();
        let trailing = count == ncol + 1 && split(line, delim).last().is_some_and(|c| c.is_empty());
        for cell in split(line, delim).take(if trailing { ncol } else { usize::MAX }) {
            if k >= ncol {
                let n = split(line, delim).count();
                return Err((
                    i,
                    format!("expected {ncol} values like the header, found {n}"),
                ));
            }
            let v: f64 = parse_cell(cell, rules).ok_or_else(|| {
                (
                    i,
                    format!(
                        "column `{}`: expected a number, found `{}`",
                        names[k],
                        String::from_utf8_lossy(cell)
                    ),
                )
            })?;
            if !v.is_finite() {
                return Err((
                    i,
                    format!(
                        "column `{}`: {} is not a finite number",
                        names[k],
                        String::from_utf8_lossy(cell)
                    ),
                ));
            }
            cols[k].push(v);
            k += 1;
        }
        if k != ncol {
            return Err((
                i,
                format!("expected {ncol} values like the header, found {k}"),
            ));
        }
    }
    Ok(())
}
