//! WAV via hound: 8/16/24/32-bit integer and 32-bit float, any channel count; 64-bit float,
//! which hound refuses, from the fmt chunk read here. Integer samples
//! are read as fractions of full scale. rotormodal writes the channel names, units and scale
//! factors into a LIST/INFO/ICMT comment (`rotormodal-channels: force [N] *123.4; ...`) and
//! reads them back, so its own recordings are self-describing; other WAVs get names ch0, ch1, …
//! and `--scale`.

use super::RawRecording;
use crate::signal::error::SignalError;
use crate::signal::recording::Channel;
use std::path::Path;

/// Sample formats written by [`write_wav`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WavFormat {
    /// 16-bit integer PCM.
    Int16,
    /// 24-bit integer PCM.
    Int24,
    /// 32-bit IEEE float.
    Float32,
}

const TAG: &str = "rotormodal-channels:";
/// Refuse more samples than fit comfortably in memory as f64 (2 GiB).
const MAX_SAMPLES: u64 = 1 << 28;

fn fail(path: &str, m: impl Into<String>) -> SignalError {
    SignalError::format(path, m)
}

/// The ICMT comment of a LIST/INFO chunk, if any (hound skips unknown chunks).
fn comment(bytes: &[u8]) -> Option<String> {
    if bytes.len() < 12 || &bytes[0..4] != b"RIFF" || &bytes[8..12] != b"WAVE" {
        return None;
    }
    let mut p = 12;
    while p + 8 <= bytes.len() {
        let id = &bytes[p..p + 4];
        let size = u32::from_le_bytes(bytes[p + 4..p + 8].try_into().ok()?) as usize;
        let body = bytes.get(p + 8..(p + 8).checked_add(size)?.min(bytes.len()))?;
        if id == b"LIST" && body.len() >= 4 && &body[0..4] == b"INFO" {
            let mut q = 4;
            while q + 8 <= body.len() {
                let sid = &body[q..q + 4];
                let sz = u32::from_le_bytes(body[q + 4..q + 8].try_into().ok()?) as usize;
                let text = body.get(q + 8..(q + 8 + sz).min(body.len()))?;
                if sid == b"ICMT" {
                    return Some(
                        String::from_utf8_lossy(text)
                            .trim_end_matches('\0')
                            .to_string(),
                    );
                }
                q += 8 + sz + (sz & 1);
            }
        }
        p += 8 + size + (size & 1);
    }
    None
}

/// The `data` chunk's bytes (hound has checked the header; the samples are decoded here in
/// one pass, which is many times faster than a per-sample iterator).
fn data_chunk(bytes: &[u8]) -> Option<&[u8]> {
    let mut p = 12;
    while p + 8 <= bytes.len() {
        let size = u32::from_le_bytes(bytes[p + 4..p + 8].try_into().ok()?) as usize;
        if &bytes[p..p + 4] == b"data" {
            return Some(&bytes[p + 8..(p + 8).saturating_add(size).min(bytes.len())]);
        }
        p += 8 + size + (size & 1);
    }
    None
}

fn decode(
    bytes: &[u8],
    expected: usize,
    width: usize,
    f: impl Fn(&[u8]) -> f64,
) -> Option<Vec<f64>> {
    let d = data_chunk(bytes)?;
    if d.len() < expected * width {
        return None;
    }
    Some(d[..expected * width].chunks_exact(width).map(f).collect())
}

fn truncated(name: &str, expected: usize, bytes: &[u8]) -> SignalError {
    let have = data_chunk(bytes).map_or(0, |d| d.len());
    fail(name, format!("data truncated: the header declares {expected} samples, the file holds {have} bytes of sample data"))
}

/// (name, unit, scale) per channel from our comment.
fn channel_info(c: &str, n: usize) -> Option<Vec<(String, String, f64)>> {
    let rest = c.strip_prefix(TAG)?;
    let items: Vec<(String, String, f64)> = rest
        .split(';')
        .filter(|s| !s.trim().is_empty())
        .map(|item| {
            let item = item.trim();
            let (head, scale) = item.rsplit_once('*')?;
            let scale: f64 = scale.trim().parse().ok()?;
            let (name, unit) = match (head.find('['), head.rfind(']')) {
                (Some(a), Some(b)) if b > a => (
                    head[..a].trim().to_string(),
                    head[a + 1..b].trim().to_string(),
                ),
                _ => (head.trim().to_string(), String::new()),
            };
            Some((name, unit, scale))
        })
        .collect::<Option<_>>()?;
    (items.len() == n).then_some(items)
}

