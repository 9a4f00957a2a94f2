//! The test's FRFs and the estimated modes as a Universal File, so that other modal tools
//! (Simcenter Testlab, ME'scope, pyuff + sdypy-EMA) open them: dataset 164 (units: SI), 15
//! (the points' coordinates, x along the shaft), one dataset 58 per FRF (function type 4,
//! complex double ordinates on even frequency lines, numerator and denominator with their
//! units) and one dataset 55 per mode, in the layouts pyuff reads and writes.
//!
//! **Nodes.** In a campaign, node k is the k-th of its `[points]` along the shaft (by
//! position, then name); an FRF's response node is its response point's and its reference
//! node its hit point's, both named in record 6's entity names, so the driving point is the
//! FRF whose two nodes are equal. Without a campaign (`peaks --uff`) node k is FRF k's
//! response and the reference is node 0 (`hammer`). The mapping is also printed in every
//! dataset 58's ID line 4 and dataset 15 holds only the campaign's points.
//!
//! **The exponential window.** The FRFs are exported without the response window's added
//! decay: each estimated mode's term R/(iω − λ) + R*/(iω − λ*) is moved from the windowed
//! pole λ − σ back to the structure's λ, the rest of the measured FRF (noise, residual terms,
//! modes outside the band) kept as measured (an exponential window multiplies the impulse
//! response by e^{−σt}: it shifts every pole by −σ and leaves the residues). ID line 2 says
//! so and gives σ.
//!
//! **Modes.** Where the campaign's shapes at the points are mass-normalised, dataset 55 holds
//! them as normal modes (analysis type 2, modal mass 1 kg, the viscous damping ratio): real,
//! 1/√kg. Otherwise complex modes (analysis type 3, the eigenvalue), unit shapes, at the
//! points or (without shapes at the points) at node 1000 + k for FRF k.
//!
//! `--uff-binary` writes the datasets 58 as 58b (little-endian IEEE doubles after the
//! header, as Testlab and pyuff write them).

use super::uff_records::{
    frf_dataset, geometry_dataset, mode_dataset, units_dataset, FrfRecord, ModeRecord,
};
use crate::campaign::MeasuredShapes;
use crate::modal::{FrfKind, ModalEstimate, TestFrfs};
use crate::signal::analysis::{ChainData, FileResult};
use num_complex::Complex64;
use std::f64::consts::PI;

/// How the datasets 58 are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UffEncoding {
    /// ASCII dataset 58.
    #[default]
    Ascii,
    /// Binary dataset 58b.
    Binary,
}

/// A node of the file: its number and the name written beside it (a point, or `hammer`).
#[derive(Debug, Clone, PartialEq)]
pub struct UffNode {
    /// Node number.
    pub number: i64,
    /// Point name (record 6's entity name, 10 characters at most there).
    pub name: String,
}

/// Where one FRF was hit and measured, and its units.
#[derive(Debug, Clone, PartialEq)]
pub struct UffFrf {
    /// Response node.
    pub response: UffNode,
    /// Reference (hit) node.
    pub reference: UffNode,
    /// The response channel's unit (`m/s^2`, `g`, or empty).
    pub response_unit: String,
    /// The force channel's unit (`N`, or empty).
    pub force_unit: String,
}

/// A point of the geometry (dataset 15).
#[derive(Debug, Clone, PartialEq)]
pub struct UffPoint {
    /// Its node.
    pub node: UffNode,
    /// Position along the shaft, m from its left end.
    pub x_m: f64,
}

/// Everything one UFF file of a test holds.
#[derive(Debug, Clone)]
pub struct UffContent<'a> {
    /// The FRFs as fitted (with the window's decay, which the export removes).
    pub test: &'a TestFrfs,
    /// The modes.
    pub estimate: &'a ModalEstimate,
    /// Per FRF of `test`, its nodes and units.
    pub frfs: Vec<UffFrf>,
    /// The campaign's points (empty without a campaign).
    pub points: Vec<UffPoint>,
    /// The shapes at the points, where the campaign has them.
    pub shapes: Option<&'a MeasuredShapes>,
    /// ASCII or binary datasets 58.
    pub encoding: UffEncoding,
}

/// The unit of each FRF's response channel and of its force, from the analysed recordings
/// (empty where the file gives none, or for measured FRFs).
pub fn frf_units<'f>(
    test: &TestFrfs,
    files: impl IntoIterator<Item = &'f FileResult> + Clone,
) -> Vec<(String, String)> {
    test.labels
        .iter()
        .map(|(source, channel)| {
            let spectra = files.clone().into_iter().find_map(|f| match &f.data {
                ChainData::Spectra(s) if &f.source == source => Some(s),
                _ => None,
            });
            spectra
                .map(|s| {
                    let unit = s
                        .responses
                        .iter()
                        .find(|c| &c.name == channel)
                        .map(|c| c.unit.clone())
                        .unwrap_or_default();
                    (unit, s.force_unit.clone().unwrap_or_default())
                })
                .unwrap_or_default()
        })
        .collect()
}

impl<'a> UffContent<'a> {
    /// A test without a campaign (`peaks --uff`): node k is FRF k's response, the reference
    /// node 0; the units from `files`.
    pub fn without_points(
        test: &'a TestFrfs,
        estimate: &'a ModalEstimate,
        files: &[FileResult],
    ) -> Self {
        let frfs = frf_units(test, files)
            .into_iter()
            .enumerate()
            .map(|(k, (response_unit, force_unit))| UffFrf {
                // No point is known: the entity name is `NONE`, and a reader keeps the
                // FRF's title (its recording and channel) as its name.
                response: UffNode {
                    number: k as i64 + 1,
                    name: String::new(),
                },
                reference: UffNode {
                    number: 0,
                    name: "hammer".into(),
                },
                response_unit,
                force_unit,
            })
            .collect();
        UffContent {
            test,
            estimate,
            frfs,
            points: Vec::new(),
            shapes: None,
            encoding: UffEncoding::Ascii,
        }
    }

