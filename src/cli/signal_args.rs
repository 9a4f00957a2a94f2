//! Arguments shared by the commands that read recordings.

use super::UsageError;
use clap::{Args, ValueEnum};
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{ForceChannel, ReadOptions, Selector, TimeUnit};
use rotormodal::signal::window::WindowKind;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindowArg {
    /// e^{−t/τ} ending at --exp-end (hammer tests; its added damping is corrected).
    Exp,
    Hann,
    Flattop,
    Rect,
}

#[derive(Args, Debug, Clone)]
pub struct SignalArgs {
    /// What the recording read from standard input (`-`) is.
    #[arg(long, value_enum)]
    pub input_format: Option<InputFormat>,
    /// The force (hammer) channel, by name or 0-based column index, or `none` for a
    /// response-only recording (default: a channel named like force/hammer/F; for unnamed
    /// WAV/.npy channels the first).
    #[arg(long, value_name = "COL|none")]
    pub force: Option<String>,
    /// Response channel(s), by name or index (default: every other channel). Repeatable.
    #[arg(long, value_name = "COL")]
    pub response: Vec<String>,
    /// Sample rate, Hz, for files that do not state it (CSV without a time column, .npy).
    #[arg(long, allow_negative_numbers = true, value_name = "HZ")]
    pub sample_rate: Option<f64>,
    /// Unit of a text file's time column where its header does not state one (`time_ms`,
    /// `Time [ms]` are read as they say).
    #[arg(long, value_enum, value_name = "s|ms|us")]
    pub time_unit: Option<TimeUnitArg>,
    /// Multiply a channel by a sensitivity factor, e.g. `--scale 1=9.81` (g to m/s²). Repeatable.
    #[arg(long, value_name = "COL=FACTOR")]
    pub scale: Vec<String>,
    /// Lower end of the band searched for peaks, Hz.
    #[arg(long, allow_negative_numbers = true, value_name = "HZ")]
    pub fmin: Option<f64>,
    /// Upper end of the band, Hz (default: where the force spectrum has fallen 20 dB, or the
    /// Nyquist frequency without a force channel).
    #[arg(long, allow_negative_numbers = true, value_name = "HZ")]
    pub fmax: Option<f64>,
    /// Response window.
    #[arg(long, value_enum, default_value_t = WindowArg::Exp)]
    pub window: WindowArg,
    /// Value of the exponential window at the record end.
    #[arg(
        long,
        allow_negative_numbers = true,
        default_value_t = rotormodal::signal::spectrum::DEFAULT_EXP_END,
        value_name = "FRACTION"
    )]
    pub exp_end: f64,
    /// FFT length as a multiple of the record (zero padding).
    #[arg(long, default_value_t = rotormodal::signal::spectrum::SpectrumOptions::default().zero_pad, value_name = "K")]
    pub zero_pad: usize,
    /// Minimum prominence of a peak over its flanking minima, dB.
    #[arg(
        long,
        allow_negative_numbers = true,
        default_value_t = rotormodal::signal::peaks::PeakOptions::default().min_prominence_db,
        value_name = "DB"
    )]
    pub min_prominence: f64,
    /// Minimum height of a peak over the noise floor, dB.
    #[arg(
        long,
        allow_negative_numbers = true,
        default_value_t = rotormodal::signal::peaks::PeakOptions::default().min_height_db,
        value_name = "DB"
    )]
    pub min_height: f64,
    /// Longest record kept after each hit, s (default: up to the next hit).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub record: Option<f64>,
}

impl SignalArgs {
    pub fn read_options(&self) -> Result<ReadOptions, UsageError> {
        let mut scale = Vec::new();
        for s in &self.scale {
            let (c, f) = s
                .split_once('=')
                .ok_or_else(|| UsageError(format!("--scale {s}: expected COL=FACTOR")))?;
            let f: f64 = f.trim().parse().map_err(|_| {
                UsageError(format!(
                    "--scale {s}: expected a number after =, found `{f}`"
                ))
            })?;
            scale.push((Selector::parse(c), f));
        }
        if let Some(r) = self.sample_rate {
            if !(r.is_finite() && r > 0.0) {
                return Err(UsageError(format!(
                    "--sample-rate: expected a positive number of Hz, found {r}"
                )));
            }
        }
        Ok(ReadOptions {
            time_unit: self.time_unit.map(|u| match u {
                TimeUnitArg::S => TimeUnit::Seconds,
                TimeUnitArg::Ms => TimeUnit::Milliseconds,
                TimeUnitArg::Us => TimeUnit::Microseconds,
            }),
            sample_rate_hz: self.sample_rate,
            force: self
                .force
                .as_deref()
                .map_or(ForceChannel::Auto, ForceChannel::parse),
            response: self.response.iter().map(|s| Selector::parse(s)).collect(),
            scale,
        })
    }

