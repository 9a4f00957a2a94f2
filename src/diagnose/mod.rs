//! Fault diagnosis across test campaigns of one rotor (paper section 6, Fig. 9): each
//! campaign run as `run` runs it, its modes paired with the baseline's by the cross-MAC of
//! their shapes (by nearest frequency where a campaign has no shapes), every frequency shift
//! with its confidence interval and verdict (`shifts.rs`), every identified parameter's change
//! with its standard error, and across campaigns at several angular positions whether a shift
//! moves with the angle (a direction-dependent change: a crack that opens) or not (a uniform
//! one: looseness).

mod adequacy;
mod consistency;
mod family;
mod grid_shift;
mod identifiability;
mod l_curve;
mod locate;
mod model_error;
mod nested;
mod parameters;
mod proposal;
mod quality;
mod reduced;
mod shifts;
mod trend;
mod zone_verdict;

pub use adequacy::{Adequacy, ADEQUACY_LEVEL};
use consistency::{check_sleeve, shapes_partly_shared, shapes_unused};
pub use consistency::{different_rotor, GEOMETRY_TOLERANCE};
pub use grid_shift::GridDisagreement;
pub use locate::{
    locate, locate_with_progress, GlobalChange, Localisation, LocateInput, ZoneChange,
    FALLBACK_SHAPE_NOISE, SEPARABLE_SE, SHAPE_REPEATABILITY,
};
use model_error::row_sigma;
pub use model_error::{measured_sigma_hz, relative_model_error, shift_sigma};
pub use nested::NestedTests;
use parameters::{mark_parameters, parameter_changes, parameter_sentences, parameters_unexplained};
pub use parameters::{ParameterStatus, PARAMETER_SE_LIMIT};
pub use proposal::{propose, PointProposal};
pub use quality::{COHERENCE_LIMIT, MPC_LIMIT};
pub use reduced::OtherMinimum;
pub use shifts::{estimates, estimates_of, shift, FrequencyEstimate};
pub use trend::{angle_trends, AngleTrend};

use crate::campaign::{run_with_progress, CampaignError, CampaignResult, Condition, CrossMac};
use crate::progress::Progress;
use std::path::{Path, PathBuf};
use zone_verdict::zone_sentences;

/// One baseline mode against its partner in a later campaign.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Shift {
    /// The baseline's mode, 1-based.
    pub mode: usize,
    /// The partner's mode in the later campaign, 1-based.
    pub partner: usize,
    /// The baseline frequency, Hz.
    pub baseline_hz: f64,
    /// The later frequency, Hz.
    pub hz: f64,
    /// 100 (later − baseline)/baseline.
    pub shift_pct: f64,
    /// Half-width of the shift's confidence interval, % of the baseline frequency.
    pub uncertainty_pct: f64,
    /// The shift's standard uncertainty, % (repeatability included).
    pub sigma_pct: f64,
    /// The shift lies outside its interval.
    pub significant: bool,
    /// Change of the damping ratio, percentage points, where both estimated it.
    pub damping_change_pct: Option<f64>,
    /// Cross-MAC of the pair (none where paired by frequency).
    pub mac: Option<f64>,
}

/// One identified parameter of a later campaign against the baseline's.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ParameterChange {
    /// Its dotted path.
    pub path: String,
    /// The baseline's value, file units.
    pub baseline: f64,
    /// The later campaign's value.
    pub value: f64,
    /// value / baseline.
    pub ratio: f64,
    /// The later value's standard error.
    pub standard_error: f64,
    /// The ratio's standard error (both campaigns' errors combined).
    pub ratio_se: f64,
    /// What the verdict says of it.
    pub status: ParameterStatus,
}

/// A later campaign against the baseline.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Comparison {
    /// The campaign's name (its file where it has none).
    pub name: String,
    /// Its file.
    pub path: PathBuf,
    /// How it was done.
    pub condition: Condition,
    /// How its modes were paired with the baseline's: "MAC" or "frequency".
    pub paired_by: String,
    /// Each paired baseline mode.
    pub shifts: Vec<Shift>,
    /// Baseline modes without a partner, 1-based.
    pub unpaired: Vec<usize>,
    /// Each parameter both campaigns identified.
    pub parameters: Vec<ParameterChange>,
    /// Why the parameters' changes are not stated although both campaigns identified them
    /// (the later identification explains its data worse than the baseline's: the change is
    /// not of the identified parameters' kind, `parameters.rs`), if so.
    pub parameters_unexplained: Option<String>,
    /// Where along the sleeve the contact changed, when asked.
    pub localisation: Option<Localisation>,
    /// Why the campaign is not of the baseline's rotor (geometry compared), if it is not:
    /// then nothing of it is a diagnosis.
    pub different_rotor: Option<String>,
    /// Why the shapes could not be compared although both campaigns measured some (no two
    /// points shared by name and position), if so.
    pub shapes_unused: Option<String>,
    /// The points the shapes were compared at where some of either campaign's are not shared.
    pub shapes_partly_shared: Option<String>,
}

