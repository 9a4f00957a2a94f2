//! The rotor file (TOML) as written by people, before validation, and the `--set PATH=VALUE`
//! overrides that address any number in it by a dotted path.
//!
//! Three rooms: this file holds the file's shape (serde structs, one per TOML table), `paths.rs`
//! the table of number fields per struct that both `--set` and validation read, `build.rs` the
//! validation and conversion to the SI [`Rotor`]. A new number field is added to its struct
//! here and to that struct's table in `paths.rs`; `--set`, `get`, [`RotorSpec::number_paths`]
//! and the range check then follow from the table.

mod build;
mod paths;

use super::error::ModelError;
use super::rotor::Rotor;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

pub(crate) use paths::suggest;
pub use paths::SetValue;

/// The unit of every length and diameter in a rotor file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LengthUnit {
    /// `"m"`, the default.
    #[default]
    #[serde(rename = "m")]
    Metre,
    /// `"cm"`.
    #[serde(rename = "cm")]
    Centimetre,
    /// `"mm"`, as engineering drawings give them.
    #[serde(rename = "mm")]
    Millimetre,
}

impl LengthUnit {
    /// Metres per unit.
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Centimetre => 0.01,
            LengthUnit::Millimetre => 0.001,
        }
    }

    /// The symbol as written in the file and in messages.
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Metre => "m",
            LengthUnit::Centimetre => "cm",
            LengthUnit::Millimetre => "mm",
        }
    }
}

/// `[units]`: the unit of lengths and diameters (every other number is SI).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitsSpec {
    /// Unit of every length, diameter and position in the file.
    #[serde(default)]
    pub length: LengthUnit,
}

/// `[theory]`: which effects the beam theory keeps (both on by default: Timoshenko).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheorySpec {
    /// Shear deformation (paper eq. 1, the κGA terms).
    #[serde(default = "yes")]
    pub shear_deformation: bool,
    /// Rotary inertia (paper eq. 1, the ρI ω² terms).
    #[serde(default = "yes")]
    pub rotary_inertia: bool,
}

fn yes() -> bool {
    true
}

/// `[materials.NAME]`: an isotropic elastic material, SI units.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// E, Pa.
    pub youngs_modulus: f64,
    /// ρ, kg/m³.
    pub density: f64,
    /// ν, in (−1, 0.5); gives G = E / 2(1 + ν).
    pub poisson_ratio: f64,
    /// Timoshenko shear coefficient κ for every section of this material (default: from the
    /// section's shape).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<f64>,
}

/// One uniform section of a shaft or sleeve, lengths in the file's unit.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    /// Axial length.
    pub length: f64,
    /// Outer diameter.
    pub outer_diameter: f64,
    /// Inner diameter of a hollow section (default 0: solid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_diameter: Option<f64>,
    /// Material name (default: the body's `material`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    /// κ for this section only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<f64>,
}

/// The three end conditions that are written as a word.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EndWord {
    /// No support: W″ = 0 and the shear force vanishes.
    Free,
    /// W = 0, no moment.
    Pinned,
    /// W = 0, Φ = 0.
    Clamped,
}

impl EndWord {
    /// Every word, in the order messages list them.
    pub const ALL: [EndWord; 3] = [EndWord::Free, EndWord::Pinned, EndWord::Clamped];

    /// The word as written in a file.
    pub fn word(self) -> &'static str {
        match self {
            EndWord::Free => "free",
            EndWord::Pinned => "pinned",
            EndWord::Clamped => "clamped",
        }
    }

    /// The word `text` names, if any.
    pub fn parse(text: &str) -> Option<EndWord> {
        EndWord::ALL.into_iter().find(|w| w.word() == text)
    }
}

/// Springs to ground at an end: `k_w` in N/m, `k_theta` in N m/rad (paper eq. 12–13).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SpringsSpec {
    /// Translational stiffness, N/m.
    pub k_w: f64,
    /// Rotational stiffness, N m/rad.
    pub k_theta: f64,
}

/// An end as written: a word or a pair of springs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum EndSpec {
    /// `"free"`, `"pinned"` or `"clamped"`.
    Word(EndWord),
    /// `{ k_w = .., k_theta = .. }`; a missing spring is 0.
    Springs(SpringsSpec),
}

impl Default for EndSpec {
    fn default() -> Self {
        EndSpec::Word(EndWord::Free)
    }
}

