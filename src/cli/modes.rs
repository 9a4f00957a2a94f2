use super::progress::Steps;
use super::{FormatArg, RotorArgs, UsageError};
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use rotormodal::model::analysis::natural_frequencies;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, Indicator, ModeShape, ModesReport, RotorPoint, SearchLimit};
use rotormodal::report::{Format, Table};
use std::path::PathBuf;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodArg {
    /// Report the paper's h(ω) = 1/cond Q at each root (eq. 21).
    Condition,
    /// Report the paper's q(ω) = det Q at each root (eq. 20).
    Determinant,
    /// The finite-element cross-check (Timoshenko elements) instead of the exact solution.
    Fe,
}

#[derive(Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// Number of flexible modes (searching upward when --fmax is not given).
    #[arg(long, default_value_t = 10)]
    count: usize,
    /// Upper frequency, Hz: list every flexible mode up to it (with --count as a cap only if
    /// given explicitly).
    #[arg(long, allow_negative_numbers = true)]
    fmax: Option<f64>,
    /// Lower frequency, Hz (with --fmax).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    fmin: f64,
    /// Exact solution reporting the paper's h (condition) or q (determinant) at each root, or
    /// the finite-element cross-check (fe). Without it: the exact solution alone.
    #[arg(long, value_enum)]
    method: Option<MethodArg>,
    /// Report the paper's h(ω) = 1/cond Q at each root (as --method condition). Costs a dense
    /// SVD of order 4 per zone three times per root: slow on rotors of many sections.
    #[arg(long)]
    indicators: bool,
    /// Longest finite element, m (with --method fe); default the shorter of 5 mm and 1/400 of
    /// the shaft.
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    element_length: Option<f64>,
    /// Write the mode shapes (W and Φ along shaft and sleeves) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    shapes: Option<PathBuf>,
    /// Plot the mode shapes as SVG (paper Fig. 8).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Print each mode's deflection W at these positions on the shaft, m from its left end, or
    /// on a sleeve as `SLEEVE@M` (its own W, x also from the shaft's left end), exact and
    /// normalised as the shapes (largest |W| along all bodies 1); JSON gains `at_m`, `at_body`
    /// (`shaft` or the sleeve) and `w_at` (one row per mode).
    #[arg(
        long,
        value_name = "M|SLEEVE@M[,...]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    at: Vec<RotorPoint>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &ModesArgs) -> Result<()> {
    for (flag, v) in [("--fmin", Some(a.fmin)), ("--fmax", a.fmax)] {
        if let Some(v) = v {
            if !(v.is_finite() && v >= 0.0) {
                return Err(UsageError(format!(
                    "{flag}: expected a frequency of at least 0 Hz, found {v}"
                ))
                .into());
            }
        }
    }
    let rotor = a.rotor.load()?;
    let limit = match a.fmax {
        Some(fmax) => SearchLimit::Band {
            fmin_hz: a.fmin,
            fmax_hz: fmax,
        },
        None => {
            if a.count == 0 {
                return Err(UsageError("--count must be at least 1".into()).into());
            }
            SearchLimit::Count {
                count: a.count,
                fmax_hz: None,
            }
        }
    };
    let indicator = match (a.method, a.indicators) {
        (Some(MethodArg::Fe), true) => {
            return Err(UsageError(
                "--indicators are the exact model's; drop --method fe for them".into(),
            )
            .into())
        }
        (Some(MethodArg::Fe), false) => return run_fe(a, &rotor, limit),
        (Some(MethodArg::Condition), _) | (None, true) => Some(Indicator::Condition),
        (Some(MethodArg::Determinant), _) => Some(Indicator::Determinant),
        (None, false) => None,
    };
    if a.element_length.is_some() {
        return Err(UsageError("--element-length goes with --method fe".into()).into());
    }
    // A spinner if the roots take over a second (the indicators of a long rotor: minutes).
    let report = Steps::single("modes: exact roots")
        .around(|| natural_frequencies(&rotor, limit, indicator))?;
    if report.missing > 0 {
        super::paint::warn(format_args!(
            "found {} of the {} modes asked for below {:.1} Hz; raise --fmax or lower --count",
            report.frequencies_hz.len(),
            report.frequencies_hz.len() + report.missing,
            report.searched_to_hz
        ));
    }
    if report.frequencies_hz.is_empty() {
        super::paint::warn(format_args!(
            "no flexible mode in the band searched (up to {:.1} Hz)",
            report.searched_to_hz
        ));
    }
    if a.shapes.is_some() || a.plot.is_some() {
        let solver = ExactSolver::new(&rotor);
        let shapes: Vec<ModeShape> = report
            .frequencies_hz
            .iter()
            .map(|&f| solver.mode_shape(f, 400))
            .collect::<Result<_, _>>()?;
        if let Some(p) = &a.shapes {
            std::fs::write(p, shapes_csv(&shapes))
                .with_context(|| format!("cannot write {}", p.display()))?;
        }
        if let Some(p) = &a.plot {
            plot_shapes(p, &report.rotor, &shapes)?;
        }
    }
    if a.at.is_empty() {
        super::emit(&render(&report, a.format.into())?)?;
        return Ok(());
    }
    print_with_points(a, &rotor, &report)
}

