//! What `runup` prints: per recording the speed profile and the tracking's resolution, the
//! order tracks (JSON), the measured critical speeds with their amplification factors and
//! separation margins, the whirl of a probe pair, and the model beside them (`--against`).

use super::{Format, Table};
use crate::identify::nearest_critical;
use crate::model::Whirl;
use crate::order::{
    Direction, EdgeFit, PulseRepairs, Quantity, Resolution, RunupAnalysis, TachKind, WhirlSummary,
};
use serde::Serialize;

pub use super::runup_angle::phase_ambiguity_deg;
use super::runup_angle::{angle_caveat, angle_text};
use super::runup_model::model_column_text;
pub use super::runup_model::{Against, ModelPeak};

/// One recording analysed, with what the report needs to say about it.
#[derive(Debug, Clone)]
pub struct RunupFile<'a> {
    /// The file.
    pub file: String,
    /// Its sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Its length, s.
    pub duration_s: f64,
    /// The tachometer channel.
    pub tach_channel: String,
    /// Its kind.
    pub tach_kind: TachKind,
    /// Pulses per revolution.
    pub pulses_per_rev: usize,
    /// Each response channel's unit (as the file states it).
    pub units: Vec<String>,
    /// What each response channel measures (its unit's, or `--quantity`), `None` unknown.
    pub quantities: Vec<Option<Quantity>>,
    /// The operating speed, rpm.
    pub operating_rpm: Option<f64>,
    /// The analysis.
    pub analysis: &'a RunupAnalysis,
    /// The model beside it.
    pub against: Option<Against>,
}

#[derive(Serialize)]
struct OrderValue {
    order: f64,
    amplitude: f64,
    phase_deg: f64,
}

#[derive(Serialize)]
struct PointOut {
    speed_rpm: f64,
    time_s: f64,
    orders: Vec<OrderValue>,
}

#[derive(Serialize)]
struct ChannelOut {
    name: String,
    unit: String,
    quantity: Option<Quantity>,
    points: Vec<PointOut>,
    notes: Vec<String>,
}

#[derive(Serialize)]
struct CriticalOut {
    channel: String,
    quantity: Option<Quantity>,
    order: f64,
    speed_rpm: f64,
    speed_se_rpm: f64,
    peak_amplitude: f64,
    phase_deg: f64,
    phase_change_deg: Option<f64>,
    amplification_factor: Option<f64>,
    amplification_factor_se: Option<f64>,
    half_power_rpm: [Option<f64>; 2],
    separation_margin_pct: Option<f64>,
    required_margin_pct: Option<f64>,
    margin: &'static str,
    whirl: Option<Direction>,
    model_rpm: Option<f64>,
    model_error_pct: Option<f64>,
    /// What `model_rpm` is: "response peak at M m" or "order-line crossing".
    #[serde(skip_serializing_if = "Option::is_none")]
    model: Option<String>,
    notes: Vec<String>,
}

#[derive(Serialize)]
struct TachOut {
    channel: String,
    kind: TachKind,
    pulses_per_rev: usize,
    referenced: bool,
    repairs: PulseRepairs,
    speed_range_rpm: [f64; 2],
    /// Phases (and fitted unbalance angles) are known only to a multiple of this, degrees
    /// (0: one referenced mark per revolution; 360: no mark).
    phase_ambiguity_deg: f64,
    /// Square-pulse edges smoothed (absent where the edges were used as interpolated).
    #[serde(skip_serializing_if = "Option::is_none")]
    edge_fit: Option<EdgeFit>,
    /// An rpm signal's noise and what it leaves (absent for pulses).
    #[serde(skip_serializing_if = "Option::is_none")]
    rpm_noise: Option<crate::order::RpmNoise>,
    /// The span of the record the tachometer gives a speed for, s.
    analysed_s: [f64; 2],
    /// The time before and after that span left out, s (beyond two revolutions).
    left_out_s: [f64; 2],
}

#[derive(Serialize)]
struct FileOut {
    file: String,
    sample_rate_hz: f64,
    duration_s: f64,
    tach: TachOut,
    resolution: Option<Resolution>,
    operating_rpm: Option<f64>,
    channels: Vec<ChannelOut>,
    critical_speeds: Vec<CriticalOut>,
    whirl: Option<WhirlSummary>,
    against: Option<Against>,
}

