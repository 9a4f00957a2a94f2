//! `synth --runup`: a run-up or coast-down recording of a rotor model.

use super::UsageError;
use anyhow::Result;
use clap::{Args, ValueEnum};
use rotormodal::model::Rotor;
use std::path::Path;

/// `synth --runup`: the flags of a model's run-up or coast-down recording.
#[derive(Args, Debug)]
pub struct SynthRunupArgs {
    /// Make a run-up or coast-down recording (keyphasor and X/Y channels) from the model's
    /// exact unbalance response instead of a hammer test; needs --unbalance and --probe-at.
    #[arg(long)]
    pub runup: bool,
    /// With --runup: the speed at the start and at the end, rpm (FROM > TO: a coast-down);
    /// linear in time over --duration.
    #[arg(long, value_name = "FROM:TO", default_value = "3600:300")]
    pub rpm: String,
    /// With --runup: the unbalance, M:KG_M[:DEG] (position m from the shaft's left end, a node
    /// of the rotor; mass × eccentricity; heavy spot after the keyphasor mark, degrees).
    #[arg(long, value_name = "M:KG_M[:DEG]")]
    pub unbalance: Option<String>,
    /// With --runup: positions of the X/Y pairs, m (nodes of the rotor: stations or section
    /// ends); channels `x@M`, `y@M`.
    #[arg(
        long,
        value_name = "M,...",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub probe_at: Vec<f64>,
    /// With --runup: what the channels measure.
    #[arg(long, value_enum, default_value_t = MeasureArg::Displacement)]
    pub measure: MeasureArg,
    /// With --runup: keyphasor pulses per revolution.
    #[arg(long = "keyphasor-pulses", default_value_t = 1, value_name = "N")]
    pub pulses_per_rev: usize,
    /// With --runup: leave out keyphasor pulse K (0-based). Repeatable.
    #[arg(long, value_name = "K")]
    pub missing_pulse: Vec<usize>,
    /// With --runup: add a spurious second pulse 0.4 pitch after pulse K. Repeatable.
    #[arg(long, value_name = "K")]
    pub doubled_pulse: Vec<usize>,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeasureArg {
    /// Proximity probes: shaft displacement, m.
    Displacement,
    /// Velocity pickups: m/s.
    Velocity,
    /// Accelerometers: m/s².
    Acceleration,
}

fn parse_unbalance(s: &str) -> Result<rotormodal::model::Unbalance, UsageError> {
    let bad = |why: &str| {
        UsageError(format!(
            "--unbalance {s}: {why}; expected M:KG_M[:DEG], e.g. 2.2105:0.002:0"
        ))
    };
    let parts: Vec<f64> = s
        .split(':')
        .map(|p| p.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| bad("a field is not a number"))?;
    if !(2..=3).contains(&parts.len()) {
        return Err(bad(&format!("found {} field(s)", parts.len())));
    }
    if !(parts[1] > 0.0) {
        return Err(bad("the amount must be > 0 kg m"));
    }
    Ok(rotormodal::model::Unbalance {
        position_m: parts[0],
        amount_kg_m: parts[1],
        angle_deg: parts.get(2).copied().unwrap_or(0.0),
    })
}

/// A probe position given twice would make two pairs of channels of the same name.
fn refuse_twice(probe_at: &[f64]) -> Result<(), UsageError> {
    for (i, x) in probe_at.iter().enumerate() {
        if probe_at[..i].contains(x) {
            return Err(UsageError(format!(
                "--probe-at {x}: given twice; expected each X/Y pair's position once"
            )));
        }
    }
    Ok(())
}

/// The run-up `synth --runup` describes, checked.
fn synth_runup_spec(
    r: &SynthRunupArgs,
    (fs, duration, noise_db, seed): (Option<f64>, f64, Option<f64>, u64),
) -> Result<(rotormodal::synth::Runup, rotormodal::synth::ModelRunup), UsageError> {
    let (from, to) = r
        .rpm
        .split_once(':')
        .and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)))
        .filter(|(a, b)| *a >= 0.0 && *b >= 0.0 && a != b && a.is_finite() && b.is_finite())
        .ok_or_else(|| {
            UsageError(format!(
                "--rpm {}: expected FROM:TO, two different speeds >= 0 rpm",
                r.rpm
            ))
        })?;
    let unbalance = parse_unbalance(
        r.unbalance
            .as_deref()
            .ok_or_else(|| UsageError("--runup needs --unbalance M:KG_M[:DEG]".into()))?,
    )?;
    if r.probe_at.is_empty() {
        return Err(UsageError(
            "--runup needs --probe-at M[,M...] (where the X/Y pairs measure)".into(),
        ));
    }
    refuse_twice(&r.probe_at)?;
    if r.pulses_per_rev == 0 {
        return Err(UsageError("--keyphasor-pulses must be at least 1".into()));
    }
    // Pulses k = 0, 1, ... up to the last one the run holds (mean speed × duration).
    let pulses = ((from + to) / 2.0 / 60.0 * duration * r.pulses_per_rev as f64).floor() as usize;
    for (flag, list) in [
        ("--missing-pulse", &r.missing_pulse),
        ("--doubled-pulse", &r.doubled_pulse),
    ] {
        if let Some(k) = list.iter().find(|&&k| k >= pulses) {
            return Err(UsageError(format!(
                "{flag} {k}: the run has keyphasor pulses 0 to {} only (mean speed × duration × pulses per revolution)",
                pulses.saturating_sub(1)
            )));
        }
    }
    // The keyphasor's edge is a twentieth of a pitch: at least 4 samples on it at the top speed.
    let top_hz = from.max(to) / 60.0 * r.pulses_per_rev as f64;
    let least = 80.0 * top_hz;
    let fs = fs.unwrap_or(((least / 1280.0).ceil() * 1280.0).max(1280.0));
    if fs < least {
        return Err(UsageError(format!(
            "--fs {fs}: expected at least 80 samples per keyphasor pitch at the top speed of --rpm {} ({least:.0} Hz): set --fs {:.0} or more, or lower the top speed to {:.0} rpm",
            r.rpm,
            (least / 1280.0).ceil() * 1280.0,
            fs / 80.0 * 60.0 / r.pulses_per_rev as f64
        )));
    }
    Ok((
        rotormodal::synth::Runup {
            start_rpm: from,
            end_rpm: to,
            duration_s: duration,
            sample_rate_hz: fs,
            pulses_per_rev: r.pulses_per_rev,
            missing_pulses: r.missing_pulse.clone(),
            doubled_pulses: r.doubled_pulse.clone(),
            noise_db,
            seed,
        },
        rotormodal::synth::ModelRunup {
            unbalance,
            positions_m: r.probe_at.clone(),
            measure: match r.measure {
                MeasureArg::Displacement => rotormodal::synth::Measure::Displacement,
                MeasureArg::Velocity => rotormodal::synth::Measure::Velocity,
                MeasureArg::Acceleration => rotormodal::synth::Measure::Acceleration,
            },
        },
    ))
}

