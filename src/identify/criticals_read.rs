//! Measured critical speeds read from the JSON of `rotormodal runup --format json`: each
//! critical with an AF, where its probe measured, what it measured, where the unbalance sat,
//! and the speeds of its channel's points around it.

use super::criticals::MeasuredCriticalSpeed;
use crate::model::{ModelError, Whirl};
use crate::setting::Setting;
use std::path::Path;

/// Reads the critical speeds of `rotormodal runup --format json` (every run-up's
/// `critical_speeds`, or a top-level `critical_speeds` list) that carry an amplification
/// factor (both half-power points measured, so the peak is bracketed).
///
/// # Errors
/// [`ModelError::Io`] for an unreadable file; [`ModelError::BadSetting`] (measured) naming
/// the entry for JSON that is not a run-up's, a speed that is not a positive number, or no
/// critical speed at all.
pub fn read_measured_criticals(path: &Path) -> Result<Vec<MeasuredCriticalSpeed>, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
        path: path.display().to_string(),
        source: e,
    })?;
    let name = path.display().to_string();
    let bad = |what: String, found: String| {
        ModelError::setting(Setting::Measured, format!(" {name}"), what, found)
    };
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
        bad(
            "the JSON of `rotormodal runup --format json`".into(),
            e.to_string(),
        )
    })?;
    let runups: Vec<&serde_json::Value> = match v.get("runups").and_then(|r| r.as_array()) {
        Some(r) => r.iter().collect(),
        None => vec![&v],
    };
    let mut out = Vec::new();
    let entries = runups.iter().flat_map(|r| {
        let list = r.get("critical_speeds").and_then(|l| l.as_array());
        list.into_iter().flatten().map(move |c| (*r, c))
    });
    for (i, (run, c)) in entries.enumerate() {
        let num = |k: &str| c.get(k).and_then(serde_json::Value::as_f64);
        let (Some(order), Some(speed)) = (num("order"), num("speed_rpm")) else {
            return Err(bad(
                format!("critical_speeds[{i}] with numbers `order` and `speed_rpm`"),
                c.to_string(),
            ));
        };
        if !(speed > 0.0 && speed.is_finite() && order > 0.0) {
            return Err(bad(
                format!("critical_speeds[{i}]: a positive speed_rpm and order"),
                format!("{speed} rpm, order {order}"),
            ));
        }
        // A peak without both half-power points is not bracketed (a flank, or a noise bump):
        // not data.
        if num("amplification_factor").is_none() {
            continue;
        }
        let backward = c.get("whirl").and_then(|w| w.as_str()) == Some("backward");
        out.push(MeasuredCriticalSpeed {
            order,
            speed_rpm: speed,
            speed_se_rpm: num("speed_se_rpm")
                .filter(|s| *s > 0.0)
                .unwrap_or(1e-4 * speed),
            amplification_factor: num("amplification_factor"),
            amplification_factor_se: num("amplification_factor_se"),
            whirl: if backward {
                Whirl::Backward
            } else {
                Whirl::Forward
            },
            position_m: probe_position(run, c),
            derivatives: probe_derivatives(run, c),
            unbalance_m: run
                .pointer("/against/unbalance_m")
                .and_then(serde_json::Value::as_f64),
            grid_rpm: probe_grid(run, c),
        });
    }
    if out.is_empty() {
        return Err(bad(
            "at least one measured critical speed (`critical_speeds` of `rotormodal runup --format json`)".into(),
            "none".into(),
        ));
    }
    Ok(out)
}

/// Where the channel of critical `c` measured: the run-up's model comparison of that
/// channel, else a name ending in `@M`.
fn probe_position(run: &serde_json::Value, c: &serde_json::Value) -> Option<f64> {
    let name = c.get("channel")?.as_str()?;
    let bode = run.pointer("/against/bode").and_then(|b| b.as_array());
    bode.into_iter()
        .flatten()
        .find(|b| b.get("channel").and_then(|n| n.as_str()) == Some(name))
        .and_then(|b| b.get("position_m")?.as_f64())
        .or_else(|| name.rsplit_once('@')?.1.trim().parse().ok())
}

/// The speeds of the points of critical `c`'s channel within its half-power band widened by
/// half its width each side, increasing (empty without points or half-power speeds).
fn probe_grid(run: &serde_json::Value, c: &serde_json::Value) -> Vec<f64> {
    let hp = |k: usize| c.pointer(&format!("/half_power_rpm/{k}"))?.as_f64();
    let (Some(name), Some(n1), Some(n2)) =
        (c.get("channel").and_then(|n| n.as_str()), hp(0), hp(1))
    else {
        return Vec::new();
    };
    let w = n2 - n1;
    let points = run
        .get("channels")
        .and_then(|l| l.as_array())
        .and_then(|l| {
            l.iter()
                .find(|ch| ch.get("name").and_then(|n| n.as_str()) == Some(name))
        })
        .and_then(|ch| ch.get("points")?.as_array());
    let mut grid: Vec<f64> = points
        .into_iter()
        .flatten()
        .filter_map(|p| p.get("speed_rpm")?.as_f64())
        .filter(|s| (n1 - 0.5 * w..=n2 + 0.5 * w).contains(s))
        .collect();
    grid.sort_by(f64::total_cmp);
    grid
}

/// What the channel of critical `c` measured, as time derivatives of displacement: the
/// critical's `quantity`, else the unit of its channel in the run-up's `channels`.
fn probe_derivatives(run: &serde_json::Value, c: &serde_json::Value) -> Option<u32> {
    use crate::order::Quantity;
    if let Some(q) = c.get("quantity").and_then(|q| q.as_str()) {
        return Quantity::from_name(q).map(Quantity::derivatives);
    }
    let name = c.get("channel")?.as_str()?;
    let unit = run
        .get("channels")?
        .as_array()?
        .iter()
        .find(|ch| ch.get("name").and_then(|n| n.as_str()) == Some(name))?
        .get("unit")?
        .as_str()?;
    Quantity::from_unit(unit).map(|(q, _)| q.derivatives())
}

/// True when `path` holds the JSON of `rotormodal runup` (a `runups` or `critical_speeds`
/// key near its start) rather than a list of natural frequencies.
pub fn is_runup_json(path: &Path) -> bool {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|v| v.get("runups").is_some() || v.get("critical_speeds").is_some())
}
