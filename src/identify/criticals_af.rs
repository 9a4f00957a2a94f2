//! The model's amplification factor as a run-up measures it: API 684's half-power AF =
//! N_c/(N₂ − N₁) of the model's own unbalance response at the probe, not 1/(2ζ) of its
//! damped root.
//!
//! The two differ wherever the probe sees more than the one mode: the other modes' shares
//! move the half-power speeds (on the two-disk rotor of the run-up trial, 1/(2ζ) = 18.06 and
//! the half-power AFs at the two probes 18.0 and 17.85), and the half-power method itself
//! departs from 1/(2ζ) as ζ grows. Fitting a bearing's damping to the measured AF against
//! 1/(2ζ) put its stiffness 3.5 % (5.5 standard errors) off with no warning; against the
//! same quantity computed the same way, the AF carries the damping and the speed the
//! stiffness.

use crate::model::campbell::CriticalSpeed;
use crate::model::campbell::RAD_S_PER_RPM;
use crate::model::unbalance::{unbalance_response, Unbalance};
use crate::model::{ExactSolver, ModelError, Rotor, SearchLimit};
use crate::order::grid_half_power_af;
use num_complex::Complex64;

/// Phasors averaged by the run-up's critical search (`order::CriticalOptions`' default).
const SMOOTHING_POINTS: usize = 5;

/// The AF the run-up's half-power steps give on the model's response Ωⁿ W at `position_m`
/// sampled on the measured points' speeds `grid_rpm` around the critical, the grid scaled by
/// `scale` (the model's peak over the measured one, so that the model's peak falls among its
/// points as the measured one did: 1 at the fit's solution): `None` where the grid does not
/// hold both half-power points of the model's response (the caller then uses
/// [`half_power_af`]).
///
/// # Errors
/// As [`unbalance_response`].
pub fn grid_af(
    rotor: &Rotor,
    (unbalance_m, position_m): (f64, f64),
    derivatives: u32,
    grid_rpm: &[f64],
    scale: f64,
) -> Result<Option<f64>, ModelError> {
    if grid_rpm.len() < 2 * SMOOTHING_POINTS {
        return Ok(None);
    }
    let unit = unit_unbalance(unbalance_m);
    let w: Vec<f64> = grid_rpm.iter().map(|n| n * scale * RAD_S_PER_RPM).collect();
    let r = unbalance_response(rotor, &unit, &[position_m], &w)?;
    // (iΩ)ⁿ W: the factor iⁿ turns every phasor alike, which the AF does not see.
    let pts: Vec<(f64, Complex64)> = w
        .iter()
        .zip(&r)
        .map(|(&wk, rk)| (wk / RAD_S_PER_RPM, rk[0] * wk.powi(derivatives as i32)))
        .collect();
    Ok(grid_half_power_af(&block_averaged(&pts), SMOOTHING_POINTS))
}

/// Each point's phasor as the run-up's block DFT sees it: averaged over its block, across
/// which the speed changes by the step to the next point (one point per block). Over a span
/// Δ the mean of a smooth a(N) is a + Δ²a''/24 + O(Δ⁴), and Δ²a'' is the second difference
/// on the grid. A block's averaging lowers a sharp peak: the exciter's coast-down in 12 s
/// (7 rpm per block) measures its AF 0.4 % below the response's on the grid, in 24 s 0.1 %,
/// in 48 s 0.02 %. The first and last points are left as they are (outside the band).
fn block_averaged(pts: &[(f64, Complex64)]) -> Vec<(f64, Complex64)> {
    let mut out = pts.to_vec();
    for k in 1..pts.len().saturating_sub(1) {
        out[k].1 += (pts[k + 1].1 - 2.0 * pts[k].1 + pts[k - 1].1) / 24.0;
    }
    out
}

/// A unit unbalance (1 kg m at 0°) at `position_m`: the AF does not depend on its amount or
/// angle.
fn unit_unbalance(position_m: f64) -> Unbalance {
    Unbalance {
        position_m,
        amount_kg_m: 1.0,
        angle_deg: 0.0,
    }
}

/// The half-power points of the model's response around a critical.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPower {
    /// The lower half-power speed N₁, rad/s.
    pub lower_rad_s: f64,
    /// The upper half-power speed N₂, rad/s.
    pub upper_rad_s: f64,
    /// N_c/(N₂ − N₁), N_c the peak speed given.
    pub amplification_factor: f64,
}

/// First step away from the peak, relative to its speed, and the factor each further step
/// grows by: the walk reaches a 2 % mode's half-power point (1 % away) in 3 steps and an 8 %
/// mode's (4 %) in 6, and never steps over more than a third of the distance walked.
const FIRST_STEP: f64 = 2e-3;
const GROWTH: f64 = 1.5;
/// At most this many steps each way (the last one 1.5³⁰ × 2e-3 ≈ 400 times the peak speed
/// away: the walk stops at the bounds below long before).
const MAX_STEPS: usize = 30;
/// The walk goes no lower than this share of the peak speed and no higher than its inverse
/// (a band that wide is an AF below 0.2, far from any critical API 684 rates).
const SPAN: f64 = 0.2;
/// The half-power speeds are located to this share of the peak speed (at most
/// [`MAX_REFINE`] regula falsi steps): the AF is then exact to 1e-9 of itself for a
/// half-power band of 5 % — far below the finite-difference steps of the fit.
const TOLERANCE: f64 = 1e-11;
const MAX_REFINE: usize = 100;

