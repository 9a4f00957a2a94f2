use super::boundary::EndCondition;
use super::error::ModelError;
use super::material::Material;
use super::section::{BeamProperties, Section, Theory};

/// A beam made of uniform sections laid end to end, with its two end conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Sections from the left end.
    pub sections: Vec<Section>,
    /// Left end condition.
    pub left: EndCondition,
    /// Right end condition.
    pub right: EndCondition,
}

impl Body {
    /// Total length, m.
    pub fn length_m(&self) -> f64 {
        self.sections.iter().map(|s| s.length_m).sum()
    }

    /// Section boundaries measured from the body's own left end.
    pub(crate) fn boundaries(&self) -> Vec<f64> {
        let mut x = 0.0;
        let mut out = vec![0.0];
        for s in &self.sections {
            x += s.length_m;
            out.push(x);
        }
        out
    }
}

/// Uniformly distributed contact springs between a sleeve and the shaft (paper eq. 4-5), per
/// metre of contact: `k_w` in N/m², `k_theta` in N m/rad per m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Translational stiffness per metre of contact, N/m².
    pub k_w: f64,
    /// Rotational stiffness per metre of contact, N m/rad per m.
    pub k_theta: f64,
}

/// A stretch of a sleeve's contact layer with springs of its own (paper eq. 4-5, per metre;
/// section 6's loosened joint is a zone whose springs dropped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactZone {
    /// Its length along the sleeve, m (the zones lie end to end from the sleeve's left end).
    pub length_m: f64,
    /// Translational stiffness per metre of contact, N/m².
    pub k_w: f64,
    /// Rotational stiffness per metre of contact, N m/rad per m.
    pub k_theta: f64,
}

impl ContactZone {
    /// Its springs.
    pub fn law(&self) -> Contact {
        Contact {
            k_w: self.k_w,
            k_theta: self.k_theta,
        }
    }
}

/// A coaxial part (the armature) joined to the shaft over its whole length.
#[derive(Debug, Clone, PartialEq)]
pub struct Sleeve {
    /// Its unique name.
    pub name: String,
    /// Position of the sleeve's left end, measured from the shaft's left end.
    pub start_m: f64,
    /// Its sections and ends.
    pub body: Body,
    /// The contact layer with the shaft: its zones from the sleeve's left end, lengths summing
    /// to the sleeve's (one zone: the paper's uniform contact).
    pub contact: Vec<ContactZone>,
}

impl Sleeve {
    /// Position of its right end on the shaft, m.
    pub fn end_m(&self) -> f64 {
        self.start_m + self.body.length_m()
    }

    /// The zones' boundaries on the shaft, m from its left end: start, …, end.
    pub fn contact_cuts(&self) -> Vec<f64> {
        let mut x = self.start_m;
        let mut out = vec![x];
        for z in &self.contact {
            x += z.length_m;
            out.push(x);
        }
        if let Some(last) = out.last_mut() {
            // Exactly the sleeve's end, whatever the rounding of the lengths' sum.
            *last = self.end_m();
        }
        out
    }

    /// The contact springs at `x_m` (m from the shaft's left end; the last zone beyond).
    pub fn contact_at(&self, x_m: f64) -> Contact {
        let cuts = self.contact_cuts();
        let k = (0..self.contact.len())
            .find(|&k| x_m < cuts[k + 1])
            .unwrap_or(self.contact.len().saturating_sub(1));
        self.contact.get(k).map_or(
            Contact {
                k_w: 0.0,
                k_theta: 0.0,
            },
            ContactZone::law,
        )
    }
}

/// A point item on the shaft: a rigid disk or collar and/or springs to ground.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// Its name (given, or `station N`).
    pub name: String,
    /// Position on the shaft, m.
    pub position_m: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Diametral moment of inertia, kg m².
    pub diametral_inertia_kg_m2: f64,
    /// Polar moment of inertia, kg m².
    pub polar_inertia_kg_m2: f64,
    /// Support stiffness, N/m.
    pub k_w: f64,
    /// Rotational support stiffness, N m/rad.
    pub k_theta: f64,
    /// Viscous damping of the support, N s/m and N m s/rad (isotropic).
    pub c_w: f64,
    /// Rotational support damping, N m s/rad.
    pub c_theta: f64,
}

