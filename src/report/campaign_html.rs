//! `report.html` of a campaign on the one page layout ([`super::page`]): the verdict first,
//! then Table 2 with the estimator's figures, the shapes (table, figure, animation), Tables 5
//! and 6, the MAC, the recordings and the model; and the figures it shows, each over the
//! campaign's band.

use super::campaign::{io, table2, table5, table6, verdict, ReportError};
use super::page::{Block, Page, Provenance, Section};
use super::plot::{self, ModeSeries};
use super::table::Table;
use super::{figures, identification};
use crate::campaign::CampaignResult;
use crate::signal::analysis::ChainData;
use std::path::Path;

/// Where a figure goes in the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Part {
    Table2,
    Shapes,
    Table6,
    Mac,
    Recordings,
    Model,
}

/// A figure of the folder: its file, its place, its caption.
pub(crate) type Fig = (&'static str, Part, &'static str);

/// The top of the campaign's band, Hz: the estimator's band (the campaign's `signal.fmax`),
/// else the highest analysed frequency of its recordings, else the model's band.
fn band_top_hz(r: &CampaignResult) -> f64 {
    if let Some(m) = &r.modal {
        return m.estimate.band_hz.1;
    }
    let spectra = r
        .recordings
        .iter()
        .filter_map(|o| o.result.as_ref().ok())
        .filter_map(|f| match &f.data {
            ChainData::Spectra(s) => s.frequencies_hz.last().copied(),
            ChainData::Frf(v) => v
                .iter()
                .filter_map(|h| h.frequencies_hz.last().copied())
                .reduce(f64::max),
        })
        .fold(0.0, f64::max);
    if spectra > 0.0 {
        spectra
    } else {
        r.model.top_hz
    }
}

/// The FRFs' unit ("(m/s^2)/N") from the first recording with a force channel.
pub(crate) fn frf_unit(r: &CampaignResult) -> String {
    r.recordings
        .iter()
        .filter_map(|o| o.result.as_ref().ok())
        .find_map(|f| match &f.data {
            ChainData::Spectra(s) => {
                let resp = s.responses.first()?;
                s.force_unit
                    .as_ref()
                    .map(|fu| format!("({})/{fu}", resp.unit))
            }
            ChainData::Frf(_) => None,
        })
        .unwrap_or_else(|| "SI unit of the FRF".into())
}

/// Evenly spaced frequencies of the h/q figure (besides the ladders at each root that draw the
/// dips to their depth): about 4 px apart on the page's figure, where the curves between
/// roots are smooth. The scan (a singular value decomposition per frequency) is most of the
/// time the report folder takes; 240 rather than 400 keeps it inside its 0.3 s.
const SCAN_POINTS: usize = 240;

use crate::model::analysis::scan_for_plot;