/// Whether the separation margin meets API 684's: its evidence is the AF's standard error
/// (the required margin at AF ± 2 SE on both sides of the margin: else "cannot tell").
fn margin_verdict(c: &crate::order::MeasuredCritical, op: Option<f64>) -> &'static str {
    let (Some(op), Some(sm), Some(af)) = (op, c.separation_margin_pct, c.amplification_factor)
    else {
        return "cannot tell";
    };
    let se = c.amplification_factor_se.unwrap_or(f64::INFINITY);
    let req = |a: f64| crate::order::required_margin_pct(Some(a), c.speed_rpm, op).unwrap_or(0.0);
    let (lo, hi) = (req((af - 2.0 * se).max(0.0)), req(af + 2.0 * se));
    if sm >= lo.max(hi) {
        "met"
    } else if sm < lo.min(hi) {
        "not met"
    } else {
        "cannot tell"
    }
}

/// The whirl at the speed nearest `rpm` of the probe pair, when there is one.
fn whirl_at(w: Option<&WhirlSummary>, rpm: f64) -> Option<Direction> {
    w?.points
        .iter()
        .min_by(|a, b| {
            (a.speed_rpm - rpm)
                .abs()
                .total_cmp(&(b.speed_rpm - rpm).abs())
        })
        .map(|p| p.direction)
}

fn criticals(f: &RunupFile) -> Vec<CriticalOut> {
    let a = f.analysis;
    let mut out = Vec::new();
    for (k, ch) in a.channels.iter().enumerate() {
        for c in &ch.criticals {
            let whirl = whirl_at(a.whirl.as_ref(), c.speed_rpm);
            let model = f.against.as_ref().and_then(|ag| {
                let w = if whirl == Some(Direction::Backward) {
                    Whirl::Backward
                } else {
                    Whirl::Forward
                };
                let m = nearest_critical(&ag.model_critical_speeds, c.order, w, c.speed_rpm)?;
                // The probe's own peak where the model gives one (like with like), else the
                // crossing.
                let peak = ag.response_peaks.iter().find(|p| {
                    p.channel == ch.name && w == Whirl::Forward && p.crossing_rpm == m.speed_rpm
                });
                Some(match peak {
                    Some(p) => (p.peak_rpm, format!("response peak at {} m", p.position_m)),
                    None => (m.speed_rpm, "order-line crossing".to_string()),
                })
            });
            out.push(CriticalOut {
                channel: ch.name.clone(),
                quantity: f.quantities.get(k).copied().flatten(),
                order: c.order,
                speed_rpm: c.speed_rpm,
                speed_se_rpm: c.speed_se_rpm,
                peak_amplitude: c.peak_amplitude,
                phase_deg: c.phase_deg,
                phase_change_deg: c.phase_change_deg,
                amplification_factor: c.amplification_factor,
                amplification_factor_se: c.amplification_factor_se,
                half_power_rpm: c.half_power_rpm,
                separation_margin_pct: c.separation_margin_pct,
                required_margin_pct: c.required_margin_pct,
                margin: margin_verdict(c, f.operating_rpm),
                whirl,
                model_rpm: model.as_ref().map(|m| m.0),
                model_error_pct: model.as_ref().map(|m| 100.0 * (c.speed_rpm / m.0 - 1.0)),
                model: model.map(|m| m.1),
                notes: c.notes.clone(),
            });
        }
    }
    out
}

