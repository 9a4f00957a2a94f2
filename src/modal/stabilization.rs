//! The stabilization diagram (poles per model order, labelled by how little they move from
//! the order before) and the automatic selection of modes from it: the stable poles of all
//! orders clustered by frequency, one mode per cluster that is stable in enough orders, its
//! spread across orders as its uncertainty (in the spirit of AutoEMA and pyOMA2's clustering).

use super::lscf::{Lscf, LscfError, Pole};
use crate::progress::Counter;
use num_complex::Complex64;

/// Two stable poles closer than this many lines are one cluster: a record of T resolves
/// 1/T, one line.
pub const RESOLUTION_LINES: f64 = 1.0;

/// Two consecutive stable poles of which one has not settled in damping (stable in frequency
/// alone) are one cluster within this fraction of their frequency: such a pole's damping,
/// which moves by more than the tolerance between orders, says nothing of its bandwidth, and
/// its frequency scatters across orders with it (the 1 s pyFRF records' mode at 5 031 Hz,
/// ζ 0.02 %, under-resolved: its poles spread over 4 Hz, four lines, in 6 of 19 orders, none
/// settled). The selection's gap before it followed the bandwidth.
pub const UNSETTLED_GAP: f64 = 0.003;

/// A pole with its participation over the references.
type Participating = (Pole, Vec<Complex64>);

/// Tolerances of the diagram and the selection.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityOptions {
    /// Model orders of the sweep, ascending.
    pub orders: Vec<usize>,
    /// A pole is stable in frequency when within this relative distance of a pole of the
    /// previous order (default 1 %).
    pub frequency_tolerance: f64,
    /// … and stable in damping when its damping ratio is within this relative distance too
    /// (default 5 %).
    pub damping_tolerance: f64,
    /// … and, with several references, stable in participation when 1 − MAC of its
    /// participation vector against the previous order's pole is at most this (default 0.05).
    pub participation_tolerance: f64,
    /// Consecutive stable poles further apart than this fraction of their half-power
    /// bandwidth 2ζf (the mean of the two) start a new cluster (default 0.25): the
    /// resolution of the selection is the poles' own, so two modes half a bandwidth apart
    /// are two clusters and two a sixth of it apart one, whatever their frequency.
    pub cluster_gap_bandwidths: f64,
    /// The FRFs' line spacing, Hz (the estimator sets it; default 0): consecutive stable
    /// poles within [`RESOLUTION_LINES`] lines of each other are never two clusters, as the
    /// lines cannot tell them apart.
    pub line_spacing_hz: f64,
    /// A cluster is a mode when it holds stable poles of at least this fraction of the orders
    /// (default 0.3).
    pub min_fraction: f64,
    /// Poles more damped than this are not modes of a structure (default 0.2).
    pub max_damping: f64,
}

impl Default for StabilityOptions {
    fn default() -> Self {
        StabilityOptions {
            orders: (4..=60).step_by(2).collect(),
            frequency_tolerance: 0.01,
            damping_tolerance: 0.05,
            participation_tolerance: 0.05,
            cluster_gap_bandwidths: 0.25,
            line_spacing_hz: 0.0,
            min_fraction: 0.3,
            max_damping: 0.2,
        }
    }
}

/// How a pole compares with the previous order's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    /// No pole of the previous order near it.
    New,
    /// Frequency stable, damping not.
    Frequency,
    /// Frequency and damping stable.
    Stable,
    /// Frequency, damping and participation stable (a fit with several references).
    Participation,
}

/// One pole of the diagram.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StablePole {
    /// The model order it came from.
    pub order: usize,
    /// The pole.
    pub pole: Pole,
    /// Its label.
    pub stability: Stability,
}

/// A mode selected from the diagram.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SelectedMode {
    /// Median frequency and damping of the cluster's stable poles.
    pub pole: Pole,
    /// Standard deviation of the cluster's frequencies across orders, Hz.
    pub frequency_spread_hz: f64,
    /// Standard deviation of its damping ratios.
    pub damping_spread: f64,
    /// Orders in which it is stable.
    pub orders: usize,
}

