//! The diagnose report: the verdict first, then per campaign the shifts and the parameters,
//! the angle trends; JSON for scripts; the Fig. 9-style figures.

use super::campaign::ReportError;
use super::plot;
use super::{Format, Table};
use crate::campaign::CampaignResult;
use crate::diagnose::{Comparison, Diagnosis, ParameterStatus};
use std::path::Path;

/// The shifts of one comparison.
pub fn shifts_table(c: &Comparison) -> Table {
    let mut t = Table::new(&[
        "mode",
        "partner",
        "baseline_hz",
        "hz",
        "shift_pct",
        "uncertainty_pct",
        "significant",
        "damping_change_pct",
        "mac",
    ]);
    for s in &c.shifts {
        t.push(vec![
            s.mode.to_string(),
            s.partner.to_string(),
            format!("{:.3}", s.baseline_hz),
            format!("{:.3}", s.hz),
            format!("{:+.3}", s.shift_pct),
            format!("{:.3}", s.uncertainty_pct),
            if s.significant { "yes" } else { "no" }.into(),
            s.damping_change_pct
                .map_or("-".into(), |d| format!("{d:+.3}")),
            s.mac.map_or("-".into(), |m| format!("{m:.3}")),
        ]);
    }
    t
}

/// The parameter changes of one comparison.
pub fn parameters_table(c: &Comparison) -> Table {
    let mut t = Table::new(&[
        "parameter",
        "unit",
        "baseline",
        "value",
        "ratio",
        "ratio_se",
        "verdict",
    ]);
    for p in &c.parameters {
        // A ratio the verdict does not state (undetermined, or an artefact of fitting a
        // change of another kind) is not printed as if it were a measurement.
        let stated = matches!(
            p.status,
            ParameterStatus::Changed | ParameterStatus::Unchanged
        );
        let shown = |x: f64| {
            if stated {
                format!("{x:.3}")
            } else {
                "–".into()
            }
        };
        t.push(vec![
            p.path.clone(),
            super::columns::parameter_unit(&p.path).into(),
            format!("{:.4e}", p.baseline),
            format!("{:.4e}", p.value),
            shown(p.ratio),
            shown(p.ratio_se),
            p.status.word().into(),
        ]);
    }
    t
}

/// Text or Markdown: the verdict, then the evidence.
pub fn render(d: &Diagnosis, format: Format) -> String {
    let h = |s: &str| match format {
        Format::Markdown => format!("## {s}\n\n"),
        _ => format!("{s}\n\n"),
    };
    let mut out = h(&format!("Diagnosis against {}", d.baseline));
    for v in &d.verdict {
        out.push_str(&format!("- {v}\n"));
    }
    for c in &d.comparisons {
        out.push('\n');
        let cond = match (c.condition.angle_deg, c.condition.support) {
            (Some(a), _) => format!(" at {a}°"),
            _ => String::new(),
        };
        out.push_str(&h(&format!(
            "{}{cond}: shifts against the baseline (paired by {}; intervals at {:.0} %, test-to-test repeatability {:.3} %)",
            c.name,
            c.paired_by,
            100.0 * d.confidence,
            100.0 * d.repeatability
        )));
        out.push_str(&shifts_table(c).render(format));
        if let Some(l) = &c.localisation {
            out.push('\n');
            out.push_str(&h(&format!(
                "{}: contact zones against the baseline ({}, {:.0} % of the misfit; {} data rows, χ² = {:.1} for {:.1} degrees of freedom; moduli × {:.4} ± {:.4}{})",
                c.name, fit_text(l), 100.0 * l.lambda_share, l.data_rows, l.adequacy.chi2, l.adequacy.dof, l.global.modulus_ratio, l.global.modulus_ratio_se,
                if l.moduli_held { ", held" } else { "" }
            )));
            out.push_str(&zones_table(l).render(format));
        }
        if !c.parameters.is_empty() {
            out.push('\n');
            out.push_str(&h(&format!(
                "{}: identified parameters against the baseline's",
                c.name
            )));
            out.push_str(&parameters_table(c).render(format));
        }
    }
    if !d.angle_trends.is_empty() {
        out.push('\n');
        out.push_str(&h(
            "Shifts against the angle (χ² of the shifts about their weighted mean)",
        ));
        out.push_str(&angle_table(d).render(format));
    }
    out
}

