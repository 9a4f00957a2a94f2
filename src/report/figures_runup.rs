//! The figures of a run-up: Bode (amplitude and phase lag of each tracked order against
//! speed, the model's fitted unbalance response dashed), polar (the 1× phasor in the complex
//! plane), the order map as a waterfall (order spectra stacked by speed), and the full
//! spectrum's forward and backward 1× of a probe pair.

use super::plot::{draw, Curve, Figure, Frame, Key, KeyStyle, PlotError};
use super::runup::Against;
use crate::order::{ChannelRunup, RunupAnalysis};
use std::path::{Path, PathBuf};

fn key(label: String, color: Option<usize>, dashed: bool) -> Key {
    Key {
        label,
        color,
        style: if dashed {
            KeyStyle::Dashed
        } else {
            KeyStyle::Solid
        },
    }
}

/// Per channel and order: (label, amplitude points, phase points), sorted by speed.
type Bode = (String, Vec<(f64, f64)>, Vec<(f64, f64)>);

fn bode_data(ch: &ChannelRunup) -> Vec<Bode> {
    ch.track
        .orders
        .iter()
        .enumerate()
        .map(|(k, n)| {
            let mut p: Vec<(f64, num_complex::Complex64)> = ch
                .track
                .points
                .iter()
                .map(|q| (q.speed_rpm, q.phasors[k]))
                .collect();
            p.sort_by(|a, b| a.0.total_cmp(&b.0));
            let amp = p.iter().map(|(s, z)| (*s, z.norm())).collect();
            let sigma = ch.noise.get(k).copied().unwrap_or(f64::NAN);
            (format!("{} {n}×", ch.name), amp, readable_lags(&p, sigma))
        })
        .collect()
}

/// Amplitude, in noise standard deviations per component, above which a phasor's phase is
/// good to about 11° (σ/|a| rad) and is unwrapped from its neighbour's.
const UNWRAP_SNR: f64 = 5.0;

/// The phase lag −arg a of `p` (sorted by speed), degrees, for a figure: unwrapped from point
/// to point only where the amplitude stands [`UNWRAP_SNR`] noise standard deviations (`sigma`
/// per component) above zero; elsewhere (noise, whose phase is random) the lag is kept within
/// ±180° of the last well-measured one, so noise does not accumulate turns. The curve is then
/// shifted by whole turns to put its well-measured median within ±180°. A `sigma` that is not
/// finite counts every point as well measured.
pub(crate) fn readable_lags(p: &[(f64, num_complex::Complex64)], sigma: f64) -> Vec<(f64, f64)> {
    let strong = |z: &num_complex::Complex64| !(z.norm() < UNWRAP_SNR * sigma);
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(p.len());
    let mut anchor: Option<f64> = None;
    for (s, z) in p {
        let mut v = -z.arg().to_degrees();
        let reference = if strong(z) {
            out.last().map(|q| q.1)
        } else {
            anchor
        };
        if let Some(r) = reference {
            v += 360.0 * ((r - v) / 360.0).round();
        }
        if strong(z) {
            anchor = Some(v);
        }
        out.push((*s, v));
    }
    let mut good: Vec<f64> = p
        .iter()
        .zip(&out)
        .filter(|(q, _)| strong(&q.1))
        .map(|(_, o)| o.1)
        .collect();
    if !good.is_empty() {
        let k = good.len() / 2;
        let median = *good.select_nth_unstable_by(k, f64::total_cmp).1;
        let shift = 360.0 * (median / 360.0).round();
        for o in &mut out {
            o.1 -= shift;
        }
    }
    out
}

/// The model's lags (noise-free, unwrapped along speed) shifted by whole turns to lie nearest
/// `measured`'s lag at the model's first speed.
fn model_lags(model: &[(f64, f64, f64)], measured: Option<&[(f64, f64)]>) -> Vec<(f64, f64)> {
    let p: Vec<(f64, num_complex::Complex64)> = model
        .iter()
        .map(|m| {
            (
                m.0,
                num_complex::Complex64::from_polar(1.0, -m.2.to_radians()),
            )
        })
        .collect();
    let mut lags = readable_lags(&p, f64::NAN);
    let target = measured.and_then(|m| {
        let s0 = lags.first()?.0;
        m.iter()
            .min_by(|a, b| (a.0 - s0).abs().total_cmp(&(b.0 - s0).abs()))
            .map(|q| q.1)
    });
    if let (Some(t), Some(first)) = (target, lags.first().map(|q| q.1)) {
        let shift = 360.0 * ((t - first) / 360.0).round();
        for q in &mut lags {
            q.1 += shift;
        }
    }
    lags
}

