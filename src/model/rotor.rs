use super::boundary::EndCondition;
use super::error::ModelError;
use super::material::Material;
use super::section::{BeamProperties, Section};
use super::spec::RotorSpec;
use std::path::Path;

/// Which effects the beam theory keeps (both on: Timoshenko; both off: Euler–Bernoulli).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theory {
    pub shear_deformation: bool,
    pub rotary_inertia: bool,
}

impl Default for Theory {
    fn default() -> Self {
        Theory {
            shear_deformation: true,
            rotary_inertia: true,
        }
    }
}

/// A beam made of uniform sections laid end to end, with its two end conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub sections: Vec<Section>,
    pub left: EndCondition,
    pub right: EndCondition,
}

impl Body {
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
    pub k_w: f64,
    pub k_theta: f64,
}

/// A coaxial part (the armature) joined to the shaft over its whole length.
#[derive(Debug, Clone, PartialEq)]
pub struct Sleeve {
    pub name: String,
    /// Position of the sleeve's left end, measured from the shaft's left end.
    pub start_m: f64,
    pub body: Body,
    pub contact: Contact,
}

impl Sleeve {
    pub fn end_m(&self) -> f64 {
        self.start_m + self.body.length_m()
    }
}

/// A point item on the shaft: a rigid disk or collar and/or springs to ground.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    pub name: String,
    pub position_m: f64,
    pub mass_kg: f64,
    pub diametral_inertia_kg_m2: f64,
    pub polar_inertia_kg_m2: f64,
    pub k_w: f64,
    pub k_theta: f64,
    /// Viscous damping of the support, N s/m and N m s/rad (isotropic).
    pub c_w: f64,
    pub c_theta: f64,
}

/// A validated rotor: plain data that solvers borrow.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    pub name: String,
    pub materials: Vec<Material>,
    pub shaft: Body,
    pub sleeves: Vec<Sleeve>,
    pub stations: Vec<Station>,
    pub theory: Theory,
}

impl Rotor {
    /// True when a station carries support damping (only the spinning solver uses it).
    pub fn is_damped(&self) -> bool {
        self.stations.iter().any(|s| s.c_w > 0.0 || s.c_theta > 0.0)
    }

    /// Reads and validates a rotor file; `sets` are `--set PATH=VALUE` overrides applied
    /// before validation.
    pub fn from_file(path: &Path, sets: &[(String, String)]) -> Result<Rotor, ModelError> {
        let mut spec = RotorSpec::from_file(path)?;
        for (k, v) in sets {
            spec.set(k, v)?;
        }
        spec.build()
    }

    pub fn from_toml_str(text: &str) -> Result<Rotor, ModelError> {
        RotorSpec::from_toml_str(text, "<rotor>")?.build()
    }

    pub fn length_m(&self) -> f64 {
        self.shaft.length_m()
    }

    pub fn material(&self, section: &Section) -> &Material {
        &self.materials[section.material]
    }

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
                    contact: s.contact,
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
