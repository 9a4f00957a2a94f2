//! What the localisation's points and modes determine: each factor's unregularised
//! standard error (the Fisher information's inverse), and the zone pairs they cannot tell
//! apart.

use super::locate::SEPARABLE_SE;
use nalgebra::DMatrix;

/// Zone pairs whose estimates correlate beyond 0.9 in the covariance `m` and of which one at
/// least is not determined (`id_se` above [`SEPARABLE_SE`]): a strong correlation between
/// two zones that are each determined is already in their marginal standard errors.
pub(super) fn confused(m: &DMatrix<f64>, zones: usize, id_se: &[f64]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for a in 0..zones {
        for b in a + 1..zones {
            let loose = id_se[a] > SEPARABLE_SE || id_se[b] > SEPARABLE_SE;
            if loose && (m[(a, b)] / (m[(a, a)] * m[(b, b)]).sqrt()).abs() > 0.9 {
                out.push((a, b));
            }
        }
    }
    out
}

/// The unregularised Fisher information's inverse at no change (the points' and modes'
/// property), and from it each parameter's identifiability standard error (infinite where
/// the data do not see it at all).
pub(super) fn identifiability(f0: &DMatrix<f64>) -> (Option<DMatrix<f64>>, Vec<f64>) {
    let fi = f0
        .clone()
        .pseudo_inverse(1e-12 * f0.norm().max(1e-300))
        .ok();
    let se = (0..f0.nrows())
        .map(|i| {
            fi.as_ref().map_or(f64::INFINITY, |m| {
                let v = m[(i, i)];
                if v > 0.0 && f0[(i, i)] > 1e-12 * f0.norm() {
                    v.sqrt()
                } else {
                    f64::INFINITY
                }
            })
        })
        .collect();
    (fi, se)
}
