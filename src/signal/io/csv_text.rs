//! Delimited text: CSV, TSV, semicolon or whitespace separated, `#` comment lines, one header
//! row of channel names (units may follow in brackets: `force [N]`, `time (s)`), an optional
//! time column that gives the sample rate.
//!
//! The header and the dialect are read with the `csv` crate; the numeric body, which is nearly
//! all of a recording, is split by hand and parsed with `fast-float2` on every core.

use super::{rate_from_time, RawRecording, ReadOptions};
use crate::setting::Setting;
use crate::signal::error::SignalError;
use crate::signal::recording::Channel;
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

/// Whether a line is a row of numbers (an empty last field after a trailing delimiter
/// allowed).
fn numeric_line(line: &str) -> bool {
    let cells: Vec<&str> = match detect(line) {
        Delim::Byte(b) => line.split(b as char).collect(),
        Delim::Whitespace => line.split_whitespace().collect(),
    };
    let n = cells.len();
    let cells = if n > 1 && cells[n - 1].trim().is_empty() {
        &cells[..n - 1]
    } else {
        &cells[..]
    };
    !cells.is_empty()
        && cells
            .iter()
            .all(|c| fast_float2::parse::<f64, _>(c.trim()).is_ok())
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
    // The header is the last line that is not numbers before the first line that is: DAQ
    // exports (Dewesoft, Testlab, NI) put metadata lines above it without a `#`. Without a
    // numeric line in the first megabyte, the first line that is not blank or a comment.
    let mut offset = 0;
    let mut line_no = 0;
    let mut first_text: Option<(usize, &str, usize)> = None;
    let mut last_text: Option<(usize, &str, usize)> = None;
    let mut skipped = 0usize;
    let mut data: Option<(usize, &str, usize)> = None;
    for line in text.split_inclusive('\n') {
        line_no += 1;
        let l = line.trim();
        if !l.is_empty() && !l.starts_with('#') {
            if numeric_line(l) {
                data = Some((line_no, l, offset));
                break;
            }
            if first_text.is_none() {
                first_text = Some((line_no, l, offset));
            }
            if last_text.is_some() {
                skipped += 1;
            }
            last_text = Some((line_no, l, offset));
        }
        offset += line.len();
    }
    let chosen = match (data, last_text) {
        (Some(_), Some(h)) => Some(h),
        (Some(d), None) => Some(d),
        (None, _) => {
            skipped = 0;
            first_text
        }
    };
    let (header_line, first, header_offset) =
        chosen.ok_or_else(|| SignalError::format(name, "no data: only blank or comment lines"))?;
    let mut notes = Vec::new();
    if skipped > 0 {
        notes.push(format!(
            "skipped {skipped} line(s) of metadata above the header on line {header_line} (from `{}`)",
            first_text.map_or("", |t| t.1).chars().take(60).collect::<String>()
        ));
    }
    let offset = header_offset;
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
    // A delimiter at the end of every line is an empty last field: not a column.
    let mut cells = cells;
    if cells.len() > 1 && cells.last().is_some_and(|c| c.trim().is_empty()) {
        cells.pop();
    }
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
    let rate = match (time, o.sample_rate_hz) {
        (Some(t), given) => {
            let stated = time_factor(&names[t], &units[t]).unwrap_or(1.0);
            let f = o.time_unit.map_or(stated, |u| u.seconds());
            let ts: Vec<f64> = columns[t].iter().map(|x| x * f).collect();
            let r = rate_from_time(&ts, name, &format!("time column `{}`", names[t]))?;
            // A bare `Time` column in milliseconds reads as a rate a thousand times too low,
            // and no impact test is sampled below 50 Hz.
            let bare = o.time_unit.is_none() && units[t].is_empty() && !names[t].contains('_');
            if bare && given.is_none() && r < 50.0 && r * 1e3 >= 100.0 {
                return Err(SignalError::format(
                    name,
                    format!(
                        "the time column `{}` gives a sample rate of {r:.4} Hz, implausible for an impact test; it looks like milliseconds ({:.1} Hz): use {} ms",
                        names[t],
                        r * 1e3,
                        Setting::TimeUnit
                    ),
                ));
            }
            if let Some(g) = given {
                if ((g - r) / r).abs() > 1e-3 {
                    notes.push(format!(
                        "{} {g} Hz overrides the time column's {r:.6} Hz",
                        Setting::SampleRate
                    ));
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
            return Err(SignalError::format(
                name,
                format!(
                    "no time column (one named time, t or time_s) and no {}; the columns are {}",
                    Setting::SampleRate,
                    names.join(", ")
                ),
            ))
        }
    };
    let channels = names
        .into_iter()
        .zip(units)
        .zip(columns)
        .map(|((n, u), c)| Channel::unassigned(n, u, c))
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
        line += parse_body(&block[..end], delim, ncol, line, path, names, &mut columns)?;
        block.drain(..end);
        if n == 0 {
            break;
        }
    }
    Ok(columns)
}

/// Parses the numeric rows and appends them to `out`, in parallel chunks split at line
/// boundaries (the first chunk straight into `out`); returns the number of lines.
fn parse_body(
    body: &[u8],
    delim: Delim,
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
                    parse_chunk_into(c, delim, ncol, names, &mut cols).map(|n| (n, cols))
                })
            })
            .collect();
        let head = parse_chunk_into(first, delim, ncol, names, out);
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
    delim: Delim,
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
    parse_chunk(chunk, delim, ncol, names, cols)?;
    Ok(chunk.iter().filter(|b| **b == b'\n').count())
}

