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
    element_stiffness, states_along, ComplexHarmonic, ElementStiffness, Harmonic, Inertia, Scalar,
};
use super::rigid::{rigid_body_modes, RigidMotion};
use super::rotor::Rotor;
use super::zone::{Layout, PointTerms, Zone};
use nalgebra::DVector;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Where to look for natural frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchLimit {
    /// Every flexible mode in `[fmin_hz, fmax_hz]`.
    Band { fmin_hz: f64, fmax_hz: f64 },
    /// The first `count` flexible modes, searching upward (at most to `fmax_hz`, if given).
    Count { count: usize, fmax_hz: Option<f64> },
}

/// The result of a root search.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalFrequencies {
    /// Flexible natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Rigid-body modes (zero frequency), counted and not listed.
    pub rigid_body_modes: usize,
    /// Modes the search asked for but did not find below the upper limit.
    pub missing: usize,
    /// Upper frequency searched, Hz.
    pub searched_to_hz: f64,
}

#[derive(Debug, Clone)]
pub(crate) struct MeshNode {
    #[allow(dead_code)] // kept for debugging output of meshes
    pub x_m: f64,
    pub shaft: [Option<usize>; 2],
    pub sleeves: Vec<(usize, [Option<usize>; 2])>,
    pub terms: Vec<([Option<usize>; 2], PointTerms)>,
}

#[derive(Debug, Clone)]
pub(crate) struct Element {
    pub zone: usize,
    pub x0_m: f64,
    pub length_m: f64,
    /// [u(0); u(l)] dof indices (None where held).
    pub dofs: Vec<Option<usize>>,
}

/// The zones cut into stretches for a given top frequency, with the dof numbering.
#[derive(Debug, Clone)]
pub(crate) struct Mesh {
    pub omega_plan: f64,
    pub elements: Vec<Element>,
    pub nodes: Vec<MeshNode>,
    pub ndof: usize,
    bandwidth: usize,
    /// Per zone: (first element, number of stretches).
    zone_elements: Vec<(usize, usize)>,
    /// Per zone: the first zone with the same beams, contact and stretch length, whose
    /// stretch stiffness it shares (a rotor of repeated sections has few distinct stretches).
    pub(crate) zone_kind: Vec<usize>,
}

/// LDLᵀ summary of K(ω).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Factor {
    pub negatives: usize,
    pub log_abs_det: f64,
    pub sign: f64,
}

/// Direction of whirl relative to the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// The orbit turns with the spin.
    Forward,
    /// The orbit turns against the spin.
    Backward,
}

impl Whirl {
    /// The signed spin γ of the field equations: +Ω forward, −Ω backward.
    pub(crate) fn signed(self, spin_rad_s: f64) -> f64 {
        match self {
            Whirl::Forward => spin_rad_s,
            Whirl::Backward => -spin_rad_s,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
        }
    }
}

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
    gyro: f64,
}

/// Longest stretch whose clamped-clamped fundamental is provably above `omega`.
///
/// With W, Φ held at both ends, Friedrichs' inequality gives ∫W² ≤ 2(l/π)²(∫Φ² + ∫γ²),
/// ∫Φ² ≤ (l/π)²∫Φ'², with γ = W' − Φ, so the Rayleigh quotient is at least
/// min(EI / ((2ρA y + ρI) y), κGA / (2ρA y)), y = (l/π)². Contact springs only add energy.
fn safe_length(b: &super::section::BeamProperties, omega: f64) -> f64 {
    let w2 = omega * omega;
    let (ra, ri) = (b.rho_a, b.rho_i);
    let y1 = (-ri + (ri * ri + 8.0 * ra * b.ei / w2).sqrt()) / (4.0 * ra);
    let y2 = if b.kga.is_finite() {
        b.kga / (2.0 * ra * w2)
    } else {
        f64::INFINITY
    };
    PI * y1.min(y2).sqrt()
}

