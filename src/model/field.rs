//! The field equations of one zone as a first-order system (the state-space form of eq. 14-17)
//! and the dynamic stiffness of a stretch of it.
//!
//! State of one beam: deflection W, rotation Φ, shear force V = κGA(W' − Φ), bending moment
//! M = EIΦ'. With harmonic motion at ω and contact springs to a partner beam (W_o, Φ_o):
//!
//! ```text
//! W' = Φ + V/κGA          V' = (k_w − ρAω²) W − k_w W_o
//! Φ' = M/EI               M' = −V + (k_θ − ρIω²) Φ − k_θ Φ_o
//! ```
//!
//! which is the paper's eq. (1) at Ω = 0 with eq. (4-5). On a rotor spinning at Ω, whirling
//! at ω in the complex whirl coordinate W = W_x + i W_y (isotropic supports), the gyroscopic
//! moment ρJ_pΩω adds to the rotary term: ρIω² becomes ρIω² − ρJ_pΩω = ρI(ω² − 2Ωω), since
//! J_p = 2I for every axisymmetric section (see [`Harmonic`]). The state is scaled by the stretch
//! length l and a reference stiffness EI_r (Ŵ = W/l, V̂ = V l²/EI_r, M̂ = M l/EI_r) and the
//! coordinate by ξ = x/l, so that every entry of the system matrix is a dimensionless number of
//! moderate size.

use super::expm::expm;
use super::rotor::Contact;
use super::section::BeamProperties;
use super::transfer::transfer_single;
use super::transfer_coupled::transfer_coupled;
use super::zone::Zone;
use nalgebra::{ComplexField, SMatrix, SVector};
use num_complex::Complex64;

/// The scalar of a field computation: f64 for real frequencies, Complex64 for the damped
/// (complex) whirl roots.
pub(crate) trait Scalar: ComplexField<RealField = f64> + Copy {
    /// (C(μ), S(μ)) = (cosh √μ, sinh √μ / √μ), the even entire functions whose interpolant
    /// at Â²'s eigenvalues is the transfer matrix ([`super::transfer`]); cos and sin/· for
    /// real μ < 0.
    fn even_pair(self) -> (Self, Self);
}

impl Scalar for f64 {
    fn even_pair(self) -> (f64, f64) {
        let r = self.abs().sqrt();
        if r == 0.0 {
            (1.0, 1.0)
        } else if self > 0.0 {
            (r.cosh(), r.sinh() / r)
        } else {
            let (sin, cos) = r.sin_cos();
            (cos, sin / r)
        }
    }
}

impl Scalar for Complex64 {
    fn even_pair(self) -> (Complex64, Complex64) {
        let r = self.sqrt();
        if r == Complex64::new(0.0, 0.0) {
            (Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0))
        } else {
            (r.cosh(), r.sinh() / r)
        }
    }
}

/// The harmonic motion the field equations are written for: whirl frequency ω > 0 and the
/// signed spin γ (rad/s): γ = +Ω for forward whirl, −Ω for backward whirl, 0 at rest.
///
/// Translational inertia enters as ω², rotary inertia as ω² − (J_p/I)γω (the complex whirl
/// coordinate turns the gyroscopic moment into a real, symmetric term).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Harmonic {
    pub omega: f64,
    pub gyro: f64,
}

impl Harmonic {
    pub fn still(omega: f64) -> Harmonic {
        Harmonic { omega, gyro: 0.0 }
    }
    /// Factor of the translational inertia, rad²/s².
    pub fn translational(&self) -> f64 {
        self.omega * self.omega
    }
    /// Factor of a distributed rotary inertia ρI (polar ρJ_p = 2ρI), rad²/s².
    pub fn rotary(&self) -> f64 {
        self.omega * self.omega - 2.0 * self.gyro * self.omega
    }
    /// The term of a rigid disk: −I_d ω² + I_p γ ω (N m per rad).
    pub fn disk(&self, diametral: f64, polar: f64) -> f64 {
        -diametral * self.omega * self.omega + polar * self.gyro * self.omega
    }
}

/// A damped whirl root candidate μ = ω_d + iσ (e^{iμt} in the whirl coordinate) with the
/// signed spin γ: translational inertia enters as μ², rotary as μ² − 2γμ, exactly as
/// [`Harmonic`] with ω → μ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ComplexHarmonic {
    pub mu: Complex64,
    pub gyro: f64,
}

/// The inertia factors (translational, rotary) of a harmonic motion, in its scalar.
pub(crate) trait Inertia<T: Scalar>: Copy {
    fn factors(&self) -> (T, T);
    /// The dynamic stiffness of a rigid point mass and disk: (−mω², −I_dω² + I_pγω).
    fn point(&self, mass: f64, diametral: f64, polar: f64) -> (T, T);
}

impl Inertia<f64> for Harmonic {
    fn factors(&self) -> (f64, f64) {
        (self.translational(), self.rotary())
    }
    fn point(&self, mass: f64, diametral: f64, polar: f64) -> (f64, f64) {
        (-(mass * self.translational()), self.disk(diametral, polar))
    }
}

