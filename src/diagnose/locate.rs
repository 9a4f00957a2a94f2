//! Where along a sleeve the contact changed: the contact split into N equal zones, one
//! looseness factor θ_i per zone scaling both k_w and k_θ there (or, `separate`, one factor
//! each), and one global factor g on every material's Young's modulus (a uniform change: the
//! test's temperature, about −0.026 % per K on steel, is not a zone's), fitted to the later campaign's changes against the baseline (relative frequency
//! shifts and the change of the unit shapes at the points, each over its standard
//! uncertainty), from the baseline's model.
//!
//! Zone factors are not all determined by a few frequencies and shapes at shaft points, so the
//! fit is regularised towards "no change" (Tikhonov: λ²‖ln θ‖² added; the global factor, which
//! every frequency sees, is not regularised), λ chosen from the data
//! at the corner of the L-curve (largest curvature of log‖data residual‖ against log‖ln θ‖
//! over a grid of 13 λ from 1e-3 to 10). Each zone's identifiability is the unregularised
//! Fisher information's standard error of ln θ_i: above 0.3 the zone is reported not
//! separable (its value is then the regularisation's, not the data's); zones whose estimates
//! correlate beyond 0.9 cannot be told apart by these points, and neither is separable.
//! After the fit the whitened residuals are tested against their degrees of freedom
//! (`adequacy.rs`): where the model does not explain the data no zone is called changed.

use super::adequacy::Adequacy;
use super::identifiability::{confused, identifiability};
use super::l_curve::{corner, l_curve};
use crate::identify::PointShapes;
use crate::model::{ExactSolver, ModelError, RotorSpec, SearchLimit};
use crate::progress::Progress;
use nalgebra::DMatrix;

/// What the fit is given.
#[derive(Debug, Clone)]
pub struct LocateInput<'a> {
    /// The baseline's model, file units, its contact already in zones.
    pub model: &'a RotorSpec,
    /// The sleeve, e.g. `armature`.
    pub sleeve: &'a str,
    /// Number of zones.
    pub zones: usize,
    /// One factor each for k_w and k_θ.
    pub separate: bool,
    /// Measured relative frequency shifts (later/baseline − 1) of the model's modes
    /// `model_modes[i]` (0-based), with their standard uncertainties.
    pub shifts: Vec<(usize, f64, f64)>,
    /// The shapes of those modes at the points in the baseline and in the later campaign
    /// (same points, same order as `shifts`), if measured.
    pub shapes: Option<(PointShapes, PointShapes)>,
    /// Standard uncertainty of a unit-shape component (0.01: 1 % of the shape's norm) in
    /// each campaign, where `shape_sigma` gives none (points the data have no shape at: the
    /// proposals).
    pub shape_noise: f64,
    /// The standard uncertainty of each component's change between the campaigns (both
    /// campaigns' measured uncertainties combined), per shift and point as in `shapes`.
    pub shape_sigma: Option<Vec<Vec<f64>>>,
    /// The family-wise error rate of the "changed" calls (`family.rs`): 1 − the confidence.
    pub family_level: f64,
}

impl LocateInput<'_> {
    /// Fitted parameters: ln θ per zone (k_w zones, then k_θ zones with `separate`), then
    /// the global ln g.
    pub fn parameters(&self) -> usize {
        self.zones * if self.separate { 2 } else { 1 } + 1
    }

    /// Index of the global factor.
    pub fn global_index(&self) -> usize {
        self.parameters() - 1
    }

    /// The Tikhonov weights: 1 on each zone's factor, 0 on the global one.
    pub(super) fn penalty(&self) -> DMatrix<f64> {
        let n = self.parameters();
        DMatrix::from_fn(n, n, |i, j| {
            if i == j && i != self.global_index() {
                1.0
            } else {
                0.0
            }
        })
    }
}