/// How campaigns are compared.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagnoseOptions {
    /// Confidence of the intervals and verdicts (default 0.95).
    pub confidence: f64,
    /// Relative standard uncertainty of a frequency shift between tests of an unchanged rotor
    /// (default 3e-4: a 2 K temperature difference on steel; see `shifts.rs`).
    pub repeatability: f64,
    /// Locate the change along this sleeve's contact in this many equal zones
    /// (`locate.rs`), one factor per zone on both springs unless `separate`.
    pub locate: Option<(String, usize, bool)>,
    /// Standard uncertainty of a unit-shape component, for the localisation: an override of
    /// the campaigns' measured ones (`campaign/shape_uncertainty.rs`); `None` takes those,
    /// and [`FALLBACK_SHAPE_NOISE`] where a campaign measured none.
    pub shape_noise: Option<f64>,
}

impl Default for DiagnoseOptions {
    fn default() -> Self {
        DiagnoseOptions {
            confidence: 0.95,
            repeatability: 3e-4,
            locate: None,
            shape_noise: None,
        }
    }
}

/// The whole diagnosis.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Diagnosis {
    /// The baseline's name.
    pub baseline: String,
    /// Confidence of the intervals and verdicts.
    pub confidence: f64,
    /// The test-to-test repeatability taken, relative.
    pub repeatability: f64,
    /// Each later campaign in the order given.
    pub comparisons: Vec<Comparison>,
    /// Per baseline mode, across campaigns at several angles: how its shift varies.
    pub angle_trends: Vec<AngleTrend>,
    /// What it says, most important first.
    pub verdict: Vec<String>,
}

/// Runs the baseline and each campaign, and compares them.
///
/// # Errors
/// [`CampaignError`] from any campaign's run.
pub fn diagnose(
    baseline: &Path,
    campaigns: &[PathBuf],
    o: &DiagnoseOptions,
    progress: &mut dyn Progress,
) -> Result<(CampaignResult, Vec<CampaignResult>, Diagnosis), CampaignError> {
    progress.stage(&format!("baseline {}", baseline.display()));
    let base = run_with_progress(baseline, false, progress)?;
    check_sleeve(&base, baseline, o)?;
    let mut later = Vec::new();
    for c in campaigns {
        progress.stage(&format!("campaign {}", c.display()));
        later.push(run_with_progress(c, false, progress)?);
    }
    let mut comparisons: Vec<Comparison> = later
        .iter()
        .zip(campaigns)
        .map(|(r, p)| compare(&base, r, p, o))
        .collect();
    for (c, r) in comparisons.iter_mut().zip(&later) {
        if o.locate.is_some() {
            progress.stage(&format!("locating the change of {}", c.name));
        }
        c.localisation = localise(&base, r, c, o, progress)?;
    }
    let angle_trends = angle_trends(&comparisons, o.confidence);
    let verdict = verdict(&comparisons, &angle_trends, o.confidence);
    let d = Diagnosis {
        baseline: name_of(&base, baseline),
        confidence: o.confidence,
        repeatability: o.repeatability,
        comparisons,
        angle_trends,
        verdict,
    };
    Ok((base, later, d))
}

fn name_of(r: &CampaignResult, path: &Path) -> String {
    if r.name.is_empty() {
        path.display().to_string()
    } else {
        r.name.clone()
    }
}

/// A baseline mode's partner in a later campaign (0-based) and the pair's MAC, if any.
type Partner = Option<(usize, Option<f64>)>;

/// How far (relative) a later test's mode is looked for from a baseline mode's frequency.
const PAIR_WINDOW: f64 = 0.1;

