//! SVG plots (plotters' SVG backend: text is written as SVG text, no fonts are needed).

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// Errors from writing a plot.
#[derive(Debug, thiserror::Error)]
#[error("cannot write the plot {path}: {message}")]
pub struct PlotError {
    /// The SVG file.
    pub path: String,
    /// What the plotting library said.
    pub message: String,
}

fn err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// One panel of a stacked figure: its title, its curves, and its labelled marker lines.
pub type Panel<'a> = (String, Vec<Series<'a>>, Vec<(f64, String)>);

/// One line of a plot.
pub struct Series<'a> {
    /// Legend text.
    pub label: String,
    /// The (x, y) points.
    pub points: &'a [(f64, f64)],
    /// Dashed instead of solid.
    pub dashed: bool,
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
        .map(|(name, series)| {
            let copy = series
                .iter()
                .map(|s| Series {
                    label: s.label.clone(),
                    points: s.points,
                    dashed: s.dashed,
                })
                .collect();
            (name.clone(), copy, Vec::new())
        })
        .collect();
    panels_marked(path, title, x_label, &marked)
}

/// A panel of [`panels_marked`]: its title, its lines and its labelled points (x, y, label).
pub type MarkedPanel<'a> = (String, Vec<Series<'a>>, Vec<(f64, f64, String)>);

