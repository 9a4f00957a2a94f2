//! The stabilization diagram (poles per model order, labelled by how little they move from
//! the order before) and the automatic selection of modes from it: the stable poles of all
//! orders clustered by frequency, one mode per cluster that is stable in enough orders, its
//! spread across orders as its uncertainty (in the spirit of AutoEMA and pyOMA2's clustering).

use super::lscf::{Lscf, LscfError, Pole};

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
    /// Stable poles further apart than this relative frequency gap start a new cluster
    /// (default 0.3 %).
    pub cluster_gap: f64,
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
            cluster_gap: 0.003,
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

/// The poles of every order of the sweep with their labels.
///
/// # Errors
/// As [`Lscf::poles`].
pub fn stabilization(lscf: &Lscf, o: &StabilityOptions) -> Result<Vec<StablePole>, LscfError> {
    let mut out = Vec::new();
    let mut previous: Vec<Pole> = Vec::new();
    for &order in o.orders.iter().filter(|&&n| n <= lscf.max_order()) {
        let poles = lscf.poles(order)?;
        for p in &poles {
            let near = previous.iter().min_by(|a, b| {
                (a.frequency_hz - p.frequency_hz)
                    .abs()
                    .total_cmp(&(b.frequency_hz - p.frequency_hz).abs())
            });
            let stability = match near {
                Some(q)
                    if (q.frequency_hz - p.frequency_hz).abs()
                        <= o.frequency_tolerance * p.frequency_hz =>
                {
                    if (q.damping_ratio - p.damping_ratio).abs()
                        <= o.damping_tolerance * p.damping_ratio
                    {
                        Stability::Stable
                    } else {
                        Stability::Frequency
                    }
                }
                _ => Stability::New,
            };
            out.push(StablePole {
                order,
                pole: *p,
                stability,
            });
        }
        previous = poles;
    }
    Ok(out)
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

/// The modes of a diagram: its stable poles (ζ below the bound) sorted by frequency and cut
/// into clusters where consecutive frequencies are more than `cluster_gap` apart; a cluster
/// stable in at least `min_fraction` of the orders is one mode.
pub fn select(diagram: &[StablePole], o: &StabilityOptions) -> Vec<SelectedMode> {
    let orders = {
        let mut v: Vec<usize> = diagram.iter().map(|p| p.order).collect();
        v.dedup();
        v.len().max(1)
    };
    let mut stable: Vec<Pole> = diagram
        .iter()
        .filter(|p| p.stability == Stability::Stable && p.pole.damping_ratio < o.max_damping)
        .map(|p| p.pole)
        .collect();
    stable.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    let mut clusters: Vec<Vec<Pole>> = Vec::new();
    for p in stable {
        match clusters.last_mut() {
            Some(c)
                if p.frequency_hz - c[c.len() - 1].frequency_hz
                    <= o.cluster_gap * p.frequency_hz =>
            {
                c.push(p)
            }
            _ => clusters.push(vec![p]),
        }
    }
    clusters
        .into_iter()
        .filter(|c| c.len() as f64 >= o.min_fraction * orders as f64)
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