    /// The node of point `name` in [`UffContent::points`].
    pub fn node_of(&self, name: &str) -> Option<&UffNode> {
        self.points.iter().map(|p| &p.node).find(|n| n.name == name)
    }
}

/// The campaign's points numbered along the shaft (by position, then name) from node 1.
pub fn number_points(points: &[(String, f64)]) -> Vec<UffPoint> {
    let mut sorted: Vec<&(String, f64)> = points.iter().collect();
    sorted.sort_by(|a, b| a.1.total_cmp(&b.1).then_with(|| a.0.cmp(&b.0)));
    sorted
        .into_iter()
        .enumerate()
        .map(|(k, (name, x))| UffPoint {
            node: UffNode {
                number: k as i64 + 1,
                name: name.clone(),
            },
            x_m: *x,
        })
        .collect()
}

/// FRF `k` of `c.test` with the window's added decay taken out of every estimated mode's
/// term (see the module's comment).
pub fn without_window_decay(c: &UffContent, k: usize) -> Vec<Complex64> {
    let sigma = c.test.added_decay_rate;
    let h = &c.test.frfs[k];
    if sigma == 0.0 {
        return h.clone();
    }
    let term = |s: Complex64, r: Complex64, l: Complex64| r / (s - l) + r.conj() / (s - l.conj());
    c.test
        .frequencies_hz
        .iter()
        .zip(h)
        .map(|(f, v)| {
            let s = Complex64::new(0.0, 2.0 * PI * f);
            c.estimate.modes.iter().fold(*v, |acc, m| {
                let Some(r) = m.shape.get(k) else { return acc };
                let r = Complex64::new(r.residue_re, r.residue_im);
                let l = m.lambda();
                acc + term(s, r, l) - term(s, r, l - sigma)
            })
        })
        .collect()
}

/// The file's bytes: 164, 15 (campaign points), 58 per FRF, 55 per mode.
pub fn uff_bytes(c: &UffContent) -> Vec<u8> {
    let mut out: Vec<u8> = Vec::new();
    units_dataset(&mut out);
    if !c.points.is_empty() {
        geometry_dataset(&mut out, &c.points);
    }
    let (f0, df) = match c.test.frequencies_hz.as_slice() {
        [a, b, ..] => (*a, b - a),
        [a] => (*a, 0.0),
        [] => (0.0, 0.0),
    };
    let mapping = if c.points.is_empty() {
        "nodes: node k is FRF k, reference node 0 the hammer".to_string()
    } else {
        let list: Vec<String> = c
            .points
            .iter()
            .map(|p| format!("{}={}", p.node.number, p.node.name))
            .collect();
        format!("nodes: {}", list.join(" "))
    };
    for (k, ((rec, ch), info)) in c.test.labels.iter().zip(&c.frfs).enumerate() {
        let values = without_window_decay(c, k);
        let kind = FrfKind::from_si_units(&info.response_unit, &info.force_unit);
        frf_dataset(
            &mut out,
            &FrfRecord {
                label: format!("{rec} {ch}"),
                note: format!(
                    "rotormodal {}; exp. window decay {:.6e} 1/s removed",
                    if c.test.response_only {
                        "free decay (no force)"
                    } else {
                        "FRF H1"
                    },
                    c.test.added_decay_rate
                ),
                mapping: mapping.clone(),
                info,
                kind,
                f0,
                df,
                values: &values,
            },
            c.encoding,
        );
    }
    for (r, m) in c.estimate.modes.iter().enumerate() {
        mode_dataset(&mut out, &mode_record(c, r, m));
    }
    out
}

/// Mode `r`'s dataset 55 content: mass-normalised at the points, unit shapes at the points,
/// or unit shapes over the FRFs.
fn mode_record(c: &UffContent, r: usize, m: &crate::modal::EstimatedMode) -> ModeRecord {
    let at_points = c.shapes.and_then(|s| {
        let p = s.modes.get(r)?;
        let nodes: Option<Vec<i64>> = s
            .points
            .iter()
            .map(|n| c.node_of(n).map(|n| n.number))
            .collect();
        Some((p, nodes?))
    });
    let (nodes, values, mass_normalised) = match at_points {
        Some((p, nodes)) => match &p.mass_normalised {
            Some(mn) => (
                nodes,
                mn.iter().map(|v| Complex64::new(*v, 0.0)).collect(),
                true,
            ),
            None => (nodes, p.complex(), false),
        },
        None => {
            let nodes = if c.points.is_empty() {
                (1..=m.shape.len() as i64).collect()
            } else {
                (1..=m.shape.len() as i64).map(|k| 1000 + k).collect()
            };
            (
                nodes,
                m.shape.iter().map(|s| Complex64::new(s.re, s.im)).collect(),
                false,
            )
        }
    };
    ModeRecord {
        number: r + 1,
        frequency_hz: m.frequency_hz,
        damping_ratio: m.damping_ratio,
        mpc: m.mpc,
        nodes,
        values,
        mass_normalised,
    }
}

/// Writes [`uff_bytes`] to `path`.
///
/// # Errors
/// [`ReportError::Io`](super::campaign::ReportError::Io) when the file cannot be written.
pub fn write_uff(
    path: &std::path::Path,
    content: &UffContent,
) -> Result<(), super::campaign::ReportError> {
    std::fs::write(path, uff_bytes(content)).map_err(|e| super::campaign::ReportError::Io {
        action: "write",
        path: path.display().to_string(),
        source: e,
    })
}
