//! SVG figures on one axis and legend helper: every figure of the reports is a [`Figure`] of
//! stacked [`Frame`]s sharing the x axis, drawn by [`draw`]. The rules every figure follows:
//! the legend is a strip under the frames (never over the data); tick labels carry as many
//! decimals as their values need (no "60.0", no "-0.0") and stay inside the picture (a right
//! margin for the last one); a mode-number axis has integer ticks and markers without lines
//! joining modes; each frame's plotting area is written as `<rect class="plot-area">` and the
//! legend as `<g class="legend">`, so a browser check can test that they do not overlap.
//! plotters' SVG backend writes text as SVG text: no fonts are needed.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;

/// Errors from writing a plot.
/// Why a figure could not be made: the plotting library refused to draw it, or the file could
/// not be written (the operating system's cause kept, so that the command line can tell the
/// user's fault, a folder missing or not writable, from ours).
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The plotting library failed while drawing into memory.
    #[error("cannot draw the plot {path}: {message}")]
    Draw {
        /// The SVG file.
        path: String,
        /// What the plotting library said.
        message: String,
    },
    /// The drawn SVG could not be written.
    #[error("cannot write the plot {path}: {source}")]
    Write {
        /// The SVG file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

pub(crate) fn err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Writes a drawn SVG to `path`.
pub(crate) fn write_svg(path: &Path, svg: &str) -> Result<(), PlotError> {
    std::fs::write(path, svg).map_err(|source| PlotError::Write {
        path: path.display().to_string(),
        source,
    })
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];
const GREY: RGBColor = RGBColor(120, 120, 120);

fn color(c: Option<usize>) -> RGBColor {
    c.map_or(GREY, |i| COLORS[i % COLORS.len()])
}

/// One panel of a stacked figure: its title, its curves, and its labelled marker lines.
pub type Panel<'a> = (String, Vec<Series<'a>>, Vec<(f64, String)>);

/// One line of a plot, coloured by its place in the list.
pub struct Series<'a> {
    /// Legend text.
    pub label: String,
    /// The (x, y) points.
    pub points: &'a [(f64, f64)],
    /// Dashed instead of solid.
    pub dashed: bool,
}

/// A panel of [`panels_marked`]: its title, its lines and its labelled points (x, y, label).
pub type MarkedPanel<'a> = (String, Vec<Series<'a>>, Vec<(f64, f64, String)>);

/// A polyline of a frame (finite points only).
pub struct Curve<'a> {
    /// The (x, y) points.
    pub points: &'a [(f64, f64)],
    /// Palette index (`None`: grey).
    pub color: Option<usize>,
    /// Dashed instead of solid.
    pub dashed: bool,
}

/// How a legend entry is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyStyle {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// A filled dot.
    Dot,
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Key {
    /// Its text.
    pub label: String,
    /// Palette index (`None`: grey, or black for a dot).
    pub color: Option<usize>,
    /// Line or dot.
    pub style: KeyStyle,
}

/// A point cloud of a frame: its (x, y) points and palette index (`None`: grey).
pub type Cloud<'a> = (&'a [(f64, f64)], Option<usize>);

/// One panel of a [`Figure`].
#[derive(Default)]
pub struct Frame<'a> {
    /// Its caption (empty: none).
    pub title: String,
    /// The y axis' label, with its unit.
    pub y_label: String,
    /// The y range; `None`: the data's, padded (symmetric about 0 with `symmetric`).
    pub y_range: Option<(f64, f64)>,
    /// A y range symmetric about 0 (mode shapes).
    pub symmetric: bool,
    /// Its lines.
    pub curves: Vec<Curve<'a>>,
    /// Point clouds (palette index or grey), drawn as small dots.
    pub scatter: Vec<Cloud<'a>>,
    /// Labelled dots (x, y, label, palette index or black).
    pub dots: Vec<(f64, f64, String, Option<usize>)>,
    /// Vertical intervals (x, low, high, palette index): error bars.
    pub bars: Vec<(f64, f64, f64, Option<usize>)>,
    /// Vertical dashed lines at x, labelled at the top of the frame (empty label: none).
    pub markers: Vec<(f64, String)>,
}

