//! The rotor file (TOML) as written by people, before validation, and the `--set PATH=VALUE`
//! overrides that address any number in it by a dotted path.

use super::boundary::EndCondition;
use super::error::ModelError;
use super::material::Material;
use super::rotor::{Body, Contact, Rotor, Sleeve, Station, Theory};
use super::section::Section;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The unit of every length and diameter in a rotor file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LengthUnit {
    #[default]
    #[serde(rename = "m")]
    Metre,
    #[serde(rename = "cm")]
    Centimetre,
    #[serde(rename = "mm")]
    Millimetre,
}

impl LengthUnit {
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Centimetre => 0.01,
            LengthUnit::Millimetre => 0.001,
        }
    }
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Metre => "m",
            LengthUnit::Centimetre => "cm",
            LengthUnit::Millimetre => "mm",
        }
    }
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitsSpec {
    #[serde(default)]
    pub length: LengthUnit,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheorySpec {
    #[serde(default = "yes")]
    pub shear_deformation: bool,
    #[serde(default = "yes")]
    pub rotary_inertia: bool,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    pub youngs_modulus: f64,
    pub density: f64,
    pub poisson_ratio: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    pub length: f64,
    pub outer_diameter: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_diameter: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_coefficient: Option<f64>,
}

/// An end as written: a word or a pair of springs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum EndSpec {
    Word(String),
    Springs { k_w: f64, k_theta: f64 },
}

impl Default for EndSpec {
    fn default() -> Self {
        EndSpec::Word("free".into())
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
                match v {
                    "free" | "pinned" | "clamped" => Ok(EndSpec::Word(v.to_string())),
                    _ => Err(E::custom(format!(
                        "expected \"free\", \"pinned\", \"clamped\" or {{ k_w = .., k_theta = .. }}, found \"{v}\""
                    ))),
                }
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<EndSpec, A::Error> {
                let (mut k_w, mut k_theta) = (None, None);
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "k_w" => k_w = Some(map.next_value::<f64>()?),
                        "k_theta" => k_theta = Some(map.next_value::<f64>()?),
                        other => return Err(de::Error::unknown_field(other, &["k_w", "k_theta"])),
                    }
                }
                Ok(EndSpec::Springs {
                    k_w: k_w.unwrap_or(0.0),
                    k_theta: k_theta.unwrap_or(0.0),
                })
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    pub sections: Vec<SectionSpec>,
    #[serde(default)]
    pub left: EndSpec,
    #[serde(default)]
    pub right: EndSpec,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    pub k_w: f64,
    pub k_theta: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SleeveSpec {
    pub name: String,
    pub start: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    pub sections: Vec<SectionSpec>,
    pub contact: ContactSpec,
    #[serde(default)]
    pub left: EndSpec,
    #[serde(default)]
    pub right: EndSpec,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StationSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub position: f64,
    #[serde(default)]
    pub mass: f64,
    #[serde(default)]
    pub diametral_inertia: f64,
    #[serde(default)]
    pub polar_inertia: f64,
    #[serde(default)]
    pub k_w: f64,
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
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub units: UnitsSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theory: Option<TheorySpec>,
    #[serde(default)]
    pub materials: BTreeMap<String, MaterialSpec>,
    pub shaft: ShaftSpec,
    #[serde(default)]
    pub sleeves: Vec<SleeveSpec>,
    #[serde(default)]
    pub stations: Vec<StationSpec>,
}

/// A value given on the command line by `--set`.
#[derive(Debug, Clone, PartialEq)]
pub enum SetValue {
    Number(f64),
    Text(String),
}

impl SetValue {
    pub fn parse(s: &str) -> SetValue {
        match s.trim().parse::<f64>() {
            Ok(x) => SetValue::Number(x),
            Err(_) => SetValue::Text(s.trim().to_string()),
        }
    }
}

/// A number in the file that a path points to.
enum Slot<'a> {
    Required(&'a mut f64),
    Optional(&'a mut Option<f64>),
}

/// A field that a list names but no arm handles: a bug here, never the user's input (an
/// error, not a write to some other field).
fn unhandled(path: &str, field: &str) -> ModelError {
    ModelError::Numerical(format!(
        "--set {path}: field `{field}` is listed but not handled; please report this"
    ))
}

fn bad_set(path: &str, message: impl Into<String>) -> ModelError {
    ModelError::BadSet {
        path: path.to_string(),
        message: message.into(),
    }
}

fn index_or_name<'a, T>(
    items: &'a mut [T],
    key: &str,
    name: impl Fn(&T) -> Option<&str>,
    path: &str,
    what: &str,
) -> Result<&'a mut T, ModelError> {
    if let Ok(i) = key.parse::<usize>() {
        let n = items.len();
        return items.get_mut(i).ok_or_else(|| {
            bad_set(
                path,
                format!(
                    "{what} index {i} is out of range: the file has {n} (0-based: 0 to {})",
                    n.saturating_sub(1)
                ),
            )
        });
    }
    let names: Vec<String> = items
        .iter()
        .filter_map(|t| name(t).map(str::to_string))
        .collect();
    match items.iter().position(|t| name(t) == Some(key)) {
        Some(i) => Ok(&mut items[i]),
        None => Err(bad_set(
            path,
            format!(
                "no {what} named `{key}`; the file has {}",
                if names.is_empty() {
                    "none with names (use a 0-based index)".to_string()
                } else {
                    names.join(", ")
                }
            ),
        )),
    }
}

