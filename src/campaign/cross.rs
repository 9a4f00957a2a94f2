//! Two campaigns' measured modes paired by the cross-MAC of their shapes at the points they
//! share (same name, same place on the rotor): the modes of a later test that are the
//! baseline's, whatever their order or frequency shift.

use super::shapes::{MeasuredShapes, PointShape};
use crate::correlate::{cross_mac, pair_by_mac, MacPair, DEFAULT_MAC_THRESHOLD};

/// Cross-MAC of campaign A's modes (rows) against campaign B's (columns).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CrossMac {
    /// The points both campaigns measured, in A's order.
    pub points: Vec<String>,
    /// A's mode frequencies, Hz.
    pub a_hz: Vec<f64>,
    /// B's mode frequencies, Hz.
    pub b_hz: Vec<f64>,
    /// MAC of A's mode i against B's mode j at the shared points.
    pub matrix: Vec<Vec<f64>>,
    /// Each of A's modes with its partner in B (`model`: B's index), frequency breaking ties.
    pub pairs: Vec<MacPair>,
    /// Least MAC of a pair.
    pub threshold: f64,
    /// Points of one campaign the other lacks or places elsewhere.
    pub notes: Vec<String>,
}

impl CrossMac {
    /// Pairs `a`'s modes with `b`'s at their shared points.
    ///
    /// # Errors
    /// A sentence when they share fewer than two points (a MAC over one point is always 1).
    pub fn new(a: &MeasuredShapes, b: &MeasuredShapes) -> Result<CrossMac, String> {
        let mut notes = Vec::new();
        let mut shared: Vec<(usize, usize)> = Vec::new();
        for (i, name) in a.points.iter().enumerate() {
            match b.points.iter().position(|p| p == name) {
                Some(j) if a.locations[i] == b.locations[j] => shared.push((i, j)),
                Some(j) => notes.push(format!(
                    "point {name} is at {} in one campaign and at {} in the other: left out",
                    a.locations[i], b.locations[j]
                )),
                None => notes.push(format!("point {name} is only in the first campaign")),
            }
        }
        for name in b.points.iter().filter(|p| !a.points.contains(p)) {
            notes.push(format!("point {name} is only in the second campaign"));
        }
        if shared.len() < 2 {
            return Err(format!(
                "the campaigns share {} measuring point(s) (same name and place): a cross-MAC needs at least 2",
                shared.len()
            ));
        }
        let at = |s: &MeasuredShapes, pick: fn(&(usize, usize)) -> usize| {
            s.modes
                .iter()
                .map(|m| {
                    let c = PointShape::complex(m);
                    shared.iter().map(|k| c[pick(k)]).collect()
                })
                .collect::<Vec<_>>()
        };
        let matrix = cross_mac(&at(a, |k| k.0), &at(b, |k| k.1));
        let a_hz: Vec<f64> = a.modes.iter().map(|m| m.frequency_hz).collect();
        let b_hz: Vec<f64> = b.modes.iter().map(|m| m.frequency_hz).collect();
        let pairs = pair_by_mac(&matrix, &a_hz, &b_hz, DEFAULT_MAC_THRESHOLD);
        Ok(CrossMac {
            points: shared.iter().map(|k| a.points[k.0].clone()).collect(),
            a_hz,
            b_hz,
            matrix,
            pairs,
            threshold: DEFAULT_MAC_THRESHOLD,
            notes,
        })
    }
}
