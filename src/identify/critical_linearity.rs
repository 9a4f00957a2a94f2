//! Whether the linearised standard errors of a fit to measured critical speeds describe it:
//! the χ² rise one standard error along each principal direction of the covariance gives.

use super::criticals::{cost, CriticalProblem, Iterate, LINEAR_RISE};

/// Per parameter, whether the linearised standard errors describe the fit at `x`: along each
/// principal direction v of (JᵀJ)⁻¹ (eigenvalue 1/λ), the step ±v/√λ raises a linear
/// model's χ² by exactly 1; the model's own rise must lie within [`LINEAR_RISE`] and its
/// reciprocal of that, both ways, for every direction a parameter takes part in (|v_k| >
/// 0.1): the flags, and the first direction that failed, by its rises.
pub(super) fn linear_directions(
    problem: &CriticalProblem,
    x: &Iterate,
    (lo, hi): (&[f64], &[f64]),
) -> (Vec<bool>, Option<String>) {
    let n = x.u.len();
    let jtj = x.j.transpose() * &x.j;
    let eig = nalgebra::SymmetricEigen::new(jtj);
    let c0 = cost(&x.r);
    let mut ok = vec![true; n];
    let mut first = None;
    for (i, &lambda) in eig.eigenvalues.iter().enumerate() {
        let v = eig.eigenvectors.column(i);
        let rises: Vec<Option<f64>> = [1.0, -1.0]
            .iter()
            .map(|sign| {
                if !(lambda > 0.0) {
                    return None;
                }
                let u: Vec<f64> = (0..n)
                    .map(|k| x.u[k] + sign * v[k] / lambda.sqrt())
                    .collect();
                let inside = (0..n).all(|k| u[k] >= lo[k] && u[k] <= hi[k]);
                let (r, _) = inside.then(|| problem.residuals(&u).ok()).flatten()?;
                (r.len() == x.r.len()).then(|| cost(&r) - c0)
            })
            .collect();
        let fine = rises
            .iter()
            .all(|r| r.is_some_and(|d| (LINEAR_RISE..=1.0 / LINEAR_RISE).contains(&d)));
        if fine {
            continue;
        }
        for k in (0..n).filter(|&k| v[k].abs() > 0.1) {
            ok[k] = false;
        }
        first.get_or_insert_with(|| {
            let show = |r: &Option<f64>| r.map_or("no value (past a bound or no model)".into(), |d| format!("{d:.2}"));
            format!(
                "one standard error either way along a principal direction of their covariance raises χ² by {} and {}, not 1",
                show(&rises[0]),
                show(&rises[1])
            )
        });
    }
    (ok, first)
}
