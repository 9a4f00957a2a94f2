//! The exact (mesh-free) solver: natural frequencies of a multi-stepped Timoshenko rotor with
//! sleeves, stations and end springs, without misses and without ghosts.
//!
//! # Method
//! Each zone's field equations (see `field`) are integrated exactly by the transfer matrix
//! exp(Â), which needs no eigenvector basis and so is immune to the defective points where the
//! paper's eq. (18) basis collapses. From the transfer matrices follow exact dynamic stiffness
//! matrices K(ω) of the zones, assembled over the zone-end displacements: the continuity of W, Φ,
//! M and V (eq. A7-A9) and the end conditions (eq. 25-26) hold by construction, so the real
//! symmetric K(ω) is equivalent to the paper's Q(ω) (det K = 0 exactly at the natural
//! frequencies).
//!
//! Roots are counted with the Wittrick–Williams theorem: the number of natural frequencies
//! below ω is J(ω) = Σ J₀ + s{K(ω)}, where s{K} is the number of negative pivots of K's LDLᵀ
//! factorisation and J₀ the clamped-clamped natural frequencies of each stretch below ω. Zones
//! are cut into stretches short enough that a rigorous Rayleigh-quotient bound puts their first
//! clamped-clamped frequency above the search band, so J₀ = 0. Bisection on J isolates every
//! root (close pairs cannot merge), and Brent's method on the sign-changing det K polishes each
//! to ~1e-13 relative.

use super::band::SymmetricBand;
use super::error::ModelError;
use super::field::{
    element_stiffness, states_along_each, ComplexHarmonic, ElementStiffness, Harmonic, Inertia,
    Scalar,
};
pub(crate) use super::mesh::{Element, Mesh};
use super::rigid::{rigid_body_modes, RigidMotion};
use super::roots::brent;
use super::roots::BrentError;
use super::rotor::Rotor;
pub use super::search::{NaturalFrequencies, SearchLimit, Whirl, MAX_MODE_COUNT};
use super::zone::{Layout, PointTerms, Zone};
use crate::setting::Setting;
use nalgebra::DVector;
use num_complex::Complex64;
use std::f64::consts::PI;

pub(crate) use super::factor::Factor;

/// The exact solver for one rotor; borrows the rotor, plans once, evaluates many frequencies.
///
/// At rest ([`ExactSolver::new`]) it finds the natural frequencies of one lateral plane. Spinning
/// ([`ExactSolver::spinning`]) it finds the whirl frequencies of one direction: in the complex
/// whirl coordinate the gyroscopic term stays real and symmetric (see `field::Harmonic`), the
/// problem K − ω²M ± ωΩG is hyperbolic (G ≥ 0, K ≥ 0), and the Wittrick–Williams count still
/// holds for ω > 0: each forward (backward) whirl frequency is a min–max value of the positive
/// root of x*(K − ω²M ± ωΩG)x = 0, so the negative pivots of K(ω) count the roots below ω.
#[derive(Debug, Clone)]
pub struct ExactSolver<'r> {
    rotor: &'r Rotor,
    pub(crate) layout: Layout,
    /// Roots at ω = 0 (rigid-body modes that stay at zero for this whirl direction).
    rigid: usize,
    /// Signed spin γ: +Ω forward, −Ω backward, rad/s.
    pub(crate) gyro: f64,
}

