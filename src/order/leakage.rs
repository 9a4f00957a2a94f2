//! The leakage floor of an order: what the other orders, changing within a block, put into its
//! bin — a peak of one order that does not stand out of it is no critical of that order.

use super::critical::MeasuredCritical;
use super::track::OrderTrack;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Factor by which a critical's peak amplitude must exceed the leakage bound of
/// [`leakage_bound`] at its speed. On fast coast-downs through a 2 % critical (the run-up
/// trial's 3600 → 600 rpm in 10 s, the band crossed in 9 revolutions; a two-disk rotor's
/// 6000 → 500 rpm in 30 s) the 2× and 3× leaks measured 1.01 to 1.07 times the bound and the
/// phantom 2× peaks it made 1.35 to 1.43 times the linear term alone; 3 leaves room for the
/// curvature of the phasor within a block (the bound is its linear term) at sweeps twice as
/// fast, and a real order-n critical away from a 1× critical has no leak to stand out of.
pub(super) const LEAKAGE_Z: f64 = 3.0;

/// The orders to track so that the leakage into each requested one can be bounded: the
/// requested ones, order 1 and each requested order's neighbours one bin away (the leak falls
/// as 1/|m − n|, so they and the 1× carry nearly all of it).
pub(super) fn with_neighbours(orders: &[f64], revs_per_block: usize) -> Vec<f64> {
    let step = 1.0 / revs_per_block.max(1) as f64;
    let mut out: Vec<f64> = orders.to_vec();
    let mut add = |n: f64| {
        if n > 0.5 * step && !out.iter().any(|&m| (m - n).abs() < 1e-9) {
            out.push(n);
        }
    };
    add(1.0);
    for &n in orders {
        add(n - step);
        add(n + step);
    }
    out
}

/// Keeps only the first `keep` orders of a track (the requested ones, before the neighbours
/// added by [`with_neighbours`]).
pub(super) fn keep_orders(track: &mut OrderTrack, keep: usize) {
    track.orders.truncate(keep);
    for p in &mut track.points {
        p.phasors.truncate(keep);
    }
}

/// Per point of `track`, the bound on what the other tracked orders leak into order index `m`.
///
/// A real signal's order n is (a e^{inθ} + ā e^{−inθ})/2; where a changes within a block of B
/// revolutions, a(u) = a₀ + a₁u (u from −½ to ½ across it), the DFT at order m ≠ n gets
/// a₁/(2πB(m − n)) of the first half and ā₁/(2πB(m + n)) of the mirror (the integral of
/// u e^{−2πiBku} over the block is i/(2πBk)); a₁ ≈ (a_{k+1} − a_{k−1})/2 from the
/// neighbouring blocks. The bound adds the magnitudes over every other tracked order.
pub(super) fn leakage_bound(track: &OrderTrack, m: usize) -> Vec<f64> {
    let b = track.resolution.order.recip();
    let pts = &track.points;
    let last = pts.len().saturating_sub(1);
    (0..pts.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(last));
            let span = (hi - lo).max(1) as f64;
            track
                .orders
                .iter()
                .enumerate()
                .filter(|&(n, _)| n != m)
                .map(|(n, &order)| {
                    let slope: Complex64 = (pts[hi].phasors[n] - pts[lo].phasors[n]) / span;
                    let om = track.orders[m];
                    let gain = 1.0 / (om - order).abs() + 1.0 / (om + order);
                    slope.norm() * gain / (2.0 * PI * b)
                })
                .sum()
        })
        .collect()
}

/// The criticals of `criticals` that stand out of their order's leakage floor by
/// [`LEAKAGE_Z`], and a note for each one dropped. The floor of a critical is the largest
/// bound over its half-power band (± 1 % without one).
pub(super) fn above_leakage(
    criticals: Vec<MeasuredCritical>,
    track: &OrderTrack,
) -> (Vec<MeasuredCritical>, Vec<String>) {
    let bounds: Vec<Vec<f64>> = (0..track.orders.len())
        .map(|m| leakage_bound(track, m))
        .collect();
    let mut dropped: Vec<(f64, f64, f64)> = Vec::new();
    let kept = criticals
        .into_iter()
        .filter(|c| {
            let Some(m) = track
                .orders
                .iter()
                .position(|&n| (n - c.order).abs() < 1e-9)
            else {
                return true;
            };
            let w = 0.01 * c.speed_rpm;
            let lo = c.half_power_rpm[0].unwrap_or(c.speed_rpm - w);
            let hi = c.half_power_rpm[1].unwrap_or(c.speed_rpm + w);
            let floor = track
                .points
                .iter()
                .zip(&bounds[m])
                .filter(|(p, _)| (lo..=hi).contains(&p.speed_rpm))
                .map(|(_, &l)| l)
                .fold(0.0, f64::max);
            let stands = c.peak_amplitude >= LEAKAGE_Z * floor;
            if !stands {
                dropped.push((c.order, c.speed_rpm, c.peak_amplitude / floor.max(1e-300)));
            }
            stands
        })
        .collect();
    (kept, leakage_notes(&dropped))
}

/// One note per order for the peaks (order, speed, amplitude over the leakage bound) that
/// were not listed.
fn leakage_notes(dropped: &[(f64, f64, f64)]) -> Vec<String> {
    let mut orders: Vec<f64> = dropped.iter().map(|d| d.0).collect();
    orders.sort_by(f64::total_cmp);
    orders.dedup();
    orders
        .iter()
        .map(|&n| {
            let peaks: Vec<String> = dropped
                .iter()
                .filter(|d| d.0 == n)
                .map(|d| format!("{:.1} rpm ({:.2}×)", d.1, d.2))
                .collect();
            format!(
                "{n}× peaks not listed as criticals, as they stand less than {LEAKAGE_Z} times above the leakage that the other orders, changing within a revolution there, put into order {n}: {} (peak amplitude over that leakage)",
                peaks.join(", ")
            )
        })
        .collect()
}
