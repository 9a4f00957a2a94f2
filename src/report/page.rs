//! The one layout of every HTML report: a header (title, date, rotormodal version, the input
//! files with their sha256, the settings that differ from the defaults), the verdict or
//! summary first, then the sections: paragraphs, tables with human column names, units and the
//! machine names beside them, and inline SVG figures. One template (`templates/page.html`,
//! minijinja, escaping on) and one stylesheet (`templates/report.css`), both compiled in, so
//! each page is one self-contained file.

use super::columns::column;
use super::table::Table;
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::path::Path;

const TEMPLATE: &str = include_str!("templates/page.html");
const CSS: &str = include_str!("templates/report.css");

/// An input file of a report.
#[derive(Debug, Clone, Serialize)]
pub struct Input {
    /// What it is ("campaign", "rotor", "recording").
    pub role: String,
    /// Its path as given.
    pub path: String,
    /// The sha256 of its bytes (hex).
    pub sha256: String,
}

/// Where a report comes from: its input files and the settings that differ from defaults.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Provenance {
    /// The input files.
    pub inputs: Vec<Input>,
    /// `key = value` of each setting not at its default.
    pub settings: Vec<String>,
}

/// The hex sha256 of a file's bytes.
///
/// # Errors
/// The file cannot be read.
pub fn sha256_file(path: &Path) -> std::io::Result<String> {
    let bytes = std::fs::read(path)?;
    Ok(Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

impl Provenance {
    /// Adds an input file, hashed; an unreadable file is listed with the reason instead.
    pub fn add(&mut self, role: &str, path: &Path) {
        let sha256 = sha256_file(path).unwrap_or_else(|e| format!("(cannot read: {e})"));
        self.inputs.push(Input {
            role: role.into(),
            path: path.display().to_string(),
            sha256,
        });
    }

    /// A campaign file's provenance: the file, its rotor and recordings (paths relative to the
    /// campaign's folder), and as settings every key of its tables other than the name, the
    /// rotor, the points and the recordings (what the file sets; everything else is default).
    pub fn of_campaign(campaign: &Path) -> Provenance {
        let mut p = Provenance::default();
        p.add("campaign", campaign);
        let dir = campaign.parent().unwrap_or(Path::new("."));
        let Ok(doc) = std::fs::read_to_string(campaign)
            .map_err(|e| e.to_string())
            .and_then(|t| t.parse::<toml::Table>().map_err(|e| e.to_string()))
        else {
            return p;
        };
        if let Some(r) = doc.get("rotor").and_then(|v| v.as_str()) {
            p.add("rotor", &dir.join(r));
        }
        for r in doc
            .get("recordings")
            .and_then(|v| v.as_array())
            .into_iter()
            .flatten()
        {
            if let Some(f) = r.get("file").and_then(|v| v.as_str()) {
                p.add("recording", &dir.join(f));
            }
        }
        for (k, v) in &doc {
            if !matches!(k.as_str(), "name" | "rotor" | "points" | "recordings") {
                flatten(k, v, &mut p.settings);
            }
        }
        p
    }
}

/// `a.b = v` lines of a TOML value.
fn flatten(prefix: &str, v: &toml::Value, out: &mut Vec<String>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                flatten(&format!("{prefix}.{k}"), x, out);
            }
        }
        other => out.push(format!("{prefix} = {other}")),
    }
}

/// A cell of a table: its text, and whether it is words (left-aligned) or a number.
#[derive(Debug, Clone, Serialize)]
struct Cell {
    value: String,
    text: bool,
}

/// One block of a section.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Block {
    /// A paragraph (escaped).
    Para {
        /// Its text.
        text: String,
    },
    /// A sub-heading.
    Heading {
        /// Its text.
        text: String,
    },
    /// A table with human column names.
    Table {
        /// The columns.
        header: Vec<super::columns::Column>,
        /// The rows.
        #[serde(serialize_with = "cells")]
        rows: Vec<Vec<String>>,
    },
    /// An inline SVG figure.
    Figure {
        /// Its anchor.
        id: String,
        /// The SVG text (trusted: written by this crate).
        svg: String,
        /// Its caption.
        caption: String,
    },
    /// Trusted HTML written by this crate (the mode-shape animation).
    Html {
        /// The HTML.
        html: String,
    },
}

fn cells<S: serde::Serializer>(rows: &[Vec<String>], s: S) -> Result<S::Ok, S::Error> {
    let number = |c: &str| {
        let t = c.trim_start_matches(['+', '-', '±']);
        t.chars().next().is_some_and(|d| d.is_ascii_digit()) || matches!(c, "-" | "inf" | "NaN")
    };
    let rows: Vec<Vec<Cell>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| Cell {
                    value: c.clone(),
                    text: !number(c),
                })
                .collect()
        })
        .collect();
    rows.serialize(s)
}