impl<'r> ExactSolver<'r> {
    /// A solver for `rotor` at rest: its zones and rigid-body count computed once.
    pub fn new(rotor: &'r Rotor) -> ExactSolver<'r> {
        let layout = Layout::new(rotor);
        let rigid = rigid_body_modes(rotor, &layout, RigidMotion::Any);
        ExactSolver {
            rotor,
            layout,
            rigid,
            gyro: 0.0,
        }
    }

    /// The solver for whirl in direction `whirl` on the rotor spinning at `spin_rad_s` (≥ 0).
    ///
    /// Gyroscopic moments come from the distributed polar inertia ρJ_p = 2ρI of the shaft and
    /// sleeves (so none when the rotor's theory turns rotary inertia off) and from the stations'
    /// `polar_inertia_kg_m2`. Supports are isotropic (the springs act alike in both planes).
    /// A free rotor's rigid tilt becomes a forward precession at a positive frequency; rigid
    /// translations stay at zero.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] for a speed that is negative or not finite.
    pub fn spinning(
        rotor: &'r Rotor,
        spin_rad_s: f64,
        whirl: Whirl,
    ) -> Result<ExactSolver<'r>, ModelError> {
        if !(spin_rad_s.is_finite() && spin_rad_s >= 0.0) {
            return Err(ModelError::invalid(
                "spin",
                "a finite speed >= 0 rad/s",
                format!("{spin_rad_s} rad/s"),
            ));
        }
        let mut s = ExactSolver::new(rotor);
        if spin_rad_s > 0.0 {
            s.gyro = whirl.signed(spin_rad_s);
            if whirl == Whirl::Forward {
                // For ω → 0⁺ the term +ωΩG outweighs −ω²M on every rigid motion that tilts a
                // body with polar inertia: only pure translations stay counted at zero.
                s.rigid = rigid_body_modes(rotor, &s.layout, RigidMotion::Translation);
            }
        }
        Ok(s)
    }

