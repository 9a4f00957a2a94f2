use super::progress::Steps;
use super::FormatArg;
use anyhow::Result;
use clap::Args;
use rotormodal::progress::Progress;
use rotormodal::report::campaign as report;
use rotormodal::report::uff::UffEncoding;
use rotormodal::report::Format;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct RunArgs {
    /// Test campaign file (e.g. recordings/exciter/test.toml).
    campaign: PathBuf,
    /// Write the report folder (report.html, report.md, tables as CSV/JSON, SVG figures).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// With --out: test.uff's FRFs as binary datasets 58b (little-endian doubles), as Testlab
    /// and pyuff write large files; the geometry, units and modes stay ASCII.
    #[arg(long, requires = "out")]
    uff_binary: bool,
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
        let options = report::FolderOptions {
            campaign: Some(&a.campaign),
            uff: if a.uff_binary {
                UffEncoding::Binary
            } else {
                UffEncoding::Ascii
            },
        };
        // The report's error names the file and its cause: no context that repeats them.
        report::write_folder_with(&r, dir, options)?;
    }
    let format: Format = a.format.into();
    match format {
        Format::Json => super::emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&report::json(&r)?)?
        ))?,
        Format::Markdown => super::emit(&report::markdown(&r, &[]))?,
        // The main table alone, as a CSV reader expects; the others are in --out's folder.
        Format::Csv => super::emit(&report::integer_modes(report::table2(&r)).csv())?,
        _ => super::emit(&report::text(&r))?,
    }
    progress.stage("done");
    Ok(())
}