/// Writes the SVG figures into `dir`; each with its place and caption.
pub(crate) fn write_figures(r: &CampaignResult, dir: &Path) -> Result<Vec<Fig>, ReportError> {
    let mut figs = Vec::new();
    let good: Vec<_> = r
        .recordings
        .iter()
        .filter_map(|o| o.result.as_ref().ok().cloned())
        .collect();
    if let Some(m) = &r.modal {
        for (file, caption) in super::campaign_modal::write_figures(r, m, dir, &frf_unit(r))? {
            let part = if file == "measured-shapes.svg" {
                Part::Shapes
            } else {
                Part::Table2
            };
            figs.push((file, part, caption));
        }
    }
    if let Some(c) = &r.correlation {
        for (file, caption) in super::campaign_modal::write_mac_figures(c, dir)? {
            figs.push((file, Part::Mac, caption));
        }
    }
    let top = band_top_hz(r).max(2.0);
    figures::spectra(&dir.join("spectra.svg"), &good, Some(top))?;
    figs.push(("spectra.svg", Part::Recordings, "Spectra (|H1|, dB) and coherence per recording over the analysed band, the picked peaks marked"));
    let model = &r.model;
    let scan = scan_for_plot(&model.rotor, 1.0, top, &model.frequencies_hz, SCAN_POINTS)?;
    figures::indicators(
        &dir.join("indicators.svg"),
        "h(ω) and q(ω) of the identified model (Fig. 6/7)",
        &scan,
        &model.frequencies_hz,
    )?;
    figs.push(("indicators.svg", Part::Model, "h(ω) and q(ω) of the identified model on log scales over the campaign's band, its natural frequencies marked"));
    figures::mode_shapes(
        &dir.join("mode-shapes.svg"),
        "Mode shapes of the identified model (Fig. 8)",
        &model.shapes,
    )?;
    figs.push((
        "mode-shapes.svg",
        Part::Model,
        "Mode shapes along shaft (solid) and sleeves (dashed), normalised to max |W| = 1",
    ));
    if let Some(id) = &r.identification {
        let by = |f: fn(&crate::identify::Pair) -> f64| -> Vec<(usize, f64, Option<f64>)> {
            id.pairs
                .iter()
                .filter(|p| p.model_mode > 0)
                .map(|p| (p.model_mode, f(p), None))
                .collect()
        };
        let (meas, model) = (by(|p| p.measured_hz), by(|p| p.model_hz));
        plot::modes(
            &dir.join("frequencies.svg"),
            "Measured vs model natural frequencies",
            ("model mode", "frequency (Hz)"),
            &[
                ModeSeries {
                    label: "measured (Table 2)".into(),
                    points: &meas,
                },
                ModeSeries {
                    label: "identified model".into(),
                    points: &model,
                },
            ],
        )?;
        figs.push((
            "frequencies.svg",
            Part::Table6,
            "Measured and model natural frequencies by model mode",
        ));
    }
    Ok(figs)
}

/// Table 5 for the page: value with its unit, the start (the file's value with the
/// campaign's `set`), the bounds searched, the standard errors.
fn table5_full(r: &CampaignResult, campaign: Option<&Path>) -> Option<Table> {
    let id = r.identification.as_ref()?;
    let spec = campaign.and_then(|c| crate::campaign::CampaignSpec::from_file(c).ok());
    let bounds = spec
        .as_ref()
        .and_then(|s| s.identify.as_ref())
        .map(|i| i.bounds.clone())
        .unwrap_or_default();
    let mut rotor = r.rotor.clone();
    let mut t = Table::new(&[
        "parameter",
        "value",
        "unit",
        "start",
        "bounds",
        "standard_error",
        "relative_se_pct",
    ]);
    for p in &id.parameters {
        let start = rotor.get(&p.path).ok().flatten();
        let (lo, hi) = bounds
            .get(&p.path)
            .map(|b| (b[0], b[1]))
            .unwrap_or_else(|| crate::identify::default_bounds(&p.path, start.unwrap_or(p.value)));
        let finite = p.standard_error.is_finite();
        t.push(vec![
            p.path.clone(),
            format!("{:.4e}", p.value),
            super::columns::parameter_unit(&p.path).into(),
            start.map_or("-".into(), |v| format!("{v:.4e}")),
            format!(
                "{lo:.3e} … {hi:.3e}{}",
                if p.at_bound { " (at a bound)" } else { "" }
            ),
            if finite {
                format!("{:.3e}", p.standard_error)
            } else {
                "inf".into()
            },
            if finite {
                format!("{:.1}", p.relative_se_pct())
            } else {
                "inf".into()
            },
        ]);
    }
    Some(t)
}

/// The figures of `part`, read back from `dir`, as blocks.
fn figure_blocks(dir: &Path, figs: &[Fig], part: Part) -> Result<Vec<Block>, ReportError> {
    let mut v = Vec::new();
    for (file, _, caption) in figs.iter().filter(|f| f.1 == part) {
        let svg = std::fs::read_to_string(dir.join(file)).map_err(io("read", &dir.join(file)))?;
        v.push(Block::figure(file.trim_end_matches(".svg"), &svg, caption));
    }
    Ok(v)
}

