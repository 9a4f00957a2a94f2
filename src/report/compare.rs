//! Exact frequencies beside a reference (the FE cross-check or a list), paper Table 4 style.

use super::{Format, Table};

/// What `compare` prints for `rotor` against `against` (the reference's column is `label`).
///
/// # Errors
/// Never in practice (JSON of plain numbers and strings).
pub fn render(
    rotor: &str,
    against: &str,
    label: &str,
    exact: &[f64],
    reference: &[f64],
    format: Format,
) -> Result<String, serde_json::Error> {
    let mut t = Table::new(&["mode", "exact_hz", label, "difference_pct"]);
    let mut rows = Vec::new();
    let mut diffs = Vec::new();
    for (i, (e, o)) in exact.iter().zip(reference).enumerate() {
        let d = 100.0 * (o - e) / e;
        t.push(vec![
            (i + 1).to_string(),
            format!("{e:.2}"),
            format!("{o:.2}"),
            format!("{d:+.3}"),
        ]);
        rows.push(serde_json::json!({"mode": i + 1, "exact_hz": e, label: o, "difference_pct": d}));
        diffs.push(d);
    }
    let max = diffs.iter().map(|d| d.abs()).fold(0.0, f64::max);
    let rms = (diffs.iter().map(|d| d * d).sum::<f64>() / diffs.len().max(1) as f64).sqrt();
    Ok(match format {
        Format::Json => {
            serde_json::to_string_pretty(&serde_json::json!({
                "rotor": rotor, "against": against, "modes": rows, "max_abs_difference_pct": max, "rms_difference_pct": rms,
            }))? + "\n"
        }
        Format::Text => format!(
            "{rotor}\nexact vs {against}: max |difference| {max:.3} %, RMS {rms:.3} %\n\n{}",
            t.text()
        ),
        _ => t.render(format),
    })
}