/// Each baseline mode's partner in `r` (0-based) and the pair's MAC: by cross-MAC where both
/// have shapes at two shared points, else by nearest frequency, within 10 % either way.
fn partners(base: &CampaignResult, r: &CampaignResult) -> (String, Vec<Partner>) {
    fn shapes(x: &CampaignResult) -> Option<&crate::campaign::MeasuredShapes> {
        x.modal.as_ref().and_then(|m| m.shapes.as_ref().ok())
    }
    if let (Some(a), Some(b)) = (shapes(base), shapes(r)) {
        if let Ok(c) = CrossMac::new(a, b) {
            // Only within the window pairing by frequency looks in: modes that look alike at
            // the points (the exciter's 2 and 4 at A, B, C: AutoMAC 1.00) trade MACs under
            // noise, and at 20 dB one repeat of an unchanged rotor paired 168.6 Hz with 387.4 Hz
            // by MAC ("+130 %, significant"). A mode that moved further has no partner.
            let windowed: Vec<Vec<f64>> = c
                .matrix
                .iter()
                .zip(&c.a_hz)
                .map(|(row, fa)| {
                    row.iter()
                        .zip(&c.b_hz)
                        .map(|(m, fb)| {
                            if (fb - fa).abs() <= PAIR_WINDOW * fa {
                                *m
                            } else {
                                0.0
                            }
                        })
                        .collect()
                })
                .collect();
            let pairs = crate::correlate::pair_by_mac(
                &windowed,
                &c.a_hz,
                &c.b_hz,
                crate::correlate::DEFAULT_MAC_THRESHOLD,
            );
            return (
                "MAC".into(),
                pairs
                    .iter()
                    .map(|p| p.model.map(|j| (j, Some(p.mac))))
                    .collect(),
            );
        }
    }
    let mut used = vec![false; r.measured_hz.len()];
    let pairs = base
        .measured_hz
        .iter()
        .map(|f| {
            let j = (0..r.measured_hz.len())
                .filter(|&j| !used[j] && (r.measured_hz[j] - f).abs() <= PAIR_WINDOW * f)
                .min_by(|&a, &b| {
                    (r.measured_hz[a] - f)
                        .abs()
                        .total_cmp(&(r.measured_hz[b] - f).abs())
                })?;
            used[j] = true;
            Some((j, None))
        })
        .collect();
    ("frequency".into(), pairs)
}

fn compare(
    base: &CampaignResult,
    r: &CampaignResult,
    path: &Path,
    o: &DiagnoseOptions,
) -> Comparison {
    let (paired_by, pairs) = partners(base, r);
    let (eb, er) = (estimates(base), estimates(r));
    let mut shifts = Vec::new();
    let mut unpaired = Vec::new();
    for (i, p) in pairs.iter().enumerate() {
        match (p, eb.get(i)) {
            (Some((j, mac)), Some(a)) if *j < er.len() => {
                let b = &er[*j];
                let (shift_pct, uncertainty_pct, significant) =
                    shift(a, b, o.confidence, o.repeatability);
                let sigma_pct = 100.0
                    * (a.sigma_hz.powi(2)
                        + b.sigma_hz.powi(2)
                        + (o.repeatability * a.frequency_hz).powi(2))
                    .sqrt()
                    / a.frequency_hz;
                shifts.push(Shift {
                    mode: i + 1,
                    partner: j + 1,
                    baseline_hz: a.frequency_hz,
                    hz: b.frequency_hz,
                    shift_pct,
                    uncertainty_pct,
                    sigma_pct,
                    significant,
                    damping_change_pct: a
                        .damping_ratio
                        .zip(b.damping_ratio)
                        .map(|(x, y)| 100.0 * (y - x)),
                    mac: *mac,
                });
            }
            _ => unpaired.push(i + 1),
        }
    }
    let parameters_unexplained = parameters_unexplained(base, r);
    let mut parameters = parameter_changes(base, r);
    mark_parameters(
        &mut parameters,
        parameters_unexplained.is_some(),
        1.0 - o.confidence,
    );
    Comparison {
        name: name_of(r, path),
        path: path.to_path_buf(),
        condition: r.condition,
        paired_by,
        shifts,
        unpaired,
        parameters,
        parameters_unexplained,
        localisation: None,
        different_rotor: different_rotor(&base.rotor, &r.rotor)
            .unwrap_or_else(|e| Some(e.to_string())),
        shapes_unused: shapes_unused(base, r),
        shapes_partly_shared: shapes_partly_shared(base, r),
    }
}

