use super::material::{shear_coefficient_circular, Material};
use std::f64::consts::PI;

/// Which effects the beam theory keeps (both on: Timoshenko; both off: Euler–Bernoulli).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theory {
    /// Shear deformation (κGA).
    pub shear_deformation: bool,
    /// Rotary inertia (ρI ω²).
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

/// A uniform circular (solid or hollow) beam section.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Axial length, m.
    pub length_m: f64,
    /// Outer diameter, m.
    pub outer_diameter_m: f64,
    /// Zero for a solid section.
    pub inner_diameter_m: f64,
    /// Index into [`super::Rotor::materials`].
    pub material: usize,
    /// Overrides both the material's coefficient and eq. (2).
    pub shear_coefficient: Option<f64>,
}

/// The four beam coefficients that enter the field equations of a section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamProperties {
    /// Bending stiffness EI, N m².
    pub ei: f64,
    /// Shear stiffness κGA, N; `f64::INFINITY` without shear deformation.
    pub kga: f64,
    /// Mass per length ρA, kg/m.
    pub rho_a: f64,
    /// Rotary inertia per length ρI, kg m; zero without rotary inertia.
    pub rho_i: f64,
}

impl Section {
    /// Cross-section area, m².
    pub fn area_m2(&self) -> f64 {
        PI / 4.0 * (self.outer_diameter_m.powi(2) - self.inner_diameter_m.powi(2))
    }

    /// Second moment of area about a diameter, m⁴.
    pub fn second_moment_m4(&self) -> f64 {
        PI / 64.0 * (self.outer_diameter_m.powi(4) - self.inner_diameter_m.powi(4))
    }

    /// The shear coefficient in force: section override, else material override, else eq. (2).
    pub fn shear_coefficient(&self, material: &Material) -> f64 {
        self.shear_coefficient
            .or(material.shear_coefficient)
            .unwrap_or_else(|| {
                shear_coefficient_circular(
                    material.poisson_ratio,
                    self.inner_diameter_m / self.outer_diameter_m,
                )
            })
    }

    /// EI, κGA, ρA, ρI and the shear coefficient used, for `material` under `theory` (paper eq. 1–2).
    pub fn properties(&self, material: &Material, theory: Theory) -> BeamProperties {
        let a = self.area_m2();
        let i = self.second_moment_m4();
        BeamProperties {
            ei: material.youngs_modulus_pa * i,
            kga: if theory.shear_deformation {
                self.shear_coefficient(material) * material.shear_modulus_pa() * a
            } else {
                f64::INFINITY
            },
            rho_a: material.density_kg_m3 * a,
            rho_i: if theory.rotary_inertia {
                material.density_kg_m3 * i
            } else {
                0.0
            },
        }
    }
}
