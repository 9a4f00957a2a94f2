use super::{FormatArg, UsageError};
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use rotormodal::identify::{compare_bode, model_criticals};
use rotormodal::model::{Rotor, RotorSpec};
use rotormodal::order::{
    analyze_runup, CriticalOptions, Quantity, RunupAnalysis, RunupOptions, TachKind, TachOptions,
    TrackOptions,
};
use rotormodal::report::runup::{render, Against, RunupFile};
use rotormodal::report::runup_section::{runup_section, ExtraSection};
use rotormodal::signal::io::{read, ForceChannel, Input, ReadOptions, Selector};
use rotormodal::signal::{Recording, Role};
use std::path::{Path, PathBuf};

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TachKindArg {
    /// A pulse train (keyphasor notch, once-per-rev optical, toothed wheel).
    Pulses,
    /// The running speed itself, rpm.
    Rpm,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuantityArg {
    /// Shaft displacement (proximity probes).
    Displacement,
    /// Velocity (velocity pickups).
    Velocity,
    /// Acceleration (accelerometers).
    Acceleration,
}

#[derive(Args, Debug)]
pub struct RunupArgs {
    /// Run-up or coast-down recordings (any format `peaks` reads) with a tachometer channel and
    /// response channels (proximity probes, accelerometers); each is analysed on its own.
    #[arg(required = true, value_name = "FILE")]
    files: Vec<PathBuf>,
    /// The tachometer channel, by name or 0-based column (default: the channel named like
    /// tach, keyphasor, kp, rpm or speed).
    #[arg(long, value_name = "COL")]
    tach: Option<String>,
    /// What the tachometer carries (default: rpm for a channel named like rpm or speed,
    /// else pulses).
    #[arg(long, value_enum)]
    tach_kind: Option<TachKindArg>,
    /// Tachometer pulses per shaft revolution (1 for a keyphasor).
    #[arg(long, default_value_t = 1, value_name = "N")]
    pulses_per_rev: usize,
    /// Response channels, by name or column (default: every channel but the tachometer and
    /// a time column).
    #[arg(long, value_name = "COL", value_delimiter = ',')]
    response: Vec<String>,
    /// An X/Y probe pair among the response channels, by name (Y 90° from X in the direction
    /// of rotation): forward and backward whirl from the full spectrum.
    #[arg(long, value_name = "X,Y", value_delimiter = ',')]
    probes: Option<Vec<String>>,
    /// Orders to track (1 = once per revolution), each a multiple of 1/--revs-per-block.
    #[arg(long, value_name = "N,...", value_delimiter = ',', default_value = "1")]
    orders: Vec<f64>,
    /// What the response channels measure, where their unit does not say (a unit like m,
    /// µm, mil; m/s, in/s; m/s^2, g says it, and its factor to SI): the model's response is
    /// differentiated to match (--against). Refused where a channel's unit says another
    /// quantity; a unit that says nothing is taken as SI.
    #[arg(long, value_enum, value_name = "QUANTITY")]
    quantity: Option<QuantityArg>,
    /// Revolutions per DFT block: order resolution 1/B, one point per B revolutions.
    #[arg(long, default_value_t = 1, value_name = "B")]
    revs_per_block: usize,
    /// Operating speed, rpm, for the separation margins (API 684).
    #[arg(long, allow_negative_numbers = true, value_name = "RPM")]
    operating_rpm: Option<f64>,
    /// Sample rate, Hz, for files that do not state it.
    #[arg(long, allow_negative_numbers = true, value_name = "HZ")]
    sample_rate: Option<f64>,
    /// The rotor file of the machine (for --against and the Campbell figure).
    #[arg(long, value_name = "ROTOR")]
    rotor: Option<PathBuf>,
    /// Override a number of the rotor file, as for the other commands. Repeatable.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    set: Vec<String>,
    /// Compare the measured critical speeds with the model's (campbell's order lines) and,
    /// with --unbalance, the model's unbalance response with the measured Bode data.
    #[arg(long, requires = "rotor")]
    against: bool,
    /// Where the unbalance sits, m from the shaft's left end (a node of the rotor), for the
    /// model's unbalance response (its amount and angle are fitted).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M",
        requires = "against"
    )]
    unbalance: Option<f64>,
    /// Where a channel measures, m from the shaft's left end: COL=M (default: from a name
    /// ending in `@M`, e.g. `x@3.14`). Repeatable.
    #[arg(long, value_name = "COL=M")]
    at: Vec<String>,
    /// Write the figures into this directory: Bode, polar, order map, whirl of a probe pair,
    /// and with --rotor the Campbell diagram with the measured critical speeds.
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

