use crate::signal::io::{write_wav, WavFormat};
use crate::signal::SignalError;
use std::io::Write;
use std::path::Path;

/// File formats of synthetic recordings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputFormat {
    /// WAV, 16-bit PCM, per-channel scale in the LIST/INFO comment.
    Wav16,
    /// WAV, 24-bit PCM.
    Wav24,
    /// WAV, 32-bit float.
    WavF32,
    /// CSV with `time_s`, `force [N]`, `acceleration [m/s^2]`.
    Csv,
}

/// Writes `time_s, force [N], acceleration [m/s^2]` as CSV (9 significant digits).
///
/// # Errors
/// [`SignalError::Write`] when the file cannot be written.
pub fn write_csv(
    path: &Path,
    sample_rate_hz: f64,
    force: &[f64],
    accel: &[f64],
) -> Result<(), SignalError> {
    let io = |e: std::io::Error| SignalError::Write {
        path: path.display().to_string(),
        source: e,
    };
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
    writeln!(w, "time_s,force [N],acceleration [m/s^2]").map_err(io)?;
    for (k, (f, a)) in force.iter().zip(accel).enumerate() {
        writeln!(w, "{:.9e},{:.9e},{:.9e}", k as f64 / sample_rate_hz, f, a).map_err(io)?;
    }
    w.flush().map_err(io)
}

/// Writes a force/acceleration pair in `format`; WAV full scale is 1.05 × each channel's peak
/// unless `full_scale` gives it.
///
/// # Errors
/// [`SignalError::Write`] when the file cannot be written.
pub fn write_recording(
    path: &Path,
    format: OutputFormat,
    sample_rate_hz: f64,
    force: &[f64],
    accel: &[f64],
    full_scale: Option<[f64; 2]>,
) -> Result<(), SignalError> {
    let peak = |x: &[f64]| x.iter().map(|v| v.abs()).fold(0.0, f64::max).max(1e-30) * 1.05;
    let fs = full_scale.unwrap_or([peak(force), peak(accel)]);
    let wav = |fmt| {
        write_wav(
            path,
            sample_rate_hz.round() as u32,
            &[("force", "N", force), ("acceleration", "m/s^2", accel)],
            &fs,
            fmt,
        )
    };
    match format {
        OutputFormat::Wav16 => wav(WavFormat::Int16),
        OutputFormat::Wav24 => wav(WavFormat::Int24),
        OutputFormat::WavF32 => wav(WavFormat::Float32),
        OutputFormat::Csv => write_csv(path, sample_rate_hz, force, accel),
    }
}

/// Writes any number of channels `(name, unit, samples)` in `format`: CSV with `time_s` and
/// `name [unit]` columns (9 significant digits), or WAV with each channel's full scale 1.05 ×
/// its peak.
///
/// # Errors
/// [`SignalError::Write`] when the file cannot be written.
pub fn write_channels(
    path: &Path,
    format: OutputFormat,
    sample_rate_hz: f64,
    channels: &[(&str, &str, &[f64])],
) -> Result<(), SignalError> {
    let peak = |x: &[f64]| x.iter().map(|v| v.abs()).fold(0.0, f64::max).max(1e-30) * 1.05;
    let fs: Vec<f64> = channels.iter().map(|c| peak(c.2)).collect();
    let wav = |fmt| write_wav(path, sample_rate_hz.round() as u32, channels, &fs, fmt);
    match format {
        OutputFormat::Wav16 => wav(WavFormat::Int16),
        OutputFormat::Wav24 => wav(WavFormat::Int24),
        OutputFormat::WavF32 => wav(WavFormat::Float32),
        OutputFormat::Csv => {
            let io = |e: std::io::Error| SignalError::Write {
                path: path.display().to_string(),
                source: e,
            };
            let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
            let head: Vec<String> = channels
                .iter()
                .map(|(n, u, _)| format!("{n} [{u}]"))
                .collect();
            writeln!(w, "time_s,{}", head.join(",")).map_err(io)?;
            let n = channels.first().map_or(0, |c| c.2.len());
            for k in 0..n {
                write!(w, "{:.9e}", k as f64 / sample_rate_hz).map_err(io)?;
                for c in channels {
                    write!(w, ",{:.9e}", c.2[k]).map_err(io)?;
                }
                writeln!(w).map_err(io)?;
            }
            w.flush().map_err(io)
        }
    }
}
