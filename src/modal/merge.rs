//! Two poles that the FRFs cannot tell from one mode are reported as one.
//!
//! A linear model fitted to a mode whose frequency drifts as it decays (a joint or a clamp
//! that softens with amplitude) puts two poles on its one peak: the ARTS-Lab cantilever's
//! first mode rings at 6.617 Hz just after the impulse and at 6.67 Hz 20 s later, and the
//! estimator gave 6.609 Hz (ζ 0.41 %) and 6.638 Hz (ζ 0.20 %), each with a spread of 0.004 Hz
//! — two confident modes where the published value is one at 6.62 Hz. Two modes of one
//! structure can be that close only where their shapes differ (two planes of a rotor with a
//! keyway measured in both, a roving hammer over points where they differ); where the shapes
//! over every FRF are one shape ([`MIN_SHAPE_MAC`], or a single FRF, which has no shape to
//! compare) and the poles lie within [`MAX_SEPARATION_BANDWIDTHS`] of their half-power
//! bandwidth, the FRFs carry nothing that sets the pair apart from one mode whose frequency
//! moves over the record. Such a pair is one mode, fitted again as one pole, its spread
//! widened to cover both poles ([`covering_spread`]), and a note says why.

use super::lscf::Pole;
use super::lsfd::{mac, ModeShapeEstimate};
use super::stabilization::SelectedMode;

/// Shapes whose MAC is at least this are one shape.
pub const MIN_SHAPE_MAC: f64 = 0.99;

/// Poles closer than this many of their mean half-power bandwidths (ζ₁f₁ + ζ₂f₂, the
/// window's decay included: the bandwidth the FRFs show) with one shape are one mode.
pub const MAX_SEPARATION_BANDWIDTHS: f64 = 1.0;

/// A pair of poles reported as one mode: the mode that replaces them, the two poles' frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MergedPair {
    /// The mode that stands for both (its pole to be refined again).
    pub mode: SelectedMode,
    /// The two poles' frequencies, Hz.
    pub frequencies_hz: (f64, f64),
}

/// Whether the modes `a` and `b` (shapes fitted at their poles) are one mode by the module's
/// rule.
fn indistinct(a: &ModeShapeEstimate, b: &ModeShapeEstimate) -> bool {
    let bandwidth =
        a.pole.damping_ratio * a.pole.frequency_hz + b.pole.damping_ratio * b.pole.frequency_hz;
    let apart = (a.pole.frequency_hz - b.pole.frequency_hz).abs();
    apart < MAX_SEPARATION_BANDWIDTHS * bandwidth && mac(&a.shape, &b.shape) >= MIN_SHAPE_MAC
}

/// `selected` (ascending, `shapes` fitted at their poles) with each pair of neighbours that
/// is one mode replaced by one mode: its pole the residue-weighted mean of the two, its
/// spreads the mixture's ([`covering_spread`]), its orders the larger; and the pairs merged.
/// `None` where no pair is.
pub(crate) fn merge_indistinct(
    selected: &[SelectedMode],
    shapes: &[ModeShapeEstimate],
) -> Option<(Vec<SelectedMode>, Vec<MergedPair>)> {
    if selected.len() != shapes.len() {
        return None;
    }
    let mut out: Vec<SelectedMode> = Vec::with_capacity(selected.len());
    let mut merged = Vec::new();
    let mut k = 0;
    while k < selected.len() {
        if k + 1 < selected.len() && indistinct(&shapes[k], &shapes[k + 1]) {
            let pair = merge(
                (&selected[k], &shapes[k]),
                (&selected[k + 1], &shapes[k + 1]),
            );
            out.push(pair.mode);
            merged.push(pair);
            k += 2;
        } else {
            out.push(selected[k]);
            k += 1;
        }
    }
    (!merged.is_empty()).then_some((out, merged))
}

/// The one mode standing for `a` and `b`, weighted by their residues' energy.
fn merge(
    (a, sa): (&SelectedMode, &ModeShapeEstimate),
    (b, sb): (&SelectedMode, &ModeShapeEstimate),
) -> MergedPair {
    let energy = |s: &ModeShapeEstimate| s.residues.iter().map(|r| r.norm_sqr()).sum::<f64>();
    let (ea, eb) = (energy(sa), energy(sb));
    let wa = if ea + eb > 0.0 { ea / (ea + eb) } else { 0.5 };
    let wb = 1.0 - wa;
    let (pa, pb) = (sa.pole, sb.pole);
    let pole = Pole {
        frequency_hz: wa * pa.frequency_hz + wb * pb.frequency_hz,
        damping_ratio: wa * pa.damping_ratio + wb * pb.damping_ratio,
    };
    let mixture = |x: (f64, f64), s: (f64, f64)| {
        (wa * s.0 * s.0 + wb * s.1 * s.1 + wa * wb * (x.0 - x.1).powi(2)).sqrt()
    };
    MergedPair {
        mode: SelectedMode {
            pole,
            frequency_spread_hz: mixture(
                (pa.frequency_hz, pb.frequency_hz),
                (a.frequency_spread_hz, b.frequency_spread_hz),
            ),
            damping_spread: mixture(
                (pa.damping_ratio, pb.damping_ratio),
                (a.damping_spread, b.damping_spread),
            ),
            orders: a.orders.max(b.orders),
        },
        frequencies_hz: (pa.frequency_hz, pb.frequency_hz),
    }
}

