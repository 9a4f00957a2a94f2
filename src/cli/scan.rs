use super::progress::Steps;
use super::{write_or_print, RotorArgs};
use anyhow::Result;
use clap::Args;
use rotormodal::model::analysis::scan;
use rotormodal::model::{ExactSolver, SearchLimit};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ScanArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// Lower frequency, Hz.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    fmin: f64,
    /// Upper frequency, Hz.
    #[arg(long, allow_negative_numbers = true)]
    fmax: f64,
    /// Number of equally spaced frequencies.
    #[arg(long, default_value_t = 2000)]
    points: usize,
    /// CSV output (frequency_hz, h, q_abs and their log10 normalised to the maximum);
    /// stdout when not given.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// SVG plot of log10(h/max h) and log10(|q|/max |q|), with the exact roots marked.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(a: &ScanArgs) -> Result<()> {
    let rotor = a.rotor.load()?;
    let pts =
        Steps::single("scan: h(ω) and q(ω)").around(|| scan(&rotor, a.fmin, a.fmax, a.points))?;
    let hmax = pts.iter().map(|p| p.h).fold(0.0, f64::max);
    let qmax = pts.iter().map(|p| p.q_abs).fold(0.0, f64::max);
    let lg = |x: f64, m: f64| {
        if x > 0.0 && m > 0.0 {
            (x / m).log10()
        } else {
            f64::NEG_INFINITY
        }
    };
    let mut csv = String::from("frequency_hz,h,q_abs,log10_h_norm,log10_q_norm\n");
    for p in &pts {
        csv.push_str(&format!(
            "{},{:e},{:e},{:.6},{:.6}\n",
            p.frequency_hz,
            p.h,
            p.q_abs,
            lg(p.h, hmax),
            lg(p.q_abs, qmax)
        ));
    }
    write_or_print(a.out.as_ref(), &csv)?;
    if let Some(path) = &a.plot {
        let roots = ExactSolver::new(&rotor)
            .natural_frequencies(SearchLimit::Band {
                fmin_hz: a.fmin,
                fmax_hz: a.fmax,
            })?
            .frequencies_hz;
        rotormodal::report::figures::indicators(
            path,
            &format!(
                "{}: indicators (dashed lines: exact natural frequencies)",
                rotor.name()
            ),
            &pts,
            &roots,
        )?;
    }
    Ok(())
}
