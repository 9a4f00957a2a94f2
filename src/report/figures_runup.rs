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
            let mut lag: Vec<(f64, f64)> = Vec::with_capacity(p.len());
            for (s, z) in &p {
                let mut v = -z.arg().to_degrees();
                if let Some(&(_, prev)) = lag.last() {
                    v += 360.0 * ((prev - v) / 360.0).round();
                }
                lag.push((*s, v));
            }
            (format!("{} {n}×", ch.name), amp, lag)
        })
        .collect()
}

fn bode(
    path: &Path,
    title: &str,
    a: &RunupAnalysis,
    ag: Option<&Against>,
) -> Result<(), PlotError> {
    let mut data: Vec<Bode> = a.channels.iter().flat_map(bode_data).collect();
    let measured = data.len();
    if let Some(ag) = ag {
        for b in &ag.bode {
            data.push((
                format!("model {}", b.channel),
                b.model.iter().map(|m| (m.0, m.1)).collect(),
                b.model.iter().map(|m| (m.0, m.2)).collect(),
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
                y_label: "amplitude (channel unit)".into(),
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

fn polar(path: &Path, title: &str, a: &RunupAnalysis) -> Result<(), PlotError> {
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
        x_label: "Re (channel unit)".into(),
        frames: vec![Frame {
            y_label: "Im (channel unit)".into(),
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

fn whirl(path: &Path, title: &str, w: &crate::order::WhirlSummary) -> Result<(), PlotError> {
    let f: Vec<(f64, f64)> = w.points.iter().map(|p| (p.speed_rpm, p.forward)).collect();
    let b: Vec<(f64, f64)> = w.points.iter().map(|p| (p.speed_rpm, p.backward)).collect();
    let fig = Figure {
        title: format!("{title}: full spectrum of the probe pair at ±1×"),
        x_label: "running speed (rpm)".into(),
        frames: vec![Frame {
            y_label: "amplitude (channel unit)".into(),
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

/// Writes `{stem}-bode.svg`, `{stem}-polar.svg`, `{stem}-order-map.svg` (the first channel)
/// and, with a probe pair, `{stem}-whirl.svg` into `dir`; returns the files written.
///
/// # Errors
/// [`PlotError`] when a figure cannot be drawn or written.
pub fn runup_figures(
    dir: &Path,
    stem: &str,
    a: &RunupAnalysis,
    ag: Option<&Against>,
) -> Result<Vec<PathBuf>, PlotError> {
    let mut out = Vec::new();
    let p = dir.join(format!("{stem}-bode.svg"));
    bode(&p, stem, a, ag)?;
    out.push(p);
    let p = dir.join(format!("{stem}-polar.svg"));
    polar(&p, stem, a)?;
    out.push(p);
    if let Some(ch) = a.channels.first() {
        let p = dir.join(format!("{stem}-order-map.svg"));
        order_map(&p, stem, ch)?;
        out.push(p);
    }
    if let Some(w) = &a.whirl {
        let p = dir.join(format!("{stem}-whirl.svg"));
        whirl(&p, stem, w)?;
        out.push(p);
    }
    Ok(out)
}
