//! Validation of a rotor file and its conversion to the SI [`Rotor`]: one function per kind of
//! table (material, body, sleeve, station), range checks read from the field tables of
//! `paths.rs`, messages that name the field's path, what was expected and what was found.

use super::paths::{self, Check, Field};
use super::{
    ContactSpec, EndSpec, EndWord, LengthUnit, RotorSpec, SectionSpec, SleeveSpec, StationSpec,
};
use crate::model::boundary::EndCondition;
use crate::model::error::ModelError;
use crate::model::material::Material;
use crate::model::rotor::{Body, ContactZone, Rotor, RotorParts, Sleeve, Station};
use crate::model::section::{Section, Theory};
use std::collections::{BTreeMap, BTreeSet};

/// What every part of the build needs: the file's length unit and the materials by name.
struct Context<'a> {
    unit: LengthUnit,
    /// Metres per file unit.
    u: f64,
    index: BTreeMap<String, usize>,
    known: Vec<&'a str>,
}

impl RotorSpec {
    /// Validates everything and converts to SI.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming the first field that is out of range (its path, the
    /// range, the value found, in the file's units); [`ModelError::Unsupported`] for
    /// overlapping sleeves.
    pub fn build(&self) -> Result<Rotor, ModelError> {
        let unit = self.units.length;
        let materials = self.build_materials()?;
        let cx = Context {
            unit,
            u: unit.metres(),
            index: self
                .materials
                .keys()
                .enumerate()
                .map(|(i, name)| (name.clone(), i))
                .collect(),
            known: self.materials.keys().map(String::as_str).collect(),
        };
        let shaft = cx.body(
            "shaft",
            &self.shaft.sections,
            self.shaft.material.as_ref(),
            [&self.shaft.left, &self.shaft.right],
        )?;
        let length = shaft.length_m();
        let mut sleeves: Vec<Sleeve> = Vec::new();
        let mut names = BTreeSet::new();
        for (i, s) in self.sleeves.iter().enumerate() {
            let sleeve = cx.sleeve(i, s, length, &mut names)?;
            let tol = 1e-9 * length;
            for other in &sleeves {
                if sleeve.start_m < other.end_m() - tol && other.start_m < sleeve.end_m() - tol {
                    return Err(ModelError::Unsupported(format!(
                        "sleeves `{}` and `{}` overlap along the shaft; coaxial sleeves on top of each other are not supported",
                        other.name, s.name
                    )));
                }
            }
            sleeves.push(sleeve);
        }
        let mut stations: Vec<Station> = Vec::new();
        for (i, s) in self.stations.iter().enumerate() {
            let station = cx.station(i, s, length, &stations)?;
            stations.push(station);
        }
        let theory = self.theory.as_ref().map_or(Theory::default(), |t| Theory {
            shear_deformation: t.shear_deformation,
            rotary_inertia: t.rotary_inertia,
        });
        Ok(Rotor::assemble(RotorParts {
            name: self.name.clone(),
            materials,
            shaft,
            sleeves,
            stations,
            theory,
        }))
    }

    fn build_materials(&self) -> Result<Vec<Material>, ModelError> {
        let mut materials = Vec::new();
        for (name, m) in &self.materials {
            check_table(&format!("materials.{name}"), paths::MATERIAL, m)?;
            materials.push(Material {
                name: name.clone(),
                youngs_modulus_pa: m.youngs_modulus,
                density_kg_m3: m.density,
                poisson_ratio: m.poisson_ratio,
                shear_coefficient: m.shear_coefficient,
            });
        }
        Ok(materials)
    }
}

