//! The shaft's angle against time, from the tachometer's edge times.

use super::edge_fit::EdgeFit;
use std::f64::consts::PI;

/// What the pulse clean-up changed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct PulseRepairs {
    /// Pulses missing (an interval of two or more pulse periods, bridged).
    pub missing: usize,
    /// Extra edges dropped (an interval much shorter than the period).
    pub doubled: usize,
}

/// The shaft angle θ(t) known at the tachometer's edges: `times_s[k]` is when the shaft
/// reached `angles_rad[k]` (θ = 0 at the first keyphasor edge, increasing by 2π/N per pulse of
/// an N-per-revolution tachometer, so the phase of an order is referred to that edge).
///
/// Between edges t(θ) is the cubic Hermite interpolant whose slopes are the derivatives of
/// the quadratic through three neighbouring edges (exact for constant angular acceleration up
/// to the curvature of t(θ), which is O(h⁴) small): this is the interpolation of computed order
/// tracking (Fyfe & Munck 1997, "Analysis of computed order tracking", MSSP 11).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedProfile {
    /// Edge times, s, increasing.
    pub times_s: Vec<f64>,
    /// Shaft angle at each edge, rad, increasing.
    pub angles_rad: Vec<f64>,
    /// dt/dθ at each edge, s/rad.
    slopes: Vec<f64>,
    /// True when θ = 0 is a once-per-revolution mark (phases are absolute); false for an rpm
    /// signal or a multi-pulse wheel without a reference (phases relative to the start).
    pub referenced: bool,
    /// The clean-up of the pulse train.
    pub repairs: PulseRepairs,
    /// The smoothing of edge times that carried no sub-sample timing (a square pulse), with
    /// its resolution; `None` where the edges were used as interpolated.
    pub edge_fit: Option<EdgeFit>,
    /// The noise of an rpm signal and what it leaves (the speed's and the angle's); `None`
    /// for pulses.
    pub rpm_noise: Option<super::rpm_signal::RpmNoise>,
}

impl SpeedProfile {
    /// The profile through `(times_s, angles_rad)` (at least 3 points, both increasing).
    pub(crate) fn new(
        times_s: Vec<f64>,
        angles_rad: Vec<f64>,
        referenced: bool,
        repairs: PulseRepairs,
    ) -> SpeedProfile {
        let slopes = slopes(&angles_rad, &times_s);
        SpeedProfile {
            times_s,
            angles_rad,
            slopes,
            referenced,
            repairs,
            edge_fit: None,
            rpm_noise: None,
        }
    }

    /// The profile through smoothed edges `(times_s, angles_rad)` with the fit's own dt/dθ
    /// `slopes` (s/rad) at each.
    pub(crate) fn smoothed(
        times_s: Vec<f64>,
        angles_rad: Vec<f64>,
        slopes: Vec<f64>,
        referenced: bool,
        repairs: PulseRepairs,
        fit: EdgeFit,
    ) -> SpeedProfile {
        let mut p = SpeedProfile::new(times_s, angles_rad, referenced, repairs);
        p.slopes = slopes;
        p.edge_fit = Some(fit);
        p
    }

    /// The time of a `duration_s` record the profile leaves out, s, before its first edge and
    /// after its last, counted only beyond two revolutions at the speed there (a keyphasor's
    /// first edge comes up to a revolution after the start, and a block needs whole
    /// revolutions): a tachometer that stops, or an rpm signal that drops to 0, leaves the
    /// rest of the record without a speed, so it is not analysed.
    pub fn left_out_s(&self, duration_s: f64) -> [f64; 2] {
        let speeds = self.speeds_rpm();
        let (Some(&t0), Some(&t1), Some(&n0), Some(&n1)) = (
            self.times_s.first(),
            self.times_s.last(),
            speeds.first(),
            speeds.last(),
        ) else {
            return [0.0, 0.0];
        };
        let slack = |rpm: f64| 2.0 * 60.0 / rpm.max(1e-9);
        let before = if t0 > slack(n0) { t0 } else { 0.0 };
        let after = if duration_s - t1 > slack(n1) {
            duration_s - t1
        } else {
            0.0
        };
        [before, after.max(0.0)]
    }

    /// The speed at each edge, rpm.
    pub fn speeds_rpm(&self) -> Vec<f64> {
        self.slopes.iter().map(|s| 30.0 / (PI * s)).collect()
    }

    /// The times at which the shaft reaches each of `angles` (increasing, inside the
    /// profile's angle range), s.
    pub fn times_at(&self, angles: &[f64]) -> Vec<f64> {
        let (a, t, s) = (&self.angles_rad, &self.times_s, &self.slopes);
        let first = angles.first().copied().unwrap_or(a[0]);
        let mut k = a
            .partition_point(|&x| x < first)
            .saturating_sub(1)
            .min(a.len() - 2);
        angles
            .iter()
            .map(|&th| {
                while k + 2 < a.len() && a[k + 1] < th {
                    k += 1;
                }
                hermite(a[k], a[k + 1], t[k], t[k + 1], s[k], s[k + 1], th)
            })
            .collect()
    }