fn expect_field<'a>(
    field: Option<&'a str>,
    known: &[&str],
    path: &str,
) -> Result<&'a str, ModelError> {
    match field {
        Some(f) if known.contains(&f) => Ok(f),
        Some(f) => Err(bad_set(
            path,
            format!(
                "unknown field `{f}`{}; expected one of {}",
                suggest(f, known),
                known.join(", ")
            ),
        )),
        None => Err(bad_set(
            path,
            format!(
                "the path stops too early; expected one more part, one of {}",
                known.join(", ")
            ),
        )),
    }
}

/// A "did you mean" for a misspelt name.
pub(crate) fn suggest(name: &str, known: &[&str]) -> String {
    let best = known
        .iter()
        .map(|k| (edit_distance(name, k), *k))
        .min_by_key(|(d, _)| *d);
    match best {
        Some((d, k)) if d <= 2.max(name.len() / 3) => format!(" (did you mean `{k}`?)"),
        _ => String::new(),
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != *cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

const SECTION_FIELDS: &[&str] = &[
    "length",
    "outer_diameter",
    "inner_diameter",
    "material",
    "shear_coefficient",
];
const END_FIELDS: &[&str] = &["k_w", "k_theta"];

fn section_slot<'a>(
    sections: &'a mut [SectionSpec],
    parts: &[&str],
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let key = parts
        .first()
        .ok_or_else(|| bad_set(path, "expected a section index after `sections`"))?;
    let s = index_or_name(sections, key, |_| None, path, "section")?;
    match expect_field(parts.get(1).copied(), SECTION_FIELDS, path)? {
        "length" => Ok(Slot::Required(&mut s.length)),
        "outer_diameter" => Ok(Slot::Required(&mut s.outer_diameter)),
        "inner_diameter" => Ok(Slot::Optional(&mut s.inner_diameter)),
        "shear_coefficient" => Ok(Slot::Optional(&mut s.shear_coefficient)),
        "material" => Err(bad_set(path, "`material` takes a name, not a number")),
        f => Err(unhandled(path, f)),
    }
}

fn end_slot<'a>(
    end: &'a mut EndSpec,
    field: Option<&str>,
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let f = expect_field(field, END_FIELDS, path)?;
    if let EndSpec::Word(w) = end {
        match w.as_str() {
            // A free end is a pair of zero springs: setting one of them turns it into springs.
            "free" => *end = EndSpec::Springs { k_w: 0.0, k_theta: 0.0 },
            other => {
                return Err(bad_set(
                    path,
                    format!("the end is \"{other}\"; write it as {{ k_w = .., k_theta = .. }} (or --set it to free first) to give it springs"),
                ))
            }
        }
    }
    match end {
        EndSpec::Springs { k_w, k_theta } => match f {
            "k_w" => Ok(Slot::Required(k_w)),
            "k_theta" => Ok(Slot::Required(k_theta)),
            f => Err(unhandled(path, f)),
        },
        EndSpec::Word(_) => unreachable!("a word end was turned into springs above"),
    }
}