/// As [`panels`], each panel with labelled points over its lines (measured values at the
/// measuring points over a model's curve).
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn panels_marked(
    path: &Path,
    title: &str,
    x_label: &str,
    panels: &[MarkedPanel],
) -> Result<(), PlotError> {
    let height = 60 + 170 * panels.len().max(1) as u32;
    let root = SVGBackend::new(path, (900, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 20))
        .map_err(|e| err(path, e))?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, ss, marks) in panels {
        for s in ss {
            for &(x, _) in s.points {
                xmin = xmin.min(x);
                xmax = xmax.max(x);
            }
        }
        for &(x, _, _) in marks {
            xmin = xmin.min(x);
            xmax = xmax.max(x);
        }
    }
    if !(xmin < xmax) {
        xmin = 0.0;
        xmax = 1.0;
    }
    for (area, (name, series, marks)) in areas.iter().zip(panels) {
        let ymax = series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1.abs()))
            .chain(marks.iter().map(|m| m.1.abs()))
            .fold(0.0f64, f64::max)
            .max(1e-12)
            * 1.15;
        let mut chart = ChartBuilder::on(area)
            .caption(name, ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(xmin..xmax, -ymax..ymax)
            .map_err(|e| err(path, e))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| err(path, e))?;
        draw_lines(&mut chart, series, 2, SeriesLabelPosition::UpperRight, path)?;
        for (x, y, label) in marks {
            chart
                .draw_series(std::iter::once(Circle::new((*x, *y), 5, BLACK.filled())))
                .map_err(|e| err(path, e))?;
            chart
                .draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (*x, *y + 0.08 * ymax),
                    ("sans-serif", 12),
                )))
                .map_err(|e| err(path, e))?;
        }
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(())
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
    let root = SVGBackend::new(path, (1000, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let (xmin, xmax, ymin, ymax) = data_range(series);
    let pad = 0.05 * (ymax - ymin);
    let mut chart = axes(
        &root,
        (title, 20),
        (x_label, y_label),
        (xmin, xmax),
        (ymin - pad, ymax + pad),
        path,
    )?;
    draw_markers(
        &mut chart,
        markers,
        (ymin - pad, ymax + pad),
        ymax + 0.5 * pad,
        BLACK.mix(0.35),
        12,
        path,
    )?;
    draw_lines(&mut chart, series, 2, SeriesLabelPosition::LowerRight, path)?;
    root.present().map_err(|e| err(path, e))?;
    Ok(())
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
    let root = SVGBackend::new(path, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let only: Vec<Series> = series
        .iter()
        .map(|(s, _)| Series {
            label: s.label.clone(),
            points: s.points,
            dashed: s.dashed,
        })
        .collect();
    let colors: Vec<Option<usize>> = series.iter().map(|(_, c)| *c).collect();
    let (xmin, xmax, _, _) = data_range(&only);
    let mut chart = axes(
        &root,
        (title, 18),
        (x_label, y_label),
        (xmin, xmax),
        (0.0, y_max),
        path,
    )?;
    draw_colored_lines(
        &mut chart,
        &only,
        &colors,
        2,
        SeriesLabelPosition::UpperLeft,
        path,
    )?;
    for (x, y, label) in points {
        chart
            .draw_series(std::iter::once(Circle::new(
                (*x, *y),
                5,
                BLACK.stroke_width(2),
            )))
            .map_err(|e| err(path, e))?;
        chart
            .draw_series(std::iter::once(Text::new(
                label.clone(),
                (*x, *y + 0.025 * y_max),
                ("sans-serif", 11),
            )))
            .map_err(|e| err(path, e))?;
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(())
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
    let height = 60 + 230 * panels.len().max(1) as u32;
    let root = SVGBackend::new(path, (1000, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 20))
        .map_err(|e| err(path, e))?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (area, (name, series, markers)) in areas.iter().zip(panels) {
        let (xmin, xmax, ymin, ymax) = data_range(series);
        let pad = 0.08 * (ymax - ymin);
        let mut chart = ChartBuilder::on(area)
            .caption(name, ("sans-serif", 14))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(55)
            .build_cartesian_2d(xmin..xmax, (ymin - pad)..(ymax + 2.0 * pad))
            .map_err(|e| err(path, e))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| err(path, e))?;
        draw_markers(
            &mut chart,
            markers,
            (ymin - pad, ymax + pad),
            ymax + 1.6 * pad,
            RGBColor(214, 39, 40).mix(0.6),
            11,
            path,
        )?;
        draw_lines(&mut chart, series, 1, SeriesLabelPosition::UpperRight, path)?;
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(())
}

/// The finite extent of the series, widened where it is empty or flat.
fn data_range(series: &[Series]) -> (f64, f64, f64, f64) {
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in series.iter().flat_map(|s| s.points.iter()) {
        if x.is_finite() && y.is_finite() {
            xmin = xmin.min(x);
            xmax = xmax.max(x);
            ymin = ymin.min(y);
            ymax = ymax.max(y);
        }
    }
    if !(xmin < xmax) {
        (xmin, xmax) = (0.0, 1.0);
    }
    if !(ymin < ymax) {
        (ymin, ymax) = (ymin.min(0.0) - 1.0, ymax.max(0.0) + 1.0);
    }
    (xmin, xmax, ymin, ymax)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A titled chart with labelled axes over the given ranges.
fn axes<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    (title, size): (&str, u32),
    (x_label, y_label): (&str, &str),
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    path: &Path,
) -> Result<Chart<'a, 'b>, PlotError> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", size))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(path, e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| err(path, e))?;
    Ok(chart)
}

/// Draws the series (finite points only, dashed where asked) in the palette, with a legend.
fn draw_lines<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    series: &[Series],
    width: u32,
    legend: SeriesLabelPosition,
    path: &Path,
) -> Result<(), PlotError> {
    let colors: Vec<Option<usize>> = (0..series.len()).map(Some).collect();
    draw_colored_lines(chart, series, &colors, width, legend, path)
}

/// As `draw_lines`, with each series' palette index given (`None`: grey).
fn draw_colored_lines<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    series: &[Series],
    colors: &[Option<usize>],
    width: u32,
    legend: SeriesLabelPosition,
    path: &Path,
) -> Result<(), PlotError> {
    for (s, color) in series.iter().zip(colors) {
        let c = color.map_or(RGBColor(120, 120, 120), |i| COLORS[i % COLORS.len()]);
        let style = ShapeStyle {
            color: c.to_rgba(),
            filled: false,
            stroke_width: width,
        };
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let anno = if s.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                .map_err(|e| err(path, e))?
        } else {
            chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(|e| err(path, e))?
        };
        anno.label(s.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(legend)
        .draw()
        .map_err(|e| err(path, e))?;
    Ok(())
}

/// Dashed vertical lines at the markers' x over `span`, each labelled at `label_y`.
fn draw_markers<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    markers: &[(f64, String)],
    span: (f64, f64),
    label_y: f64,
    color: RGBAColor,
    font: u32,
    path: &Path,
) -> Result<(), PlotError> {
    for (x, label) in markers {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(*x, span.0), (*x, span.1)],
                4,
                4,
                color.stroke_width(1),
            ))
            .map_err(|e| err(path, e))?;
        chart
            .draw_series(std::iter::once(Text::new(
                label.clone(),
                (*x, label_y),
                ("sans-serif", font),
            )))
            .map_err(|e| err(path, e))?;
    }
    Ok(())
}