fn file_out(f: &RunupFile) -> FileOut {
    let a = f.analysis;
    let rpm = a.profile.speeds_rpm();
    let (lo, hi) = rpm
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(l, h), &v| (l.min(v), h.max(v)));
    let channels = a
        .channels
        .iter()
        .zip(&f.units)
        .enumerate()
        .map(|(k, (c, unit))| ChannelOut {
            name: c.name.clone(),
            unit: unit.clone(),
            quantity: f.quantities.get(k).copied().flatten(),
            points: c
                .track
                .points
                .iter()
                .map(|p| PointOut {
                    speed_rpm: p.speed_rpm,
                    time_s: p.time_s,
                    orders: c
                        .track
                        .orders
                        .iter()
                        .zip(&p.phasors)
                        .map(|(&order, z)| OrderValue {
                            order,
                            amplitude: z.norm(),
                            phase_deg: -z.arg().to_degrees(),
                        })
                        .collect(),
                })
                .collect(),
            notes: c.notes.clone(),
        })
        .collect();
    FileOut {
        file: f.file.clone(),
        sample_rate_hz: f.sample_rate_hz,
        duration_s: f.duration_s,
        tach: TachOut {
            channel: f.tach_channel.clone(),
            kind: f.tach_kind,
            pulses_per_rev: f.pulses_per_rev,
            referenced: a.profile.referenced,
            repairs: a.profile.repairs,
            speed_range_rpm: [lo, hi],
            phase_ambiguity_deg: phase_ambiguity_deg(f.tach_kind, f.pulses_per_rev),
            edge_fit: a.profile.edge_fit,
            rpm_noise: a.profile.rpm_noise,
            analysed_s: [
                a.profile.times_s.first().copied().unwrap_or(0.0),
                a.profile.times_s.last().copied().unwrap_or(0.0),
            ],
            left_out_s: a.profile.left_out_s(f.duration_s),
        },
        resolution: a.channels.first().map(|c| c.track.resolution),
        operating_rpm: f.operating_rpm,
        channels,
        critical_speeds: criticals(f),
        whirl: a.whirl.clone(),
        against: f.against.clone(),
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
}

fn critical_table(c: &[CriticalOut], against: bool) -> Table {
    let mut head = vec![
        "channel",
        "order",
        "speed_rpm",
        "se_rpm",
        "AF",
        "AF_se",
        "N1_rpm",
        "N2_rpm",
        "phase_change_deg",
        "margin_pct",
        "required_pct",
        "margin",
    ];
    if against {
        head.extend(["model_rpm", "model_error_pct"]);
    }
    let mut t = Table::new(&head);
    for k in c {
        let mut row = vec![
            k.channel.clone(),
            format!("{}", k.order),
            format!("{:.1}", k.speed_rpm),
            format!("{:.1}", k.speed_se_rpm),
            opt(k.amplification_factor, 2),
            opt(k.amplification_factor_se, 2),
            opt(k.half_power_rpm[0], 1),
            opt(k.half_power_rpm[1], 1),
            opt(k.phase_change_deg, 0),
            opt(k.separation_margin_pct, 1),
            opt(k.required_margin_pct, 1),
            k.margin.to_string(),
        ];
        if against {
            row.push(opt(k.model_rpm, 1));
            row.push(opt(k.model_error_pct, 3));
        }
        t.push(row);
    }
    t
}

/// What of the record the tachometer leaves without a speed (and so unanalysed), or `None`.
fn left_out_text(t: &TachOut, duration_s: f64) -> Option<String> {
    let [before, after] = t.left_out_s;
    (before + after > 0.0).then(|| {
        format!(
            "the tachometer gives a speed only from {:.2} s to {:.2} s: {:.2} s of the {duration_s:.2} s record ({:.0} %) {} not analysed (no pulses, or an rpm of 0, there)",
            t.analysed_s[0],
            t.analysed_s[1],
            before + after,
            100.0 * (before + after) / duration_s.max(1e-300),
            match (before > 0.0, after > 0.0) {
                (true, true) => "before and after it are",
                (true, false) => "before it are",
                _ => "after it are",
            }
        )
    })
}