impl RotorSpec {
    pub fn from_file(path: &Path) -> Result<RotorSpec, ModelError> {
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
            path: path.display().to_string(),
            source: e,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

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

    fn slot<'a>(&'a mut self, path: &str) -> Result<Slot<'a>, ModelError> {
        let parts: Vec<&str> = path.split('.').collect();
        match parts[0] {
            "materials" => {
                let name = parts
                    .get(1)
                    .ok_or_else(|| bad_set(path, "expected a material name after `materials`"))?;
                let names: Vec<String> = self.materials.keys().cloned().collect();
                let m = self.materials.get_mut(*name).ok_or_else(|| {
                    let known: Vec<&str> = names.iter().map(String::as_str).collect();
                    bad_set(
                        path,
                        format!(
                            "no material named `{name}`{}; the file has {}",
                            suggest(name, &known),
                            names.join(", ")
                        ),
                    )
                })?;
                match expect_field(
                    parts.get(2).copied(),
                    &[
                        "youngs_modulus",
                        "density",
                        "poisson_ratio",
                        "shear_coefficient",
                    ],
                    path,
                )? {
                    "youngs_modulus" => Ok(Slot::Required(&mut m.youngs_modulus)),
                    "density" => Ok(Slot::Required(&mut m.density)),
                    "poisson_ratio" => Ok(Slot::Required(&mut m.poisson_ratio)),
                    "shear_coefficient" => Ok(Slot::Optional(&mut m.shear_coefficient)),
                    f => Err(unhandled(path, f)),
                }
            }
            "shaft" => {
                match expect_field(parts.get(1).copied(), &["left", "right", "sections"], path)? {
                    "left" => end_slot(&mut self.shaft.left, parts.get(2).copied(), path),
                    "right" => end_slot(&mut self.shaft.right, parts.get(2).copied(), path),
                    "sections" => section_slot(&mut self.shaft.sections, &parts[2..], path),
                    f => Err(unhandled(path, f)),
                }
            }
            "sleeves" => {
                let key = parts
                    .get(1)
                    .ok_or_else(|| bad_set(path, "expected a sleeve name after `sleeves`"))?;
                let s = index_or_name(
                    &mut self.sleeves,
                    key,
                    |s| Some(s.name.as_str()),
                    path,
                    "sleeve",
                )?;
                match expect_field(
                    parts.get(2).copied(),
                    &["start", "contact", "left", "right", "sections"],
                    path,
                )? {
                    "start" => Ok(Slot::Required(&mut s.start)),
                    "contact" => match expect_field(parts.get(3).copied(), END_FIELDS, path)? {
                        "k_w" => Ok(Slot::Required(&mut s.contact.k_w)),
                        "k_theta" => Ok(Slot::Required(&mut s.contact.k_theta)),
                        f => Err(unhandled(path, f)),
                    },
                    "left" => end_slot(&mut s.left, parts.get(3).copied(), path),
                    "right" => end_slot(&mut s.right, parts.get(3).copied(), path),
                    "sections" => section_slot(&mut s.sections, &parts[3..], path),
                    f => Err(unhandled(path, f)),
                }
            }
            "stations" => {
                let key = parts.get(1).ok_or_else(|| {
                    bad_set(path, "expected a station index or name after `stations`")
                })?;
                let s = index_or_name(
                    &mut self.stations,
                    key,
                    |s| s.name.as_deref(),
                    path,
                    "station",
                )?;
                match expect_field(
                    parts.get(2).copied(),
                    &[
                        "position",
                        "mass",
                        "diametral_inertia",
                        "polar_inertia",
                        "k_w",
                        "k_theta",
                        "c_w",
                        "c_theta",
                    ],
                    path,
                )? {
                    "position" => Ok(Slot::Required(&mut s.position)),
                    "mass" => Ok(Slot::Required(&mut s.mass)),
                    "diametral_inertia" => Ok(Slot::Required(&mut s.diametral_inertia)),
                    "polar_inertia" => Ok(Slot::Required(&mut s.polar_inertia)),
                    "k_w" => Ok(Slot::Required(&mut s.k_w)),
                    "c_w" => Ok(Slot::Required(&mut s.c_w)),
                    "c_theta" => Ok(Slot::Required(&mut s.c_theta)),
                    "k_theta" => Ok(Slot::Required(&mut s.k_theta)),
                    f => Err(unhandled(path, f)),
                }
            }
            other => {
                let known = [
                    "materials",
                    "shaft",
                    "sleeves",
                    "stations",
                    "name",
                    "units",
                    "theory",
                ];
                Err(bad_set(path, format!("unknown top-level part `{other}`{}; numbers live under materials, shaft, sleeves and stations", suggest(other, &known))))
            }
        }
    }

    /// The current value of the number at `path` (`None` for an optional number left unset).
    pub fn get(&mut self, path: &str) -> Result<Option<f64>, ModelError> {
        Ok(match self.slot(path)? {
            Slot::Required(x) => Some(*x),
            Slot::Optional(x) => *x,
        })
    }

    /// Sets the number at `path`.
    pub fn set_number(&mut self, path: &str, value: f64) -> Result<(), ModelError> {
        match self.slot(path)? {
            Slot::Required(x) => *x = value,
            Slot::Optional(x) => *x = Some(value),
        }
        Ok(())
    }

    /// Applies one `--set PATH=VALUE`: numbers anywhere, and the words of an end condition
    /// (`--set shaft.left=clamped`) or a material name.
    pub fn set(&mut self, path: &str, value: &str) -> Result<(), ModelError> {
        let path = path.trim();
        match SetValue::parse(value) {
            SetValue::Number(x) => self.set_number(path, x),
            SetValue::Text(t) => {
                let parts: Vec<&str> = path.split('.').collect();
                let end = match parts.as_slice() {
                    ["shaft", "left"] => Some(&mut self.shaft.left),
                    ["shaft", "right"] => Some(&mut self.shaft.right),
                    ["sleeves", name, side @ ("left" | "right")] => {
                        let s = index_or_name(
                            &mut self.sleeves,
                            name,
                            |s| Some(s.name.as_str()),
                            path,
                            "sleeve",
                        )?;
                        Some(if *side == "left" {
                            &mut s.left
                        } else {
                            &mut s.right
                        })
                    }
                    _ => None,
                };
                if let Some(end) = end {
                    return match t.as_str() {
                        "free" | "pinned" | "clamped" => {
                            *end = EndSpec::Word(t);
                            Ok(())
                        }
                        _ => Err(bad_set(path, format!("expected free, pinned, clamped or a number path such as {path}.k_w, found \"{t}\""))),
                    };
                }
                if parts.last() == Some(&"material") {
                    return self.set_material_name(path, &parts, t);
                }
                if parts == ["name"] {
                    self.name = t;
                    return Ok(());
                }
                // Resolve the path first so that an unknown path is reported as such.
                self.slot(path)?;
                Err(bad_set(path, format!("expected a number, found \"{t}\"")))
            }
        }
    }

    fn set_material_name(
        &mut self,
        path: &str,
        parts: &[&str],
        name: String,
    ) -> Result<(), ModelError> {
        match parts {
            ["shaft", "material"] => self.shaft.material = Some(name),
            ["sleeves", s, "material"] => {
                index_or_name(
                    &mut self.sleeves,
                    s,
                    |x| Some(x.name.as_str()),
                    path,
                    "sleeve",
                )?
                .material = Some(name)
            }
            ["shaft", "sections", i, "material"] => {
                index_or_name(&mut self.shaft.sections, i, |_| None, path, "section")?.material =
                    Some(name)
            }
            ["sleeves", s, "sections", i, "material"] => {
                let sl = index_or_name(
                    &mut self.sleeves,
                    s,
                    |x| Some(x.name.as_str()),
                    path,
                    "sleeve",
                )?;
                index_or_name(&mut sl.sections, i, |_| None, path, "section")?.material = Some(name)
            }
            _ => return Err(bad_set(path, "unknown path for a material name")),
        }
        Ok(())
    }

    /// Validates everything and converts to SI.
    pub fn build(&self) -> Result<Rotor, ModelError> {
        let unit = self.units.length;
        let u = unit.metres();
        let mut materials = Vec::new();
        let mut index = BTreeMap::new();
        for (name, m) in &self.materials {
            let f = |k: &str| format!("materials.{name}.{k}");
            check_range(
                &f("youngs_modulus"),
                m.youngs_modulus,
                0.0,
                1e13,
                "Pa",
                false,
            )?;
            check_range(&f("density"), m.density, 0.0, 1e6, "kg/m^3", false)?;
            if !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5) {
                return Err(ModelError::invalid(
                    f("poisson_ratio"),
                    "a Poisson ratio in (-1, 0.5)",
                    m.poisson_ratio,
                ));
            }
            if let Some(k) = m.shear_coefficient {
                check_range(&f("shear_coefficient"), k, 0.0, 1e3, "", false)?;
            }
            index.insert(name.clone(), materials.len());
            materials.push(Material {
                name: name.clone(),
                youngs_modulus_pa: m.youngs_modulus,
                density_kg_m3: m.density,
                poisson_ratio: m.poisson_ratio,
                shear_coefficient: m.shear_coefficient,
            });
        }
        let known: Vec<&str> = self.materials.keys().map(String::as_str).collect();
        let material_of = |field: String,
                           name: Option<&String>,
                           default: Option<&String>|
         -> Result<usize, ModelError> {
            let name = name.or(default).ok_or_else(|| {
                ModelError::invalid(
                    field.clone(),
                    "a material name (here or as the body's default `material`)",
                    "none",
                )
            })?;
            index.get(name).copied().ok_or_else(|| {
                ModelError::invalid(
                    field,
                    format!(
                        "one of the materials defined under [materials] ({}){}",
                        known.join(", "),
                        suggest(name, &known)
                    ),
                    format!("\"{name}\""),
                )
            })
        };
        let body = |prefix: &str,
                    secs: &[SectionSpec],
                    default: Option<&String>,
                    left: &EndSpec,
                    right: &EndSpec|
         -> Result<Body, ModelError> {
            if secs.is_empty() {
                return Err(ModelError::invalid(
                    format!("{prefix}.sections"),
                    "at least one section",
                    "an empty list",
                ));
            }
            let mut sections = Vec::new();
            for (i, s) in secs.iter().enumerate() {
                let f = |k: &str| format!("{prefix}.sections[{i}].{k}");
                let length = check_length(&f("length"), s.length, u, unit, 1e3)?;
                let outer = check_length(&f("outer_diameter"), s.outer_diameter, u, unit, 100.0)?;
                let inner = match s.inner_diameter {
                    None => 0.0,
                    Some(d) => {
                        if !d.is_finite() || d < 0.0 {
                            return Err(ModelError::invalid(
                                f("inner_diameter"),
                                "a diameter >= 0",
                                format!("{d} {}", unit.symbol()),
                            ));
                        }
                        d * u
                    }
                };
                if inner >= outer {
                    return Err(ModelError::invalid(
                        f("inner_diameter"),
                        format!(
                            "less than the outer diameter {} {}",
                            s.outer_diameter,
                            unit.symbol()
                        ),
                        format!("{} {}", s.inner_diameter.unwrap_or(0.0), unit.symbol()),
                    ));
                }
                if let Some(k) = s.shear_coefficient {
                    check_range(&f("shear_coefficient"), k, 0.0, 1e3, "", false)?;
                }
                sections.push(Section {
                    length_m: length,
                    outer_diameter_m: outer,
                    inner_diameter_m: inner,
                    material: material_of(f("material"), s.material.as_ref(), default)?,
                    shear_coefficient: s.shear_coefficient,
                });
            }
            Ok(Body {
                sections,
                left: end_condition(&format!("{prefix}.left"), left)?,
                right: end_condition(&format!("{prefix}.right"), right)?,
            })
        };
        let shaft = body(
            "shaft",
            &self.shaft.sections,
            self.shaft.material.as_ref(),
            &self.shaft.left,
            &self.shaft.right,
        )?;
        let length = shaft.length_m();
        let tol = 1e-9 * length;
        let mut sleeves: Vec<Sleeve> = Vec::new();
        let mut names = std::collections::BTreeSet::new();
        for (i, s) in self.sleeves.iter().enumerate() {
            let prefix = format!("sleeves[{i}]");
            if s.name.trim().is_empty() {
                return Err(ModelError::invalid(
                    format!("{prefix}.name"),
                    "a non-empty name",
                    "\"\"",
                ));
            }
            if !names.insert(s.name.clone()) {
                return Err(ModelError::invalid(
                    format!("{prefix}.name"),
                    "a name no other sleeve has",
                    format!("\"{}\" twice", s.name),
                ));
            }
            let prefix = format!("sleeves.{}", s.name);
            if !s.start.is_finite() || s.start < 0.0 {
                return Err(ModelError::invalid(
                    format!("{prefix}.start"),
                    "a position >= 0 from the shaft's left end",
                    format!("{} {}", s.start, unit.symbol()),
                ));
            }
            let b = body(&prefix, &s.sections, s.material.as_ref(), &s.left, &s.right)?;
            let start = s.start * u;
            let end = start + b.length_m();
            if end > length + tol {
                return Err(ModelError::invalid(
                    format!("{prefix}.start"),
                    format!("a sleeve that lies on the shaft (shaft length {} {}), i.e. start + sleeve length <= shaft length", num(length / u), unit.symbol()),
                    format!("start {} + length {} = {} {}", num(s.start), num(b.length_m() / u), num(end / u), unit.symbol()),
                ));
            }
            for (k, value) in [("k_w", s.contact.k_w), ("k_theta", s.contact.k_theta)] {
                check_range(&format!("{prefix}.contact.{k}"), value, 0.0, 1e20, "", true)?;
            }
            for other in &sleeves {
                if start < other.end_m() - tol && other.start_m < end - tol {
                    return Err(ModelError::Unsupported(format!(
                        "sleeves `{}` and `{}` overlap along the shaft; coaxial sleeves on top of each other are not supported",
                        other.name, s.name
                    )));
                }
            }
            sleeves.push(Sleeve {
                name: s.name.clone(),
                start_m: start,
                body: b,
                contact: Contact {
                    k_w: s.contact.k_w,
                    k_theta: s.contact.k_theta,
                },
            });
        }
        let mut stations: Vec<Station> = Vec::new();
        for (i, s) in self.stations.iter().enumerate() {
            let f = |k: &str| format!("stations[{i}].{k}");
            let x = s.position * u;
            if !x.is_finite() || x < -tol || x > length + tol {
                return Err(ModelError::invalid(
                    f("position"),
                    format!(
                        "a position on the shaft, 0 to {} {}",
                        length / u,
                        unit.symbol()
                    ),
                    format!("{} {}", s.position, unit.symbol()),
                ));
            }
            for (k, v) in [
                ("mass", s.mass),
                ("diametral_inertia", s.diametral_inertia),
                ("polar_inertia", s.polar_inertia),
            ] {
                check_range(&f(k), v, 0.0, 1e9, "", true)?;
            }
            for (k, v) in [("k_w", s.k_w), ("k_theta", s.k_theta)] {
                check_range(&f(k), v, 0.0, 1e20, "", true)?;
            }
            for (k, v) in [("c_w", s.c_w), ("c_theta", s.c_theta)] {
                check_range(&f(k), v, 0.0, 1e15, "", true)?;
            }
            if let Some(j) = stations
                .iter()
                .position(|o| (o.position_m - x).abs() <= tol)
            {
                return Err(ModelError::invalid(
                    f("position"),
                    format!(
                        "a position no other station has (stations[{j}] is already at {} {})",
                        s.position,
                        unit.symbol()
                    ),
                    "the same position",
                ));
            }
            stations.push(Station {
                name: s.name.clone().unwrap_or_else(|| format!("station {i}")),
                position_m: x.clamp(0.0, length),
                mass_kg: s.mass,
                diametral_inertia_kg_m2: s.diametral_inertia,
                polar_inertia_kg_m2: s.polar_inertia,
                k_w: s.k_w,
                k_theta: s.k_theta,
                c_w: s.c_w,
                c_theta: s.c_theta,
            });
        }
        let theory = self.theory.as_ref().map_or(Theory::default(), |t| Theory {
            shear_deformation: t.shear_deformation,
            rotary_inertia: t.rotary_inertia,
        });
        Ok(Rotor {
            name: self.name.clone(),
            materials,
            shaft,
            sleeves,
            stations,
            theory,
        })
    }
}

