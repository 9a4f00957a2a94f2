//! The half-power amplification factor of noise-free phasors on a given speed grid, by the
//! very steps `critical_speeds` measures it with: the model's response sampled where the
//! run-up's points fell gives the AF the measurement would have found on it.
//!
//! On a grid of a few rpm the measurement's steps — the vertex of a cubic of 1/a², the
//! parabola's top, the 5-point complex average, linear interpolation at 1/√2 — move the AF
//! by 0.1–0.3 % from the continuous response's N_c/(N₂ − N₁) (the exciter's coast-down, 3
//! rpm per point, a 1.75 % critical): a standard error of the AF at 40 dB, and, with a
//! bearing's stiffness and damping both fitted, 2–4 standard errors of its stiffness. The
//! same steps on the model's response cancel them.

use super::critical::{half_power, smoothed, vertex};
use num_complex::Complex64;

/// The AF N_c/(N₂ − N₁) of noise-free `points` (speed rpm, phasor; any order) around the
/// largest smoothed amplitude among them, with the measurement's `smoothing_points`: `None`
/// where the amplitude does not fall to 1/√2 on both sides inside the points, or there are
/// fewer than 5.
///
/// The least-squares fits of the top are weighted as for noise σ (2σ/a³ for 1/a²): only
/// their ratios matter, so any σ > 0 gives the same vertex; 1e-9 of the peak is taken.
pub fn grid_half_power_af(points: &[(f64, Complex64)], smoothing_points: usize) -> Option<f64> {
    if points.len() < 5 || smoothing_points % 2 == 0 {
        return None;
    }
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    let speed: Vec<f64> = p.iter().map(|q| q.0).collect();
    let raw: Vec<f64> = p.iter().map(|q| q.1.norm()).collect();
    let amp: Vec<f64> = smoothed(&p, smoothing_points)
        .iter()
        .map(|c| c.norm())
        .collect();
    let i = (0..amp.len()).max_by(|&a, &b| amp[a].total_cmp(&amp[b]))?;
    let sigma = 1e-9 * amp[i];
    let top = vertex(&speed, &raw, &amp, i, sigma, sigma);
    let level = top.amplitude / 2f64.sqrt();
    let (n1, _) = half_power(&speed, &amp, i, -1, level)?;
    let (n2, _) = half_power(&speed, &amp, i, 1, level)?;
    Some(top.speed_rpm / (n2 - n1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A single mode's response r²/(1 − r² + 2iζr) on a fine grid gives the half-power AF
    /// of its closed form: the peak and half-power speeds of |H| solve quadratics in r²,
    /// AF → 1/(2ζ)·(1 + O(ζ²)); on a grid of 1/40 of the band, within 0.3 %.
    #[test]
    fn a_single_mode_on_a_fine_grid_gives_its_closed_form_af() {
        let (wn, z) = (2000.0, 0.02);
        let pts: Vec<(f64, Complex64)> = (0..400)
            .map(|k| {
                let n = 1800.0 + k as f64;
                let r = n / wn;
                (n, r * r / Complex64::new(1.0 - r * r, 2.0 * z * r))
            })
            .collect();
        // |H|² = r⁴/((1 − r²)² + 4ζ²r²): its peak and half-power points, in r².
        let h2 = |r2: f64| r2 * r2 / ((1.0 - r2).powi(2) + 4.0 * z * z * r2);
        let r2p = 1.0 / (1.0 - 2.0 * z * z);
        let level = 0.5 * h2(r2p);
        let root = |mut lo: f64, mut hi: f64| {
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if (h2(m) - level).signum() == (h2(lo) - level).signum() {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        };
        let (r1, r2) = (root(0.8, r2p).sqrt(), root(r2p, 1.2).sqrt());
        let exact = r2p.sqrt() / (r2 - r1);
        let af = grid_half_power_af(&pts, 5).unwrap();
        assert!((af / exact - 1.0).abs() < 3e-3, "{af} vs {exact}");
    }
}