fn heading(f: &FileOut) -> String {
    let r = &f.tach.repairs;
    let mut s = format!(
        "{}: {:.1} s at {} Hz; tachometer `{}` ({}, {} per revolution), {:.0} to {:.0} rpm",
        f.file,
        f.duration_s,
        rate_text(f.sample_rate_hz),
        f.tach.channel,
        match f.tach.kind {
            TachKind::Pulses => "pulses",
            TachKind::Rpm => "rpm signal",
        },
        f.tach.pulses_per_rev,
        f.tach.speed_range_rpm[0],
        f.tach.speed_range_rpm[1]
    );
    if r.missing + r.doubled > 0 {
        s.push_str(&format!(
            "; {} missing and {} doubled pulse(s) repaired",
            r.missing, r.doubled
        ));
    }
    if let Some(e) = &f.tach.edge_fit {
        s.push_str(&format!(
            "; its edges fall on samples (no sub-sample timing): edge times from a local quadratic over ±{}–{} pulses, speed to {:.3} % ({:.2} % and the 1× phase to {:.1}° over the first and last {:.0} revolutions, where the windows narrow to stay centred)",
            e.half_width_pulses.0,
            e.half_width_pulses.1,
            100.0 * e.speed_error_relative,
            100.0 * e.end_speed_error_relative,
            e.end_phase_error_deg,
            e.end_revolutions.ceil()
        ));
        if e.edge_jitter_samples >= 0.2 {
            s.push_str(&format!(
                "; the edges scatter by {:.2} sample(s) RMS about a smooth speed beyond the quantisation's (jitter), in the resolution stated",
                e.edge_jitter_samples
            ));
        }
    }
    if let Some(t) = left_out_text(&f.tach, f.duration_s) {
        s.push_str("; ");
        s.push_str(&t);
    }
    if let Some(n) = f.tach.rpm_noise.filter(|n| n.speed_sd_rpm >= 0.005) {
        s.push_str(&format!(
            "; rpm noise {:.2} rpm per sample, smoothed over {:.2} s: speed to ±{:.2} rpm, phases drift by {:.2}° per √s (in the criticals' standard errors and their phase tests)",
            n.sample_sd_rpm,
            n.smoothing_s,
            n.speed_sd_rpm,
            n.angle_walk_rad_per_sqrt_s.to_degrees()
        ));
    }
    if f.tach.kind == TachKind::Rpm {
        s.push_str("; no once-per-revolution mark: phases are relative to the start");
    } else if f.tach.pulses_per_rev > 1 {
        s.push_str(&format!(
            "; {} pulses per revolution and no distinguished mark: phases are referenced to the record's first pulse, so an angle (of the phase, of a fitted unbalance) is known only to a multiple of {}°",
            f.tach.pulses_per_rev,
            360.0 / f.tach.pulses_per_rev as f64
        ));
    }
    if let Some(res) = &f.resolution {
        s.push_str(&format!(
            "\norder tracking: angle-domain DFT over {} revolution(s) per point (order resolution {}), {} samples per revolution; each point averages up to {:.1} rpm of speed change, median step {:.2} rpm",
            (1.0 / res.order).round(),
            res.order,
            res.samples_per_rev,
            res.speed_rpm_max,
            res.speed_step_rpm
        ));
    }
    s
}

/// A sample rate to 7 significant digits, trailing zeros dropped: a rate computed from a
/// time column (printed to its own resolution) carries its rounding in the last digits
/// (6000.0000066667 Hz from steps of 0.000166667 s).
fn rate_text(hz: f64) -> String {
    if !(hz.is_finite() && hz > 0.0) {
        return format!("{hz}");
    }
    let digits = (6 - hz.log10().floor() as i32).max(0) as usize;
    let t = format!("{hz:.digits$}");
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}

fn against_text(ag: &Against, md: bool, [lo, hi]: [f64; 2]) -> String {
    let mut t = Table::new(&["whirl", "order", "model_rpm", "frequency_hz"]);
    for c in &ag.model_critical_speeds {
        t.push(vec![
            format!("{:?}", c.whirl).to_lowercase(),
            format!("{}", c.order),
            format!("{:.1}", c.speed_rpm),
            format!("{:.3}", c.frequency_hz),
        ]);
    }
    let mut b = Table::new(&[
        "channel",
        "position_m",
        "unbalance_kg_m",
        "angle_deg",
        "residual_pct",
    ]);
    for c in &ag.bode {
        b.push(vec![
            c.channel.clone(),
            format!("{}", c.position_m),
            format!("{:.4e}", c.unbalance_kg_m),
            angle_text(c.unbalance_angle_deg, ag.phase_ambiguity_deg),
            format!("{:.1}", c.residual_pct),
        ]);
    }
    let tab = |t: &Table| if md { t.markdown() } else { t.text() };
    let inside = ag
        .model_critical_speeds
        .iter()
        .filter(|c| (lo..=hi).contains(&c.speed_rpm))
        .count();
    let mut s = if ag.model_critical_speeds.is_empty() {
        format!(
            "\nmodel ({}): no critical speed of the tracked orders from rest to {:.0} rpm (1.15 × the top measured speed): none to set beside the measured ones; check the rotor file, --set and --orders\n",
            ag.rotor,
            1.15 * hi
        )
    } else {
        format!(
            "\nmodel ({}): critical speeds up to 1.15 × the top measured speed{}\n\n{}",
            ag.rotor,
            if inside == 0 {
                format!(
                    " (none inside the measured {lo:.0} to {hi:.0} rpm: the record cannot confirm or refute them)"
                )
            } else {
                String::new()
            },
            tab(&t)
        )
    };
    if !ag.bode.is_empty() {
        s.push_str(&format!("\nmodel unbalance response fitted to the measured 1× (the unbalance that fits best; residual = RMS misfit over RMS measured{})\n\n{}", angle_caveat(ag.phase_ambiguity_deg), tab(&b)));
    }
    for n in &ag.notes {
        s.push_str(&format!("note: {n}\n"));
    }
    s
}

