use super::{FormatArg, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::campaign::{measure, CrossMac, MeasuredShapes};
use rotormodal::report::{Format, Table};
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct MacArgs {
    /// The first campaign file (rows), e.g. the baseline test.
    first: PathBuf,
    /// The second campaign file (columns), e.g. a later test of the same rotor.
    second: PathBuf,
    /// Draw the cross-MAC matrix as SVG (numbers in the cells).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

/// A campaign's measured shapes at its points, or why it has none.
fn shapes_of(path: &Path) -> Result<(String, MeasuredShapes)> {
    let m = measure(path, false, &mut |_| {})?;
    let name = if m.spec.name.is_empty() {
        path.display().to_string()
    } else {
        m.spec.name.clone()
    };
    match m.modal.map(|x| x.shapes) {
        Some(Ok(s)) => Ok((name, s)),
        Some(Err(why)) => Err(UsageError(format!(
            "{}: no mode shapes at the points: {why}",
            path.display()
        ))
        .into()),
        None => Err(UsageError(format!(
            "{}: no mode shapes at the points: the modal estimator did not run (method = \"peak\", or see `rotormodal run`'s warnings)",
            path.display()
        ))
        .into()),
    }
}

pub fn run(a: &MacArgs) -> Result<()> {
    let (name_a, sa) = shapes_of(&a.first)?;
    let (name_b, sb) = shapes_of(&a.second)?;
    let c = CrossMac::new(&sa, &sb).map_err(UsageError)?;
    for n in &c.notes {
        super::paint::note(format_args!("{n}"));
    }
    if let Some(p) = &a.plot {
        let label = |hz: &[f64]| -> Vec<String> {
            hz.iter()
                .enumerate()
                .map(|(i, f)| format!("ω{} {f:.1} Hz", i + 1))
                .collect()
        };
        rotormodal::report::plot::matrix(
            p,
            &format!("Cross-MAC at points {}", c.points.join(", ")),
            (&name_a, &label(&c.a_hz)),
            (&name_b, &label(&c.b_hz)),
            &c.matrix,
        )?;
    }
    let format: Format = a.format.into();
    if format == Format::Json {
        let mut v = serde_json::to_value(&c)?;
        v["first"] = serde_json::json!(name_a);
        v["second"] = serde_json::json!(name_b);
        return super::emit(&(serde_json::to_string_pretty(&v)? + "\n"));
    }
    let t = table(&c);
    let title = format!(
        "Cross-MAC of {name_a} (rows) against {name_b} (columns) at points {}",
        c.points.join(", ")
    );
    super::emit(&match format {
        Format::Text => format!("{title}\n\n{}", t.text()),
        _ => format!("### {title}\n\n{}", t.render(format)),
    })
}

/// Rows A's modes, columns B's, then each row's partner and its frequency shift.
fn table(c: &CrossMac) -> Table {
    let mut header = vec!["first".to_string()];
    header.extend(
        c.b_hz
            .iter()
            .enumerate()
            .map(|(j, f)| format!("ω{} ({f:.2} Hz)", j + 1)),
    );
    header.extend(["partner".to_string(), "shift_pct".to_string()]);
    let mut t = Table {
        header,
        rows: Vec::new(),
    };
    for (i, row) in c.matrix.iter().enumerate() {
        let mut cells = vec![format!("ω{} ({:.2} Hz)", i + 1, c.a_hz[i])];
        cells.extend(row.iter().map(|v| format!("{v:.3}")));
        match c.pairs[i].model {
            Some(j) => cells.extend([
                format!("ω{}", j + 1),
                format!("{:+.3}", 100.0 * (c.b_hz[j] - c.a_hz[i]) / c.a_hz[i]),
            ]),
            None => cells.extend(["none".into(), "-".into()]),
        }
        t.push(cells);
    }
    t
}
