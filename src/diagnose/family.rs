//! The family-wise rule for "changed" calls: Holm's step-down Bonferroni procedure (Holm,
//! "A simple sequentially rejective multiple test procedure", *Scand. J. Statist.* 6, 1979).
//!
//! A localisation calls zones (and the uniform modulus factor) changed from several tests at
//! once, and a diagnosis states several parameters' changes. Each at 2 standard errors, m
//! such tests of an unchanged rotor raise at least one false call with probability up to
//! 1 − 0.954^m (about 21 % for five zones). Holm's rule keeps that probability at most α
//! whatever the tests' dependence: the p-values sorted ascending, p₍ₖ₎ (k from 0) is
//! rejected while every p₍ᵢ₎ ≤ α/(m − i) for i ≤ k. Its first threshold is Bonferroni's α/m;
//! it rejects at least what Bonferroni does.

use statrs::distribution::{ContinuousCDF, Normal};

/// The two-sided p-value of an estimate `z` standard errors from no change (normal).
pub(super) fn two_sided(z: f64) -> f64 {
    if !z.is_finite() {
        return if z.is_nan() { 1.0 } else { 0.0 };
    }
    2.0 * Normal::standard().sf(z.abs())
}

/// Which of the tests with p-values `p` Holm's rule rejects at family-wise level `alpha`
/// (`None`: not in the family, never rejected, and not counted in m).
pub(super) fn holm(p: &[Option<f64>], alpha: f64) -> Vec<bool> {
    let mut order: Vec<usize> = (0..p.len()).filter(|&i| p[i].is_some()).collect();
    order.sort_by(|&a, &b| p[a].unwrap_or(1.0).total_cmp(&p[b].unwrap_or(1.0)));
    let m = order.len();
    let mut out = vec![false; p.len()];
    for (i, &k) in order.iter().enumerate() {
        if p[k].unwrap_or(1.0) > alpha / (m - i) as f64 {
            break;
        }
        out[k] = true;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holm_steps_down_from_bonferronis_threshold_and_stops_at_the_first_failure() {
        // α = 0.05, m = 4: thresholds 0.0125, 0.01667, 0.025, 0.05. 0.01 and 0.015 pass,
        // 0.03 fails (> 0.025), so 0.04 is not rejected although below 0.05.
        let p = [Some(0.04), Some(0.01), None, Some(0.03), Some(0.015)];
        assert_eq!(holm(&p, 0.05), vec![false, true, false, false, true]);
        // One test: the plain level.
        assert_eq!(holm(&[Some(0.049)], 0.05), vec![true]);
        assert_eq!(holm(&[None, None], 0.05), vec![false, false]);
    }

    #[test]
    fn two_standard_errors_are_a_p_value_of_4_6_percent() {
        assert!((two_sided(2.0) - 0.0455003).abs() < 1e-6);
        assert!((two_sided(-2.0) - two_sided(2.0)).abs() < 1e-15);
        assert_eq!(two_sided(f64::INFINITY), 0.0);
        assert_eq!(two_sided(f64::NAN), 1.0);
    }
}