impl Inertia<Complex64> for ComplexHarmonic {
    fn factors(&self) -> (Complex64, Complex64) {
        let m2 = self.mu * self.mu;
        (m2, m2 - 2.0 * self.gyro * self.mu)
    }
    fn point(&self, mass: f64, diametral: f64, polar: f64) -> (Complex64, Complex64) {
        let m2 = self.mu * self.mu;
        (
            -(m2 * mass),
            -(m2 * diametral) + self.mu * (polar * self.gyro),
        )
    }
}

/// Scaled system matrix of one beam's 4 fields; `partner` carries the contact springs.
#[allow(clippy::too_many_arguments)]
fn fill_beam<T: Scalar, const N: usize>(
    a: &mut SMatrix<T, N, N>,
    b: &BeamProperties,
    offset: usize,
    half: usize,
    partner: Option<(usize, Contact)>,
    l: f64,
    ei_ref: f64,
    (tr, rot): (T, T),
) {
    let r = |x: f64| T::from_real(x);
    let (w, phi, v, m) = (offset, offset + 1, half + offset, half + offset + 1);
    a[(w, phi)] = r(1.0);
    if b.kga.is_finite() {
        a[(w, v)] = r(ei_ref / (b.kga * l * l));
    }
    a[(phi, m)] = r(ei_ref / b.ei);
    let l4 = l.powi(4) / ei_ref;
    let l2 = l * l / ei_ref;
    let (kw, kt) = partner.map_or((0.0, 0.0), |(_, c)| (c.k_w, c.k_theta));
    a[(v, w)] = (r(kw) - tr * r(b.rho_a)) * r(l4);
    a[(m, phi)] = (r(kt) - rot * r(b.rho_i)) * r(l2);
    a[(m, v)] = r(-1.0);
    if let Some((o, _)) = partner {
        a[(v, o)] = r(-l4 * kw);
        a[(m, o + 1)] = r(-l2 * kt);
    }
}

/// Scaled system matrix Â(ω) of a single-beam zone (state [Ŵ, Φ, V̂, M̂]).
pub(crate) fn system_single<T: Scalar>(
    b: &BeamProperties,
    l: f64,
    ei_ref: f64,
    h: impl Inertia<T>,
) -> SMatrix<T, 4, 4> {
    let mut a = SMatrix::<T, 4, 4>::zeros();
    fill_beam(&mut a, b, 0, 2, None, l, ei_ref, h.factors());
    a
}

/// Scaled system matrix Â(ω) of a coupled zone (state [Ŵs, Φs, Ŵa, Φa, V̂s, M̂s, V̂a, M̂a]).
pub(crate) fn system_coupled<T: Scalar>(
    s: &BeamProperties,
    a_: &BeamProperties,
    c: Contact,
    l: f64,
    ei_ref: f64,
    h: impl Inertia<T>,
) -> SMatrix<T, 8, 8> {
    let mut a = SMatrix::<T, 8, 8>::zeros();
    fill_beam(&mut a, s, 0, 4, Some((2, c)), l, ei_ref, h.factors());
    fill_beam(&mut a, a_, 2, 4, Some((0, c)), l, ei_ref, h.factors());
    a
}

/// Dynamic stiffness from a scaled transfer matrix T̂ = [[T11, T12], [T21, T22]] (blocks H×H):
/// the end forces [−p(0); p(l)] in terms of the end displacements [u(0); u(l)].
/// `None` at a clamped-clamped natural frequency of the stretch (T12 singular).
fn stiffness_from_transfer<T: Scalar, const N: usize, const H: usize>(
    t: &SMatrix<T, N, N>,
) -> Option<SMatrix<T, N, N>> {
    debug_assert_eq!(N, 2 * H);
    let t11: SMatrix<T, H, H> = t.fixed_view::<H, H>(0, 0).into_owned();
    let t12: SMatrix<T, H, H> = t.fixed_view::<H, H>(0, H).into_owned();
    let t21: SMatrix<T, H, H> = t.fixed_view::<H, H>(H, 0).into_owned();
    let t22: SMatrix<T, H, H> = t.fixed_view::<H, H>(H, H).into_owned();
    let inv = t12.try_inverse()?;
    let a = inv * t11;
    let mut k = SMatrix::<T, N, N>::zeros();
    k.fixed_view_mut::<H, H>(0, 0).copy_from(&a);
    k.fixed_view_mut::<H, H>(0, H).copy_from(&(-inv));
    k.fixed_view_mut::<H, H>(H, 0).copy_from(&(t21 - t22 * a));
    k.fixed_view_mut::<H, H>(H, H).copy_from(&(t22 * inv));
    // Reciprocity makes K symmetric (complex symmetric when damped); averaging removes the
    // rounding asymmetry.
    Some((k + k.transpose()) * T::from_real(0.5))
}

