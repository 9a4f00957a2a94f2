//! NumPy .npy 2-D arrays (format versions 1-3; little- or big-endian f8, f4, i2, i4, i8; C or
//! Fortran order). The longer axis is time; a strictly increasing, uniformly spaced row or
//! column is the time channel and gives the sample rate.

use super::{rate_from_time, RawRecording, ReadOptions};
use crate::setting::Setting;
use crate::signal::error::SignalError;
use crate::signal::recording::Channel;
use std::path::Path;

fn fail(path: &str, m: impl Into<String>) -> SignalError {
    SignalError::format(path, m)
}

fn field<'a>(header: &'a str, key: &str) -> Option<&'a str> {
    let k = format!("'{key}':");
    let start = header.find(&k)? + k.len();
    Some(header[start..].trim_start())
}

/// The array the header describes.
struct Layout<'a> {
    descr: &'a str,
    fortran: bool,
    rows: usize,
    cols: usize,
    shape_text: &'a str,
    /// Offset of the data.
    data_start: usize,
}

/// The magic, version and header dictionary of a .npy file.
fn layout<'a>(
    b: &[u8],
    header_text: &'a mut String,
    name: &str,
) -> Result<Layout<'a>, SignalError> {
    if b.len() < 10 || &b[..6] != b"\x93NUMPY" {
        return Err(fail(name, "not a NumPy .npy file (no \\x93NUMPY magic)"));
    }
    let major = b[6];
    let (hlen, hstart) = match major {
        1 => (u16::from_le_bytes([b[8], b[9]]) as usize, 10),
        2 | 3 if b.len() >= 12 => (u32::from_le_bytes([b[8], b[9], b[10], b[11]]) as usize, 12),
        v => {
            return Err(fail(
                name,
                format!("unsupported .npy format version {v}; expected 1, 2 or 3"),
            ))
        }
    };
    let header = b
        .get(hstart..hstart + hlen)
        .ok_or_else(|| fail(name, "truncated .npy header"))?;
    *header_text = String::from_utf8_lossy(header).into_owned();
    let header = header_text.as_str();
    let descr = field(header, "descr")
        .and_then(|s| s.strip_prefix('\''))
        .and_then(|s| s.split('\'').next())
        .ok_or_else(|| fail(name, "the .npy header has no 'descr'"))?;
    let fortran = field(header, "fortran_order").is_some_and(|s| s.starts_with("True"));
    let shape_text = field(header, "shape")
        .and_then(|s| s.strip_prefix('('))
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| fail(name, "the .npy header has no 'shape'"))?;
    let shape: Vec<usize> = shape_text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|_| fail(name, format!("bad shape ({shape_text})")))?;
    let (rows, cols) = match shape.as_slice() {
        [n] => (1, *n),
        [r, c] => (*r, *c),
        _ => {
            return Err(fail(
                name,
                format!("expected a 1-D or 2-D array, found shape ({shape_text})"),
            ))
        }
    };
    Ok(Layout {
        descr,
        fortran,
        rows,
        cols,
        shape_text,
        data_start: hstart + hlen,
    })
}

/// The values of the array, by flat index, as f64.
/// The array's values decoded on demand (no copy of the data).
struct Values<'a> {
    data: &'a [u8],
    kind: char,
    size: usize,
    little: bool,
}

impl Values<'_> {
    fn get(&self, i: usize) -> Option<f64> {
        let size = self.size;
        let s = &self.data[i * size..(i + 1) * size];
        let mut a = [0u8; 8];
        a[..size].copy_from_slice(s);
        if !self.little {
            a[..size].reverse();
        }
        Some(match (self.kind, size) {
            ('f', 8) => f64::from_le_bytes(a),
            ('f', 4) => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            ('i', 2) => i16::from_le_bytes([a[0], a[1]]) as f64,
            ('i', 4) => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            ('i', 8) => i64::from_le_bytes(a) as f64,
            _ => return None,
        })
    }
}

/// The dtype and the data checked against the shape.
fn values<'a>(b: &'a [u8], l: &Layout, name: &str) -> Result<Values<'a>, SignalError> {
    let (descr, rows, cols, shape_text) = (l.descr, l.rows, l.cols, l.shape_text);
    let (little, kind, size) = {
        let mut ch = descr.chars();
        let order = ch.next().unwrap_or('<');
        let kind = ch.next().unwrap_or('?');
        let size: usize = ch.as_str().parse().unwrap_or(0);
        (order != '>', kind, size)
    };
    if !matches!((kind, size), ('f', 4 | 8) | ('i', 2 | 4 | 8)) {
        return Err(fail(
            name,
            format!("unsupported dtype '{descr}'; expected f8, f4, i2, i4 or i8"),
        ));
    }
    let total = rows
        .checked_mul(cols)
        .ok_or_else(|| fail(name, "shape too large"))?;
    if total > 1 << 28 {
        return Err(fail(
            name,
            format!(
                "{total} values; arrays of more than {} are not read",
                1u64 << 28
            ),
        ));
    }
    let data = &b[l.data_start..];
    if data.len() < total * size {
        return Err(fail(
            name,
            format!(
                "data truncated: shape ({shape_text}) needs {} bytes, the file holds {}",
                total * size,
                data.len()
            ),
        ));
    }
    let v = Values {
        data,
        kind,
        size,
        little,
    };
    if total > 0 && v.get(0).is_none() {
        return Err(fail(
            name,
            format!("unsupported dtype '{descr}'; expected f8, f4, i2, i4 or i8"),
        ));
    }
    Ok(v)
}

/// Reads a 1-D or 2-D .npy array; channels along the shorter axis, a monotonic row or column
/// taken as time.
pub(crate) fn read(path: &Path, name: &str, o: &ReadOptions) -> Result<RawRecording, SignalError> {
    let b = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
    let mut header_text = String::new();
    let l = layout(&b, &mut header_text, name)?;
    let flat = values(&b, &l, name)?;
    let (rows, cols, fortran) = (l.rows, l.cols, l.fortran);
    let at = |r: usize, c: usize| {
        flat.get(if fortran { c * rows + r } else { r * cols + c })
            .unwrap_or(f64::NAN)
    };
    // Channels along the shorter axis.
    let by_rows = cols >= rows;
    let (nch, len) = if by_rows { (rows, cols) } else { (cols, rows) };
    let mut channels: Vec<Channel> = (0..nch)
        .map(|k| {
            Channel::unassigned(
                format!("ch{k}"),
                String::new(),
                (0..len)
                    .map(|i| if by_rows { at(k, i) } else { at(i, k) })
                    .collect(),
            )
        })
        .collect();
    let is_time = |c: &Channel| {
        c.samples.windows(2).all(|w| w[1] > w[0])
            && rate_from_time(&c.samples, name, "time").is_ok()
    };
    let time = if nch > 1 {
        channels.iter().position(is_time)
    } else {
        None
    };
    let rate = match (time, o.sample_rate_hz) {
        (_, Some(r)) => r,
        (Some(t), None) => rate_from_time(&channels[t].samples, name, "time row")?,
        (None, None) => {
            return Err(fail(
                name,
                format!(
                    "no time row or column in the array; give {}",
                    Setting::SampleRate
                ),
            ))
        }
    };
    if let Some(t) = time {
        channels[t].name = "time".into();
    }
    Ok(RawRecording {
        source: name.to_string(),
        sample_rate_hz: rate,
        channels,
        named: false,
        axes: time.into_iter().collect(),
        notes: Vec::new(),
    })
}