fn bode(
    path: &Path,
    title: &str,
    a: &RunupAnalysis,
    ag: Option<&Against>,
    unit: &str,
) -> Result<(), PlotError> {
    let mut data: Vec<Bode> = a.channels.iter().flat_map(bode_data).collect();
    let measured = data.len();
    if let Some(ag) = ag {
        for b in &ag.bode {
            let measured_lags = data[..measured]
                .iter()
                .find(|d| d.0.starts_with(&format!("{} 1×", b.channel)))
                .map(|d| d.2.clone());
            data.push((
                format!("model {}", b.channel),
                b.model.iter().map(|m| (m.0, m.1)).collect(),
                model_lags(&b.model, measured_lags.as_deref()),
            ));
        }
    }
    let curves = |phase: bool| -> Vec<Curve> {
        data.iter()
            .enumerate()
            .map(|(i, d)| Curve {
                points: if phase { &d.2 } else { &d.1 },
                color: Some(if i < measured { i } else { i - measured }),
                dashed: i >= measured,
            })
            .collect()
    };
    let markers: Vec<(f64, String)> = a
        .channels
        .first()
        .map(|c| {
            c.criticals
                .iter()
                .filter(|k| k.amplification_factor.is_some())
                .map(|k| (k.speed_rpm, format!("{:.0}", k.speed_rpm)))
                .collect()
        })
        .unwrap_or_default();
    let fig = Figure {
        title: format!("{title}: Bode plot (measured solid, model's unbalance response dashed)"),
        x_label: "running speed (rpm)".into(),
        frames: vec![
            Frame {
                y_label: format!("amplitude ({unit})"),
                curves: curves(false),
                markers,
                ..Frame::default()
            },
            Frame {
                y_label: "phase lag (°)".into(),
                curves: curves(true),
                ..Frame::default()
            },
        ],
        legend: data
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let c = if i < measured { i } else { i - measured };
                key(d.0.clone(), Some(c), i >= measured)
            })
            .collect(),
        ..Figure::default()
    };
    draw(path, &fig)
}

fn polar(path: &Path, title: &str, a: &RunupAnalysis, unit: &str) -> Result<(), PlotError> {
    let data: Vec<(String, Vec<(f64, f64)>)> = a
        .channels
        .iter()
        .map(|c| {
            let pts = c
                .track
                .points
                .iter()
                .map(|p| (p.phasors[0].re, p.phasors[0].im))
                .collect();
            (format!("{} {}×", c.name, c.track.orders[0]), pts)
        })
        .collect();
    let fig = Figure {
        title: format!("{title}: polar plot of the first tracked order (Re, Im of the phasor)"),
        x_label: format!("Re ({unit})"),
        frames: vec![Frame {
            y_label: format!("Im ({unit})"),
            curves: data
                .iter()
                .enumerate()
                .map(|(i, d)| Curve {
                    points: &d.1,
                    color: Some(i),
                    dashed: false,
                })
                .collect(),
            ..Frame::default()
        }],
        legend: data
            .iter()
            .enumerate()
            .map(|(i, d)| key(d.0.clone(), Some(i), false))
            .collect(),
        frame_height: 700,
        width: 760,
        ..Figure::default()
    };
    draw(path, &fig)
}

/// Waterfall: at most 60 blocks, each order spectrum drawn at its speed, the largest
/// amplitude three rows high.
fn order_map(path: &Path, title: &str, ch: &ChannelRunup) -> Result<(), PlotError> {
    let pts = &ch.track.points;
    let map = &ch.track.map;
    let step = pts.len().div_ceil(60).max(1);
    let rows: Vec<usize> = (0..pts.len()).step_by(step).collect();
    let top = map
        .amplitudes
        .iter()
        .flatten()
        .fold(0.0_f64, |a, &b| a.max(b))
        .max(1e-300);
    let (lo, hi) = pts.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), p| {
        (l.min(p.speed_rpm), h.max(p.speed_rpm))
    });
    let gap = (hi - lo) / rows.len().max(1) as f64;
    let lines: Vec<Vec<(f64, f64)>> = rows
        .iter()
        .map(|&k| {
            map.orders
                .iter()
                .zip(&map.amplitudes[k])
                .map(|(o, a)| (*o, pts[k].speed_rpm + 3.0 * gap * a / top))
                .collect()
        })
        .collect();
    let fig = Figure {
        title: format!(
            "{title}: order map of {} (each line an order spectrum at its speed; the largest amplitude, {top:.3e}, three rows high)",
            ch.name
        ),
        x_label: "order (× running speed)".into(),
        frames: vec![Frame {
            y_label: "running speed (rpm)".into(),
            curves: lines
                .iter()
                .map(|l| Curve {
                    points: l,
                    color: Some(0),
                    dashed: false,
                })
                .collect(),
            ..Frame::default()
        }],
        frame_height: 600,
        ..Figure::default()
    };
    draw(path, &fig)
}

