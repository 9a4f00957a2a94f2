//! Readers, chosen by file extension, into one [`Recording`] (or measured FRFs for UFF 58).

mod csv_text;
mod lvm;
mod npy;
mod uff;
mod uff55;
mod uff_binary;
mod uff_units;
mod units;
mod wav;

use super::error::SignalError;
use super::recording::{Channel, MeasuredFrf, Recording, Role};
use crate::setting::Setting;
use std::path::Path;

pub use uff55::{read_uff_modes, UffMode};
pub use wav::{write_wav, WavFormat};

/// A channel named on the command line, by name or 0-based index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Selector {
    /// 0-based column (or channel) index.
    Index(usize),
    /// Channel name as the file gives it (case-insensitive).
    Name(String),
}

/// Which channel is the hammer force.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum ForceChannel {
    /// A channel named like force/hammer/F; in a named file without one, a channel that looks
    /// like a hammer (short pulses on a quiet baseline); in an unnamed file, the first.
    #[default]
    Auto,
    /// None: the file holds responses only (an accelerometer-only test).
    None,
    /// This channel.
    Channel(Selector),
}

impl ForceChannel {
    /// `none` (any case) is [`ForceChannel::None`]; anything else a channel by index or name.
    pub fn parse(s: &str) -> ForceChannel {
        if s.trim().eq_ignore_ascii_case("none") {
            ForceChannel::None
        } else {
            ForceChannel::Channel(Selector::parse(s))
        }
    }
}

impl Selector {
    /// An index if `s` is a whole number, else a name.
    pub fn parse(s: &str) -> Selector {
        match s.trim().parse::<usize>() {
            Ok(i) => Selector::Index(i),
            Err(_) => Selector::Name(s.trim().to_string()),
        }
    }
}

impl std::fmt::Display for Selector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Selector::Index(i) => write!(f, "{i}"),
            Selector::Name(n) => write!(f, "{n}"),
        }
    }
}

/// The unit of a text file's time column, where its header does not say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeUnit {
    /// s.
    Seconds,
    /// ms.
    Milliseconds,
    /// µs.
    Microseconds,
}

impl TimeUnit {
    /// Seconds per unit.
    pub fn seconds(self) -> f64 {
        match self {
            TimeUnit::Seconds => 1.0,
            TimeUnit::Milliseconds => 1e-3,
            TimeUnit::Microseconds => 1e-6,
        }
    }
}

/// How to read a recording.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// The time column's unit, overriding the header's (None: as the header says, seconds
    /// for a bare `time`).
    pub time_unit: Option<TimeUnit>,
    /// Required where the file states no sample rate (CSV without a time column, .npy).
    pub sample_rate_hz: Option<f64>,
    /// The force channel, or none.
    pub force: ForceChannel,
    /// Empty: every channel that is not the force or a time column.
    pub response: Vec<Selector>,
    /// Multiplies a channel's samples (sensitivity), with an optional unit it then has.
    pub scale: Vec<(Selector, f64)>,
}

/// What a file holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    /// Time histories (hammer and response channels).
    Time(Recording),
    /// FRFs measured elsewhere (UFF 58 of function type FRF).
    Frf(Vec<MeasuredFrf>),
}

/// Reads `path` by its extension: .csv .tsv .txt .dat (text), .wav, .lvm, .uff .unv, .npy.
///
/// # Errors
/// [`SignalError`] naming the file and what is wrong: an unknown extension, a malformed
/// file, a channel that is not there.
pub fn read(path: &Path, options: &ReadOptions) -> Result<Input, SignalError> {
    read_as(path, &path.display().to_string(), options)
}

