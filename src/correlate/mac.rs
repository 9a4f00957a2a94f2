//! The modal assurance criterion (Allemang and Brown, 1982):
//! MAC(φ, ψ) = |φᴴψ|² / ((φᴴφ)(ψᴴψ)), 1 for shapes that differ only by a complex scale
//! factor, 0 for orthogonal ones; invariant to the scaling and the phase of either shape.

use num_complex::Complex64;

/// MAC between a measured complex shape and a real model shape at the same points.
pub fn mac_real(measured: &[Complex64], model: &[f64]) -> f64 {
    let dot: Complex64 = measured.iter().zip(model).map(|(a, b)| a.conj() * *b).sum();
    let na: f64 = measured.iter().map(|a| a.norm_sqr()).sum();
    let nb: f64 = model.iter().map(|b| b * b).sum();
    if na == 0.0 || nb == 0.0 {
        return 0.0;
    }
    dot.norm_sqr() / (na * nb)
}

/// MAC of every measured shape (rows) against every model shape (columns).
pub fn mac_matrix(measured: &[Vec<Complex64>], model: &[Vec<f64>]) -> Vec<Vec<f64>> {
    measured
        .iter()
        .map(|m| model.iter().map(|s| mac_real(m, s)).collect())
        .collect()
}

/// MAC of every shape of `a` (rows) against every shape of `b` (columns), both measured: two
/// campaigns' shapes at the same points.
pub fn cross_mac(a: &[Vec<Complex64>], b: &[Vec<Complex64>]) -> Vec<Vec<f64>> {
    a.iter()
        .map(|x| {
            b.iter()
                .map(|y| {
                    let na: f64 = x.iter().map(|v| v.norm_sqr()).sum();
                    let nb: f64 = y.iter().map(|v| v.norm_sqr()).sum();
                    if na == 0.0 || nb == 0.0 {
                        0.0
                    } else {
                        crate::modal::mac(x, y)
                    }
                })
                .collect()
        })
        .collect()
}

/// AutoMAC of a measured set: how well its points tell its modes apart (off-diagonal near 1:
/// two modes look alike at these points).
pub fn auto_mac(shapes: &[Vec<Complex64>]) -> Vec<Vec<f64>> {
    cross_mac(shapes, shapes)
}

/// The pairs (i, j), i < j, of an AutoMAC above `limit`: modes the points cannot tell apart.
pub fn close_pairs(auto: &[Vec<f64>], limit: f64) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for (i, row) in auto.iter().enumerate() {
        for (j, v) in row.iter().enumerate().skip(i + 1) {
            if *v > limit {
                out.push((i, j, *v));
            }
        }
    }
    out
}
