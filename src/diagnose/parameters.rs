//! The identified parameters of a later campaign against the baseline's: each ratio with its
//! standard error, and which of them the verdict may state.
//!
//! A change is stated only where three things hold:
//! - **the identification explains the later data as well as the baseline's**: each residual
//!   group's scatter (frequencies, shapes: `identify::weight`) of the later fit against the
//!   baseline's, each over its own campaign's measured uncertainty where both have one (a
//!   noisier later test is not a worse-explained one), F = ((s/u)_later / (s/u)_baseline)²
//!   against Fisher's F with the groups' degrees of freedom (rows less their share of the
//!   parameters); beyond its upper
//!   [`ADEQUACY_LEVEL`] tail the later data hold a change the identified parameters cannot
//!   describe (one contact zone loosened, read by uniform parameters, moves the density), and
//!   every parameter's change is then an artefact of fitting the wrong kind of change;
//! - **the data determine the ratio**: its relative standard error below
//!   [`PARAMETER_SE_LIMIT`] (others are named as not compared);
//! - **it is significant family-wise**: Holm's rule over the determined parameters at
//!   1 − the confidence (`family.rs`), not each at 2 standard errors.

use super::adequacy::ADEQUACY_LEVEL;
use super::{Comparison, ParameterChange};
use crate::campaign::CampaignResult;
use statrs::distribution::{ContinuousCDF, FisherSnedecor};

/// The largest relative standard error of a parameter's ratio for which the verdict states
/// the change: beyond it the data do not determine the parameter well enough to compare.
pub const PARAMETER_SE_LIMIT: f64 = 0.1;

/// What the verdict says of one identified parameter's change (`parameters.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ParameterStatus {
    /// Determined, and changed by Holm's rule at the family-wise level.
    Changed,
    /// Determined, and not significantly changed.
    Unchanged,
    /// Its relative standard error exceeds the limit: not compared.
    Undetermined,
    /// The later identification does not explain its data: every value is an artefact of
    /// fitting a change of another kind.
    Artefact,
}

impl ParameterStatus {
    /// The word the parameter table prints.
    pub fn word(self) -> &'static str {
        match self {
            Self::Changed => "changed",
            Self::Unchanged => "unchanged",
            Self::Undetermined => "undetermined",
            Self::Artefact => "artefact",
        }
    }
}

/// Each parameter both campaigns identified, as a ratio with both standard errors combined.
pub(super) fn parameter_changes(base: &CampaignResult, r: &CampaignResult) -> Vec<ParameterChange> {
    let (Some(a), Some(b)) = (&base.identification, &r.identification) else {
        return Vec::new();
    };
    b.parameters
        .iter()
        .filter_map(|q| {
            let p = a.parameters.iter().find(|p| p.path == q.path)?;
            let ratio = q.value / p.value;
            let rel = ((q.standard_error / q.value).powi(2) + (p.standard_error / p.value).powi(2))
                .sqrt();
            Some(ParameterChange {
                path: q.path.clone(),
                baseline: p.value,
                value: q.value,
                ratio,
                standard_error: q.standard_error,
                ratio_se: ratio * rel,
                status: ParameterStatus::Unchanged,
            })
        })
        .collect()
}

