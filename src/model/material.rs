/// An isotropic linear-elastic material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Its name in the rotor file.
    pub name: String,
    /// E, Pa.
    pub youngs_modulus_pa: f64,
    /// ρ, kg/m³.
    pub density_kg_m3: f64,
    /// ν.
    pub poisson_ratio: f64,
    /// Overrides the shear coefficient of eq. (2) for every section of this material.
    pub shear_coefficient: Option<f64>,
}

impl Material {
    /// G = E / 2(1 + ν).
    pub fn shear_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))
    }
}

/// Shear coefficient of a solid (χ = 0) or hollow circular section, eq. (2) of the paper
/// (Hutchinson / Cowper form), with χ = R_i / R_o.
pub fn shear_coefficient_circular(poisson_ratio: f64, chi: f64) -> f64 {
    let nu = poisson_ratio;
    let c = (1.0 + chi * chi).powi(2);
    6.0 * (1.0 + nu) * c / ((7.0 + 6.0 * nu) * c + (20.0 + 12.0 * nu) * chi * chi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solid_section_coefficient_is_the_cowper_value() {
        let k = shear_coefficient_circular(0.3, 0.0);
        assert!((k - 7.8 / 8.8).abs() < 1e-15);
    }

    #[test]
    fn thin_tube_tends_to_one_half() {
        // Cowper's thin-walled limit 2(1+ν)/(4+3ν).
        let k = shear_coefficient_circular(0.3, 1.0 - 1e-9);
        assert!((k - 2.6 / 4.9).abs() < 1e-6);
    }
}
