//! The model's unbalance response fitted to a measured Bode plot: least squares in the
//! unbalance, in which the response is linear.

use crate::model::campbell::RAD_S_PER_RPM;
use crate::model::{unbalance_response, ModelError, Rotor, Unbalance};
use num_complex::Complex64;

/// The model's unbalance response fitted to one channel's measured 1× phasors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BodeComparison {
    /// The channel.
    pub channel: String,
    /// Where it measures, m from the shaft's left end.
    pub position_m: f64,
    /// The unbalance (kg m) at the stated position that fits the measured phasors best in
    /// least squares (the model's response is linear in it).
    pub unbalance_kg_m: f64,
    /// Its angle, degrees (heavy spot after the keyphasor mark, against the rotation).
    pub unbalance_angle_deg: f64,
    /// RMS of measured − fitted model phasors over the RMS of the measured ones, %.
    pub residual_pct: f64,
    /// The fitted model's amplitude at each compared speed: (rpm, amplitude, phase lag °).
    pub model: Vec<(f64, f64, f64)>,
}

/// Fits the model's response at `position_m` to a unit unbalance at `unbalance_m` to
/// `measured` (rpm, phasor in SI: m, m/s or m/s² for `derivatives` 0, 1, 2), at most
/// `max_points` of them evenly taken. A `y` channel sees Im(W e^{iθ}) = Re(−iW e^{iθ}); a
/// velocity or acceleration probe (iΩ)ⁿ W (the derivative of Re(W e^{iθ}) at a quasi-steady
/// speed).
///
/// # Errors
/// As [`unbalance_response`].
pub fn compare_bode(
    rotor: &Rotor,
    channel: &str,
    (unbalance_m, position_m): (f64, f64),
    (y, derivatives): (bool, u32),
    measured: &[(f64, Complex64)],
    max_points: usize,
) -> Result<BodeComparison, ModelError> {
    let step = measured.len().div_ceil(max_points.max(1)).max(1);
    let pts: Vec<(f64, Complex64)> = measured.iter().step_by(step).copied().collect();
    let speeds: Vec<f64> = pts.iter().map(|p| p.0 * RAD_S_PER_RPM).collect();
    let unit = Unbalance {
        position_m: unbalance_m,
        amount_kg_m: 1.0,
        angle_deg: 0.0,
    };
    let turn = if y {
        Complex64::new(0.0, -1.0)
    } else {
        Complex64::new(1.0, 0.0)
    };
    let h: Vec<Complex64> = unbalance_response(rotor, &unit, &[position_m], &speeds)?
        .into_iter()
        .zip(&speeds)
        .map(|(r, w)| r[0] * turn * Complex64::new(0.0, *w).powu(derivatives))
        .collect();
    let hh: f64 = h.iter().map(|z| z.norm_sqr()).sum();
    let s = if hh > 0.0 {
        h.iter()
            .zip(&pts)
            .map(|(z, p)| z.conj() * p.1)
            .sum::<Complex64>()
            / hh
    } else {
        Complex64::new(0.0, 0.0)
    };
    let res: f64 = h
        .iter()
        .zip(&pts)
        .map(|(z, p)| (p.1 - s * z).norm_sqr())
        .sum();
    let tot: f64 = pts.iter().map(|p| p.1.norm_sqr()).sum();
    Ok(BodeComparison {
        channel: channel.to_string(),
        position_m,
        unbalance_kg_m: s.norm(),
        // The unbalance's force is U e^{−iβ}: its phasor's argument is −β.
        unbalance_angle_deg: -s.arg().to_degrees(),
        residual_pct: 100.0 * (res / tot.max(1e-300)).sqrt(),
        model: h
            .iter()
            .zip(&pts)
            .map(|(z, p)| (p.0, (s * z).norm(), -(s * z).arg().to_degrees()))
            .collect(),
    })
}
