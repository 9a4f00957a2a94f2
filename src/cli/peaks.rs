use super::signal_args::SignalArgs;
use super::{FormatArg, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::report::{Format, Table};
use rotormodal::signal::analysis::{analyze_file, combine_files, FileResult, MeasuredModes};
use rotormodal::signal::spectrum::Analyzer;
use serde_json::json;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct PeaksArgs {
    /// Recordings (.csv .tsv .txt .wav .lvm .npy, or .uff/.unv measured FRFs), one per
    /// excitation point.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    #[command(flatten)]
    signal: SignalArgs,
    /// Keep the N strongest modes.
    #[arg(long)]
    count: Option<usize>,
    /// SVG plot of the spectra (|H1| where there is a force) with the picked peaks.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &PeaksArgs) -> Result<()> {
    if a.count == Some(0) {
        return Err(UsageError("--count must be at least 1".into()).into());
    }
    let read = a.signal.read_options()?;
    let chain = a.signal.chain_options(a.count)?;
    let mut analyzer = Analyzer::new();
    let mut files = Vec::new();
    for f in &a.files {
        files.push(analyze_file(f, &read, &chain, &mut analyzer)?);
    }
    for f in &files {
        for n in &f.notes {
            eprintln!("note: {}: {n}", f.source);
        }
        for w in &f.warnings {
            eprintln!("warning: {w}");
        }
    }
    let combined = combine_files(&files, a.count);
    if combined.frequencies_hz.is_empty() {
        eprintln!("warning: no peak in any recording; check the band (--fmin/--fmax) and lower --min-prominence/--min-height");
    }
    if let Some(p) = &a.plot {
        plot_spectra(p, &files)?;
    }
    super::emit(&render(&files, &combined, a.format.into())?)?;
    Ok(())
}

pub fn file_json(f: &FileResult) -> serde_json::Value {
    let chans: Vec<serde_json::Value> = f
        .channels
        .iter()
        .map(|c| json!({"channel": c.channel, "kind": c.kind, "peaks": c.peaks}))
        .collect();
    let first = f.channels.first();
    json!({
        "file": f.source,
        "sample_rate_hz": f.sample_rate_hz,
        "hits": f.hits.len(),
        "accepted_hits": f.hits.iter().filter(|h| h.accepted).count(),
        "frequencies_hz": first.map(|c| c.peaks.iter().map(|p| p.frequency_hz).collect::<Vec<_>>()).unwrap_or_default(),
        "damping_ratios": first.map(|c| c.peaks.iter().map(|p| p.damping_ratio).collect::<Vec<_>>()).unwrap_or_default(),
        "channels": chans,
        "warnings": f.warnings,
        "notes": f.notes,
    })
}

fn render(files: &[FileResult], m: &MeasuredModes, format: Format) -> Result<String> {
    if format == Format::Json {
        let v = json!({
            "frequencies_hz": m.frequencies_hz,
            "damping_ratios": m.damping_ratios,
            "spread_hz": m.spread_hz,
            "modes": m.modes,
            "sources": m.sources,
            "recordings": files.iter().map(file_json).collect::<Vec<_>>(),
        });
        return Ok(serde_json::to_string_pretty(&v)? + "\n");
    }
    let head: Vec<String> = (1..=m.frequencies_hz.len())
        .map(|i| format!("ω{i} (Hz)"))
        .collect();
    let mut row = Table::new(&head.iter().map(String::as_str).collect::<Vec<_>>());
    row.push(m.frequencies_hz.iter().map(|f| format!("{f:.1}")).collect());
    let mut detail = Table::new(&[
        "mode",
        "frequency_hz",
        "spread_hz",
        "damping_pct",
        "found_in",
    ]);
    for (i, md) in m.modes.iter().enumerate() {
        detail.push(vec![
            (i + 1).to_string(),
            format!("{:.3}", md.frequency_hz),
            format!("{:.3}", md.spread_hz),
            md.damping_ratio
                .map_or("-".into(), |z| format!("{:.3}", 100.0 * z)),
            format!("{}/{}", md.found_in.len(), m.sources.len()),
        ]);
    }
    Ok(match format {
        Format::Markdown => format!(
            "Measured natural frequencies (Table 2 style)\n\n{}\n{}",
            row.markdown(),
            detail.markdown()
        ),
        Format::Csv => detail.csv(),
        _ => {
            let mut out = String::from("Measured natural frequencies (Table 2 style)\n\n");
            out.push_str(&row.text());
            out.push('\n');
            out.push_str(&detail.text());
            for f in files {
                for c in &f.channels {
                    let list: Vec<String> = c
                        .peaks
                        .iter()
                        .map(|p| format!("{:.2}", p.frequency_hz))
                        .collect();
                    out.push_str(&format!(
                        "\n{} [{} {}], {} hit(s): {}",
                        f.source,
                        c.channel,
                        c.kind,
                        f.hits.iter().filter(|h| h.accepted).count(),
                        list.join(", ")
                    ));
                }
            }
            out.push('\n');
            out
        }
    })
}

/// Log magnitude of |H1| (or the response spectrum) per recording, with the picked peaks.
pub fn plot_spectra(path: &std::path::Path, files: &[FileResult]) -> Result<()> {
    Ok(rotormodal::report::figures::spectra(path, files)?)
}