/// As [`read`], with the recording named `name` in its messages and as its source (standard
/// input copied to a file is named as what the user gave, not as the copy).
///
/// # Errors
/// As [`read`].
pub fn read_as(path: &Path, name: &str, options: &ReadOptions) -> Result<Input, SignalError> {
    let name = name.to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let meta = std::fs::metadata(path).map_err(|e| SignalError::Io {
        path: name.clone(),
        source: e,
    })?;
    // Delimited text is streamed in blocks; the other formats are read whole, so they are
    // refused before reading when larger than 1 GiB (the samples would not fit either).
    let streamed = matches!(ext.as_str(), "csv" | "tsv" | "txt" | "dat");
    let limit: u64 = if streamed { 4 << 30 } else { 1 << 30 };
    if meta.len() > limit {
        return Err(SignalError::format(
            &name,
            format!("the file is {:.2} GB; {} files of more than {} GiB are not read (cut the recording into hits first)", meta.len() as f64 / 1e9, ext, limit >> 30),
        ));
    }
    if meta.is_dir() {
        return Err(SignalError::format(
            &name,
            "is a directory, not a recording; give the files in it (e.g. DIR/*.wav)",
        ));
    }
    if meta.len() == 0 {
        return Err(SignalError::format(&name, "the file is empty"));
    }
    let raw = match ext.as_str() {
        "csv" | "tsv" | "txt" | "dat" => csv_text::read(path, &name, options)?,
        "wav" => wav::read(path, &name)?,
        "lvm" => lvm::read(path, &name, options)?,
        "npy" => npy::read(path, &name, options)?,
        "uff" | "unv" => match uff::read(path, &name)? {
            uff::Uff::Frfs(f) => return Ok(Input::Frf(f)),
            uff::Uff::Time(raw) => raw,
        },
        other => {
            return Err(SignalError::format(&name, format!("unknown file type `.{other}`; expected .csv, .tsv, .txt, .dat, .wav, .lvm, .npy, .uff or .unv")))
        }
    };
    let rec = assign_roles(raw, options)?;
    rec.validate()?;
    Ok(Input::Time(rec))
}

/// A recording from samples already in memory (a script's arrays): `channels` are (name,
/// unit, samples), all of one length; roles are assigned as for a file, by `options` (the
/// names count as given when any is not of the form `chN`). `source` names it in messages.
///
/// # Errors
/// [`SignalError::Format`] for no channels, channels of unequal length or a sample rate that
/// is not positive; otherwise as the role assignment of [`read`].
pub fn recording_from_arrays(
    source: &str,
    sample_rate_hz: f64,
    channels: Vec<(String, String, Vec<f64>)>,
    options: &ReadOptions,
) -> Result<Recording, SignalError> {
    if !(sample_rate_hz.is_finite()
        && sample_rate_hz > 0.0
        && sample_rate_hz <= crate::signal::recording::MAX_SAMPLE_RATE_HZ)
    {
        return Err(SignalError::format(
            source,
            format!(
                "expected a {} above 0 and at most {:e} Hz, found {} Hz",
                Setting::SampleRate,
                crate::signal::recording::MAX_SAMPLE_RATE_HZ,
                crate::signal::recording::shown_rate(sample_rate_hz)
            ),
        ));
    }
    let len = channels.first().map(|c| c.2.len());
    if len.is_none() || channels.iter().any(|c| Some(c.2.len()) != len) {
        return Err(SignalError::format(
            source,
            "expected one or more channels of equal length",
        ));
    }
    let named = channels
        .iter()
        .any(|(n, _, _)| !(n.starts_with("ch") && n[2..].parse::<usize>().is_ok()));
    let raw = RawRecording {
        source: source.to_string(),
        sample_rate_hz,
        channels: channels
            .into_iter()
            .map(|(n, u, x)| Channel::unassigned(n, u, x))
            .collect(),
        named,
        axes: Vec::new(),
        notes: Vec::new(),
    };
    let rec = assign_roles(raw, options)?;
    rec.validate()?;
    Ok(rec)
}

/// A reader's result before roles are assigned.
pub(crate) struct RawRecording {
    pub source: String,
    pub sample_rate_hz: f64,
    pub channels: Vec<Channel>,
    /// Whether the names came from the file (CSV, LVM) or were made up (WAV, .npy).
    pub named: bool,
    /// The columns that are no signal (a time column, a sample-index column), kept in
    /// `channels` so that indices count every column of the file; they are dropped after the
    /// roles are assigned.
    pub axes: Vec<usize>,
    pub notes: Vec<String>,
}

/// A force channel by its name: a word of it (split at anything not a letter or digit, so
/// `AI 1/Hammer`, `Force [N]`, `Hammer_1` and `ch_force` all count) that names the hammer.
fn looks_like_force(name: &str) -> bool {
    let n = name.to_ascii_lowercase();
    n.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .any(|w| {
            w == "f"
                || w == "exc"
                || w == "input"
                || ["force", "hammer", "impact", "excitation", "load", "kraft"]
                    .iter()
                    .any(|k| w.starts_with(k))
        })
}