/// Each mode's shifts against the angle (campaigns that state `angle_deg`).
pub fn angle_table(d: &Diagnosis) -> Table {
    let mut t = Table::new(&[
        "mode",
        "angle_deg",
        "shift_pct",
        "uncertainty_pct",
        "chi2",
        "p_value",
        "direction_dependent",
    ]);
    for a in &d.angle_trends {
        for (angle, shift, u) in &a.points {
            t.push(vec![
                a.mode.to_string(),
                format!("{angle:.0}"),
                format!("{shift:+.3}"),
                format!("{u:.3}"),
                format!("{:.1}", a.chi2),
                format!("{:.3}", a.p_value),
                if a.direction_dependent { "yes" } else { "no" }.into(),
            ]);
        }
    }
    t
}

/// `diagnose --format json`: the first campaign's `shifts`, `parameters` and `zones` at the
/// top (the common case of one later test), every campaign under `campaigns`, the verdict.
pub fn json(d: &Diagnosis) -> Result<serde_json::Value, ReportError> {
    let mut v = serde_json::to_value(d)?;
    if let Some(first) = d.comparisons.first() {
        v["shifts"] = serde_json::to_value(&first.shifts)?;
        v["parameters"] = serde_json::to_value(&first.parameters)?;
        if let Some(l) = &first.localisation {
            v["zones"] = serde_json::to_value(&l.zones)?;
            v["global"] = serde_json::to_value(l.global)?;
            v["adequacy"] = serde_json::to_value(l.adequacy)?;
            v["lambda_share"] = serde_json::to_value(l.lambda_share)?;
        }
    }
    v["campaigns"] = v["comparisons"].take();
    v["rotormodal_version"] = env!("CARGO_PKG_VERSION").into();
    v["schema_version"] = super::schema::SCHEMA_VERSION.into();
    if let Some(o) = v.as_object_mut() {
        o.remove("comparisons");
        o.entry("zones").or_insert(serde_json::json!([]));
    }
    Ok(v)
}

/// `frfs.svg` (every campaign's first FRF around the baseline's first modes, dB) and
/// `shifts.svg` (each campaign's shifts with their intervals), the paper's Fig. 9; their
/// captions.
///
/// # Errors
/// [`ReportError`] when a figure cannot be drawn.
pub fn write_figures(
    dir: &Path,
    base: &CampaignResult,
    later: &[CampaignResult],
    d: &Diagnosis,
) -> Result<Vec<(&'static str, String)>, ReportError> {
    let mut captions = Vec::new();
    let top = base
        .measured_hz
        .get(1)
        .or(base.measured_hz.first())
        .copied();
    // Per campaign: its first FRF over the whole band, and around the first modes.
    let curves: Vec<Curves> = std::iter::once(base)
        .chain(later)
        .zip(
            std::iter::once(d.baseline.clone()).chain(d.comparisons.iter().map(|c| c.name.clone())),
        )
        .filter_map(|(r, name)| {
            let m = r.modal.as_ref()?;
            let (lo, hi) = (0.8 * base.measured_hz.first()?, 1.2 * top?);
            let h = m.test.frfs.first()?;
            let (f0, f1) = m.estimate.band_hz;
            let db =
                |(f, x): (&f64, &num_complex::Complex64)| (*f, 20.0 * x.norm().max(1e-300).log10());
            let pts = |a: f64, b: f64| {
                m.test
                    .frequencies_hz
                    .iter()
                    .zip(h)
                    .filter(|(f, _)| **f >= a && **f <= b)
                    .map(db)
                    .collect()
            };
            Some((name, pts(f0, f1), pts(lo, hi)))
        })
        .collect();
    if curves.len() > 1 {
        captions.extend(frfs_figures(
            dir,
            &curves,
            &super::campaign_html::frf_unit(base),
        )?);
    }
    if let Some(c) = shifts_figure(dir, d)? {
        captions.push(c);
    }
    Ok(captions)
}

