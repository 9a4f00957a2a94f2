//! A Campbell diagram as text, Markdown, CSV or JSON.

use super::{Format, Table};
use crate::model::campbell::{Campbell, CampbellLine};
use crate::model::fe::CampbellCheck;

/// One row per speed (rpm and rad/s), one column per line (`{label}_{suffix}`), an optional
/// last column of per-speed numbers.
fn per_speed_table(
    c: &Campbell,
    suffix: &str,
    cell: impl Fn(&CampbellLine, usize) -> Option<String>,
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

/// What `campbell` prints for the rotor named `rotor`: the whirl (or damped) frequencies per
/// speed, damping ratios when damped, the FE cross-check and the critical speeds; CSV is the
/// per-speed table; JSON everything.
///
/// # Errors
/// Never in practice (JSON of plain numbers and strings).
pub fn render(
    rotor: &str,
    c: &Campbell,
    fe: Option<&CampbellCheck>,
    format: Format,
) -> Result<String, serde_json::Error> {
    let rpm = c.speeds_rpm();
    if format == Format::Json {
        let mut v = serde_json::json!({
            "rotor": rotor,
            "method": "exact",
            "fmax_hz": c.fmax_hz,
            "speeds_rpm": rpm,
            "speeds_rad_s": c.speeds_rad_s,
            "lines": c.lines,
            "critical_speeds": c.critical_speeds,
            "zero_frequency_roots": { "forward": c.zero_roots.0, "backward": c.zero_roots.1 },
            "unfollowed": c.unfollowed,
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
    let t = speed_table(c, fe);
    Ok(match format {
        Format::Text | Format::Markdown => text(rotor, c, fe, format == Format::Markdown),
        _ if c.damped => damped_csv(c),
        _ => t.csv(),
    })
}

/// The whirl frequencies per speed, with the FE deviation per speed as a last column.
fn speed_table(c: &Campbell, fe: Option<&CampbellCheck>) -> Table {
    let extra = fe.map(|f| ("fe_max_dev_%", &f.per_speed_percent[..]));
    per_speed_table(
        c,
        "hz",
        |l, k| l.frequencies_hz[k].map(|f| format!("{f:.4}")),
        extra,
    )
}

/// The text (or Markdown) form: the per-speed tables, the FE check, the critical speeds.
fn text(rotor: &str, c: &Campbell, fe: Option<&CampbellCheck>, md: bool) -> String {
    let rpm = c.speeds_rpm();
    let t = speed_table(c, fe);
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

    let table = |t: &Table| if md { t.markdown() } else { t.text() };
    let mut s = format!(
        "{}\nCampbell diagram, exact Timoshenko solution with gyroscopic moments: {} speeds from {:.1} to {:.1} rpm ({:.3} to {:.3} rad/s); {} in Hz up to {:.1} Hz; F = forward, B = backward whirl, lines tracked by mode shape\n\n{}",
        rotor,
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
    if !c.unfollowed.is_empty() {
        s += &format!(
            "\nroots left out of the diagram (their continuation from the undamped root into the support damping failed: the damping may make them overdamped, with no whirl frequency, or move them onto a neighbour's; not decided):\n\n{}",
            table(&unfollowed_table(c))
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

/// The roots the damping could not be followed into, one row per whirl direction and
/// undamped root (roots within 2 % of each other over the speeds are one), with the speeds at
/// which each is left out and the first reason.
fn unfollowed_table(c: &Campbell) -> Table {
    let mut t = Table::new(&[
        "whirl",
        "undamped_hz",
        "speeds",
        "from_rpm",
        "to_rpm",
        "why (first)",
    ]);
    let mut groups: Vec<Vec<&crate::model::campbell::UnfollowedRoot>> = Vec::new();
    for u in &c.unfollowed {
        match groups.iter_mut().find(|g| {
            g[0].whirl == u.whirl && (g[0].undamped_hz / u.undamped_hz - 1.0).abs() < 0.02
        }) {
            Some(g) => g.push(u),
            None => groups.push(vec![u]),
        }
    }
    for g in &groups {
        let (lo, hi) = g.iter().fold((f64::MAX, f64::MIN), |(l, h), u| {
            (l.min(u.speed_rpm), h.max(u.speed_rpm))
        });
        let (flo, fhi) = g.iter().fold((f64::MAX, f64::MIN), |(l, h), u| {
            (l.min(u.undamped_hz), h.max(u.undamped_hz))
        });
        t.push(vec![
            g[0].whirl.name().into(),
            if fhi - flo < 0.05 {
                format!("{flo:.1}")
            } else {
                format!("{flo:.1}–{fhi:.1}")
            },
            g.len().to_string(),
            format!("{lo:.1}"),
            format!("{hi:.1}"),
            g[0].why.clone(),
        ]);
    }
    t
}
