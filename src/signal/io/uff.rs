//! Universal File Format dataset 58 (ASCII): measured functions. Each dataset is `-1`, `58`,
//! eleven header records, the data, `-1`. Record 6 starts with the function type (1 time
//! response, 4 frequency response function, 0 general: then record 8's abscissa type says, 17
//! time or 18 frequency); record 7 gives the ordinate type (2, 4 real; 5, 6 complex), the
//! number of points, and even or uneven abscissa spacing; record 9 starts with the ordinate's
//! data type (9 reaction force and 13 excitation force mark the hammer channel). FRFs are
//! read as measured FRFs; time responses (Testlab and pyuff throughput exports) as a
//! recording, one channel per dataset, named by its node and direction. Other functions
//! (spectra, coherences) are refused. Binary 58b datasets are read alike
//! ([`super::uff_binary`]).

use super::uff_binary::{split_binary, MARK};
use super::RawRecording;
use crate::signal::error::SignalError;
use crate::signal::recording::{Channel, MeasuredFrf};
use num_complex::Complex64;
use std::path::Path;

/// What a UFF file holds: FRFs, or time responses.
pub(crate) enum Uff {
    Frfs(Vec<MeasuredFrf>),
    Time(RawRecording),
}

/// One time-response dataset: its channel and its sampling.
struct TimeData {
    channel: Channel,
    start_s: f64,
    step_s: f64,
    line: usize,
}

/// Records 1 to 9 of a dataset 58, as far as they are used.
struct Header58 {
    title: String,
    /// Record 6's fields (node and direction are fields 6 and 7).
    r6: Vec<String>,
    is_time: bool,
    complex: bool,
    /// Number of points.
    n: usize,
    /// Evenly spaced abscissa (`xmin`, `dx`) rather than an abscissa per point.
    even: bool,
    xmin: f64,
    dx: f64,
    /// Record 9's data type (9 reaction force, 13 excitation force).
    data_type: i64,
    /// 1-based line of record 1.
    line: usize,
}

/// A dataset 58's content.
enum Dataset {
    Time(TimeData),
    Frf(MeasuredFrf),
}

fn first_int(r: &str) -> Option<i64> {
    r.split_whitespace()
        .next()
        .and_then(|t| t.parse::<i64>().ok())
}

/// Records 1 to 9 of the dataset whose record 1 is `lines[h]`.
fn header58(lines: &[&str], h: usize, name: &str) -> Result<Header58, SignalError> {
    let rec = |k: usize| {
        lines
            .get(h + k - 1)
            .copied()
            .ok_or_else(|| SignalError::line(name, h + k, "truncated dataset 58 header"))
    };
    let title = rec(1)?.trim().to_string();
    let r6: Vec<String> = rec(6)?.split_whitespace().map(str::to_string).collect();
    let function = first_int(rec(6)?).ok_or_else(|| {
        SignalError::line(
            name,
            h + 5,
            "record 6: expected the function type (an integer)",
        )
    })?;
    let is_time = match (function, first_int(rec(8)?)) {
        (1, _) | (0, Some(17)) => true,
        (4, _) | (0, Some(18)) => false,
        _ => {
            return Err(SignalError::line(
                name,
                h + 5,
                format!("dataset 58 `{title}`: function type {function} is neither a time response (1) nor a frequency response function (4); export the time data or the FRFs"),
            ))
        }
    };
    let r7: Vec<&str> = rec(7)?.split_whitespace().collect();
    let parse = |s: Option<&&str>, what: &str| -> Result<f64, SignalError> {
        s.and_then(|v| fortran_number(v))
            .ok_or_else(|| SignalError::line(name, h + 6, format!("record 7: expected {what}")))
    };
    let ord = parse(r7.first(), "the ordinate data type")? as i64;
    let n = parse(r7.get(1), "the number of points")? as usize;
    if n == 0 {
        return Err(SignalError::line(
            name,
            h + 6,
            format!("dataset 58 `{title}`, record 7: expected at least one point, found 0"),
        ));
    }
    let even = parse(r7.get(2), "the abscissa spacing flag")? as i64 == 1;
    let xmin = parse(r7.get(3), "the abscissa minimum")?;
    let dx = parse(r7.get(4), "the abscissa increment")?;
    if !matches!(ord, 2 | 4 | 5 | 6) {
        return Err(SignalError::line(
            name,
            h + 6,
            format!("record 7: ordinate data type {ord}; expected 2, 4 (real) or 5, 6 (complex)"),
        ));
    }
    Ok(Header58 {
        title,
        r6,
        is_time,
        complex: matches!(ord, 5 | 6),
        n,
        even,
        xmin,
        dx,
        data_type: first_int(rec(9)?).unwrap_or(0),
        line: h,
    })
}