/// The poles of every order of the sweep with their labels; the sweep ends early at an order
/// whose normal equations cannot be solved.
///
/// # Errors
/// As [`Lscf::poles`], for the first order of the sweep.
pub fn stabilization(lscf: &Lscf, o: &StabilityOptions) -> Result<Vec<StablePole>, LscfError> {
    let c = Counter::default();
    stabilization_counted(lscf, o, (&c, &c))
}

/// As [`stabilization`], the orders of the sweep added to `total` and each solved one ticked
/// on `done` (for a progress display).
///
/// # Errors
/// As [`stabilization`].
pub(crate) fn stabilization_counted(
    lscf: &Lscf,
    o: &StabilityOptions,
    (done, total): (&Counter, &Counter),
) -> Result<Vec<StablePole>, LscfError> {
    use rayon::prelude::*;
    let orders: Vec<usize> = o
        .orders
        .iter()
        .copied()
        .filter(|&n| n <= lscf.max_order())
        .collect();
    total.add(orders.len());
    // Every order from the same prepared sums: independent, so on every core (the companion
    // matrices' eigenvalues are most of the sweep's time).
    let solved: Vec<Result<Vec<Participating>, LscfError>> = orders
        .par_iter()
        .map(|&n| {
            let poles = lscf.poles_with_participation(n);
            done.tick();
            poles
        })
        .collect();
    let mut out = Vec::new();
    let mut previous: Vec<Participating> = Vec::new();
    for (k, (&order, poles)) in orders.iter().zip(solved).enumerate() {
        // The basis of a band that starts well above 0 Hz (a sub-band) grows ill-conditioned
        // with the order: the sweep ends at the first order it cannot solve.
        let poles = match poles {
            Ok(p) => p,
            Err(LscfError::Numerical(_)) if k > 0 => break,
            Err(e) => return Err(e),
        };
        for (p, u) in &poles {
            let near = previous.iter().min_by(|a, b| {
                (a.0.frequency_hz - p.frequency_hz)
                    .abs()
                    .total_cmp(&(b.0.frequency_hz - p.frequency_hz).abs())
            });
            out.push(StablePole {
                order,
                pole: *p,
                stability: label(p, u, near, o),
            });
        }
        previous = poles;
    }
    Ok(out)
}

