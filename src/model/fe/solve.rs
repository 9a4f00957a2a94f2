//! Assembly into banded K and M, and the lowest eigenpairs of K x = ω² M x by shift-invert
//! subspace iteration with Rayleigh–Ritz (Bathe), with a Sturm-sequence check that no mode
//! below the last one reported was missed.

use super::banded::Banded;
use super::element::{contact, gyroscopic, stiffness_mass};
use super::mesh::{FeMesh, FeOptions};
use crate::model::error::ModelError;
use crate::model::exact::SearchLimit;
use crate::model::rotor::Rotor;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// FE natural frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct FeResult {
    /// Flexible natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Zero-frequency modes (ω² below 1e4 ε max K_ii / rotor mass, the rounding level of a
    /// rigid-body Ritz value).
    pub rigid_body_modes: usize,
    /// Degrees of freedom.
    pub ndof: usize,
    /// Number of elements.
    pub elements: usize,
}

fn bandwidth(mesh: &FeMesh) -> usize {
    let mut bw = 0;
    let mut span = |d: &[Option<usize>]| {
        let v: Vec<usize> = d.iter().flatten().copied().collect();
        if let (Some(lo), Some(hi)) = (v.iter().min(), v.iter().max()) {
            bw = bw.max(hi - lo);
        }
    };
    for e in &mesh.elements {
        span(&e.dofs);
        if let Some((s, _, _)) = e.contact {
            let mut both: Vec<Option<usize>> = e.dofs.to_vec();
            both.extend(mesh.elements[s].dofs);
            span(&both);
        }
    }
    bw
}

fn add(
    m: &mut Banded,
    d: &[Option<usize>; 4],
    e: &[Option<usize>; 4],
    block: &nalgebra::Matrix4<f64>,
    symmetric_half: bool,
) {
    for i in 0..4 {
        for j in 0..4 {
            if let (Some(a), Some(b)) = (d[i], e[j]) {
                // A block and its transpose are both added when `symmetric_half`; Banded::add
                // writes the pair (a, b)/(b, a) once, so only the lower-or-equal half goes in.
                if !symmetric_half || a >= b {
                    m.add(a, b, block[(i, j)]);
                }
            }
        }
    }
}

/// Assembles banded K and M.
pub(crate) fn assemble(mesh: &FeMesh) -> (Banded, Banded) {
    let (n, bw) = (mesh.ndof, bandwidth(mesh));
    let (mut k, mut m) = (Banded::zeros(n, bw), Banded::zeros(n, bw));
    for e in &mesh.elements {
        let (ke, me) = stiffness_mass(&e.props, e.length_m);
        add(&mut k, &e.dofs, &e.dofs, &ke, true);
        add(&mut m, &e.dofs, &e.dofs, &me, true);
        if let Some((shaft, k_w, k_theta)) = e.contact {
            let s = &mesh.elements[shaft];
            let (ss, sa, aa) = contact(&s.props, &e.props, k_w, k_theta, e.length_m);
            add(&mut k, &s.dofs, &s.dofs, &ss, true);
            add(&mut k, &e.dofs, &e.dofs, &aa, true);
            // The off-diagonal block: each (shaft dof, sleeve dof) pair once.
            add(&mut k, &s.dofs, &e.dofs, &sa, false);
        }
    }
    for &(i, kk, mm) in &mesh.point {
        k.add(i, i, kk);
        m.add(i, i, mm);
    }
    (k, m)
}

/// Assembles the banded gyroscopic matrix G (same band as K and M).
pub(crate) fn assemble_gyroscopic(mesh: &FeMesh) -> Banded {
    let mut g = Banded::zeros(mesh.ndof, bandwidth(mesh));
    for e in &mesh.elements {
        add(
            &mut g,
            &e.dofs,
            &e.dofs,
            &gyroscopic(&e.props, e.length_m),
            true,
        );
    }
    for &(i, ip) in &mesh.polar {
        g.add(i, i, ip);
    }
    g
}

