//! The figure kinds of the reports, each a [`Figure`] of the one helper in [`super::plot`]:
//! lines, stacked panels, mode shapes with measured points, values against the mode number,
//! the stabilization diagram, the Campbell diagram.

use super::plot::{
    draw, x_range, Curve, Figure, Frame, Key, KeyStyle, MarkedPanel, Panel, PlotError, Series,
};
use std::path::Path;

/// The legend of lines coloured by their place in `series`.
fn keys_of(series: &[Series]) -> Vec<Key> {
    series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.label.is_empty())
        .map(|(i, s)| Key {
            label: s.label.clone(),
            color: Some(i),
            style: if s.dashed {
                KeyStyle::Dashed
            } else {
                KeyStyle::Solid
            },
        })
        .collect()
}

fn curves<'a>(series: &[Series<'a>]) -> Vec<Curve<'a>> {
    series
        .iter()
        .enumerate()
        .map(|(i, s)| Curve {
            points: s.points,
            color: Some(i),
            dashed: s.dashed,
        })
        .collect()
}

/// A stack of panels sharing the x axis, each with its own lines (Fig. 8 style mode shapes).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn panels(
    path: &Path,
    title: &str,
    x_label: &str,
    panels: &[(String, Vec<Series>)],
) -> Result<(), PlotError> {
    let marked: Vec<MarkedPanel> = panels
        .iter()
        .map(|(n, ss)| {
            let copy = ss.iter().map(|s| Series {
                label: s.label.clone(),
                points: s.points,
                dashed: s.dashed,
            });
            (n.clone(), copy.collect(), Vec::new())
        })
        .collect();
    panels_marked(path, title, (x_label, "W (normalised)"), &marked)
}

/// As [`panels`], each panel with labelled points over its lines (measured values at the
/// measuring points over a model's curve); one legend for all panels (the first's lines, the
/// points as a dot), the x range padded so that end points show whole.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn panels_marked(
    path: &Path,
    title: &str,
    (x_label, y_label): (&str, &str),
    panels: &[MarkedPanel],
) -> Result<(), PlotError> {
    let frames: Vec<Frame> = panels
        .iter()
        .map(|(name, series, marks)| Frame {
            title: name.clone(),
            y_label: y_label.into(),
            symmetric: true,
            curves: curves(series),
            dots: marks
                .iter()
                .map(|(x, y, l)| (*x, *y, l.clone(), None))
                .collect(),
            ..Frame::default()
        })
        .collect();
    let mut legend = panels.first().map_or(Vec::new(), |p| keys_of(&p.1));
    if panels.iter().any(|p| !p.2.is_empty()) {
        legend.push(Key {
            label: "measured at the points".into(),
            color: None,
            style: KeyStyle::Dot,
        });
    }
    let mut fig = Figure {
        title: title.into(),
        x_label: x_label.into(),
        frames,
        legend,
        frame_height: 210,
        ..Figure::default()
    };
    let (lo, hi) = x_range(&fig);
    fig.x_range = Some((lo - 0.03 * (hi - lo), hi + 0.03 * (hi - lo)));
    draw(path, &fig)
}

/// One panel of lines with optional vertical markers (natural frequencies, peaks).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    markers: &[(f64, String)],
) -> Result<(), PlotError> {
    let frame = Frame {
        y_label: y_label.into(),
        curves: curves(series),
        markers: markers.to_vec(),
        ..Frame::default()
    };
    draw(
        path,
        &Figure {
            title: title.into(),
            x_label: x_label.into(),
            frames: vec![frame],
            legend: keys_of(series),
            frame_height: 460,
            ..Figure::default()
        },
    )
}

/// One series of [`modes`]: (mode number, value, half-width of its interval).
pub struct ModeSeries<'a> {
    /// Legend text.
    pub label: String,
    /// (mode, value, interval half-width or none).
    pub points: &'a [(usize, f64, Option<f64>)],
}

