use super::progress::Steps;
use super::{FormatArg, UsageError};
use anyhow::{Context, Result};
use clap::Args;
use rotormodal::diagnose::DiagnoseOptions;
use rotormodal::progress::Progress;
use rotormodal::report::diagnosis as report;
use rotormodal::report::Format;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct DiagnoseArgs {
    /// The baseline campaign file (the verified model's test).
    baseline: PathBuf,
    /// Later campaigns of the same rotor (other angles, supports, dates).
    #[arg(required = true)]
    campaigns: Vec<PathBuf>,
    /// Write report.html, report.md, report.json and the figures (frfs.svg, shifts.svg) here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Confidence of the intervals and significance verdicts.
    #[arg(long, default_value_t = DiagnoseOptions::default().confidence)]
    confidence: f64,
    /// Test-to-test repeatability of a frequency, % (standard uncertainty of a shift between
    /// tests of an unchanged rotor: temperature, suspension; 0.03 % is a 2 K difference on
    /// steel). 0: the campaigns' own statistics alone.
    #[arg(long, value_name = "PCT", default_value_t = 100.0 * DiagnoseOptions::default().repeatability)]
    repeatability: f64,
    /// Locate the change along a sleeve's contact, e.g. `sleeves.armature.contact`: zone
    /// factors fitted to the shifts and shape changes, regularised (Tikhonov, L-curve).
    #[arg(long, value_name = "sleeves.NAME.contact")]
    locate: Option<String>,
    /// Number of equal contact zones for --locate.
    #[arg(long, default_value_t = 5)]
    zones: usize,
    /// With --locate: k_w and k_θ of each zone apart (default one looseness factor per zone,
    /// which the data determine far better).
    #[arg(long)]
    separate: bool,
    /// With --locate: standard uncertainty of a unit-shape component, overriding the one the
    /// recordings measured (default: measured per mode and point).
    #[arg(long)]
    shape_noise: Option<f64>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &DiagnoseArgs) -> Result<()> {
    super::refuse_csv("diagnose", a.format)?;
    if !(a.confidence > 0.5 && a.confidence < 1.0) {
        return Err(UsageError(format!(
            "--confidence: expected a probability between 0.5 and 1 (e.g. 0.95), found {}",
            a.confidence
        ))
        .into());
    }
    let mut progress = Steps::with_lines();
    if !(a.repeatability >= 0.0 && a.repeatability < 100.0) {
        return Err(UsageError(format!(
            "--repeatability: expected a percentage from 0 (e.g. 0.03), found {}",
            a.repeatability
        ))
        .into());
    }
    let locate = match &a.locate {
        None => None,
        Some(p) => {
            let parts: Vec<&str> = p.split('.').collect();
            match parts.as_slice() {
                ["sleeves", name, "contact"] => Some((name.to_string(), a.zones, a.separate)),
                _ => {
                    return Err(UsageError(format!(
                        "--locate: expected sleeves.NAME.contact (e.g. sleeves.armature.contact), found {p}"
                    ))
                    .into())
                }
            }
        }
    };
    if let Some(x) = a.shape_noise.filter(|x| !(*x > 0.0 && x.is_finite())) {
        return Err(UsageError(format!(
            "--shape-noise: expected a positive number (e.g. 0.01), found {x}"
        ))
        .into());
    }
    let o = DiagnoseOptions {
        confidence: a.confidence,
        repeatability: a.repeatability / 100.0,
        locate,
        shape_noise: a.shape_noise,
    };
    let (base, later, d) =
        rotormodal::diagnose::diagnose(&a.baseline, &a.campaigns, &o, &mut progress)?;
    let json = report::json(&d)?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let captions = report::write_figures(dir, &base, &later, &d)?;
        let mut md = report::render(&d, Format::Markdown);
        for (file, caption) in &captions {
            md.push_str(&format!("\n![{caption}]({file})\n"));
        }
        for (name, text) in [
            (
                "report.html",
                report::html(&d, dir, &captions, &provenance(a))?,
            ),
            ("report.md", md),
            ("report.json", serde_json::to_string_pretty(&json)? + "\n"),
        ] {
            let p = dir.join(name);
            std::fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))?;
        }
    }
    let format: Format = a.format.into();
    match format {
        Format::Json => super::emit(&(serde_json::to_string_pretty(&json)? + "\n"))?,
        _ => super::emit(&report::render(&d, format))?,
    }
    progress.stage("done");
    Ok(())
}

/// The HTML header's inputs (each campaign with its files) and the options not at their
/// defaults.
fn provenance(a: &DiagnoseArgs) -> rotormodal::report::page::Provenance {
    use rotormodal::report::page::Provenance;
    let mut p = Provenance::default();
    for c in std::iter::once(&a.baseline).chain(&a.campaigns) {
        let one = Provenance::of_campaign(c);
        p.inputs.extend(one.inputs);
        let name = c.display();
        p.settings
            .extend(one.settings.iter().map(|s| format!("{name}: {s}")));
    }
    let d = DiagnoseOptions::default();
    if a.confidence != d.confidence {
        p.settings.push(format!("--confidence {}", a.confidence));
    }
    if a.repeatability != 100.0 * d.repeatability {
        p.settings
            .push(format!("--repeatability {}", a.repeatability));
    }
    if let Some(l) = &a.locate {
        p.settings.push(format!("--locate {l} --zones {}", a.zones));
    }
    if a.separate {
        p.settings.push("--separate".into());
    }
    if let Some(x) = a.shape_noise {
        p.settings.push(format!("--shape-noise {x}"));
    }
    p
}