/// The modes and each one's deflection at the `--at` points.
fn print_with_points(
    a: &ModesArgs,
    rotor: &rotormodal::model::Rotor,
    report: &ModesReport,
) -> Result<()> {
    let solver = ExactSolver::new(rotor);
    let w_at: Vec<Vec<f64>> = report
        .frequencies_hz
        .iter()
        .map(|&f| Ok(solver.mode_shape_at_points(f, 300, &a.at)?.1))
        .collect::<Result<_, rotormodal::model::ModelError>>()?;
    let format: Format = a.format.into();
    if format == Format::Json {
        let mut v = serde_json::to_value(report)?;
        v["at_m"] = serde_json::json!(a.at.iter().map(|p| p.x_m).collect::<Vec<_>>());
        v["at_body"] = serde_json::json!(a
            .at
            .iter()
            .map(|p| p.sleeve_name().unwrap_or("shaft"))
            .collect::<Vec<_>>());
        v["w_at"] = serde_json::json!(w_at);
        return super::emit(&(serde_json::to_string_pretty(&v)? + "\n"));
    }
    let mut head = vec!["mode".to_string(), "frequency_hz".to_string()];
    head.extend(a.at.iter().map(|p| match p.sleeve_name() {
        None => format!("W({} m)", p.x_m),
        Some(s) => format!("W({s}@{} m)", p.x_m),
    }));
    let mut t = Table::new(&head.iter().map(String::as_str).collect::<Vec<_>>());
    for (k, (f, w)) in report.frequencies_hz.iter().zip(&w_at).enumerate() {
        let mut row = vec![(k + 1).to_string(), format!("{f:.4}")];
        row.extend(w.iter().map(|x| format!("{x:+.4}")));
        t.push(row);
    }
    let shapes = match format {
        Format::Text => format!(
            "\ndeflection at the points (largest |W| along all bodies = 1)\n\n{}",
            t.text()
        ),
        _ => format!("\n{}", t.render(format)),
    };
    super::emit(&(render(report, format)? + &shapes))?;
    Ok(())
}

