use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::correlate::{evaluate_points, place_points, standard_errors, Placement};
use rotormodal::report::{Format, Table};

#[derive(Args, Debug)]
pub struct PointsArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// Number of measuring points to propose.
    #[arg(long, default_value_t = 3)]
    count: usize,
    /// The first K flexible modes to tell apart.
    #[arg(long, default_value_t = 5)]
    modes: usize,
    /// Current points to compare with, m from the shaft's left end (e.g. 0.02,1.57,3.12).
    #[arg(
        long,
        value_name = "M[,M...]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    against: Vec<f64>,
    /// Free parameters (dotted paths): print the relative standard errors the frequencies and
    /// the shapes at each set of points could give them (Fisher information).
    #[arg(long, value_name = "PATH[,PATH...]", value_delimiter = ',')]
    free: Vec<String>,
    /// Relative noise of the frequencies for --free (default 0.05: a model's misfit, as the
    /// paper's 5 %; 1e-4 for the estimator's own accuracy).
    #[arg(long, default_value_t = 0.05)]
    frequency_noise: f64,
    /// Noise of the unit-norm shapes for --free (default 0.01).
    #[arg(long, default_value_t = 0.01)]
    shape_noise: f64,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &PointsArgs) -> Result<()> {
    if !(a.frequency_noise > 0.0 && a.shape_noise > 0.0) {
        return Err(
            UsageError("--frequency-noise and --shape-noise must be above 0".into()).into(),
        );
    }
    if a.count < 2 || a.modes == 0 {
        return Err(UsageError(format!(
            "--count: expected at least 2 points (and --modes at least 1), found {} and {}",
            a.count, a.modes
        ))
        .into());
    }
    let rotor = a.rotor.load()?;
    let l = rotor.length_m();
    if let Some(x) = a.against.iter().find(|x| !(**x >= 0.0 && **x <= l)) {
        return Err(UsageError(format!(
            "--against: expected positions on the shaft, 0 to {l:.4} m, found {x} m"
        ))
        .into());
    }
    let proposed = place_points(&rotor, a.modes, a.count)?;
    let against = if a.against.is_empty() {
        None
    } else {
        Some(evaluate_points(&rotor, a.modes, &a.against)?)
    };
    let errors = identifiability(a, &proposed, against.as_ref())?;
    let format: Format = a.format.into();
    if format == Format::Json {
        let se = errors.as_ref().map(|(o, p, c)| {
            serde_json::json!({ "free": a.free, "frequencies_only": o, "proposed": p, "against": c,
                "frequency_noise": a.frequency_noise, "shape_noise": a.shape_noise })
        });
        let v =
            serde_json::json!({ "proposed": proposed, "against": against, "standard_errors": se });
        return super::emit(&(serde_json::to_string_pretty(&v)? + "\n"));
    }
    let mut s = placement_text("Proposed points", &proposed, format);
    if let Some(c) = &against {
        s.push('\n');
        s.push_str(&placement_text("Against the current points", c, format));
    }
    if let Some((o, p, c)) = &errors {
        let mut t = Table::new(&[
            "parameter",
            "frequencies_only_pct",
            "with_proposed_pct",
            "with_current_pct",
        ]);
        let pct = |v: Option<f64>| v.map_or("undetermined".into(), |x| format!("{:.1}", 100.0 * x));
        for (k, path) in a.free.iter().enumerate() {
            t.push(vec![
                path.clone(),
                pct(o[k]),
                pct(p[k]),
                c.as_ref().map_or("-".into(), |c| pct(c[k])),
            ]);
        }
        s.push_str(&format!(
            "\nRelative standard errors (Fisher information; frequencies ±{} relative, shapes ±{} of their norm)\n\n{}",
            a.frequency_noise,
            a.shape_noise,
            render(&t, format)
        ));
    }
    super::emit(&s)
}

/// Relative standard errors of `--free`: frequencies only, with the proposed points, with
/// `--against` (none without `--free`).
type Errors = (Vec<Option<f64>>, Vec<Option<f64>>, Option<Vec<Option<f64>>>);

fn identifiability(
    a: &PointsArgs,
    proposed: &Placement,
    against: Option<&Placement>,
) -> Result<Option<Errors>> {
    if a.free.is_empty() {
        return Ok(None);
    }
    let spec = a.rotor.spec()?;
    let noise = (a.frequency_noise, a.shape_noise);
    let at = |p: Option<&Placement>| {
        standard_errors(
            &spec,
            &a.free,
            a.modes,
            p.map(|p| p.positions_m.as_slice()),
            noise,
        )
    };
    let only = at(None)?;
    let prop = at(Some(proposed))?;
    let cur = against.map(|c| at(Some(c))).transpose()?;
    Ok(Some((only, prop, cur)))
}

fn render(t: &Table, format: Format) -> String {
    match format {
        Format::Markdown => t.markdown(),
        Format::Csv => t.csv(),
        _ => t.text(),
    }
}

fn placement_text(title: &str, p: &Placement, format: Format) -> String {
    let mut t = Table::new(&["mode", "frequency_hz"]);
    let mut header: Vec<String> = t.header.clone();
    header.extend((1..=p.frequencies_hz.len()).map(|k| format!("automac_{k}")));
    t.header = header;
    for (i, f) in p.frequencies_hz.iter().enumerate() {
        let mut row = vec![(i + 1).to_string(), format!("{f:.2}")];
        row.extend(p.auto_mac[i].iter().map(|v| format!("{v:.3}")));
        t.push(row);
    }
    let at: Vec<String> = p.positions_m.iter().map(|x| format!("{x:.3}")).collect();
    format!(
        "{title}: {} m (largest off-diagonal AutoMAC {:.3})\n\n{}",
        at.join(", "),
        p.worst,
        render(&t, format)
    )
}