/// A tachometer by its name: a word of it (split at anything not a letter or digit).
fn looks_like_tach(name: &str) -> Option<TachKind> {
    let n = name.to_ascii_lowercase();
    let words: Vec<&str> = n
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    if words.iter().any(|w| *w == "rpm" || w.starts_with("speed")) {
        Some(TachKind::Rpm)
    } else if words.iter().any(|w| {
        ["tach", "keyphasor", "kp", "key", "once", "1prev", "trigger"]
            .iter()
            .any(|k| w.starts_with(k))
    }) {
        Some(TachKind::Pulses)
    } else {
        None
    }
}

/// The recording with the tachometer as its one `Force`-role channel (the reader resolves a
/// column index as for every command), its kind.
fn read_runup(path: &Path, a: &RunupArgs) -> Result<(Recording, TachKind)> {
    let mut options = ReadOptions {
        sample_rate_hz: a.sample_rate,
        force: ForceChannel::None,
        response: a.response.iter().map(|s| Selector::parse(s)).collect(),
        ..ReadOptions::default()
    };
    if let Some(t) = &a.tach {
        options.force = ForceChannel::Channel(Selector::parse(t));
    } else {
        let Input::Time(rec) = read(path, &options)? else {
            return Err(not_time(path));
        };
        let names: Vec<&str> = rec.channels.iter().map(|c| c.name.as_str()).collect();
        let Some(c) = rec
            .channels
            .iter()
            .find(|c| looks_like_tach(&c.name).is_some())
        else {
            return Err(UsageError(format!(
                "{}: no tachometer channel: expected one named like tach, keyphasor, kp, rpm or speed, found {}; name it with --tach COL",
                path.display(),
                names.join(", ")
            ))
            .into());
        };
        options.force = ForceChannel::Channel(Selector::Name(c.name.clone()));
    }
    let Input::Time(rec) = read(path, &options)? else {
        return Err(not_time(path));
    };
    super::runup_checks::warn_reading(&rec, a.sample_rate);
    let tach = rec.force().expect("the tachometer was asked for");
    let kind = match a.tach_kind {
        Some(TachKindArg::Pulses) => TachKind::Pulses,
        Some(TachKindArg::Rpm) => TachKind::Rpm,
        None => looks_like_tach(&tach.name).unwrap_or(TachKind::Pulses),
    };
    Ok((rec, kind))
}

fn not_time(path: &Path) -> anyhow::Error {
    UsageError(format!(
        "{}: holds FRFs, not time histories; a run-up needs the tachometer and responses sampled in time",
        path.display()
    ))
    .into()
}

fn options(a: &RunupArgs, rec: &Recording, kind: TachKind) -> Result<RunupOptions> {
    let responses: Vec<&str> = rec
        .channels
        .iter()
        .filter(|c| c.role == Role::Response)
        .map(|c| c.name.as_str())
        .collect();
    let probes = match &a.probes {
        None => None,
        Some(p) if p.len() == 2 => {
            let find = |n: &str| {
                responses
                    .iter()
                    .position(|r| r.eq_ignore_ascii_case(n.trim()))
                    .ok_or_else(|| {
                        UsageError(format!(
                            "--probes: no response channel `{n}` in {}; the response channels are {}",
                            rec.source,
                            responses.join(", ")
                        ))
                    })
            };
            let (x, y) = (find(&p[0])?, find(&p[1])?);
            if x == y {
                return Err(UsageError(format!(
                    "--probes {},{}: the same channel twice; expected an X and a Y channel, two different ones of {}",
                    p[0],
                    p[1],
                    responses.join(", ")
                ))
                .into());
            }
            Some((x, y))
        }
        Some(p) => {
            return Err(UsageError(format!(
                "--probes: expected two channels X,Y, found {}",
                p.len()
            ))
            .into())
        }
    };
    super::runup_checks::refuse_unknown_at(&a.at, rec, &responses)?;
    super::runup_checks::refuse_model_flags_without_model(
        &a.set,
        &a.at,
        a.rotor.is_some(),
        a.unbalance.is_some(),
    )?;
    super::runup_checks::refuse_quantity_against_unit(a.quantity.map(Quantity::from), rec)?;
    if let Some(op) = a.operating_rpm {
        if !(op.is_finite() && op > 0.0) {
            return Err(UsageError(format!(
                "--operating-rpm: expected a speed > 0 rpm, found {op}"
            ))
            .into());
        }
    }
    Ok(RunupOptions {
        tach: TachOptions {
            pulses_per_rev: a.pulses_per_rev,
            kind,
        },
        track: TrackOptions {
            orders: a.orders.clone(),
            revs_per_block: a.revs_per_block,
            ..TrackOptions::default()
        },
        critical: CriticalOptions {
            operating_rpm: a.operating_rpm,
            ..CriticalOptions::default()
        },
        probes,
    })
}

