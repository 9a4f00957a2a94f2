//! Dotted paths to the numbers of a rotor file (`materials.armature.density`,
//! `sleeves.armature.contact.k_w`, `stations.0.mass`), for `--set`, the identification's free
//! parameters and validation.
//!
//! Each struct has one table of its number fields: the name as written, where the number
//! lives, and how it is checked. `--set`, [`RotorSpec::get`], [`RotorSpec::number_paths`] and
//! the range checks of `build` all read that table, so a field cannot be settable but
//! unchecked, or listed but sent to another field.

use super::{
    ContactSpec, ContactZoneSpec, EndSpec, EndWord, MaterialSpec, RotorSpec, SectionSpec,
    SleeveSpec, SpringsSpec, StationSpec, UniformContactSpec,
};
use crate::model::error::ModelError;
use crate::setting::Setting;

/// A value given on the command line by `--set`.
#[derive(Debug, Clone, PartialEq)]
pub enum SetValue {
    /// Anything that parses as a number.
    Number(f64),
    /// A word: an end condition, a material name, the rotor's name.
    Text(String),
}

impl SetValue {
    /// A number if `s` is one, else the trimmed text.
    pub fn parse(s: &str) -> SetValue {
        match s.trim().parse::<f64>() {
            Ok(x) => SetValue::Number(x),
            Err(_) => SetValue::Text(s.trim().to_string()),
        }
    }
}

/// A number in the file that a path points to.
pub(super) enum Slot<'a> {
    Required(&'a mut f64),
    Optional(&'a mut Option<f64>),
}

/// How `build` checks a number.
#[derive(Debug, Clone, Copy)]
pub(super) enum Check {
    /// A finite number in (lo, hi], or [lo, hi] when `zero_ok`; `unit` is named in the message.
    Range {
        lo: f64,
        hi: f64,
        unit: &'static str,
        zero_ok: bool,
    },
    /// A number strictly between `lo` and `hi`, described as `expected`.
    Between {
        lo: f64,
        hi: f64,
        expected: &'static str,
    },
    /// Checked by the builder in context (lengths in the file's unit, positions on the shaft).
    InContext,
}

/// One number field of a struct `T`.
pub(super) struct Field<T> {
    /// Its name in the file and in paths.
    pub name: &'static str,
    /// Where the number lives.
    pub slot: for<'a> fn(&'a mut T) -> Slot<'a>,
    /// Its value, `None` for an optional number left unset.
    pub value: fn(&T) -> Option<f64>,
    pub check: Check,
}

/// A table row: the field's name is written once and gives the name, the slot and the value.
macro_rules! field {
    ($name:ident, $check:expr) => {
        Field {
            name: stringify!($name),
            slot: |s| Slot::Required(&mut s.$name),
            value: |s| Some(s.$name),
            check: $check,
        }
    };
    ($name:ident?, $check:expr) => {
        Field {
            name: stringify!($name),
            slot: |s| Slot::Optional(&mut s.$name),
            value: |s| s.$name,
            check: $check,
        }
    };
}

const fn range(lo: f64, hi: f64, unit: &'static str, zero_ok: bool) -> Check {
    Check::Range {
        lo,
        hi,
        unit,
        zero_ok,
    }
}

const KAPPA: Check = range(0.0, 1e3, "", false);

pub(super) const MATERIAL: &[Field<MaterialSpec>] = &[
    field!(youngs_modulus, range(0.0, 1e13, "Pa", false)),
    field!(density, range(0.0, 1e6, "kg/m^3", false)),
    field!(
        poisson_ratio,
        Check::Between {
            lo: -1.0,
            hi: 0.5,
            expected: "a Poisson ratio in (-1, 0.5)"
        }
    ),
    field!(shear_coefficient?, KAPPA),
];

pub(super) const SECTION: &[Field<SectionSpec>] = &[
    field!(length, Check::InContext),
    field!(outer_diameter, Check::InContext),
    field!(inner_diameter?, Check::InContext),
    field!(shear_coefficient?, KAPPA),
];
/// Section fields that hold a word, not a number.
const SECTION_WORDS: &[&str] = &["material"];

pub(super) const SPRINGS: &[Field<SpringsSpec>] = &[
    field!(k_w, range(0.0, 1e20, "N/m", true)),
    field!(k_theta, range(0.0, 1e20, "N m/rad", true)),
];

