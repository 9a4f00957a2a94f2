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
    warn_marks_too_many(source, pulses_per_rev, res);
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

/// Least share of the synchronous content an integer order k > 1 (k dividing
/// `--pulses-per-rev`) must hold over order 1 — power summed over the record and the
/// channels — for the warning of [`warn_marks_too_many`]: 100 (20 dB). A shaft's 1× on a
/// rotor with unbalance is rarely 20 dB below its own 2×, while N marks counted as kN put
/// the whole 1× at order k and leave order 1 the leakage and noise (the trial's 4 marks read
/// as 8: order 1 held 1/400 of order 2's power).
const OVERCOUNTED: f64 = 100.0;

/// A warning where `--pulses-per-rev N` looks too large: an integer order k > 1 dividing N
/// holds [`OVERCOUNTED`] times the power of order 1 (N/k marks read as N halve the speed,
/// and the shaft's 1× shows at order k).
fn warn_marks_too_many(
    source: &str,
    pulses_per_rev: usize,
    res: &rotormodal::order::RunupAnalysis,
) {
    if pulses_per_rev < 2 {
        return;
    }
    let power_at = |order: usize| -> f64 {
        res.channels
            .iter()
            .map(|ch| {
                let map = &ch.track.map;
                map.orders
                    .iter()
                    .position(|&o| (o - order as f64).abs() < 1e-9)
                    .map_or(0.0, |q| {
                        map.amplitudes
                            .iter()
                            .map(|r| r.get(q).map_or(0.0, |a| a * a))
                            .sum()
                    })
            })
            .sum()
    };
    let one = power_at(1);
    let best = (2..=pulses_per_rev)
        .filter(|k| pulses_per_rev % k == 0)
        .map(|k| (k, power_at(k)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((k, p)) = best {
        if p > OVERCOUNTED * one {
            eprintln!(
                "warning: {source}: order {k} holds {:.0} times the power of order 1 over the record: with --pulses-per-rev {pulses_per_rev} the shaft's 1× looks like order {k}, the speed {k} times too low; if the wheel has {} marks, give --pulses-per-rev {}",
                p / one.max(1e-300),
                pulses_per_rev / k,
                pulses_per_rev / k
            );
        }
    }
}

/// A warning where a probe pair whirls backward over the whole record, through its criticals:
/// an unbalance drives forward whirl except between the two criticals of anisotropic supports,
/// so this is what a pair named in the wrong order (`--probes Y,X`) or a rotor turning against
/// the probes' sense gives.
pub(super) fn warn_backward_everywhere(source: &str, res: &rotormodal::order::RunupAnalysis) {
    let Some(w) = &res.whirl else { return };
    let (Some(first), Some(last)) = (w.points.first(), w.points.last()) else {
        return;
    };
    let (lo, hi) = (
        first.speed_rpm.min(last.speed_rpm),
        first.speed_rpm.max(last.speed_rpm),
    );
    let backward: f64 = w.backward_ranges_rpm.iter().map(|[a, b]| b - a).sum();
    if super::progress::quiet() || hi <= lo || backward < 0.9 * (hi - lo) {
        return;
    }
    eprintln!(
        "warning: {source}: the probe pair whirls backward over {:.0} % of the record's speeds ({lo:.0}–{hi:.0} rpm), through its criticals; an unbalance drives forward whirl except between the two criticals of anisotropic supports: are the probes given in the right order (--probes X,Y, Y 90° after X in the direction of rotation)?",
        100.0 * backward / (hi - lo)
    );
}

/// A warning where the tachometer leaves part of the record without a speed (it stops, or an
/// rpm signal drops to 0): that part is not analysed, and a critical in it is not seen.
pub(super) fn warn_left_out(source: &str, res: &rotormodal::order::RunupAnalysis, duration_s: f64) {
    let [before, after] = res.profile.left_out_s(duration_s);
    if super::progress::quiet() || before + after <= 0.0 {
        return;
    }
    let (t0, t1) = (
        res.profile.times_s.first().copied().unwrap_or(0.0),
        res.profile.times_s.last().copied().unwrap_or(0.0),
    );
    eprintln!(
        "warning: {source}: the tachometer gives a speed only from {t0:.2} s to {t1:.2} s of the {duration_s:.2} s record: {before:.2} s before and {after:.2} s after are not analysed (no pulses, or an rpm of 0, there), and a critical there is not seen"
    );
}

/// Flags that act on the model only, given without one: `--set` edits the rotor file's
/// numbers (nothing without `--rotor`), `--at` places a channel for the model's unbalance
/// response (nothing without `--against --unbalance`). Refused rather than silently unused.
pub(super) fn refuse_model_flags_without_model(
    set: &[String],
    at: &[String],
    rotor: bool,
    unbalance: bool,
) -> Result<()> {
    if let (Some(s), false) = (set.first(), rotor) {
        return Err(UsageError(format!(
            "--set {s}: edits a number of the rotor file, and no rotor is given: add --rotor ROTOR (with --against to compare it), or drop --set"
        ))
        .into());
    }
    if let (Some(s), false) = (at.first(), unbalance) {
        return Err(UsageError(format!(
            "--at {s}: says where a channel measures for the model's unbalance response, which is computed only with --rotor ROTOR --against --unbalance M (where the unbalance sits); add them, or drop --at"
        ))
        .into());
    }
    Ok(())
}

/// A `--quantity` against what a channel's unit says (a displacement unit read as an
/// acceleration fits the model differentiated twice to it: a wrong unbalance by orders of
/// magnitude): refused, naming the channel and its unit.
pub(super) fn refuse_quantity_against_unit(
    quantity: Option<rotormodal::order::Quantity>,
    rec: &Recording,
) -> Result<()> {
    let Some(q) = quantity else {
        return Ok(());
    };
    let name = |q: rotormodal::order::Quantity| format!("{q:?}").to_lowercase();
    for c in rec
        .channels
        .iter()
        .filter(|c| c.role == rotormodal::signal::Role::Response)
    {
        if let Some((u, _)) = rotormodal::order::Quantity::from_unit(&c.unit) {
            if u != q {
                return Err(UsageError(format!(
                    "--quantity {}: channel `{}` of {} is in `{}`, a unit of {}; --quantity is for channels whose unit does not say (a volt, none): drop it, or correct the unit in the file",
                    name(q),
                    c.name,
                    rec.source,
                    c.unit,
                    name(u)
                ))
                .into());
            }
        }
    }
    Ok(())
}