fn analyse(rec: &Recording, o: &RunupOptions) -> Result<RunupAnalysis> {
    let tach = rec.force().expect("the tachometer");
    let channels: Vec<(&str, &[f64])> = rec
        .channels
        .iter()
        .filter(|c| c.role == Role::Response)
        .map(|c| (c.name.as_str(), c.samples.as_slice()))
        .collect();
    if channels.is_empty() {
        return Err(UsageError(format!(
            "{}: no response channel beside the tachometer `{}`",
            rec.source, tach.name
        ))
        .into());
    }
    analyze_runup(
        (&tach.name, &tach.samples),
        &channels,
        rec.sample_rate_hz,
        o,
    )
    .with_context(|| rec.source.clone())
}

fn load_rotor(a: &RunupArgs) -> Result<Option<Rotor>> {
    let Some(path) = &a.rotor else {
        return Ok(None);
    };
    let mut spec = RotorSpec::from_file(path)?;
    for s in &a.set {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| UsageError(format!("--set {s}: expected PATH=VALUE")))?;
        spec.set(k.trim(), v.trim())?;
    }
    Ok(Some(
        spec.build().with_context(|| path.display().to_string())?,
    ))
}

/// What a response channel of unit `unit` measures and the unit's factor to SI: `--quantity`
/// first, else the unit's; `None` when neither says.
fn quantity_of(a: &RunupArgs, unit: &str) -> Option<(Quantity, f64)> {
    let from_unit = Quantity::from_unit(unit);
    match a.quantity {
        None => from_unit,
        Some(q) => Some((q.into(), from_unit.map_or(1.0, |u| u.1))),
    }
}

impl From<QuantityArg> for Quantity {
    fn from(q: QuantityArg) -> Quantity {
        match q {
            QuantityArg::Displacement => Quantity::Displacement,
            QuantityArg::Velocity => Quantity::Velocity,
            QuantityArg::Acceleration => Quantity::Acceleration,
        }
    }
}

/// Where channel `name` measures: `--at NAME=M`, else a name ending in `@M`.
fn position_of(a: &RunupArgs, name: &str) -> Result<Option<f64>> {
    for s in &a.at {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| UsageError(format!("--at {s}: expected COL=M")))?;
        if k.trim().eq_ignore_ascii_case(name) {
            return Ok(Some(v.trim().parse().map_err(|_| {
                UsageError(format!("--at {s}: `{v}` is not a number of metres"))
            })?));
        }
    }
    Ok(name
        .rsplit_once('@')
        .and_then(|(_, m)| m.trim().parse().ok()))
}