/// The recordings as a table: file, points, hits, peaks or why left out.
fn recordings_table(r: &CampaignResult) -> Table {
    let mut t = Table::new(&[
        "file",
        "hit",
        "response",
        "hits accepted",
        "peaks (Hz) or why left out",
    ]);
    for o in &r.recordings {
        let (hits, peaks) = match &o.result {
            Ok(f) => (
                f.hits.iter().filter(|h| h.accepted).count().to_string(),
                f.channels
                    .first()
                    .map(|c| {
                        c.peaks
                            .iter()
                            .map(|p| format!("{:.2}", p.frequency_hz))
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                    .unwrap_or_default(),
            ),
            Err(e) => ("-".into(), format!("left out: {e}")),
        };
        t.push(vec![
            o.spec.file.clone(),
            o.spec.hit.clone(),
            o.spec.response.to_string(),
            hits,
            peaks,
        ]);
    }
    t
}

/// `report.html`: the layout's page for the campaign, its figures inline.
pub(crate) fn html(
    r: &CampaignResult,
    dir: &Path,
    figs: &[Fig],
    campaign: Option<&Path>,
) -> Result<String, ReportError> {
    let page = Page {
        kind: "Modal test report".into(),
        title: r.name.clone(),
        summary_title: "Verdict".into(),
        summary: verdict(r),
        warnings: r.warnings.clone(),
        sections: sections(r, dir, figs, campaign)?,
    };
    let provenance = match campaign {
        Some(c) => Provenance::of_campaign(c),
        None => {
            let mut p = Provenance::default();
            p.add("rotor", &r.rotor_path);
            p
        }
    };
    Ok(super::page::render(&page, &provenance)? + "\n")
}

/// The page's sections after the verdict.
fn sections(
    r: &CampaignResult,
    dir: &Path,
    figs: &[Fig],
    campaign: Option<&Path>,
) -> Result<Vec<Section>, ReportError> {
    let mut sections = Vec::new();
    let mut t2 = vec![
        Block::para(format!(
            "Method: {}.",
            match &r.modal {
                Some(_) => "the modal estimator (poles of all FRFs together)",
                None => "the peak picker, peaks combined across recordings",
            }
        )),
        Block::table(&table2(r)),
    ];
    t2.extend(figure_blocks(dir, figs, Part::Table2)?);
    sections.push(Section::new("Measured natural frequencies (Table 2)", t2));
    if let Some(Ok(shapes)) = r.modal.as_ref().map(|m| &m.shapes) {
        let mut b = vec![Block::para(format!(
            "Reference point {}; points {}.",
            shapes.reference,
            shapes.points.join(", ")
        ))];
        b.push(Block::table(&super::campaign_modal::shapes_table(shapes)));
        b.extend(figure_blocks(dir, figs, Part::Shapes)?);
        sections.push(Section::new("Mode shapes at the points", b));
    }
    if let Some(a) = super::animation::html(r) {
        sections.push(Section::new(
            "Animated mode shapes",
            vec![Block::Html { html: a }],
        ));
    }
    if let (Some(t5), Some(t6), Some(id)) = (
        table5_full(r, campaign),
        table6(r),
        r.identification.as_ref(),
    ) {
        sections.push(Section::new(
            "Identified parameters (Table 5)",
            vec![Block::table(&t5)],
        ));
        if let Some((t, line)) = identification::shapes_added(id) {
            sections.push(Section::new("What the shapes add", vec![Block::para("Relative standard errors with the shapes and from the frequencies alone, at the same optimum."), Block::table(&t), Block::para(line)]));
        }
        let mut b = vec![Block::para(format!("{}.", id.method())), Block::table(&t6)];
        b.extend(figure_blocks(dir, figs, Part::Table6)?);
        sections.push(Section::new("Measured against model (Table 6)", b));
    } else if let Some(t5) = table5(r) {
        sections.push(Section::new(
            "Identified parameters (Table 5)",
            vec![Block::table(&t5)],
        ));
    }
    if let Some(c) = &r.correlation {
        let mut b = vec![
            Block::para(format!(
                "Measured shapes against the model's at {}.",
                c.points.join(", ")
            )),
            Block::table(&super::campaign_modal::mac_table(c)),
        ];
        b.extend(figure_blocks(dir, figs, Part::Mac)?);
        sections.push(Section::new("MAC", b));
    }
    let mut b = vec![Block::table(&recordings_table(r))];
    b.extend(figure_blocks(dir, figs, Part::Recordings)?);
    sections.push(Section::new("Recordings", b));
    sections.push(Section::new(
        "The identified model",
        figure_blocks(dir, figs, Part::Model)?,
    ));
    Ok(sections)
}