/// How pole `p` (participation `u`) compares with the nearest pole of the previous order.
fn label(
    p: &Pole,
    u: &[Complex64],
    near: Option<&Participating>,
    o: &StabilityOptions,
) -> Stability {
    let Some((q, uq)) = near.filter(|(q, _)| {
        (q.frequency_hz - p.frequency_hz).abs() <= o.frequency_tolerance * p.frequency_hz
    }) else {
        return Stability::New;
    };
    if (q.damping_ratio - p.damping_ratio).abs() > o.damping_tolerance * p.damping_ratio {
        return Stability::Frequency;
    }
    if u.len() > 1 && 1.0 - super::lsfd::mac(u, uq) <= o.participation_tolerance {
        Stability::Participation
    } else {
        Stability::Stable
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn std(v: &[f64]) -> f64 {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / n).sqrt()
}

impl StabilityOptions {
    /// The gap between two stable poles beyond which they are two clusters, Hz:
    /// [`cluster_gap_bandwidths`](Self::cluster_gap_bandwidths) of their mean half-power
    /// bandwidth, at least [`RESOLUTION_LINES`] lines.
    pub fn cluster_gap_hz(&self, a: &Pole, b: &Pole) -> f64 {
        let bandwidth = a.damping_ratio * a.frequency_hz + b.damping_ratio * b.frequency_hz;
        (self.cluster_gap_bandwidths * bandwidth).max(RESOLUTION_LINES * self.line_spacing_hz)
    }
}

/// The gap beyond which stable poles `a` and `b` start two clusters, Hz:
/// [`StabilityOptions::cluster_gap_hz`] where both settled in damping (stable from the
/// previous order), [`UNSETTLED_GAP`] of the frequency otherwise. Noise poles are mostly
/// unsettled: past the last mode of `tests/modal_estimation.rs` (40 dB) 0–5 of each chain's
/// 9–18 poles settle, where every mode's cluster holds 18–26 settled poles of 29 orders; their
/// 2–3 % damping would, as a bandwidth, chain them 10 Hz apart into clusters.
fn chain_gap(o: &StabilityOptions, a: &StablePole, b: &StablePole) -> f64 {
    let settled =
        |p: &StablePole| matches!(p.stability, Stability::Stable | Stability::Participation);
    if settled(a) && settled(b) {
        o.cluster_gap_hz(&a.pole, &b.pole)
    } else {
        (UNSETTLED_GAP * a.pole.frequency_hz.max(b.pole.frequency_hz))
            .max(RESOLUTION_LINES * o.line_spacing_hz)
    }
}

/// The modes of a diagram: its stable poles (ζ below the bound) sorted by frequency and cut
/// into clusters where consecutive poles are further apart than
/// [`StabilityOptions::cluster_gap_hz`]; a cluster
/// stable in at least `min_fraction` of the orders is one mode.
pub fn select(diagram: &[StablePole], o: &StabilityOptions) -> Vec<SelectedMode> {
    let orders = {
        let mut v: Vec<usize> = diagram.iter().map(|p| p.order).collect();
        v.dedup();
        v.len().max(1)
    };
    let mut stable: Vec<StablePole> = diagram
        .iter()
        .filter(|p| p.stability != Stability::New && p.pole.damping_ratio < o.max_damping)
        .copied()
        .collect();
    stable.sort_by(|a, b| a.pole.frequency_hz.total_cmp(&b.pole.frequency_hz));
    let mut chains: Vec<Vec<StablePole>> = Vec::new();
    for p in stable {
        match chains.last_mut() {
            Some(c)
                if p.pole.frequency_hz - c[c.len() - 1].pole.frequency_hz
                    <= chain_gap(o, &p, &c[c.len() - 1]) =>
            {
                c.push(p)
            }
            _ => chains.push(vec![p]),
        }
    }
    let needed = o.min_fraction * orders as f64;
    let mut clusters: Vec<Vec<Pole>> = Vec::new();
    for c in chains {
        split_close_modes(c, needed, &mut clusters);
    }
    clusters
        .into_iter()
        .filter(|c| c.len() as f64 >= needed)
        .map(|c| {
            let mut f: Vec<f64> = c.iter().map(|p| p.frequency_hz).collect();
            let mut z: Vec<f64> = c.iter().map(|p| p.damping_ratio).collect();
            let (sf, sz) = (std(&f), std(&z));
            SelectedMode {
                pole: Pole {
                    frequency_hz: median(&mut f),
                    damping_ratio: median(&mut z),
                },
                frequency_spread_hz: sf,
                damping_spread: sz,
                orders: c.len(),
            }
        })
        .collect()
}

/// Puts `chain` (stable poles sorted by frequency, each within the gap of the next) into
/// `out` as one cluster, or as two where it holds two modes: close modes (two 1 % apart at
/// 40 dB scatter over the gap between them across orders) chain into one run, but then many
/// orders have two poles in it. Split at the cut that leaves the least spread on either side
/// (Otsu's rule), when each side is stable in enough orders on its own; recursively.
fn split_close_modes(chain: Vec<StablePole>, needed: f64, out: &mut Vec<Vec<Pole>>) {
    let mut orders: Vec<usize> = chain.iter().map(|p| p.order).collect();
    orders.sort_unstable();
    let doubled = orders.windows(2).filter(|w| w[0] == w[1]).count();
    let n = chain.len();
    if (doubled as f64) < needed || n < 4 {
        out.push(chain.into_iter().map(|p| p.pole).collect());
        return;
    }
    let f: Vec<f64> = chain.iter().map(|p| p.pole.frequency_hz).collect();
    let spread = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        v.iter().map(|x| (x - m) * (x - m)).sum::<f64>()
    };
    let best = (1..n)
        .filter(|&k| k as f64 >= needed && (n - k) as f64 >= needed)
        .min_by(|&a, &b| {
            (spread(&f[..a]) + spread(&f[a..])).total_cmp(&(spread(&f[..b]) + spread(&f[b..])))
        });
    match best {
        Some(k) => {
            let mut left = chain;
            let right = left.split_off(k);
            split_close_modes(left, needed, out);
            split_close_modes(right, needed, out);
        }
        None => out.push(chain.into_iter().map(|p| p.pole).collect()),
    }
}