impl Context<'_> {
    fn material(
        &self,
        field: String,
        name: Option<&String>,
        default: Option<&String>,
    ) -> Result<usize, ModelError> {
        let name = name.or(default).ok_or_else(|| {
            ModelError::invalid(
                field.clone(),
                "a material name (here or as the body's default `material`)",
                "none",
            )
        })?;
        self.index.get(name).copied().ok_or_else(|| {
            ModelError::invalid(
                field,
                format!(
                    "one of the materials defined under [materials] ({}){}",
                    self.known.join(", "),
                    paths::suggest(name, &self.known)
                ),
                format!("\"{name}\""),
            )
        })
    }

    fn section(
        &self,
        prefix: &str,
        s: &SectionSpec,
        default: Option<&String>,
    ) -> Result<Section, ModelError> {
        let (u, unit) = (self.u, self.unit);
        let f = |k: &str| format!("{prefix}.{k}");
        let length = check_length(&f("length"), s.length, u, unit, 1e3)?;
        let outer = check_length(&f("outer_diameter"), s.outer_diameter, u, unit, 100.0)?;
        let inner = match s.inner_diameter {
            None => 0.0,
            Some(d) if !d.is_finite() || d < 0.0 => {
                return Err(ModelError::invalid(
                    f("inner_diameter"),
                    "a diameter >= 0",
                    format!("{d} {}", unit.symbol()),
                ))
            }
            Some(d) => d * u,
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
        check_table(prefix, paths::SECTION, s)?;
        Ok(Section {
            length_m: length,
            outer_diameter_m: outer,
            inner_diameter_m: inner,
            material: self.material(f("material"), s.material.as_ref(), default)?,
            shear_coefficient: s.shear_coefficient,
        })
    }

    fn body(
        &self,
        prefix: &str,
        secs: &[SectionSpec],
        default: Option<&String>,
        [left, right]: [&EndSpec; 2],
    ) -> Result<Body, ModelError> {
        if secs.is_empty() {
            return Err(ModelError::invalid(
                format!("{prefix}.sections"),
                "at least one section",
                "an empty list",
            ));
        }
        let sections = secs
            .iter()
            .enumerate()
            .map(|(i, s)| self.section(&format!("{prefix}.sections[{i}]"), s, default))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Body {
            sections,
            left: end_condition(&format!("{prefix}.left"), left)?,
            right: end_condition(&format!("{prefix}.right"), right)?,
        })
    }

    /// The contact zones of a sleeve `length` m long, each checked; their lengths must sum to
    /// the sleeve's.
    fn contact(
        &self,
        prefix: &str,
        c: &ContactSpec,
        length: f64,
    ) -> Result<Vec<ContactZone>, ModelError> {
        let (u, unit) = (self.u, self.unit);
        let field = format!("{prefix}.contact");
        match c {
            ContactSpec::Uniform(x) => {
                check_table(&field, paths::CONTACT, x)?;
                if x.zones == Some(0) || x.zones.is_some_and(|n| n > 1000) {
                    return Err(ModelError::invalid(
                        format!("{field}.zones"),
                        "a number of equal zones from 1 to 1000",
                        x.zones.unwrap_or(0),
                    ));
                }
            }
            ContactSpec::Zones(z) => {
                if z.is_empty() {
                    return Err(ModelError::invalid(
                        &field,
                        "at least one zone",
                        "an empty list",
                    ));
                }
                for (k, zone) in z.iter().enumerate() {
                    let zf = format!("{field}[{k}]");
                    check_table(&zf, paths::CONTACT_ZONE, zone)?;
                    if !(zone.length > 0.0 && zone.length.is_finite()) {
                        return Err(ModelError::invalid(
                            format!("{zf}.length"),
                            format!("a positive length in {}", unit.symbol()),
                            num(zone.length),
                        ));
                    }
                }
                let total: f64 = z.iter().map(|x| x.length).sum();
                if (total * u - length).abs() > 1e-6 * length {
                    return Err(ModelError::invalid(
                        field,
                        format!(
                            "zone lengths summing to the sleeve's length, {} {}",
                            num(length / u),
                            unit.symbol()
                        ),
                        format!("{} {}", num(total), unit.symbol()),
                    ));
                }
            }
        }
        Ok(c.zones(length / u)
            .into_iter()
            .map(|(l, k_w, k_theta)| ContactZone {
                length_m: l * u,
                k_w,
                k_theta,
            })
            .collect())
    }

    /// Sleeve `i`, on a shaft `length` m long; `names` holds the names seen so far.
    fn sleeve(
        &self,
        i: usize,
        s: &SleeveSpec,
        length: f64,
        names: &mut BTreeSet<String>,
    ) -> Result<Sleeve, ModelError> {
        let (u, unit) = (self.u, self.unit);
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
        let body = self.body(
            &prefix,
            &s.sections,
            s.material.as_ref(),
            [&s.left, &s.right],
        )?;
        let start = s.start * u;
        let end = start + body.length_m();
        if end > length + 1e-9 * length {
            return Err(ModelError::invalid(
                format!("{prefix}.start"),
                format!("a sleeve that lies on the shaft (shaft length {} {}), i.e. start + sleeve length <= shaft length", num(length / u), unit.symbol()),
                format!("start {} + length {} = {} {}", num(s.start), num(body.length_m() / u), num(end / u), unit.symbol()),
            ));
        }
        let contact = self.contact(&prefix, &s.contact, body.length_m())?;
        Ok(Sleeve {
            name: s.name.clone(),
            start_m: start,
            body,
            contact,
        })
    }

    /// Station `i`, on a shaft `length` m long that already carries `others`.
    fn station(
        &self,
        i: usize,
        s: &StationSpec,
        length: f64,
        others: &[Station],
    ) -> Result<Station, ModelError> {
        let (u, unit) = (self.u, self.unit);
        let tol = 1e-9 * length;
        let prefix = format!("stations[{i}]");
        let x = s.position * u;
        if !x.is_finite() || x < -tol || x > length + tol {
            return Err(ModelError::invalid(
                format!("{prefix}.position"),
                format!(
                    "a position on the shaft, 0 to {} {}",
                    length / u,
                    unit.symbol()
                ),
                format!("{} {}", s.position, unit.symbol()),
            ));
        }
        check_table(&prefix, paths::STATION, s)?;
        if let Some(j) = others.iter().position(|o| (o.position_m - x).abs() <= tol) {
            return Err(ModelError::invalid(
                format!("{prefix}.position"),
                format!(
                    "a position no other station has (stations[{j}] is already at {} {})",
                    s.position,
                    unit.symbol()
                ),
                "the same position",
            ));
        }
        Ok(Station {
            name: s.name.clone().unwrap_or_else(|| format!("station {i}")),
            position_m: x.clamp(0.0, length),
            mass_kg: s.mass,
            diametral_inertia_kg_m2: s.diametral_inertia,
            polar_inertia_kg_m2: s.polar_inertia,
            k_w: s.k_w,
            k_theta: s.k_theta,
            c_w: s.c_w,
            c_theta: s.c_theta,
        })
    }
}

