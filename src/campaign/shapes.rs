//! The estimated modes' shapes at the campaign's named points: each FRF is between a hit point
//! and a response point, and the residues of the FRFs that share one point (the accelerometer
//! of a roving-hammer test, the hammer of a roving-accelerometer test) are one row of the FRF
//! matrix, so one mode's residues over them are its shape at the other points
//! (H_jk = H_kj by reciprocity, so either role serves).

use super::shape_uncertainty::mode_sigmas;
use crate::modal::{mass_normalised, FrfKind, ModalEstimate, TestFrfs};
use crate::model::RotorPoint;
use num_complex::Complex64;
use std::collections::BTreeMap;

/// Where one FRF of the test was hit and measured.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfPoints {
    /// Hit point (a name under `[points]`).
    pub hit: String,
    /// Response point.
    pub response: String,
    /// The FRF's kind where its units are SI (for mass normalisation).
    pub kind: Option<FrfKind>,
    /// Hits averaged into it (1 where unknown: a measured FRF), for its coherence's meaning.
    pub averages: usize,
}

/// One mode's shape at the points.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PointShape {
    /// The estimated mode's frequency, Hz.
    pub frequency_hz: f64,
    /// Its damping ratio.
    pub damping_ratio: f64,
    /// The shape at each point of [`MeasuredShapes::points`]: largest component 1 with phase
    /// 0, as (re, im).
    pub shape: Vec<[f64; 2]>,
    /// Modal phase collinearity over the points.
    pub mpc: f64,
    /// Mean phase deviation over the points, degrees.
    pub mpd_deg: f64,
    /// Mass-normalised shape (real parts), 1/√kg, where the test has a driving point and SI
    /// units.
    pub mass_normalised: Option<Vec<f64>>,
    /// The standard uncertainty of each component of the real unit shape (the shape as the
    /// identification and the localisation compare it), from the recordings
    /// (`shape_uncertainty.rs`).
    pub sigma: Vec<f64>,
}

impl PointShape {
    /// The normalised shape as complex numbers, a component per point.
    pub fn complex(&self) -> Vec<Complex64> {
        self.shape
            .iter()
            .map(|c| Complex64::new(c[0], c[1]))
            .collect()
    }
}

/// The estimated modes at the campaign's points.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredShapes {
    /// The point every FRF used shares.
    pub reference: String,
    /// The points the shapes are given at, along the shaft.
    pub points: Vec<String>,
    /// Their positions, m from the shaft's left end.
    pub positions_m: Vec<f64>,
    /// The points on the rotor (the shaft, or a sleeve), in the order of `points`.
    pub locations: Vec<RotorPoint>,
    /// One per estimated mode, ascending.
    pub modes: Vec<PointShape>,
    /// What was left out and why (FRFs without the reference, units that are not SI).
    pub notes: Vec<String>,
}

