//! LabVIEW Measurement (.lvm) text files: a file header, then one or more segments, each with
//! its own header (`Channels`, `Samples`, `Y_Unit_Label`, `Delta_X`, …) ending in
//! `***End_of_Header***`, a column-name line (`X_Value`, channel names, `Comment`) and data.
//! Segments are appended; the time comes from an `X_Value` column where the file has one, else
//! from `Delta_X`.

use super::{rate_from_time, RawRecording, ReadOptions};
use crate::setting::Setting;
use crate::signal::error::SignalError;
use crate::signal::recording::Channel;
use std::path::Path;

const END: &str = "***End_of_Header***";

/// The sample rate meant by a `Delta_X` that the header printed rounded (0.000977 for 1/1024 s):
/// a common rate whose step prints the same at that many decimals, else 1/Delta_X.
fn rate_from_delta(text: &str) -> Option<(f64, bool)> {
    let dx: f64 = text.trim().parse().ok()?;
    if !(dx > 0.0 && dx.is_finite()) {
        return None;
    }
    let decimals = text.trim().split_once('.').map_or(0, |(_, f)| {
        f.chars().take_while(|c| c.is_ascii_digit()).count()
    }) as i32;
    let half = 0.5 * 10f64.powi(-decimals);
    let r0 = 1.0 / dx;
    let mut candidates = vec![r0.round()];
    for base in [51200.0, 25600.0, 48000.0, 44100.0, 65536.0] {
        candidates.push(base / (base / r0).round());
    }
    candidates.push(2f64.powf(r0.log2().round()));
    // Of the common rates whose step prints as the header's, the one nearest 1/Delta_X.
    let best = candidates
        .into_iter()
        .filter(|c| *c > 0.0 && (1.0 / c - dx).abs() <= half * 1.0000001)
        .min_by(|a, b| (a - r0).abs().total_cmp(&(b - r0).abs()));
    Some(match best {
        Some(c) => (c, (c - r0).abs() > 1e-9 * r0),
        None => (r0, false),
    })
}

/// The file header's dialect: the field separator and the decimal mark.
fn dialect<'a>(lines: &mut impl Iterator<Item = (usize, &'a str)>) -> (char, char) {
    let mut sep = '\t';
    let mut decimal = '.';
    for (_, l) in lines.by_ref() {
        let l = l.trim_end();
        if l.starts_with(END) {
            break;
        }
        let mut kv = l.splitn(2, '\t');
        match (kv.next().map(str::trim), kv.next().map(str::trim)) {
            (Some("Separator"), Some(v)) => {
                sep = if v.eq_ignore_ascii_case("comma") {
                    ','
                } else {
                    '\t'
                }
            }
            (Some("Decimal_Separator"), Some(v)) => decimal = v.chars().next().unwrap_or('.'),
            _ => {}
        }
    }
    (sep, decimal)
}

/// The segments read so far: channels (the same in every segment), units, the time column.
struct Segments<'a> {
    name: &'a str,
    decimal: char,
    names: Vec<String>,
    units: Vec<String>,
    delta: Option<String>,
    columns: Vec<Vec<f64>>,
    /// Inside a segment header (from `Channels` to its end marker).
    in_header: bool,
    /// The next line names the columns.
    expect_names: bool,
    /// Per column: index into `names`, or `None` for X_Value and Comment.
    layout: Vec<Option<usize>>,
    xcol: Option<usize>,
    time: Vec<f64>,
}

