use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, SearchLimit};
use rotormodal::report::{Format, Table};

#[derive(Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// What to compare the exact frequencies with: `fe` (the finite-element cross-check) or a
    /// file of reference frequencies in Hz (CSV/text, or JSON as `modes`/`peaks` print).
    #[arg(long, default_value = "fe", value_name = "fe|FILE")]
    against: String,
    /// Number of modes (default: 10, or as many as the file lists).
    #[arg(long)]
    count: Option<usize>,
    /// Longest finite element, m (with --against fe).
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    element_length: Option<f64>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &CompareArgs) -> Result<()> {
    let rotor = a.rotor.load()?;
    // With --against fe: the FE discretisation error each mode should have, from a second
    // solve on elements half as long (the error falls as h², so it is 4/3 of the change).
    let mut expected_error_hz: Option<Vec<f64>> = None;
    let (label, reference) = if a.against == "fe" {
        let n = a.count.unwrap_or(10);
        let limit = SearchLimit::Count {
            count: n,
            fmax_hz: None,
        };
        let options = FeOptions {
            element_length_m: a.element_length,
        };
        let r = fe_natural_frequencies(&rotor, options, limit)?;
        let finer = fe_natural_frequencies(
            &rotor,
            FeOptions {
                element_length_m: Some(0.5 * options.element_length_for(&rotor)),
            },
            limit,
        )?;
        expected_error_hz = Some(
            r.frequencies_hz
                .iter()
                .zip(&finer.frequencies_hz)
                .map(|(c, f)| 4.0 / 3.0 * (c - f).abs())
                .collect(),
        );
        ("fe_hz".to_string(), r.frequencies_hz)
    } else {
        if a.element_length.is_some() {
            return Err(UsageError("--element-length goes with --against fe".into()).into());
        }
        let mut f = rotormodal::freqlist::read(a.against.as_ref())?;
        if let Some(n) = a.count {
            f.truncate(n);
        }
        ("reference_hz".to_string(), f)
    };
    let n = reference.len();
    let exact = ExactSolver::new(&rotor).natural_frequencies(SearchLimit::Count {
        count: n,
        fmax_hz: None,
    })?;
    let mut t = Table::new(&["mode", "exact_hz", &label, "difference_pct"]);
    let mut rows = Vec::new();
    for (i, (e, o)) in exact.frequencies_hz.iter().zip(&reference).enumerate() {
        let d = 100.0 * (o - e) / e;
        t.push(vec![
            (i + 1).to_string(),
            format!("{e:.2}"),
            format!("{o:.2}"),
            format!("{d:+.3}"),
        ]);
        rows.push(serde_json::json!({"mode": i + 1, "exact_hz": e, label.clone(): o, "difference_pct": d}));
    }
    let max = rows
        .iter()
        .map(|r| r["difference_pct"].as_f64().unwrap_or(0.0).abs())
        .fold(0.0, f64::max);
    let rms = (rows
        .iter()
        .map(|r| r["difference_pct"].as_f64().unwrap_or(0.0).powi(2))
        .sum::<f64>()
        / rows.len().max(1) as f64)
        .sqrt();
    let format: Format = a.format.into();
    match format {
        Format::Json => super::emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&serde_json::json!({
                "rotor": rotor.name(), "against": a.against, "modes": rows, "max_abs_difference_pct": max, "rms_difference_pct": rms,
            }))?
        ))?,
        Format::Text => super::emit(&format!(
            "{}\nexact vs {}: max |difference| {max:.3} %, RMS {rms:.3} %\n\n{}",
            rotor.name(),
            a.against,
            t.text()
        ))?,
        _ => super::emit(&t.render(format))?,
    }
    if exact.frequencies_hz.len() < n {
        eprintln!(
            "warning: the exact solver found {} modes for {n} reference values",
            exact.frequencies_hz.len()
        );
    }
    if let Some(expected) = &expected_error_hz {
        // Three times the estimated discretisation error, and never below the rounding level
        // of either solution.
        let off: Vec<String> = exact
            .frequencies_hz
            .iter()
            .zip(&reference)
            .zip(expected)
            .enumerate()
            .filter(|(_, ((e, o), x))| (*o - *e).abs() > 3.0 * *x + 1e-8 * e.abs())
            .map(|(i, ((e, o), x))| {
                format!(
                    "mode {} ({:+.3} %, discretisation error about {:.1e} %)",
                    i + 1,
                    100.0 * (o - e) / e,
                    100.0 * x / e
                )
            })
            .collect();
        if !off.is_empty() {
            eprintln!(
                "warning: the FE and exact solutions disagree beyond the FE's discretisation error: {}; one of the two is wrong for this rotor (extreme stiffness ratios?): check with --element-length and report the rotor file",
                off.join(", ")
            );
        }
    }
    Ok(())
}