/// The baseline's model (its identified values set) with the sleeve's contact in zones, and
/// the localisation of `c`'s shifts and shape changes on it.
fn localise(
    base: &CampaignResult,
    r: &CampaignResult,
    c: &Comparison,
    o: &DiagnoseOptions,
    progress: &mut dyn Progress,
) -> Result<Option<Localisation>, CampaignError> {
    let Some((sleeve, zones, separate)) = &o.locate else {
        return Ok(None);
    };
    if c.different_rotor.is_some() {
        return Ok(None);
    }
    let mut model = base.rotor.clone();
    if let Some(id) = &base.identification {
        for p in &id.parameters {
            model.set_number(&p.path, p.value)?;
        }
    }
    model.split_contact(sleeve, *zones)?;
    let mut kept = c.clone();
    let mut left_out = Vec::new();
    kept.shifts.retain(|s| {
        let paired = model_mode(base, s.mode - 1).is_some();
        if !paired {
            left_out.push(s.mode);
        }
        paired
    });
    let model_error = relative_model_error(base);
    let shifts: Vec<(usize, f64, f64)> = kept
        .shifts
        .iter()
        .filter_map(|s| {
            Some((
                model_mode(base, s.mode - 1)?,
                s.shift_pct / 100.0,
                row_sigma(base, r, s, o.repeatability, model_error),
            ))
        })
        .collect();
    if shifts.is_empty() {
        return Ok(None);
    }
    let (shapes, measured) = match shared_shapes(base, r, &kept) {
        Some((a, b, s)) => (Some((a, b)), Some(s)),
        None => (None, None),
    };
    // A single campaign's typical component uncertainty: the differences' RMS over √2.
    let typical = measured.as_ref().and_then(|s| {
        let all = s.concat();
        let ms = all.iter().map(|x| x * x).sum::<f64>() / all.len().max(1) as f64;
        (ms > 0.0 && ms.is_finite()).then(|| (ms / 2.0).sqrt())
    });
    let input = LocateInput {
        model: &model,
        sleeve,
        zones: *zones,
        separate: *separate,
        shifts,
        shapes,
        shape_noise: o.shape_noise.or(typical).unwrap_or(FALLBACK_SHAPE_NOISE),
        shape_sigma: measured.filter(|_| o.shape_noise.is_none()),
        family_level: 1.0 - o.confidence,
    };
    let mut l = locate_with_progress(&input, progress)?;
    grid_shift::withdraw_unconfirmed(&input, &mut l)?;
    l.left_out = left_out;
    l.frequency_model_error = model_error;
    l.frequencies_changed = kept.shifts.iter().any(|s| s.significant);
    if input.shapes.is_some() {
        l.quality_doubts = quality::doubts(base, r, &kept.shifts);
    }
    if !l.quality_doubts.is_empty() {
        l.zones.iter_mut().for_each(|z| z.changed = false);
    }
    l.shape_noise = input.shape_noise;
    l.shape_noise_measured = input.shape_sigma.is_some();
    Ok(Some(l))
}

/// Baseline mode i's model mode (0-based): its pair in the baseline's identification, else
/// its partner by MAC in the baseline's correlation, else i where the baseline has neither.
/// `None`: a measured mode with no model partner, which stays out of the localisation.
fn model_mode(base: &CampaignResult, i: usize) -> Option<usize> {
    if let Some(id) = &base.identification {
        return id.pairs.get(i).and_then(|p| p.model_mode.checked_sub(1));
    }
    if let Some(c) = &base.correlation {
        return c.pairs.get(i).and_then(|p| p.model);
    }
    Some(i)
}

/// Baseline shapes, later shapes, each component change's standard uncertainty.
type SharedShapes = (
    crate::identify::PointShapes,
    crate::identify::PointShapes,
    Vec<Vec<f64>>,
);