/// Why the later identification's parameters are not compared, if they are not: a residual
/// group of the later fit scattering beyond the baseline's (the module's doc). `None` where
/// either fit has no group scatter (a frequency-only objective, a fixed shape weight): the
/// test cannot be made.
pub(super) fn parameters_unexplained(base: &CampaignResult, r: &CampaignResult) -> Option<String> {
    let (ia, ib) = (base.identification.as_ref()?, r.identification.as_ref()?);
    let (a, b) = (ia.residual_scatter?, ib.residual_scatter?);
    // Each scatter over its own campaign's measured uncertainty where both have one: a later
    // test that is only noisier scatters more by as much as its uncertainty says (a noisier
    // copy of the same rotor gave F = 21, p = 7e-6, "not of the parameters' kind").
    let (ua, ub) = match (ia.measured_uncertainty, ib.measured_uncertainty) {
        (Some(ua), Some(ub)) => ((ua.frequency, ua.shape), (ub.frequency, ub.shape)),
        _ => ((1.0, 1.0), (1.0, 1.0)),
    };
    let groups = [
        (
            "frequencies",
            a.frequency,
            a.frequency_dof,
            b.frequency,
            b.frequency_dof,
            (ua.0, ub.0),
            100.0,
            "%",
        ),
        (
            "shapes",
            a.shape,
            a.shape_dof,
            b.shape,
            b.shape_dof,
            (ua.1, ub.1),
            1.0,
            "",
        ),
    ];
    groups.iter().find_map(|&(what, sa, na, sb, nb, (ua, ub), scale, unit)| {
        let f = ((sb / ub) / (sa / ua)).powi(2);
        let p = FisherSnedecor::new(nb, na).ok()?.sf(f);
        (p < ADEQUACY_LEVEL).then(|| {
            format!(
                "the parameters' changes are not stated: the later test's identification explains its {what} worse than the baseline's does (residual scatter {}{unit} against {}{unit}, {:.2} and {:.2} times each test's measured uncertainty of {}{unit} and {}{unit}, F = {f:.1} for ({nb:.1}, {na:.1}) degrees of freedom, p = {p:.1e}), so the change is not of the identified parameters' kind and their values are an artefact of fitting it (a local change: --locate)",
                three_figures(scale * sb),
                three_figures(scale * sa),
                sb / ub,
                sa / ua,
                three_figures(scale * ub),
                three_figures(scale * ua),
            )
        })
    })
}

/// `x` to three significant figures in fixed notation: two scatters compared must show
/// their difference (0.00213 against 0.00205, not 0.002 against 0.002).
fn three_figures(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// Each parameter's status: an artefact where the later identification does not explain its
/// data (`unexplained`), undetermined where its relative standard error exceeds
/// [`PARAMETER_SE_LIMIT`], otherwise changed or unchanged by Holm's rule over the determined
/// ones at family-wise `alpha`.
pub(super) fn mark_parameters(p: &mut [ParameterChange], unexplained: bool, alpha: f64) {
    let determined = |p: &ParameterChange| p.ratio_se <= PARAMETER_SE_LIMIT * p.ratio;
    let pv: Vec<Option<f64>> = p
        .iter()
        .map(|p| determined(p).then(|| super::family::two_sided((p.ratio - 1.0) / p.ratio_se)))
        .collect();
    let changed = super::family::holm(&pv, alpha);
    for (p, changed) in p.iter_mut().zip(changed) {
        p.status = if unexplained {
            ParameterStatus::Artefact
        } else if !determined(p) {
            ParameterStatus::Undetermined
        } else if changed {
            ParameterStatus::Changed
        } else {
            ParameterStatus::Unchanged
        };
    }
}

/// A line per parameter whose change the data determine and Holm's rule calls significant
/// (the statuses of [`mark_parameters`]); one naming those not determined; or the sentence
/// saying why none is compared.
pub(super) fn parameter_sentences(c: &Comparison) -> Vec<String> {
    if let Some(why) = &c.parameters_unexplained {
        return (!c.parameters.is_empty())
            .then(|| format!("{}: {why}.", c.name))
            .into_iter()
            .collect();
    }
    let mut v = Vec::new();
    let mut loose = Vec::new();
    for p in &c.parameters {
        match p.status {
            ParameterStatus::Undetermined => loose.push(format!(
                "{} (± {:.0} %)",
                p.path,
                100.0 * p.ratio_se / p.ratio
            )),
            ParameterStatus::Changed => v.push(format!(
                "{}: {} is {:.0} ± {:.0} % of the baseline's.",
                c.name,
                p.path,
                100.0 * p.ratio,
                100.0 * p.ratio_se
            )),
            ParameterStatus::Unchanged | ParameterStatus::Artefact => {}
        }
    }
    if !loose.is_empty() {
        v.push(format!(
            "{}: {} not compared: the data determine the ratio to worse than {:.0} %.",
            c.name,
            loose.join(", "),
            100.0 * PARAMETER_SE_LIMIT
        ));
    }
    v
}

#[cfg(test)]
mod tests {
    use super::three_figures;

    #[test]
    fn scatters_are_printed_to_three_significant_figures() {
        assert_eq!(three_figures(0.0021349), "0.00213");
        assert_eq!(three_figures(0.0020), "0.00200");
        assert_eq!(three_figures(1.2345), "1.23");
        assert_eq!(three_figures(123.45), "123");
        assert_eq!(three_figures(0.0), "0");
    }
}
