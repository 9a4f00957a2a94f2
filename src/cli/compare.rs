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
    #[arg(long, value_name = "M")]
    element_length: Option<f64>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &CompareArgs) -> Result<()> {
    let rotor = a.rotor.load()?;
    let (label, reference) = if a.against == "fe" {
        let n = a.count.unwrap_or(10);
        let r = fe_natural_frequencies(
            &rotor,
            FeOptions {
                element_length_m: a.element_length,
            },
            SearchLimit::Count {
                count: n,
                fmax_hz: None,
            },
        )?;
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
                "rotor": rotor.name, "against": a.against, "modes": rows, "max_abs_difference_pct": max, "rms_difference_pct": rms,
            }))?
        ))?,
        Format::Text => super::emit(&format!(
            "{}\nexact vs {}: max |difference| {max:.3} %, RMS {rms:.3} %\n\n{}",
            rotor.name,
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
    Ok(())
}
