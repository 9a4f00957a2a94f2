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

/// Phasors averaged (complex, centred, in speed order) before the direction is decided, as
/// for the critical speeds: a single block's 3σ test flickers near where |W₊| = |W₋| and at
/// low amplitudes.
const SMOOTHING_POINTS: usize = 5;

/// The whirl of X/Y phasors `x`, `y` (same blocks, the Y probe 90° from X in the direction of
/// rotation): with X = Re(a e^{inθ}) and Y = Re(b e^{inθ}), X + iY = W₊e^{inθ} + W₋e^{−inθ},
/// W₊ = (a + ib)/2, W₋ = conj(a − ib)/2. `sigma` is the phasors' noise (per component), which
/// makes each of |W±| uncertain by σ/√2 per block. The amplitudes and the direction are those
/// of the phasors averaged over five consecutive speeds (σ/√k for k averaged).
pub fn whirl_track(
    speeds_rpm: &[f64],
    x: &[Complex64],
    y: &[Complex64],
    sigma: f64,
) -> WhirlSummary {
    let i = Complex64::new(0.0, 1.0);
    let mut raw: Vec<(f64, Complex64, Complex64)> = speeds_rpm
        .iter()
        .zip(x.iter().zip(y))
        .map(|(&s, (&a, &b))| (s, a, b))
        .collect();
    raw.sort_by(|p, q| p.0.total_cmp(&q.0));
    let h = SMOOTHING_POINTS / 2;
    let points: Vec<WhirlPoint> = (0..raw.len())
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(h), (k + h + 1).min(raw.len()));
            let m = (hi - lo) as f64;
            let a = raw[lo..hi].iter().map(|p| p.1).sum::<Complex64>() / m;
            let b = raw[lo..hi].iter().map(|p| p.2).sum::<Complex64>() / m;
            let (f, bw) = (((a + i * b) / 2.0).norm(), ((a - i * b) / 2.0).norm());
            // |W₊| − |W₋| has standard error σ/√m (two independent σ/√(2m)).
            let direction = if (f - bw).abs() < 3.0 * sigma / m.sqrt() {
                Direction::Undecided
            } else if f > bw {
                Direction::Forward
            } else {
                Direction::Backward
            };
            WhirlPoint {
                speed_rpm: raw[k].0,
                forward: f,
                backward: bw,
                direction,
            }
        })
        .collect();
    let backward_ranges_rpm = ranges(&points);
    WhirlSummary {
        points,
        backward_ranges_rpm,
    }
}

/// Backward runs of at least three points; runs separated by undecided points only (no
/// forward point between them) are one range.
fn ranges(points: &[WhirlPoint]) -> Vec<[f64; 2]> {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut start: Option<usize> = None;
    for (k, p) in points.iter().enumerate() {
        let back = p.direction == Direction::Backward;
        match (back, start) {
            (true, None) => start = Some(k),
            (false, Some(s)) => {
                if k - s >= 3 {
                    runs.push((s, k - 1));
                }
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        if points.len() - s >= 3 {
            runs.push((s, points.len() - 1));
        }
    }
    let mut merged: Vec<(usize, usize)> = Vec::new();
    for (s, e) in runs {
        match merged.last_mut() {
            Some(last)
                if points[last.1..s]
                    .iter()
                    .all(|p| p.direction != Direction::Forward) =>
            {
                last.1 = e
            }
            _ => merged.push((s, e)),
        }
    }
    merged
        .into_iter()
        .map(|(s, e)| [points[s].speed_rpm, points[e].speed_rpm])
        .collect()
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