    /// The mean speed from angle `from` to `to` (inside the profile's range), rpm: the
    /// revolutions over the time they take, (to − from)/∫(dt/dθ)dθ, where square-pulse edges
    /// were smoothed ([`EdgeFit`]) from the fit's dt/dθ at the edges (the trapezoidal rule,
    /// linear between edges), else from the edge times themselves (`times_at`). The smoothed
    /// edges' slopes carry the stated resolution; differences of their times do not: a
    /// sample's jump inside the windows moves the fitted times of neighbouring edges
    /// differently, which set block speeds of a linear coast-down 0.1–0.18 % off where
    /// 0.09 % was stated.
    pub fn mean_rpm(&self, from: f64, to: f64) -> f64 {
        let rpm = |dt_per_rad: f64| 30.0 / (PI * dt_per_rad);
        if self.edge_fit.is_none() {
            let t = self.times_at(&[from, to]);
            return rpm((t[1] - t[0]) / (to - from));
        }
        let (a, s) = (&self.angles_rad, &self.slopes);
        let slope_at = |th: f64| {
            let k = a.partition_point(|&x| x < th).clamp(1, a.len() - 1);
            let f = ((th - a[k - 1]) / (a[k] - a[k - 1])).clamp(0.0, 1.0);
            s[k - 1] + f * (s[k] - s[k - 1])
        };
        let mut pts = vec![(from, slope_at(from))];
        let inside = a.partition_point(|&x| x <= from)..a.partition_point(|&x| x < to);
        pts.extend(inside.map(|k| (a[k], s[k])));
        pts.push((to, slope_at(to)));
        let integral: f64 = pts
            .windows(2)
            .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
            .sum();
        rpm(integral / (to - from))
    }

    /// The first and last angle covered, rad.
    pub fn angle_range(&self) -> (f64, f64) {
        (
            self.angles_rad[0],
            *self.angles_rad.last().expect("3 points"),
        )
    }
}

/// Cubic Hermite interpolation on [x0, x1].
fn hermite(x0: f64, x1: f64, y0: f64, y1: f64, d0: f64, d1: f64, x: f64) -> f64 {
    let h = x1 - x0;
    let u = (x - x0) / h;
    let (u2, u3) = (u * u, u * u * u);
    (2.0 * u3 - 3.0 * u2 + 1.0) * y0
        + (u3 - 2.0 * u2 + u) * h * d0
        + (-2.0 * u3 + 3.0 * u2) * y1
        + (u3 - u2) * h * d1
}

/// dy/dx at each point from the quadratic through it and its neighbours (one-sided at the
/// ends).
fn slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let quad = |i0: usize, at: usize| {
        // Derivative at x[at] of the quadratic through points i0, i0+1, i0+2.
        let (xa, xb, xc) = (x[i0], x[i0 + 1], x[i0 + 2]);
        let (ya, yb, yc) = (y[i0], y[i0 + 1], y[i0 + 2]);
        let t = x[at];
        ya * ((t - xb) + (t - xc)) / ((xa - xb) * (xa - xc))
            + yb * ((t - xa) + (t - xc)) / ((xb - xa) * (xb - xc))
            + yc * ((t - xa) + (t - xb)) / ((xc - xa) * (xc - xb))
    };
    (0..n)
        .map(|i| {
            let i0 = i.saturating_sub(1).min(n - 3);
            quad(i0, i)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_acceleration_is_followed_between_pulses() {
        // θ(t) = ω0 t + α t²/2: t(θ) = (−ω0 + sqrt(ω0² + 2αθ))/α.
        let (w0, alpha) = (2.0 * PI * 50.0, -2.0 * PI * 2.0);
        let t_of = |th: f64| (-w0 + (w0 * w0 + 2.0 * alpha * th).sqrt()) / alpha;
        let angles: Vec<f64> = (0..60).map(|k| 2.0 * PI * k as f64).collect();
        let times: Vec<f64> = angles.iter().map(|&a| t_of(a)).collect();
        let p = SpeedProfile::new(times, angles, true, PulseRepairs::default());
        let probe: Vec<f64> = (0..500).map(|j| 0.1 + j as f64 * 0.7).collect();
        for (th, t) in probe.iter().zip(p.times_at(&probe)) {
            // 1e-8 s is 2e-4 degrees of shaft angle at 50 rev/s (the one-sided slope at the
            // first edge is the worst place).
            assert!((t - t_of(*th)).abs() < 1e-8, "{th}: {t} vs {}", t_of(*th));
        }
        let rpm = p.speeds_rpm();
        assert!((rpm[0] - 3000.0).abs() < 0.01, "{}", rpm[0]);
    }
}