impl<'de> Deserialize<'de> for EndSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = EndSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("\"free\", \"pinned\", \"clamped\" or { k_w = N/m, k_theta = N m/rad }")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<EndSpec, E> {
                EndWord::parse(v).map(EndSpec::Word).ok_or_else(|| {
                    E::custom(format!(
                        "expected \"free\", \"pinned\", \"clamped\" or {{ k_w = .., k_theta = .. }}, found \"{v}\""
                    ))
                })
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<EndSpec, A::Error> {
                let mut springs = SpringsSpec::default();
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "k_w" => springs.k_w = map.next_value::<f64>()?,
                        "k_theta" => springs.k_theta = map.next_value::<f64>()?,
                        other => return Err(de::Error::unknown_field(other, &["k_w", "k_theta"])),
                    }
                }
                Ok(EndSpec::Springs(springs))
            }
        }
        d.deserialize_any(V)
    }
}

/// `[shaft]`: the main beam, sections from left to right.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    /// Default material of the sections.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    /// Sections from the left end.
    pub sections: Vec<SectionSpec>,
    /// Left end (default free).
    #[serde(default)]
    pub left: EndSpec,
    /// Right end (default free).
    #[serde(default)]
    pub right: EndSpec,
}

/// The contact layer between a sleeve and the shaft (paper eq. 4–5), per metre of contact:
/// `contact = { k_w, k_theta }` (uniform), `{ k_w, k_theta, zones = N }` (N equal zones with
/// those springs, each addressable as `contact.I.k_w`), or `[ { length, k_w, k_theta }, … ]`
/// (zones from the sleeve's left end, lengths in the file's unit summing to the sleeve's).
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum ContactSpec {
    /// One law over the whole sleeve, optionally split into equal zones.
    Uniform(UniformContactSpec),
    /// Zones of their own lengths and springs.
    Zones(Vec<ContactZoneSpec>),
}

/// `contact = { k_w, k_theta, zones = N }`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformContactSpec {
    /// Translational stiffness per metre, N/m².
    pub k_w: f64,
    /// Rotational stiffness per metre, N m/rad per m.
    pub k_theta: f64,
    /// Number of equal zones (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zones: Option<usize>,
}

/// One zone of `contact = [ … ]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactZoneSpec {
    /// Its length along the sleeve, in the file's length unit.
    pub length: f64,
    /// Translational stiffness per metre, N/m².
    pub k_w: f64,
    /// Rotational stiffness per metre, N m/rad per m.
    pub k_theta: f64,
}

impl<'de> Deserialize<'de> for ContactSpec {
    /// A table is the uniform form, an array the zones; each with its own field errors.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = ContactSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a table { k_w, k_theta[, zones] } or an array of { length, k_w, k_theta }",
                )
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                m: A,
            ) -> Result<ContactSpec, A::Error> {
                UniformContactSpec::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                    .map(ContactSpec::Uniform)
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                s: A,
            ) -> Result<ContactSpec, A::Error> {
                Vec::<ContactZoneSpec>::deserialize(serde::de::value::SeqAccessDeserializer::new(s))
                    .map(ContactSpec::Zones)
            }
        }
        d.deserialize_any(V)
    }
}

impl ContactSpec {
    /// The zones' (length in the file's unit, k_w, k_theta), for a sleeve `length` long.
    pub fn zones(&self, length: f64) -> Vec<(f64, f64, f64)> {
        match self {
            ContactSpec::Uniform(u) => {
                let n = u.zones.unwrap_or(1).max(1);
                vec![(length / n as f64, u.k_w, u.k_theta); n]
            }
            ContactSpec::Zones(z) => z.iter().map(|z| (z.length, z.k_w, z.k_theta)).collect(),
        }
    }
}

/// `[[sleeves]]`: a coaxial body (the armature) joined to the shaft over its whole length.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SleeveSpec {
    /// Unique name, used in `--set sleeves.NAME...` paths.
    pub name: String,
    /// Position of its left end on the shaft, in the file's length unit.
    pub start: f64,
    /// Default material of its sections.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    /// Sections from its left end.
    pub sections: Vec<SectionSpec>,
    /// The contact layer with the shaft.
    pub contact: ContactSpec,
    /// Left end of the sleeve (default free).
    #[serde(default)]
    pub left: EndSpec,
    /// Right end of the sleeve (default free).
    #[serde(default)]
    pub right: EndSpec,
}