/// A figure: frames stacked over one x axis, one legend under them.
pub struct Figure<'a> {
    /// The title over the frames.
    pub title: String,
    /// The x axis' label, with its unit.
    pub x_label: String,
    /// The x range; `None`: the data's.
    pub x_range: Option<(f64, f64)>,
    /// The x axis counts modes: integer ticks, the range padded by half a mode.
    pub x_modes: bool,
    /// The frames, top to bottom.
    pub frames: Vec<Frame<'a>>,
    /// The legend (empty: none).
    pub legend: Vec<Key>,
    /// Width of the picture, px (it scales with the page in the HTML report).
    pub width: u32,
    /// Height of each frame, px.
    pub frame_height: u32,
}

impl Default for Figure<'_> {
    fn default() -> Self {
        Figure {
            title: String::new(),
            x_label: String::new(),
            x_range: None,
            x_modes: false,
            frames: Vec::new(),
            legend: Vec::new(),
            width: 1000,
            frame_height: 300,
        }
    }
}

/// A tick label: as many decimals as the value needs at the axis' `span` (100, 2.5, 0.25),
/// zero written "0" (never "-0.0"), very large or small values in exponent form.
pub fn tick(v: f64, span: f64) -> String {
    let tol = span.abs().max(f64::MIN_POSITIVE) * 1e-6;
    if v.abs() <= tol {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.2e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = m.trim_end_matches('0').trim_end_matches('.');
        return format!("{m}e{e}");
    }
    for d in 0..=6 {
        let p = 10f64.powi(d);
        if ((v * p).round() / p - v).abs() <= tol {
            return format!("{v:.d$}", d = d as usize);
        }
    }
    format!("{v:.6}")
}

/// Estimated width of a label in px at `size` (sans-serif averages ~0.6 em per character).
fn text_width(s: &str, size: f64) -> f64 {
    0.6 * size * s.chars().count() as f64
}

const LEGEND_FONT: f64 = 13.0;
const LEGEND_ROW: u32 = 22;

/// The legend's rows: entries flowed left to right, wrapped at `width`.
fn legend_rows(keys: &[Key], width: u32) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut x = 0.0;
    for (i, k) in keys.iter().enumerate() {
        let w = 40.0 + text_width(&k.label, LEGEND_FONT);
        if rows.is_empty() || (x + w > f64::from(width) - 40.0 && x > 0.0) {
            rows.push(Vec::new());
            x = 0.0;
        }
        if let Some(r) = rows.last_mut() {
            r.push(i);
        }
        x += w;
    }
    rows
}