fn whirl(
    path: &Path,
    title: &str,
    w: &crate::order::WhirlSummary,
    unit: &str,
) -> Result<(), PlotError> {
    let f: Vec<(f64, f64)> = w.points.iter().map(|p| (p.speed_rpm, p.forward)).collect();
    let b: Vec<(f64, f64)> = w.points.iter().map(|p| (p.speed_rpm, p.backward)).collect();
    let fig = Figure {
        title: format!("{title}: full spectrum of the probe pair at ±1×"),
        x_label: "running speed (rpm)".into(),
        frames: vec![Frame {
            y_label: format!("amplitude ({unit})"),
            curves: vec![
                Curve {
                    points: &f,
                    color: Some(0),
                    dashed: false,
                },
                Curve {
                    points: &b,
                    color: Some(1),
                    dashed: true,
                },
            ],
            markers: w
                .backward_ranges_rpm
                .iter()
                .flat_map(|r| {
                    [
                        (r[0], "backward from".to_string()),
                        (r[1], "to".to_string()),
                    ]
                })
                .collect(),
            ..Frame::default()
        }],
        legend: vec![
            key("forward +1×".into(), Some(0), false),
            key("backward −1×".into(), Some(1), true),
        ],
        ..Figure::default()
    };
    draw(path, &fig)
}

/// The amplitude axis's unit for channels of `units` (as the files state them): the one
/// unit they share, each one where they differ, "channel unit" where none is stated.
fn axis_unit(units: &[String]) -> String {
    let mut u: Vec<&str> = units
        .iter()
        .map(|u| u.trim())
        .filter(|u| !u.is_empty())
        .collect();
    u.sort_unstable();
    u.dedup();
    if u.is_empty() {
        "channel unit".into()
    } else {
        u.join(", ")
    }
}

/// Writes `{stem}-bode.svg`, `{stem}-polar.svg`, `{stem}-order-map.svg` (the first channel)
/// and, with a probe pair, `{stem}-whirl.svg` into `dir`, the amplitudes labelled with the
/// channels' `units` (one per channel, as the file states it; empty where it states none);
/// returns the files written.
///
/// # Errors
/// [`PlotError`] when a figure cannot be drawn or written.
pub fn runup_figures(
    dir: &Path,
    stem: &str,
    a: &RunupAnalysis,
    ag: Option<&Against>,
    units: &[String],
) -> Result<Vec<PathBuf>, PlotError> {
    let unit = axis_unit(units);
    let mut out = Vec::new();
    let p = dir.join(format!("{stem}-bode.svg"));
    bode(&p, stem, a, ag, &unit)?;
    out.push(p);
    let p = dir.join(format!("{stem}-polar.svg"));
    polar(&p, stem, a, &unit)?;
    out.push(p);
    if let Some(ch) = a.channels.first() {
        let p = dir.join(format!("{stem}-order-map.svg"));
        order_map(&p, stem, ch)?;
        out.push(p);
    }
    if let Some(w) = &a.whirl {
        let p = dir.join(format!("{stem}-whirl.svg"));
        whirl(&p, stem, w, &unit)?;
        out.push(p);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::readable_lags;
    use num_complex::Complex64;

    /// A resonance's lag turning by 180° over a strong stretch is kept whole, and noise-only
    /// phasors (|a| ≈ σ) on either side stay within one turn of it instead of drifting by
    /// their random phase steps.
    #[test]
    fn noise_does_not_wind_the_phase_lag_and_a_resonance_keeps_its_turn() {
        let mut rng = rotormodal_test_rng(7);
        let sigma = 1.0;
        let mut p = Vec::new();
        for i in 0..3000 {
            let s = i as f64;
            let strong = (1000..2000).contains(&i);
            let z = if strong {
                let lag = 170.0 + 180.0 * (i - 1000) as f64 / 1000.0;
                Complex64::from_polar(100.0, -lag.to_radians())
            } else {
                Complex64::new(rng() * sigma, rng() * sigma)
            };
            p.push((s, z));
        }
        let l = readable_lags(&p, sigma);
        let (lo, hi) = l
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.1), b.max(q.1)));
        assert!(hi - lo <= 540.0 + 1e-9, "range {lo:.0}° to {hi:.0}°");
        let turn = l[1999].1 - l[1000].1;
        assert!((turn - 180.0).abs() < 1.0, "resonance turned {turn:.1}°");
        assert!(l.iter().all(|q| q.1.abs() <= 720.0), "{lo} {hi}");
    }

    /// A uniform number in [−1.7, 1.7] (variance ≈ 1) from a small xorshift.
    fn rotormodal_test_rng(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x as f64 / u64::MAX as f64 - 0.5) * 2.0 * 3f64.sqrt()
        }
    }
}