fn end_condition(field: &str, e: &EndSpec) -> Result<EndCondition, ModelError> {
    Ok(match e {
        EndSpec::Word(w) => match w.as_str() {
            "free" => EndCondition::Free,
            "pinned" => EndCondition::Pinned,
            "clamped" => EndCondition::Clamped,
            other => {
                return Err(ModelError::invalid(
                    field,
                    "free, pinned or clamped",
                    format!("\"{other}\""),
                ))
            }
        },
        EndSpec::Springs { k_w, k_theta } => {
            check_range(&format!("{field}.k_w"), *k_w, 0.0, 1e20, "N/m", true)?;
            check_range(
                &format!("{field}.k_theta"),
                *k_theta,
                0.0,
                1e20,
                "N m/rad",
                true,
            )?;
            EndCondition::Springs {
                k_w: *k_w,
                k_theta: *k_theta,
            }
        }
    })
}

fn check_length(
    field: &str,
    v: f64,
    u: f64,
    unit: LengthUnit,
    max_m: f64,
) -> Result<f64, ModelError> {
    if !v.is_finite() || v <= 0.0 || v * u > max_m {
        return Err(ModelError::invalid(
            field,
            format!(
                "a positive length of at most {} {}",
                max_m / u,
                unit.symbol()
            ),
            format!("{v} {}", unit.symbol()),
        ));
    }
    Ok(v * u)
}

fn check_range(
    field: &str,
    v: f64,
    lo: f64,
    hi: f64,
    unit: &str,
    zero_ok: bool,
) -> Result<(), ModelError> {
    let ok = v.is_finite() && v <= hi && if zero_ok { v >= lo } else { v > lo };
    if ok {
        Ok(())
    } else {
        let lo_b = if zero_ok { "[" } else { "(" };
        Err(ModelError::invalid(
            field,
            format!("a number in {lo_b}{lo}, {hi:e}] {unit}")
                .trim_end()
                .to_string(),
            num(v),
        ))
    }
}

/// A number as a person would write it: no float noise, exponents for the very large or small.
fn num(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e7 || v.abs() < 1e-4) {
        format!("{v:e}")
    } else {
        format!("{}", (v * 1e9).round() / 1e9)
    }
}