/// (format tag, channels, sample rate, bits per sample) of the fmt chunk; the format tag of
/// WAVE_FORMAT_EXTENSIBLE (0xFFFE) is its sub-format's.
fn fmt_chunk(bytes: &[u8]) -> Option<(u16, u16, u32, u16)> {
    if bytes.len() < 12 || &bytes[0..4] != b"RIFF" || &bytes[8..12] != b"WAVE" {
        return None;
    }
    let mut p = 12;
    while p + 8 <= bytes.len() {
        let size = u32::from_le_bytes(bytes[p + 4..p + 8].try_into().ok()?) as usize;
        if &bytes[p..p + 4] == b"fmt " {
            let b = bytes.get(p + 8..p + 8 + size.max(16))?;
            let u16_at = |k: usize| u16::from_le_bytes([b[k], b[k + 1]]);
            let mut tag = u16_at(0);
            if tag == 0xFFFE && b.len() >= 26 {
                tag = u16_at(24);
            }
            let rate = u32::from_le_bytes(b[4..8].try_into().ok()?);
            return Some((tag, u16_at(2), rate, u16_at(14)));
        }
        p += 8 + size + (size & 1);
    }
    None
}

/// Channels, sample rate (Hz) and interleaved samples of a decoded WAV.
type Decoded = (usize, u32, Vec<f64>);

/// A 64-bit IEEE float WAV (format 3, 64 bits), decoded here.
fn read_float64(bytes: &[u8], name: &str) -> Option<Result<Decoded, SignalError>> {
    let (tag, channels, rate, bits) = fmt_chunk(bytes)?;
    if tag != 3 || bits != 64 {
        return None;
    }
    let n = channels as usize;
    if n == 0 {
        return Some(Err(fail(name, "the WAV header declares 0 channels")));
    }
    if rate == 0 {
        return Some(Err(fail(
            name,
            "the WAV header declares a sample rate of 0 Hz",
        )));
    }
    let d = data_chunk(bytes)?;
    let frames = d.len() / (8 * n);
    if (frames * n) as u64 > MAX_SAMPLES {
        return Some(Err(fail(name, format!("{} samples; recordings of more than {MAX_SAMPLES} samples are not read (cut it into hits first)", frames * n))));
    }
    let data = d[..frames * n * 8]
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect();
    Some(Ok((n, rate, data)))
}

pub(crate) fn read(path: &Path, name: &str) -> Result<RawRecording, SignalError> {
    let bytes = std::fs::read(path).map_err(|e| SignalError::Io {
        path: name.to_string(),
        source: e,
    })?;
    if let Some(r) = read_float64(&bytes, name) {
        let (n, rate, data) = r?;
        return Ok(recording(name, &bytes, n, rate, &data, None));
    }
    let reader = hound::WavReader::new(std::io::Cursor::new(&bytes))
        .map_err(|e| fail(name, format!("not a readable WAV file: {e}")))?;
    let spec = reader.spec();
    let n = spec.channels as usize;
    if n == 0 {
        return Err(fail(name, "the WAV header declares 0 channels"));
    }
    if spec.sample_rate == 0 {
        return Err(fail(name, "the WAV header declares a sample rate of 0 Hz"));
    }
    let frames = reader.duration() as u64;
    if frames * n as u64 > MAX_SAMPLES {
        return Err(fail(name, format!("{} samples; recordings of more than {MAX_SAMPLES} samples are not read (cut it into hits first)", frames * n as u64)));
    }
    let expected = frames as usize * n;
    let bits = spec.bits_per_sample;
    let (data, full_scale) = match (spec.sample_format, bits) {
        (hound::SampleFormat::Float, 32) => (
            decode(&bytes, expected, 4, |b| {
                f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64
            })
            .ok_or_else(|| truncated(name, expected, &bytes))?,
            None,
        ),
        (hound::SampleFormat::Float, b) => {
            return Err(fail(
                name,
                format!("float WAV with {b} bits per sample; expected 32"),
            ))
        }
        (hound::SampleFormat::Int, 8 | 16 | 24 | 32) => {
            let scale = 1.0 / (1u64 << (bits - 1)) as f64;
            let d = match bits {
                // 8-bit WAV is unsigned, offset by 128.
                8 => decode(&bytes, expected, 1, |b| (b[0] as f64 - 128.0) * scale),
                16 => decode(&bytes, expected, 2, |b| {
                    i16::from_le_bytes([b[0], b[1]]) as f64 * scale
                }),
                24 => decode(&bytes, expected, 3, |b| {
                    (i32::from_le_bytes([0, b[0], b[1], b[2]]) >> 8) as f64 * scale
                }),
                _ => decode(&bytes, expected, 4, |b| {
                    i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64 * scale
                }),
            };
            // The largest positive code, as a fraction of full scale.
            (
                d.ok_or_else(|| truncated(name, expected, &bytes))?,
                Some(1.0 - scale),
            )
        }
        (_, b) => {
            return Err(fail(
                name,
                format!("{b}-bit integer WAV; expected 8, 16, 24 or 32 bits"),
            ))
        }
    };
    Ok(recording(
        name,
        &bytes,
        n,
        spec.sample_rate,
        &data,
        full_scale,
    ))
}

