//! `runup --plot DIR --rotor ROTOR`: the model's Campbell diagram with the measured critical
//! speeds marked.

use anyhow::Result;
use rotormodal::identify::nearest_critical;
use rotormodal::model::campbell::CriticalSpeed;
use rotormodal::model::unbalance::response_peak;
use rotormodal::model::{Rotor, Whirl};
use rotormodal::order::{ChannelRunup, RunupAnalysis};
use rotormodal::report::runup::ModelPeak;
use std::path::{Path, PathBuf};

/// Writes `{stem}-campbell.svg` into `dir`: the model's diagram from rest to 1.15 × the top
/// measured speed, the measured criticals of `res` marked (one marker per critical the probes
/// share).
pub(super) fn campbell_figure(
    dir: &Path,
    stem: &str,
    rotor: &Rotor,
    res: &RunupAnalysis,
    orders: &[f64],
) -> Result<PathBuf> {
    use rotormodal::model::campbell::{campbell, CampbellOptions, RAD_S_PER_RPM};
    let top = 1.15
        * res
            .profile
            .speeds_rpm()
            .iter()
            .fold(0.0_f64, |m, &v| m.max(v));
    let speeds: Vec<f64> = (0..=24)
        .map(|k| top * RAD_S_PER_RPM * k as f64 / 24.0)
        .collect();
    let n_max = orders.iter().fold(1.0_f64, |m, &v| m.max(v));
    let o = CampbellOptions {
        fmax_hz: 1.3 * n_max * top / 60.0,
        orders: orders.to_vec(),
    };
    let c = campbell(rotor, &speeds, &o, &|_, _| {})?;
    let mut each: Vec<(f64, f64, &str)> = res
        .channels
        .iter()
        .flat_map(|ch| {
            ch.criticals
                .iter()
                .filter(|k| k.amplification_factor.is_some())
                .map(move |k| (k.order, k.speed_rpm, ch.name.as_str()))
        })
        .collect();
    each.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    // The probes that see one critical (within 1 % of each other) are one marker with one
    // label: a label per probe drew them on top of each other.
    let mut measured: Vec<(f64, f64, String)> = Vec::new();
    let mut i = 0;
    while i < each.len() {
        let (order, lo, name) = each[i];
        let mut j = i + 1;
        while j < each.len() && each[j].0 == order && each[j].1 <= 1.01 * lo {
            j += 1;
        }
        let hi = each[j - 1].1;
        let mean = each[i..j].iter().map(|e| e.1).sum::<f64>() / (j - i) as f64;
        let label = if j - i == 1 {
            format!("measured {name} {lo:.0} rpm")
        } else {
            format!("measured {lo:.0}–{hi:.0} rpm ({} channels)", j - i)
        };
        measured.push((mean, order * mean / 60.0, label));
        i = j;
    }
    let p = dir.join(format!("{stem}-campbell.svg"));
    rotormodal::report::figures::campbell_with(&p, rotor.name(), &c, &measured)?;
    Ok(p)
}

/// The peak of the model's unbalance response (unbalance at `at.0`, the probe at `at.1`, m;
/// Ωⁿ|W| for `derivatives` n) nearest each forward 1× crossing that one of the channel's
/// measured 1× criticals is paired with: a grid over ±3 % of the crossing, then ±10 % where
/// the peak lies beyond (a heavily damped mode's peak moves further from its crossing).
/// None for an undamped model, whose response is unbounded at the crossing itself; none for a
/// crossing whose peak found lies nearer another crossing (that mode's).
pub(super) fn model_peaks(
    rotor: &Rotor,
    at: (f64, f64),
    derivatives: u32,
    ch: &ChannelRunup,
    model: &[CriticalSpeed],
) -> Result<Vec<ModelPeak>> {
    let mut out: Vec<ModelPeak> = Vec::new();
    if !rotor.is_damped() {
        return Ok(out);
    }
    for c in ch
        .criticals
        .iter()
        .filter(|c| (c.order - 1.0).abs() < 1e-12)
    {
        let Some(m) = nearest_critical(model, 1.0, Whirl::Forward, c.speed_rpm) else {
            continue;
        };
        if out.iter().any(|p| p.crossing_rpm == m.speed_rpm) {
            continue;
        }
        let mut peak = None;
        for half_width in [0.03, 0.1] {
            peak = response_peak(rotor, at, derivatives, m.speed_rad_s, half_width)?;
            if peak.is_some() {
                break;
            }
        }
        // A peak nearer another forward 1× crossing than this one is that mode's (a stronger
        // mode within the grid's reach): this crossing keeps the order-line comparison.
        let peak = peak
            .map(|w| w * 30.0 / std::f64::consts::PI)
            .filter(|&rpm| {
                nearest_critical(model, 1.0, Whirl::Forward, rpm)
                    .is_none_or(|o| o.speed_rpm == m.speed_rpm)
            });
        if let Some(peak_rpm) = peak {
            out.push(ModelPeak {
                channel: ch.name.clone(),
                position_m: at.1,
                crossing_rpm: m.speed_rpm,
                peak_rpm,
            });
        }
    }
    Ok(out)
}