fn file_text(f: &FileOut, md: bool) -> String {
    let mut s = if md {
        format!("### {}\n\n{}\n\n", f.file, heading(f).replace('\n', "\n\n"))
    } else {
        format!("{}\n\n", heading(f))
    };
    if f.critical_speeds.is_empty() {
        s.push_str("no critical speed inside the record: no amplitude peak falls to 1/√2 on either side by more than 5 standard errors of the noise, with the phase lag rising through it\n");
    } else {
        let t = critical_table(&f.critical_speeds, f.against.is_some());
        s.push_str(&format!(
            "critical speeds (AF = N_c/(N2 − N1), API 684; margin from {} with API 684's required margin; se = standard errors from the phasor noise)\n\n{}",
            f.operating_rpm.map_or("no operating speed (--operating-rpm)".into(), |r| format!("{r} rpm")),
            if md { t.markdown() } else { t.text() }
        ));
        if f.against.is_some() {
            let kinds: Vec<&str> = f
                .critical_speeds
                .iter()
                .filter_map(|k| k.model.as_deref())
                .collect();
            s.push_str(&model_column_text(&kinds));
        }
        for c in &f.critical_speeds {
            for n in &c.notes {
                s.push_str(&format!(
                    "note ({} at {:.0} rpm): {n}\n",
                    c.channel, c.speed_rpm
                ));
            }
        }
    }
    for c in &f.channels {
        for n in &c.notes {
            s.push_str(&format!("note ({}): {n}\n", c.name));
        }
    }
    if let Some(w) = &f.whirl {
        let ranges: Vec<String> = w
            .backward_ranges_rpm
            .iter()
            .map(|[a, b]| format!("{a:.0}–{b:.0} rpm"))
            .collect();
        s.push_str(&format!(
            "\nwhirl of the probe pair at 1× (full spectrum): {}\n",
            if ranges.is_empty() {
                "forward or undecided at every speed (no backward range of 3 points or more)".into()
            } else {
                format!("backward at {}, forward elsewhere", ranges.join(", "))
            }
        ));
    }
    if let Some(ag) = &f.against {
        s.push_str(&against_text(ag, md, f.tach.speed_range_rpm));
    }
    s
}

/// The report of the run-ups in `format` (text, Markdown or JSON; JSON holds the order tracks).
///
/// # Errors
/// `serde_json` errors (none expected).
pub fn render(files: &[RunupFile], format: Format) -> Result<String, serde_json::Error> {
    let out: Vec<FileOut> = files.iter().map(file_out).collect();
    Ok(match format {
        Format::Json => {
            let v = serde_json::json!({ "runups": out });
            serde_json::to_string_pretty(&serde_json::to_value(v)?)? + "\n"
        }
        Format::Markdown => out
            .iter()
            .map(|f| file_text(f, true))
            .collect::<Vec<_>>()
            .join("\n"),
        _ => out
            .iter()
            .map(|f| file_text(f, false))
            .collect::<Vec<_>>()
            .join("\n"),
    })
}

/// The critical-speed table of one run-up (as the text report prints it), for the `run`
/// report's run-up section.
pub fn critical_speed_table(f: &RunupFile) -> Table {
    let out = file_out(f);
    critical_table(&out.critical_speeds, out.against.is_some())
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_sample_rate_from_a_time_column_is_printed_without_its_rounding() {
        assert_eq!(super::rate_text(6000.0000066667), "6000");
        assert_eq!(super::rate_text(5120.0), "5120");
        assert_eq!(super::rate_text(25600.0), "25600");
        assert_eq!(super::rate_text(1234.5678), "1234.568");
    }
}
