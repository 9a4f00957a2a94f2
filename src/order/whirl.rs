//! Forward and backward whirl from an X/Y probe pair: the full spectrum of the complex signal
//! X + iY at ±n× (Goldman & Muszynska, "Application of full spectrum to rotating machinery
//! diagnostics", Orbit 1999).

use num_complex::Complex64;

/// The sense of an orbit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// With the rotation (the +n× line of the full spectrum dominates).
    Forward,
    /// Against the rotation (−n× dominates).
    Backward,
    /// The two lines within three standard errors: a nearly straight orbit, or noise.
    Undecided,
}

/// The full spectrum at one speed.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WhirlPoint {
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// |W₊|: amplitude of the forward circle (the orbit's semi-major axis is |W₊| + |W₋|).
    pub forward: f64,
    /// |W₋|: amplitude of the backward circle.
    pub backward: f64,
    /// Which dominates.
    pub direction: Direction,
}

/// Speed ranges of each whirl direction.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WhirlSummary {
    /// Per point.
    pub points: Vec<WhirlPoint>,
    /// Contiguous speed ranges (low, high, rpm) where the whirl is backward, each of at least
    /// three points.
    pub backward_ranges_rpm: Vec<[f64; 2]>,
}

/// The whirl of X/Y phasors `x`, `y` (same blocks, the Y probe 90° from X in the direction of
/// rotation): with X = Re(a e^{inθ}) and Y = Re(b e^{inθ}), X + iY = W₊e^{inθ} + W₋e^{−inθ},
/// W₊ = (a + ib)/2, W₋ = conj(a − ib)/2. `sigma` is the phasors' noise (per component), which
/// makes each of |W±| uncertain by σ/√2.
pub fn whirl_track(
    speeds_rpm: &[f64],
    x: &[Complex64],
    y: &[Complex64],
    sigma: f64,
) -> WhirlSummary {
    let i = Complex64::new(0.0, 1.0);
    let mut points: Vec<WhirlPoint> = speeds_rpm
        .iter()
        .zip(x.iter().zip(y))
        .map(|(&s, (&a, &b))| {
            let (f, bw) = (((a + i * b) / 2.0).norm(), ((a - i * b) / 2.0).norm());
            // |W₊| − |W₋| has standard error σ (two independent σ/√2).
            let direction = if (f - bw).abs() < 3.0 * sigma {
                Direction::Undecided
            } else if f > bw {
                Direction::Forward
            } else {
                Direction::Backward
            };
            WhirlPoint {
                speed_rpm: s,
                forward: f,
                backward: bw,
                direction,
            }
        })
        .collect();
    points.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    let backward_ranges_rpm = ranges(&points);
    WhirlSummary {
        points,
        backward_ranges_rpm,
    }
}

fn ranges(points: &[WhirlPoint]) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    for (k, p) in points.iter().enumerate() {
        let back = p.direction == Direction::Backward;
        match (back, start) {
            (true, None) => start = Some(k),
            (false, Some(s)) => {
                if k - s >= 3 {
                    out.push([points[s].speed_rpm, points[k - 1].speed_rpm]);
                }
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        if points.len() - s >= 3 {
            out.push([points[s].speed_rpm, points[points.len() - 1].speed_rpm]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circle_against_the_rotation_is_backward() {
        // X = cos θ, Y = −sin θ: a = 1, b = i (Re(i e^{iθ}) = −sin θ).
        let s = [1000.0, 1001.0, 1002.0];
        let x = [Complex64::new(1.0, 0.0); 3];
        let y = [Complex64::new(0.0, 1.0); 3];
        let w = whirl_track(&s, &x, &y, 1e-3);
        assert!(w.points.iter().all(|p| p.direction == Direction::Backward));
        assert!((w.points[0].backward - 1.0).abs() < 1e-12 && w.points[0].forward < 1e-12);
        assert_eq!(w.backward_ranges_rpm, vec![[1000.0, 1002.0]]);
    }
}
