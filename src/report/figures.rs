//! The figures of a report, from results of the library.

use super::plot::{self, PlotError, Series};
use crate::signal::analysis::{ChainData, FileResult};
use std::path::Path;

/// Per recording and channel, |H1| (or the response spectrum) in dB over the whole analysed
/// band with the picked peaks, and the coherence γ² under it on a fixed 0–1 axis; every
/// panel over the same frequency axis: 0 to `top_hz` (a campaign's band), or to the highest
/// analysed frequency.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn spectra(path: &Path, files: &[FileResult], top_hz: Option<f64>) -> Result<(), PlotError> {
    // Per panel: its title, y label, y range, points and peaks.
    type Curve = (
        String,
        String,
        Option<(f64, f64)>,
        Vec<(f64, f64)>,
        Vec<(f64, String)>,
    );
    let mut data: Vec<Curve> = Vec::new();
    let mut top = 0.0f64;
    for f in files {
        for (k, c) in f.channels.iter().enumerate() {
            let (pts, unit): (Vec<(f64, f64)>, String) = match &f.data {
                ChainData::Spectra(s) => {
                    let r = &s.responses[k];
                    let unit = match (&r.h1, &s.force_unit) {
                        (Some(_), Some(fu)) => format!("|H1| (dB re 1 ({})/{})", r.unit, fu),
                        (Some(_), None) => format!("|H1| (dB re 1 {}/force unit)", r.unit),
                        (None, _) => format!("|X| (dB re 1 {}·s)", r.unit),
                    };
                    let pts = s
                        .frequencies_hz
                        .iter()
                        .enumerate()
                        .skip(1)
                        .map(|(i, x)| {
                            let v = r.h1.as_ref().map_or(r.power[i].sqrt(), |h| h[i].norm());
                            (*x, 20.0 * v.max(1e-300).log10())
                        })
                        .collect();
                    (pts, unit)
                }
                ChainData::Frf(frfs) => (
                    frfs[k]
                        .frequencies_hz
                        .iter()
                        .zip(&frfs[k].values)
                        .skip(1)
                        .map(|(x, v)| (*x, 20.0 * v.norm().max(1e-300).log10()))
                        .collect(),
                    "|H| (dB re 1 in the file's FRF unit)".into(),
                ),
            };
            top = top.max(pts.last().map_or(0.0, |p| p.0));
            let markers: Vec<(f64, String)> = c
                .peaks
                .iter()
                .map(|p| (p.frequency_hz, format!("{:.1}", p.frequency_hz)))
                .collect();
            let name = file_name(&f.source);
            data.push((
                format!("{name} [{}], {}", c.channel, c.kind),
                unit,
                None,
                pts,
                markers.clone(),
            ));
            if let ChainData::Spectra(s) = &f.data {
                if let Some(g) = &s.responses[k].coherence {
                    let coh = s
                        .frequencies_hz
                        .iter()
                        .zip(g)
                        .skip(1)
                        .map(|(x, v)| (*x, *v))
                        .collect();
                    let peaks = markers.iter().map(|m| (m.0, String::new())).collect();
                    data.push((
                        format!("{name} [{}], coherence", c.channel),
                        "γ²".into(),
                        Some((0.0, 1.05)),
                        coh,
                        peaks,
                    ));
                }
            }
        }
    }
    let frames = data
        .iter()
        .map(|(title, y_label, y_range, pts, markers)| plot::Frame {
            title: title.clone(),
            y_label: y_label.clone(),
            y_range: *y_range,
            curves: vec![plot::Curve {
                points: pts,
                color: Some(if y_range.is_some() { 2 } else { 0 }),
                dashed: false,
            }],
            markers: markers.clone(),
            ..plot::Frame::default()
        })
        .collect();
    let key = |label: &str, color, style| plot::Key {
        label: label.into(),
        color,
        style,
    };
    plot::draw(
        path,
        &plot::Figure {
            title: "Spectra and coherence per recording, picked peaks marked".into(),
            x_label: "frequency (Hz)".into(),
            x_range: Some((0.0, top_hz.unwrap_or(top).max(1.0))),
            frames,
            legend: vec![
                key("magnitude", Some(0), plot::KeyStyle::Solid),
                key(
                    "coherence γ² (with a force channel)",
                    Some(2),
                    plot::KeyStyle::Solid,
                ),
                key("picked peaks (Hz)", None, plot::KeyStyle::Dashed),
            ],
            frame_height: 210,
            ..plot::Figure::default()
        },
    )
}