fn xml(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// The legend as an SVG group under the frames, from `top` px.
fn legend_svg(keys: &[Key], width: u32, top: u32) -> String {
    let mut g = format!(
        "<g class=\"legend\" font-family=\"sans-serif\" font-size=\"{LEGEND_FONT}\" fill=\"#222\">"
    );
    for (r, row) in legend_rows(keys, width).iter().enumerate() {
        let y = f64::from(top) + 14.0 + f64::from(LEGEND_ROW) * r as f64;
        let mut x = 30.0;
        for &i in row {
            let k = &keys[i];
            let c = hex(match (k.style, k.color) {
                (KeyStyle::Dot, None) => BLACK,
                _ => color(k.color),
            });
            g.push_str(&match k.style {
                KeyStyle::Dot => format!("<circle cx=\"{:.1}\" cy=\"{y:.1}\" r=\"4\" fill=\"{c}\"/>", x + 11.0),
                KeyStyle::Solid | KeyStyle::Dashed => format!(
                    "<line x1=\"{x:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{c}\" stroke-width=\"2\"{}/>",
                    x + 22.0,
                    if k.style == KeyStyle::Dashed { " stroke-dasharray=\"6 4\"" } else { "" }
                ),
            });
            g.push_str(&format!(
                "<text x=\"{:.1}\" y=\"{y:.1}\" dy=\"0.35em\">{}</text>",
                x + 28.0,
                xml(&k.label)
            ));
            x += 40.0 + text_width(&k.label, LEGEND_FONT);
        }
    }
    g + "</g>"
}

/// The finite extent of a frame's data (x range, y range).
fn extent(f: &Frame) -> ((f64, f64), (f64, f64)) {
    let mut e = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    let mut add = |x: f64, y: f64| {
        if x.is_finite() && y.is_finite() {
            e = (e.0.min(x), e.1.max(x), e.2.min(y), e.3.max(y));
        }
    };
    f.curves
        .iter()
        .flat_map(|c| c.points)
        .for_each(|p| add(p.0, p.1));
    f.scatter
        .iter()
        .flat_map(|s| s.0.iter())
        .for_each(|p| add(p.0, p.1));
    f.dots.iter().for_each(|d| add(d.0, d.1));
    f.bars.iter().for_each(|b| {
        add(b.0, b.1);
        add(b.0, b.2)
    });
    ((e.0, e.1), (e.2, e.3))
}

/// A range widened where it is empty or flat.
fn sane((lo, hi): (f64, f64)) -> (f64, f64) {
    if lo < hi {
        (lo, hi)
    } else if lo.is_finite() {
        (lo - 1.0, lo + 1.0)
    } else {
        (0.0, 1.0)
    }
}

/// The x range of a figure: given, or the data's; half a mode either side on a mode axis.
pub(crate) fn x_range(fig: &Figure) -> (f64, f64) {
    let data = fig
        .frames
        .iter()
        .map(|f| extent(f).0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, b| {
            (a.0.min(b.0), a.1.max(b.1))
        });
    let (lo, hi) = sane(fig.x_range.unwrap_or(data));
    if fig.x_modes {
        (lo.round() - 0.5, hi.round() + 0.5)
    } else {
        (lo, hi)
    }
}

/// The y range of a frame: given, else the data's padded (room above for marker labels).
fn y_range(f: &Frame) -> (f64, f64) {
    if let Some(r) = f.y_range {
        return sane(r);
    }
    let (lo, hi) = sane(extent(f).1);
    if f.symmetric {
        let m = lo.abs().max(hi.abs()).max(1e-12) * 1.2;
        return (-m, m);
    }
    let pad = 0.06 * (hi - lo);
    let top = if f.markers.iter().any(|m| !m.1.is_empty()) {
        3.0
    } else {
        1.0
    };
    (lo - pad, hi + top * pad)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws `fig` into `path`.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn draw(path: &Path, fig: &Figure) -> Result<(), PlotError> {
    let n = fig.frames.len().max(1) as u32;
    let title_h = if fig.title.is_empty() { 0 } else { 34 };
    let plot_h = title_h + fig.frame_height * n;
    let legend_h = match legend_rows(&fig.legend, fig.width).len() as u32 {
        0 => 0,
        r => 10 + LEGEND_ROW * r,
    };
    let mut svg = String::new();
    let mut areas = Vec::new();
    {
        let backend = SVGBackend::with_string(&mut svg, (fig.width, plot_h + legend_h));
        let root = backend.into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(path, e))?;
        let (top, _) = root.split_vertically(plot_h);
        let top = if fig.title.is_empty() {
            top
        } else {
            top.titled(&fig.title, ("sans-serif", 19))
                .map_err(|e| err(path, e))?
        };
        let xr = x_range(fig);
        for (area, frame) in top.split_evenly((n as usize, 1)).iter().zip(&fig.frames) {
            let last = std::ptr::eq(frame, fig.frames.last().unwrap_or(frame));
            areas.push(draw_frame(area, fig, frame, xr, last, path)?);
        }
        root.present().map_err(|e| err(path, e))?;
    }
    let mut overlay = String::new();
    for (x, y) in areas {
        overlay.push_str(&format!(
            "<rect class=\"plot-area\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"none\"/>",
            x.start, y.start, x.end - x.start, y.end - y.start
        ));
    }
    if !fig.legend.is_empty() {
        overlay.push_str(&legend_svg(&fig.legend, fig.width, plot_h));
    }
    let at = svg.rfind("</svg>").unwrap_or(svg.len());
    svg.insert_str(at, &overlay);
    write_svg(path, &svg)
}

type PixelRange = (std::ops::Range<i32>, std::ops::Range<i32>);

/// One frame: axes, curves, points, bars, markers; its plotting area in px.
fn draw_frame(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    fig: &Figure,
    f: &Frame,
    (x0, x1): (f64, f64),
    last: bool,
    path: &Path,
) -> Result<PixelRange, PlotError> {
    let (y0, y1) = y_range(f);
    let mut b = ChartBuilder::on(area);
    if !f.title.is_empty() {
        b.caption(&f.title, ("sans-serif", 14));
    }
    let mut chart = b
        .margin(8)
        .margin_right(32)
        .x_label_area_size(if last { 42 } else { 24 })
        .y_label_area_size(66)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(path, e))?;
    let (xs, ys) = (x1 - x0, y1 - y0);
    let modes = fig.x_modes;
    let fx = move |v: &f64| {
        if !modes {
            tick(*v, xs)
        } else if (v - v.round()).abs() < 1e-6 {
            format!("{v:.0}")
        } else {
            String::new()
        }
    };
    let fy = move |v: &f64| tick(*v, ys);
    let x_ticks = if modes {
        (xs.round() as usize + 1).max(2)
    } else {
        10
    };
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(x_ticks)
        .y_labels(if fig.frame_height < 260 { 5 } else { 7 })
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .y_desc(&f.y_label)
        .label_style(("sans-serif", 12))
        .light_line_style(WHITE.mix(0.0));
    if last {
        mesh.x_desc(&fig.x_label);
    }
    mesh.draw().map_err(|e| err(path, e))?;
    draw_markers(&mut chart, &f.markers, (y0, y1), path)?;
    for c in &f.curves {
        let style = ShapeStyle {
            color: color(c.color).to_rgba(),
            filled: false,
            stroke_width: if c.color.is_none() { 1 } else { 2 },
        };
        // A non-finite point breaks the line (a phase wrap, a gap); points beyond the x range
        // are left out rather than drawn onto its edge.
        for run in c
            .points
            .split(|p| !(p.0.is_finite() && p.1.is_finite() && p.0 >= x0 && p.0 <= x1))
        {
            let pts = run.iter().copied();
            if c.dashed {
                chart.draw_series(DashedLineSeries::new(pts, 6, 4, style))
            } else {
                chart.draw_series(LineSeries::new(pts, style))
            }
            .map_err(|e| err(path, e))?;
        }
    }
    draw_points(&mut chart, f, ys, path)?;
    Ok(chart.plotting_area().get_pixel_range())
}