fn against(
    a: &RunupArgs,
    (rotor, kind): (&Rotor, TachKind),
    res: &RunupAnalysis,
    probes_y: Option<usize>,
    units: &[String],
) -> Result<Against> {
    let top = res
        .profile
        .speeds_rpm()
        .iter()
        .fold(0.0_f64, |m, &v| m.max(v));
    let model = model_criticals(rotor, &a.orders, top)?;
    let mut notes = Vec::new();
    let mut bode = Vec::new();
    let mut response_peaks = Vec::new();
    match a.unbalance {
        None => notes.push("no model unbalance response: give --unbalance M (where the unbalance sits) to compare it with the measured Bode data".into()),
        Some(u) => {
            let away = undamped_exclusion(rotor, &model, &mut notes);
            for (i, ch) in res.channels.iter().enumerate() {
                let Some(x) = position_of(a, &ch.name)? else {
                    notes.push(format!("channel `{}`: where it measures is not known (name it `NAME@M` or give --at {}=M): its Bode data is not compared", ch.name, ch.name));
                    continue;
                };
                let k = ch.track.orders.iter().position(|n| (*n - 1.0).abs() < 1e-12);
                let Some(k) = k else { break };
                let unit = units.get(i).map_or("", String::as_str);
                let Some((q, si)) = quantity_of(a, unit) else {
                    notes.push(format!("channel `{}`: its unit `{unit}` does not say whether it measures displacement, velocity or acceleration: its Bode data is not compared (give --quantity)", ch.name));
                    continue;
                };
                let pts: Vec<(f64, num_complex::Complex64)> = ch.track.points.iter().map(|p| (p.speed_rpm, p.phasors[k] * si)).filter(|p| away(p.0)).collect();
                if pts.len() < 12 {
                    notes.push(format!("channel `{}`: only {} point(s) away from the model's criticals: its Bode data is not compared", ch.name, pts.len()));
                    continue;
                }
                let y = probes_y == Some(i) || ch.name.to_ascii_lowercase().starts_with('y');
                let mut b = compare_bode(rotor, &ch.name, (u, x), (y, q.derivatives()), &pts, 160)
                    .map_err(|e| super::runup_checks::flag_of_position(e, &format!("--unbalance {u}"), &format!("channel `{}` at {x} m (--at {}=M or its name `NAME@M`)", ch.name, ch.name)))?;
                // Drawn beside the measured curve, in the channel's unit.
                for m in &mut b.model {
                    m.1 /= si;
                }
                bode.push(b);
                response_peaks.extend(super::runup_campbell::model_peaks(rotor, (u, x), q.derivatives(), ch, &model)?);
            }
        }
    }
    Ok(Against {
        rotor: a
            .rotor
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_default(),
        model_critical_speeds: model,
        unbalance_m: a.unbalance,
        bode,
        notes,
        phase_ambiguity_deg: rotormodal::report::runup::phase_ambiguity_deg(kind, a.pulses_per_rev),
        response_peaks,
    })
}

/// Share of a model critical's speed around it left out of an undamped model's Bode fit.
const UNDAMPED_GAP: f64 = 0.05;

/// Which speeds (rpm) the model's unbalance response may be fitted at: all for a damped
/// model; for an undamped one (no `c_w`, `c_theta`), whose response is unbounded at a critical,
/// only those more than [`UNDAMPED_GAP`] from its 1× criticals, with a note saying so.
fn undamped_exclusion(
    rotor: &Rotor,
    model: &[rotormodal::model::campbell::CriticalSpeed],
    notes: &mut Vec<String>,
) -> impl Fn(f64) -> bool {
    let crit: Vec<f64> = if rotor.is_damped() {
        Vec::new()
    } else {
        model
            .iter()
            .filter(|c| (c.order - 1.0).abs() < 1e-12)
            .map(|c| c.speed_rpm)
            .collect()
    };
    if !crit.is_empty() {
        let at: Vec<String> = crit.iter().map(|c| format!("{c:.1}")).collect();
        notes.push(format!(
            "the model has no support damping (c_w, c_theta = 0): its unbalance response is unbounded at its critical speeds ({} rpm), so the unbalance was fitted to the speeds more than {:.0} % away from them only (the model's dashed curve is not computed there); give the bearings damping (--set stations.N.c_w=...) to compare through the criticals",
            at.join(", "),
            100.0 * UNDAMPED_GAP
        ));
    }
    move |rpm: f64| crit.iter().all(|c| (rpm / c - 1.0).abs() > UNDAMPED_GAP)
}

/// One recording analysed: what [`RunupFile`] borrows from.
struct Done {
    file: String,
    sample_rate_hz: f64,
    duration_s: f64,
    tach: String,
    kind: TachKind,
    units: Vec<String>,
    quantities: Vec<Option<Quantity>>,
    analysis: RunupAnalysis,
    against: Option<Against>,
}

