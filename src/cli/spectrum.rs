use super::signal_args::SignalArgs;
use super::write_or_print;
use anyhow::Result;
use clap::Args;
use rotormodal::signal::analysis::analyze_file;
use rotormodal::signal::spectrum::Analyzer;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct SpectrumArgs {
    /// One recording.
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
    let r = analyze_file(&a.file, &read, &chain, &mut Analyzer::new())?;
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