/// `[[stations]]`: a rigid disk or collar and/or springs to ground at one point of the shaft.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StationSpec {
    /// Optional name, usable in `--set stations.NAME...` paths.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Position on the shaft, in the file's length unit.
    pub position: f64,
    /// Mass, kg.
    #[serde(default)]
    pub mass: f64,
    /// Diametral moment of inertia, kg m².
    #[serde(default)]
    pub diametral_inertia: f64,
    /// Polar moment of inertia, kg m² (gyroscopic terms when spinning).
    #[serde(default)]
    pub polar_inertia: f64,
    /// Support stiffness, N/m.
    #[serde(default)]
    pub k_w: f64,
    /// Rotational support stiffness, N m/rad.
    #[serde(default)]
    pub k_theta: f64,
    /// Support damping, N s/m (used by the spinning solver; see the README).
    #[serde(default)]
    pub c_w: f64,
    /// Rotational support damping, N m s/rad.
    #[serde(default)]
    pub c_theta: f64,
}

/// A rotor file as written (see the README for the format).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Free text shown in reports.
    #[serde(default)]
    pub name: String,
    /// `[units]`.
    #[serde(default)]
    pub units: UnitsSpec,
    /// `[theory]` (default Timoshenko).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theory: Option<TheorySpec>,
    /// `[materials.NAME]` tables.
    #[serde(default)]
    pub materials: BTreeMap<String, MaterialSpec>,
    /// `[shaft]`.
    pub shaft: ShaftSpec,
    /// `[[sleeves]]`.
    #[serde(default)]
    pub sleeves: Vec<SleeveSpec>,
    /// `[[stations]]`.
    #[serde(default)]
    pub stations: Vec<StationSpec>,
}

impl RotorSpec {
    /// Splits the contact of sleeve `name` into `zones` equal zones with its uniform springs
    /// (the same rotor: zones add up), so that each can be set as `contact.I.k_w`; a contact
    /// already in zones is left as it is when it has that many.
    ///
    /// # Errors
    /// [`ModelError::BadSet`] for a sleeve the file lacks, zones out of 1 to 1000, or a contact
    /// with another number of zones of its own.
    pub fn split_contact(&mut self, name: &str, zones: usize) -> Result<(), ModelError> {
        let path = format!("sleeves.{name}.contact");
        let bad = |m: String| ModelError::BadSet {
            path: path.clone(),
            message: m,
        };
        if !(1..=1000).contains(&zones) {
            return Err(bad(format!("expected 1 to 1000 zones, found {zones}")));
        }
        let names: Vec<String> = self.sleeves.iter().map(|s| s.name.clone()).collect();
        let s = self
            .sleeves
            .iter_mut()
            .find(|s| s.name == name)
            .ok_or_else(|| {
                bad(format!(
                    "no sleeve named `{name}`; the file has {}",
                    names.join(", ")
                ))
            })?;
        match &mut s.contact {
            ContactSpec::Uniform(u) if u.zones.unwrap_or(1) == 1 || u.zones == Some(zones) => {
                u.zones = Some(zones);
                Ok(())
            }
            ContactSpec::Zones(z) if z.len() == zones => Ok(()),
            c => Err(bad(format!(
                "the contact already has {} zones of its own; expected a uniform contact to split into {zones}",
                c.zones(1.0).len()
            ))),
        }
    }

    /// Reads a rotor file without validating its numbers.
    ///
    /// # Errors
    /// [`ModelError::Io`] when the file cannot be read, [`ModelError::Parse`] when it is not a
    /// rotor description (the message names the line and the field).
    pub fn from_file(path: &Path) -> Result<RotorSpec, ModelError> {
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
            path: path.display().to_string(),
            source: e,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses a rotor description; `origin` names it in messages.
    ///
    /// # Errors
    /// [`ModelError::Parse`] for empty text or text that is not a rotor description.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<RotorSpec, ModelError> {
        if text.trim().is_empty() {
            return Err(ModelError::Parse {
                path: origin.to_string(),
                message: "the file is empty; expected a rotor description with at least [shaft] and its sections".into(),
            });
        }
        toml::from_str(text).map_err(|e| ModelError::Parse {
            path: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        })
    }
}

impl Rotor {
    /// Reads and validates a rotor file; `sets` are `PATH=VALUE` overrides (as
    /// [`RotorSpec::set`]) applied before validation.
    ///
    /// # Errors
    /// Any error of [`RotorSpec::from_file`], [`RotorSpec::set`] and [`RotorSpec::build`].
    pub fn from_file(path: &Path, sets: &[(String, String)]) -> Result<Rotor, ModelError> {
        let mut spec = RotorSpec::from_file(path)?;
        for (k, v) in sets {
            spec.set(k, v)?;
        }
        spec.build()
    }

    /// Parses and validates a rotor description given as text.
    ///
    /// # Errors
    /// As [`Rotor::from_file`], without the I/O.
    pub fn from_toml_str(text: &str) -> Result<Rotor, ModelError> {
        RotorSpec::from_toml_str(text, "<rotor>")?.build()
    }
}
