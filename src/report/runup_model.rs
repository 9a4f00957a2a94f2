//! `runup --against`: the model's own peak at each probe, and what the table's `model_rpm`
//! column is.

use crate::identify::BodeComparison;
use crate::model::campbell::CriticalSpeed;
use serde::Serialize;

/// The model beside one recording.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Against {
    /// The rotor file.
    pub rotor: String,
    /// The model's critical speeds of the tracked orders (campbell's order lines).
    pub model_critical_speeds: Vec<CriticalSpeed>,
    /// Where the unbalance sits, m (`--unbalance`), when given.
    pub unbalance_m: Option<f64>,
    /// The model's unbalance response fitted to each channel's Bode data.
    pub bode: Vec<BodeComparison>,
    /// What could not be compared, and why.
    pub notes: Vec<String>,
    /// The fitted unbalance angles are known only to a multiple of this, degrees
    /// ([`super::runup::phase_ambiguity_deg`]): 0 with one referenced mark per revolution.
    pub phase_ambiguity_deg: f64,
    /// The peak of the model's unbalance response at a channel's probe near a forward 1×
    /// crossing (with `--unbalance` and the probe's position known): what the probe measures
    /// as that critical, and what its measured critical is set beside.
    pub response_peaks: Vec<ModelPeak>,
}

/// The model's own peak at one probe for one of its order-line crossings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelPeak {
    /// The channel.
    pub channel: String,
    /// Where it measures, m.
    pub position_m: f64,
    /// The crossing of the damped whirl frequency with the order line, rpm.
    pub crossing_rpm: f64,
    /// The peak of Ωⁿ|W| at the probe nearest it (n from what the channel measures), rpm.
    pub peak_rpm: f64,
}

/// What the table's `model_rpm` is, row by row where the rows differ.
pub(super) fn model_column_text(kinds: &[&str]) -> String {
    if kinds.is_empty() {
        return String::new();
    }
    let crossing = kinds
        .iter()
        .filter(|k| **k == "order-line crossing")
        .count();
    let what = if crossing == 0 {
        "the peak of the model's unbalance response at each channel's probe (--unbalance), as the probe measures a critical"
    } else if crossing == kinds.len() {
        "the crossing of the model's damped whirl frequency with the order line (campbell); a probe's own peak differs from it by the other modes' shares there (give --unbalance M and the probes' positions to compare peak with peak)"
    } else {
        "the peak of the model's unbalance response at the channel's probe where one was found, else the crossing of the damped whirl frequency with the order line (JSON critical_speeds[].model says which)"
    };
    format!("model_rpm: {what}\n")
}
