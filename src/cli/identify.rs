use super::progress::Steps;
use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::{Args, ValueEnum};
use rotormodal::identify::{
    identify_with_progress, Identification, IdentifyOptions, Objective, Pairing, Parameter,
};
use rotormodal::report::{identification, Format, Table};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObjectiveArg {
    /// Least squares on the relative frequency errors.
    Frequency,
    /// The paper's eq. (24): h(ω) at the measured frequencies.
    Condition,
    /// The frequency errors and the shapes at the points (measured shapes in --measured: a
    /// campaign's report.json), weighted by --shape-weight.
    #[value(name = "frequency+shape")]
    FrequencyShape,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairingArg {
    /// Measured mode i with model mode i.
    Order,
    /// Each measured frequency with the nearest model mode, in order.
    Auto,
    /// Each measured mode with the model mode of highest MAC at the points, re-decided at
    /// every step (measured shapes in --measured: a campaign's report.json).
    Mac,
}

#[derive(Args, Debug)]
pub struct IdentifyArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// Measured frequencies: the JSON `peaks` prints, or a CSV/text list in Hz; with shapes
    /// (for --pairing mac or --objective frequency+shape): a campaign's report.json; or the
    /// JSON `runup` prints: its measured critical speeds (and amplification factors, for a
    /// free damping c_w or c_theta) against the model's.
    #[arg(long, value_name = "FILE")]
    measured: PathBuf,
    /// Free parameters, dotted paths as for --set (comma-separated or repeated).
    #[arg(
        long,
        value_name = "PATH[,PATH...]",
        required = true,
        value_delimiter = ','
    )]
    free: Vec<String>,
    /// Bounds of a free parameter in the file's units, e.g. materials.armature.density=3000:9000.
    #[arg(long, value_name = "PATH=LO:HI")]
    bounds: Vec<String>,
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Frequency)]
    objective: ObjectiveArg,
    #[arg(long, value_enum, default_value_t = PairingArg::Order)]
    pairing: PairingArg,
    /// With --objective frequency+shape: weight of a shape residual (a component of the unit
    /// shape) against a relative frequency error, i.e. σ_frequency/σ_shape.
    #[arg(long, default_value_t = IdentifyOptions::default().shape_weight)]
    shape_weight: f64,
    /// Number of starts (the file's values, then seeded random points).
    #[arg(long, default_value_t = IdentifyOptions::default().starts)]
    starts: usize,
    #[arg(long, default_value_t = IdentifyOptions::default().seed)]
    seed: u64,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &IdentifyArgs) -> Result<()> {
    let mut spec = a.rotor.spec()?;
    let bounds = parse_bounds(a)?;
    let params: Vec<Parameter> = a
        .free
        .iter()
        .map(|p| Parameter::new(&mut spec, p.trim(), bounds.get(p.trim()).copied()))
        .collect::<Result<_, _>>()?;
    // A run-up's measured critical speeds, not natural frequencies at rest.
    if rotormodal::identify::is_runup_json(&a.measured) {
        return super::runup_identify::identify_criticals(&spec, &params, &a.measured, a.format);
    }
    let with_shapes = a.pairing == PairingArg::Mac || a.objective == ObjectiveArg::FrequencyShape;
    let (measured, shapes) = if with_shapes {
        let (f, s) = rotormodal::freqlist::read_with_shapes(&a.measured)?;
        (f, Some(s))
    } else {
        (rotormodal::freqlist::read(&a.measured)?, None)
    };
    if a.starts == 0 {
        return Err(UsageError("--starts must be at least 1".into()).into());
    }
    let o = IdentifyOptions {
        objective: match a.objective {
            ObjectiveArg::Frequency => Objective::Frequency,
            ObjectiveArg::Condition => Objective::Condition,
            ObjectiveArg::FrequencyShape => Objective::FrequencyShape,
        },
        pairing: match a.pairing {
            PairingArg::Order => Pairing::Order,
            PairingArg::Auto => Pairing::Auto,
            PairingArg::Mac => Pairing::Mac,
        },
        shapes,
        shape_weight: a.shape_weight,
        starts: a.starts,
        seed: a.seed,
        ..IdentifyOptions::default()
    };
    // A bar once the work has taken more than a second, on a terminal.
    let mut steps = Steps::single("identify");
    let r = identify_with_progress(&spec, &params, &measured, &o, &mut steps)?;
    steps.finish();
    for w in &r.warnings {
        super::paint::warn(w);
    }
    super::emit(&render(&r, a.format.into())?)?;
    Ok(())
}