/// A campaign's name, its first FRF over the band and around the first modes (Hz, dB).
type Curves = (String, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// `frfs.svg` and `frfs-zoom.svg` from every campaign's curves; their captions.
fn frfs_figures(
    dir: &Path,
    curves: &[Curves],
    unit: &str,
) -> Result<Vec<(&'static str, String)>, ReportError> {
    let mut out = Vec::new();
    let frame = |title: &str, zoom: bool| plot::Frame {
        title: title.into(),
        y_label: format!("|H| (dB re 1 {unit})"),
        curves: curves
            .iter()
            .enumerate()
            .map(|(k, c)| plot::Curve {
                points: if zoom { &c.2 } else { &c.1 },
                color: Some(k),
                dashed: false,
            })
            .collect(),
        ..plot::Frame::default()
    };
    for (file, title, sub, zoom) in [
        (
            "frfs.svg",
            "Every campaign's first FRF (paper Fig. 9)",
            "over the band",
            false,
        ),
        (
            "frfs-zoom.svg",
            "Around the baseline's first two modes",
            "0.8 × mode 1 to 1.2 × mode 2",
            true,
        ),
    ] {
        let legend = curves
            .iter()
            .enumerate()
            .map(|(k, c)| plot::Key {
                label: c.0.clone(),
                color: Some(k),
                style: plot::KeyStyle::Solid,
            })
            .collect();
        plot::draw(
            &dir.join(file),
            &plot::Figure {
                title: title.into(),
                x_label: "frequency (Hz)".into(),
                frames: vec![frame(sub, zoom)],
                legend,
                frame_height: 280,
                ..plot::Figure::default()
            },
        )?;
    }
    out.push((
        "frfs.svg",
        "every campaign's first FRF over the estimator's band".to_string(),
    ));
    out.push((
        "frfs-zoom.svg",
        "the same FRFs around the baseline's first two modes, where a loosened contact shows first"
            .to_string(),
    ));
    Ok(out)
}

/// `shifts.svg`: each campaign's shifts against the baseline mode (an integer axis, dots side
/// by side), each interval a bar in the campaign's colour, one labelled legend entry per
/// campaign under the data.
fn shifts_figure(dir: &Path, d: &Diagnosis) -> Result<Option<(&'static str, String)>, ReportError> {
    let pts: Vec<Vec<(usize, f64, Option<f64>)>> = d
        .comparisons
        .iter()
        .map(|c| {
            c.shifts
                .iter()
                .map(|s| (s.mode, s.shift_pct, Some(s.uncertainty_pct)))
                .collect()
        })
        .collect();
    if pts.iter().all(Vec::is_empty) {
        return Ok(None);
    }
    let series: Vec<plot::ModeSeries> = d
        .comparisons
        .iter()
        .zip(&pts)
        .enumerate()
        .map(|(k, (c, p))| plot::ModeSeries {
            label: format!("campaign {}: {}", k + 1, c.name),
            points: p,
        })
        .collect();
    plot::modes(
        &dir.join("shifts.svg"),
        &format!(
            "Frequency shifts against the baseline ({:.0} % intervals)",
            100.0 * d.confidence
        ),
        ("baseline mode", "shift (%)"),
        &series,
    )?;
    Ok(Some((
        "shifts.svg",
        "each mode's shift with its confidence interval (bars)".to_string(),
    )))
}

/// "1st", "2nd", "3rd", "4th" …
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (1, x) if x != 11 => "st",
        (2, x) if x != 12 => "nd",
        (3, x) if x != 13 => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

/// The zones of a localisation, for every format (the page, text, Markdown, JSON): numbered
/// as in the verdict and the rotor-file paths (`sleeves.NAME.contact.I`, from 0) with the
/// ordinal beside, whether the data determine each one, and which zones it cannot be told
/// apart from (the verdict's pairs), so that no table says a zone stands alone where the
/// verdict says it cannot be told apart.
pub fn zones_table(l: &crate::diagnose::Localisation) -> Table {
    let mut t = Table::new(&[
        "zone",
        "from_m",
        "to_m",
        "k_w_ratio",
        "k_w_ratio_se",
        "k_theta_ratio",
        "k_theta_ratio_se",
        "identifiable",
        "not_told_apart_from",
        "changed",
    ]);
    let yes = |b: bool| if b { "yes" } else { "no" }.to_string();
    for z in &l.zones {
        let confused: Vec<String> = l
            .confused
            .iter()
            .filter_map(|&(a, b)| match (a == z.zone, b == z.zone) {
                (true, _) => Some(b),
                (_, true) => Some(a),
                _ => None,
            })
            .map(|k| k.to_string())
            .collect();
        t.push(vec![
            format!("{} ({} of {})", z.zone, ordinal(z.zone + 1), l.zones.len()),
            format!("{:.3}", z.from_m),
            format!("{:.3}", z.to_m),
            format!("{:.3}", z.k_w_ratio),
            format!("{:.3}", z.k_w_ratio_se),
            format!("{:.3}", z.k_theta_ratio),
            format!("{:.3}", z.k_theta_ratio_se),
            yes(z.separable),
            if confused.is_empty() {
                "-".into()
            } else {
                confused.join(", ")
            },
            yes(z.changed),
        ]);
    }
    t
}

/// `report.html` on the one layout: the verdict first, then per campaign (numbered, its name
/// once) the shifts, zones and parameters, the angle trends, the figures inline (`dir` holds
/// them); `provenance` for the header.
///
/// # Errors
/// [`ReportError`] when a figure cannot be read back or the page rendered.
pub fn html(
    d: &Diagnosis,
    dir: &Path,
    figures: &[(&str, String)],
    provenance: &super::page::Provenance,
) -> Result<String, ReportError> {
    use super::page::{Block, Page, Section};
    let mut sections = Vec::new();
    for (k, c) in d.comparisons.iter().enumerate() {
        let cond = match c.condition.angle_deg {
            Some(a) => format!(" at {a}°"),
            None => String::new(),
        };
        let mut b = vec![
            Block::para(format!("{}{cond}.", c.name)),
            Block::Heading { text: "Shifts against the baseline".into() },
            Block::para(format!(
                "The shifts (paired by {}; intervals at {:.0} % confidence; test-to-test repeatability {:.3} %).",
                c.paired_by,
                100.0 * d.confidence,
                100.0 * d.repeatability
            )),
            Block::table(&shifts_table(c)),
        ];
        if let Some(l) = &c.localisation {
            b.push(Block::Heading {
                text: "Contact zones".into(),
            });
            b.push(Block::para(format!(
                "{}; {} data rows. \"determined by the data\": unregularised standard error of ln k at most 0.3; zones whose estimates correlate beyond 0.9 are not told apart. Zones are numbered as in the verdict and the rotor-file paths (sleeves.NAME.contact.I), from 0 at the sleeve's left end.",
                fit_text(l), l.data_rows
            )));
            b.push(Block::table(&zones_table(l)));
        }
        if !c.parameters.is_empty() {
            b.push(Block::Heading {
                text: "Identified parameters against the baseline's".into(),
            });
            b.push(Block::table(&parameters_table(c)));
        }
        sections.push(Section::new(format!("Campaign {}", k + 1), b));
    }
    if !d.angle_trends.is_empty() {
        sections.push(Section::new(
            "Shifts against the angle",
            vec![
                Block::para("χ² of the shifts about their weighted mean."),
                Block::table(&angle_table(d)),
            ],
        ));
    }
    let mut figs = Vec::new();
    for (file, caption) in figures {
        let p = dir.join(file);
        let svg = std::fs::read_to_string(&p).map_err(super::campaign::io("read", &p))?;
        figs.push(Block::figure(file.trim_end_matches(".svg"), &svg, caption));
    }
    if !figs.is_empty() {
        sections.push(Section::new("Figures", figs));
    }
    let page = Page {
        kind: "Diagnosis".into(),
        title: format!("Diagnosis against {}", d.baseline),
        summary_title: "Verdict".into(),
        summary: d.verdict.clone(),
        warnings: Vec::new(),
        sections,
    };
    Ok(super::page::render(&page, provenance)? + "\n")
}

/// Which fit the zones are read from: the L-curve's, or with the moduli held the
/// practically unregularised zones-only fit (`diagnose/reduced.rs`).
fn fit_text(l: &crate::diagnose::Localisation) -> String {
    if l.moduli_held {
        format!(
            "the zones alone, moduli held, λ = {:.3} (practically unregularised)",
            l.lambda
        )
    } else {
        format!("Tikhonov, λ = {:.3} from the L-curve", l.lambda)
    }
}