/// The parts of a rotor in SI units, before validation: what [`Rotor::from_parts`] checks and
/// [`Rotor::into_parts`] gives back (for building or editing a rotor in code; files go through
/// [`crate::model::RotorSpec`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RotorParts {
    /// Free text shown in reports.
    pub name: String,
    /// Materials; sections refer to them by index.
    pub materials: Vec<Material>,
    /// The main beam.
    pub shaft: Body,
    /// Coaxial bodies on the shaft, none overlapping.
    pub sleeves: Vec<Sleeve>,
    /// Point items on the shaft, at distinct positions.
    pub stations: Vec<Station>,
    /// Beam theory (default Timoshenko).
    pub theory: Theory,
}

/// A validated rotor: plain data that solvers borrow. Its fields are reached through
/// accessors; a changed rotor is made by [`Rotor::into_parts`], an edit and
/// [`Rotor::from_parts`], so no rotor bypasses validation.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    pub(crate) name: String,
    pub(crate) materials: Vec<Material>,
    pub(crate) shaft: Body,
    pub(crate) sleeves: Vec<Sleeve>,
    pub(crate) stations: Vec<Station>,
    pub(crate) theory: Theory,
}

/// A finite number `>= 0` (or `> 0` when `!zero_ok`) at `field`.
fn non_negative(field: impl Into<String>, v: f64, zero_ok: bool) -> Result<(), ModelError> {
    if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) {
        Ok(())
    } else {
        let expected = if zero_ok {
            "a finite number >= 0"
        } else {
            "a finite number > 0"
        };
        Err(ModelError::invalid(field, expected, v))
    }
}

fn check_end(field: String, end: &EndCondition) -> Result<(), ModelError> {
    if let EndCondition::Springs { k_w, k_theta } = *end {
        non_negative(format!("{field}.k_w"), k_w, true)?;
        non_negative(format!("{field}.k_theta"), k_theta, true)?;
    }
    Ok(())
}

fn check_body(prefix: &str, b: &Body, materials: usize) -> Result<(), ModelError> {
    if b.sections.is_empty() {
        return Err(ModelError::invalid(
            format!("{prefix}.sections"),
            "at least one section",
            "none",
        ));
    }
    for (i, s) in b.sections.iter().enumerate() {
        let f = |k: &str| format!("{prefix}.sections[{i}].{k}");
        non_negative(f("length_m"), s.length_m, false)?;
        non_negative(f("outer_diameter_m"), s.outer_diameter_m, false)?;
        non_negative(f("inner_diameter_m"), s.inner_diameter_m, true)?;
        if s.inner_diameter_m >= s.outer_diameter_m {
            return Err(ModelError::invalid(
                f("inner_diameter_m"),
                format!("less than the outer diameter {} m", s.outer_diameter_m),
                s.inner_diameter_m,
            ));
        }
        if s.material >= materials {
            return Err(ModelError::invalid(
                f("material"),
                format!("a material index below {materials}"),
                s.material,
            ));
        }
        if let Some(k) = s.shear_coefficient {
            non_negative(f("shear_coefficient"), k, false)?;
        }
    }
    check_end(format!("{prefix}.left"), &b.left)?;
    check_end(format!("{prefix}.right"), &b.right)
}

impl RotorParts {
    /// The invariants every solver relies on, in SI units.
    fn check(&self) -> Result<(), ModelError> {
        self.check_materials()?;
        check_body("shaft", &self.shaft, self.materials.len())?;
        let length = self.shaft.length_m();
        let tol = 1e-9 * length;
        self.check_sleeves(length, tol)?;
        self.check_stations(length, tol)
    }