    pub fn chain_options(&self, count: Option<usize>) -> Result<ChainOptions, UsageError> {
        if !(self.exp_end > 0.0 && self.exp_end <= 1.0) {
            return Err(UsageError(format!(
                "--exp-end: expected a fraction in (0, 1], found {}",
                self.exp_end
            )));
        }
        if self.zero_pad == 0 || self.zero_pad > 64 {
            return Err(UsageError(format!(
                "--zero-pad: expected 1 to 64, found {}",
                self.zero_pad
            )));
        }
        for (flag, v) in [("--fmin", self.fmin), ("--fmax", self.fmax)] {
            if let Some(v) = v {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(UsageError(format!(
                        "{flag}: expected a frequency of at least 0 Hz, found {v}"
                    )));
                }
            }
        }
        if let (Some(a), Some(b)) = (self.fmin, self.fmax) {
            if !(a < b) {
                return Err(UsageError(format!("--fmin {a} must be below --fmax {b}")));
            }
        }
        let mut o = ChainOptions::default();
        o.spectrum.window = match self.window {
            WindowArg::Exp => WindowKind::Exponential {
                end_value: self.exp_end,
            },
            WindowArg::Hann => WindowKind::Hann,
            WindowArg::Flattop => WindowKind::FlatTop,
            WindowArg::Rect => WindowKind::Rectangular,
        };
        o.spectrum.zero_pad = self.zero_pad;
        o.peaks.fmin_hz = self.fmin;
        o.peaks.fmax_hz = self.fmax;
        o.peaks.count = count;
        o.peaks.min_prominence_db = self.min_prominence;
        o.peaks.min_height_db = self.min_height;
        o.hits.record_s = self.record;
        Ok(o)
    }
}

/// `--time-unit`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeUnitArg {
    S,
    Ms,
    Us,
}

/// `--input-format`: what a recording read from standard input (`-`) is.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputFormat {
    Csv,
    Tsv,
    Txt,
    Wav,
    Lvm,
    Npy,
    Uff,
}

/// The name standard input (`-`) has in outputs and messages.
pub const STDIN_NAME: &str = "standard input";

/// The recordings of a command line: each file to read and the name it goes by, with `-`
/// copied to a file (in a folder that lives as long as this value) and named
/// [`STDIN_NAME`].
pub struct Recordings {
    _stdin: Option<tempfile::TempDir>,
    /// (file to read, name in outputs and messages).
    pub files: Vec<(std::path::PathBuf, String)>,
}

impl Recordings {
    /// Each recording read by `read`, under its name.
    pub fn read(
        &self,
        read: &ReadOptions,
    ) -> Result<
        Vec<(std::path::PathBuf, rotormodal::signal::io::Input)>,
        rotormodal::signal::SignalError,
    > {
        self.files
            .iter()
            .map(|(p, name)| {
                let input = rotormodal::signal::io::read_as(p, name, read)?;
                Ok((std::path::PathBuf::from(name), input))
            })
            .collect()
    }
}

/// `files` with a `-` replaced by a file holding standard input, named `stdin.EXT` by
/// `format`, which `-` requires. A file given twice (`-` included) is refused: its hits would
/// count as two excitation points.
pub fn with_stdin(
    files: &[std::path::PathBuf],
    format: Option<InputFormat>,
) -> anyhow::Result<Recordings> {
    use anyhow::Context;
    // One file by two paths (`a.csv`, `./a.csv`, a link) is still one file.
    let same = |f: &std::path::PathBuf| {
        if f.as_os_str() == "-" {
            f.clone()
        } else {
            std::fs::canonicalize(f).unwrap_or_else(|_| f.clone())
        }
    };
    let keys: Vec<std::path::PathBuf> = files.iter().map(same).collect();
    for (i, f) in files.iter().enumerate() {
        if let Some(k) = keys[..i].iter().position(|k| *k == keys[i]) {
            let name = if f.as_os_str() == "-" {
                format!("`-` ({STDIN_NAME})")
            } else if files[k] == *f {
                f.display().to_string()
            } else {
                format!("{} (the file {} is)", f.display(), files[k].display())
            };
            return Err(UsageError(format!(
                "{name} is given twice; each recording is read once (one excitation point)"
            ))
            .into());
        }
    }
    let named = |f: &std::path::PathBuf| (f.clone(), f.display().to_string());
    if !files.iter().any(|f| f.as_os_str() == "-") {
        if format.is_some() {
            return Err(UsageError(
                "--input-format says what standard input (`-`) is, and no `-` is given; a file's type is its extension".into(),
            )
            .into());
        }
        return Ok(Recordings {
            _stdin: None,
            files: files.iter().map(named).collect(),
        });
    }
    let Some(format) = format else {
        return Err(UsageError(
            "`-` reads a recording from standard input: say what it is with --input-format (csv, tsv, txt, wav, lvm, npy, uff)".into(),
        )
        .into());
    };
    let ext = format
        .to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default();
    let dir = tempfile::tempdir().context("cannot make a folder for standard input")?;
    let path = dir.path().join(format!("stdin.{ext}"));
    let mut out = std::fs::File::create(&path)
        .with_context(|| format!("cannot make a file for {STDIN_NAME}"))?;
    std::io::copy(&mut std::io::stdin().lock(), &mut out).context("cannot read standard input")?;
    let files = files
        .iter()
        .map(|f| {
            if f.as_os_str() == "-" {
                (path.clone(), STDIN_NAME.to_string())
            } else {
                named(f)
            }
        })
        .collect();
    Ok(Recordings {
        _stdin: Some(dir),
        files,
    })
}
