//! The FRF figure of a modal estimate: magnitude (dB with its reference), phase and
//! coherence panels, measured solid and resynthesised dashed.

use super::figures::file_name;
use super::plot::{self, PlotError};
use std::path::Path;

/// The measured FRFs (solid) and those resynthesised from the estimated modes (dashed):
/// magnitude in dB re 1 `unit` (e.g. "(m/s^2)/N") over the fitted band, the phase, and the
/// coherence where the test has one; each FRF's fit error in its legend, the modes marked.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn frf(
    path: &Path,
    test: &crate::modal::TestFrfs,
    e: &crate::modal::ModalEstimate,
    unit: &str,
) -> Result<(), PlotError> {
    let (f0, f1) = e.band_hz;
    let band: Vec<usize> = (0..test.frequencies_hz.len())
        .filter(|&k| test.frequencies_hz[k] >= f0 && test.frequencies_hz[k] <= f1)
        .collect();
    let db = |v: num_complex::Complex64| 20.0 * v.norm().max(1e-300).log10();
    let deg = |v: num_complex::Complex64| v.arg().to_degrees();
    let mut curves: Vec<FrfCurves> = Vec::new();
    let mut legend = Vec::new();
    for (k, h) in test.frfs.iter().enumerate() {
        let at = |g: &dyn Fn(usize) -> f64| {
            band.iter()
                .map(|&i| (test.frequencies_hz[i], g(i)))
                .collect::<Pts>()
        };
        let model = |i: usize| h[i] - e.misfit[k][i];
        let coh = test
            .coherence
            .get(k)
            .and_then(|c| c.as_ref())
            .map(|c| at(&|i| c[i]));
        let phase = |g: &dyn Fn(usize) -> f64| unwrap_breaks(at(g));
        curves.push((
            at(&|i| db(h[i])),
            at(&|i| db(model(i))),
            phase(&|i| deg(h[i])),
            phase(&|i| deg(model(i))),
            coh,
        ));
        let err = e.fit.get(k).map_or(f64::NAN, |x| x.error_pct);
        legend.push(plot::Key {
            label: format!(
                "{} {} ({err:.2} % error)",
                file_name(&test.labels[k].0),
                test.labels[k].1
            ),
            color: Some(k),
            style: plot::KeyStyle::Solid,
        });
    }
    legend.push(plot::Key {
        label: "resynthesis from the modes (dashed)".into(),
        color: None,
        style: plot::KeyStyle::Dashed,
    });
    let markers: Vec<(f64, String)> = e
        .modes
        .iter()
        .map(|m| (m.frequency_hz, format!("{:.1}", m.frequency_hz)))
        .collect();
    let frames = frames(&curves, &markers, unit);
    plot::draw(
        path,
        &plot::Figure {
            title: "Measured FRFs and their resynthesis from the estimated modes".into(),
            x_label: "frequency (Hz)".into(),
            x_range: Some((f0, f1)),
            frames,
            legend,
            frame_height: 250,
            ..plot::Figure::default()
        },
    )
}

/// Per FRF: measured and model magnitude (dB), measured and model phase (°), coherence.
type FrfCurves = (Pts, Pts, Pts, Pts, Option<Pts>);
type Pts = Vec<(f64, f64)>;

/// The magnitude, phase and (where there is one) coherence frames.
fn frames<'a>(
    curves: &'a [FrfCurves],
    markers: &[(f64, String)],
    unit: &str,
) -> Vec<plot::Frame<'a>> {
    let mut frames = vec![
        plot::Frame {
            title: "magnitude".into(),
            y_label: format!("|H| (dB re 1 {unit})"),
            curves: curves
                .iter()
                .enumerate()
                .flat_map(|(k, c)| pair(&c.0, &c.1, k))
                .collect(),
            markers: markers.to_vec(),
            ..plot::Frame::default()
        },
        plot::Frame {
            title: "phase".into(),
            y_label: "phase (°)".into(),
            y_range: Some((-180.0, 180.0)),
            curves: curves
                .iter()
                .enumerate()
                .flat_map(|(k, c)| pair(&c.2, &c.3, k))
                .collect(),
            markers: markers.iter().map(|m| (m.0, String::new())).collect(),
            ..plot::Frame::default()
        },
    ];
    if curves.iter().any(|c| c.4.is_some()) {
        frames.push(plot::Frame {
            title: "coherence".into(),
            y_label: "γ²".into(),
            y_range: Some((0.0, 1.05)),
            curves: curves
                .iter()
                .enumerate()
                .filter_map(|(k, c)| {
                    c.4.as_ref().map(|p| plot::Curve {
                        points: p,
                        color: Some(k),
                        dashed: false,
                    })
                })
                .collect(),
            markers: markers.iter().map(|m| (m.0, String::new())).collect(),
            ..plot::Frame::default()
        });
    }
    frames
}

/// A phase curve (degrees) with a break (NaN point) wherever it wraps past ±180°, so that
/// no vertical line joins the two ends of a wrap.
fn unwrap_breaks(pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
    for p in pts {
        if out.last().is_some_and(|q| (p.1 - q.1).abs() > 180.0) {
            out.push((p.0, f64::NAN));
        }
        out.push(p);
    }
    out
}

/// A measured curve (solid) and its model (dashed) in palette colour `k`.
fn pair<'a>(a: &'a [(f64, f64)], b: &'a [(f64, f64)], k: usize) -> [plot::Curve<'a>; 2] {
    [
        plot::Curve {
            points: a,
            color: Some(k),
            dashed: false,
        },
        plot::Curve {
            points: b,
            color: Some(k),
            dashed: true,
        },
    ]
}

/// [`frf`] for FRFs whose unit is not known here.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn resynthesis(
    path: &Path,
    test: &crate::modal::TestFrfs,
    e: &crate::modal::ModalEstimate,
) -> Result<(), PlotError> {
    frf(path, test, e, "SI unit of the FRF")
}