    fn check_materials(&self) -> Result<(), ModelError> {
        for (i, m) in self.materials.iter().enumerate() {
            non_negative(
                format!("materials[{i}].youngs_modulus_pa"),
                m.youngs_modulus_pa,
                false,
            )?;
            non_negative(
                format!("materials[{i}].density_kg_m3"),
                m.density_kg_m3,
                false,
            )?;
            if !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5) {
                return Err(ModelError::invalid(
                    format!("materials[{i}].poisson_ratio"),
                    "a Poisson ratio in (-1, 0.5)",
                    m.poisson_ratio,
                ));
            }
        }
        Ok(())
    }

    /// Each sleeve on a shaft `length` m long, none overlapping another.
    fn check_sleeves(&self, length: f64, tol: f64) -> Result<(), ModelError> {
        let n = self.materials.len();
        for (i, s) in self.sleeves.iter().enumerate() {
            let prefix = format!("sleeves[{i}]");
            check_body(&prefix, &s.body, n)?;
            check_contact(&prefix, s)?;
            if !(s.start_m >= 0.0 && s.end_m() <= length + tol) {
                return Err(ModelError::invalid(
                    format!("{prefix}.start_m"),
                    format!("a sleeve that lies on the shaft (0 to {length} m)"),
                    format!("{} to {} m", s.start_m, s.end_m()),
                ));
            }
            for (j, o) in self.sleeves[..i].iter().enumerate() {
                if o.name == s.name {
                    return Err(ModelError::invalid(
                        format!("{prefix}.name"),
                        format!("a name sleeves[{j}] does not have"),
                        format!("\"{}\"", s.name),
                    ));
                }
                if s.start_m < o.end_m() - tol && o.start_m < s.end_m() - tol {
                    return Err(ModelError::Unsupported(format!(
                        "sleeves `{}` and `{}` overlap along the shaft; coaxial sleeves on top of each other are not supported",
                        o.name, s.name
                    )));
                }
            }
        }
        Ok(())
    }

    /// Each station on the shaft, no two at one position.
    fn check_stations(&self, length: f64, tol: f64) -> Result<(), ModelError> {
        for (i, s) in self.stations.iter().enumerate() {
            let f = |k: &str| format!("stations[{i}].{k}");
            if !(s.position_m >= 0.0 && s.position_m <= length) {
                return Err(ModelError::invalid(
                    f("position_m"),
                    format!("a position on the shaft, 0 to {length} m"),
                    s.position_m,
                ));
            }
            for (k, v) in [
                ("mass_kg", s.mass_kg),
                ("diametral_inertia_kg_m2", s.diametral_inertia_kg_m2),
                ("polar_inertia_kg_m2", s.polar_inertia_kg_m2),
                ("k_w", s.k_w),
                ("k_theta", s.k_theta),
                ("c_w", s.c_w),
                ("c_theta", s.c_theta),
            ] {
                non_negative(f(k), v, true)?;
            }
            if let Some(j) = self.stations[..i]
                .iter()
                .position(|o| (o.position_m - s.position_m).abs() <= tol)
            {
                return Err(ModelError::invalid(
                    f("position_m"),
                    format!("a position no other station has (stations[{j}] is there)"),
                    s.position_m,
                ));
            }
        }
        Ok(())
    }
}

impl Rotor {
    /// A rotor from parts in SI units.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming the first part that breaks an invariant: a length,
    /// diameter, density or modulus that is not positive, an inner diameter not below the
    /// outer, a material index out of range, a negative spring, mass or damper, a sleeve off
    /// the shaft or two with one name, a station off the shaft or two at one position;
    /// [`ModelError::Unsupported`] for overlapping sleeves.
    pub fn from_parts(parts: RotorParts) -> Result<Rotor, ModelError> {
        parts.check()?;
        Ok(Rotor::unchecked(parts))
    }

    /// The parts, to edit and rebuild with [`Rotor::from_parts`].
    pub fn into_parts(self) -> RotorParts {
        RotorParts {
            name: self.name,
            materials: self.materials,
            shaft: self.shaft,
            sleeves: self.sleeves,
            stations: self.stations,
            theory: self.theory,
        }
    }

    /// A rotor whose parts the rotor file's builder has already checked, field by field in the
    /// file's own terms; the SI invariants are asserted in debug builds.
    pub(crate) fn assemble(parts: RotorParts) -> Rotor {
        debug_assert!(parts.check().is_ok(), "{:?}", parts.check());
        Rotor::unchecked(parts)
    }

