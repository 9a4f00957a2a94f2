//! Delimited text: CSV, TSV, semicolon or whitespace separated, `#` comment lines, one header
//! row of channel names (units may follow in brackets: `force [N]`, `time (s)`), an optional
//! time column that gives the sample rate.
//!
//! The header and the dialect are read with the `csv` crate; the numeric body, which is nearly
//! all of a recording, is split by hand and parsed with `fast-float2` on every core.

mod body;
mod cells;
mod columns;

use super::{rate_from_time, RawRecording, ReadOptions};
use crate::setting::Setting;
use crate::signal::error::SignalError;
use crate::signal::recording::Channel;
use cells::{is_timestamp, parse_cell, units_row, CellRules};
use columns::{index_column, sample_index_rate, time_factor, time_names};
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
            Delim::Byte(b) => match cell_end(self.rest, b) {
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

/// Where the cell at the start of `rest` ends: the first `delim` outside double quotes (an
/// Excel-quoted `"0,125"` keeps its comma).
fn cell_end(rest: &[u8], delim: u8) -> Option<usize> {
    let start = rest
        .iter()
        .position(|c| *c != b' ' && *c != b'\t' || *c == delim)?;
    if rest[start] != b'"' {
        return rest.iter().position(|c| *c == delim);
    }
    let close = rest[start + 1..].iter().position(|c| *c == b'"')? + start + 1;
    rest[close..]
        .iter()
        .position(|c| *c == delim)
        .map(|p| p + close)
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

/// How the cells of a file delimited by `delim` are read: a comma is a decimal comma where
/// it cannot separate cells.
fn rules(delim: Delim) -> CellRules {
    CellRules {
        decimal_comma: delim != Delim::Byte(b','),
    }
}

/// Whether a line is a row of numbers (an empty last field after a trailing delimiter
/// allowed; quoted numbers, decimal commas and timestamps count).
fn numeric_line(line: &str) -> bool {
    let delim = detect(line);
    let cells: Vec<&[u8]> = split(line.as_bytes(), delim).collect();
    let n = cells.len();
    let cells = if n > 1 && cells[n - 1].is_empty() {
        &cells[..n - 1]
    } else {
        &cells[..]
    };
    !cells.is_empty() && cells.iter().all(|c| parse_cell(c, rules(delim)).is_some())
}

/// Name and unit of a header cell: `force [N]`, `time (s)`, `acc_g`; the last bracket group
/// is the unit (`Accel (Point 3) (g)`). Words in brackets (`Accel (Point 3)`: blanks, no `/`
/// or `^`) are part of the name, not a unit.
fn name_unit(cell: &str) -> (String, String) {
    let cell = cell.trim().trim_matches('"').trim();
    let words = |t: &str| {
        let t = t.trim();
        t.contains(char::is_whitespace) && !t.contains(['/', '^'])
    };
    for (open, close) in [('[', ']'), ('(', ')')] {
        // The last bracket group is the unit: `Force (Point 1) (kN)` is in kN.
        let b = cell.rfind(close);
        let a = b.and_then(|b| cell[..b].rfind(open));
        if let (Some(a), Some(b)) = (a, b) {
            if b > a && !words(&cell[a + 1..b]) {
                return (
                    cell[..a].trim().to_string(),
                    cell[a + 1..b].trim().to_string(),
                );
            }
        }
    }
    (cell.to_string(), String::new())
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

/// The header row as located in the first megabyte.
struct Header<'a> {
    /// 1-based line number.
    line: usize,
    text: &'a str,
    /// Byte offset of the line in the file.
    offset: usize,
}

/// The text of the file's first megabyte, refused when it is binary or not UTF-8.
fn head_text<'a>(head: &'a [u8], name: &str) -> Result<&'a str, SignalError> {
    if head.contains(&0) {
        return Err(SignalError::format(
            name,
            "the file holds binary data (NUL bytes), not delimited text",
        ));
    }
    match std::str::from_utf8(head) {
        Ok(t) => Ok(t),
        // A character cut by the end of the head buffer is fine.
        Err(e) if e.error_len().is_none() => {
            Ok(std::str::from_utf8(&head[..e.valid_up_to()]).unwrap_or_default())
        }
        Err(e) => Err(SignalError::format(
            name,
            format!(
                "not UTF-8 text (byte {}): expected delimited text",
                e.valid_up_to()
            ),
        )),
    }
}

