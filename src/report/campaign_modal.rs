//! The modal estimator's part of a campaign report: Table 2 from the estimated modes with their
//! shapes at the points, the shapes table, the JSON object, and the figures (stabilization
//! diagram, FRF resynthesis, measured shapes over the model's) and the test as a UFF file.

use super::campaign::ReportError;
use super::figures;
use super::table::Table;
use crate::campaign::{CampaignModal, CampaignResult, Correlation, MeasuredShapes};
use std::path::Path;

/// Table 2 from the estimator: frequency, its spread across model orders, damping, MPC and
/// the normalised shape's real part at each point.
pub fn table2(m: &CampaignModal) -> Table {
    let points: Vec<String> = match &m.shapes {
        Ok(s) => s.points.iter().map(|p| format!("phi_{p}")).collect(),
        Err(_) => Vec::new(),
    };
    let mut header = vec![
        "mode",
        "measured_hz",
        "spread_hz",
        "damping_pct",
        "mpc",
        "mpd_deg",
    ];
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
                row.push(format!("{:.1}", s.modes[i].mpd_deg));
                row.extend(s.modes[i].shape.iter().map(|c| format!("{:+.3}", c[0])));
            }
            Err(_) => {
                row.push(format!("{:.3}", e.mpc));
                row.push(format!("{:.1}", e.mpd_deg));
            }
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
    let mut shapes = serde_json::to_value(m.shapes.as_ref().ok()).unwrap_or_default();
    // Each location with its point's name (the campaign's `[points]` key).
    if let (Ok(s), Some(locs)) = (&m.shapes, shapes["locations"].as_array_mut()) {
        for (l, p) in locs.iter_mut().zip(&s.points) {
            l["point"] = p.clone().into();
        }
    }
    serde_json::json!({
        "band_hz": e.band_hz,
        "response_only": e.response_only,
        "modes": e.modes,
        "fit": e.fit,
        "shapes": shapes,
        "no_shapes_because": m.shapes.as_ref().err(),
        "diagram": e.diagram,
    })
}

/// The model mode drawn with measured mode i: the identification's pair, else the same order.
pub(crate) fn model_of(r: &CampaignResult, modes: usize) -> Vec<Option<usize>> {
    match &r.identification {
        Some(id) => (0..modes)
            .map(|i| id.pairs.get(i).and_then(|p| p.model_mode.checked_sub(1)))
            .collect(),
        None => (0..modes).map(Some).collect(),
    }
}

/// Writes the estimator's figures into `dir` (the FRFs in dB re 1 `unit`); the figures with
/// their captions.
///
/// # Errors
/// [`ReportError`] when a figure cannot be drawn.
pub fn write_figures(
    r: &CampaignResult,
    m: &CampaignModal,
    dir: &Path,
    unit: &str,
) -> Result<Vec<(&'static str, &'static str)>, ReportError> {
    let mut figs = Vec::new();
    figures::stabilization(&dir.join("stabilization.svg"), &m.test, &m.estimate)?;
    figs.push((
        "stabilization.svg",
        "Stabilization diagram: poles per model order over Σ|H|, the selected modes as dashed lines",
    ));
    figures::frf(&dir.join("resynthesis.svg"), &m.test, &m.estimate, unit)?;
    figs.push((
        "resynthesis.svg",
        "Measured FRFs (solid) and their resynthesis from the estimated modes (dashed): magnitude, phase, coherence",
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
    Ok(figs)
}

/// The MAC matrix: measured modes (rows, Table 2 order) against model modes (columns,
/// ascending), with each measured mode's partner by shape.
pub fn mac_table(c: &Correlation) -> Table {
    let mut header = vec!["measured".to_string()];
    header.extend(
        c.model_hz
            .iter()
            .enumerate()
            .map(|(k, f)| format!("model {} ({f:.1} Hz)", k + 1)),
    );
    header.push("by_shape".into());
    let mut t = Table {
        header,
        rows: Vec::new(),
    };
    for (i, row) in c.matrix.iter().enumerate() {
        let mut cells = vec![format!("ω{} ({:.2} Hz)", i + 1, c.measured_hz[i])];
        cells.extend(row.iter().map(|v| format!("{v:.3}")));
        cells.push(
            c.pairs[i]
                .model
                .map_or("none".into(), |k| format!("model {}", k + 1)),
        );
        t.push(cells);
    }
    t
}

/// `report.json`'s `mac` object.
pub fn mac_json(c: &Correlation) -> serde_json::Value {
    serde_json::json!({
        "points": c.points,
        "measured_hz": c.measured_hz,
        "model_hz": c.model_hz,
        "matrix": c.matrix,
        "auto_mac": c.auto_mac,
        "pairs": c.pairs,
        "threshold": c.threshold,
    })
}

/// The MAC matrix and the AutoMAC as SVG figures; their captions.
///
/// # Errors
/// [`ReportError`] when a figure cannot be drawn.
pub fn write_mac_figures(
    c: &Correlation,
    dir: &Path,
) -> Result<Vec<(&'static str, &'static str)>, ReportError> {
    let rows: Vec<String> = c
        .measured_hz
        .iter()
        .enumerate()
        .map(|(i, f)| format!("ω{} {f:.1} Hz", i + 1))
        .collect();
    let columns: Vec<String> = c
        .model_hz
        .iter()
        .enumerate()
        .map(|(k, f)| format!("{} {f:.0} Hz", k + 1))
        .collect();
    super::plot::matrix(
        &dir.join("mac.svg"),
        &format!("MAC at points {}", c.points.join(", ")),
        ("measured", &rows),
        ("model mode", &columns),
        &c.matrix,
    )?;
    super::plot::matrix(
        &dir.join("automac.svg"),
        &format!("AutoMAC of the measured shapes at {}", c.points.join(", ")),
        ("measured", &rows),
        ("measured", &rows),
        &c.auto_mac,
    )?;
    Ok(vec![
        (
            "mac.svg",
            "MAC of the measured shapes against the model's at the points",
        ),
        (
            "automac.svg",
            "AutoMAC: how well the points tell the measured modes apart",
        ),
    ])
}

/// The campaign's UFF file: its points numbered along the shaft, each FRF between its hit and
/// response points' nodes, the units of its channels, the shapes at the points.
pub fn uff_content<'a>(
    r: &'a CampaignResult,
    m: &'a crate::campaign::CampaignModal,
) -> super::uff::UffContent<'a> {
    use super::uff::{frf_units, number_points, UffContent, UffFrf, UffNode};
    let files = r.recordings.iter().filter_map(|o| o.result.as_ref().ok());
    let units = frf_units(&m.test, files);
    let positions: Vec<(String, f64)> = m.points.iter().map(|(k, p)| (k.clone(), p.x_m)).collect();
    let mut content = UffContent::without_points(&m.test, &m.estimate, &[]);
    content.points = number_points(&positions);
    content.shapes = m.shapes.as_ref().ok();
    let node = |name: &str| {
        content.node_of(name).cloned().unwrap_or(UffNode {
            number: 0,
            name: name.to_string(),
        })
    };
    let frfs: Vec<UffFrf> = content
        .frfs
        .iter()
        .zip(&m.frf_points)
        .zip(units)
        .map(|((f, p), (response_unit, force_unit))| {
            let (response, reference) = match p {
                Some(p) => (node(&p.response), node(&p.hit)),
                None => (f.response.clone(), f.reference.clone()),
            };
            UffFrf {
                response,
                reference,
                response_unit,
                force_unit,
            }
        })
        .collect();
    content.frfs = frfs;
    content
}