/// The paired modes' shapes at the points both campaigns measured, baseline and later, and
/// the standard uncertainty of each component's change (the two campaigns' measured ones and
/// their [`SHAPE_REPEATABILITY`] in quadrature; each measured on the unit shape over its campaign's points, which are the
/// shared ones where the campaigns measured the same points).
fn shared_shapes(
    base: &CampaignResult,
    r: &CampaignResult,
    c: &Comparison,
) -> Option<SharedShapes> {
    let a = base.modal.as_ref()?.shapes.as_ref().ok()?;
    let b = r.modal.as_ref()?.shapes.as_ref().ok()?;
    let shared: Vec<(usize, usize)> = a
        .points
        .iter()
        .enumerate()
        .filter_map(|(i, n)| {
            let j = b.points.iter().position(|m| m == n)?;
            (a.locations[i] == b.locations[j]).then_some((i, j))
        })
        .collect();
    if shared.len() < 2 {
        return None;
    }
    let pick = |s: &crate::campaign::MeasuredShapes, mode: usize, first: bool| {
        let z = s.modes.get(mode)?.complex();
        Some(
            shared
                .iter()
                .map(|k| z[if first { k.0 } else { k.1 }])
                .collect::<Vec<_>>(),
        )
    };
    let mut sa = Vec::new();
    let mut sb = Vec::new();
    let mut sigma = Vec::new();
    for s in &c.shifts {
        sa.push(pick(a, s.mode - 1, true)?);
        sb.push(pick(b, s.partner - 1, false)?);
        let (ma, mb) = (
            &a.modes.get(s.mode - 1)?.sigma,
            &b.modes.get(s.partner - 1)?.sigma,
        );
        sigma.push(
            shared
                .iter()
                .map(|k| {
                    let x = ma.get(k.0).copied().unwrap_or(FALLBACK_SHAPE_NOISE);
                    let y = mb.get(k.1).copied().unwrap_or(FALLBACK_SHAPE_NOISE);
                    (x * x + y * y + 2.0 * SHAPE_REPEATABILITY.powi(2)).sqrt()
                })
                .collect(),
        );
    }
    let points: Vec<crate::model::RotorPoint> =
        shared.iter().map(|k| a.locations[k.0].clone()).collect();
    Some((
        crate::identify::PointShapes {
            points: points.clone(),
            shapes: sa,
        },
        crate::identify::PointShapes { points, shapes: sb },
        sigma,
    ))
}

/// The sentences, verdict first: per campaign its consistency, its significant shifts, then
/// parameters, the localisation and unpaired modes; then angle trends.
fn verdict(comparisons: &[Comparison], trends: &[AngleTrend], confidence: f64) -> Vec<String> {
    let mut v = Vec::new();
    let level = format!("{:.0} %", 100.0 * confidence);
    for c in comparisons {
        if let Some(why) = &c.different_rotor {
            v.push(format!(
                "{}: not the baseline's rotor ({why}): nothing of it is compared.",
                c.name
            ));
            continue;
        }
        v.push(shift_sentence(c, &level));
        v.extend(parameter_sentences(c));
        if let Some(why) = c.shapes_unused.as_ref().or(c.shapes_partly_shared.as_ref()) {
            v.push(format!("{}: {why}.", c.name));
        }
        if let Some(l) = &c.localisation {
            v.extend(zone_sentences(&c.name, l));
        }
        if !c.unpaired.is_empty() {
            v.push(format!(
                "{}: baseline mode(s) {} have no partner (by {}).",
                c.name,
                c.unpaired
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(", "),
                c.paired_by
            ));
        }
    }
    v.extend(trends.iter().map(|t| t.sentence.clone()));
    v
}

/// The significant shifts, or the largest one where none is.
fn shift_sentence(c: &Comparison, level: &str) -> String {
    let sig: Vec<&Shift> = c.shifts.iter().filter(|s| s.significant).collect();
    if sig.is_empty() {
        return format!(
            "{}: no significant frequency change at {level} confidence (largest {}).",
            c.name,
            c.shifts
                .iter()
                .max_by(|a, b| a.shift_pct.abs().total_cmp(&b.shift_pct.abs()))
                .map_or("none paired".into(), |s| format!(
                    "mode {}: {:+.3} ± {:.3} %",
                    s.mode, s.shift_pct, s.uncertainty_pct
                ))
        );
    }
    let list: Vec<String> = sig
        .iter()
        .map(|s| {
            format!(
                "mode {} {} {:.2} ± {:.2} %",
                s.mode,
                if s.shift_pct < 0.0 { "dropped" } else { "rose" },
                s.shift_pct.abs(),
                s.uncertainty_pct
            )
        })
        .collect();
    format!("{}: {} (significant at {level}).", c.name, list.join(", "))
}