/// The common case in one pass: a byte delimiter, every line `cols.len()` finite numbers
/// (blanks around them allowed), blank and `#` lines skipped; returns the number of lines.
/// `None` at the first anything-else (values already appended are the caller's to drop).
/// Scanning for the delimiter and then parsing each cell read every byte twice; parsing each
/// number in place and stepping over the delimiter after it reads it once.
fn parse_chunk_fast(chunk: &[u8], d: u8, cols: &mut [Vec<f64>]) -> Option<usize> {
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

fn parse_chunk(
    chunk: &[u8],
    delim: Delim,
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
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("c{i}")).collect()
    }

    /// The one-pass parser and the careful one agree on everything the one-pass parser
    /// accepts: blanks around numbers, CRLF, blank and comment lines, every number format.
    #[test]
    fn one_pass_parser_agrees_with_the_careful_one() {
        let text = "1.5, -2e-3 ,+3\r\n\n# note, 1, 2\n  4.25e+2,5,6 \r\n\r\n.5,-0.0,7E1\n8,9,10";
        let (mut a, mut b) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
        let lines = parse_chunk_fast(text.as_bytes(), b',', &mut a).expect("fast path");
        parse_chunk(text.as_bytes(), Delim::Byte(b','), 3, &names(3), &mut b).unwrap();
        assert_eq!(a, b);
        assert_eq!(a[0], vec![1.5, 425.0, 0.5, 8.0]);
        assert_eq!(lines, text.bytes().filter(|c| *c == b'\n').count());
        // A delimiter at the end of a line is an empty last field, for both.
        let trailing = "1,2,3,\n4,5,6, \r\n";
        let (mut a, mut b) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
        parse_chunk_fast(trailing.as_bytes(), b',', &mut a).expect("fast path");
        parse_chunk(trailing.as_bytes(), Delim::Byte(b','), 3, &names(3), &mut b).unwrap();
        assert_eq!(a, b);
        assert_eq!(a[2], vec![3.0, 6.0]);
        // Anything else sends it back to the careful parser.
        for bad in [
            "1,2\n",
            "1,2,3,4\n",
            "1,x,3\n",
            "1,inf,3\n",
            "1;2;3\n",
            "1,2,3\rx\n",
            " \n",
        ] {
            let mut c = vec![Vec::new(); 3];
            assert!(
                parse_chunk_fast(bad.as_bytes(), b',', &mut c).is_none(),
                "{bad:?}"
            );
        }
    }

    /// An error in a later chunk (parsed on another thread) is reported at its line in the
    /// file, and the values before it are not half-kept.
    #[test]
    fn errors_in_a_later_chunk_name_their_line() {
        let mut body = String::new();
        for i in 0..200_000 {
            body += &format!("{i},{}.5,{}\n", i % 7, i % 3);
        }
        body += "5,oops,6\n7,8,9\n";
        let mut out = vec![Vec::new(); 3];
        let e = parse_body(
            body.as_bytes(),
            Delim::Byte(b','),
            3,
            2,
            "f.csv",
            &names(3),
            &mut out,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("200002") && e.contains("`oops`") && e.contains("c1"),
            "{e}"
        );
        let mut out = vec![Vec::new(); 3];
        let n = parse_body(
            body.as_bytes()[..body.len() - "5,oops,6\n7,8,9\n".len()].as_ref(),
            Delim::Byte(b','),
            3,
            2,
            "f.csv",
            &names(3),
            &mut out,
        )
        .unwrap();
        assert_eq!(n, 200_000);
        assert_eq!(out[0].len(), 200_000);
        assert!(out[0].iter().enumerate().all(|(i, v)| *v == i as f64));
    }
}