/// Stretches needed so that no exponential of the zone grows by more than e² across one
/// stretch: the transfer matrix then mixes terms of like size, and the dynamic stiffness formed
/// from it keeps its digits. Contact springs make the fastest exponents (relative rotation
/// λ² ≈ k_θ(1/EI_s + 1/EI_a)), largest at ω = 0; bending exponents grow with ω.
fn growth_stretches(z: &Zone, omega: f64, gyro: f64) -> usize {
    let l = z.length_m();
    let ei = z.shaft.props.ei;
    let growth = |w: f64| -> f64 {
        // Bounded: the exact largest |Re λ| where the Schur iteration converges, else an upper
        // bound (more stretches, same roots).
        match &z.sleeve {
            None => super::eigen::largest_real_part(&super::field::system_single(
                &z.shaft.props,
                l,
                ei,
                Harmonic { omega: w, gyro },
            )),
            Some((_, s, c)) => super::eigen::largest_real_part(&super::field::system_coupled(
                &z.shaft.props,
                &s.props,
                *c,
                l,
                ei,
                Harmonic { omega: w, gyro },
            )),
        }
    };
    let g = growth(0.0).max(growth(omega));
    if g.is_finite() {
        (g / 2.0).ceil() as usize
    } else {
        1
    }
}

impl<'r> ExactSolver<'r> {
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

    pub fn rotor(&self) -> &Rotor {
        self.rotor
    }

    pub fn zones(&self) -> &[Zone] {
        &self.layout.zones
    }

    pub fn rigid_body_modes(&self) -> usize {
        self.rigid
    }

    /// Cuts the zones for frequencies up to `omega_plan` and numbers the dofs.
    pub(crate) fn mesh(&self, omega_plan: f64) -> Mesh {
        let counts = self.stretch_counts(omega_plan);
        self.mesh_from(omega_plan, &counts)
    }

    /// Stretches per zone for frequencies up to `omega_plan`: the part of a mesh that depends
    /// on the rotor's numbers (a rotor with other numbers but the same zones can be meshed
    /// alike, so that its K(ω) has the same dofs: see `sensitivity`).
    pub(crate) fn stretch_counts(&self, omega_plan: f64) -> Vec<usize> {
        // Margin so that J₀ = 0 holds with room to spare at the top of the band.
        let omega = omega_plan.max(1e-6) * 1.25;
        // Spinning, a clamped stretch's backward whirl can sit below its rest frequency: with
        // g ≤ 2m (J_p = 2I, and I_p ≤ 2I_d for any disk) the Rayleigh functional stays above ω
        // when the rest quotient exceeds ω² + 2ω|γ|.
        let omega_bound = (omega * omega + 2.0 * omega * self.gyro.abs()).sqrt();
        self.layout
            .zones
            .iter()
            .map(|z| {
                let mut lmax = safe_length(&z.shaft.props, omega_bound);
                if let Some((_, s, _)) = &z.sleeve {
                    lmax = lmax.min(safe_length(&s.props, omega_bound));
                }
                let n_bound = (z.length_m() / lmax).ceil() as usize;
                n_bound.max(growth_stretches(z, omega, self.gyro)).max(1)
            })
            .collect()
    }