impl Header58 {
    /// Numbers per point: the abscissa where uneven, then one or two ordinates.
    fn per(&self) -> usize {
        usize::from(!self.even) + if self.complex { 2 } else { 1 }
    }

    fn time_data(&self, values: &[f64], name: &str) -> Result<TimeData, SignalError> {
        let (title, n, per, h) = (&self.title, self.n, self.per(), self.line);
        if self.complex {
            return Err(SignalError::line(
                name,
                h + 6,
                format!("dataset 58 `{title}`: a time response with complex ordinates"),
            ));
        }
        let (start_s, step_s) = if self.even {
            (self.xmin, self.dx)
        } else {
            let t0 = values[0];
            let step = if n > 1 { values[per] - t0 } else { 0.0 };
            for k in 1..n {
                let expected = t0 + step * k as f64;
                if (values[k * per] - expected).abs()
                    > 1e-6 * step.abs().max(1e-300) * k as f64 + 1e-12
                {
                    return Err(SignalError::line(
                        name,
                        h + 11,
                        format!("dataset 58 `{title}`: the time axis is not uniform (point {k})"),
                    ));
                }
            }
            (t0, step)
        };
        let samples: Vec<f64> = (0..n).map(|k| values[k * per + per - 1]).collect();
        let node = self.r6.get(5).map_or("?", String::as_str);
        let dir = self
            .r6
            .get(6)
            .and_then(|d| d.parse::<i64>().ok())
            .unwrap_or(0);
        let axis = match dir {
            1 => "+X",
            2 => "+Y",
            3 => "+Z",
            -1 => "-X",
            -2 => "-Y",
            -3 => "-Z",
            _ => "",
        };
        let kind = if matches!(self.data_type, 9 | 13) {
            "force"
        } else {
            "response"
        };
        Ok(TimeData {
            channel: Channel::unassigned(format!("{kind} {node}{axis}"), String::new(), samples),
            start_s,
            step_s,
            line: h + 6,
        })
    }

    fn frf(&self, values: &[f64], index: usize) -> MeasuredFrf {
        let per = self.per();
        let mut f = Vec::with_capacity(self.n);
        let mut v = Vec::with_capacity(self.n);
        for k in 0..self.n {
            let row = &values[k * per..(k + 1) * per];
            let (x, rest) = if self.even {
                (self.xmin + self.dx * k as f64, row)
            } else {
                (row[0], &row[1..])
            };
            f.push(x);
            v.push(if self.complex {
                Complex64::new(rest[0], rest[1])
            } else {
                Complex64::new(rest[0], 0.0)
            });
        }
        MeasuredFrf {
            name: if self.title.is_empty() {
                format!("dataset {index}")
            } else {
                self.title.clone()
            },
            frequencies_hz: f,
            values: v,
        }
    }
}

