//! The tables of an identification (paper Tables 5 and 6), shared by `identify` and the
//! campaign report.

use super::table::Table;
use crate::identify::Identification;

/// Table 5: parameter, value, standard error and relative standard error in %;
/// `infinite` is written where a standard error is unbounded.
pub fn parameters(id: &Identification, infinite: &str) -> Table {
    let mut t = Table::new(&["parameter", "value", "standard_error", "relative_se_pct"]);
    for p in &id.parameters {
        let (se, rel) = if p.standard_error.is_finite() {
            (
                format!("{:.3e}", p.standard_error),
                format!("{:.1}", p.relative_se_pct()),
            )
        } else {
            (infinite.to_string(), infinite.to_string())
        };
        t.push(vec![p.path.clone(), format!("{:.6e}", p.value), se, rel]);
    }
    t
}

/// Table 6: each measured frequency beside the model's, with the error in %; `mode` labels
/// the model's mode number.
pub fn measured_vs_model(id: &Identification, mode: impl Fn(usize) -> String) -> Table {
    let mut t = Table::new(&["mode", "measured_hz", "model_hz", "error_pct"]);
    for p in &id.pairs {
        t.push(vec![
            // Pairing by MAC leaves a measured mode without a model partner unpaired.
            if p.model_mode == 0 {
                "unpaired".into()
            } else {
                mode(p.model_mode)
            },
            format!("{:.2}", p.measured_hz),
            format!("{:.2}", p.model_hz),
            format!("{:+.2}", p.error_pct),
        ]);
    }
    t
}

/// With shapes in the objective: each parameter's relative standard error with the shapes and
/// from the frequencies alone at the same optimum, and both sets of singular values (a line
/// under the table). `None` for a frequency-only fit.
pub fn shapes_added(id: &Identification) -> Option<(Table, String)> {
    let f = id.frequencies_only.as_ref()?;
    let pct = |se: f64, v: f64| {
        if se.is_finite() {
            format!("{:.1}", 100.0 * se / v)
        } else {
            "inf".into()
        }
    };
    let mut t = Table::new(&["parameter", "with_shapes_pct", "frequencies_only_pct"]);
    for (p, se) in id.parameters.iter().zip(&f.standard_errors) {
        t.push(vec![
            p.path.clone(),
            pct(p.standard_error, p.value),
            pct(*se, p.value),
        ]);
    }
    let sv = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.3e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let line = format!(
        "singular values with shapes: {}; frequencies only: {}",
        sv(&id.singular_values),
        sv(&f.singular_values)
    );
    Some((t, line))
}