impl Block {
    /// A paragraph.
    pub fn para(text: impl Into<String>) -> Block {
        Block::Para { text: text.into() }
    }

    /// A table, its machine column names shown with their human names and units.
    pub fn table(t: &Table) -> Block {
        Block::Table {
            header: t.header.iter().map(|h| column(h)).collect(),
            rows: t.rows.clone(),
        }
    }

    /// A figure from an SVG file's text: its fixed size replaced by 100 % of the page width up
    /// to its natural width (the viewBox keeps the aspect), so that it reflows with the page.
    pub fn figure(id: &str, svg: &str, caption: &str) -> Block {
        let svg = match (svg.find("<svg"), svg.find("viewBox")) {
            (Some(a), Some(_)) => {
                let end = svg[a..].find('>').map_or(svg.len(), |e| a + e);
                let head = &svg[a..end];
                let width = attr(head, "width");
                let head = strip_attr(&strip_attr(head, "width"), "height");
                format!(
                    "{}{} style=\"max-width:{}px\" role=\"img\" aria-label=\"{}\"{}",
                    &svg[..a],
                    head,
                    width.unwrap_or(1000),
                    super::campaign::esc(caption).replace('"', "&quot;"),
                    &svg[end..]
                )
            }
            _ => svg.to_string(),
        };
        Block::Figure {
            id: id.into(),
            svg,
            caption: caption.into(),
        }
    }
}

/// The integer value of attribute `name` of `tag` (a figure's natural width, px: it is not
/// drawn wider than that).
fn attr(tag: &str, name: &str) -> Option<u32> {
    let key = format!(" {name}=\"");
    let rest = &tag[tag.find(&key)? + key.len()..];
    rest[..rest.find('"')?].parse().ok()
}

/// `tag` without its first ` name="…"` attribute.
fn strip_attr(tag: &str, name: &str) -> String {
    let key = format!(" {name}=\"");
    match tag.find(&key) {
        Some(a) => {
            let rest = &tag[a + key.len()..];
            let end = rest.find('"').map_or(rest.len(), |e| e + 1);
            format!("{}{}", &tag[..a], &rest[end..])
        }
        None => tag.to_string(),
    }
}

/// A section of a page.
#[derive(Debug, Clone, Serialize)]
pub struct Section {
    /// Its anchor.
    pub id: String,
    /// Its heading.
    pub heading: String,
    /// Its content.
    pub blocks: Vec<Block>,
}

impl Section {
    /// A section with these blocks; the anchor from the heading.
    pub fn new(heading: impl Into<String>, blocks: Vec<Block>) -> Section {
        let heading = heading.into();
        let id = heading
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '-'
                }
            })
            .collect::<String>()
            .split('-')
            .filter(|s| !s.is_empty())
            .take(6)
            .collect::<Vec<_>>()
            .join("-");
        Section {
            id,
            heading,
            blocks,
        }
    }
}

/// A report page.
#[derive(Debug, Clone, Serialize)]
pub struct Page {
    /// "Test report", "Diagnosis".
    pub kind: String,
    /// The title (the campaign's name).
    pub title: String,
    /// "Verdict" or "Summary".
    pub summary_title: String,
    /// Its sentences.
    pub summary: Vec<String>,
    /// What the reader should know.
    pub warnings: Vec<String>,
    /// The sections.
    pub sections: Vec<Section>,
}

/// The date a report is written, UTC (`SOURCE_DATE_EPOCH` where set, for reproducible files).
pub fn date_utc() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs() as i64)
        });
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm, proleptic Gregorian).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        (rem % 3600) / 60
    )
}

/// The page as HTML.
///
/// # Errors
/// [`minijinja::Error`] if the template cannot be rendered (a bug: it is compiled in).
pub fn render(page: &Page, provenance: &Provenance) -> Result<String, minijinja::Error> {
    let mut env = minijinja::Environment::new();
    env.add_template("page.html", TEMPLATE)?;
    env.get_template("page.html")?.render(minijinja::context! {
        title => page.title,
        kind => page.kind,
        summary_title => page.summary_title,
        summary => page.summary,
        warnings => page.warnings,
        sections => page.sections,
        inputs => provenance.inputs,
        settings => provenance.settings,
        date => date_utc(),
        version => env!("CARGO_PKG_VERSION"),
        css => minijinja::Value::from_safe_string(CSS.to_string()),
    })
}