pub(super) const CONTACT: &[Field<UniformContactSpec>] = &[
    field!(k_w, range(0.0, 1e20, "", true)),
    field!(k_theta, range(0.0, 1e20, "", true)),
];

pub(super) const CONTACT_ZONE: &[Field<ContactZoneSpec>] = &[
    field!(length, Check::InContext),
    field!(k_w, range(0.0, 1e20, "", true)),
    field!(k_theta, range(0.0, 1e20, "", true)),
];

pub(super) const SLEEVE: &[Field<SleeveSpec>] = &[field!(start, Check::InContext)];
/// The sleeve's parts that are tables of their own.
const SLEEVE_PARTS: &[&str] = &["contact", "left", "right", "sections"];

pub(super) const STATION: &[Field<StationSpec>] = &[
    field!(position, Check::InContext),
    field!(mass, range(0.0, 1e9, "", true)),
    field!(diametral_inertia, range(0.0, 1e9, "", true)),
    field!(polar_inertia, range(0.0, 1e9, "", true)),
    field!(k_w, range(0.0, 1e20, "", true)),
    field!(k_theta, range(0.0, 1e20, "", true)),
    field!(c_w, range(0.0, 1e15, "", true)),
    field!(c_theta, range(0.0, 1e15, "", true)),
];

const SHAFT_PARTS: &[&str] = &["left", "right", "sections"];
const TOP_LEVEL: &[&str] = &[
    "materials",
    "shaft",
    "sleeves",
    "stations",
    "name",
    "units",
    "theory",
];

fn bad_set(path: &str, message: impl Into<String>) -> ModelError {
    ModelError::BadSet {
        path: path.to_string(),
        message: message.into(),
    }
}

fn names<T>(table: &[Field<T>]) -> impl Iterator<Item = &'static str> + '_ {
    table.iter().map(|f| f.name)
}

/// The number `field` of `item`, looked up in `table`; `others` are the further names valid at
/// this level (words and sub-tables), listed in the message when `field` is none of them.
fn number<'a, T>(
    item: &'a mut T,
    table: &[Field<T>],
    others: &[&'static str],
    field: Option<&str>,
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let known: Vec<&str> = names(table).chain(others.iter().copied()).collect();
    let f = expect_field(field, &known, path)?;
    match table.iter().find(|x| x.name == f) {
        Some(x) => Ok((x.slot)(item)),
        None => Err(bad_set(path, format!("`{f}` takes a name, not a number"))),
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

fn sleeve<'a>(
    sleeves: &'a mut [SleeveSpec],
    key: &str,
    path: &str,
) -> Result<&'a mut SleeveSpec, ModelError> {
    index_or_name(sleeves, key, |s| Some(s.name.as_str()), path, "sleeve")
}

fn section<'a>(
    sections: &'a mut [SectionSpec],
    key: &str,
    path: &str,
) -> Result<&'a mut SectionSpec, ModelError> {
    index_or_name(sections, key, |_| None, path, "section")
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

fn section_slot<'a>(
    sections: &'a mut [SectionSpec],
    parts: &[&str],
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let key = parts
        .first()
        .ok_or_else(|| bad_set(path, "expected a section index after `sections`"))?;
    let s = section(sections, key, path)?;
    number(s, SECTION, SECTION_WORDS, parts.get(1).copied(), path)
}

/// `contact.k_w` of a uniform contact, `contact.I.k_w` (or `.length`) of zone I (0-based); a
/// uniform contact of N equal zones becomes N zones of their own when one of them is set.
fn contact_slot<'a>(
    s: &'a mut SleeveSpec,
    parts: &[&str],
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let first = parts.first().copied();
    let index = first.and_then(|p| p.parse::<usize>().ok());
    let length: f64 = s.sections.iter().map(|x| x.length).sum();
    let count = s.contact.zones(length).len();
    if let Some(i) = index {
        if i >= count {
            return Err(bad_set(
                path,
                format!(
                    "contact zone {i} is out of range: the sleeve has {count} (0-based: 0 to {})",
                    count - 1
                ),
            ));
        }
        if let ContactSpec::Uniform(_) = &s.contact {
            if count > 1 {
                s.contact = ContactSpec::Zones(
                    s.contact
                        .zones(length)
                        .into_iter()
                        .map(|(length, k_w, k_theta)| ContactZoneSpec {
                            length,
                            k_w,
                            k_theta,
                        })
                        .collect(),
                );
            }
        }
        return match &mut s.contact {
            ContactSpec::Uniform(u) => number(u, CONTACT, &[], parts.get(1).copied(), path),
            ContactSpec::Zones(z) => {
                number(&mut z[i], CONTACT_ZONE, &[], parts.get(1).copied(), path)
            }
        };
    }
    match &mut s.contact {
        ContactSpec::Uniform(u) => number(u, CONTACT, &[], first, path),
        ContactSpec::Zones(_) => Err(bad_set(
            path,
            format!(
                "the contact has {count} zones: address one as contact.I.{} (I from 0 to {})",
                first.unwrap_or("k_w"),
                count - 1
            ),
        )),
    }
}