/// An undamped rotor's unbalance response is unbounded at a critical speed: a run-up through
/// one would be the interpolation of huge numbers, not a recording. Refused, naming the
/// damping that is missing.
fn refuse_undamped_critical(rotor: &Rotor, spec: &rotormodal::synth::Runup) -> Result<()> {
    if rotor.is_damped() {
        return Ok(());
    }
    let (lo, hi) = (
        spec.start_rpm.min(spec.end_rpm),
        spec.start_rpm.max(spec.end_rpm),
    );
    let model = rotormodal::identify::model_criticals(rotor, &[1.0], hi)?;
    let inside: Vec<String> = model
        .iter()
        .filter(|c| {
            (lo..=hi).contains(&c.speed_rpm) && c.whirl == rotormodal::model::Whirl::Forward
        })
        .map(|c| format!("{:.1} rpm", c.speed_rpm))
        .collect();
    if inside.is_empty() {
        return Ok(());
    }
    Err(UsageError(format!(
        "--runup --rpm {}:{} crosses the rotor's critical speed(s) {} and the rotor has no support damping (every station's c_w and c_theta is 0): its unbalance response there is unbounded. {}, or keep the speeds away from the criticals",
        spec.start_rpm,
        spec.end_rpm,
        inside.join(", "),
        damping_hint(rotor)
    ))
    .into())
}

/// Where damping can be given: the stations that support the rotor (k_w > 0), by index and
/// name; a damper at a disk or a free station would tie that mass to the ground, so none is
/// suggested there. Supports that are the shaft ends' springs carry no damping field.
fn damping_hint(rotor: &Rotor) -> String {
    let supports: Vec<String> = rotor
        .stations()
        .iter()
        .enumerate()
        .filter(|(_, s)| s.k_w > 0.0)
        .map(|(i, s)| format!("--set stations.{i}.c_w=3e6 (`{}`, N s/m)", s.name))
        .collect();
    if supports.is_empty() {
        "No station supports it (the bearings, if any, are the shaft ends' `left`/`right` springs, which carry no damping): describe each bearing as a station with k_w and c_w (docs/runup.md, models/exciter-bearings.toml)".to_string()
    } else {
        format!("Give the bearings damping, e.g. {}", supports.join(" and "))
    }
}

/// Writes the run-up recording of `rotor` to `out`.
pub fn synth_runup(
    rotor: &Rotor,
    r: &SynthRunupArgs,
    acquisition: (Option<f64>, f64, Option<f64>, u64),
    out: &Path,
    format: rotormodal::synth::OutputFormat,
) -> Result<()> {
    let (spec, model) = synth_runup_spec(r, acquisition)?;
    refuse_undamped_critical(rotor, &spec)?;
    let (names, s) = rotormodal::synth::model_runup(rotor, &spec, &model).map_err(|e| {
        super::runup_checks::flag_of_position(
            e,
            &format!("--unbalance {}", r.unbalance.as_deref().unwrap_or("")),
            "--probe-at",
        )
    })?;
    let unit = match model.measure {
        rotormodal::synth::Measure::Displacement => "m",
        rotormodal::synth::Measure::Velocity => "m/s",
        rotormodal::synth::Measure::Acceleration => "m/s^2",
    };
    let mut channels: Vec<(&str, &str, &[f64])> = vec![("keyphasor", "V", &s.keyphasor)];
    for (n, x) in names.iter().zip(&s.channels) {
        channels.push((n.as_str(), unit, x));
    }
    rotormodal::synth::write_channels(out, format, spec.sample_rate_hz, &channels)?;
    eprintln!(
        "wrote {}: {} s, {} to {} rpm, keyphasor and {} ({unit}), unbalance {} kg m at {} m",
        out.display(),
        spec.duration_s,
        spec.start_rpm,
        spec.end_rpm,
        names.join(", "),
        model.unbalance.amount_kg_m,
        model.unbalance.position_m
    );
    Ok(())
}
