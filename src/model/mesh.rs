//! Cutting the zones into stretches for a band (so that no stretch has a clamped-clamped mode
//! in it and no exponential grows by more than e² across one), and numbering the dofs node by
//! node, so that K(ω) is banded.

use super::eigen::largest_real_part;
use super::exact::ExactSolver;
use super::field::Harmonic;
use super::transfer::largest_real_part_single;
use super::transfer_coupled::largest_real_part_coupled;
use super::zone::{PointTerms, Zone};
use std::f64::consts::PI;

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
    /// Where the stretch stiffness goes in K's band: (entry of the stretch matrix, i + N j
    /// column-major, and position in the band), the lower triangle's entries only, in the
    /// order the assembly adds them (row i, then column j), so that K is summed as before
    /// without a dof lookup per entry.
    pub(crate) slots: Vec<(usize, usize)>,
}

/// The zones cut into stretches for a given top frequency, with the dof numbering.
#[derive(Debug, Clone)]
pub(crate) struct Mesh {
    pub omega_plan: f64,
    pub elements: Vec<Element>,
    pub nodes: Vec<MeshNode>,
    pub ndof: usize,
    pub(crate) bandwidth: usize,
    /// Per zone: (first element, number of stretches).
    pub(crate) zone_elements: Vec<(usize, usize)>,
    /// Per zone: the first zone with the same beams, contact and stretch length, whose
    /// stretch stiffness it shares (a rotor of repeated sections has few distinct stretches).
    pub(crate) zone_kind: Vec<usize>,
}

/// Longest stretch whose clamped-clamped fundamental is provably above `omega`.
///
/// With W, Φ held at both ends, Friedrichs' inequality gives ∫W² ≤ 2(l/π)²(∫Φ² + ∫γ²),
/// ∫Φ² ≤ (l/π)²∫Φ'², with γ = W' − Φ, so the Rayleigh quotient is at least
/// min(EI / ((2ρA y + ρI) y), κGA / (2ρA y)), y = (l/π)². Contact springs only add energy.
pub(crate) fn safe_length(b: &super::section::BeamProperties, omega: f64) -> f64 {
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
        // From the roots of the zone's characteristic polynomial (a quadratic or a quartic in
        // λ²); where those fail, the Schur decomposition of the system matrix, whose bound is
        // exact where its iteration converges, else an upper bound (more stretches, same roots).
        let h = Harmonic { omega: w, gyro };
        match &z.sleeve {
            None => {
                let a = super::field::system_single(&z.shaft.props, l, ei, h);
                largest_real_part_single(&a).unwrap_or_else(|| largest_real_part(&a))
            }
            Some((_, s, c)) => {
                let a = super::field::system_coupled(&z.shaft.props, &s.props, *c, l, ei, h);
                largest_real_part_coupled(&a).unwrap_or_else(|| largest_real_part(&a))
            }
        }
    };
    let g = growth(0.0).max(growth(omega));
    if g.is_finite() {
        (g / 2.0).ceil() as usize
    } else {
        1
    }
}

impl ExactSolver<'_> {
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
                    slots: Vec::new(),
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
        for e in &mut elements {
            e.slots = band_slots(&e.dofs, bandwidth);
        }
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
}

/// [`Element::slots`] of a stretch with `dofs` in a band of half-width `bandwidth`: entry
/// (i, j) of the stretch matrix goes to K's (a, b) = (dofs[i], dofs[j]) where both are free
/// and a ≥ b (each symmetric pair once, from the entry whose row dof is the larger).
fn band_slots(dofs: &[Option<usize>], bandwidth: usize) -> Vec<(usize, usize)> {
    let n = dofs.len();
    let mut slots = Vec::with_capacity(n * (n + 1) / 2);
    for i in 0..n {
        for j in 0..n {
            if let (Some(a), Some(b)) = (dofs[i], dofs[j]) {
                if a >= b {
                    slots.push((i + n * j, b * (bandwidth + 1) + (a - b)));
                }
            }
        }
    }
    slots
}
