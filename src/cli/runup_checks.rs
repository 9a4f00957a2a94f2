//! `runup`'s checks of what the user typed and its warnings about what reading found: each
//! names the flag the user gave, not the library's field.

use super::UsageError;
use anyhow::Result;
use rotormodal::signal::Recording;

/// A `--at COL=M` whose COL names no response channel would be silently unused: refused,
/// naming the channels there are.
pub(super) fn refuse_unknown_at(at: &[String], rec: &Recording, responses: &[&str]) -> Result<()> {
    for s in at {
        let (k, _) = s
            .split_once('=')
            .ok_or_else(|| UsageError(format!("--at {s}: expected COL=M")))?;
        if !responses.iter().any(|r| r.eq_ignore_ascii_case(k.trim())) {
            return Err(UsageError(format!(
                "--at {s}: no response channel `{}` in {}; the response channels are {}",
                k.trim(),
                rec.source,
                responses.join(", ")
            ))
            .into());
        }
    }
    Ok(())
}

/// What reading said, worded for a run-up (the reader calls the channel it was asked to set
/// apart the force: here it is the tachometer), and a `--sample-rate` the file overrode.
pub(super) fn warn_reading(rec: &Recording, sample_rate: Option<f64>) {
    if super::progress::quiet() {
        return;
    }
    for n in &rec.notes {
        eprintln!(
            "warning: {}: {}",
            rec.source,
            n.replace("the force channel", "the tachometer channel")
        );
    }
    if let Some(fs) = sample_rate {
        if (rec.sample_rate_hz - fs).abs() > 1e-9 * fs.abs() {
            eprintln!(
                "warning: --sample-rate {fs} not used: {} states its own rate, {} Hz",
                rec.source, rec.sample_rate_hz
            );
        }
    }
}

/// A model error about a position that is not a node, worded with what the user typed:
/// `unbalance` for the unbalance's position, `response` for a channel's (the model names
/// its own fields, `unbalance position`, `response position`).
pub(super) fn flag_of_position(
    e: rotormodal::model::ModelError,
    unbalance: &str,
    response: &str,
) -> anyhow::Error {
    if let rotormodal::model::ModelError::Invalid {
        field,
        expected,
        found,
    } = &e
    {
        let flag = match field.as_str() {
            "unbalance position" => Some(unbalance),
            "response position" => Some(response),
            _ => None,
        };
        if let Some(flag) = flag {
            return UsageError(format!("{flag}: expected {expected}, found {found}")).into();
        }
    }
    e.into()
}

/// A shaft speed above which a once-per-revolution reading is doubted, rpm: beyond the
/// turbochargers' (up to about 100 000 rpm) a wheel of several marks read as one per
/// revolution is the likelier cause.
const IMPLAUSIBLE_RPM: f64 = 100_000.0;

/// Least mean turn-free share Re Σ a_k ā_{k−1} / Σ |a_k|² of the first tracked order's
/// phasor from one revolution to the next, on the best channel, for the speed to be taken as
/// the shaft's: an order locked to the running speed turns by a few degrees per revolution
/// (8° through the exciter's critical: 0.99); a speed k times the shaft's puts the 1× at
/// order 1/k, which turns by 360°/k per revolution (k = 2: −1), and noise gives 0.
const LOCKED: f64 = 0.5;

/// A warning where the speed the tachometer gives looks like a multiple or a fraction of the
/// shaft's: a top speed above [`IMPLAUSIBLE_RPM`], or the first tracked order not steady
/// from one revolution to the next on any channel ([`LOCKED`]).
pub(super) fn warn_pulses_per_rev(
    source: &str,
    pulses_per_rev: usize,
    res: &rotormodal::order::RunupAnalysis,
) {
    if super::progress::quiet() {
        return;
    }
    let top = res
        .profile
        .speeds_rpm()
        .iter()
        .fold(0.0_f64, |m, &v| m.max(v));
    if top > IMPLAUSIBLE_RPM {
        eprintln!(
            "warning: {source}: the tachometer gives up to {top:.0} rpm with --pulses-per-rev {pulses_per_rev}: if its wheel has several marks, give their number with --pulses-per-rev N"
        );
    }
    let locked = res
        .channels
        .iter()
        .map(|ch| {
            let a: Vec<num_complex::Complex64> = ch
                .track
                .points
                .iter()
                .filter_map(|p| p.phasors.first().copied())
                .collect();
            let lag: num_complex::Complex64 = a.windows(2).map(|w| w[1] * w[0].conj()).sum();
            let power: f64 = a.iter().skip(1).map(|z| z.norm_sqr()).sum();
            if power > 0.0 {
                lag.re / power
            } else {
                1.0
            }
        })
        .fold(f64::MIN, f64::max);
    if res.channels.iter().all(|c| c.track.points.len() > 8) && locked < LOCKED {
        eprintln!(
            "warning: {source}: order {} is not steady from one revolution to the next on any channel (its phasor keeps {:.2} of itself per revolution; one locked to the speed keeps about 1): is --pulses-per-rev {pulses_per_rev} right for this tachometer (k marks read as one make the speed k times the shaft's)?",
            res.channels.first().and_then(|c| c.track.orders.first()).copied().unwrap_or(1.0),
            locked
        );
    }
}