/// The one channel that looks like a hammer by its samples: short pulses on a quiet baseline
/// (under 0.5 % of the samples more than a tenth of its peak from the median), where every
/// other channel is busy at least four times as long (a response rings for seconds after a
/// hit).
fn hammer_like(channels: &[Channel], axes: &[usize]) -> Option<usize> {
    let busy = |x: &[f64]| -> f64 {
        if x.is_empty() {
            return 1.0;
        }
        let mut s: Vec<f64> = x
            .iter()
            .step_by((x.len() / 20000).max(1))
            .copied()
            .collect();
        s.sort_by(f64::total_cmp);
        let mid = s[s.len() / 2];
        let peak = x.iter().map(|v| (v - mid).abs()).fold(0.0, f64::max);
        if peak == 0.0 {
            return 1.0;
        }
        x.iter().filter(|v| (**v - mid).abs() > 0.1 * peak).count() as f64 / x.len() as f64
    };
    let duty: Vec<(usize, f64)> = (0..channels.len())
        .filter(|i| !axes.contains(i))
        .map(|i| (i, busy(&channels[i].samples)))
        .collect();
    let pulsed: Vec<&(usize, f64)> = duty.iter().filter(|(_, d)| *d < 0.005).collect();
    match pulsed.as_slice() {
        [(i, d)] if duty.len() >= 2 && duty.iter().all(|(j, e)| j == i || *e >= 4.0 * d) => {
            Some(*i)
        }
        _ => None,
    }
}

fn find(channels: &[Channel], sel: &Selector, path: &str) -> Result<usize, SignalError> {
    let names: Vec<String> = channels.iter().map(|c| c.name.clone()).collect();
    let list = names
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{i}: {n}"))
        .collect::<Vec<_>>()
        .join(", ");
    match sel {
        Selector::Index(i) if *i < channels.len() => Ok(*i),
        Selector::Index(i) => Err(SignalError::channel(
            path,
            &i.to_string(),
            format!(
                "no channel with index {i}; the file has {} ({list})",
                channels.len()
            ),
        )),
        Selector::Name(n) => channels
            .iter()
            .position(|c| c.name.eq_ignore_ascii_case(n))
            .ok_or_else(|| {
                SignalError::channel(
                    path,
                    n,
                    format!("no channel of that name; the file has {list}"),
                )
            }),
    }
}

/// `i`, unless it is the time or sample-index column (which `sel` must not select).
fn not_time(i: usize, sel: &Selector, axes: &[usize], source: &str) -> Result<usize, SignalError> {
    if axes.contains(&i) {
        Err(SignalError::channel(
            source,
            &sel.to_string(),
            "that is the time (or sample-index) column, not a signal",
        ))
    } else {
        Ok(i)
    }
}

/// Each `scale` factor applied to its channel (and to its full scale).
fn apply_scales(
    channels: &mut [Channel],
    o: &ReadOptions,
    source: &str,
    converted: &[bool],
    notes: &mut Vec<String>,
) -> Result<(), SignalError> {
    for (sel, factor) in &o.scale {
        let i = find(channels, sel, source)?;
        if converted.get(i) == Some(&true) {
            // The file's unit was converted already: a factor meant as g to m/s² would
            // apply twice.
            notes.push(format!(
                "{} {sel}={factor} multiplies `{}` in {} (the file's unit is converted on reading)",
                Setting::Scale,
                channels[i].name,
                channels[i].unit
            ));
        }
        if !(factor.is_finite() && *factor != 0.0) {
            return Err(SignalError::Options(format!(
                "{} {sel}={factor}: expected a finite non-zero factor",
                Setting::Scale
            )));
        }
        channels[i].samples.iter_mut().for_each(|x| *x *= factor);
        if let Some(fs) = channels[i].full_scale.as_mut() {
            *fs *= factor.abs();
        }
    }
    Ok(())
}