    fn unchecked(parts: RotorParts) -> Rotor {
        let RotorParts {
            name,
            materials,
            shaft,
            sleeves,
            stations,
            theory,
        } = parts;
        Rotor {
            name,
            materials,
            shaft,
            sleeves,
            stations,
            theory,
        }
    }

    /// The name given in the file.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Materials; [`Section::material`] indexes them.
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// The main beam.
    pub fn shaft(&self) -> &Body {
        &self.shaft
    }

    /// Coaxial bodies on the shaft, left to right as written.
    pub fn sleeves(&self) -> &[Sleeve] {
        &self.sleeves
    }

    /// Point items on the shaft.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// Which effects the beam theory keeps.
    pub fn theory(&self) -> Theory {
        self.theory
    }

    /// True when a station carries support damping (only the spinning solver uses it).
    pub fn is_damped(&self) -> bool {
        self.stations.iter().any(|s| s.c_w > 0.0 || s.c_theta > 0.0)
    }

    /// Shaft length, m.
    pub fn length_m(&self) -> f64 {
        self.shaft.length_m()
    }

    /// The material of `section`.
    pub fn material(&self, section: &Section) -> &Material {
        &self.materials[section.material]
    }

    /// The beam coefficients of `section` under this rotor's theory.
    pub fn properties(&self, section: &Section) -> BeamProperties {
        section.properties(self.material(section), self.theory)
    }

    /// Total mass of shaft, sleeves and stations, kg.
    pub fn mass_kg(&self) -> f64 {
        let body = |b: &Body| -> f64 {
            b.sections
                .iter()
                .map(|s| self.material(s).density_kg_m3 * s.area_m2() * s.length_m)
                .sum()
        };
        body(&self.shaft)
            + self.sleeves.iter().map(|s| body(&s.body)).sum::<f64>()
            + self.stations.iter().map(|s| s.mass_kg).sum::<f64>()
    }

    /// The same rotor seen from its other end: a test of the solvers' symmetry.
    pub fn mirrored(&self) -> Rotor {
        let l = self.length_m();
        let flip = |b: &Body| Body {
            sections: b.sections.iter().rev().cloned().collect(),
            left: b.right,
            right: b.left,
        };
        Rotor {
            name: format!("{} (mirrored)", self.name),
            materials: self.materials.clone(),
            shaft: flip(&self.shaft),
            sleeves: self
                .sleeves
                .iter()
                .map(|s| Sleeve {
                    name: s.name.clone(),
                    start_m: l - s.end_m(),
                    body: flip(&s.body),
                    contact: s.contact.iter().rev().copied().collect(),
                })
                .collect(),
            stations: self
                .stations
                .iter()
                .rev()
                .map(|s| Station {
                    position_m: l - s.position_m,
                    ..s.clone()
                })
                .collect(),
            theory: self.theory,
        }
    }
}

/// A sleeve's contact zones: at least one, each of positive length and non-negative springs,
/// their lengths summing to the sleeve's.
fn check_contact(prefix: &str, s: &Sleeve) -> Result<(), ModelError> {
    if s.contact.is_empty() {
        return Err(ModelError::invalid(
            format!("{prefix}.contact"),
            "at least one contact zone",
            "none",
        ));
    }
    for (k, z) in s.contact.iter().enumerate() {
        let zp = if s.contact.len() == 1 {
            format!("{prefix}.contact")
        } else {
            format!("{prefix}.contact.{k}")
        };
        non_negative(format!("{zp}.k_w"), z.k_w, true)?;
        non_negative(format!("{zp}.k_theta"), z.k_theta, true)?;
        if !(z.length_m > 0.0 && z.length_m.is_finite()) {
            return Err(ModelError::invalid(
                format!("{zp}.length_m"),
                "a positive length",
                z.length_m,
            ));
        }
    }
    let total: f64 = s.contact.iter().map(|z| z.length_m).sum();
    let length = s.body.length_m();
    if (total - length).abs() > 1e-6 * length {
        return Err(ModelError::invalid(
            format!("{prefix}.contact"),
            format!("zone lengths summing to the sleeve's length, {length} m"),
            format!("{total} m"),
        ));
    }
    Ok(())
}
