//! A whirl root's fingerprint for tracking lines across speeds: W and L·Φ of its undamped
//! mode shape at fixed points along the shaft and each sleeve (comparable between speeds
//! whatever mesh each used), and the MAC between two fingerprints.

use super::modes::ModeShape;
use super::rotor::Rotor;

/// Samples of a fingerprint along the shaft and along each sleeve.
const SHAFT_SAMPLES: usize = 48;
const SLEEVE_SAMPLES: usize = 16;

fn interpolate(points: &[super::modes::ShapePoint], x: f64) -> (f64, f64) {
    match points.iter().position(|s| s.x_m >= x) {
        None => points.last().map_or((0.0, 0.0), |s| (s.w, s.phi)),
        Some(0) => (points[0].w, points[0].phi),
        Some(i) => {
            let (a, b) = (points[i - 1], points[i]);
            if b.x_m == a.x_m {
                (b.w, b.phi)
            } else {
                let t = (x - a.x_m) / (b.x_m - a.x_m);
                (a.w + t * (b.w - a.w), a.phi + t * (b.phi - a.phi))
            }
        }
    }
}

/// W and L·Φ at fixed points: comparable between speeds whatever mesh each used.
pub(super) fn fingerprint(rotor: &Rotor, shape: &ModeShape) -> Vec<f64> {
    let length = rotor.length_m();
    let mut v = Vec::with_capacity(2 * (SHAFT_SAMPLES + SLEEVE_SAMPLES * shape.sleeves.len()));
    let mut push = |points: &[super::modes::ShapePoint], x0: f64, x1: f64, n: usize| {
        for i in 0..n {
            let x = x0 + (x1 - x0) * (i as f64 + 0.5) / n as f64;
            let (w, phi) = interpolate(points, x);
            v.push(w);
            v.push(phi * length);
        }
    };
    push(&shape.shaft, 0.0, length, SHAFT_SAMPLES);
    for (name, points) in &shape.sleeves {
        if let Some(s) = rotor.sleeves.iter().find(|s| &s.name == name) {
            push(points, s.start_m, s.end_m(), SLEEVE_SAMPLES);
        }
    }
    v
}

pub(super) fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab * ab / (aa * bb)
    }
}