/// Values against the mode number: an integer axis, each series' values as dots (a little
/// apart side by side, never joined by lines), their intervals as bars.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn modes(
    path: &Path,
    title: &str,
    (x_label, y_label): (&str, &str),
    series: &[ModeSeries],
) -> Result<(), PlotError> {
    let n = series.len().max(1) as f64;
    let mut pts: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut bars = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let dx = 0.12 * (k as f64 - 0.5 * (n - 1.0));
        pts.push(s.points.iter().map(|p| (p.0 as f64 + dx, p.1)).collect());
        bars.extend(
            s.points
                .iter()
                .filter_map(|p| p.2.map(|u| (p.0 as f64 + dx, p.1 - u, p.1 + u, Some(k)))),
        );
    }
    let first = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .min()
        .unwrap_or(1);
    let last = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .max()
        .unwrap_or(1);
    let mut frame = Frame {
        y_label: y_label.into(),
        bars,
        ..Frame::default()
    };
    for (k, p) in pts.iter().enumerate() {
        frame.scatter.push((p.as_slice(), Some(k)));
    }
    let legend = series
        .iter()
        .enumerate()
        .map(|(k, s)| Key {
            label: s.label.clone(),
            color: Some(k),
            style: KeyStyle::Dot,
        })
        .collect();
    let fig = Figure {
        title: title.into(),
        x_label: x_label.into(),
        x_range: Some((first as f64, last as f64)),
        x_modes: true,
        frames: vec![frame],
        legend,
        frame_height: 420,
        ..Figure::default()
    };
    draw(path, &fig)
}

/// Lines with given palette indices (`None`: grey) and labelled points, the y axis from 0 to
/// `y_max` (a Campbell diagram: whirl lines, order lines, critical speeds).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn lines_and_points(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(Series, Option<usize>)],
    points: &[(f64, f64, String)],
    y_max: f64,
) -> Result<(), PlotError> {
    let frame = Frame {
        y_label: y_label.into(),
        y_range: Some((0.0, y_max)),
        curves: series
            .iter()
            .map(|(s, c)| Curve {
                points: s.points,
                color: *c,
                dashed: s.dashed,
            })
            .collect(),
        dots: points
            .iter()
            .map(|(x, y, l)| (*x, *y, l.clone(), None))
            .collect(),
        ..Frame::default()
    };
    let legend = series
        .iter()
        .map(|(s, c)| Key {
            label: s.label.clone(),
            color: *c,
            style: if s.dashed {
                KeyStyle::Dashed
            } else {
                KeyStyle::Solid
            },
        })
        .collect();
    draw(
        path,
        &Figure {
            title: title.into(),
            x_label: x_label.into(),
            frames: vec![frame],
            legend,
            frame_height: 500,
            ..Figure::default()
        },
    )
}

/// Panels stacked vertically, each with its own y range (e.g. log magnitude per recording),
/// with vertical markers per panel.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn stacked(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    panels: &[Panel],
) -> Result<(), PlotError> {
    let frames = panels
        .iter()
        .map(|(name, series, markers)| Frame {
            title: name.clone(),
            y_label: y_label.into(),
            curves: curves(series),
            markers: markers.clone(),
            ..Frame::default()
        })
        .collect();
    let legend = panels.first().map_or(Vec::new(), |p| keys_of(&p.1));
    draw(
        path,
        &Figure {
            title: title.into(),
            x_label: x_label.into(),
            frames,
            legend,
            frame_height: 230,
            ..Figure::default()
        },
    )
}

/// One class of poles in a stabilization diagram: its legend, palette index and (frequency,
/// order) points.
pub type PoleClass<'a> = (&'a str, usize, Vec<(f64, f64)>);

/// A stabilization diagram: for each class (label, colour index, points (frequency, order)),
/// its markers; a background curve (frequency, value scaled to the order axis); selected
/// frequencies as vertical lines. Classes without poles are left out of the legend.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn stabilization(
    path: &Path,
    title: &str,
    classes: &[PoleClass],
    background: &[(f64, f64)],
    selected: &[f64],
    (f0, f1, max_order): (f64, f64, f64),
) -> Result<(), PlotError> {
    let mut frame = Frame {
        y_label: "model order".into(),
        y_range: Some((0.0, max_order * 1.05)),
        curves: vec![Curve {
            points: background,
            color: None,
            dashed: false,
        }],
        markers: selected.iter().map(|f| (*f, String::new())).collect(),
        ..Frame::default()
    };
    let mut legend = vec![Key {
        label: "Σ|H| (log, scaled to the order axis)".into(),
        color: None,
        style: KeyStyle::Solid,
    }];
    for (label, c, points) in classes.iter().filter(|c| !c.2.is_empty()) {
        frame.scatter.push((points.as_slice(), Some(*c)));
        legend.push(Key {
            label: (*label).into(),
            color: Some(*c),
            style: KeyStyle::Dot,
        });
    }
    legend.push(Key {
        label: "selected modes (dashed lines)".into(),
        color: None,
        style: KeyStyle::Dashed,
    });
    let fig = Figure {
        title: title.into(),
        x_label: "frequency (Hz)".into(),
        x_range: Some((f0, f1)),
        frames: vec![frame],
        legend,
        frame_height: 500,
        ..Figure::default()
    };
    draw(path, &fig)
}