/// A frame's point clouds, bars and labelled dots (each label above a dot at or above 0,
/// below one under it).
fn draw_points(chart: &mut Chart, f: &Frame, ys: f64, path: &Path) -> Result<(), PlotError> {
    for (pts, c) in &f.scatter {
        let c = color(*c);
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
            .map_err(|e| err(path, e))?;
    }
    for &(x, lo, hi, c) in &f.bars {
        let c = color(c);
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x, lo), (x, hi)],
                c.stroke_width(2),
            )))
            .map_err(|e| err(path, e))?;
    }
    for (x, y, label, c) in &f.dots {
        let c = c.map_or(BLACK, |i| COLORS[i % COLORS.len()]);
        chart
            .draw_series(std::iter::once(Circle::new((*x, *y), 5, c.filled())))
            .map_err(|e| err(path, e))?;
        if !label.is_empty() {
            let dy = if *y >= 0.0 { -0.07 } else { 0.11 } * ys;
            chart
                .draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (*x, *y - dy),
                    ("sans-serif", 12),
                )))
                .map_err(|e| err(path, e))?;
        }
    }
    Ok(())
}

/// Dashed vertical lines at the markers' x, their labels at the frame's top, moved to a
/// second or third row where they would run into their left neighbour.
fn draw_markers(
    chart: &mut Chart,
    markers: &[(f64, String)],
    (y0, y1): (f64, f64),
    path: &Path,
) -> Result<(), PlotError> {
    let (px, py) = chart.plotting_area().get_pixel_range();
    let (x0, x1) = {
        let r = chart.x_range();
        (r.start, r.end)
    };
    let per_px = (x1 - x0) / f64::from((px.end - px.start).max(1));
    let row_h = (y1 - y0) * 13.0 / f64::from((py.end - py.start).max(1));
    let mut ends = [f64::NEG_INFINITY; 3];
    let mut sorted: Vec<&(f64, String)> = markers.iter().collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (x, label) in sorted {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(*x, y0), (*x, y1)],
                4,
                4,
                BLACK.mix(0.35).stroke_width(1),
            ))
            .map_err(|e| err(path, e))?;
        if label.is_empty() {
            continue;
        }
        let w = text_width(label, 11.0) * per_px;
        let row = (0..3).find(|&r| ends[r] < *x - 2.0 * per_px).unwrap_or(2);
        ends[row] = x + w + 4.0 * per_px;
        let y = y1 - row_h * (0.3 + 1.1 * row as f64);
        chart
            .draw_series(std::iter::once(Text::new(
                label.clone(),
                (*x + 2.0 * per_px, y),
                ("sans-serif", 11),
            )))
            .map_err(|e| err(path, e))?;
    }
    Ok(())
}

pub use super::plot_kinds::{
    lines, lines_and_points, modes, panels, panels_marked, stabilization, stacked, ModeSeries,
    PoleClass,
};
pub use super::plot_matrix::matrix;