/// ‖P u‖: the zones' part of u.
pub(super) fn zone_norm(inp: &LocateInput, u: &[f64]) -> f64 {
    let g = inp.global_index();
    u.iter()
        .enumerate()
        .filter(|(k, _)| *k != g)
        .map(|(_, v)| v * v)
        .sum::<f64>()
        .sqrt()
}

/// One zone's result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ZoneChange {
    /// 0-based zone, from the sleeve's left end.
    pub zone: usize,
    /// Where it lies, m from the shaft's left end.
    pub from_m: f64,
    /// To.
    pub to_m: f64,
    /// k_w / k_w of the baseline.
    pub k_w_ratio: f64,
    /// Its standard error: the larger of the regularised fit's (which leaves out the
    /// penalty's bias) and the unregularised information's at the fit.
    pub k_w_ratio_se: f64,
    /// k_θ / k_θ of the baseline (equal to the k_w ratio with one factor per zone).
    pub k_theta_ratio: f64,
    /// Its standard error (as `k_w_ratio_se`).
    pub k_theta_ratio_se: f64,
    /// The data determine the zone: unregularised standard error of ln k_w (with `separate`,
    /// of ln k_w or of ln k_θ) at most [`SEPARABLE_SE`], and its estimate not correlated beyond
    /// 0.9 with another zone's.
    pub separable: bool,
    /// Unregularised standard error of ln k_w (infinite where not determined at all).
    pub identifiability_se: f64,
    /// Unregularised standard error of ln k_θ (equal to `identifiability_se` with one factor
    /// per zone).
    pub k_theta_identifiability_se: f64,
    /// Changed by Holm's family-wise rule over every determined factor and the global one
    /// (`family.rs`; k_w, or with `separate` k_θ, each where the data determine it), the
    /// zone separable, the fit explaining the data and the zones together explaining it
    /// better than a uniform change alone (`nested.rs`).
    pub changed: bool,
}

/// The unit-shape component's standard uncertainty taken where the recordings give none.
pub const FALLBACK_SHAPE_NOISE: f64 = 0.01;

/// The test-to-test repeatability of a unit-shape component, added in quadrature to each
/// campaign's measured uncertainty (as `repeatability` is to a frequency's): what the
/// recordings of one test cannot show (accelerometers re-glued, points re-marked, the
/// suspension re-hung) and what the baseline's model does not reproduce of a shape's change.
/// 0.01 of the shape's norm, the uncertainty the localisation took before the recordings'
/// own were measured; at 20 dB the measured ones (0.04 to 0.09) exceed it.
pub const SHAPE_REPEATABILITY: f64 = 0.01;

/// The largest unregularised standard error of ln k for which a zone is determined.
pub const SEPARABLE_SE: f64 = 0.3;

/// The uniform factor on the moduli.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct GlobalChange {
    /// E / E of the baseline, every material.
    pub modulus_ratio: f64,
    /// Its standard error: the larger of the regularised fit's and the unregularised
    /// information's (which frees the zones the regularisation holds).
    pub modulus_ratio_se: f64,
    /// Changed by the family-wise rule the zones are called by, its p-value the larger of its
    /// Wald test's and the nested models' likelihood ratio's (`nested.rs`), and the fit
    /// explaining the data.
    pub changed: bool,
}

