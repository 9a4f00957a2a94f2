//! `identify --measured runup.json`: bearing parameters from a run-up's measured critical
//! speeds, printed.

use super::FormatArg;
use anyhow::Result;
use rotormodal::model::RotorSpec;
use std::path::Path;

/// `identify --measured runup.json`: the free parameters fitted to the measured criticals.
pub fn identify_criticals(
    spec: &RotorSpec,
    params: &[rotormodal::identify::Parameter],
    path: &Path,
    format: FormatArg,
) -> Result<()> {
    use rotormodal::report::Table;
    super::refuse_csv("identify --measured RUNUP.json", format)?;
    let measured = rotormodal::identify::read_measured_criticals(path)?;
    let fit = rotormodal::identify::identify_from_criticals(spec, params, &measured, 40)?;
    if format == FormatArg::Json {
        let v = serde_json::to_value(&fit)?;
        return super::emit(&(serde_json::to_string_pretty(&v)? + "\n"));
    }
    let mut p = Table::new(&[
        "parameter",
        "value",
        "se",
        "se_pct",
        "at_bound",
        "se_linear",
    ]);
    for q in &fit.parameters {
        p.push(vec![
            q.path.clone(),
            format!("{:.5e}", q.value),
            format!("{:.3e}", q.se),
            format!("{:.2}", 100.0 * q.se / q.value),
            if q.at_bound { "yes" } else { "" }.into(),
            if q.se_linear { "yes" } else { "no" }.into(),
        ]);
    }
    let mut t = Table::new(&[
        "order",
        "whirl",
        "measured_rpm",
        "se_rpm",
        "model_rpm",
        "model",
        "error_pct",
        "AF",
        "model_AF",
    ]);
    for q in &fit.pairs {
        t.push(vec![
            format!("{}", q.measured.order),
            format!("{:?}", q.measured.whirl).to_lowercase(),
            format!("{:.2}", q.measured.speed_rpm),
            format!("{:.2}", q.measured.speed_se_rpm),
            format!("{:.2}", q.model_rpm),
            match (q.response_peak, q.measured.position_m) {
                (true, Some(x)) => format!("response peak at {x} m"),
                _ => "order-line crossing".into(),
            },
            format!("{:+.3}", q.error_pct),
            q.measured
                .amplification_factor
                .map_or("-".into(), |v| format!("{v:.2}")),
            q.model_af.map_or("-".into(), |v| format!("{v:.2}")),
        ]);
    }
    let md = format == FormatArg::Markdown;
    let tab = |t: &Table| if md { t.markdown() } else { t.text() };
    for n in &fit.notes {
        super::paint::warn(n);
    }
    super::emit(&format!(
        "Identified from measured critical speeds{} ({} iterations, {}; χ² = {:.1} on {} degrees of freedom; standard errors scaled by √(χ²/dof) where it exceeds 1)\n\n{}\nMeasured against model critical speeds\n\n{}",
        if fit.uses_af { " and amplification factors" } else { "" },
        fit.iterations,
        if fit.converged { "converged" } else { "NOT converged" },
        fit.chi_squared,
        fit.degrees_of_freedom,
        tab(&p),
        tab(&t)
    ))
}