/// Lowest `p` Ritz pairs of (K, M) by shift-invert subspace iteration; values ascending.
fn subspace(
    k: &Banded,
    m: &Banded,
    shift: f64,
    p: usize,
    rigid_tol: f64,
    lambda_max: f64,
) -> Result<Vec<f64>, ModelError> {
    let n = k.n;
    let op = k.combine(1.0, m, shift).factor();
    // Start vectors: the diagonal of M as the first, then seeded pseudo-random ones.
    let mut rng = crate::rng::XorShift64::from_state(0x2545_f491_4f6c_dd1d);
    let mut x = DMatrix::<f64>::from_fn(n, p, |_, _| rng.next_f64() - 0.5);
    let mut prev: Vec<f64> = vec![f64::INFINITY; p];
    let (mut col, mut out) = (vec![0.0; n], vec![0.0; n]);
    for iteration in 0..500 {
        // Y = (K + sM)⁻¹ M X
        let mut y = DMatrix::<f64>::zeros(n, p);
        for j in 0..p {
            col.copy_from_slice(x.column(j).as_slice());
            m.mul(&col, &mut out);
            op.solve(&mut out);
            y.column_mut(j).copy_from_slice(&out);
        }
        // Orthonormalise first: 1/(λ + s) spreads the columns over many orders of magnitude,
        // and Rayleigh–Ritz on the raw Y would see a numerically rank-deficient basis.
        let y = y.qr().q();
        // Rayleigh–Ritz on span(Y).
        let (mut ky, mut my) = (DMatrix::<f64>::zeros(n, p), DMatrix::<f64>::zeros(n, p));
        for j in 0..p {
            col.copy_from_slice(y.column(j).as_slice());
            k.mul(&col, &mut out);
            ky.column_mut(j).copy_from_slice(&out);
            m.mul(&col, &mut out);
            my.column_mut(j).copy_from_slice(&out);
        }
        let kr = y.transpose() * &ky;
        let mr = y.transpose() * &my;
        let kr = (&kr + kr.transpose()) * 0.5;
        let mr = (&mr + mr.transpose()) * 0.5;
        let chol = mr.cholesky().ok_or_else(|| {
            ModelError::Numerical(
                "FE subspace lost rank (M-projected matrix not positive definite)".into(),
            )
        })?;
        let linv = chol
            .l()
            .try_inverse()
            .ok_or_else(|| ModelError::Numerical("FE subspace: singular Cholesky factor".into()))?;
        let a = &linv * kr * linv.transpose();
        let eig = crate::model::eigen::symmetric_eigen(&((&a + a.transpose()) * 0.5)).ok_or_else(
            || ModelError::Numerical("FE subspace: the Ritz eigenproblem did not converge".into()),
        )?;
        let mut order: Vec<usize> = (0..p).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let vals: Vec<f64> = order.iter().map(|&i| eig.eigenvalues[i]).collect();
        let phi = linv.transpose() * &eig.eigenvectors;
        let phi = DMatrix::from_fn(p, p, |i, j| phi[(i, order[j])]);
        x = y * phi;
        // Converged when the lower half of the Ritz values stopped moving.
        // Converged when the lower half of the Ritz values stopped moving beyond the rounding
        // level of K (absolute ~ε λ_max, which large support springs raise); rigid-body values
        // only wander at that level.
        let half = (p / 2).max(1);
        let floor = 1e2 * f64::EPSILON * lambda_max;
        let moved = (0..half)
            .filter(|&i| vals[i] > rigid_tol)
            .map(|i| (vals[i] - prev[i]).abs() / (1e-11 * vals[i] + floor))
            .fold(0.0, f64::max);
        prev = vals.clone();
        if moved < 1.0 {
            return Ok(vals);
        }
        if std::env::var_os("ROTORMODAL_DEBUG_FE").is_some() {
            eprintln!("FE subspace iteration {iteration}: p = {p}, largest change {moved:.3e} x tolerance");
        }
    }
    Err(ModelError::Numerical(
        "FE subspace iteration did not converge in 500 iterations".into(),
    ))
}

