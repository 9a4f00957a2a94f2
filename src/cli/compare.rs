use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::Args;
use rotormodal::model::fe::{FeEstimate, FeOptions};
use rotormodal::model::{ExactSolver, SearchLimit};
use rotormodal::report;

#[derive(Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// What to compare the exact frequencies with: `fe` (the finite-element cross-check) or a
    /// file of reference frequencies in Hz (CSV/text, or JSON as `modes`/`peaks` print).
    #[arg(long, default_value = "fe", value_name = "fe|FILE")]
    against: String,
    /// Number of modes (default: 10, or as many as the file lists).
    #[arg(long)]
    count: Option<usize>,
    /// Longest finite element, m (with --against fe).
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    element_length: Option<f64>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

pub fn run(a: &CompareArgs) -> Result<()> {
    let rotor = a.rotor.load()?;
    let mut estimate = None;
    let (label, reference) = if a.against == "fe" {
        let limit = SearchLimit::Count {
            count: a.count.unwrap_or(10),
            fmax_hz: None,
        };
        let options = FeOptions {
            element_length_m: a.element_length,
        };
        let e = FeEstimate::new(&rotor, options, limit)?;
        let f = e.fe.frequencies_hz.clone();
        estimate = Some(e);
        ("fe_hz", f)
    } else {
        if a.element_length.is_some() {
            return Err(UsageError("--element-length goes with --against fe".into()).into());
        }
        let mut f = rotormodal::freqlist::read(a.against.as_ref())?;
        if let Some(n) = a.count {
            f.truncate(n);
        }
        ("reference_hz", f)
    };
    let n = reference.len();
    let exact = ExactSolver::new(&rotor)
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })?
        .frequencies_hz;
    super::emit(&report::compare::render(
        rotor.name(),
        &a.against,
        label,
        &exact,
        &reference,
        a.format.into(),
    )?)?;
    if exact.len() < n {
        super::paint::warn(format_args!(
            "the exact solver found {} modes for {n} reference values",
            exact.len()
        ));
    }
    let off: Vec<String> = estimate
        .iter()
        .flat_map(|e| e.disagreements(&exact))
        .map(|(i, e, o, x)| {
            format!(
                "mode {} ({:+.3} %, discretisation error about {:.1e} %)",
                i + 1,
                100.0 * (o - e) / e,
                100.0 * x / e
            )
        })
        .collect();
    if !off.is_empty() {
        super::paint::warn(format_args!(
            "the FE and exact solutions disagree beyond the FE's discretisation error: {}; one of the two is wrong for this rotor (extreme stiffness ratios?): check with --element-length and report the rotor file",
            off.join(", ")
        ));
    }
    Ok(())
}
