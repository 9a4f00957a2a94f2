use super::paint::warn;
use super::progress::Steps;
use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::{Args, ValueEnum};
use rotormodal::model::campbell::{campbell, CampbellOptions, RAD_S_PER_RPM};
use rotormodal::model::fe::{check_campbell, FeOptions};
use rotormodal::model::{ExactSolver, SearchLimit};
use rotormodal::progress::Progress;
use rotormodal::report::{self, figures};
use std::path::PathBuf;
use std::sync::Mutex;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AgainstArg {
    /// The finite-element model with its consistent gyroscopic matrix.
    Fe,
}

#[derive(Args, Debug)]
pub struct CampbellArgs {
    #[command(flatten)]
    rotor: RotorArgs,
    /// Running speeds in rpm: FROM:TO:STEPS (STEPS points, ends included), e.g. 0:3600:37.
    #[arg(long, value_name = "RPM_FROM:RPM_TO:STEPS")]
    speeds: String,
    /// Top of the band, Hz; default 1.2 × the 6th flexible natural frequency at rest.
    #[arg(long, allow_negative_numbers = true, value_name = "HZ")]
    fmax: Option<f64>,
    /// Excitation orders for critical speeds, comma-separated (1 = synchronous, 2 = twice per
    /// revolution, ...).
    #[arg(long, value_name = "N,...", value_delimiter = ',', default_value = "1")]
    orders: Vec<f64>,
    /// Compare every speed's whirl frequencies with the FE model's.
    #[arg(long, value_enum)]
    against: Option<AgainstArg>,
    /// Longest finite element, m (with --against fe); default the shorter of 5 mm and 1/400 of
    /// the shaft.
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    element_length: Option<f64>,
    /// Campbell plot (SVG): forward whirl solid, backward dashed, the order lines, critical
    /// speeds marked.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    format: FormatArg,
}

/// Parses FROM:TO:STEPS (rpm) into speeds in rad/s.
fn parse_speeds(s: &str) -> Result<Vec<f64>, UsageError> {
    let bad = |why: String| {
        UsageError(format!(
            "--speeds {s}: {why}; expected RPM_FROM:RPM_TO:STEPS, e.g. 0:3600:37"
        ))
    };
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(bad(format!("found {} field(s)", parts.len())));
    }
    let num = |p: &str, what: &str| -> Result<f64, UsageError> {
        p.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("{what} `{p}` is not a finite number")))
    };
    let (from, to) = (num(parts[0], "RPM_FROM")?, num(parts[1], "RPM_TO")?);
    let steps: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| bad(format!("STEPS `{}` is not a whole number", parts[2])))?;
    if !(2..=100_000).contains(&steps) {
        return Err(bad(format!("STEPS must be 2 to 100000, found {steps}")));
    }
    if from < 0.0 || to <= from {
        return Err(bad(format!(
            "speeds must satisfy 0 <= RPM_FROM < RPM_TO, found {from} to {to} rpm"
        )));
    }
    Ok((0..steps)
        .map(|k| (from + (to - from) * k as f64 / (steps - 1) as f64) * RAD_S_PER_RPM)
        .collect())
}

pub fn run(a: &CampbellArgs) -> Result<()> {
    let rotor = a.rotor.load_with_damping()?;
    let speeds = parse_speeds(&a.speeds)?;
    if let Some(n) = a.orders.iter().find(|n| !(n.is_finite() && **n > 0.0)) {
        return Err(UsageError(format!(
            "--orders: expected excitation orders > 0 (1 = once per revolution), found {n}"
        ))
        .into());
    }
    if a.element_length.is_some() && a.against.is_none() {
        return Err(UsageError("--element-length goes with --against fe".into()).into());
    }
    let fmax_hz = match a.fmax {
        Some(f) => f,
        None => {
            let nf = ExactSolver::new(&rotor).natural_frequencies(SearchLimit::Count {
                count: 6,
                fmax_hz: None,
            })?;
            1.2 * nf.frequencies_hz.last().copied().unwrap_or(1000.0)
        }
    };
    let options = CampbellOptions {
        fmax_hz,
        orders: a.orders.clone(),
    };
    // A bar once a step has taken more than a second, on a terminal; the speeds finish on
    // several threads.
    let steps = Mutex::new(Steps::single("campbell"));
    let progress = |done: usize, total: usize| {
        if let Ok(mut s) = steps.lock() {
            s.advance(done, total, "speeds");
        }
    };
    let c = campbell(&rotor, &speeds, &options, &progress)?;
    let mut steps = steps.into_inner().unwrap_or_else(|e| e.into_inner());
    let fe = match a.against {
        Some(AgainstArg::Fe) => Some({
            steps.stage("campbell: FE cross-check at every speed");
            check_campbell(
                &rotor,
                &c,
                FeOptions {
                    element_length_m: a.element_length,
                },
            )?
        }),
        None => None,
    };
    steps.finish();
    if let Some(f) = &fe {
        for m in &f.count_mismatch {
            warn(format_args!("{m} (a root at the band edge)"));
        }
    }
    unfollowed_warnings(&c);
    if c.lines.is_empty() {
        warn(format_args!(
            "no whirl frequency below {fmax_hz:.1} Hz at any speed; raise --fmax"
        ));
    }
    if let Some(p) = &a.plot {
        figures::campbell(p, rotor.name(), &c)?;
    }
    super::emit(&report::campbell::render(
        rotor.name(),
        &c,
        fe.as_ref(),
        a.format.into(),
    )?)?;
    Ok(())
}

/// One warning per root the damping could not be followed into, with the speeds at which it
/// is left out.
fn unfollowed_warnings(c: &rotormodal::model::Campbell) {
    use rotormodal::model::Whirl;
    for whirl in [Whirl::Forward, Whirl::Backward] {
        let of: Vec<&rotormodal::model::campbell::UnfollowedRoot> =
            c.unfollowed.iter().filter(|u| u.whirl == whirl).collect();
        let Some(first) = of.first() else { continue };
        let (lo, hi) = of.iter().fold((f64::MAX, f64::MIN), |(l, h), u| {
            (l.min(u.speed_rpm), h.max(u.speed_rpm))
        });
        let mut speeds: Vec<f64> = of.iter().map(|u| u.speed_rpm).collect();
        speeds.dedup();
        warn(format_args!(
            "{} {} whirl root(s) (undamped {:.1} Hz and up) could not be followed into the damping at {} speed(s) from {lo:.0} to {hi:.0} rpm: left out of the diagram there; the damping may make them overdamped (no whirl frequency). First: {}",
            of.len(),
            format!("{whirl:?}").to_lowercase(),
            of.iter().map(|u| u.undamped_hz).fold(f64::MAX, f64::min),
            speeds.len(),
            first.why
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_parse_in_rpm_and_come_out_in_rad_s() {
        let s = parse_speeds("0:3000:3").unwrap();
        assert_eq!(s.len(), 3);
        assert!((s[2] - 3000.0 * std::f64::consts::PI / 30.0).abs() < 1e-12);
        for bad in [
            "0:3000", "a:1:2", "0:3000:1", "100:50:3", "-1:10:3", "0:10:x",
        ] {
            assert!(parse_speeds(bad).is_err(), "{bad}");
        }
    }
}