/// `ranges` (the poles merged so far, each the span of the poles one mode stands for) with
/// the pairs of a new round: a pair one of whose poles is the mode of an earlier range (within
/// that range's width of its middle) spans that range too.
pub(crate) fn widen(ranges: Vec<(f64, f64)>, pairs: &[MergedPair]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut left = ranges;
    for p in pairs {
        let (mut lo, mut hi) = p.frequencies_hz;
        let (a, b) = (lo, hi);
        left.retain(|&(r0, r1)| {
            let mid = 0.5 * (r0 + r1);
            let inside = |x: f64| (x - mid).abs() <= r1 - r0;
            if inside(a) || inside(b) {
                lo = lo.min(r0);
                hi = hi.max(r1);
                false
            } else {
                true
            }
        });
        out.push((lo, hi));
    }
    out.extend(left);
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

/// The spread of a merged mode refined to `frequency_hz` from `spread_hz`: at least half its
/// distance to the farther of the pair's poles, so that both lie within two spreads of it.
pub(crate) fn covering_spread(frequency_hz: f64, spread_hz: f64, pair: (f64, f64)) -> f64 {
    let far = (frequency_hz - pair.0)
        .abs()
        .max((frequency_hz - pair.1).abs());
    spread_hz.max(0.5 * far)
}

/// The note for the poles merged over `pair` (its lowest and highest), reported as the mode at `frequency_hz`.
pub(crate) fn note(frequency_hz: f64, spread_hz: f64, pair: (f64, f64)) -> String {
    format!(
        "{frequency_hz:.3} Hz (± {spread_hz:.3}): one mode where the fit put poles from {:.3} to {:.3} Hz, each less than a half-power bandwidth from the next with one shape over the FRFs: a frequency that drifts over the record (one mode) and two modes of one shape cannot be told apart here",
        pair.0, pair.1
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    fn shape(f: f64, z: f64, s: &[f64]) -> ModeShapeEstimate {
        ModeShapeEstimate {
            pole: Pole {
                frequency_hz: f,
                damping_ratio: z,
            },
            residues: s.iter().map(|x| Complex64::new(*x, 0.0)).collect(),
            shape: s.iter().map(|x| Complex64::new(*x, 0.0)).collect(),
            mpc: 1.0,
            mpd_deg: 0.0,
            peak_to_misfit: 100.0,
        }
    }

    fn selected(f: f64, z: f64) -> SelectedMode {
        SelectedMode {
            pole: Pole {
                frequency_hz: f,
                damping_ratio: z,
            },
            frequency_spread_hz: 0.004,
            damping_spread: 1e-4,
            orders: 20,
        }
    }

    /// The cantilever's pair (0.029 Hz apart, bandwidths 0.05 and 0.03 Hz, one FRF) is one
    /// mode; the same pair with shapes of MAC 0.09 (hammer_cases' 0.3 % pair) stays two, as
    /// does one shape 1.5 bandwidths apart.
    #[test]
    fn only_close_poles_of_one_shape_are_merged() {
        let sel = [selected(6.609, 0.0075), selected(6.638, 0.005)];
        let one = [shape(6.609, 0.0075, &[1.0]), shape(6.638, 0.005, &[1.0])];
        let (m, pairs) = merge_indistinct(&sel, &one).unwrap();
        assert_eq!(m.len(), 1);
        assert!(m[0].pole.frequency_hz > 6.609 && m[0].pole.frequency_hz < 6.638);
        assert!(m[0].frequency_spread_hz > 0.0145 - 1e-9, "{m:?}");
        assert_eq!(pairs[0].frequencies_hz, (6.609, 6.638));
        let two = [
            shape(6.609, 0.0075, &[1.0, -0.6, 0.9]),
            shape(6.638, 0.005, &[0.4, 1.0, 0.9]),
        ];
        assert!(merge_indistinct(&sel, &two).is_none());
        let far = [shape(6.609, 0.0015, &[1.0]), shape(6.638, 0.0015, &[1.0])];
        assert!(merge_indistinct(&sel, &far).is_none());
    }

    #[test]
    fn a_covering_spread_puts_both_poles_within_two_spreads() {
        let s = covering_spread(6.62, 0.001, (6.609, 6.638));
        assert!((6.62f64 - 6.609).abs() <= 2.0 * s && (6.638f64 - 6.62).abs() <= 2.0 * s);
    }
}