/// Flexible natural frequencies of the FE model.
///
/// # Errors
/// [`ModelError::BadSetting`] for an element length out of range; [`ModelError::Numerical`]
/// when the subspace iteration does not converge.
pub fn fe_natural_frequencies(
    rotor: &Rotor,
    options: FeOptions,
    limit: SearchLimit,
) -> Result<FeResult, ModelError> {
    let mesh = FeMesh::new(rotor, options)?;
    let n = mesh.ndof;
    let (k, m) = assemble(&mesh);
    // The scales of the spectrum come from the beams alone: a stiff support spring (1e15 N/m,
    // a clamp written as springs) adds a diagonal entry many orders above the structure's, and
    // a shift or convergence floor scaled by it made the subspace iteration stop on mixed Ritz
    // values (a first mode of 93–362 Hz for a 91.8 Hz rotor).
    let mut springs = vec![0.0; n];
    for &(i, kk, _) in &mesh.point {
        springs[i] += kk;
    }
    let structural = |i: usize| (k.get(i, i) - springs[i]).max(0.0);
    let lambda_max = (0..n)
        .map(|i| structural(i) / m.get(i, i))
        .fold(0.0, f64::max);
    // A rigid-body Ritz value is xᵀKx/xᵀMx with Kx at rounding level ε‖K‖ and xᵀMx of the order
    // of the whole rotor's mass, so it stays below ~ε max K_ii / mass; genuine low modes (a
    // heavy section swinging on a thin stub) lie far above that.
    let k_max = (0..n).map(structural).fold(0.0, f64::max);
    let rigid_tol = 1e4 * f64::EPSILON * k_max / rotor.mass_kg();
    let shift = 1e-8 * lambda_max;
    // Count below λ with the Sturm sequence of K − λM.
    let below = |lambda: f64| k.combine(1.0, &m, -lambda).factor().negatives;
    let max_rigid = 2 * (1 + rotor.sleeves.len());
    let want = match limit {
        SearchLimit::Count { count, .. } => count + max_rigid,
        SearchLimit::Band { fmax_hz, .. } => below((2.0 * PI * fmax_hz).powi(2)) + 1,
    };
    let mut p = (want + 8).max(2 * want).min(n);
    loop {
        let vals = subspace(&k, &m, shift, p, rigid_tol, lambda_max)?;
        let rigid = vals.iter().filter(|v| **v <= rigid_tol).count();
        let flexible: Vec<f64> = vals.iter().copied().filter(|v| *v > rigid_tol).collect();
        // Keep the converged lower half, and check completeness with the Sturm count.
        let usable = (p / 2).max(1).min(vals.len());
        let keep: Vec<f64> = flexible
            .into_iter()
            .take(usable.saturating_sub(rigid))
            .collect();
        let enough = match limit {
            SearchLimit::Count { count, .. } => keep.len() >= count,
            SearchLimit::Band { fmax_hz, .. } => {
                keep.last()
                    .is_some_and(|v| *v > (2.0 * PI * fmax_hz).powi(2))
                    || rigid + keep.len() >= n
            }
        };
        if enough || p == n {
            if let Some(&top) = keep.last() {
                let cut = top * (1.0 + 1e-9);
                let counted = below(cut);
                if counted != rigid + keep.len() && p < n {
                    p = (2 * p).min(n);
                    continue;
                }
            }
            let mut f: Vec<f64> = keep.into_iter().map(|v| v.sqrt() / (2.0 * PI)).collect();
            match limit {
                SearchLimit::Count { count, .. } => f.truncate(count),
                SearchLimit::Band { fmin_hz, fmax_hz } => {
                    f.retain(|x| *x >= fmin_hz && *x <= fmax_hz)
                }
            }
            return Ok(FeResult {
                frequencies_hz: f,
                rigid_body_modes: rigid,
                ndof: n,
                elements: mesh.elements.len(),
            });
        }
        p = (2 * p).min(n);
    }
}