/// The file name of a path, for labels.
pub(crate) fn file_name(p: &str) -> String {
    Path::new(p)
        .file_name()
        .map_or(p.to_string(), |n| n.to_string_lossy().into_owned())
}

/// Mode shapes W(x) along shaft (solid) and sleeves (dashed), one panel per mode (Fig. 8).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn mode_shapes(
    path: &Path,
    title: &str,
    shapes: &[crate::model::ModeShape],
) -> Result<(), PlotError> {
    type Lines = Vec<(String, Vec<(f64, f64)>, bool)>;
    let data: Vec<(String, Lines)> = shapes
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mut lines = vec![(
                "shaft".to_string(),
                s.shaft.iter().map(|p| (p.x_m, p.w)).collect(),
                false,
            )];
            for (n, pts) in &s.sleeves {
                lines.push((n.clone(), pts.iter().map(|p| (p.x_m, p.w)).collect(), true));
            }
            (format!("mode {}: {:.2} Hz", i + 1, s.frequency_hz), lines)
        })
        .collect();
    let panels: Vec<(String, Vec<Series>)> = data
        .iter()
        .map(|(name, lines)| {
            (
                name.clone(),
                lines
                    .iter()
                    .map(|(l, p, d)| Series {
                        label: l.clone(),
                        points: p,
                        dashed: *d,
                    })
                    .collect(),
            )
        })
        .collect();
    plot::panels(path, title, "x (m)", &panels)
}

/// log10(h/max h) and log10(|q|/max|q|) over a scan, the natural frequencies marked (Fig. 6/7).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn indicators(
    path: &Path,
    title: &str,
    scan: &[crate::model::ScanPoint],
    roots_hz: &[f64],
) -> Result<(), PlotError> {
    let hmax = scan.iter().map(|p| p.h).fold(0.0, f64::max);
    let qmax = scan.iter().map(|p| p.q_abs).fold(0.0, f64::max);
    // Exact zeros (−∞) go to the plot floor.
    let lg = |x: f64, m: f64| {
        if x > 0.0 && m > 0.0 {
            (x / m).log10().max(-18.0)
        } else {
            -18.0
        }
    };
    let h: Vec<(f64, f64)> = scan
        .iter()
        .map(|p| (p.frequency_hz, lg(p.h, hmax)))
        .collect();
    let q: Vec<(f64, f64)> = scan
        .iter()
        .map(|p| (p.frequency_hz, lg(p.q_abs, qmax)))
        .collect();
    let markers: Vec<(f64, String)> = roots_hz.iter().map(|f| (*f, format!("{f:.1}"))).collect();
    plot::lines(
        path,
        title,
        "frequency (Hz)",
        "log10 (normalised)",
        &[
            Series {
                label: "log10 |q|/max|q|  (eq. 20)".into(),
                points: &q,
                dashed: false,
            },
            Series {
                label: "log10 h/max h  (eq. 21)".into(),
                points: &h,
                dashed: false,
            },
        ],
        &markers,
    )
}

/// Campbell diagram: whirl frequency against speed (rpm), forward solid and backward dashed in
/// the same colour per mode number, the excitation-order lines grey, critical speeds as
/// labelled circles.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn campbell(path: &Path, rotor: &str, c: &crate::model::Campbell) -> Result<(), PlotError> {
    campbell_with(path, rotor, c, &[])
}

