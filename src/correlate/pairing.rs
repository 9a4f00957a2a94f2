//! Measured modes paired with model modes by shape: each measured mode with the model mode of
//! highest MAC above a threshold, frequency deciding between MACs within a small margin, every
//! model mode in at most one pair; a measured mode with no partner above the threshold stays
//! unpaired rather than forced into a pair.

/// Least MAC of a pair (0.6: a measured shape at three points against an exact model shape is
/// above 0.9 when they are the same mode; two different modes of a beam at three well-placed
/// points are below 0.5).
pub const DEFAULT_MAC_THRESHOLD: f64 = 0.6;

/// MACs closer than this are a tie, decided by frequency.
const TIE: f64 = 0.02;

/// One measured mode's partner.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MacPair {
    /// Index of the measured mode.
    pub measured: usize,
    /// Index of the model mode paired with it, if any MAC reaches the threshold.
    pub model: Option<usize>,
    /// MAC of the pair (the best MAC found where unpaired).
    pub mac: f64,
}

/// Pairs by `mac[i][j]` (measured i, model j) with `threshold`, ties within 0.02 decided by
/// the relative frequency distance; greedy from the highest MAC (each model mode used once).
pub fn pair_by_mac(
    mac: &[Vec<f64>],
    measured_hz: &[f64],
    model_hz: &[f64],
    threshold: f64,
) -> Vec<MacPair> {
    let mut candidates: Vec<(usize, usize, f64)> = Vec::new();
    for (i, row) in mac.iter().enumerate() {
        for (j, m) in row.iter().enumerate() {
            if *m >= threshold && j < model_hz.len() {
                candidates.push((i, j, *m));
            }
        }
    }
    let distance = |i: usize, j: usize| ((model_hz[j] - measured_hz[i]) / measured_hz[i]).abs();
    let mut model_of: Vec<Option<usize>> = vec![None; mac.len()];
    // Repeatedly: the highest MAC left; among the MACs within a tie of it, the nearest in
    // frequency. Each pick removes its measured and its model mode.
    while let Some(top) = candidates.iter().map(|c| c.2).reduce(f64::max) {
        let Some(&(i, j, _)) = candidates
            .iter()
            .filter(|c| c.2 >= top - TIE)
            .min_by(|a, b| distance(a.0, a.1).total_cmp(&distance(b.0, b.1)))
        else {
            break;
        };
        model_of[i] = Some(j);
        candidates.retain(|c| c.0 != i && c.1 != j);
    }
    mac.iter()
        .enumerate()
        .map(|(i, row)| MacPair {
            measured: i,
            model: model_of[i],
            mac: match model_of[i] {
                Some(j) => row[j],
                None => row.iter().copied().fold(0.0, f64::max),
            },
        })
        .collect()
}
