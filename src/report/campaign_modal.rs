//! The modal estimator's part of a campaign report: Table 2 from the estimated modes with their
//! shapes at the points, the shapes table, the JSON object, and the figures (stabilization
//! diagram, FRF resynthesis, measured shapes over the model's) and the test as a UFF file.

use super::campaign::ReportError;
use super::figures;
use super::table::Table;
use crate::campaign::{CampaignModal, CampaignResult, MeasuredShapes};
use std::path::Path;

/// Table 2 from the estimator: frequency, its spread across model orders, damping, MPC and
/// the normalised shape's real part at each point.
pub fn table2(m: &CampaignModal) -> Table {
    let points: Vec<String> = match &m.shapes {
        Ok(s) => s.points.iter().map(|p| format!("phi_{p}")).collect(),
        Err(_) => Vec::new(),
    };
    let mut header = vec!["mode", "measured_hz", "spread_hz", "damping_pct", "mpc"];
    header.extend(points.iter().map(String::as_str));
    let mut t = Table::new(&header);
    for (i, e) in m.estimate.modes.iter().enumerate() {
        let mut row = vec![
            format!("ω{}", i + 1),
            format!("{:.2}", e.frequency_hz),
            format!("{:.3}", e.frequency_spread_hz),
            format!("{:.2}", 100.0 * e.damping_ratio),
        ];
        match &m.shapes {
            Ok(s) => {
                row.push(format!("{:.3}", s.modes[i].mpc));
                row.extend(s.modes[i].shape.iter().map(|c| format!("{:+.3}", c[0])));
            }
            Err(_) => row.push(format!("{:.3}", e.mpc)),
        }
        t.push(row);
    }
    t
}

/// The shapes at the points, one row per (mode, point): normalised (re, im) and, where the
/// test has a driving point, mass-normalised.
pub fn shapes_table(s: &MeasuredShapes) -> Table {
    let mut t = Table::new(&[
        "mode",
        "frequency_hz",
        "point",
        "x_m",
        "re",
        "im",
        "mass_normalised_per_sqrt_kg",
    ]);
    for (i, m) in s.modes.iter().enumerate() {
        for (k, p) in s.points.iter().enumerate() {
            t.push(vec![
                format!("{}", i + 1),
                format!("{:.3}", m.frequency_hz),
                p.clone(),
                format!("{:.4}", s.positions_m[k]),
                format!("{:+.4}", m.shape[k][0]),
                format!("{:+.4}", m.shape[k][1]),
                m.mass_normalised
                    .as_ref()
                    .map_or("-".into(), |v| format!("{:+.5e}", v[k])),
            ]);
        }
    }
    t
}

/// `report.json`'s `modal` object: the band, the fit per FRF, the modes with their shapes
/// over the FRFs, the shapes at the points (or why there are none) and every pole per order.
pub fn json(m: &CampaignModal) -> serde_json::Value {
    let e = &m.estimate;
    serde_json::json!({
        "band_hz": e.band_hz,
        "response_only": e.response_only,
        "modes": e.modes,
        "fit": e.fit,
        "shapes": m.shapes.as_ref().ok(),
        "no_shapes_because": m.shapes.as_ref().err(),
        "diagram": e.diagram,
    })
}

/// The model mode drawn with measured mode i: the identification's pair, else the same order.
fn model_of(r: &CampaignResult, modes: usize) -> Vec<Option<usize>> {
    match &r.identification {
        Some(id) => (0..modes)
            .map(|i| id.pairs.get(i).map(|p| p.model_mode.saturating_sub(1)))
            .collect(),
        None => (0..modes).map(Some).collect(),
    }
}

/// Writes the estimator's figures and `test.uff` into `dir`; the figures with their captions.
///
/// # Errors
/// [`ReportError`] when a figure cannot be drawn or the UFF file written.
pub fn write_figures(
    r: &CampaignResult,
    m: &CampaignModal,
    dir: &Path,
) -> Result<Vec<(&'static str, &'static str)>, ReportError> {
    let mut figs = Vec::new();
    figures::stabilization(&dir.join("stabilization.svg"), &m.test, &m.estimate)?;
    figs.push((
        "stabilization.svg",
        "Stabilization diagram: poles per model order over Σ|H|, the selected modes marked",
    ));
    figures::resynthesis(&dir.join("resynthesis.svg"), &m.test, &m.estimate)?;
    figs.push((
        "resynthesis.svg",
        "Measured FRFs and their resynthesis from the estimated modes",
    ));
    if let Ok(s) = &m.shapes {
        figures::measured_shapes(
            &dir.join("measured-shapes.svg"),
            "Measured shapes at the points over the model's (Fig. 8 with the test points)",
            &r.model.shapes,
            s,
            &model_of(r, s.modes.len()),
        )?;
        figs.push((
            "measured-shapes.svg",
            "Measured mode shapes at the points (dots) over the identified model's",
        ));
    }
    super::uff::write_uff(&dir.join("test.uff"), &m.test, &m.estimate)?;
    Ok(figs)
}