/// The channels of interleaved samples, named and scaled by our comment where there is one.
fn recording(
    name: &str,
    bytes: &[u8],
    n: usize,
    sample_rate: u32,
    data: &[f64],
    full_scale: Option<f64>,
) -> RawRecording {
    let info = comment(bytes).and_then(|c| channel_info(&c, n));
    let named = info.is_some();
    let channels = (0..n)
        .map(|c| {
            let (nm, unit, k) = info
                .as_ref()
                .map_or((format!("ch{c}"), String::new(), 1.0), |v| v[c].clone());
            Channel {
                full_scale: full_scale.map(|f| f * k.abs()),
                ..Channel::unassigned(
                    nm,
                    unit,
                    data.iter().skip(c).step_by(n).map(|x| x * k).collect(),
                )
            }
        })
        .collect();
    RawRecording {
        source: name.to_string(),
        sample_rate_hz: sample_rate as f64,
        channels,
        named,
        axes: Vec::new(),
        notes: Vec::new(),
    }
}

/// Writes channels as a WAV file, each scaled so that `full_scale[c]` maps to digital full
/// scale, with names, units and scales in a LIST/INFO/ICMT comment.
///
/// # Errors
/// [`SignalError::Write`] when the file cannot be written (or the encoder refuses the
/// samples).
pub fn write_wav(
    path: &Path,
    sample_rate_hz: u32,
    channels: &[(&str, &str, &[f64])],
    full_scale: &[f64],
    format: WavFormat,
) -> Result<(), SignalError> {
    let name = path.display().to_string();
    // hound's errors are I/O errors or refusals of the samples; either way this write failed.
    let encode = |e: hound::Error| SignalError::Write {
        path: name.clone(),
        source: match e {
            hound::Error::IoError(e) => e,
            other => std::io::Error::other(other.to_string()),
        },
    };
    let io = |e: std::io::Error| SignalError::Write {
        path: name.clone(),
        source: e,
    };
    let len = channels.first().map_or(0, |c| c.2.len());
    let (bits_per_sample, sample_format) = match format {
        WavFormat::Int16 => (16, hound::SampleFormat::Int),
        WavFormat::Int24 => (24, hound::SampleFormat::Int),
        WavFormat::Float32 => (32, hound::SampleFormat::Float),
    };
    let spec = hound::WavSpec {
        channels: channels.len() as u16,
        sample_rate: sample_rate_hz,
        bits_per_sample,
        sample_format,
    };
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut w = hound::WavWriter::new(&mut buf, spec).map_err(encode)?;
        let max = match format {
            WavFormat::Int16 => (1i64 << 15) - 1,
            WavFormat::Int24 => (1i64 << 23) - 1,
            WavFormat::Float32 => 0,
        };
        for i in 0..len {
            for (c, ch) in channels.iter().enumerate() {
                let v = ch.2[i] / full_scale[c];
                let r = match format {
                    WavFormat::Float32 => w.write_sample(v as f32),
                    _ => w.write_sample(
                        ((v * (max + 1) as f64).round() as i64).clamp(-max - 1, max) as i32,
                    ),
                };
                r.map_err(encode)?;
            }
        }
        w.finalize().map_err(encode)?;
    }
    let mut bytes = buf.into_inner();
    append_comment(&mut bytes, channels, full_scale);
    std::fs::write(path, bytes).map_err(io)
}

/// Appends the LIST/INFO/ICMT chunk naming each channel, its unit and its full scale, and
/// fixes the RIFF size.
fn append_comment(bytes: &mut Vec<u8>, channels: &[(&str, &str, &[f64])], full_scale: &[f64]) {
    // Integer codes are fractions of 2^(bits−1); the reader multiplies them back by full_scale.
    let text = format!(
        "{TAG} {}",
        channels
            .iter()
            .zip(full_scale)
            .map(|(c, f)| format!("{} [{}] *{:e}", c.0, c.1, f))
            .collect::<Vec<_>>()
            .join("; ")
    );
    let mut icmt = text.into_bytes();
    icmt.push(0);
    if icmt.len() % 2 == 1 {
        icmt.push(0);
    }
    let mut list = b"INFO".to_vec();
    list.extend(b"ICMT");
    list.extend((icmt.len() as u32).to_le_bytes());
    list.extend(icmt);
    bytes.extend(b"LIST");
    bytes.extend((list.len() as u32).to_le_bytes());
    bytes.extend(list);
    let riff = (bytes.len() - 8) as u32;
    bytes[4..8].copy_from_slice(&riff.to_le_bytes());
}
