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
use super::uff_units::{system_factors, AxisUnits};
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
    /// Records 9 and 10: the ordinate's (an FRF's numerator's) and the denominator's units.
    axes: [AxisUnits; 2],
    /// The file's unit system (dataset 164's length and force factors; 1 for SI).
    system: (f64, f64),
    /// 1-based line of record 1.
    line: usize,
}

/// A dataset 58's content.
enum Dataset {
    Time(TimeData),
    Frf(MeasuredFrf, Option<Ends>),
}

/// An FRF's response and reference, each as record 6's (entity name, node): `None` for a
/// name `NONE`.
type Ends = [(Option<String>, String); 2];

impl Header58 {
    /// Record 6's response and reference (fields 5–7 and 8–10), where it has them.
    fn ends(&self) -> Option<Ends> {
        let r = &self.r6;
        if r.len() < 10 {
            return None;
        }
        let end = |name: &String, node: &String| {
            let name = (!super::units::is_no_unit(name)).then(|| name.clone());
            (name, node.clone())
        };
        Some([end(&r[4], &r[5]), end(&r[7], &r[8])])
    }
}

fn distinct(v: &[String]) -> bool {
    let mut s = v.to_vec();
    s.sort();
    s.dedup();
    s.len() == v.len()
}

/// Labels of one end of every FRF where they tell the FRFs apart: the entity names where
/// each has one and no two are equal; else none where the titles do (`titles`); else
/// `node N` where the nodes differ.
fn end_labels(ends: &[&(Option<String>, String)], titles: bool) -> Option<Vec<String>> {
    let names: Option<Vec<String>> = ends.iter().map(|e| e.0.clone()).collect();
    if let Some(n) = names.filter(|n| distinct(n)) {
        return Some(n);
    }
    if titles {
        return None;
    }
    let nodes: Vec<String> = ends.iter().map(|e| format!("node {}", e.1)).collect();
    distinct(&nodes).then_some(nodes)
}

/// The FRFs named by their points where record 6 tells them apart: by the response where
/// they share the reference (a roving accelerometer read against a fixed hammer, or the
/// reciprocal roving hammer as rotormodal writes it: each FRF is then named by the point
/// its shape component is at), by the reference where they share the response, else
/// `response/reference`. Where the entity names are `NONE`, distinct titles are kept (a
/// recording and channel, as `peaks --uff` writes them), else `node N`; titles are kept
/// where the ends repeat.
fn named_by_points(frfs: Vec<(MeasuredFrf, Option<Ends>)>) -> Vec<MeasuredFrf> {
    let ends: Option<Vec<Ends>> = frfs.iter().map(|(_, e)| e.clone()).collect();
    let titles = distinct(&frfs.iter().map(|(f, _)| f.name.clone()).collect::<Vec<_>>());
    let names = ends.filter(|e| e.len() > 1).and_then(|e| {
        let resp: Vec<_> = e.iter().map(|x| &x[0]).collect();
        let refs: Vec<_> = e.iter().map(|x| &x[1]).collect();
        let same = |v: &[&(Option<String>, String)]| v.iter().all(|x| *x == v[0]);
        if same(&refs) {
            end_labels(&resp, titles)
        } else if same(&resp) {
            end_labels(&refs, titles)
        } else if titles && e.iter().flatten().any(|x| x.0.is_none()) {
            None
        } else {
            let label = |x: &(Option<String>, String)| {
                x.0.clone().unwrap_or_else(|| format!("node {}", x.1))
            };
            let pairs: Vec<String> = e
                .iter()
                .map(|[a, b]| format!("{}/{}", label(a), label(b)))
                .collect();
            distinct(&pairs).then_some(pairs)
        }
    });
    frfs.into_iter()
        .enumerate()
        .map(|(k, (mut f, _))| {
            if let Some(n) = names.as_ref().map(|n| n[k].clone()) {
                f.name = n;
            }
            f
        })
        .collect()
}

fn first_int(r: &str) -> Option<i64> {
    r.split_whitespace()
        .next()
        .and_then(|t| t.parse::<i64>().ok())
}

/// Records 1 to 9 of the dataset whose record 1 is `lines[h]`.
fn header58(
    lines: &[&str],
    h: usize,
    name: &str,
    system: (f64, f64),
) -> Result<Header58, SignalError> {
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
        axes: [AxisUnits::parse(rec(9)?), AxisUnits::parse(rec(10)?)],
        system,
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
        // A label is converted with the other readers' units; without one, the file's unit
        // system (dataset 164) says the scale.
        let axis = &self.axes[0];
        let (factor, _) = if axis.label.is_empty() {
            axis.to_si(self.system, name, h + 8)?
        } else {
            (1.0, None)
        };
        let samples: Vec<f64> = (0..n).map(|k| values[k * per + per - 1] * factor).collect();
        let node = self.r6.get(5).map_or("?", String::as_str);
        let dir = self
            .r6
            .get(6)
            .and_then(|d| d.parse::<i64>().ok())
            .unwrap_or(0);
        let direction = match dir {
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
            channel: Channel::unassigned(
                format!("{kind} {node}{direction}"),
                self.axes[0].label.clone(),
                samples,
            ),
            start_s,
            step_s,
            line: h + 6,
        })
    }

    /// The FRF in SI: its values times the numerator's factor over the denominator's.
    fn frf(&self, values: &[f64], index: usize, name: &str) -> Result<MeasuredFrf, SignalError> {
        let per = self.per();
        let (num, _) = self.axes[0].to_si(self.system, name, self.line + 8)?;
        let (den, _) = self.axes[1].to_si(self.system, name, self.line + 9)?;
        let scale = num / den;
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
            v.push(
                scale
                    * if self.complex {
                        Complex64::new(rest[0], rest[1])
                    } else {
                        Complex64::new(rest[0], 0.0)
                    },
            );
        }
        Ok(MeasuredFrf {
            name: if self.title.is_empty() {
                format!("dataset {index}")
            } else {
                self.title.clone()
            },
            frequencies_hz: f,
            values: v,
        })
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
    system: (f64, f64),
) -> Result<(Dataset, usize), SignalError> {
    let head = header58(lines, h, name, system)?;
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
        Dataset::Frf(head.frf(&values, index, name)?, head.ends())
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
    let mut system = (1.0, 1.0);
    while i < lines.len() {
        if lines[i].trim() != "-1" {
            i += 1;
            continue;
        }
        let Some(id_line) = lines.get(i + 1) else {
            break;
        };
        let id = id_line.split_whitespace().next().unwrap_or("");
        if id == "164" {
            system = system_factors(&lines, i + 2);
        }
        if id != "58" && id != "58b" {
            // Skip other datasets to their closing -1.
            let mut j = i + 2;
            while j < lines.len() && lines[j].trim() != "-1" {
                j += 1;
            }
            i = j + 1;
            continue;
        }
        let (d, end) = dataset58(&lines, i + 2, out.len() + 1, name, &blocks, system)?;
        match d {
            Dataset::Time(t) => times.push(t),
            Dataset::Frf(f, e) => out.push((f, e)),
        }
        i = end + 1;
    }
    match (out.is_empty(), times.is_empty()) {
        (true, true) => Err(SignalError::format(
            name,
            "no UFF dataset 58 found (expected blocks of `-1`, `58`, …, `-1`)",
        )),
        (false, true) => Ok(Uff::Frfs(named_by_points(out))),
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
