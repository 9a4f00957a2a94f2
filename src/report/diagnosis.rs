//! The diagnose report: the verdict first, then per campaign the shifts and the parameters,
//! the angle trends; JSON for scripts; the Fig. 9-style figures.

use super::campaign::ReportError;
use super::plot::{self, Series};
use super::{Format, Table};
use crate::campaign::CampaignResult;
use crate::diagnose::{Comparison, Diagnosis};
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

/// The zones of a localisation.
pub fn zones_table(l: &crate::diagnose::Localisation) -> Table {
    let mut t = Table::new(&[
        "zone",
        "from_m",
        "to_m",
        "k_w_ratio",
        "k_w_ratio_se",
        "k_theta_ratio",
        "k_theta_ratio_se",
        "separable",
        "changed",
    ]);
    for z in &l.zones {
        t.push(vec![
            z.zone.to_string(),
            format!("{:.3}", z.from_m),
            format!("{:.3}", z.to_m),
            format!("{:.3}", z.k_w_ratio),
            format!("{:.3}", z.k_w_ratio_se),
            format!("{:.3}", z.k_theta_ratio),
            format!("{:.3}", z.k_theta_ratio_se),
            if z.separable { "yes" } else { "no" }.into(),
            if z.changed { "yes" } else { "no" }.into(),
        ]);
    }
    t
}

/// The parameter changes of one comparison.
pub fn parameters_table(c: &Comparison) -> Table {
    let mut t = Table::new(&["parameter", "baseline", "value", "ratio", "ratio_se"]);
    for p in &c.parameters {
        t.push(vec![
            p.path.clone(),
            format!("{:.4e}", p.baseline),
            format!("{:.4e}", p.value),
            format!("{:.3}", p.ratio),
            format!("{:.3}", p.ratio_se),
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
                "{}: contact zones against the baseline (Tikhonov, λ = {:.3} from the L-curve, {:.0} % of the misfit; {} data rows, χ² = {:.1} for {:.1} degrees of freedom; moduli × {:.4} ± {:.4})",
                c.name, l.lambda, 100.0 * l.lambda_share, l.data_rows, l.adequacy.chi2, l.adequacy.dof, l.global.modulus_ratio, l.global.modulus_ratio_se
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
    let curves: Vec<(String, Vec<(f64, f64)>)> = std::iter::once(base)
        .chain(later)
        .zip(
            std::iter::once(d.baseline.clone()).chain(d.comparisons.iter().map(|c| c.name.clone())),
        )
        .filter_map(|(r, name)| {
            let m = r.modal.as_ref()?;
            let (lo, hi) = (0.8 * base.measured_hz.first()?, 1.2 * top?);
            let h = m.test.frfs.first()?;
            let pts = m
                .test
                .frequencies_hz
                .iter()
                .zip(h)
                .filter(|(f, _)| **f >= lo && **f <= hi)
                .map(|(f, x)| (*f, 20.0 * x.norm().max(1e-300).log10()))
                .collect();
            Some((name, pts))
        })
        .collect();
    if curves.len() > 1 {
        let series: Vec<Series> = curves
            .iter()
            .map(|(l, p)| Series {
                label: l.clone(),
                points: p,
                dashed: false,
            })
            .collect();
        plot::lines(
            &dir.join("frfs.svg"),
            "The first modes' FRFs of every campaign (paper Fig. 9)",
            "frequency (Hz)",
            "|H| (dB)",
            &series,
            &[],
        )?;
        captions.push((
            "frfs.svg",
            "every campaign's first FRF around the first modes".to_string(),
        ));
    }
    if let Some(c) = shifts_figure(dir, d)? {
        captions.push(c);
    }
    Ok(captions)
}

/// A labelled polyline, dashed or not.
type Line = (String, Vec<(f64, f64)>, bool);

/// `shifts.svg`: the shifts against the mode, each interval a vertical segment.
fn shifts_figure(dir: &Path, d: &Diagnosis) -> Result<Option<(&'static str, String)>, ReportError> {
    let mut owned: Vec<Line> = Vec::new();
    for (k, c) in d.comparisons.iter().enumerate() {
        let dx = 0.08 * k as f64;
        owned.push((
            c.name.clone(),
            c.shifts
                .iter()
                .map(|s| (s.mode as f64 + dx, s.shift_pct))
                .collect(),
            false,
        ));
        for s in &c.shifts {
            let x = s.mode as f64 + dx;
            owned.push((
                String::new(),
                vec![
                    (x, s.shift_pct - s.uncertainty_pct),
                    (x, s.shift_pct + s.uncertainty_pct),
                ],
                true,
            ));
        }
    }
    if !owned.is_empty() {
        let series: Vec<Series> = owned
            .iter()
            .map(|(l, p, dashed)| Series {
                label: l.clone(),
                points: p,
                dashed: *dashed,
            })
            .collect();
        plot::lines(
            &dir.join("shifts.svg"),
            &format!(
                "Frequency shifts against {} ({:.0} % intervals)",
                d.baseline,
                100.0 * d.confidence
            ),
            "baseline mode",
            "shift (%)",
            &series,
            &[],
        )?;
        return Ok(Some((
            "shifts.svg",
            "each mode's shift with its confidence interval".to_string(),
        )));
    }
    Ok(None)
}

/// `report.html`: the verdict first, then each campaign's shifts, zones and parameters, then
/// the figures.
pub fn html(d: &Diagnosis, figures: &[(&str, String)]) -> String {
    use super::campaign::{esc, table_html};
    let mut h = format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Diagnosis</title></head><body><h1>Diagnosis against {}</h1><h2>Verdict</h2><ul>",
        esc(&d.baseline)
    );
    for v in &d.verdict {
        h.push_str(&format!("<li>{}</li>", esc(v)));
    }
    h.push_str("</ul>");
    for c in &d.comparisons {
        h.push_str(&format!(
            "<h2>{}: shifts (paired by {}; {:.0} % intervals, repeatability {:.3} %)</h2>{}",
            esc(&c.name),
            esc(&c.paired_by),
            100.0 * d.confidence,
            100.0 * d.repeatability,
            table_html(&shifts_table(c))
        ));
        if let Some(l) = &c.localisation {
            h.push_str(&format!(
                "<h2>{}: contact zones (Tikhonov, λ = {:.3} from the L-curve)</h2>{}",
                esc(&c.name),
                l.lambda,
                table_html(&zones_table(l))
            ));
        }
        if !c.parameters.is_empty() {
            h.push_str(&format!(
                "<h2>{}: identified parameters</h2>{}",
                esc(&c.name),
                table_html(&parameters_table(c))
            ));
        }
    }
    for (file, caption) in figures {
        h.push_str(&format!(
            "<figure><img src=\"{file}\" alt=\"{0}\"><figcaption>{0}</figcaption></figure>",
            esc(caption)
        ));
    }
    h.push_str("</body></html>\n");
    h
}
