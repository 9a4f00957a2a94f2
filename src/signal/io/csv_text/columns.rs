//! Which columns of a text recording are no signal: the time column (by its name, its unit
//! or its timestamps) and a column that numbers the samples (`Sample`, `index`, `n`, `#`).

use super::super::ReadOptions;
use crate::setting::Setting;
use crate::signal::error::SignalError;

/// The names a time column goes by (any case; with `_s`, `_ms`, `_us` or a unit).
pub(super) const TIME_NAMES: [&str; 14] = [
    "time",
    "t",
    "x_value",
    "seconds",
    "sec",
    "x-axis",
    "x axis",
    "timestamp",
    "time stamp",
    "datetime",
    "date/time",
    "date time",
    "date_time",
    "zeit",
];

/// The names a column that numbers the samples goes by (any case).
const INDEX_NAMES: [&str; 12] = [
    "sample",
    "samples",
    "sample no",
    "sample_no",
    "sample number",
    "sample index",
    "index",
    "idx",
    "n",
    "#",
    "nr",
    "no.",
];

/// The names a time column may have, for a message.
pub(super) fn time_names() -> String {
    let quoted: Vec<String> = TIME_NAMES.iter().map(|n| format!("`{n}`")).collect();
    format!(
        "{} (any case, with `_s`, `_ms` or `_us` or a unit such as `Time [s]`), or a column of timestamps",
        quoted.join(", ")
    )
}

/// The column that numbers the samples: named as one (`Sample`, `index`, `n`, `#`) and
/// counting up by exactly one from its first value. Such a column is no response: analysed
/// as one it is a ramp whose spectrum is all leakage.
pub(super) fn index_column(names: &[String], columns: &[Vec<f64>]) -> Option<usize> {
    (0..names.len()).find(|&c| {
        let n = names[c].trim().to_ascii_lowercase();
        let x = &columns[c];
        INDEX_NAMES.contains(&n.as_str())
            && x.len() >= 2
            && x.iter().enumerate().all(|(i, v)| *v == x[0] + i as f64)
    })
}

/// The factor to seconds if `name`/`unit` mark a time column.
pub(super) fn time_factor(name: &str, unit: &str) -> Option<f64> {
    let n = name.to_ascii_lowercase();
    let u = unit.to_ascii_lowercase();
    let base = TIME_NAMES;
    let (stem, suffix) = match n.rsplit_once('_') {
        Some((a, b)) if ["s", "ms", "us"].contains(&b) => (a.to_string(), b.to_string()),
        _ => (n.clone(), String::new()),
    };
    if !base.contains(&stem.as_str()) {
        return None;
    }
    match (suffix.as_str(), u.as_str()) {
        ("ms", _) | (_, "ms") => Some(1e-3),
        ("us", _) | (_, "us") | (_, "µs") => Some(1e-6),
        _ => Some(1.0),
    }
}

/// A sample-index column `column` without a time column: the samples are read at the given
/// sample rate (noted), or refused without one.
pub(super) fn sample_index_rate(
    column: &str,
    o: &ReadOptions,
    name: &str,
    notes: &mut Vec<String>,
) -> Result<(), SignalError> {
    match o.sample_rate_hz {
        Some(r) => {
            notes.push(format!(
                "column `{column}` numbers the samples (it is not analysed); they are read at {} {r} Hz",
                Setting::SampleRate
            ));
            Ok(())
        }
        None => Err(SignalError::format(
            name,
            format!(
                "column `{column}` numbers the samples and states no sample rate: a time column (named {}) or {} is needed",
                time_names(),
                Setting::SampleRate
            ),
        )),
    }
}
