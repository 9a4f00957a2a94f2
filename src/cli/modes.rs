use super::{FormatArg, RotorArgs, UsageError};
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use rotormodal::model::analysis::natural_frequencies;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, Indicator, ModeShape, ModesReport, SearchLimit};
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
    #[arg(long)]
    fmax: Option<f64>,
    /// Lower frequency, Hz (with --fmax).
    #[arg(long, default_value_t = 0.0)]
    fmin: f64,
    /// Exact solution reporting the paper's h (condition) or q (determinant) at each root, or
    /// the finite-element cross-check (fe).
    #[arg(long, value_enum, default_value_t = MethodArg::Condition)]
    method: MethodArg,
    /// Longest finite element, m (with --method fe); default the shorter of 5 mm and 1/400 of
    /// the shaft.
    #[arg(long, value_name = "M")]
    element_length: Option<f64>,
    /// Write the mode shapes (W and Φ along shaft and sleeves) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    shapes: Option<PathBuf>,
    /// Plot the mode shapes as SVG (paper Fig. 8).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &ModesArgs) -> Result<()> {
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
    let indicator = match a.method {
        MethodArg::Condition => Indicator::Condition,
        MethodArg::Determinant => Indicator::Determinant,
        MethodArg::Fe => return run_fe(a, &rotor, limit),
    };
    if a.element_length.is_some() {
        return Err(UsageError("--element-length goes with --method fe".into()).into());
    }
    let report = natural_frequencies(&rotor, limit, indicator)?;
    if report.missing > 0 {
        eprintln!(
            "warning: found {} of the {} modes asked for below {:.1} Hz; raise --fmax or lower --count",
            report.frequencies_hz.len(),
            report.frequencies_hz.len() + report.missing,
            report.searched_to_hz
        );
    }
    if report.frequencies_hz.is_empty() {
        eprintln!(
            "warning: no flexible mode in the band searched (up to {:.1} Hz)",
            report.searched_to_hz
        );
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
    print!("{}", render(&report, a.format.into())?);
    Ok(())
}

fn run_fe(a: &ModesArgs, rotor: &rotormodal::model::Rotor, limit: SearchLimit) -> Result<()> {
    if a.shapes.is_some() || a.plot.is_some() {
        return Err(UsageError(
            "--shapes and --plot come from the exact solver; drop --method fe for them".into(),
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
            eprintln!(
                "warning: the FE model has only {} flexible modes; shorten --element-length",
                r.frequencies_hz.len()
            );
        }
    }
    let format: Format = a.format.into();
    let out = match format {
        Format::Json => {
            serde_json::to_string_pretty(&serde_json::json!({
                "rotor": rotor.name,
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
                    rotor.name, r.elements, h, r.ndof, r.rigid_body_modes, t.text()
                ),
                _ => t.render(format),
            }
        }
    };
    print!("{out}");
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
    let mut t = Table::new(&[
        "mode",
        "frequency_hz",
        if r.indicator == Indicator::Condition {
            "h(root)"
        } else {
            "|q(root)|"
        },
        "h(root)/h(root±0.5%)",
    ]);
    for m in &r.modes {
        let ind = if r.indicator == Indicator::Condition {
            m.h
        } else {
            m.q_abs
        };
        t.push(vec![
            m.mode.to_string(),
            format!("{:.4}", m.frequency_hz),
            sci(ind),
            sci(m.h_dip),
        ]);
    }
    Ok(match format {
        Format::Text => format!(
            "{}\nexact Timoshenko solution; {} rigid-body mode(s) (zero frequency, not listed)\n\n{}",
            r.rotor,
            r.rigid_body_modes,
            t.text()
        ),
        Format::Markdown => {
            let mut row = Table::new(&r.modes.iter().map(|m| format!("ω{} (Hz)", m.mode)).collect::<Vec<_>>().iter().map(String::as_str).collect::<Vec<_>>());
            row.push(r.modes.iter().map(|m| format!("{:.1}", m.frequency_hz)).collect());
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

fn plot_shapes(path: &PathBuf, title: &str, shapes: &[ModeShape]) -> Result<()> {
    Ok(rotormodal::report::figures::mode_shapes(
        path,
        &format!("{title}: mode shapes W(x)"),
        shapes,
    )?)
}