/// As [`campbell`], with `measured` points (rpm, Hz, label) beside the model's critical
/// speeds: the critical speeds a run-up measured.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn campbell_with(
    path: &Path,
    rotor: &str,
    c: &crate::model::Campbell,
    measured: &[(f64, f64, String)],
) -> Result<(), PlotError> {
    use crate::model::exact::Whirl;
    let rpm = c.speeds_rpm();
    // Per whirl line: its label, (rpm, Hz) points, dashed (backward), colour index.
    type Line = (String, Vec<(f64, f64)>, bool, Option<usize>);
    let mut data: Vec<Line> = c
        .lines
        .iter()
        .map(|l| {
            let pts = rpm
                .iter()
                .zip(&l.frequencies_hz)
                .filter_map(|(r, f)| f.map(|f| (*r, f)))
                .collect();
            let number: usize = l.label[1..].parse().unwrap_or(1);
            (
                l.label.clone(),
                pts,
                l.whirl == Whirl::Backward,
                Some(number - 1),
            )
        })
        .collect();
    let top = rpm.last().copied().unwrap_or(1.0);
    let mut orders: Vec<f64> = c.critical_speeds.iter().map(|s| s.order).collect();
    orders.sort_by(f64::total_cmp);
    orders.dedup();
    if orders.is_empty() {
        orders.push(1.0);
    }
    for n in orders {
        // n × speed, clipped at the band.
        let end = top.min(c.fmax_hz * 60.0 / n);
        data.push((
            format!("{n}x"),
            vec![(rpm[0], n * rpm[0] / 60.0), (end, n * end / 60.0)],
            true,
            None,
        ));
    }
    let series: Vec<(Series, Option<usize>)> = data
        .iter()
        .map(|(label, points, dashed, color)| {
            (
                Series {
                    label: label.clone(),
                    points,
                    dashed: *dashed,
                },
                *color,
            )
        })
        .collect();
    // Critical speeds a few rpm apart (forward and backward of a stiff-bearing mode) share
    // one label.
    let mut points: Vec<(f64, f64, String)> = Vec::new();
    for s in &c.critical_speeds {
        let label = format!("{} {:.0}", s.line, s.speed_rpm);
        match points.last_mut() {
            Some((x, y, l))
                if (s.speed_rpm - *x).abs() < 0.02 * top
                    && (s.frequency_hz - *y).abs() < 0.02 * c.fmax_hz =>
            {
                l.push_str(&format!(", {label}"))
            }
            _ => points.push((s.speed_rpm, s.frequency_hz, label)),
        }
    }
    for (_, _, l) in &mut points {
        l.push_str(" rpm");
    }
    points.extend(measured.iter().cloned());
    plot::lines_and_points(
        path,
        &format!(
            "{rotor}: Campbell diagram (forward solid, backward dashed, critical speeds circled)"
        ),
        "running speed (rpm; × π/30 for rad/s)",
        "whirl frequency (Hz)",
        &series,
        &points,
        c.fmax_hz,
    )
}

/// The stabilization diagram of a modal estimate over the sum of the FRFs' magnitudes, the
/// selected modes marked.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn stabilization(
    path: &Path,
    test: &crate::modal::TestFrfs,
    e: &crate::modal::ModalEstimate,
) -> Result<(), PlotError> {
    use crate::modal::Stability;
    let (f0, f1) = e.band_hz;
    let max_order = e.diagram.iter().map(|p| p.order).max().unwrap_or(1) as f64;
    let class = |s: Stability| -> Vec<(f64, f64)> {
        e.diagram
            .iter()
            .filter(|p| p.stability == s)
            .map(|p| (p.pole.frequency_hz, p.order as f64))
            .collect()
    };
    let sum: Vec<(f64, f64)> = test
        .frequencies_hz
        .iter()
        .enumerate()
        .filter(|(_, f)| **f >= f0 && **f <= f1)
        .map(|(k, f)| {
            (
                *f,
                test.frfs
                    .iter()
                    .map(|h| h[k].norm())
                    .sum::<f64>()
                    .max(1e-300)
                    .log10(),
            )
        })
        .collect();
    let (lo, hi) = sum
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let background: Vec<(f64, f64)> = sum
        .iter()
        .map(|(f, v)| (*f, max_order * (v - lo) / (hi - lo).max(1e-12)))
        .collect();
    let selected: Vec<f64> = e.modes.iter().map(|m| m.frequency_hz).collect();
    plot::stabilization(
        path,
        &format!("Stabilization diagram ({} modes selected)", e.modes.len()),
        &[
            ("new", 3, class(Stability::New)),
            ("frequency stable", 1, class(Stability::Frequency)),
            ("frequency and damping stable", 2, class(Stability::Stable)),
            (
                "frequency, damping and participation stable",
                4,
                class(Stability::Participation),
            ),
        ],
        &background,
        &selected,
        (f0, f1, max_order),
    )
}

