//! The figures of a report, from results of the library.

use super::plot::{self, PlotError, Series};
use crate::signal::analysis::{ChainData, FileResult};
use std::path::Path;

/// Log magnitude of |H1| (or the response spectrum) per recording, with the picked peaks.
pub fn spectra(path: &Path, files: &[FileResult]) -> Result<(), PlotError> {
    let mut data: Vec<(String, Vec<(f64, f64)>, Vec<(f64, String)>)> = Vec::new();
    for f in files {
        for (k, c) in f.channels.iter().enumerate() {
            let pts: Vec<(f64, f64)> = match &f.data {
                ChainData::Spectra(s) => {
                    let r = &s.responses[k];
                    let top = c
                        .peaks
                        .iter()
                        .map(|p| p.frequency_hz)
                        .fold(0.0, f64::max)
                        .max(s.frequencies_hz.last().copied().unwrap_or(1.0) * 0.25);
                    let fmax = (top * 1.3).min(*s.frequencies_hz.last().unwrap_or(&1.0));
                    s.frequencies_hz
                        .iter()
                        .enumerate()
                        .skip(1)
                        .filter(|(_, x)| **x <= fmax)
                        .map(|(i, x)| {
                            let v = r.h1.as_ref().map_or(r.power[i].sqrt(), |h| h[i].norm());
                            (*x, 20.0 * v.max(1e-300).log10())
                        })
                        .collect()
                }
                ChainData::Frf(frfs) => frfs[k]
                    .frequencies_hz
                    .iter()
                    .zip(&frfs[k].values)
                    .skip(1)
                    .map(|(x, v)| (*x, 20.0 * v.norm().max(1e-300).log10()))
                    .collect(),
            };
            let markers = c
                .peaks
                .iter()
                .map(|p| (p.frequency_hz, format!("{:.1}", p.frequency_hz)))
                .collect();
            data.push((
                format!("{} [{}], {}", f.source, c.channel, c.kind),
                pts,
                markers,
            ));
        }
    }
    let panels: Vec<(String, Vec<Series>, Vec<(f64, String)>)> = data
        .iter()
        .map(|(n, p, m)| {
            (
                n.clone(),
                vec![Series {
                    label: "magnitude".into(),
                    points: p,
                    dashed: false,
                }],
                m.clone(),
            )
        })
        .collect();
    plot::stacked(
        path,
        "Spectra with picked peaks",
        "frequency (Hz)",
        "dB",
        &panels,
    )?;
    Ok(())
}