/// The shapes at the points of `estimate`'s modes, `frfs[k]` saying where FRF k was hit and
/// measured (`None`: not a point of the campaign), `test` the FRFs fitted. `Err` says why no
/// shape at the points can be formed (response-only spectra, no point common to the FRFs).
///
/// # Errors
/// A sentence for the report: why the test's FRFs give no row of the FRF matrix.
pub fn shapes_at_points(
    test: &TestFrfs,
    estimate: &ModalEstimate,
    frfs: &[Option<FrfPoints>],
    locations: &BTreeMap<String, RotorPoint>,
) -> Result<MeasuredShapes, String> {
    if estimate.response_only {
        return Err("the recordings have no force: their free-decay spectra carry each hit's unknown force, so shapes compare only within one recording".into());
    }
    let reference = common_point(frfs).ok_or_else(|| {
        "no point is shared by the FRFs (neither one response point nor one hit point), so they do not form a row of the FRF matrix".to_string()
    })?;
    let mut notes = Vec::new();
    // Point → the FRFs between it and the reference; the others, for scaling.
    let mut rows: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    let mut others = Vec::new();
    for (k, p) in frfs.iter().enumerate() {
        let Some(p) = p else { continue };
        if p.response == reference {
            rows.entry(p.hit.as_str()).or_default().push(k);
        } else if p.hit == reference {
            rows.entry(p.response.as_str()).or_default().push(k);
        } else {
            others.push(k);
        }
    }
    let scaled = scaled_frfs(frfs, &others, &rows, &reference, &mut notes);
    let mut points: Vec<&str> = rows.keys().chain(scaled.keys()).copied().collect();
    points.sort_by(|a, b| locations[*a].x_m.total_cmp(&locations[*b].x_m));
    let driving = points.iter().position(|p| *p == reference);
    let mut used = rows.clone();
    for (p, s) in &scaled {
        used.insert(p, s.iter().flat_map(|s| [s.frf]).collect());
    }
    let kind = uniform_kind(frfs, &used);
    if driving.is_none() {
        notes.push(format!("no driving point (hit and response both at {reference}): the shapes are not mass-normalised"));
    } else if kind.is_none() {
        notes.push("the FRFs are not all in SI units of one kind (m, m/s or m/s² per N): the shapes are not mass-normalised".into());
    }
    if let Some(mix) = mixed_kinds(frfs, &used) {
        notes.push(format!("the FRFs at the points are of different kinds ({mix}): the shape's components compare numbers in different units; record every channel in one kind of unit"));
    }
    let modes = estimate
        .modes
        .iter()
        .map(|m| {
            let all = m.residues();
            let at = gains(&all, &points, &rows, &scaled, &reference);
            let row: Vec<Complex64> = at
                .iter()
                .map(|ks| {
                    ks.iter().map(|&(k, g)| g * all[k]).sum::<Complex64>() / ks.len().max(1) as f64
                })
                .collect();
            let normal = normalise(&row);
            PointShape {
                frequency_hz: m.frequency_hz,
                damping_ratio: m.damping_ratio,
                shape: normal.iter().map(|c| [c.re, c.im]).collect(),
                sigma: mode_sigmas(test, &estimate.misfit, frfs, m, &row, &at),
                mpc: crate::modal::mpc(&row),
                mpd_deg: crate::modal::lsfd::mpd_deg(&row),
                mass_normalised: driving.zip(kind).and_then(|(d, kind)| {
                    mass_normalised(&row, d, m.lambda(), kind)
                        .map(|phi| phi.iter().map(|c| c.re).collect())
                }),
            }
        })
        .collect();
    Ok(MeasuredShapes {
        reference: reference.clone(),
        positions_m: points.iter().map(|p| locations[*p].x_m).collect(),
        locations: points.iter().map(|p| locations[*p].clone()).collect(),
        points: points.iter().map(ToString::to_string).collect(),
        modes,
        notes,
    })
}

/// Each point's FRFs with the gain that makes their residue its component (1 for an FRF with
/// the reference), for one mode's residues `all`.
fn gains(
    all: &[Complex64],
    points: &[&str],
    rows: &BTreeMap<&str, Vec<usize>>,
    scaled: &BTreeMap<&str, Vec<Scaled>>,
    reference: &str,
) -> Vec<Vec<(usize, Complex64)>> {
    // Several FRFs at one point (repeated hits there): their mean residue.
    let direct = |ks: &[usize]| ks.iter().map(|&k| all[k]).sum::<Complex64>() / ks.len() as f64;
    points
        .iter()
        .map(|p| match rows.get(p) {
            Some(ks) => ks.iter().map(|&k| (k, Complex64::new(1.0, 0.0))).collect(),
            None => scaled[p]
                .iter()
                .map(|s| (s.frf, s.gain(rows, reference, &direct)))
                .filter(|(_, g)| g.is_finite())
                .collect(),
        })
        .collect()
}

/// An FRF between two points other than the reference, scaled into a component at the one
/// that has no FRF with the reference. With residues r = φ_j φ_k and the components
/// ψ_p = r_pC = φ_C φ_p of the reference row: ψ_j = r_jq · ψ_C / ψ_q through the driving point
/// at the reference (ψ_C = r_CC = φ_C²), or ψ_j = r_jq · ψ_q / r_qq through the driving point
/// of the FRF's other point q.
struct Scaled<'a> {
    /// The FRF.
    frf: usize,
    /// Its point that has FRFs with the reference.
    known: &'a str,
    /// The driving-point FRFs at `known`, or none: through the reference's.
    drive: Option<Vec<usize>>,
}

impl Scaled<'_> {
    /// The factor that turns this FRF's residue into the component (not finite where a
    /// residue it divides by is zero).
    fn gain(
        &self,
        rows: &BTreeMap<&str, Vec<usize>>,
        reference: &str,
        direct: &dyn Fn(&[usize]) -> Complex64,
    ) -> Complex64 {
        let known = direct(&rows[self.known]);
        match &self.drive {
            None => direct(&rows[reference]) / known,
            Some(d) => known / direct(d),
        }
    }
}

