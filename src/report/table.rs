//! A plain table rendered as aligned text, Markdown or CSV.

/// Output formats of tables and reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Aligned columns for a terminal.
    Text,
    /// Pretty-printed JSON, keys sorted.
    Json,
    /// Comma-separated values with a header row.
    Csv,
    /// GitHub-flavoured Markdown tables.
    Markdown,
}

/// A table of strings with a header row.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows of cells, as many as the header has columns.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(header: &[&str]) -> Table {
        Table {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    /// Right-aligned columns separated by two spaces.
    pub fn text(&self) -> String {
        let n = self.header.len();
        let mut width = vec![0; n];
        for r in std::iter::once(&self.header).chain(&self.rows) {
            for (i, c) in r.iter().enumerate().take(n) {
                width[i] = width[i].max(c.chars().count());
            }
        }
        let line = |r: &Vec<String>| -> String {
            r.iter()
                .enumerate()
                .map(|(i, c)| format!("{c:>w$}", w = width[i]))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let mut out = line(&self.header);
        out.push('\n');
        out.push_str(
            &width
                .iter()
                .map(|w| "-".repeat(*w))
                .collect::<Vec<_>>()
                .join("  "),
        );
        out.push('\n');
        for r in &self.rows {
            out.push_str(&line(r));
            out.push('\n');
        }
        out
    }

    /// A Markdown table: columns of numbers right-aligned, columns of words left-aligned (a
    /// column is numeric when every cell parses as a number or is `-` or empty).
    pub fn markdown(&self) -> String {
        let mut out = format!("| {} |\n", self.header.join(" | "));
        let numeric = |k: usize| {
            self.rows.iter().all(|r| {
                r.get(k).is_none_or(|c| {
                    let c = c.trim().trim_end_matches('%');
                    c.is_empty() || c == "-" || c.parse::<f64>().is_ok()
                })
            })
        };
        out.push_str(&format!(
            "|{}|\n",
            (0..self.header.len())
                .map(|k| if numeric(k) { "---:" } else { ":---" })
                .collect::<Vec<_>>()
                .join("|")
        ));
        for r in &self.rows {
            out.push_str(&format!("| {} |\n", r.join(" | ")));
        }
        out
    }

    /// CSV, cells with commas, quotes or newlines quoted.
    pub fn csv(&self) -> String {
        let esc = |s: &String| {
            if s.contains([',', '"', '\n']) {
                format!("\"{}\"", s.replace('"', "\"\""))
            } else {
                s.clone()
            }
        };
        let mut out = String::new();
        for r in std::iter::once(&self.header).chain(&self.rows) {
            out.push_str(&r.iter().map(esc).collect::<Vec<_>>().join(","));
            out.push('\n');
        }
        out
    }

    /// One object per row, keyed by the header (cells as the strings the other formats
    /// print).
    pub fn json(&self) -> String {
        let rows: Vec<serde_json::Map<String, serde_json::Value>> = self
            .rows
            .iter()
            .map(|r| {
                self.header
                    .iter()
                    .cloned()
                    .zip(r.iter().map(|c| serde_json::Value::String(c.clone())))
                    .collect()
            })
            .collect();
        // Maps of strings always serialise.
        serde_json::to_string_pretty(&rows).unwrap_or_default() + "\n"
    }

    /// The table in `format`.
    pub fn render(&self, format: Format) -> String {
        match format {
            Format::Text => self.text(),
            Format::Json => self.json(),
            Format::Csv => self.csv(),
            Format::Markdown => self.markdown(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_has_one_object_per_row_keyed_by_the_header() {
        let mut t = Table::new(&["mode", "frequency_hz"]);
        t.push(vec!["1".into(), "103.10".into()]);
        t.push(vec!["2".into(), "173.40".into()]);
        let v: serde_json::Value = serde_json::from_str(&t.render(Format::Json)).unwrap();
        assert_eq!(v[1]["frequency_hz"], "173.40");
        assert_eq!(v.as_array().unwrap().len(), 2);
    }

    #[test]
    fn markdown_aligns_numbers_right_and_words_left() {
        let mut t = Table::new(&["parameter", "value", "significant"]);
        t.push(vec!["density".into(), "6034.5".into(), "yes".into()]);
        t.push(vec!["k_w".into(), "-".into(), "no".into()]);
        let md = t.render(Format::Markdown);
        assert_eq!(md.lines().nth(1), Some("|:---|---:|:---|"), "{md}");
    }
}
