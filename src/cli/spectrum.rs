use super::signal_args::{with_stdin, SignalArgs};
use super::write_or_print;
use anyhow::Result;
use clap::Args;
use rotormodal::signal::analysis::analyze_input;
use rotormodal::signal::spectrum::Analyzer;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct SpectrumArgs {
    /// One recording (`-`: standard input, with --input-format).
    file: PathBuf,
    #[command(flatten)]
    signal: SignalArgs,
    /// CSV output (magnitude; with a force also H1 real/imaginary, |H1|, phase, H2 and
    /// coherence); stdout when not given.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// SVG plot of the magnitude with the picked peaks.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(a: &SpectrumArgs) -> Result<()> {
    let read = a.signal.read_options()?;
    let chain = a.signal.chain_options(None)?;
    let (path, input) = with_stdin(std::slice::from_ref(&a.file), a.signal.input_format)?
        .read(&read)?
        .remove(0);
    let r = analyze_input(&path, input, &chain, &mut Analyzer::new())?;
    for n in &r.notes {
        super::paint::note(format_args!("{}: {n}", r.source));
    }
    for w in &r.warnings {
        super::paint::warn(format_args!("{w}"));
    }
    let csv = rotormodal::report::spectrum::csv(&r.data);
    write_or_print(a.out.as_ref(), &csv)?;
    if let Some(p) = &a.plot {
        super::peaks::plot_spectra(p, std::slice::from_ref(&r))?;
    }
    Ok(())
}
