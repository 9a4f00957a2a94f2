//! Delimited text: CSV, TSV, semicolon or whitespace separated, `#` comment lines, one header
//! row of channel names (units may follow in brackets: `force [N]`, `time (s)`), an optional
//! time column that gives the sample rate.
//!
//! The header and the dialect are read with the `csv` crate; the numeric body, which is nearly
//! all of a recording, is split by hand and parsed with `fast-float2` on every core.

use super::{rate_from_time, RawRecording, ReadOptions};
use crate::signal::error::SignalError;
use crate::signal::recording::{Channel, Role};
use std::io::Read;
use std::path::Path;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Delim {
    Byte(u8),
    Whitespace,
}

fn detect(line: &str) -> Delim {
    for d in [b'\t', b';', b','] {
        if line.as_bytes().contains(&d) {
            return Delim::Byte(d);
        }
    }
    Delim::Whitespace
}

/// The cells of one line, without allocation.
struct Cells<'a> {
    rest: &'a [u8],
    delim: Delim,
    done: bool,
}

impl<'a> Iterator for Cells<'a> {
    type Item = &'a [u8];
    fn next(&mut self) -> Option<&'a [u8]> {
        if self.done {
            return None;
        }
        match self.delim {
            Delim::Byte(b) => match self.rest.iter().position(|c| *c == b) {
                Some(p) => {
                    let cell = &self.rest[..p];
                    self.rest = &self.rest[p + 1..];
                    Some(trim(cell))
                }
                None => {
                    self.done = true;
                    Some(trim(self.rest))
                }
            },
            Delim::Whitespace => {
                let start = self.rest.iter().position(|c| !c.is_ascii_whitespace())?;
                let r = &self.rest[start..];
                let end = r
                    .iter()
                    .position(|c| c.is_ascii_whitespace())
                    .unwrap_or(r.len());
                self.rest = &r[end..];
                Some(&r[..end])
            }
        }
    }
}

fn split(line: &[u8], delim: Delim) -> Cells<'_> {
    Cells {
        rest: line,
        delim,
        done: false,
    }
}

fn trim(s: &[u8]) -> &[u8] {
    let start = s
        .iter()
        .position(|c| !c.is_ascii_whitespace())
        .unwrap_or(s.len());
    let end = s
        .iter()
        .rposition(|c| !c.is_ascii_whitespace())
        .map_or(start, |e| e + 1);
    &s[start..end.max(start)]
}

/// Name and unit of a header cell: `force [N]`, `time (s)`, `acc_g`.
fn name_unit(cell: &str) -> (String, String) {
    let cell = cell.trim().trim_matches('"').trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(a), Some(b)) = (cell.find(open), cell.rfind(close)) {
            if b > a {
                return (
                    cell[..a].trim().to_string(),
                    cell[a + 1..b].trim().to_string(),
                );
            }
        }
    }
    (cell.to_string(), String::new())
}

/// The factor to seconds if `name`/`unit` mark a time column.
fn time_factor(name: &str, unit: &str) -> Option<f64> {
    let n = name.to_ascii_lowercase();
    let u = unit.to_ascii_lowercase();
    let base = ["time", "t", "x_value", "seconds", "sec"];
    let (stem, suffix) = match n.rsplit_once('_') {
        Some((a, b)) if ["s", "ms", "us"].contains(&b) => (a.to_string(), b.to_string()),
        _ => (n.clone(), String::new()),
    };
    if !base.contains(&stem.as_str()) {
        return None;
    }
    match (suffix.as_str(), u.as_str()) {
        ("ms", _) | (_, "ms") => Some(1e-3),
        ("us", _) | (_, "us") | (_, "µs") => Some(1e-6),
        _ => Some(1.0),
    }
}

/// Bytes read and parsed at a time: memory stays at the decoded samples plus two blocks.
const BLOCK: usize = 16 << 20;

fn io_err(name: &str, e: std::io::Error) -> SignalError {
    SignalError::Io {
        path: name.to_string(),
        source: e,
    }
}

