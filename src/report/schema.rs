//! The typed form of `run`'s `report.json` and its JSON Schema (schemars): the report is
//! written from these types, so the schema shipped in `docs/schema/report.schema.json` is
//! the one the file follows (`tests/report_json_schema.rs` checks both).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The version of the layout below; raised when a field is renamed or removed.
pub const SCHEMA_VERSION: u32 = 1;

/// `report.json` of `rotormodal run --out DIR`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RunReport {
    /// The rotormodal version that wrote the file.
    pub rotormodal_version: String,
    /// The version of this layout ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
    /// The campaign's `name`.
    pub name: String,
    /// The rotor file.
    pub rotor: String,
    /// Table 2: the measured natural frequencies.
    pub table2: Table2,
    /// The modal estimator's result (absent with the peak picker).
    pub modal: Option<Modal>,
    /// Measured against model shapes at the points (MAC), where there are shapes.
    pub mac: Option<serde_json::Value>,
    /// The peaks of the recordings combined.
    pub peak_picker: serde_json::Value,
    /// Tables 5 and 6 as `identify --format json` prints them, each pair with its MAC.
    pub identification: Option<serde_json::Value>,
    /// Each recording's peaks or why it was left out.
    pub recordings: Vec<Recording>,
    /// The verdict's sentences.
    pub verdict: Vec<String>,
    /// What the reader should know.
    pub warnings: Vec<String>,
}

/// Table 2.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct Table2 {
    /// `lscf` (the modal estimator) or `peak` (the peak picker).
    pub method: String,
    /// Natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Damping ratios (fractions, not %), null where not estimated.
    pub damping_ratios: Vec<Option<f64>>,
    /// Spread of each frequency (over model orders or recordings), Hz.
    pub spread_hz: Vec<Option<f64>>,
    /// With the peak picker: its other fields (`modes`, `sources`).
    #[serde(flatten)]
    pub other: BTreeMap<String, serde_json::Value>,
}

/// The modal estimator's object.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct Modal {
    /// The fitted band, Hz.
    pub band_hz: (f64, f64),
    /// True when the recordings have no force (free-decay spectra).
    pub response_only: bool,
    /// The estimated modes.
    pub modes: Vec<serde_json::Value>,
    /// The fit per FRF.
    pub fit: Vec<serde_json::Value>,
    /// The shapes at the points.
    pub shapes: Option<Shapes>,
    /// Why there are no shapes at the points.
    pub no_shapes_because: Option<String>,
    /// Every pole per model order (the stabilization diagram).
    pub diagram: Vec<serde_json::Value>,
    /// Fields added by later versions of the estimator.
    #[serde(flatten)]
    pub other: BTreeMap<String, serde_json::Value>,
}

/// The shapes at the measuring points.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct Shapes {
    /// The point every FRF shares.
    pub reference: String,
    /// The points' names.
    pub points: Vec<String>,
    /// Their positions, m from the shaft's left end.
    pub positions_m: Vec<f64>,
    /// Each point with its body.
    pub locations: Vec<Location>,
    /// One per mode.
    pub modes: Vec<serde_json::Value>,
    /// What was left out and why.
    pub notes: Vec<String>,
    /// Fields added later.
    #[serde(flatten)]
    pub other: BTreeMap<String, serde_json::Value>,
}

/// A measuring point on the rotor.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct Location {
    /// The point's name in the campaign file.
    pub point: String,
    /// `shaft` or the sleeve's name.
    pub body: String,
    /// Position, m from the shaft's left end.
    pub x_m: f64,
}

/// A recording's response point, or its points one per response channel.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum ResponsePoints {
    /// One response point (`response = "C"`).
    One(String),
    /// A point per response channel (`response = ["C", "D"]`).
    Each(Vec<String>),
}

/// One recording.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct Recording {
    /// The file as the campaign names it.
    pub file: String,
    /// The hit point.
    pub hit: String,
    /// The response point, or one per response channel (a campaign's `response` list).
    pub response: ResponsePoints,
    /// Why it was left out (null when analysed).
    pub error: Option<String>,
    /// Its first channel's peaks, Hz.
    pub frequencies_hz: Option<Vec<f64>>,
}

/// The JSON Schema of [`RunReport`], pretty-printed with a final newline.
pub fn run_report_schema() -> String {
    let schema = schemars::schema_for!(RunReport);
    serde_json::to_string_pretty(&schema).unwrap_or_default() + "\n"
}