fn end_slot<'a>(
    end: &'a mut EndSpec,
    field: Option<&str>,
    path: &str,
) -> Result<Slot<'a>, ModelError> {
    let known: Vec<&str> = names(SPRINGS).collect();
    expect_field(field, &known, path)?;
    match *end {
        // A free end is a pair of zero springs: setting one of them turns it into springs.
        EndSpec::Word(EndWord::Free) => *end = EndSpec::Springs(SpringsSpec::default()),
        EndSpec::Word(other) => {
            return Err(bad_set(
                path,
                format!("the end is \"{}\"; write it as {{ k_w = .., k_theta = .. }} (or {} it to free first) to give it springs", other.word(), Setting::Set),
            ))
        }
        EndSpec::Springs(_) => {}
    }
    match end {
        EndSpec::Springs(springs) => number(springs, SPRINGS, &[], field, path),
        EndSpec::Word(_) => unreachable!("a word end was turned into springs above"),
    }
}

impl RotorSpec {
    fn slot<'a>(&'a mut self, path: &str) -> Result<Slot<'a>, ModelError> {
        let parts: Vec<&str> = path.split('.').collect();
        let part = |i: usize| parts.get(i).copied();
        match parts[0] {
            "materials" => {
                let name = part(1)
                    .ok_or_else(|| bad_set(path, "expected a material name after `materials`"))?;
                let names: Vec<String> = self.materials.keys().cloned().collect();
                let m = self.materials.get_mut(name).ok_or_else(|| {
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
                number(m, MATERIAL, &[], part(2), path)
            }
            "shaft" => match expect_field(part(1), SHAFT_PARTS, path)? {
                "left" => end_slot(&mut self.shaft.left, part(2), path),
                "right" => end_slot(&mut self.shaft.right, part(2), path),
                _ => section_slot(&mut self.shaft.sections, &parts[2..], path),
            },
            "sleeves" => {
                let key = part(1)
                    .ok_or_else(|| bad_set(path, "expected a sleeve name after `sleeves`"))?;
                let s = sleeve(&mut self.sleeves, key, path)?;
                match part(2) {
                    Some("contact") => contact_slot(s, &parts[3..], path),
                    Some("left") => end_slot(&mut s.left, part(3), path),
                    Some("right") => end_slot(&mut s.right, part(3), path),
                    Some("sections") => section_slot(&mut s.sections, &parts[3..], path),
                    field => number(s, SLEEVE, SLEEVE_PARTS, field, path),
                }
            }
            "stations" => {
                let key = part(1).ok_or_else(|| {
                    bad_set(path, "expected a station index or name after `stations`")
                })?;
                let s = index_or_name(
                    &mut self.stations,
                    key,
                    |s| s.name.as_deref(),
                    path,
                    "station",
                )?;
                number(s, STATION, &[], part(2), path)
            }
            other => Err(bad_set(
                path,
                format!(
                    "unknown top-level part `{other}`{}; numbers live under materials, shaft, sleeves and stations",
                    suggest(other, TOP_LEVEL)
                ),
            )),
        }
    }

    /// The current value of the number at `path` (`None` for an optional number left unset).
    ///
    /// # Errors
    /// [`ModelError::BadSet`] when `path` names no number of this file.
    pub fn get(&mut self, path: &str) -> Result<Option<f64>, ModelError> {
        Ok(match self.slot(path)? {
            Slot::Required(x) => Some(*x),
            Slot::Optional(x) => *x,
        })
    }

    /// Sets the number at `path`.
    ///
    /// # Errors
    /// [`ModelError::BadSet`] when `path` names no number of this file (with a "did you mean").
    pub fn set_number(&mut self, path: &str, value: f64) -> Result<(), ModelError> {
        match self.slot(path)? {
            Slot::Required(x) => *x = value,
            Slot::Optional(x) => *x = Some(value),
        }
        Ok(())
    }

    /// Every number path of this file, in file order: each table's fields for every material,
    /// section, end with springs, sleeve and station it has. Ends written as a word have no
    /// numbers until they are given springs.
    pub fn number_paths(&self) -> Vec<String> {
        fn push<T>(out: &mut Vec<String>, prefix: &str, table: &[Field<T>]) {
            out.extend(names(table).map(|n| format!("{prefix}.{n}")));
        }
        fn body(out: &mut Vec<String>, prefix: &str, n: usize, ends: [&EndSpec; 2]) {
            for i in 0..n {
                push(out, &format!("{prefix}.sections.{i}"), SECTION);
            }
            for (side, end) in ["left", "right"].into_iter().zip(ends) {
                if let EndSpec::Springs(_) = end {
                    push(out, &format!("{prefix}.{side}"), SPRINGS);
                }
            }
        }
        let mut out = Vec::new();
        for name in self.materials.keys() {
            push(&mut out, &format!("materials.{name}"), MATERIAL);
        }
        let shaft = &self.shaft;
        body(
            &mut out,
            "shaft",
            shaft.sections.len(),
            [&shaft.left, &shaft.right],
        );
        for s in &self.sleeves {
            let prefix = format!("sleeves.{}", s.name);
            push(&mut out, &prefix, SLEEVE);
            let zones = match &s.contact {
                ContactSpec::Uniform(u) => {
                    push(&mut out, &format!("{prefix}.contact"), CONTACT);
                    u.zones.filter(|n| *n > 1).unwrap_or(0)
                }
                ContactSpec::Zones(z) => z.len(),
            };
            for i in 0..zones {
                push(&mut out, &format!("{prefix}.contact.{i}"), CONTACT_ZONE);
            }
            body(&mut out, &prefix, s.sections.len(), [&s.left, &s.right]);
        }
        for i in 0..self.stations.len() {
            push(&mut out, &format!("stations.{i}"), STATION);
        }
        out
    }

    /// Applies one `--set PATH=VALUE`: numbers anywhere, and the words of an end condition
    /// (`--set shaft.left=clamped`) or a material name.
    ///
    /// # Errors
    /// [`ModelError::BadSet`] naming the path and what was expected there.
    pub fn set(&mut self, path: &str, value: &str) -> Result<(), ModelError> {
        let path = path.trim();
        let t = match SetValue::parse(value) {
            SetValue::Number(x) => return self.set_number(path, x),
            SetValue::Text(t) => t,
        };
        let parts: Vec<&str> = path.split('.').collect();
        let end = match parts.as_slice() {
            ["shaft", "left"] => Some(&mut self.shaft.left),
            ["shaft", "right"] => Some(&mut self.shaft.right),
            ["sleeves", name, side @ ("left" | "right")] => {
                let s = sleeve(&mut self.sleeves, name, path)?;
                Some(if *side == "left" {
                    &mut s.left
                } else {
                    &mut s.right
                })
            }
            _ => None,
        };
        if let Some(end) = end {
            return match EndWord::parse(&t) {
                Some(w) => {
                    *end = EndSpec::Word(w);
                    Ok(())
                }
                None => Err(bad_set(path, format!("expected free, pinned, clamped or a number path such as {path}.k_w, found \"{t}\""))),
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

    fn set_material_name(
        &mut self,
        path: &str,
        parts: &[&str],
        name: String,
    ) -> Result<(), ModelError> {
        let target = match parts {
            ["shaft", "material"] => &mut self.shaft.material,
            ["sleeves", s, "material"] => &mut sleeve(&mut self.sleeves, s, path)?.material,
            ["shaft", "sections", i, "material"] => {
                &mut section(&mut self.shaft.sections, i, path)?.material
            }
            ["sleeves", s, "sections", i, "material"] => {
                let sl = sleeve(&mut self.sleeves, s, path)?;
                &mut section(&mut sl.sections, i, path)?.material
            }
            _ => return Err(bad_set(path, "unknown path for a material name")),
        };
        *target = Some(name);
        Ok(())
    }
}