fn run_fe(a: &ModesArgs, rotor: &rotormodal::model::Rotor, limit: SearchLimit) -> Result<()> {
    if a.shapes.is_some() || a.plot.is_some() || !a.at.is_empty() {
        return Err(UsageError(
            "--shapes, --plot and --at come from the exact solver; drop --method fe for them"
                .into(),
        )
        .into());
    }
    let options = FeOptions {
        element_length_m: a.element_length,
    };
    let h = options.element_length_for(rotor);
    let r = fe_natural_frequencies(rotor, options, limit)?;
    if let SearchLimit::Count { count, .. } = limit {
        if r.frequencies_hz.len() < count {
            super::paint::warn(format_args!(
                "the FE model has only {} flexible modes; shorten --element-length",
                r.frequencies_hz.len()
            ));
        }
    }
    let format: Format = a.format.into();
    let out = match format {
        Format::Json => {
            serde_json::to_string_pretty(&serde_json::json!({
                "rotor": rotor.name(),
                "method": "fe",
                "element_length_m": h,
                "elements": r.elements,
                "dofs": r.ndof,
                "rigid_body_modes": r.rigid_body_modes,
                "frequencies_hz": r.frequencies_hz,
            }))? + "\n"
        }
        _ => {
            let mut t = Table::new(&["mode", "frequency_hz"]);
            for (i, f) in r.frequencies_hz.iter().enumerate() {
                t.push(vec![(i + 1).to_string(), format!("{f:.4}")]);
            }
            match format {
                Format::Text => format!(
                    "{}\nfinite elements: {} Timoshenko elements of at most {:.4} m, {} dofs; {} rigid-body mode(s) (not listed)\n\n{}",
                    rotor.name(), r.elements, h, r.ndof, r.rigid_body_modes, t.text()
                ),
                _ => t.render(format),
            }
        }
    };
    super::emit(&out)?;
    Ok(())
}

fn render(r: &ModesReport, format: Format) -> Result<String> {
    if format == Format::Json {
        return Ok(serde_json::to_string_pretty(r)? + "\n");
    }
    let sci = |x: f64| {
        if x == 0.0 {
            "<1e-16".to_string()
        } else {
            format!("{x:.2e}")
        }
    };
    let mut t = match r.indicator {
        Some(ind) => Table::new(&[
            "mode",
            "frequency_hz",
            if ind == Indicator::Condition {
                "h(root)"
            } else {
                "|q(root)|"
            },
            "h(root)/h(root±0.5%)",
        ]),
        None => Table::new(&["mode", "frequency_hz"]),
    };
    match r.indicator {
        Some(ind) => {
            for m in &r.modes {
                let value = if ind == Indicator::Condition {
                    m.h
                } else {
                    m.q_abs
                };
                t.push(vec![
                    m.mode.to_string(),
                    format!("{:.4}", m.frequency_hz),
                    sci(value),
                    sci(m.h_dip),
                ]);
            }
        }
        None => {
            for (i, f) in r.frequencies_hz.iter().enumerate() {
                t.push(vec![(i + 1).to_string(), format!("{f:.4}")]);
            }
        }
    }
    Ok(match format {
        Format::Text => format!(
            "{}\nexact Timoshenko solution; {} rigid-body mode(s) (zero frequency, not listed)\n\n{}",
            r.rotor,
            r.rigid_body_modes,
            t.text()
        ),
        Format::Markdown => {
            let heads: Vec<String> = (1..=r.frequencies_hz.len()).map(|m| format!("ω{m} (Hz)")).collect();
            let mut row = Table::new(&heads.iter().map(String::as_str).collect::<Vec<_>>());
            row.push(r.frequencies_hz.iter().map(|f| format!("{f:.1}")).collect());
            format!("**{}**: {} rigid-body mode(s)\n\n{}", r.rotor, r.rigid_body_modes, row.markdown())
        }
        _ => t.csv(),
    })
}

fn shapes_csv(shapes: &[ModeShape]) -> String {
    let mut out = String::from("mode,frequency_hz,body,x_m,w,phi_rad\n");
    for (i, s) in shapes.iter().enumerate() {
        for p in &s.shaft {
            out.push_str(&format!(
                "{},{},shaft,{},{},{}\n",
                i + 1,
                s.frequency_hz,
                p.x_m,
                p.w,
                p.phi
            ));
        }
        for (name, pts) in &s.sleeves {
            for p in pts {
                out.push_str(&format!(
                    "{},{},{},{},{},{}\n",
                    i + 1,
                    s.frequency_hz,
                    name,
                    p.x_m,
                    p.w,
                    p.phi
                ));
            }
        }
    }
    out
}

fn plot_shapes(path: &std::path::Path, title: &str, shapes: &[ModeShape]) -> Result<()> {
    Ok(rotormodal::report::figures::mode_shapes(
        path,
        &format!("{title}: mode shapes W(x)"),
        shapes,
    )?)
}
