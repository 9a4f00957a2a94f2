//! The run-up section of the `run` report: each attached run-up's critical-speed table, its
//! report as `rotormodal runup` prints it, and its figures (Bode, polar, order map, whirl,
//! and with a rotor the Campbell diagram with the measured critical speeds on it).

use super::campaign::ReportError;
use super::page::{Block, Section};
use super::runup::{critical_speed_table, render, RunupFile};
use super::Format;
use std::path::{Path, PathBuf};

/// A section added to the `run` report: its HTML blocks and its Markdown text.
#[derive(Debug, Clone)]
pub struct ExtraSection {
    /// The HTML page's section.
    pub section: Section,
    /// The same for report.md.
    pub markdown: String,
}

/// The figure's caption, from its file name (`{stem}-bode.svg` …).
fn caption(path: &Path) -> String {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let what = match name.rsplit_once('-').map(|(_, k)| k) {
        Some("bode.svg") => "Bode plot: 1× (and other orders') amplitude and phase lag against speed per channel, the model's fitted unbalance response dashed",
        Some("polar.svg") => "Polar plot of the 1× phasors",
        Some("map.svg") => "Order map (waterfall of the order spectra, first channel)",
        Some("whirl.svg") => "Forward and backward 1× of the probe pair (full spectrum)",
        Some("campbell.svg") => "The model's Campbell diagram with the measured critical speeds marked",
        _ => "Run-up figure",
    };
    format!("{what} ({name}).")
}

/// The run-up section for `files` with `figures` (written under the report folder `dir`).
///
/// # Errors
/// [`ReportError`] when a figure cannot be read back.
pub fn runup_section(
    files: &[RunupFile],
    figures: &[PathBuf],
    dir: &Path,
) -> Result<ExtraSection, ReportError> {
    let mut blocks = vec![Block::para(
        "Run-up / coast-down recordings attached with `run --runup`: the 1× critical speeds with API 684's amplification factor (half-power method) and separation margin, against the model where a rotor was given.",
    )];
    for f in files {
        blocks.push(Block::Heading {
            text: f.file.clone(),
        });
        blocks.push(Block::table(&critical_speed_table(f)));
    }
    let text = render(files, Format::Text).unwrap_or_default();
    blocks.push(Block::Html {
        html: format!("<pre>{}</pre>", escape(&text)),
    });
    let mut md = format!(
        "\n## Run-up\n\n{}\n",
        render(files, Format::Markdown).unwrap_or_default()
    );
    for (k, p) in figures.iter().enumerate() {
        let svg = std::fs::read_to_string(p).map_err(|e| ReportError::Io {
            action: "read",
            path: p.display().to_string(),
            source: e,
        })?;
        let cap = caption(p);
        blocks.push(Block::figure(&format!("runup-fig-{k}"), &svg, &cap));
        let rel = p.strip_prefix(dir).unwrap_or(p);
        md.push_str(&format!("\n![{cap}]({})\n", rel.display()));
    }
    Ok(ExtraSection {
        section: Section::new("Run-up", blocks),
        markdown: md,
    })
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