pub use super::figures_frf::{frf, resynthesis};

/// A measured mode beside model shape `s`: the factor that puts the model's W in the
/// measured shape's units (1/√m_modal for mass-normalised shapes, else 1) and the measured
/// values at the points in those units (mass-normalised as they are, else the real parts
/// scaled by least squares onto the model at the points), signed to follow the model (the
/// global sign of a mode is free). Each point on its own body: a point on a sleeve follows
/// the sleeve's curve.
pub(crate) fn on_model(
    m: &crate::campaign::PointShape,
    s: &crate::model::ModeShape,
    measured: &crate::campaign::MeasuredShapes,
) -> (f64, Vec<f64>) {
    let at: Vec<f64> = measured
        .locations
        .iter()
        .map(|p| s.deflection_at(p).unwrap_or(0.0))
        .collect();
    let (scale, values): (f64, Vec<f64>) = match &m.mass_normalised {
        Some(phi) => (1.0 / s.modal_mass_kg.sqrt(), phi.clone()),
        None => {
            let re: Vec<f64> = m.shape.iter().map(|c| c[0]).collect();
            let mm: f64 = re.iter().map(|v| v * v).sum();
            let mw: f64 = re.iter().zip(&at).map(|(a, b)| a * b).sum();
            (1.0, re.iter().map(|v| v * mw / mm.max(1e-300)).collect())
        }
    };
    let dot: f64 = values.iter().zip(&at).map(|(a, b)| a * b * scale).sum();
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    (scale, values.iter().map(|v| sign * v).collect())
}

/// The measured shapes at the measuring points (dots, labelled with the point) over the paired
/// model shapes along shaft (solid) and sleeves (dashed), one panel per measured mode (Fig. 8
/// with the test points on it). Mass-normalised shapes are drawn as they are (model
/// W/√m_modal, 1/√kg); otherwise the measured real parts are scaled by least squares onto the
/// model at the points. `model_of[i]` is the model shape paired with measured mode i.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn measured_shapes(
    path: &Path,
    title: &str,
    model: &[crate::model::ModeShape],
    measured: &crate::campaign::MeasuredShapes,
    model_of: &[Option<usize>],
) -> Result<(), PlotError> {
    type Lines = Vec<(String, Vec<(f64, f64)>, bool)>;
    type Marks = Vec<(f64, f64, String)>;
    let mut data: Vec<(String, Lines, Marks)> = Vec::new();
    for (i, m) in measured.modes.iter().enumerate() {
        let Some(s) = model_of
            .get(i)
            .copied()
            .flatten()
            .and_then(|k| model.get(k))
        else {
            continue;
        };
        let (scale, signed) = on_model(m, s, measured);
        let mut lines: Lines = vec![(
            "model: shaft".into(),
            s.shaft.iter().map(|p| (p.x_m, p.w * scale)).collect(),
            false,
        )];
        for (n, pts) in &s.sleeves {
            let curve = pts.iter().map(|p| (p.x_m, p.w * scale)).collect();
            lines.push((format!("model: {n}"), curve, true));
        }
        let marks = measured
            .points
            .iter()
            .zip(&measured.positions_m)
            .zip(&signed)
            .map(|((p, x), v)| (*x, *v, p.clone()))
            .collect();
        let head = format!(
            "measured {:.2} Hz · model mode {}: {:.2} Hz",
            m.frequency_hz,
            model_of[i].map_or(0, |k| k + 1),
            s.frequency_hz
        );
        data.push((head, lines, marks));
    }
    let y_label = if measured.modes.iter().all(|m| m.mass_normalised.is_some()) {
        "mass-normalised W (1/√kg)"
    } else {
        "W (model: max |W| = 1; measured scaled onto it)"
    };
    let panels: Vec<plot::MarkedPanel> = data
        .iter()
        .map(|(name, lines, marks)| {
            let series = lines
                .iter()
                .map(|(l, p, d)| Series {
                    label: l.clone(),
                    points: p,
                    dashed: *d,
                })
                .collect();
            (name.clone(), series, marks.clone())
        })
        .collect();
    plot::panels_marked(path, title, ("x (m)", y_label), &panels)
}