/// `--bounds PATH=LO:HI`, each path among the free parameters.
fn parse_bounds(a: &IdentifyArgs) -> Result<std::collections::BTreeMap<String, (f64, f64)>> {
    let mut bounds = std::collections::BTreeMap::new();
    for b in &a.bounds {
        let (p, r) = b
            .split_once('=')
            .ok_or_else(|| UsageError(format!("--bounds {b}: expected PATH=LO:HI")))?;
        let (lo, hi) = r
            .split_once(':')
            .ok_or_else(|| UsageError(format!("--bounds {b}: expected LO:HI after =")))?;
        let num = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| UsageError(format!("--bounds {b}: `{s}` is not a number")))
        };
        bounds.insert(p.trim().to_string(), (num(lo)?, num(hi)?));
    }
    for k in bounds.keys() {
        if !a.free.iter().any(|f| f.trim() == k) {
            return Err(UsageError(format!(
                "--bounds {k}: not among the --free parameters ({})",
                a.free.join(", ")
            ))
            .into());
        }
    }
    Ok(bounds)
}

pub fn render(r: &Identification, format: Format) -> Result<String> {
    if format == Format::Json {
        // Through a Value, whose keys are sorted, as every JSON the tool prints.
        return Ok(serde_json::to_string_pretty(&serde_json::to_value(r)?)? + "\n");
    }
    let t5 = identification::parameters(r, "∞");
    let t6 = identification::measured_vs_model(r, |m| m.to_string());
    let mut alt = Table::new(&["optimum", "rms_error_pct", "starts", "values"]);
    for (i, a) in r.alternatives.iter().enumerate() {
        alt.push(vec![
            (i + 1).to_string(),
            format!("{:.2}", a.rms_error_pct),
            a.starts.to_string(),
            a.values
                .iter()
                .map(|v| format!("{v:.4e}"))
                .collect::<Vec<_>>()
                .join(", "),
        ]);
    }
    let short: Vec<String> = r
        .parameters
        .iter()
        .map(|p| p.path.as_str())
        .map(|p| {
            p.rsplit('.')
                .take(2)
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect::<Vec<_>>()
                .join(".")
        })
        .collect();
    let mut head = vec!["correlation".to_string()];
    head.extend(short.iter().cloned());
    let mut corr = Table::new(&head.iter().map(String::as_str).collect::<Vec<_>>());
    for (i, row) in r.correlation.iter().enumerate() {
        let mut cells = vec![short[i].clone()];
        cells.extend(row.iter().map(|x| format!("{x:+.3}")));
        corr.push(cells);
    }
    let sv = r
        .singular_values
        .iter()
        .map(|v| format!("{v:.3e}"))
        .collect::<Vec<_>>()
        .join(", ");
    let added = identification::shapes_added(r);
    Ok(match format {
        Format::Markdown => format!("### Identified parameters (Table 5)\n\n{}\n{}### Measured vs model (Table 6; {})\n\n{}\nRMS {:.2} %, max {:.2} %\n\n### Optima reached by the starts\n\n{}", t5.markdown(), added.map_or(String::new(), |(t, l)| format!("### What the shapes add (relative standard errors)\n\n{}\n{l}\n\n", t.markdown())), r.method(), t6.markdown(), r.rms_error_pct, r.max_error_pct, alt.markdown()),
        Format::Csv => t6.csv(),
        _ => format!(
            "Identified parameters (Table 5 style)\n\n{}\n{}{}\nMeasured vs model frequencies (Table 6 style; {})\n\n{}\nRMS error {:.2} %, max {:.2} %; singular values of the Jacobian: {sv}\n\nOptima reached by the starts (best first)\n\n{}",
            t5.text(), added.map_or(String::new(), |(t, l)| format!("What the shapes add: relative standard errors with them and from the frequencies alone\n\n{}{l}\n\n", t.text())), corr.text(), r.method(), t6.text(), r.rms_error_pct, r.max_error_pct, alt.text()
        ),
    })
}