/// The force channel: as selected, none, or found (by name, by its pulses, or the first of an
/// unnamed file), with a note where it was guessed.
fn force_channel(
    channels: &[Channel],
    o: &ReadOptions,
    source: &str,
    named: bool,
    axes: &[usize],
    notes: &mut Vec<String>,
) -> Result<Option<usize>, SignalError> {
    Ok(match &o.force {
        ForceChannel::Channel(sel) => {
            Some(not_time(find(channels, sel, source)?, sel, axes, source)?)
        }
        ForceChannel::None => None,
        ForceChannel::Auto if named => {
            let by_name = channels
                .iter()
                .enumerate()
                .position(|(i, c)| !axes.contains(&i) && looks_like_force(&c.name));
            let signals = channels.len() - axes.len();
            match by_name {
                Some(i) => Some(i),
                None if signals >= 2 => match hammer_like(channels, axes) {
                    Some(i) => {
                        notes.push(format!("no channel is named as the force; `{}` looks like a hammer (short pulses on a quiet baseline) and is taken as the force (name another with {f}, or {f} none)", channels[i].name, f = Setting::Force));
                        Some(i)
                    }
                    None => {
                        notes.push(format!("no force channel recognised; analysing the responses only; name one with {}", Setting::Force));
                        None
                    }
                },
                None => None,
            }
        }
        ForceChannel::Auto if channels.len() - axes.len() >= 2 => {
            notes.push(format!("the file names no channels: the first signal channel is taken as the force and the others as responses (use {f} / {} to change, {f} none for responses only)", Setting::Response, f = Setting::Force));
            (0..channels.len()).find(|i| !axes.contains(i))
        }
        ForceChannel::Auto => None,
    })
}

fn assign_roles(raw: RawRecording, o: &ReadOptions) -> Result<Recording, SignalError> {
    let RawRecording {
        source,
        sample_rate_hz,
        mut channels,
        named,
        mut axes,
        mut notes,
    } = raw;
    let not_time = |i: usize, sel: &Selector| not_time(i, sel, &axes, &source);
    let force = force_channel(&channels, o, &source, named, &axes, &mut notes)?;
    let responses: Vec<usize> = if o.response.is_empty() {
        (0..channels.len())
            .filter(|&i| Some(i) != force && !axes.contains(&i))
            .collect()
    } else {
        o.response
            .iter()
            .map(|s| find(&channels, s, &source).and_then(|i| not_time(i, s)))
            .collect::<Result<_, _>>()?
    };
    if let Some(f) = force {
        if responses.contains(&f) {
            return Err(SignalError::Options(format!(
                "{source}: channel `{}` cannot be both the force and a response",
                channels[f].name
            )));
        }
    }
    for (i, c) in channels.iter_mut().enumerate() {
        c.role = if Some(i) == force {
            Role::Force
        } else if responses.contains(&i) {
            Role::Response
        } else {
            Role::Ignored
        };
    }
    let converted = units::channels_to_si(&mut channels, &source, &mut notes)?;
    apply_scales(&mut channels, o, &source, &converted, &mut notes)?;
    axes.sort_unstable();
    for &t in axes.iter().rev() {
        channels.remove(t);
    }
    Ok(Recording {
        source,
        sample_rate_hz,
        channels,
        notes,
    })
}

/// The sample rate from a time column, checked for uniform spacing.
pub(crate) fn rate_from_time(t: &[f64], path: &str, what: &str) -> Result<f64, SignalError> {
    if t.len() < 2 {
        return Err(SignalError::format(
            path,
            format!(
                "{what}: expected at least 2 samples to find the sample rate, found {}",
                t.len()
            ),
        ));
    }
    let n = t.len();
    // Every step against the mean step; printed times carry rounding, a real gap or jitter is
    // far larger. Only on a violation is the typical (median) step found, for the message.
    let mean = (t[n - 1] - t[0]) / (n - 1) as f64;
    let off = |step: f64, typical: f64, ti: f64| {
        (step - typical).abs() > 0.25 * typical + 1e-9 * ti.abs()
    };
    if let Some(i) = (1..n).find(|&i| t[i] - t[i - 1] <= 0.0) {
        return Err(SignalError::format(
            path,
            format!(
                "{what}: time goes backwards or stands still at sample {i} ({} then {})",
                t[i - 1],
                t[i]
            ),
        ));
    }
    if (1..n).any(|i| off(t[i] - t[i - 1], mean, t[i])) {
        let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let mid = steps.len() / 2;
        let typical = *steps.select_nth_unstable_by(mid, f64::total_cmp).1;
        if let Some(i) = (1..n).find(|&i| off(t[i] - t[i - 1], typical, t[i])) {
            return Err(SignalError::format(path, format!("{what}: non-uniform sampling at sample {i}: a step of {} s where the others are {typical} s", t[i] - t[i - 1])));
        }
    }
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    Ok(1.0 / dt)
}
