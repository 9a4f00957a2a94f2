//! API 684 (and API 617 §2.6.2.10) separation margins.

/// The separation margin of a critical speed from the operating speed, % of the operating
/// speed: |N_c − N_op| / N_op × 100.
pub fn separation_margin_pct(critical_rpm: f64, operating_rpm: f64) -> f64 {
    100.0 * (critical_rpm - operating_rpm).abs() / operating_rpm
}

/// The margin API 684 requires for a critical of amplification factor `af`, % of the operating
/// speed: none (`Some(0.0)`) below AF = 2.5 (critically damped); else, for a critical below
/// the operating speed, min(16, 17·(1 − 1/(AF − 1.5))), above it
/// min(26, 10 + 17·(1 − 1/(AF − 1.5))). One operating speed stands for both the minimum and
/// the maximum continuous speed. `None` when the AF is unknown.
pub fn required_margin_pct(af: Option<f64>, critical_rpm: f64, operating_rpm: f64) -> Option<f64> {
    let af = af?;
    if !af.is_finite() {
        return None;
    }
    if af < 2.5 {
        return Some(0.0);
    }
    let base = 17.0 * (1.0 - 1.0 / (af - 1.5));
    Some(if critical_rpm < operating_rpm {
        base.min(16.0)
    } else {
        (10.0 + base).min(26.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margins_follow_api_684() {
        // AF = 1/(2ζ) = 10 for ζ = 5 %: 17(1 − 1/8.5) = 15.0 % below, 25.0 % above.
        let below = required_margin_pct(Some(10.0), 2000.0, 3000.0).unwrap();
        assert!((below - 17.0 * (1.0 - 1.0 / 8.5)).abs() < 1e-12);
        let above = required_margin_pct(Some(10.0), 4000.0, 3000.0).unwrap();
        assert!((above - (10.0 + 17.0 * (1.0 - 1.0 / 8.5))).abs() < 1e-12);
        assert_eq!(required_margin_pct(Some(50.0), 4000.0, 3000.0), Some(26.0));
        assert_eq!(required_margin_pct(Some(2.0), 2000.0, 3000.0), Some(0.0));
        assert_eq!(required_margin_pct(None, 2000.0, 3000.0), None);
        assert!((separation_margin_pct(2700.0, 3000.0) - 10.0).abs() < 1e-12);
    }
}