    /// The mesh with `counts` stretches per zone (one count per zone of this rotor).
    pub(crate) fn mesh_from(&self, omega_plan: f64, counts: &[usize]) -> Mesh {
        let mut ndof = 0usize;
        let mut next = |hold: bool| -> Option<usize> {
            if hold {
                None
            } else {
                ndof += 1;
                Some(ndof - 1)
            }
        };
        let mut nodes: Vec<MeshNode> = Vec::new();
        let mut elements = Vec::new();
        let mut zone_elements = Vec::new();
        let lay = &self.layout;
        let push_layout_node =
            |k: usize, nodes: &mut Vec<MeshNode>, next: &mut dyn FnMut(bool) -> Option<usize>| {
                let n = &lay.nodes[k];
                let shaft = [next(n.shaft.hold_w), next(n.shaft.hold_theta)];
                let mut terms = vec![(shaft, n.shaft)];
                let sleeves: Vec<(usize, [Option<usize>; 2])> = n
                    .sleeves
                    .iter()
                    .map(|(s, t)| {
                        let d = [next(t.hold_w), next(t.hold_theta)];
                        terms.push((d, *t));
                        (*s, d)
                    })
                    .collect();
                nodes.push(MeshNode {
                    x_m: n.x_m,
                    shaft,
                    sleeves,
                    terms,
                });
            };
        push_layout_node(0, &mut nodes, &mut next);
        for (zi, z) in lay.zones.iter().enumerate() {
            let n = counts[zi].max(1);
            let l = z.length_m() / n as f64;
            zone_elements.push((elements.len(), n));
            for k in 0..n {
                let left = nodes.len() - 1;
                if k + 1 < n {
                    let shaft = [next(false), next(false)];
                    let sleeves = z
                        .sleeve
                        .iter()
                        .map(|(s, _, _)| (*s, [next(false), next(false)]))
                        .collect();
                    nodes.push(MeshNode {
                        x_m: z.x0_m + (k + 1) as f64 * l,
                        shaft,
                        sleeves,
                        terms: Vec::new(),
                    });
                } else {
                    push_layout_node(zi + 1, &mut nodes, &mut next);
                }
                let right = nodes.len() - 1;
                let mut dofs = Vec::with_capacity(8);
                let sleeve_dofs = |node: &MeshNode| -> [Option<usize>; 2] {
                    let (s, _, _) = z.sleeve.as_ref().expect("coupled zone");
                    node.sleeves
                        .iter()
                        .find(|(i, _)| i == s)
                        .map(|(_, d)| *d)
                        .expect("sleeve dofs at a node of its zone")
                };
                for node in [left, right] {
                    dofs.extend(nodes[node].shaft);
                    if z.sleeve.is_some() {
                        dofs.extend(sleeve_dofs(&nodes[node]));
                    }
                }
                elements.push(Element {
                    zone: zi,
                    x0_m: z.x0_m + k as f64 * l,
                    length_m: l,
                    dofs,
                });
            }
        }
        let bandwidth = elements
            .iter()
            .map(|e| {
                let d: Vec<usize> = e.dofs.iter().flatten().copied().collect();
                let (lo, hi) = (
                    d.iter().min().copied().unwrap_or(0),
                    d.iter().max().copied().unwrap_or(0),
                );
                hi - lo
            })
            .max()
            .unwrap_or(0);
        let same = |a: usize, b: usize| {
            let (za, zb) = (&lay.zones[a], &lay.zones[b]);
            za.shaft.props == zb.shaft.props
                && za.sleeve.as_ref().map(|(_, s, c)| (s.props, *c))
                    == zb.sleeve.as_ref().map(|(_, s, c)| (s.props, *c))
                && elements[zone_elements[a].0].length_m == elements[zone_elements[b].0].length_m
        };
        let mut zone_kind: Vec<usize> = Vec::with_capacity(lay.zones.len());
        let mut kinds: Vec<usize> = Vec::new();
        for zi in 0..lay.zones.len() {
            let kind = kinds
                .iter()
                .copied()
                .find(|&k| same(k, zi))
                .unwrap_or_else(|| {
                    kinds.push(zi);
                    zi
                });
            zone_kind.push(kind);
        }
        Mesh {
            omega_plan,
            elements,
            nodes,
            ndof,
            bandwidth,
            zone_elements,
            zone_kind,
        }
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
            for e in &mesh.elements[first..first + n] {
                // The lower triangle only: each symmetric pair is added once, from the entry
                // whose row dof is the larger, so the sums are the dense assembly's.
                let add = |k: &mut SymmetricBand<T>, i: usize, j: usize, v: T| {
                    if let (Some(a), Some(b)) = (e.dofs[i], e.dofs[j]) {
                        if a >= b {
                            k.add(a, b, v);
                        }
                    }
                };
                match ke {
                    ElementStiffness::Single(m) => {
                        for i in 0..4 {
                            for j in 0..4 {
                                add(&mut k, i, j, m[(i, j)]);
                            }
                        }
                    }
                    ElementStiffness::Coupled(m) => {
                        for i in 0..8 {
                            for j in 0..8 {
                                add(&mut k, i, j, m[(i, j)]);
                            }
                        }
                    }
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

    /// Negative-pivot count and log-determinant of K(ω), by banded LDLᵀ without pivoting
    /// (Sylvester's law of inertia makes the pivot signs the eigenvalue signs).
    pub(crate) fn factor(&self, mesh: &Mesh, omega: f64) -> Result<Factor, ModelError> {
        let a = self.stiffness(mesh, omega)?;
        Ok(Self::factor_of(a))
    }

    /// As [`ExactSolver::factor`], with the stretch stiffnesses given (at `omega`).
    pub(crate) fn factor_with(
        &self,
        mesh: &Mesh,
        omega: f64,
        stiffness: &[Option<ElementStiffness<f64>>],
    ) -> Result<Factor, ModelError> {
        let h = self.harmonic(omega);
        let a = self.scatter(mesh, stiffness, |t| {
            let (m, d) = h.point(t.mass, t.inertia, t.polar);
            (t.k_w + m, t.k_theta + d)
        })?;
        Ok(Self::factor_of(a))
    }

    fn factor_of(mut a: SymmetricBand<f64>) -> Factor {
        let mut f = Factor {
            negatives: 0,
            log_abs_det: 0.0,
            sign: 1.0,
        };
        a.eliminate(|d| {
            if d < 0.0 {
                f.negatives += 1;
                f.sign = -f.sign;
            }
            f.log_abs_det += d.abs().ln();
        });
        f
    }

    /// J(ω): the number of natural frequencies (rigid-body modes included) below `omega_rad_s`;
    /// spinning, the whirl frequencies of this solver's direction.
    pub fn count_below(&self, omega_rad_s: f64) -> Result<usize, ModelError> {
        if omega_rad_s <= 0.0 {
            return Ok(0);
        }
        let mesh = self.mesh(omega_rad_s);
        Ok(self.factor(&mesh, omega_rad_s)?.negatives)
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
                Ok(self.factor(&mesh, w)?.negatives)
            }
        };
        let j_lo = if lo == 0.0 {
            self.rigid
        } else {
            count(lo)?.max(self.rigid)
        };
        let j_hi = count(hi)?;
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
                let j = self.factor(mesh, t)?.negatives;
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
        brent(a, b, f(a)?, f(b)?, &f).map_err(|e| {
            ModelError::Numerical(format!(
                "root polishing in {:.6} to {:.6} Hz failed: {e}; the mode is counted but not located: try a slightly different --fmax, and report the rotor file if it persists",
                a / (2.0 * PI),
                b / (2.0 * PI)
            ))
        })
    }

    /// The null vector of K(ω) at a natural frequency (inverse iteration), in dof order.
    pub(crate) fn null_vector(&self, mesh: &Mesh, omega: f64) -> Result<DVector<f64>, ModelError> {
        let k = self.stiffness(mesh, omega)?.to_dense();
        let n = mesh.ndof;
        if n == 0 {
            return Err(ModelError::Numerical(
                "the rotor has no free degrees of freedom".into(),
            ));
        }
        // Shift by a tiny relative amount so that the matrix is not exactly singular.
        let scale = (0..n).map(|i| k[(i, i)].abs()).fold(0.0, f64::max).max(1.0);
        let mut shifted = k.clone();
        for i in 0..n {
            shifted[(i, i)] += 1e-13 * scale;
        }
        let lu = shifted.lu();
        let mut x = DVector::from_fn(n, |i, _| 1.0 + 0.1 * ((i * 7919) % 13) as f64);
        for _ in 0..4 {
            let y = lu.solve(&x).ok_or_else(|| {
                ModelError::Numerical("singular LU in mode-shape inverse iteration".into())
            })?;
            let norm = y.norm();
            if !norm.is_finite() || norm == 0.0 {
                return Err(ModelError::Numerical(
                    "mode-shape inverse iteration diverged".into(),
                ));
            }
            x = y / norm;
        }
        Ok(x)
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
        let zone = &self.layout.zones[e.zone];
        let ue: Vec<f64> = e.dofs.iter().map(|d| d.map_or(0.0, |i| u[i])).collect();
        let h = ue.len() / 2;
        let ke = element_stiffness(zone, e.length_m, self.harmonic(omega))
            .ok_or_else(|| ModelError::Numerical("singular element transfer matrix".into()))?;
        let f: Vec<f64> = match &ke {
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
        Ok(states_along(
            zone,
            e.length_m,
            self.harmonic(omega),
            &s0,
            xi,
        ))
    }
}

/// Brent's root finder (Brent 1973, ch. 4) on a bracket with f(a)·f(b) ≤ 0.
pub(crate) fn brent(
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    f: &dyn Fn(f64) -> Result<f64, ModelError>,
) -> Result<f64, String> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(format!(
            "no sign change of det K (f(a) = {fa:e}, f(b) = {fb:e})"
        ));
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-300;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b).map_err(|e| e.to_string())?;
    }
    Err("no convergence in 200 iterations".into())
}
