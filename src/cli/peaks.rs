use super::progress::Steps;
use super::signal_args::{with_stdin, SignalArgs};
use super::{FormatArg, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::modal::{analyze_inputs, estimate_files_with_progress};
use rotormodal::progress::Progress;
use rotormodal::report::peaks;
use rotormodal::report::uff::{UffContent, UffEncoding};
use rotormodal::signal::analysis::{analyze_input, combine_files, FileResult};
use rotormodal::signal::spectrum::Analyzer;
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
    /// Universal File of the test: its FRFs as datasets 58 and the estimated modes as
    /// datasets 55 (point k of the shapes is FRF k), for other modal tools.
    #[arg(long, value_name = "FILE.uff")]
    uff: Option<PathBuf>,
    /// With --uff: the FRFs as binary datasets 58b (little-endian doubles), as Testlab and
    /// pyuff write large files.
    #[arg(long, requires = "uff")]
    uff_binary: bool,
    /// SVG of the measured FRFs and their resynthesis from the estimated modes (with each
    /// FRF's fit error).
    #[arg(long, value_name = "FILE.svg")]
    resynthesis: Option<PathBuf>,
    /// SVG stabilization diagram (poles per model order over Σ|H|, the selected modes marked).
    #[arg(long, value_name = "FILE.svg")]
    stabilization: Option<PathBuf>,
    /// Modal estimation: `lscf` (poles of all FRFs together over model orders 4 to 60 in
    /// sub-bands, stabilized, selected and refined automatically, with mode shapes over the
    /// recordings' points; response-only recordings by their free decays) or `peak` (the peak
    /// picker, one mode at a time: the better tool for one very lightly damped mode). Where
    /// the estimator cannot run, the peak picker's modes are given with a warning.
    #[arg(long, value_enum, default_value_t = MethodArg::Lscf)]
    method: MethodArg,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodArg {
    /// The peak picker.
    Peak,
    /// Least-squares complex frequency-domain poles and LSFD shapes.
    Lscf,
}

pub fn run(a: &PeaksArgs) -> Result<()> {
    if a.count == Some(0) {
        return Err(UsageError("--count must be at least 1".into()).into());
    }
    if a.stabilization.is_some() && a.method != MethodArg::Lscf {
        return Err(UsageError("--stabilization goes with --method lscf".into()).into());
    }
    if a.resynthesis.is_some() && a.method != MethodArg::Lscf {
        return Err(UsageError("--resynthesis goes with --method lscf".into()).into());
    }
    if a.uff.is_some() && a.method != MethodArg::Lscf {
        return Err(UsageError(
            "--uff goes with --method lscf (the modes it writes are the estimator's)".into(),
        )
        .into());
    }
    let read = a.signal.read_options()?;
    let chain = a.signal.chain_options(a.count)?;
    // A spinner per step on a terminal; nothing on a pipe, where the outputs stay byte for
    // byte what scripts/golden-outputs.sh compares.
    let mut steps = Steps::single(&format!(
        "peaks: reading and analysing {} recording(s)",
        a.files.len()
    ));
    let inputs = with_stdin(&a.files, a.signal.input_format)?.read(&read)?;
    let files = match a.method {
        MethodArg::Peak => {
            let mut analyzer = Analyzer::new();
            inputs
                .into_iter()
                .map(|(f, input)| analyze_input(&f, input, &chain, &mut analyzer))
                .collect::<Result<Vec<_>, _>>()?
        }
        // One frequency axis for all FRFs: one record length for every recording.
        MethodArg::Lscf => analyze_inputs(inputs, &chain)?,
    };
    for f in &files {
        for n in &f.notes {
            super::paint::note(format_args!("{}: {n}", f.source));
        }
        for w in &f.warnings {
            super::paint::warn(format_args!("{w}"));
        }
    }
    let combined = combine_files(&files, a.count);
    if combined.frequencies_hz.is_empty() && a.method == MethodArg::Peak {
        super::paint::warn(format_args!("no peak in any recording; check the band (--fmin/--fmax) and lower --min-prominence/--min-height"));
    }
    if let Some(p) = &a.plot {
        plot_spectra(p, &files)?;
    }
    let estimate = match a.method {
        MethodArg::Peak => None,
        MethodArg::Lscf => {
            steps.stage("peaks: modal estimation (poles, stabilization, shapes)");
            estimate(a, &files, &mut steps)?
        }
    };
    steps.finish();
    super::emit(&peaks::render_with(
        &files,
        &combined,
        estimate.as_ref(),
        a.format.into(),
    )?)?;
    Ok(())
}

/// Log magnitude of |H1| (or the response spectrum) per recording, with the picked peaks.
pub fn plot_spectra(path: &std::path::Path, files: &[FileResult]) -> Result<()> {
    Ok(rotormodal::report::figures::spectra(path, files, None)?)
}

/// The modal estimator on the analysed recordings, with its figures and UFF file; `None` with
/// a warning where it cannot take the test (the peak picker's modes are then printed).
fn estimate(
    a: &PeaksArgs,
    files: &[FileResult],
    steps: &mut Steps,
) -> Result<Option<rotormodal::modal::ModalEstimate>> {
    match estimate_files_with_progress(files, a.signal.fmin, a.signal.fmax, a.count, steps) {
        Ok((test, e)) => {
            if let Some(p) = &a.stabilization {
                rotormodal::report::figures::stabilization(p, &test, &e)?;
            }
            if let Some(p) = &a.resynthesis {
                rotormodal::report::figures::resynthesis(p, &test, &e)?;
            }
            if let Some(p) = &a.uff {
                let mut content = UffContent::without_points(&test, &e, files);
                if a.uff_binary {
                    content.encoding = UffEncoding::Binary;
                }
                rotormodal::report::uff::write_uff(p, &content)?;
            }
            for w in e.warnings.iter().chain(&e.set_aside.warnings) {
                super::paint::warn(format_args!("{w}"));
            }
            if e.modes.is_empty() {
                super::paint::warn(format_args!("the modal estimator found no stable mode; check the band (--fmin/--fmax) or try --method peak"));
            }
            Ok(Some(e))
        }
        // A test the estimator cannot take (too few lines, recordings with and without
        // force) still gets the peak picker's modes.
        Err(err)
            if err.is_input_error()
                && a.stabilization.is_none()
                && a.uff.is_none()
                && a.resynthesis.is_none() =>
        {
            super::paint::warn(format_args!(
                "the modal estimator cannot run ({err}); the peak picker's modes are given"
            ));
            Ok(None)
        }
        Err(err) => Err(err.into()),
    }
}