/// The FRFs of `others` (with neither point the reference) that give a component at a point
/// with no FRF with the reference, by point; the others are noted as left out, saying which
/// point lacks what.
fn scaled_frfs<'a>(
    frfs: &'a [Option<FrfPoints>],
    others: &[usize],
    rows: &BTreeMap<&str, Vec<usize>>,
    reference: &str,
    notes: &mut Vec<String>,
) -> BTreeMap<&'a str, Vec<Scaled<'a>>> {
    let drives = |q: &str| -> Vec<usize> {
        others
            .iter()
            .copied()
            .filter(|&k| {
                frfs[k]
                    .as_ref()
                    .is_some_and(|p| p.hit == q && p.response == q)
            })
            .collect()
    };
    let mut scaled: BTreeMap<&str, Vec<Scaled>> = BTreeMap::new();
    let mut through = BTreeMap::new();
    for &k in others {
        let Some(p) = frfs[k].as_ref() else { continue };
        let (h, r) = (p.hit.as_str(), p.response.as_str());
        let left_out =
            |why: String| format!("FRF {} ({h} → {r}) is left out of the shapes: {why}", k + 1);
        let (known, other) = match (rows.contains_key(h), rows.contains_key(r)) {
            _ if h == r && rows.contains_key(h) => continue, // a driving point, for scaling
            (true, false) => (h, r),
            (false, true) => (r, h),
            (true, true) => {
                notes.push(left_out(format!(
                    "both its points have FRFs with {reference}"
                )));
                continue;
            }
            (false, false) => {
                notes.push(left_out(format!("neither {h} nor {r} has an FRF with the reference point {reference} to scale it by")));
                continue;
            }
        };
        let drive = if rows.contains_key(reference) {
            None
        } else {
            let d = drives(known);
            if d.is_empty() {
                notes.push(left_out(format!("its component at {other} is scaled to the reference point {reference} through a driving point (an FRF hit and measured at one point) at {reference} or at {known}, and neither was recorded")));
                continue;
            }
            Some(d)
        };
        through.insert(other, if drive.is_some() { known } else { reference });
        scaled.entry(other).or_default().push(Scaled {
            frf: k,
            known,
            drive,
        });
    }
    for (point, via) in through {
        notes.push(format!("the shapes at {point} have no FRF with {reference}: its components are scaled through the driving point at {via} (their σ counts the noise of the scaled FRFs, not that of the scaling ones)"));
    }
    scaled
}

/// The point in most FRFs (as hit or response), if it is in at least half of them (ties: the
/// response point of the first FRF, then by name).
fn common_point(frfs: &[Option<FrfPoints>]) -> Option<String> {
    let mut count: BTreeMap<&str, usize> = BTreeMap::new();
    let known: Vec<&FrfPoints> = frfs.iter().flatten().collect();
    for p in &known {
        *count.entry(p.response.as_str()).or_default() += 1;
        if p.hit != p.response {
            *count.entry(p.hit.as_str()).or_default() += 1;
        }
    }
    let first = known.first()?.response.as_str();
    let best = count.values().copied().max()?;
    if 2 * best < known.len() || (known.len() > 1 && best < 2) {
        return None;
    }
    let pick = if count[first] == best {
        first
    } else {
        count.iter().find(|(_, c)| **c == best).map(|(p, _)| *p)?
    };
    Some(pick.to_string())
}

/// The kinds of the FRFs used where they differ (`accelerance at A, B; not SI at C`).
fn mixed_kinds(frfs: &[Option<FrfPoints>], rows: &BTreeMap<&str, Vec<usize>>) -> Option<String> {
    let mut by_kind: BTreeMap<String, Vec<&str>> = BTreeMap::new();
    for (point, ks) in rows {
        for &k in ks {
            let kind = frfs[k]
                .as_ref()
                .and_then(|p| p.kind)
                .map_or("not SI".to_string(), |k| format!("{k:?}").to_lowercase());
            let at = by_kind.entry(kind).or_default();
            if !at.contains(point) {
                at.push(point);
            }
        }
    }
    (by_kind.len() > 1).then(|| {
        by_kind
            .iter()
            .map(|(k, ps)| format!("{k} at {}", ps.join(", ")))
            .collect::<Vec<_>>()
            .join("; ")
    })
}

/// The one SI kind of every FRF used, if they agree.
fn uniform_kind(frfs: &[Option<FrfPoints>], rows: &BTreeMap<&str, Vec<usize>>) -> Option<FrfKind> {
    let kinds: Vec<Option<FrfKind>> = rows
        .values()
        .flatten()
        .map(|&k| frfs[k].as_ref().and_then(|p| p.kind))
        .collect();
    let first = (*kinds.first()?)?;
    kinds.iter().all(|k| *k == Some(first)).then_some(first)
}

/// Largest component 1 with phase 0.
fn normalise(row: &[Complex64]) -> Vec<Complex64> {
    let big = row
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(Complex64::new(1.0, 0.0));
    if big.norm() == 0.0 {
        return row.to_vec();
    }
    row.iter().map(|c| c / big).collect()
}