/// Fills `buf` from `r` as far as the data go; returns the count.
fn read_full(r: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

pub(crate) fn read(path: &Path, name: &str, o: &ReadOptions) -> Result<RawRecording, SignalError> {
    let mut file = std::fs::File::open(path).map_err(|e| io_err(name, e))?;
    let size = file.metadata().map_err(|e| io_err(name, e))?.len() as usize;
    // The header comes from the first megabyte; the body is streamed in blocks.
    let mut head = vec![0u8; size.min(1 << 20)];
    read_full(&mut file, &mut head).map_err(|e| io_err(name, e))?;
    if head.contains(&0) {
        return Err(SignalError::format(
            name,
            "the file holds binary data (NUL bytes), not delimited text",
        ));
    }
    let text = match std::str::from_utf8(&head) {
        Ok(t) => t,
        // A character cut by the end of the head buffer is fine.
        Err(e) if e.error_len().is_none() => {
            std::str::from_utf8(&head[..e.valid_up_to()]).unwrap_or_default()
        }
        Err(e) => {
            return Err(SignalError::format(
                name,
                format!(
                    "not UTF-8 text (byte {}): expected delimited text",
                    e.valid_up_to()
                ),
            ))
        }
    };
    // First line that is not blank or a comment: the header (or the first data row).
    let mut offset = 0;
    let mut line_no = 0;
    let mut header: Option<(usize, &str)> = None;
    for line in text.split_inclusive('\n') {
        line_no += 1;
        let l = line.trim();
        if !l.is_empty() && !l.starts_with('#') {
            header = Some((line_no, l));
            break;
        }
        offset += line.len();
    }
    let (header_line, first) =
        header.ok_or_else(|| SignalError::format(name, "no data: only blank or comment lines"))?;
    if size > head.len() && !text[offset..].contains('\n') {
        return Err(SignalError::line(name, header_line, "the first line is longer than 1 MB; a recording's header row names its channels (this looks like far too many columns, or no line breaks)"));
    }
    let delim = detect(first);
    let cells: Vec<String> = match delim {
        Delim::Byte(b) => {
            let mut r = csv::ReaderBuilder::new()
                .delimiter(b)
                .has_headers(false)
                .flexible(true)
                .from_reader(first.as_bytes());
            let rec = r
                .records()
                .next()
                .transpose()
                .map_err(|e| {
                    SignalError::line(name, header_line, format!("cannot read the header: {e}"))
                })?
                .unwrap_or_default();
            rec.iter().map(str::to_string).collect()
        }
        Delim::Whitespace => first.split_whitespace().map(str::to_string).collect(),
    };
    let numeric = cells
        .iter()
        .all(|c| fast_float2::parse::<f64, _>(c.trim()).is_ok());
    let (names, units, body_start, first_data_line): (Vec<String>, Vec<String>, usize, usize) =
        if numeric {
            let n = cells.len();
            (
                (0..n).map(|i| format!("ch{i}")).collect(),
                vec![String::new(); n],
                offset,
                header_line,
            )
        } else {
            let (mut names, mut units) = (Vec::new(), Vec::new());
            for (i, c) in cells.iter().enumerate() {
                let (n, u) = name_unit(c);
                if n.is_empty() {
                    return Err(SignalError::line(
                        name,
                        header_line,
                        format!(
                            "header column {} has no name; expected a channel name in every column",
                            i + 1
                        ),
                    ));
                }
                if let Some(j) = names
                    .iter()
                    .position(|m: &String| m.eq_ignore_ascii_case(&n))
                {
                    return Err(SignalError::line(
                        name,
                        header_line,
                        format!(
                            "duplicate channel name `{n}` in columns {} and {}",
                            j + 1,
                            i + 1
                        ),
                    ));
                }
                names.push(n);
                units.push(u);
            }
            let after = offset
                + text[offset..]
                    .find('\n')
                    .map_or(text.len() - offset, |p| p + 1);
            (names, units, after, header_line + 1)
        };
    let ncol = names.len();
    let columns = stream_body(
        &mut file,
        body_start,
        size,
        delim,
        ncol,
        first_data_line,
        name,
        &names,
    )?;
    if columns[0].is_empty() {
        return Err(SignalError::format(name, "a header but no data rows"));
    }
    let time = names
        .iter()
        .zip(&units)
        .position(|(n, u)| time_factor(n, u).is_some());
    let mut notes = Vec::new();
    let rate = match (time, o.sample_rate_hz) {
        (Some(t), given) => {
            let f = time_factor(&names[t], &units[t]).unwrap_or(1.0);
            let ts: Vec<f64> = columns[t].iter().map(|x| x * f).collect();
            let r = rate_from_time(&ts, name, &format!("time column `{}`", names[t]))?;
            if let Some(g) = given {
                if ((g - r) / r).abs() > 1e-3 {
                    notes.push(format!("--sample-rate {g} Hz overrides the time column's {r:.6} Hz"));
                    g
                } else {
                    r
                }
            } else {
                r
            }
        }
        (None, Some(g)) => g,
        (None, None) => {
            return Err(SignalError::format(name, format!("no time column (one named time, t or time_s) and no --sample-rate; the columns are {}", names.join(", "))))
        }
    };
    let channels = names
        .into_iter()
        .zip(units)
        .zip(columns)
        .map(|((n, u), c)| Channel {
            name: n,
            unit: u,
            role: Role::Ignored,
            samples: c,
            full_scale: None,
        })
        .collect();
    Ok(RawRecording {
        source: name.to_string(),
        sample_rate_hz: rate,
        channels,
        named: !numeric,
        time,
        notes,
    })
}

/// Reads the body from `start` in blocks cut at line ends and parses each block.
#[allow(clippy::too_many_arguments)]
fn stream_body(
    file: &mut std::fs::File,
    start: usize,
    size: usize,
    delim: Delim,
    ncol: usize,
    first_line: usize,
    path: &str,
    names: &[String],
) -> Result<Vec<Vec<f64>>, SignalError> {
    use std::io::{Seek, SeekFrom};
    file.seek(SeekFrom::Start(start as u64))
        .map_err(|e| io_err(path, e))?;
    let mut buf = vec![0u8; BLOCK.min(size.saturating_sub(start).max(1))];
    let mut carry: Vec<u8> = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); ncol];
    let mut line = first_line;
    loop {
        let n = read_full(file, &mut buf).map_err(|e| io_err(path, e))?;
        let mut block = std::mem::take(&mut carry);
        block.extend_from_slice(&buf[..n]);
        if block.is_empty() {
            break;
        }
        let end = if n == 0 {
            block.len()
        } else {
            match block.iter().rposition(|b| *b == b'\n') {
                Some(p) => p + 1,
                None => {
                    carry = block;
                    continue;
                }
            }
        };
        if block[..end].contains(&0) {
            return Err(SignalError::format(
                path,
                "the file holds binary data (NUL bytes), not delimited text",
            ));
        }
        let cols = parse_body(&block[..end], delim, ncol, line, path, names)?;
        if columns[0].is_empty() && !cols[0].is_empty() {
            // Reserve once from the bytes per row of the first block.
            let rows = (size - start) / (end / cols[0].len().max(1)).max(1) + 16;
            columns.iter_mut().for_each(|c| c.reserve(rows));
        }
        for (c, v) in columns.iter_mut().zip(cols) {
            c.extend(v);
        }
        line += block[..end].iter().filter(|b| **b == b'\n').count();
        carry = block[end..].to_vec();
        if n == 0 {
            break;
        }
    }
    Ok(columns)
}