/// The localisation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Localisation {
    /// The zones.
    pub zones: Vec<ZoneChange>,
    /// The uniform change of the moduli fitted beside the zones.
    pub global: GlobalChange,
    /// The λ the L-curve chose.
    pub lambda: f64,
    /// The family the "changed" calls are made in: the determined zone factors and the global
    /// one, each tested at Holm's step-down level so that all together raise a false call
    /// with probability at most `family_level`.
    pub family_size: usize,
    /// That family-wise error rate.
    pub family_level: f64,
    /// The regularisation's share of the misfit at that λ: λ²‖ln θ‖² / (χ² + λ²‖ln θ‖²).
    /// Near 0 the zones are the data's; near 1 the penalty, not the data, holds them.
    pub lambda_share: f64,
    /// The χ² test of the fit: whether zone-wise looseness explains the data.
    pub adequacy: Adequacy,
    /// Whether the zones and the uniform factor are each needed (`nested.rs`).
    pub nested: super::nested::NestedTests,
    /// Pairs of zones (0-based) whose estimates correlate beyond 0.9: not told apart.
    pub confused: Vec<(usize, usize)>,
    /// Data rows fitted (frequencies and shape components).
    pub data_rows: usize,
    /// The shapes at the points entered the fit.
    pub shapes_used: bool,
    /// Baseline modes (1-based) left out: no model mode is theirs by MAC.
    pub left_out: Vec<usize>,
    /// Where further points on the shaft would separate the zones (when some are not).
    pub proposed_points: Vec<super::proposal::PointProposal>,
    /// The typical standard uncertainty of a unit-shape component taken (per campaign).
    pub shape_noise: f64,
    /// Each shape component was weighted by its measured uncertainty (else by
    /// `shape_noise`, an override or the fallback).
    pub shape_noise_measured: bool,
    /// The relative error of a predicted frequency shift taken (the baseline model's
    /// relative frequency error, `model_error.rs`): σ = this × |shift|, beside the measured
    /// uncertainties and the repeatability.
    pub frequency_model_error: f64,
    /// A frequency shift the localisation was given is significant (the shift verdict's): a
    /// change the zones must place, or say they cannot.
    pub frequencies_changed: bool,
    /// Shapes below the data-quality gate (`quality.rs`): where any, no zone is called
    /// changed and the verdict says that the recordings cannot support it.
    pub quality_doubts: Vec<String>,
    /// Called zones a grid offset by half a zone does not confirm (`grid_shift.rs`): not
    /// called, the change not resolved at the zones' length.
    pub grid_disagreements: Vec<super::grid_shift::GridDisagreement>,
    /// The zones are read from the fit with the moduli held at the baseline's: the nested
    /// tests need the zones and not the uniform factor beside them (`reduced.rs`).
    pub moduli_held: bool,
    /// Other minima of that fit the data allow as well, with other calls (`reduced.rs`):
    /// where any, no zone is called.
    pub other_minima: Vec<super::reduced::OtherMinimum>,
}

/// The data residuals at `u` (whitened), their count fixed by the input.
pub(super) fn residuals(
    inp: &LocateInput,
    base_f: &[f64],
    base_w: &[Vec<f64>],
    u: &[f64],
) -> Result<Vec<f64>, ModelError> {
    let (f, w) = model_at(inp, u)?;
    let mut r = Vec::new();
    for (j, s, sigma) in &inp.shifts {
        r.push((f[*j] / base_f[*j] - 1.0 - s) / sigma);
    }
    if let Some((a, b)) = &inp.shapes {
        let fallback = inp.shape_noise * 2f64.sqrt();
        for (k, (j, _, _)) in inp.shifts.iter().enumerate() {
            let noise = |i: usize| {
                inp.shape_sigma
                    .as_ref()
                    .and_then(|s| s.get(k)?.get(i).copied())
                    .unwrap_or(fallback)
                    .max(1e-9)
            };
            let ma = crate::identify::unit_real(&a.shapes[k]);
            let mb = crate::identify::unit_real(&b.shapes[k]);
            let w0 = aligned_unit(&base_w[*j], &ma);
            let w1 = aligned_unit(&w[*j], &ma);
            let mb = aligned_unit(&mb, &ma);
            for i in 0..ma.len() {
                r.push(((w1[i] - w0[i]) - (mb[i] - ma[i])) / noise(i));
            }
        }
    }
    Ok(r)
}

/// `w` as a unit vector with the sign that agrees with `like`.
fn aligned_unit(w: &[f64], like: &[f64]) -> Vec<f64> {
    let n = w.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
    let s = if w.iter().zip(like).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
        -1.0
    } else {
        1.0
    };
    w.iter().map(|x| s * x / n).collect()
}