/// The dataset 58 whose record 1 is `lines[h]`; `index` numbers unnamed FRFs. Returns it and
/// the index of its closing `-1`.
fn dataset58(
    lines: &[&str],
    h: usize,
    index: usize,
    name: &str,
    blocks: &[Vec<f64>],
) -> Result<(Dataset, usize), SignalError> {
    let head = header58(lines, h, name)?;
    let mut values: Vec<f64> = Vec::new();
    let mut j = h + 11;
    while j < lines.len() && lines[j].trim() != "-1" {
        if let Some(k) = lines[j].strip_prefix(MARK) {
            if let Some(b) = k.trim().parse::<usize>().ok().and_then(|k| blocks.get(k)) {
                values.extend_from_slice(b);
                j += 1;
                continue;
            }
        }
        for tok in lines[j].split_whitespace() {
            let v: f64 = fortran_number(tok).ok_or_else(|| {
                SignalError::line(name, j + 1, format!("expected a number, found `{tok}`"))
            })?;
            values.push(v);
        }
        j += 1;
    }
    let per = head.per();
    if values.len() < head.n * per {
        return Err(SignalError::line(
            name,
            j,
            format!(
                "dataset 58 `{}`: expected {} points, found {}",
                head.title,
                head.n,
                values.len() / per
            ),
        ));
    }
    let d = if head.is_time {
        Dataset::Time(head.time_data(&values, name)?)
    } else {
        Dataset::Frf(head.frf(&values, index))
    };
    Ok((d, j))
}

/// A number of a UFF field, Fortran's `1.0D+02` exponents included.
pub(super) fn fortran_number(token: &str) -> Option<f64> {
    token.replace(['D', 'd'], "E").parse().ok()
}

/// The text of a UFF file (bytes that are not UTF-8 replaced: only ASCII fields are read),
/// each binary 58b's data replaced by a mark line, and the decoded binary blocks.
pub(super) fn read_text(path: &Path, name: &str) -> Result<(String, Vec<Vec<f64>>), SignalError> {
    let bytes = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
    split_binary(&bytes, name)
}

/// Reads the ASCII datasets 58 of a UFF file (other datasets are skipped): FRFs, or time
/// responses that make one recording.
pub(crate) fn read(path: &Path, name: &str) -> Result<Uff, SignalError> {
    let (text, blocks) = read_text(path, name)?;
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut times: Vec<TimeData> = Vec::new();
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
        if id != "58" && id != "58b" {
            // Skip other datasets to their closing -1.
            let mut j = i + 2;
            while j < lines.len() && lines[j].trim() != "-1" {
                j += 1;
            }
            i = j + 1;
            continue;
        }
        let (d, end) = dataset58(&lines, i + 2, out.len() + 1, name, &blocks)?;
        match d {
            Dataset::Time(t) => times.push(t),
            Dataset::Frf(f) => out.push(f),
        }
        i = end + 1;
    }
    match (out.is_empty(), times.is_empty()) {
        (true, true) => Err(SignalError::format(
            name,
            "no UFF dataset 58 found (expected blocks of `-1`, `58`, …, `-1`)",
        )),
        (false, true) => Ok(Uff::Frfs(out)),
        (false, false) => Err(SignalError::format(
            name,
            "the file mixes time responses and FRFs; give them in separate files",
        )),
        (true, false) => time_recording(name, times).map(Uff::Time),
    }
}

/// The time datasets as one recording: same start, step and length for all.
fn time_recording(name: &str, times: Vec<TimeData>) -> Result<RawRecording, SignalError> {
    let first = &times[0];
    let step = first.step_s;
    if !(step.is_finite() && step > 0.0) {
        return Err(SignalError::line(
            name,
            first.line,
            format!("record 7: the time increment must be positive, found {step} s"),
        ));
    }
    for t in &times[1..] {
        if (t.step_s - step).abs() > 1e-9 * step
            || t.channel.samples.len() != first.channel.samples.len()
            || (t.start_s - first.start_s).abs() > 0.5 * step
        {
            return Err(SignalError::line(
                name,
                t.line,
                format!(
                    "`{}` is sampled differently from `{}` ({} points from {} s every {} s against {} from {} s every {} s); every time response of one file must share its time axis",
                    t.channel.name, first.channel.name, t.channel.samples.len(), t.start_s, t.step_s,
                    first.channel.samples.len(), first.start_s, step
                ),
            ));
        }
    }
    Ok(RawRecording {
        source: name.to_string(),
        sample_rate_hz: 1.0 / step,
        channels: times.into_iter().map(|t| t.channel).collect(),
        named: true,
        axes: Vec::new(),
        notes: vec!["UFF 58 time responses: force and response channels from record 9's data type (9, 13: force)".into()],
    })
}