impl Segments<'_> {
    fn num(&self, cell: &str) -> Option<f64> {
        let c = cell.trim();
        if self.decimal == ',' {
            c.replace(',', ".").parse().ok()
        } else {
            fast_float2::parse(c).ok()
        }
    }

    /// One line after the file header.
    fn line(&mut self, cells: &[&str], line_no: usize) -> Result<(), SignalError> {
        if self.expect_names {
            self.expect_names = false;
            return self.column_names(cells, line_no);
        }
        if self.in_header || cells[0].trim() == "Channels" {
            self.segment_header(cells);
            return Ok(());
        }
        if self.names.is_empty() {
            return Err(SignalError::line(self.name, line_no, "data before any segment header; expected `Channels`, … `***End_of_Header***` and a column-name line first"));
        }
        self.data_row(cells, line_no)
    }

    /// Column names: X_Value, channels…, Comment; every segment must name the same channels.
    fn column_names(&mut self, cells: &[&str], line_no: usize) -> Result<(), SignalError> {
        let mut seg_names = Vec::new();
        self.layout.clear();
        self.xcol = None;
        for (k, c) in cells.iter().enumerate() {
            let c = c.trim();
            if c.eq_ignore_ascii_case("X_Value") {
                if self.xcol.is_none() {
                    self.xcol = Some(k);
                }
                self.layout.push(None);
            } else if c.eq_ignore_ascii_case("Comment") || c.is_empty() {
                self.layout.push(None);
            } else {
                self.layout.push(Some(seg_names.len()));
                seg_names.push(c.to_string());
            }
        }
        if self.names.is_empty() {
            self.names = seg_names;
            self.columns = vec![Vec::new(); self.names.len()];
            if self.units.len() != self.names.len() {
                self.units.resize(self.names.len(), String::new());
            }
        } else if seg_names != self.names {
            return Err(SignalError::line(
                self.name,
                line_no,
                format!(
                    "this segment's channels ({}) differ from the first segment's ({})",
                    seg_names.join(", "),
                    self.names.join(", ")
                ),
            ));
        }
        Ok(())
    }

    fn segment_header(&mut self, cells: &[&str]) {
        self.in_header = true;
        match cells[0].trim() {
            "Y_Unit_Label" => {
                self.units = cells[1..]
                    .iter()
                    .map(|s| s.trim().to_string())
                    .filter(|s| !s.is_empty())
                    .collect()
            }
            "Delta_X" => self.delta = cells.get(1).map(|s| s.trim().to_string()),
            k if k.starts_with(END) => {
                self.in_header = false;
                self.expect_names = true;
            }
            _ => {}
        }
    }

    fn data_row(&mut self, cells: &[&str], line_no: usize) -> Result<(), SignalError> {
        let name = self.name;
        let mut seen = 0;
        for (k, c) in cells.iter().enumerate() {
            if Some(k) == self.xcol && !c.trim().is_empty() {
                let v = self.num(c).ok_or_else(|| {
                    SignalError::line(
                        name,
                        line_no,
                        format!("X_Value: expected a number, found `{}`", c.trim()),
                    )
                })?;
                self.time.push(v);
            }
            let Some(slot) = self.layout.get(k).copied().flatten() else {
                continue;
            };
            let channel = &self.names[slot];
            let v = self.num(c).ok_or_else(|| {
                SignalError::line(
                    name,
                    line_no,
                    format!(
                        "channel `{channel}`: expected a number, found `{}`",
                        c.trim()
                    ),
                )
            })?;
            if !v.is_finite() {
                return Err(SignalError::line(
                    name,
                    line_no,
                    format!("channel `{channel}`: {} is not a finite number", c.trim()),
                ));
            }
            self.columns[slot].push(v);
            seen += 1;
        }
        if seen != self.names.len() {
            return Err(SignalError::line(
                name,
                line_no,
                format!(
                    "expected {} values ({}), found {seen}",
                    self.names.len(),
                    self.names.join(", ")
                ),
            ));
        }
        Ok(())
    }

    /// The sample rate: given, from the X_Value column, or from the header's Delta_X.
    fn rate(&self, o: &ReadOptions, notes: &mut Vec<String>) -> Result<f64, SignalError> {
        let name = self.name;
        if let Some(r) = o.sample_rate_hz {
            return Ok(r);
        }
        if self.time.len() == self.columns[0].len() {
            return rate_from_time(&self.time, name, "X_Value column");
        }
        let d = self.delta.as_ref().ok_or_else(|| {
            SignalError::format(
                name,
                format!(
                    "no X_Value column and no Delta_X in the header; give {}",
                    Setting::SampleRate
                ),
            )
        })?;
        let (r, snapped) = rate_from_delta(d).ok_or_else(|| {
            SignalError::format(
                name,
                format!("Delta_X: expected a positive number, found `{d}`"),
            )
        })?;
        if snapped {
            notes.push(format!(
                "sample rate taken as {r} Hz: the header's Delta_X {d} s is that step rounded"
            ));
        }
        Ok(r)
    }
}

/// Reads a LabVIEW Measurement file: the file header's dialect, then segments (a header, a
/// column-name line, data rows), all with the same channels.
pub(crate) fn read(path: &Path, name: &str, o: &ReadOptions) -> Result<RawRecording, SignalError> {
    let text = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
    let text = String::from_utf8(text).map_err(|_| {
        SignalError::format(
            name,
            "not a text file; expected a LabVIEW Measurement (.lvm) text file",
        )
    })?;
    let mut lines = text.lines().enumerate().peekable();
    match lines.peek() {
        Some((_, l)) if l.trim_start().starts_with("LabVIEW Measurement") => {}
        _ => {
            return Err(SignalError::line(
                name,
                1,
                "expected `LabVIEW Measurement` on the first line",
            ))
        }
    }
    let (sep, decimal) = dialect(&mut lines);
    let mut seg = Segments {
        name,
        decimal,
        names: Vec::new(),
        units: Vec::new(),
        delta: None,
        columns: Vec::new(),
        in_header: false,
        expect_names: false,
        layout: Vec::new(),
        xcol: None,
        time: Vec::new(),
    };
    for (i, l) in lines {
        let l = l.trim_end_matches(['\r', '\n']);
        if l.trim().is_empty() && !seg.in_header && !seg.expect_names {
            continue;
        }
        let cells: Vec<&str> = l.split(sep).collect();
        seg.line(&cells, i + 1)?;
    }
    if seg.names.is_empty() || seg.columns[0].is_empty() {
        return Err(SignalError::format(name, "no data segment found"));
    }
    let mut notes = Vec::new();
    let rate = seg.rate(o, &mut notes)?;
    let units = seg.units;
    let channels = seg
        .names
        .into_iter()
        .zip(seg.columns)
        .enumerate()
        .map(|(k, (n, c))| Channel::unassigned(n, units.get(k).cloned().unwrap_or_default(), c))
        .collect();
    Ok(RawRecording {
        source: name.to_string(),
        sample_rate_hz: rate,
        channels,
        named: true,
        axes: Vec::new(),
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::rate_from_delta;

    #[test]
    fn rounded_delta_x_is_read_as_the_rate_it_stands_for() {
        assert_eq!(rate_from_delta("0.000977"), Some((1024.0, true)));
        // Ambiguous at six decimals (1651.6 and 1653 Hz both print so): the result is one whose
        // step prints as the header's.
        let (r, _) = rate_from_delta("0.000605").unwrap();
        assert!(((1.0 / r) * 1e6).round() == 605.0);
        assert_eq!(rate_from_delta("0.001"), Some((1000.0, false)));
    }
}