/// A comment line directly above the data that names as many columns as the data have, as
/// numpy's `savetxt(header=...)` writes (`# time,force,acc`) or an export whose index column
/// is `#` (`#,force,acc`): the header, without the comment mark unless a delimiter follows it.
fn commented_names<'a>(comment: Option<Header<'a>>, data: &Header<'a>) -> Option<Header<'a>> {
    let c = comment?;
    let delim = detect(data.text);
    let rest = c.text[1..].trim_start();
    let text = if rest.starts_with([',', ';', '\t']) {
        c.text
    } else {
        rest
    };
    let cells = |t: &str| split(t.as_bytes(), delim).count();
    (!text.is_empty() && cells(text) == cells(data.text) && !numeric_line(text))
        .then_some(Header { text, ..c })
}

/// The header is the last line that is not numbers before the first line that is: DAQ
/// exports (Dewesoft, Testlab, NI) put metadata lines above it without a `#`. Without a
/// numeric line in the first megabyte, the first line that is not blank or a comment. Notes
/// the metadata lines skipped.
fn find_header<'a>(
    text: &'a str,
    name: &str,
    notes: &mut Vec<String>,
) -> Result<Found<'a>, SignalError> {
    let mut offset = 0;
    let mut first_text: Option<Header> = None;
    let mut last_text: Option<Header> = None;
    let mut above: Option<Header> = None;
    let mut skipped = 0usize;
    let mut data: Option<Header> = None;
    // The comment line just above the first data line, if nothing else is between them.
    let mut comment: Option<Header> = None;
    for (i, line) in text.split_inclusive('\n').enumerate() {
        let l = line.trim();
        if l.starts_with('#') {
            comment = Some(Header {
                line: i + 1,
                text: l,
                offset,
            });
        } else if !l.is_empty() {
            let here = Header {
                line: i + 1,
                text: l,
                offset,
            };
            if numeric_line(l) {
                data = Some(here);
                break;
            }
            comment = None;
            if last_text.is_some() {
                skipped += 1;
            }
            if first_text.is_none() {
                first_text = Some(Header { ..here });
            }
            above = last_text.take();
            last_text = Some(here);
        }
        offset += line.len();
    }
    let first_data = data.as_ref().map(|d| d.text);
    let chosen = match (data, last_text) {
        (Some(_), Some(h)) => Some(h),
        (Some(d), None) => Some(commented_names(comment, &d).unwrap_or(d)),
        (None, _) => {
            skipped = 0;
            above = None;
            first_text.as_ref().map(|h| Header { ..*h })
        }
    };
    let header =
        chosen.ok_or_else(|| SignalError::format(name, "no data: only blank or comment lines"))?;
    if skipped > 0 {
        notes.push(format!(
            "skipped {skipped} line(s) of metadata above the header on line {} (from `{}`)",
            header.line,
            first_text
                .map_or("", |t| t.text)
                .chars()
                .take(60)
                .collect::<String>()
        ));
    }
    Ok(Found {
        header,
        above,
        first_data,
    })
}

/// The header row, the text line above it (the names, where the header row is a row of
/// units) and the first row of numbers.
struct Found<'a> {
    header: Header<'a>,
    above: Option<Header<'a>>,
    first_data: Option<&'a str>,
}

/// The cells of the header line, a trailing empty field (a delimiter at the end of every
/// line) dropped.
fn header_cells(h: &Header, delim: Delim, name: &str) -> Result<Vec<String>, SignalError> {
    let mut cells: Vec<String> = match delim {
        Delim::Byte(b) => {
            let mut r = csv::ReaderBuilder::new()
                .delimiter(b)
                .has_headers(false)
                .flexible(true)
                .from_reader(h.text.as_bytes());
            let rec = r
                .records()
                .next()
                .transpose()
                .map_err(|e| {
                    SignalError::line(name, h.line, format!("cannot read the header: {e}"))
                })?
                .unwrap_or_default();
            rec.iter().map(str::to_string).collect()
        }
        Delim::Whitespace => h.text.split_whitespace().map(str::to_string).collect(),
    };
    if cells.len() > 1 && cells.last().is_some_and(|c| c.trim().is_empty()) {
        cells.pop();
    }
    Ok(cells)
}