    /// The same rotor and direction at another signed spin γ (the rigid count of the direction
    /// is kept: it does not depend on the speed once Ω > 0).
    pub(crate) fn with_gyro(&self, gyro: f64) -> ExactSolver<'r> {
        ExactSolver {
            rotor: self.rotor,
            layout: self.layout.clone(),
            rigid: self.rigid,
            gyro,
        }
    }

    /// The harmonic motion at whirl frequency `omega` for this solver's spin and direction.
    pub(crate) fn harmonic(&self, omega: f64) -> Harmonic {
        Harmonic {
            omega,
            gyro: self.gyro,
        }
    }

    /// The rotor solved.
    pub fn rotor(&self) -> &Rotor {
        self.rotor
    }

    /// The stretches of constant coefficients, left to right.
    pub fn zones(&self) -> &[Zone] {
        &self.layout.zones
    }

    /// Zero-frequency modes: 2 per body free of supports and contact, fewer with springs.
    pub fn rigid_body_modes(&self) -> usize {
        self.rigid
    }

    /// Assembles K(ω) in banded storage.
    pub(crate) fn stiffness(
        &self,
        mesh: &Mesh,
        omega: f64,
    ) -> Result<SymmetricBand<f64>, ModelError> {
        let h = self.harmonic(omega);
        self.assemble(mesh, h, omega, |t| {
            let (m, d) = h.point(t.mass, t.inertia, t.polar);
            (t.k_w + m, t.k_theta + d)
        })
    }

    /// The complex dynamic stiffness K(μ) of the damped spinning rotor at a complex whirl
    /// frequency μ = ω_d + iσ, with the support damping scaled by `damping_scale` (0..=1, for
    /// continuation from the undamped roots): supports add k + iμc, disks −I_dμ² + I_pγμ.
    pub(crate) fn stiffness_damped(
        &self,
        mesh: &Mesh,
        mu: Complex64,
        damping_scale: f64,
    ) -> Result<SymmetricBand<Complex64>, ModelError> {
        let h = ComplexHarmonic {
            mu,
            gyro: self.gyro,
        };
        let i = Complex64::new(0.0, 1.0);
        self.assemble(mesh, h, mu.re, |t| {
            let (m, d) = h.point(t.mass, t.inertia, t.polar);
            (
                t.k_w + i * mu * (damping_scale * t.c_w) + m,
                t.k_theta + i * mu * (damping_scale * t.c_theta) + d,
            )
        })
    }

    fn assemble<T: Scalar>(
        &self,
        mesh: &Mesh,
        h: impl Inertia<T>,
        omega: f64,
        point: impl Fn(&PointTerms) -> (T, T),
    ) -> Result<SymmetricBand<T>, ModelError> {
        let stiffness = self.stretch_matrices(mesh, h, omega, |_| None)?;
        self.scatter(mesh, &stiffness, point)
    }

    /// One stretch stiffness per kind of zone (indexed by the kind's first zone; `None` for
    /// the other zones); `known(kind)` may supply one that is already computed.
    pub(crate) fn stretch_matrices<T: Scalar>(
        &self,
        mesh: &Mesh,
        h: impl Inertia<T>,
        omega: f64,
        known: impl Fn(usize) -> Option<ElementStiffness<T>>,
    ) -> Result<Vec<Option<ElementStiffness<T>>>, ModelError> {
        let mut stiffness: Vec<Option<ElementStiffness<T>>> =
            (0..mesh.zone_elements.len()).map(|_| None).collect();
        for zi in 0..mesh.zone_elements.len() {
            let kind = mesh.zone_kind[zi];
            if stiffness[kind].is_none() {
                if let Some(k) = known(kind) {
                    stiffness[kind] = Some(k);
                    continue;
                }
                let zone = &self.layout.zones[kind];
                let l = mesh.elements[mesh.zone_elements[kind].0].length_m;
                stiffness[kind] = Some(element_stiffness(zone, l, h).ok_or_else(|| {
                    ModelError::Numerical(format!(
                        "the transfer matrix of zone {kind} ({:.4} m to {:.4} m) is singular at {:.6} Hz; this should not happen below the planned band ({:.3} Hz)",
                        zone.x0_m, zone.x1_m, omega / (2.0 * PI), mesh.omega_plan / (2.0 * PI)
                    ))
                })?);
            }
        }
        Ok(stiffness)
    }

    /// K(ω) from the stretch stiffnesses and the point terms.
    pub(crate) fn scatter<T: Scalar>(
        &self,
        mesh: &Mesh,
        stiffness: &[Option<ElementStiffness<T>>],
        point: impl Fn(&PointTerms) -> (T, T),
    ) -> Result<SymmetricBand<T>, ModelError> {
        let mut k = SymmetricBand::<T>::zeros(mesh.ndof, mesh.bandwidth);
        for (zi, &(first, n)) in mesh.zone_elements.iter().enumerate() {
            let ke = stiffness[mesh.zone_kind[zi]]
                .as_ref()
                .expect("one stiffness per kind of zone");
            let entries: &[T] = match ke {
                ElementStiffness::Single(m) => m.as_slice(),
                ElementStiffness::Coupled(m) => m.as_slice(),
            };
            for e in &mesh.elements[first..first + n] {
                // The lower triangle only, each symmetric pair once (`Element::slots`), so the
                // sums are the dense assembly's.
                for &(local, at) in &e.slots {
                    k.add_at(at, entries[local]);
                }
            }
        }
        for node in &mesh.nodes {
            for (d, t) in &node.terms {
                let (kw, kt) = point(t);
                if let Some(i) = d[0] {
                    k.add(i, i, kw);
                }
                if let Some(i) = d[1] {
                    k.add(i, i, kt);
                }
            }
        }
        Ok(k)
    }

    /// ln det K(μ) of the damped problem (principal branch per pivot), by banded LDLᵀ without
    /// pivoting of the complex symmetric matrix.
    pub(crate) fn damped_log_det(
        &self,
        mesh: &Mesh,
        mu: Complex64,
        damping_scale: f64,
    ) -> Result<Complex64, ModelError> {
        let mut a = self.stiffness_damped(mesh, mu, damping_scale)?;
        let mut log = Complex64::new(0.0, 0.0);
        a.eliminate(|d| log += d.ln());
        Ok(log)
    }

    /// J(ω): the number of natural frequencies (rigid-body modes included) below `omega_rad_s`;
    /// spinning, the whirl frequencies of this solver's direction.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when a zone's stretch count cannot be computed.
    pub fn count_below(&self, omega_rad_s: f64) -> Result<usize, ModelError> {
        if omega_rad_s <= 0.0 {
            return Ok(0);
        }
        let mesh = self.mesh(omega_rad_s);
        self.negatives(&mesh, omega_rad_s)
    }

    /// A sign-changing, continuous function of ω whose zeros are the natural frequencies:
    /// det K(ω) scaled by exp(−`log_ref`) so that it neither overflows nor underflows.
    pub(crate) fn scaled_det(
        &self,
        mesh: &Mesh,
        omega: f64,
        log_ref: f64,
    ) -> Result<f64, ModelError> {
        let f = self.factor(mesh, omega)?;
        Ok(f.sign * (f.log_abs_det - log_ref).clamp(-700.0, 700.0).exp())
    }

    /// A first guess of the lowest flexible frequency (a uniform free-free beam of the shaft's
    /// mean properties), rad/s, to start an upward search.
    fn first_guess(&self) -> f64 {
        let l = self.rotor.length_m();
        let (mut ei, mut ra) = (0.0, 0.0);
        for z in &self.layout.zones {
            let w = z.length_m() / l;
            ei += z.shaft.props.ei * w;
            ra += z.shaft.props.rho_a * w;
        }
        (4.73f64 / l).powi(2) * (ei / ra).sqrt()
    }

    /// Natural frequencies of the flexible modes.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] for a band that is not 0 ≤ fmin < fmax or a count outside 1 to
    /// [`MAX_MODE_COUNT`]; [`ModelError::Numerical`]
    /// when a root counted by the Sturm sequence cannot be located.
    pub fn natural_frequencies(
        &self,
        limit: SearchLimit,
    ) -> Result<NaturalFrequencies, ModelError> {
        let (lo, hi, want) = match limit {
            SearchLimit::Band { fmin_hz, fmax_hz } => {
                if !(fmin_hz >= 0.0 && fmax_hz > fmin_hz && fmax_hz.is_finite()) {
                    return Err(ModelError::invalid(
                        "band",
                        "0 <= fmin < fmax < infinity (Hz)",
                        format!("{fmin_hz} to {fmax_hz} Hz"),
                    ));
                }
                (2.0 * PI * fmin_hz, 2.0 * PI * fmax_hz, None)
            }
            SearchLimit::Count { count, fmax_hz } => {
                super::search::check_count(count)?;
                let target = self.rigid + count;
                let cap = 2.0 * PI * fmax_hz.unwrap_or(1e7);
                let mut hi = self.first_guess().min(cap);
                loop {
                    if self.count_below(hi)? >= target || hi >= cap {
                        break;
                    }
                    hi = (hi * 2.0).min(cap);
                }
                (0.0, hi, Some(count))
            }
        };
        let mesh = self.mesh(hi);
        let count = |w: f64| -> Result<usize, ModelError> {
            if w <= 0.0 {
                Ok(self.rigid)
            } else {
                self.negatives(&mesh, w)
            }
        };
        let j_lo = if lo == 0.0 {
            self.rigid
        } else {
            count(lo)?.max(self.rigid)
        };
        let j_hi = count(hi)?;
        if want.is_none() && j_hi.saturating_sub(j_lo) > super::search::MAX_MODE_COUNT {
            // Counted before any is located: a band of 10⁹ Hz would otherwise bisect for
            // hours.
            return Err(ModelError::invalid(
                "band",
                format!(
                    "a band holding at most {} modes (lower fmax)",
                    super::search::MAX_MODE_COUNT
                ),
                format!(
                    "{} modes between {} and {} Hz",
                    j_hi - j_lo,
                    lo / (2.0 * PI),
                    hi / (2.0 * PI)
                ),
            ));
        }
        let mut roots = Vec::new();
        let mut isolated = Vec::new();
        let mut stack = vec![(lo, j_lo, hi, j_hi)];
        while let Some((a, ja, b, jb)) = stack.pop() {
            if jb <= ja {
                continue;
            }
            if let Some(w) = want {
                // Skip brackets wholly above the modes asked for.
                if ja >= self.rigid + w {
                    continue;
                }
            }
            if jb - ja == 1 {
                isolated.push((a, ja, b));
                continue;
            }
            if b - a <= 1e-13 * b {
                // A root of multiplicity > 1 (exactly repeated frequency).
                roots.extend(std::iter::repeat_n(0.5 * (a + b), jb - ja));
                continue;
            }
            let m = 0.5 * (a + b);
            let jm = count(m)?;
            if jm < ja || jm > jb {
                // J(ω) is non-decreasing in exact arithmetic; a violation means K(ω) lost its digits.
                return Err(ModelError::Numerical(format!(
                    "the mode count is not monotonic near {:.6} Hz ({ja} at {:.6} Hz, {jm} at {:.6} Hz, {jb} at {:.6} Hz): K(ω) is too ill-conditioned here; check for extreme stiffness ratios (springs or contact many orders stiffer than the shaft) and soften them",
                    m / (2.0 * PI), a / (2.0 * PI), m / (2.0 * PI), b / (2.0 * PI)
                )));
            }
            stack.push((m, jm, b, jb));
            stack.push((a, ja, m, jm));
        }
        // Each isolated root is polished on its own: in parallel, with the same result as in
        // sequence.
        {
            use rayon::prelude::*;
            let polished: Vec<f64> = isolated
                .par_iter()
                .map(|&(a, ja, b)| self.polish(&mesh, a, ja, b))
                .collect::<Result<_, _>>()?;
            roots.extend(polished);
        }
        roots.sort_by(f64::total_cmp);
        let mut frequencies_hz: Vec<f64> = roots.into_iter().map(|w| w / (2.0 * PI)).collect();
        let mut missing = 0;
        if let Some(w) = want {
            frequencies_hz.truncate(w);
            missing = w - frequencies_hz.len();
        }
        Ok(NaturalFrequencies {
            frequencies_hz,
            rigid_body_modes: self.rigid,
            missing,
            searched_to_hz: hi / (2.0 * PI),
        })
    }

    /// Brent's method on the scaled determinant inside a bracket holding exactly one root.
    fn polish(&self, mesh: &Mesh, a: f64, ja: usize, b: f64) -> Result<f64, ModelError> {
        let mut a = a;
        if a <= 0.0 {
            // det K vanishes at ω = 0 when there are rigid-body modes: move the left end up to a
            // point that still has the same count.
            let mut t = 0.5 * b;
            loop {
                let j = self.negatives(mesh, t)?;
                if j == ja {
                    a = t;
                    break;
                }
                if t < 1e-12 * b {
                    return Err(ModelError::Numerical(format!(
                        "could not separate a mode from ω = 0 below {:.3e} Hz; the rotor may have an unrecognised rigid-body mode",
                        b / (2.0 * PI)
                    )));
                }
                t *= 0.5;
            }
        }
        let log_ref = self.factor(mesh, a)?.log_abs_det;
        let f = |w: f64| self.scaled_det(mesh, w, log_ref);
        brent(a, b, f(a)?, f(b)?, &f).map_err(|e| match e {
            BrentError::Function(e) => e,
            e => ModelError::Numerical(format!(
                "root polishing in {:.6} to {:.6} Hz failed: {e}; the mode is counted but not located: try a slightly different {}, and report the rotor file if it persists",
                a / (2.0 * PI),
                b / (2.0 * PI),
                Setting::Fmax
            )),
        })
    }

    /// The null vector of K(ω) at a natural frequency (inverse iteration), in dof order.
    ///
    /// The shifted K is factorised in its band (unpivoted LDLᵀ, as for the counts): at a root
    /// only the last leading minor is near zero, so the one small pivot is the last and the
    /// solves keep their digits, at O(n · b²) instead of a dense LU's O(n³).
    pub(crate) fn null_vector(&self, mesh: &Mesh, omega: f64) -> Result<DVector<f64>, ModelError> {
        let k = self.stiffness(mesh, omega)?;
        Self::null_vector_of(k)
    }

    /// The null vector of an assembled, numerically singular K (see
    /// [`ExactSolver::null_vector`]).
    pub(crate) fn null_vector_of(mut k: SymmetricBand<f64>) -> Result<DVector<f64>, ModelError> {
        let n = k.order();
        if n == 0 {
            return Err(ModelError::Numerical(
                "the rotor has no free degrees of freedom".into(),
            ));
        }
        // Shift by a tiny relative amount so that the matrix is not exactly singular.
        let scale = (0..n)
            .map(|i| k.diagonal(i).abs())
            .fold(0.0, f64::max)
            .max(1.0);
        for i in 0..n {
            k.add(i, i, 1e-13 * scale);
        }
        let lu = k.ldlt();
        let mut x: Vec<f64> = (0..n)
            .map(|i| 1.0 + 0.1 * ((i * 7919) % 13) as f64)
            .collect();
        for _ in 0..4 {
            lu.solve(&mut x);
            let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !norm.is_finite() || norm == 0.0 {
                return Err(ModelError::Numerical(
                    "mode-shape inverse iteration diverged".into(),
                ));
            }
            x.iter_mut().for_each(|v| *v /= norm);
        }
        Ok(DVector::from_vec(x))
    }

    /// Physical states [W, Φ, V, M] (per beam, shaft first) along one element, given the dof
    /// vector of a mode; `xi` are fractions of the element length.
    pub(crate) fn element_states(
        &self,
        e: &Element,
        omega: f64,
        u: &DVector<f64>,
        xi: &[f64],
    ) -> Result<Vec<Vec<f64>>, ModelError> {
        Ok(self
            .element_states_each(e, None, omega, &[u], xi)?
            .pop()
            .unwrap_or_default())
    }

    /// [`ExactSolver::element_states`] for several dof vectors at once: the stretch's
    /// stiffness and exponentials formed once (the same numbers as one vector at a time);
    /// `known`: the stretch's stiffness at `omega` where already formed.
    pub(crate) fn element_states_each(
        &self,
        e: &Element,
        known: Option<&ElementStiffness<f64>>,
        omega: f64,
        us: &[&DVector<f64>],
        xi: &[f64],
    ) -> Result<Vec<Vec<Vec<f64>>>, ModelError> {
        let zone = &self.layout.zones[e.zone];
        let formed;
        let ke = match known {
            Some(k) => k,
            None => {
                formed =
                    element_stiffness(zone, e.length_m, self.harmonic(omega)).ok_or_else(|| {
                        ModelError::Numerical("singular element transfer matrix".into())
                    })?;
                &formed
            }
        };
        let s0s: Vec<Vec<f64>> = us
            .iter()
            .map(|u| {
                let ue: Vec<f64> = e.dofs.iter().map(|d| d.map_or(0.0, |i| u[i])).collect();
                let h = ue.len() / 2;
                let f: Vec<f64> = match ke {
                    ElementStiffness::Single(m) => (0..4)
                        .map(|i| (0..4).map(|j| m[(i, j)] * ue[j]).sum())
                        .collect(),
                    ElementStiffness::Coupled(m) => (0..8)
                        .map(|i| (0..8).map(|j| m[(i, j)] * ue[j]).sum())
                        .collect(),
                };
                // Left-end forces are −p(0).
                let mut s0: Vec<f64> = ue[..h].to_vec();
                s0.extend(f[..h].iter().map(|x| -x));
                s0
            })
            .collect();
        let refs: Vec<&[f64]> = s0s.iter().map(Vec::as_slice).collect();
        Ok(states_along_each(
            zone,
            e.length_m,
            self.harmonic(omega),
            &refs,
            xi,
        ))
    }
}
