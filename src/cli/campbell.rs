use super::{FormatArg, RotorArgs, UsageError};
use anyhow::Result;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotormodal::model::campbell::{campbell, Campbell, CampbellOptions, RAD_S_PER_RPM};
use rotormodal::model::exact::Whirl;
use rotormodal::model::fe::{FeOptions, FeWhirlSolver};
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
use rotormodal::report::{figures, Format, Table};
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Instant;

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

/// FE whirl frequencies beside the exact ones: per speed the largest relative deviation, %.
struct FeCheck {
    element_length_m: f64,
    ndof: usize,
    per_speed_percent: Vec<f64>,
    compared: usize,
    count_mismatch: Vec<String>,
}

fn fe_check(rotor: &Rotor, c: &Campbell, element_length: Option<f64>) -> Result<FeCheck> {
    let options = FeOptions {
        element_length_m: element_length,
    };
    let h = options.element_length_for(rotor);
    let fe = FeWhirlSolver::new(rotor, options)?;
    let mut per = Vec::new();
    let mut compared = 0;
    let mut count_mismatch = Vec::new();
    for (k, &w) in c.speeds_rad_s.iter().enumerate() {
        let mut worst: f64 = 0.0;
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let exact = c.at(k, whirl);
            let mut f = fe.frequencies(w, whirl, c.fmax_hz)?.frequencies_hz;
            if c.damped {
                f = f
                    .iter()
                    .map(|&u| Ok(fe.damped_root(w, whirl, u)?.frequency_hz))
                    .collect::<Result<Vec<f64>>>()?;
                f.sort_by(f64::total_cmp);
            }
            // FE frequencies lie slightly above the exact ones: a root just under fmax may sit
            // above it in FE. Compare what both found.
            if f.len() != exact.len() {
                count_mismatch.push(format!(
                    "{:.1} rpm {}: exact {} roots, FE {} below {} Hz",
                    w / RAD_S_PER_RPM,
                    whirl.name(),
                    exact.len(),
                    f.len(),
                    c.fmax_hz
                ));
            }
            for (a, b) in exact.iter().zip(&f) {
                worst = worst.max((b - a).abs() / a * 100.0);
                compared += 1;
            }
        }
        per.push(worst);
    }
    Ok(FeCheck {
        element_length_m: h,
        ndof: fe.ndof(),
        per_speed_percent: per,
        compared,
        count_mismatch,
    })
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
    let bar =
        ProgressBar::with_draw_target(Some(speeds.len() as u64), ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template("campbell {bar:30} {pos}/{len} speeds ({elapsed})")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let t0 = Instant::now();
    let shown = Mutex::new(false);
    let progress = |done: usize, _total: usize| {
        if let Ok(mut s) = shown.lock() {
            if !*s && t0.elapsed().as_secs_f64() > 1.0 {
                bar.set_draw_target(ProgressDrawTarget::stderr());
                *s = true;
            }
        }
        bar.set_position(done as u64);
    };
    let c = campbell(&rotor, &speeds, &options, &progress)?;
    bar.finish_and_clear();
    let fe = match a.against {
        Some(AgainstArg::Fe) => Some(fe_check(&rotor, &c, a.element_length)?),
        None => None,
    };
    if let Some(f) = &fe {
        for m in &f.count_mismatch {
            eprintln!("warning: {m} (a root at the band edge)");
        }
    }
    if c.lines.is_empty() {
        eprintln!("warning: no whirl frequency below {fmax_hz:.1} Hz at any speed; raise --fmax");
    }
    if let Some(p) = &a.plot {
        figures::campbell(p, rotor.name(), &c)?;
    }
    super::emit(&render(&rotor, &c, fe.as_ref(), a.format.into())?)?;
    Ok(())
}

/// One row per speed (rpm and rad/s), one column per line (`{label}_{suffix}`), an optional
/// last column of per-speed numbers.
fn per_speed_table(
    c: &Campbell,
    suffix: &str,
    cell: impl Fn(&rotormodal::model::CampbellLine, usize) -> Option<String>,
    extra: Option<(&str, &[f64])>,
) -> Table {
    let mut header: Vec<String> = vec!["speed_rpm".into(), "speed_rad_s".into()];
    header.extend(c.lines.iter().map(|l| format!("{}_{suffix}", l.label)));
    if let Some((name, _)) = extra {
        header.push(name.into());
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&h);
    let rpm = c.speeds_rpm();
    for (k, w) in c.speeds_rad_s.iter().enumerate() {
        let mut row = vec![format!("{:.1}", rpm[k]), format!("{w:.3}")];
        row.extend(
            c.lines
                .iter()
                .map(|l| cell(l, k).unwrap_or_else(|| "-".into())),
        );
        if let Some((_, v)) = extra {
            row.push(format!("{:.5}", v[k]));
        }
        t.push(row);
    }
    t
}