/// One class of poles in a stabilization diagram: its legend, palette index and (frequency,
/// order) points.
pub type PoleClass<'a> = (&'a str, usize, Vec<(f64, f64)>);

/// A stabilization diagram: for each class (label, colour index, points (frequency, order)),
/// its markers; a background curve (frequency, value scaled to the order axis); selected
/// frequencies as vertical lines.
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
    let root = SVGBackend::new(path, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let mut chart = axes(
        &root,
        (title, 20),
        ("frequency (Hz)", "model order"),
        (f0, f1),
        (0.0, max_order * 1.05),
        path,
    )?;
    chart
        .draw_series(LineSeries::new(
            background.iter().copied(),
            RGBColor(160, 160, 160).stroke_width(1),
        ))
        .map_err(|e| err(path, e))?
        .label("Σ|H| (log, scaled)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RGBColor(160, 160, 160)));
    for &f in selected {
        chart
            .draw_series(LineSeries::new(
                vec![(f, 0.0), (f, max_order * 1.05)],
                BLACK.mix(0.4).stroke_width(1),
            ))
            .map_err(|e| err(path, e))?;
    }
    for (label, color, points) in classes {
        let c = COLORS[*color % COLORS.len()];
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y), 3, c.filled())),
            )
            .map_err(|e| err(path, e))?
            .label(*label)
            .legend(move |(x, y)| Circle::new((x + 8, y), 3, c.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .draw()
        .map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))?;
    Ok(())
}

/// A matrix of values in [0, 1] as shaded cells with the value written in each (a MAC
/// matrix): rows top to bottom, columns left to right.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn matrix(
    path: &Path,
    title: &str,
    (row_title, rows): (&str, &[String]),
    (column_title, columns): (&str, &[String]),
    values: &[Vec<f64>],
) -> Result<(), PlotError> {
    let cell = 70u32;
    let (w, h) = (
        170 + cell * columns.len().max(1) as u32,
        110 + cell * rows.len().max(1) as u32,
    );
    let root = SVGBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    root.draw(&Text::new(title.to_string(), (10, 10), ("sans-serif", 18)))
        .map_err(|e| err(path, e))?;
    root.draw(&Text::new(
        column_title.to_string(),
        (160, 40),
        ("sans-serif", 13),
    ))
    .map_err(|e| err(path, e))?;
    root.draw(&Text::new(
        row_title.to_string(),
        (10, 40),
        ("sans-serif", 13),
    ))
    .map_err(|e| err(path, e))?;
    let (x0, y0) = (160i32, 80i32);
    for (j, c) in columns.iter().enumerate() {
        let x = x0 + (j as i32) * cell as i32;
        root.draw(&Text::new(c.clone(), (x + 4, y0 - 18), ("sans-serif", 11)))
            .map_err(|e| err(path, e))?;
    }
    for (i, r) in rows.iter().enumerate() {
        let y = y0 + (i as i32) * cell as i32;
        root.draw(&Text::new(
            r.clone(),
            (10, y + cell as i32 / 2 - 6),
            ("sans-serif", 11),
        ))
        .map_err(|e| err(path, e))?;
        for (j, v) in values
            .get(i)
            .map_or(&[][..], |v| v.as_slice())
            .iter()
            .enumerate()
        {
            let x = x0 + (j as i32) * cell as i32;
            let shade = (255.0 * (1.0 - v.clamp(0.0, 1.0))) as u8;
            let fill = RGBColor(shade, shade, 255);
            root.draw(&Rectangle::new(
                [(x, y), (x + cell as i32, y + cell as i32)],
                fill.filled(),
            ))
            .map_err(|e| err(path, e))?;
            root.draw(&Rectangle::new(
                [(x, y), (x + cell as i32, y + cell as i32)],
                BLACK.stroke_width(1),
            ))
            .map_err(|e| err(path, e))?;
            let ink = if *v > 0.6 { WHITE } else { BLACK };
            root.draw(&Text::new(
                format!("{v:.2}"),
                (x + cell as i32 / 2 - 14, y + cell as i32 / 2 - 7),
                ("sans-serif", 14).into_font().color(&ink),
            ))
            .map_err(|e| err(path, e))?;
        }
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(())
}