/// The model's first frequencies and their W at the points, zone factors e^u.
pub(super) fn model_at(
    inp: &LocateInput,
    u: &[f64],
) -> Result<(Vec<f64>, Vec<Vec<f64>>), ModelError> {
    let mut spec = inp.model.clone();
    let g = u[inp.global_index()];
    let materials: Vec<String> = spec.materials.keys().cloned().collect();
    for m in materials {
        let p = format!("materials.{m}.youngs_modulus");
        let v = spec.get(&p)?.unwrap_or(0.0);
        spec.set_number(&p, v * g.exp())?;
    }
    for i in 0..inp.zones {
        let (uw, ut) = if inp.separate {
            (u[i], u[inp.zones + i])
        } else {
            (u[i], u[i])
        };
        for (field, x) in [("k_w", uw), ("k_theta", ut)] {
            let p = format!("sleeves.{}.contact.{i}.{field}", inp.sleeve);
            // Each path is set once, so the copy still holds the baseline's value.
            let v = spec.get(&p)?.unwrap_or(0.0);
            spec.set_number(&p, v * x.exp())?;
        }
    }
    let rotor = spec.build()?;
    let solver = ExactSolver::new(&rotor);
    let n = inp.shifts.iter().map(|s| s.0 + 1).max().unwrap_or(1);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })?
        .frequencies_hz;
    if f.len() < n {
        return Err(ModelError::Numerical(
            "fewer model modes than paired".into(),
        ));
    }
    let w = match &inp.shapes {
        Some((a, _)) => solver.deflections_of_modes(&f, &a.points)?,
        None => vec![Vec::new(); f.len()],
    };
    Ok((f, w))
}

/// Forward-difference Jacobian of the whitened residuals.
pub(super) fn jacobian(
    inp: &LocateInput,
    bf: &[f64],
    bw: &[Vec<f64>],
    u: &[f64],
    r: &[f64],
) -> Result<DMatrix<f64>, ModelError> {
    super::l_curve::jacobian_of(inp, bf, bw, u, r, &vec![true; u.len()])
}

/// Where further points would separate the zones, when some are not (`proposal.rs`):
/// candidates every 1/40 of the shaft and every 1/10 of the sleeve on the sleeve itself.
fn proposals(
    inp: &LocateInput,
    rotor: &crate::model::Rotor,
    cuts: &[f64],
    zones: &[ZoneChange],
    confused: &[(usize, usize)],
) -> Result<Vec<super::proposal::PointProposal>, ModelError> {
    if zones.iter().all(|z| z.separable) && confused.is_empty() {
        return Ok(Vec::new());
    }
    let l = rotor.length_m();
    let mut grid: Vec<crate::model::RotorPoint> = (1..40)
        .map(|k| crate::model::RotorPoint::shaft(l * k as f64 / 40.0))
        .collect();
    if let (Some(a), Some(b)) = (cuts.first(), cuts.last()) {
        grid.extend((0..10).map(|k| {
            crate::model::RotorPoint::sleeve(inp.sleeve, a + (b - a) * (k as f64 + 0.5) / 10.0)
        }));
    }
    super::proposal::propose(inp, &grid, 2, 0.3)
}

/// What the chosen fit says of each zone.
struct ZoneEvidence<'a> {
    u: &'a [f64],
    /// Holm's calls per parameter (`family.rs`).
    rejected: &'a [bool],
    /// Each parameter's standard error (`locate_with_progress`).
    sd: &'a [f64],
    id_se: &'a [f64],
    confused: &'a [(usize, usize)],
    cuts: &'a [f64],
    explained: bool,
    /// The zones together explain the data better than a uniform change alone (`nested.rs`).
    zones_needed: bool,
}