/// CSV of a damped diagram: per line its damped frequency and its damping ratio side by side.
fn damped_csv(c: &Campbell) -> String {
    let mut header: Vec<String> = vec!["speed_rpm".into(), "speed_rad_s".into()];
    for l in &c.lines {
        header.push(format!("{}_hz", l.label));
        header.push(format!("{}_zeta", l.label));
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&h);
    let rpm = c.speeds_rpm();
    for (k, w) in c.speeds_rad_s.iter().enumerate() {
        let mut row = vec![format!("{:.1}", rpm[k]), format!("{w:.3}")];
        for l in &c.lines {
            row.push(l.frequencies_hz[k].map_or(String::new(), |f| format!("{f:.6}")));
            row.push(l.damping_ratios[k].map_or(String::new(), |z| format!("{z:.6}")));
        }
        t.push(row);
    }
    t.csv()
}

fn render(rotor: &Rotor, c: &Campbell, fe: Option<&FeCheck>, format: Format) -> Result<String> {
    let rpm = c.speeds_rpm();
    if format == Format::Json {
        let mut v = serde_json::json!({
            "rotor": rotor.name(),
            "method": "exact",
            "fmax_hz": c.fmax_hz,
            "speeds_rpm": rpm,
            "speeds_rad_s": c.speeds_rad_s,
            "lines": c.lines,
            "critical_speeds": c.critical_speeds,
            "zero_frequency_roots": { "forward": c.zero_roots.0, "backward": c.zero_roots.1 },
        });
        if let Some(f) = fe {
            v["fe"] = serde_json::json!({
                "element_length_m": f.element_length_m,
                "dofs": f.ndof,
                "max_deviation_percent_per_speed": f.per_speed_percent,
                "max_deviation_percent": f.per_speed_percent.iter().copied().fold(0.0, f64::max),
                "compared": f.compared,
            });
        }
        return Ok(serde_json::to_string_pretty(&v)? + "\n");
    }
    let extra = fe.map(|f| ("fe_max_dev_%", &f.per_speed_percent[..]));
    let t = per_speed_table(
        c,
        "hz",
        |l, k| l.frequencies_hz[k].map(|f| format!("{f:.4}")),
        extra,
    );
    let mut cs = Table::new(&[
        "line",
        "whirl",
        "order",
        "speed_rpm",
        "speed_rad_s",
        "frequency_hz",
    ]);
    for s in &c.critical_speeds {
        cs.push(vec![
            s.line.clone(),
            s.whirl.name().into(),
            format!("{}", s.order),
            format!("{:.2}", s.speed_rpm),
            format!("{:.4}", s.speed_rad_s),
            format!("{:.4}", s.frequency_hz),
        ]);
    }
    let zt = per_speed_table(
        c,
        "zeta",
        |l, k| l.damping_ratios[k].map(|z| format!("{z:.5}")),
        None,
    );
    Ok(match format {
        Format::Text | Format::Markdown => {
            let md = format == Format::Markdown;
            let table = |t: &Table| if md { t.markdown() } else { t.text() };
            let mut s = format!(
                "{}\nCampbell diagram, exact Timoshenko solution with gyroscopic moments: {} speeds from {:.1} to {:.1} rpm ({:.3} to {:.3} rad/s); {} in Hz up to {:.1} Hz; F = forward, B = backward whirl, lines tracked by mode shape\n\n{}",
                rotor.name(),
                rpm.len(),
                rpm[0],
                rpm[rpm.len() - 1],
                c.speeds_rad_s[0],
                c.speeds_rad_s[c.speeds_rad_s.len() - 1],
                if c.damped {
                    "damped natural frequencies (support damping)"
                } else {
                    "whirl frequencies"
                },
                c.fmax_hz,
                table(&t)
            );
            if c.damped {
                s += &format!(
                    "\ndamping ratios ζ = σ/|μ| (μ = ω_d + iσ, motion e^{{iμt}}):\n\n{}",
                    table(&zt)
                );
            }
            if let Some(f) = fe {
                s += &format!(
                    "\nFE cross-check ({} dofs, elements of at most {:.4} m): {} whirl frequencies compared, largest deviation {:.5} %\n",
                    f.ndof,
                    f.element_length_m,
                    f.compared,
                    f.per_speed_percent.iter().copied().fold(0.0, f64::max)
                );
            }
            s += "\ncritical speeds (a whirl line meets order × running speed):\n\n";
            if c.critical_speeds.is_empty() {
                s += "none in the speed range and band\n";
            } else {
                s += &table(&cs);
            }
            s
        }
        _ if c.damped => damped_csv(c),
        _ => t.csv(),
    })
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
