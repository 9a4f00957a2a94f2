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

pub(crate) fn read(path: &Path, name: &str, o: &ReadOptions) -> Result<RawRecording, SignalError> {
    let b = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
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
    let header = String::from_utf8_lossy(header);
    let descr = field(&header, "descr")
        .and_then(|s| s.strip_prefix('\''))
        .and_then(|s| s.split('\'').next())
        .ok_or_else(|| fail(name, "the .npy header has no 'descr'"))?;
    let fortran = field(&header, "fortran_order").is_some_and(|s| s.starts_with("True"));
    let shape_text = field(&header, "shape")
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
    let data = &b[hstart + hlen..];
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
    let value = |i: usize| -> Option<f64> {
        let s = &data[i * size..(i + 1) * size];
        let mut a = [0u8; 8];
        a[..size].copy_from_slice(s);
        if !little {
            a[..size].reverse();
        }
        Some(match (kind, size) {
            ('f', 8) => f64::from_le_bytes(a),
            ('f', 4) => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            ('i', 2) => i16::from_le_bytes([a[0], a[1]]) as f64,
            ('i', 4) => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            ('i', 8) => i64::from_le_bytes(a) as f64,
            _ => return None,
        })
    };
    if value(0).is_none() && total > 0 {
        return Err(fail(
            name,
            format!("unsupported dtype '{descr}'; expected f8, f4, i2, i4 or i8"),
        ));
    }
    let at = |r: usize, c: usize| {
        value(if fortran { c * rows + r } else { r * cols + c }).unwrap_or(f64::NAN)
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
        time,
        notes: Vec::new(),
    })
}