/// Every file of `a` analysed, the figures written into `plot` (when given).
fn analyse_all(a: &RunupArgs, plot: Option<&Path>) -> Result<(Vec<Done>, Vec<PathBuf>)> {
    let rotor = load_rotor(a)?;
    if let Some(d) = plot {
        std::fs::create_dir_all(d).map_err(|e| {
            UsageError(format!(
                "--plot {}: cannot create the directory: {e}",
                d.display()
            ))
        })?;
    }
    let (mut done, mut figures) = (Vec::new(), Vec::new());
    for path in &a.files {
        let (rec, kind) = read_runup(path, a)?;
        let o = options(a, &rec, kind)?;
        let res = analyse(&rec, &o)?;
        let units: Vec<String> = rec
            .channels
            .iter()
            .filter(|c| c.role == Role::Response)
            .map(|c| c.unit.clone())
            .collect();
        let ag = match (&rotor, a.against) {
            (Some(r), true) => Some(against(a, (r, kind), &res, o.probes.map(|p| p.1), &units)?),
            _ => None,
        };
        super::runup_checks::warn_pulses_per_rev(&rec.source, a.pulses_per_rev, &res);
        super::runup_checks::warn_left_out(&rec.source, &res, rec.duration_s());
        super::runup_checks::warn_backward_everywhere(&rec.source, &res);
        if let Some(d) = plot {
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("runup");
            figures.extend(rotormodal::report::runup_figures(
                d,
                stem,
                &res,
                ag.as_ref(),
                &units,
            )?);
            if let Some(r) = &rotor {
                figures.push(super::runup_campbell::campbell_figure(
                    d, stem, r, &res, &a.orders,
                )?);
            }
        }
        done.push(Done {
            file: rec.source.clone(),
            sample_rate_hz: rec.sample_rate_hz,
            duration_s: rec.duration_s(),
            tach: rec.force().expect("the tachometer").name.clone(),
            kind,
            quantities: units
                .iter()
                .map(|u| quantity_of(a, u).map(|q| q.0))
                .collect(),
            units,
            analysis: res,
            against: ag,
        });
    }
    Ok((done, figures))
}

fn files_of<'a>(a: &RunupArgs, done: &'a [Done]) -> Vec<RunupFile<'a>> {
    done.iter()
        .map(|d| RunupFile {
            file: d.file.clone(),
            sample_rate_hz: d.sample_rate_hz,
            duration_s: d.duration_s,
            tach_channel: d.tach.clone(),
            tach_kind: d.kind,
            pulses_per_rev: a.pulses_per_rev,
            units: d.units.clone(),
            quantities: d.quantities.clone(),
            operating_rpm: a.operating_rpm,
            analysis: &d.analysis,
            against: d.against.clone(),
        })
        .collect()
}

pub fn run(a: &RunupArgs) -> Result<()> {
    super::refuse_csv("runup", a.format)?;
    let (done, figures) = analyse_all(a, a.plot.as_deref())?;
    if !super::progress::quiet() {
        for f in figures {
            eprintln!("wrote {}", f.display());
        }
    }
    super::emit(&render(&files_of(a, &done), a.format.into())?)
}

#[derive(clap::Parser, Debug)]
#[command(name = "runup", no_binary_name = true)]
struct RunupLine {
    #[command(flatten)]
    args: RunupArgs,
}

/// `run --runup 'FILE... [runup flags]'`: the run-up section of the report in `dir` (figures
/// in `dir/runup/`). The line is split at whitespace (no quoting: paths without spaces).
pub fn report_section(line: &str, dir: &Path) -> Result<ExtraSection> {
    use clap::Parser;
    let a = RunupLine::try_parse_from(line.split_whitespace())
        .map_err(|e| {
            // clap's message starts with its own "error: ": the binary adds one already.
            let text = e.to_string();
            let text = text.trim_start_matches("error: ").trim_end();
            UsageError(format!("--runup `{line}`: {text}"))
        })?
        .args;
    if let Some(p) = &a.plot {
        eprintln!(
            "warning: --runup `{line}`: --plot {} not used: the run-up figures go into {}",
            p.display(),
            dir.join("runup").display()
        );
    }
    let plot = dir.join("runup");
    let (done, figures) =
        analyse_all(&a, Some(&plot)).with_context(|| format!("--runup `{line}`"))?;
    Ok(runup_section(&files_of(&a, &done), &figures, dir)?)
}