/// Physical dynamic stiffness (N/m, N, N m) of a stretch of length `l` of `zone` for `h`,
/// in the dof order [u(0); u(l)] with u = [W, Φ] (single) or [Ws, Φs, Wa, Φa] (coupled).
#[derive(Debug, Clone)]
pub(crate) enum ElementStiffness<T: Scalar = f64> {
    Single(SMatrix<T, 4, 4>),
    /// Boxed: a long rotor's per-zone list is mostly single stretches, and an unboxed 8×8
    /// made every entry four times the size (memory traffic in every Sturm count).
    Coupled(Box<SMatrix<T, 8, 8>>),
}

pub(crate) fn element_stiffness<T: Scalar>(
    zone: &Zone,
    l: f64,
    h: impl Inertia<T>,
) -> Option<ElementStiffness<T>> {
    let ei_ref = zone.shaft.props.ei;
    let c = ei_ref / l.powi(3);
    match &zone.sleeve {
        None => {
            let a = system_single(&zone.shaft.props, l, ei_ref, h);
            let t = transfer_single(&a).unwrap_or_else(|| expm(&a));
            let mut k = stiffness_from_transfer::<T, 4, 2>(&t)?;
            unscale(&mut k, l, c);
            Some(ElementStiffness::Single(k))
        }
        Some((_, sl, contact)) => {
            let a = system_coupled(&zone.shaft.props, &sl.props, *contact, l, ei_ref, h);
            let t = transfer_coupled(&a).unwrap_or_else(|| expm(&a));
            let mut k = stiffness_from_transfer::<T, 8, 4>(&t)?;
            unscale(&mut k, l, c);
            Some(ElementStiffness::Coupled(Box::new(k)))
        }
    }
}

/// K = (EI_r/l³) D K̂ D with D = diag(1, l, 1, l, …).
fn unscale<T: Scalar, const N: usize>(k: &mut SMatrix<T, N, N>, l: f64, c: f64) {
    for i in 0..N {
        for j in 0..N {
            let di = if i % 2 == 1 { l } else { 1.0 };
            let dj = if j % 2 == 1 { l } else { 1.0 };
            k[(i, j)] *= T::from_real(c * di * dj);
        }
    }
}

/// The physical states [W, Φ, V, M] (per beam, shaft first) at fractions `xi` of a stretch,
/// for each of the left-end physical states `s0s` (layout [u; p] as in the scaled system): each
/// fraction's exponential is formed once and applied to every state, a list of states per
/// entry of `s0s`.
///
/// The part ξl of the stretch is a stretch of its own: its system matrix is the zone's at
/// length ξl (so that the closed forms of [`super::transfer`] and [`super::transfer_coupled`],
/// which read the unit entries of that pattern, apply), the states scaled by ξl.
pub(crate) fn states_along_each(
    zone: &Zone,
    l: f64,
    harmonic: Harmonic,
    s0s: &[&[f64]],
    xi: &[f64],
) -> Vec<Vec<Vec<f64>>> {
    let ei_ref = zone.shaft.props.ei;
    let h = s0s.first().map_or(0, |s| s.len() / 2);
    let mut out: Vec<Vec<Vec<f64>>> = s0s.iter().map(|_| Vec::with_capacity(xi.len())).collect();
    for &x in xi {
        let lx = x * l;
        if lx <= 0.0 {
            for (s0, o) in s0s.iter().zip(out.iter_mut()) {
                o.push(s0[..2 * h].to_vec());
            }
            continue;
        }
        let scale = state_scale(h, lx, ei_ref);
        match &zone.sleeve {
            None => {
                let a = system_single(&zone.shaft.props, lx, ei_ref, harmonic);
                let t = transfer_single(&a).unwrap_or_else(|| expm(&a));
                apply(&t, s0s, &scale, &mut out);
            }
            Some((_, sl, contact)) => {
                let a =
                    system_coupled(&zone.shaft.props, &sl.props, *contact, lx, ei_ref, harmonic);
                let t = transfer_coupled(&a).unwrap_or_else(|| expm(&a));
                apply(&t, s0s, &scale, &mut out);
            }
        }
    }
    out
}

/// Factors from the physical state [u; p] (h entries each) to the scaled state of a stretch
/// of length `l`: Ŵ = W/l, Φ, V̂ = V l²/EI_r, M̂ = M l/EI_r.
fn state_scale(h: usize, l: f64, ei_ref: f64) -> Vec<f64> {
    (0..2 * h)
        .map(|i| {
            let within = i % h;
            if i < h {
                if within % 2 == 0 {
                    1.0 / l
                } else {
                    1.0
                }
            } else if within % 2 == 0 {
                l * l / ei_ref
            } else {
                l / ei_ref
            }
        })
        .collect()
}

/// The transfer matrix `t` applied to each physical state of `s0s` through the scaling
/// `scale`, each result pushed to its list in `out`.
fn apply<const N: usize>(
    t: &SMatrix<f64, N, N>,
    s0s: &[&[f64]],
    scale: &[f64],
    out: &mut [Vec<Vec<f64>>],
) {
    for (s0, o) in s0s.iter().zip(out.iter_mut()) {
        let z0 = SVector::<f64, N>::from_iterator((0..N).map(|i| s0[i] * scale[i]));
        let z = t * z0;
        o.push((0..N).map(|i| z[i] / scale[i]).collect());
    }
}
