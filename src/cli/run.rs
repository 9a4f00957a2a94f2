use super::progress::Steps;
use super::FormatArg;
use anyhow::{Context, Result};
use clap::Args;
use rotormodal::progress::Progress;
use rotormodal::report::campaign as report;
use rotormodal::report::Format;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct RunArgs {
    /// Test campaign file (e.g. recordings/exciter/test.toml).
    campaign: PathBuf,
    /// Write the report folder (report.html, report.md, tables as CSV/JSON, SVG figures).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
    /// Go on when a recording cannot be read, and say so in the report.
    #[arg(long)]
    keep_going: bool,
}

pub fn run(a: &RunArgs) -> Result<()> {
    let mut progress = Steps::with_lines();
    let r = rotormodal::campaign::run_with_progress(&a.campaign, a.keep_going, &mut progress)?;
    if let Some(dir) = &a.out {
        progress.stage(&format!("writing the report to {}", dir.display()));
        report::write_folder_from(&r, dir, Some(&a.campaign))
            .with_context(|| format!("writing the report folder {}", dir.display()))?;
    }
    let format: Format = a.format.into();
    match format {
        Format::Json => super::emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&report::json(&r)?)?
        ))?,
        Format::Markdown => super::emit(&report::markdown(&r, &[]))?,
        // The main table alone, as a CSV reader expects; the others are in --out's folder.
        Format::Csv => super::emit(&report::table2(&r).csv())?,
        _ => super::emit(&report::text(&r))?,
    }
    progress.stage("done");
    Ok(())
}