/// The range check of one table field (fields checked in context pass here).
fn check_field<T>(prefix: &str, f: &Field<T>, item: &T) -> Result<(), ModelError> {
    match (f.check, (f.value)(item)) {
        (
            Check::Range {
                lo,
                hi,
                unit,
                zero_ok,
            },
            Some(v),
        ) => check_range(&format!("{prefix}.{}", f.name), v, lo, hi, unit, zero_ok),
        (Check::Between { lo, hi, expected }, Some(v)) if !(v > lo && v < hi) => Err(
            ModelError::invalid(format!("{prefix}.{}", f.name), expected, v),
        ),
        _ => Ok(()),
    }
}

/// Every range check of a table, in table order.
fn check_table<T>(prefix: &str, table: &[Field<T>], item: &T) -> Result<(), ModelError> {
    table.iter().try_for_each(|f| check_field(prefix, f, item))
}

fn end_condition(field: &str, e: &EndSpec) -> Result<EndCondition, ModelError> {
    Ok(match e {
        EndSpec::Word(EndWord::Free) => EndCondition::Free,
        EndSpec::Word(EndWord::Pinned) => EndCondition::Pinned,
        EndSpec::Word(EndWord::Clamped) => EndCondition::Clamped,
        EndSpec::Springs(springs) => {
            check_table(field, paths::SPRINGS, springs)?;
            EndCondition::Springs {
                k_w: springs.k_w,
                k_theta: springs.k_theta,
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