/// Parses the numeric rows, in parallel chunks split at line boundaries.
fn parse_body(
    body: &[u8],
    delim: Delim,
    ncol: usize,
    first_line: usize,
    path: &str,
    names: &[String],
) -> Result<Vec<Vec<f64>>, SignalError> {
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
    let results: Vec<Result<Vec<Vec<f64>>, (usize, String)>> = std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|c| s.spawn(move || parse_chunk(c, delim, ncol, names)))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err((0, "parser thread failed".into())))
            })
            .collect()
    });
    let mut out: Vec<Vec<f64>> = vec![Vec::with_capacity(body.len() / (ncol * 8).max(1)); ncol];
    let mut lines_before = 0;
    for (k, r) in results.into_iter().enumerate() {
        match r {
            Ok(cols) => {
                for (o, c) in out.iter_mut().zip(cols) {
                    o.extend(c);
                }
            }
            Err((line_in_chunk, msg)) => {
                for c in &chunks[..k] {
                    lines_before += c.iter().filter(|b| **b == b'\n').count();
                }
                return Err(SignalError::line(
                    path,
                    first_line + lines_before + line_in_chunk,
                    msg,
                ));
            }
        }
    }
    Ok(out)
}

fn parse_chunk(
    chunk: &[u8],
    delim: Delim,
    ncol: usize,
    names: &[String],
) -> Result<Vec<Vec<f64>>, (usize, String)> {
    let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(chunk.len() / (ncol * 10).max(1)); ncol];
    for (i, raw) in chunk.split(|b| *b == b'\n').enumerate() {
        let line = raw.strip_suffix(b"\r").unwrap_or(raw);
        let t = trim(line);
        if t.is_empty() || t[0] == b'#' {
            continue;
        }
        let mut k = 0;
        for cell in split(line, delim) {
            if k >= ncol {
                let n = split(line, delim).count();
                return Err((
                    i,
                    format!("expected {ncol} values like the header, found {n}"),
                ));
            }
            let v: f64 = fast_float2::parse(cell).map_err(|_| {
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
    Ok(cols)
}
