//! Counting rigid-body modes structurally rather than numerically: a stiff rotor on soft
//! springs has a genuine flexible mode at a very low frequency, which no tolerance on
//! eigenvalues can tell apart from a zero one.
//!
//! Each body (the shaft, each sleeve) has two rigid motions, W = a + c x and Φ = c. Every spring
//! to ground, held dof and contact spring with a positive stiffness is a linear constraint on
//! (a, c); the rigid-body modes are the null space of all constraints together.

use super::rotor::Rotor;
use super::zone::{Layout, PointTerms};
use nalgebra::DMatrix;

/// Which rigid motions to count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum RigidMotion {
    Any,
    /// Only motions that tilt no body with polar inertia (the rigid modes that stay at zero
    /// frequency in forward whirl).
    Translation,
}

pub(crate) fn rigid_body_modes(rotor: &Rotor, layout: &Layout, which: RigidMotion) -> usize {
    let bodies = 1 + rotor.sleeves.len();
    let length = rotor.length_m();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    if which == RigidMotion::Translation {
        let disks = rotor.stations.iter().any(|s| s.polar_inertia_kg_m2 > 0.0);
        for b in 0..bodies {
            if rotor.theory.rotary_inertia || (b == 0 && disks) {
                let mut r = vec![0.0; 2 * bodies];
                r[2 * b + 1] = 1.0;
                rows.push(r);
            }
        }
    }
    let mut point = |body: usize, x: f64, t: &PointTerms| {
        let xi = x / length;
        if t.k_w > 0.0 || t.hold_w {
            let mut r = vec![0.0; 2 * bodies];
            r[2 * body] = 1.0;
            r[2 * body + 1] = xi;
            rows.push(r);
        }
        if t.k_theta > 0.0 || t.hold_theta {
            let mut r = vec![0.0; 2 * bodies];
            r[2 * body + 1] = 1.0;
            rows.push(r);
        }
    };
    for node in &layout.nodes {
        point(0, node.x_m, &node.shaft);
        for (s, t) in &node.sleeves {
            point(1 + s, node.x_m, t);
        }
    }
    for (i, s) in rotor.sleeves.iter().enumerate() {
        let b = 1 + i;
        // Relative rigid motion is held by the springs of every zone that has them.
        let cuts = s.contact_cuts();
        for (k, _) in s.contact.iter().enumerate().filter(|(_, z)| z.k_w > 0.0) {
            for x in [cuts[k], cuts[k + 1]] {
                let xi = x / length;
                let mut r = vec![0.0; 2 * bodies];
                r[0] = 1.0;
                r[1] = xi;
                r[2 * b] = -1.0;
                r[2 * b + 1] = -xi;
                rows.push(r);
            }
        }
        if s.contact.iter().any(|z| z.k_theta > 0.0) {
            let mut r = vec![0.0; 2 * bodies];
            r[1] = 1.0;
            r[2 * b + 1] = -1.0;
            rows.push(r);
        }
    }
    if rows.is_empty() {
        return 2 * bodies;
    }
    let c = DMatrix::from_fn(rows.len(), 2 * bodies, |i, j| rows[i][j]);
    // A tiny constraint matrix (at most a few dozen entries); should its SVD not converge,
    // the pivoted QR's diagonal still gives the rank.
    let sv: Vec<f64> = match super::eigen::singular_values(&c) {
        Some(sv) => sv,
        None => {
            let qr = c.clone().col_piv_qr();
            let r = qr.r();
            (0..r.nrows().min(r.ncols()))
                .map(|i| r[(i, i)].abs())
                .collect()
        }
    };
    let max = sv.iter().copied().fold(0.0, f64::max);
    let rank = sv.iter().filter(|&&s| s > 1e-10 * max).count();
    2 * bodies - rank
}
