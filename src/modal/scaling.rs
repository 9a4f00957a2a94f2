//! Modal scaling from a driving point: mass-normalised mode shapes from the residues of one row
//! (or column) of the FRF matrix that holds its diagonal term.
//!
//! For a structure with proportional damping and mass-normalised real shapes φ (unit modal
//! mass), the receptance is
//! H_x,jk(s) = Σ_r φ_jr φ_kr / ((s − λ_r)(s − λ_r*)), whose residue at λ_r = −σ_r + iω_d,r is
//! φ_jr φ_kr / (2iω_d,r) (Ewins, *Modal Testing*, 2000, §2.3). An accelerance is s² H_x, and
//! the residue of s² f(s) at a simple pole is λ² times f's: an accelerance residue A_jk gives
//! φ_j φ_k = 2iω_d A_jk / λ². At the driving point (j = k) this is φ_j², so
//! φ_j = √(2iω_d A_jj / λ²) and every other point follows as φ_k = (2iω_d A_jk / λ²) / φ_j.
//! The units are those of the FRFs: accelerance in (m/s²)/N gives φ in 1/√kg.

use num_complex::Complex64;

/// How the FRFs the residues come from relate the response to the force.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrfKind {
    /// Displacement per force, e.g. m/N.
    Receptance,
    /// Velocity per force, e.g. (m/s)/N.
    Mobility,
    /// Acceleration per force, e.g. (m/s²)/N: what an accelerometer and a hammer give.
    Accelerance,
}

impl FrfKind {
    /// The kind of an FRF whose response is in `response_unit` and force in `force_unit`,
    /// where both are SI (m, m/s or m/s², and N): the units mass-normalised shapes in 1/√kg
    /// need. `None` for anything else (g, V, mm/s, no unit given).
    pub fn from_si_units(response_unit: &str, force_unit: &str) -> Option<FrfKind> {
        let squash = |u: &str| u.trim().replace([' ', '[', ']'], "").to_ascii_lowercase();
        if squash(force_unit) != "n" {
            return None;
        }
        match squash(response_unit).as_str() {
            "m" => Some(FrfKind::Receptance),
            "m/s" | "ms^-1" | "ms-1" => Some(FrfKind::Mobility),
            "m/s^2" | "m/s²" | "m/s2" | "m/s/s" | "ms^-2" | "ms-2" => Some(FrfKind::Accelerance),
            _ => None,
        }
    }

    /// The power of s that turns a receptance into this kind (0, 1, 2).
    fn power(self) -> i32 {
        match self {
            FrfKind::Receptance => 0,
            FrfKind::Mobility => 1,
            FrfKind::Accelerance => 2,
        }
    }
}

/// The mass-normalised shape of one mode at the points of a row of residues: `residues[k]`
/// of the FRF between the reference point and point k (in the FRFs' unit × rad/s, as
/// [`lsfd`](super::lsfd) fits them), `driving` the index of the reference point's own FRF,
/// `lambda` the structure's pole (−σ + iω_d, rad/s: the response window's decay removed).
///
/// Returns φ at every point, the reference's real and positive (the global sign of a mode is
/// free). For a real (normal) mode the imaginary parts are small; their size against the real
/// parts is the shape's departure from proportional damping. `None` when the pole has no
/// oscillation (ω_d ≤ 0), the index is out of range or the driving residue is zero.
pub fn mass_normalised(
    residues: &[Complex64],
    driving: usize,
    lambda: Complex64,
    kind: FrfKind,
) -> Option<Vec<Complex64>> {
    let omega_d = lambda.im;
    let a_dd = *residues.get(driving)?;
    if !(omega_d > 0.0) || a_dd.norm() == 0.0 || !lambda.is_finite() {
        return None;
    }
    // φ_j φ_k = 2iω_d R_jk / λ^p for an FRF of kind s^p H_x.
    let to_product =
        |r: Complex64| Complex64::new(0.0, 2.0 * omega_d) * r / lambda.powi(kind.power());
    let phi_ref = to_product(a_dd).sqrt();
    // The principal root has a non-negative real part; a driving-point product that is
    // negative real (a residue of the wrong sign: a non-physical pole) gives an imaginary root,
    // kept as it is so that the caller sees it.
    Some(residues.iter().map(|&r| to_product(r) / phi_ref).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Residues of a 2-point accelerance row built from known mass-normalised shapes give those
    /// shapes back to rounding.
    #[test]
    fn known_shapes_come_back_from_their_accelerance_residues() {
        let (fn_hz, zeta) = (173.4, 0.008);
        let wn = 2.0 * std::f64::consts::PI * fn_hz;
        let lambda = Complex64::new(-zeta * wn, wn * (1.0 - zeta * zeta).sqrt());
        let phi = [0.031, -0.012, 0.0215]; // 1/√kg; point 0 is the driving point
        let residues: Vec<Complex64> = phi
            .iter()
            .map(|p| phi[0] * p / Complex64::new(0.0, 2.0 * lambda.im) * lambda * lambda)
            .collect();
        let got = mass_normalised(&residues, 0, lambda, FrfKind::Accelerance).unwrap();
        for (g, p) in got.iter().zip(phi) {
            assert!((g.re - p).abs() < 1e-15 && g.im.abs() < 1e-15, "{g} vs {p}");
        }
    }

    #[test]
    fn only_si_units_name_a_kind() {
        assert_eq!(
            FrfKind::from_si_units("m/s^2", "N"),
            Some(FrfKind::Accelerance)
        );
        assert_eq!(
            FrfKind::from_si_units(" [m/s²] ", "n"),
            Some(FrfKind::Accelerance)
        );
        assert_eq!(FrfKind::from_si_units("m/s", "N"), Some(FrfKind::Mobility));
        assert_eq!(FrfKind::from_si_units("g", "N"), None);
        assert_eq!(FrfKind::from_si_units("m/s^2", "lbf"), None);
        assert_eq!(FrfKind::from_si_units("", ""), None);
    }

    /// The kinds differ by powers of λ only: the same shapes from receptance residues.
    #[test]
    fn receptance_residues_scale_alike() {
        let lambda = Complex64::new(-3.0, 600.0);
        let phi = [0.5, 0.25];
        let residues: Vec<Complex64> = phi
            .iter()
            .map(|p| phi[0] * p / Complex64::new(0.0, 2.0 * lambda.im))
            .collect();
        let got = mass_normalised(&residues, 0, lambda, FrfKind::Receptance).unwrap();
        assert!((got[1].re - 0.25).abs() < 1e-15);
        assert!(mass_normalised(&residues, 2, lambda, FrfKind::Receptance).is_none());
        assert!(
            mass_normalised(&residues, 0, Complex64::new(-1.0, 0.0), FrfKind::Mobility).is_none()
        );
    }
}