/// Channel names and units from the header cells; every column named, no name twice.
fn names_units(
    cells: &[String],
    name: &str,
    line: usize,
) -> Result<(Vec<String>, Vec<String>), SignalError> {
    let (mut names, mut units) = (Vec::new(), Vec::new());
    for (i, c) in cells.iter().enumerate() {
        let (n, u) = name_unit(c);
        if n.is_empty() {
            return Err(SignalError::line(
                name,
                line,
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
                line,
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
    Ok((names, units))
}

/// Names and units from the header cells, or, where the header row is a row of units
/// (`s,N,m/s^2` under the names: Testlab, catman), the names from the line above it and the
/// units from this row (a unit in a name's brackets wins).
fn names_and_units(
    found: &Found,
    cells: &[String],
    delim: Delim,
    name: &str,
    notes: &mut Vec<String>,
) -> Result<(Vec<String>, Vec<String>), SignalError> {
    let above = match &found.above {
        Some(a) if units_row(cells) => a,
        _ => return names_units(cells, name, found.header.line),
    };
    let name_cells = header_cells(above, delim, name)?;
    if name_cells.len() != cells.len() {
        return names_units(cells, name, found.header.line);
    }
    let (names, own) = names_units(&name_cells, name, above.line)?;
    let mut units = Vec::with_capacity(own.len());
    for ((stated, cell), channel) in own.into_iter().zip(cells).zip(&names) {
        let row = name_unit(&format!(
            "x [{}]",
            cell.trim().trim_matches(['[', ']', '(', ')'])
        ))
        .1;
        if !stated.is_empty() && !row.is_empty() && !same_unit(&stated, &row) {
            // Either could be the one the numbers are in, and they differ by a factor (`m`
            // against `um` is 1e6): taking one silently would scale the channel wrongly.
            return Err(SignalError::line(
                name,
                found.header.line,
                format!(
                    "column `{channel}`: its name (line {}) states the unit `{stated}` and the \
                     units row states `{row}`; expected one unit or two spellings of it: \
                     correct the header or drop one of the two",
                    above.line
                ),
            ));
        }
        units.push(if stated.is_empty() { row } else { stated });
    }
    // The names line is no metadata: drop the note that counted it as such.
    notes.retain(|n| !n.starts_with("skipped 1 line(s)"));
    notes.push(format!(
        "line {}: a row of units under the channel names",
        found.header.line
    ));
    Ok((names, units))
}

/// Whether two stated units are one unit: the same spelling, or the same SI factor and
/// quantity (`m/s^2` and `m/s²`, `ms` and `msec`); units outside the table compare by spelling.
fn same_unit(a: &str, b: &str) -> bool {
    use super::units::to_si;
    if a.trim().eq_ignore_ascii_case(b.trim()) {
        return true;
    }
    let seconds = |u: &str| match u.trim().to_lowercase().as_str() {
        "s" | "sec" | "second" | "seconds" => Some(1.0),
        "ms" | "msec" => Some(1e-3),
        "us" | "µs" | "usec" => Some(1e-6),
        _ => None,
    };
    match (to_si(a), to_si(b), seconds(a), seconds(b)) {
        (Some((fa, _, qa)), Some((fb, _, qb)), _, _) => {
            qa == qb && (fa - fb).abs() <= 1e-12 * fa.abs()
        }
        (_, _, Some(sa), Some(sb)) => sa == sb,
        _ => false,
    }
}

/// The sample rate: from the time column (in its stated unit, or `time_unit`), overridden by
/// a given rate that differs from it (noted), or the given rate alone.
fn sample_rate(
    time: Option<(usize, bool)>,
    names: &[String],
    units: &[String],
    columns: &[Vec<f64>],
    o: &ReadOptions,
    name: &str,
    notes: &mut Vec<String>,
) -> Result<f64, SignalError> {
    let Some((t, stamped)) = time else {
        return o.sample_rate_hz.ok_or_else(|| {
            SignalError::format(
                name,
                format!(
                    "no time column (named {}) and no {}; the columns are {}",
                    time_names(),
                    Setting::SampleRate,
                    names.join(", ")
                ),
            )
        });
    };
    let stated = time_factor(&names[t], &units[t]).unwrap_or(1.0);
    let f = if stamped {
        1.0
    } else {
        o.time_unit.map_or(stated, |u| u.seconds())
    };
    // Timestamps count from 2000: from the first, so the spacing check's allowance for
    // printed rounding (relative to the time) stays that of a recording's seconds.
    let t0 = if stamped { columns[t][0] } else { 0.0 };
    let ts: Vec<f64> = columns[t].iter().map(|x| (x - t0) * f).collect();
    let r = rate_from_time(&ts, name, &format!("time column `{}`", names[t]))?;
    // A bare `Time` column in milliseconds reads as a rate a thousand times too low, and no
    // impact test is sampled below 50 Hz.
    let bare = !stamped && o.time_unit.is_none() && units[t].is_empty() && !names[t].contains('_');
    if bare && o.sample_rate_hz.is_none() && r < 50.0 && r * 1e3 >= 100.0 {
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
    match o.sample_rate_hz {
        Some(g) if ((g - r) / r).abs() > 1e-3 => {
            notes.push(format!(
                "{} {g} Hz overrides the time column's {r:.6} Hz",
                Setting::SampleRate
            ));
            Ok(g)
        }
        _ => Ok(r),
    }
}

/// Reads a delimited-text recording: the header from the first megabyte, the body streamed.
pub(crate) fn read(path: &Path, name: &str, o: &ReadOptions) -> Result<RawRecording, SignalError> {
    let mut file = std::fs::File::open(path).map_err(|e| io_err(name, e))?;
    let size = file.metadata().map_err(|e| io_err(name, e))?.len() as usize;
    let mut head = vec![0u8; size.min(1 << 20)];
    read_full(&mut file, &mut head).map_err(|e| io_err(name, e))?;
    let text = head_text(&head, name)?;
    let mut notes = Vec::new();
    let found = find_header(text, name, &mut notes)?;
    let header = &found.header;
    let offset = header.offset;
    if size > head.len() && !text[offset..].contains('\n') {
        return Err(SignalError::line(name, header.line, "the first line is longer than 1 MB; a recording's header row names its channels (this looks like far too many columns, or no line breaks)"));
    }
    let delim = detect(header.text);
    let cells = header_cells(header, delim, name)?;
    let numeric = numeric_line(header.text);
    let (names, units, body_start, first_data_line) = if numeric {
        let n = cells.len();
        let names = (0..n).map(|i| format!("ch{i}")).collect();
        (names, vec![String::new(); n], offset, header.line)
    } else {
        let (names, units) = names_and_units(&found, &cells, delim, name, &mut notes)?;
        let after = offset
            + text[offset..]
                .find('\n')
                .map_or(text.len() - offset, |p| p + 1);
        (names, units, after, header.line + 1)
    };
    let columns = body::stream_body(
        &mut file,
        body_start,
        size,
        (delim, rules(delim)),
        names.len(),
        first_data_line,
        name,
        &names,
    )?;
    if columns[0].is_empty() {
        return Err(SignalError::format(name, "a header but no data rows"));
    }
    // A column of absolute timestamps is the time column whatever its name.
    let stamps: Vec<bool> = found
        .first_data
        .map(|l| split(l.as_bytes(), delim).map(is_timestamp).collect())
        .unwrap_or_default();
    let time = names
        .iter()
        .zip(&units)
        .position(|(n, u)| time_factor(n, u).is_some())
        .or_else(|| stamps.iter().position(|s| *s));
    let stamped = time.is_some_and(|t| stamps.get(t) == Some(&true));
    let time_axis = time.map(|t| (t, stamped));
    let index = index_column(&names, &columns).filter(|i| Some(*i) != time);
    if let (Some(i), None) = (index, time) {
        sample_index_rate(&names[i], o, name, &mut notes)?;
    }
    let rate = sample_rate(time_axis, &names, &units, &columns, o, name, &mut notes)?;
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
        axes: time.into_iter().chain(index).collect(),
        notes,
    })
}

#[cfg(test)]
mod tests;