fn zone_changes(inp: &LocateInput, e: &ZoneEvidence) -> Vec<ZoneChange> {
    let sd = |k: usize| e.sd[k];
    let significant = |k: usize| e.rejected[k];
    (0..inp.zones)
        .map(|i| {
            let it = if inp.separate { inp.zones + i } else { i };
            let (rw, rt) = (e.u[i].exp(), e.u[it].exp());
            let determined = e.id_se[i] <= SEPARABLE_SE || e.id_se[it] <= SEPARABLE_SE;
            let alone = !e.confused.iter().any(|&(a, b)| a == i || b == i);
            let separable = determined && alone;
            ZoneChange {
                zone: i,
                from_m: e.cuts.get(i).copied().unwrap_or(f64::NAN),
                to_m: e.cuts.get(i + 1).copied().unwrap_or(f64::NAN),
                k_w_ratio: rw,
                k_w_ratio_se: rw * sd(i),
                k_theta_ratio: rt,
                k_theta_ratio_se: rt * sd(it),
                separable,
                identifiability_se: e.id_se[i],
                k_theta_identifiability_se: e.id_se[it],
                changed: e.explained
                    && e.zones_needed
                    && separable
                    && (significant(i) || significant(it)),
            }
        })
        .collect()
}

/// Each parameter's standard error and, for the determined ones and the global one, the
/// two-sided p-value of its change; `floor` the unregularised standard errors at no change
/// of the model the fit is of ([`no_change_floor`]).
pub(super) fn standard_errors(
    inp: &LocateInput,
    u: &[f64],
    cov: &DMatrix<f64>,
    f: &DMatrix<f64>,
    (id_se, floor): (&[f64], &[f64]),
) -> (Vec<f64>, Vec<Option<f64>>) {
    let n = inp.parameters();
    let g = inp.global_index();
    // The regularised covariance holds undetermined zones still, which the global factor is
    // confounded with: its standard error is the larger of that and the unregularised one.
    let g_sd = cov[(g, g)].max(0.0).sqrt().max(id_se[g]);
    // The regularised covariance leaves out the penalty's bias (a loss pulled towards no
    // change and smeared into the neighbours): each zone's standard error is the larger of
    // it and the unregularised information's at the fit, as the global factor's is, and at
    // no change: a fit the noise carried along the valley the modes cannot see lands where
    // they see the zones more sharply, and its own information there claims a precision
    // the draw gave it (20 dB shapes, offset 31 337: zone 1 at 1.384 ± 0.079 for the truth
    // 1, 5.7 of those errors off, the information at no change giving ± 0.14).
    let (_, at_fit) = identifiability(f);
    let sd: Vec<f64> = (0..n)
        .map(|k| {
            let reg = cov[(k, k)].max(0.0).sqrt();
            if k == g {
                g_sd
            } else {
                [at_fit[k], floor[k]]
                    .into_iter()
                    .filter(|x| x.is_finite())
                    .fold(reg, f64::max)
            }
        })
        .collect();
    let p: Vec<Option<f64>> = (0..n)
        .map(|k| {
            (k == g || id_se[k] <= SEPARABLE_SE).then(|| super::family::two_sided(u[k] / sd[k]))
        })
        .collect();
    (sd, p)
}

/// The unregularised standard errors at no change (the Fisher information `f0` there) of
/// the model the localisation reads: `id_se` with both free, with `held` the uniform
/// factor's row and column out (it does not move, so it takes up none of a zone's change).
fn no_change_floor(inp: &LocateInput, f0: &DMatrix<f64>, id_se: &[f64], held: bool) -> Vec<f64> {
    if !held {
        return id_se.to_vec();
    }
    let g = inp.global_index();
    let mut f = f0.clone();
    f.row_mut(g).fill(0.0);
    f.column_mut(g).fill(0.0);
    identifiability(&f).1
}