/// The half-power points and AF of the model's unbalance response amplitude Ωⁿ|W| at
/// `position_m` (unbalance at `unbalance_m`; `derivatives` n = 0, 1, 2 for a displacement,
/// velocity or acceleration probe) around its peak at `peak_rad_s` (from
/// [`crate::model::unbalance::response_peak`]): walking out from the peak in growing steps
/// until the amplitude falls below 1/√2 of the peak's, then regula falsi (Illinois) on
/// ln(amplitude) between the last two speeds — the measurement's definition (`order::critical`:
/// the first crossing of the peak's 1/√2 on each side). `None` where the amplitude does not
/// fall to 1/√2 on a side within the walk's span (no AF measured there either).
///
/// # Errors
/// As [`unbalance_response`].
pub fn half_power_af(
    rotor: &Rotor,
    (unbalance_m, position_m): (f64, f64),
    derivatives: u32,
    peak_rad_s: f64,
) -> Result<Option<HalfPower>, ModelError> {
    let unit = unit_unbalance(unbalance_m);
    let amp = |w: f64| -> Result<f64, ModelError> {
        let r = unbalance_response(rotor, &unit, &[position_m], &[w])?;
        Ok(r[0][0].norm() * w.powi(derivatives as i32))
    };
    let level = (amp(peak_rad_s)? / 2f64.sqrt()).ln();
    let f = |w: f64| -> Result<f64, ModelError> { Ok(amp(w)?.ln() - level) };
    let (Some(lower), Some(upper)) = (
        crossing(&f, peak_rad_s, -1.0)?,
        crossing(&f, peak_rad_s, 1.0)?,
    ) else {
        return Ok(None);
    };
    Ok(Some(HalfPower {
        lower_rad_s: lower,
        upper_rad_s: upper,
        amplification_factor: peak_rad_s / (upper - lower),
    }))
}

/// The first speed from `peak` in direction `side` (−1 below, +1 above) where `f` (ln of the
/// amplitude over the half-power level, positive at the peak) changes sign.
fn crossing(
    f: &impl Fn(f64) -> Result<f64, ModelError>,
    peak: f64,
    side: f64,
) -> Result<Option<f64>, ModelError> {
    let (lo_limit, hi_limit) = (SPAN * peak, peak / SPAN);
    let (mut inside, mut f_inside) = (peak, f(peak)?);
    let mut d = FIRST_STEP * peak;
    for _ in 0..MAX_STEPS {
        let w = peak + side * d;
        if !(lo_limit..=hi_limit).contains(&w) {
            return Ok(None);
        }
        let fw = f(w)?;
        if fw < 0.0 {
            return refine(f, (inside, f_inside), (w, fw), TOLERANCE * peak).map(Some);
        }
        (inside, f_inside) = (w, fw);
        d *= GROWTH;
    }
    Ok(None)
}

/// Regula falsi with the Illinois modification between `a` (f ≥ 0) and `b` (f < 0), to
/// `tol` in speed or [`MAX_REFINE`] steps.
fn refine(
    f: &impl Fn(f64) -> Result<f64, ModelError>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    tol: f64,
) -> Result<f64, ModelError> {
    let mut kept = 0i8;
    for _ in 0..MAX_REFINE {
        if (b - a).abs() < tol {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        let fc = f(c)?;
        if fc == 0.0 {
            return Ok(c);
        }
        if (fc < 0.0) == (fb < 0.0) {
            (b, fb) = (c, fc);
            // Illinois: an end kept twice running has its value halved, so the
            // secant does not creep up on the root from one side only.
            kept = kept.max(0) + 1;
            if kept >= 2 {
                fa *= 0.5;
            }
        } else {
            (a, fa) = (c, fc);
            kept = kept.min(0) - 1;
            if kept <= -2 {
                fb *= 0.5;
            }
        }
    }
    Ok(0.5 * (a + b))
}
/// The model's amplification factor at a critical where its response at the probe is not
/// known: 1/(2ζ) of the damped root there (`None` for undamped supports), the half-power AF
/// of a single mode in the limit of small ζ, not what a probe beside other modes measures.
///
/// # Errors
/// [`ModelError::Numerical`] when the damped root cannot be found.
pub fn model_af(rotor: &Rotor, c: &CriticalSpeed) -> Result<Option<f64>, ModelError> {
    if !rotor.is_damped() {
        return Ok(None);
    }
    let s = ExactSolver::spinning(rotor, c.speed_rad_s, c.whirl)?;
    let nf = s.natural_frequencies(SearchLimit::Band {
        fmin_hz: 0.0,
        fmax_hz: 1.5 * c.frequency_hz,
    })?;
    let Some(u) = nf.frequencies_hz.iter().copied().min_by(|a, b| {
        (a - c.frequency_hz)
            .abs()
            .total_cmp(&(b - c.frequency_hz).abs())
    }) else {
        return Ok(None);
    };
    let z = s.damped_root(u)?.damping_ratio;
    Ok((z > 0.0).then(|| 1.0 / (2.0 * z)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regula_falsi_finds_a_root_of_a_steep_function_within_its_limit() {
        let f = |w: f64| -> Result<f64, ModelError> { Ok((1.0 - w).powi(3) + 0.01 * (1.0 - w)) };
        let r = refine(&f, (0.0, f(0.0).unwrap()), (3.0, f(3.0).unwrap()), 1e-12).unwrap();
        assert!((r - 1.0).abs() < 1e-9, "{r}");
    }

    #[test]
    fn a_response_that_never_falls_to_half_power_has_no_crossing() {
        let f = |_: f64| -> Result<f64, ModelError> { Ok(1.0) };
        assert_eq!(crossing(&f, 100.0, -1.0).unwrap(), None);
        assert_eq!(crossing(&f, 100.0, 1.0).unwrap(), None);
    }
}