/// Fits the zone factors (see the module's doc).
///
/// # Errors
/// [`ModelError`] when the model cannot be solved or has too few modes.
pub fn locate(inp: &LocateInput) -> Result<Localisation, ModelError> {
    locate_with_progress(inp, &mut |_: &str| {})
}

/// As [`locate`], with the regularised fits of the L-curve counted to `progress` ("fits").
///
/// # Errors
/// As [`locate`].
pub fn locate_with_progress(
    inp: &LocateInput,
    progress: &mut dyn Progress,
) -> Result<Localisation, ModelError> {
    let n = inp.parameters();
    let zero = vec![0.0; n];
    let (bf, bw) = model_at(inp, &zero)?;
    let path = l_curve(inp, &bf, &bw, &zero, progress)?;
    let (nested, zone_fits) = super::nested::nested_tests(inp, (&bf, &bw), &path)?;
    let pick = corner(&path);
    let held = nested.moduli_held(inp.family_level);
    let fit = super::reduced::chosen(inp, path, pick, &zone_fits, held);
    let (lambda, u, j) = (fit.lambda, &fit.u, &fit.j);
    let r0 = residuals(inp, &bf, &bw, &zero)?;
    let j0 = jacobian(inp, &bf, &bw, &zero, &r0)?;
    let f0 = j0.transpose() * &j0;
    let (fi, id_se) = identifiability(&f0);
    let floor = no_change_floor(inp, &f0, &id_se, held);
    let r = residuals(inp, &bf, &bw, u)?;
    let chi2: f64 = r.iter().map(|x| x * x).sum();
    let penalty = (lambda * zone_norm(inp, u)).powi(2);
    let adequacy = Adequacy::new(chi2, r.len(), fit.effective);
    let other_minima =
        super::reduced::other_minima(inp, held, &zone_fits, (&id_se, &floor), nested.zone_dof);
    let rotor = inp.model.build()?;
    let cuts = (rotor.sleeves().iter())
        .find(|s| s.name == inp.sleeve)
        .map_or_else(Vec::new, |s| s.contact_cuts());
    let confused = fi
        .as_ref()
        .map_or(Vec::new(), |m| confused(m, inp.zones, &id_se));
    let g = inp.global_index();
    let (sd, mut p) = standard_errors(inp, u, &fit.cov, &fit.f, (&id_se, &floor));
    // The uniform factor is tested by its Wald test and by the likelihood ratio of the
    // nested models both (`nested.rs`): the larger p-value; held, it is not in the family.
    p[g] = p[g].filter(|_| !held).map(|w| w.max(nested.uniform_p));
    let g_sd = sd[g];
    let rejected = super::family::holm(&p, inp.family_level);
    let evidence = ZoneEvidence {
        u,
        rejected: &rejected,
        sd: &sd,
        id_se: &id_se,
        confused: &confused,
        cuts: &cuts,
        explained: adequacy.explained,
        zones_needed: nested.zones_needed(inp.family_level) && other_minima.is_empty(),
    };
    let zones = zone_changes(inp, &evidence);
    let global = nested.global(
        (u[g].exp(), u[g].exp() * g_sd),
        rejected[g] && !held,
        adequacy.explained,
        inp.family_level,
    );
    let proposed_points = proposals(inp, &rotor, &cuts, &zones, &confused)?;
    Ok(Localisation {
        zones,
        global,
        lambda,
        family_size: p.iter().flatten().count(),
        family_level: inp.family_level,
        lambda_share: penalty / (chi2 + penalty).max(1e-300),
        adequacy,
        nested,
        confused,
        data_rows: j.nrows(),
        shapes_used: inp.shapes.is_some(),
        left_out: Vec::new(),
        proposed_points,
        shape_noise: inp.shape_noise,
        shape_noise_measured: inp.shape_sigma.is_some(),
        frequency_model_error: 0.0,
        frequencies_changed: false,
        quality_doubts: Vec::new(),
        grid_disagreements: Vec::new(),
        moduli_held: held,
        other_minima,
    })
}
