//! What a response channel measures — shaft displacement (proximity probes), velocity
//! (velocity pickups) or acceleration (bearing accelerometers) — and its unit's factor to SI,
//! read from the unit the file states. A run-up's order phasors of a velocity or an
//! acceleration are (iΩ)ⁿ times the displacement's (n = 1, 2; the quasi-static form, which
//! leaves out the terms in dΩ/dt), so a model's displacement response must be differentiated
//! before it is set beside them: the peak of Ω²|W| is not the peak of |W|.

use serde::Serialize;

/// The physical quantity of a response channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// Displacement, m.
    Displacement,
    /// Velocity, m/s.
    Velocity,
    /// Acceleration, m/s².
    Acceleration,
}

impl Quantity {
    /// Time derivatives of displacement this quantity is (0, 1, 2).
    pub fn derivatives(self) -> u32 {
        match self {
            Quantity::Displacement => 0,
            Quantity::Velocity => 1,
            Quantity::Acceleration => 2,
        }
    }

    /// The quantity of a lowercase name (`displacement`, `velocity`, `acceleration`).
    pub fn from_name(name: &str) -> Option<Quantity> {
        match name.trim().to_ascii_lowercase().as_str() {
            "displacement" => Some(Quantity::Displacement),
            "velocity" => Some(Quantity::Velocity),
            "acceleration" => Some(Quantity::Acceleration),
            _ => None,
        }
    }

    /// The quantity a unit measures and the unit's factor to SI (m, m/s, m/s²): `m`, `mm`,
    /// `um`/`µm`, `nm`, `mil`, `in`; `m/s`, `mm/s`, `um/s`, `in/s`, `ips`; `m/s^2` (also
    /// `m/s2`, `m/s²`, `m s^-2`), `mm/s^2`, `in/s^2`, `g`. `None` for anything else (a volt,
    /// an empty unit): the caller must be told the quantity.
    pub fn from_unit(unit: &str) -> Option<(Quantity, f64)> {
        let u: String = unit
            .trim()
            .replace(['µ', 'μ'], "u")
            .replace('²', "^2")
            .replace(' ', "")
            .to_ascii_lowercase();
        let length = |s: &str| -> Option<f64> {
            Some(match s {
                "m" => 1.0,
                "mm" => 1e-3,
                "um" | "micron" | "microns" => 1e-6,
                "nm" => 1e-9,
                "mil" | "mils" => 25.4e-6,
                "in" | "inch" => 0.0254,
                _ => return None,
            })
        };
        if u == "g" || u == "gn" {
            return Some((Quantity::Acceleration, 9.80665));
        }
        if u == "ips" {
            return Some((Quantity::Velocity, 0.0254));
        }
        for (suffix, q) in [
            ("/s^2", Quantity::Acceleration),
            ("/s2", Quantity::Acceleration),
            ("s^-2", Quantity::Acceleration),
            ("/s", Quantity::Velocity),
            ("s^-1", Quantity::Velocity),
        ] {
            if let Some(l) = u.strip_suffix(suffix) {
                return length(l).map(|f| (q, f));
            }
        }
        length(&u).map(|f| (Quantity::Displacement, f))
    }
}

#[cfg(test)]
mod tests {
    use super::Quantity::{self, *};

    #[test]
    fn units_say_what_a_channel_measures_and_its_factor_to_si() {
        let cases = [
            ("m", Displacement, 1.0),
            ("µm", Displacement, 1e-6),
            ("mil", Displacement, 25.4e-6),
            ("mm/s", Velocity, 1e-3),
            ("in/s", Velocity, 0.0254),
            ("m/s^2", Acceleration, 1.0),
            ("m/s²", Acceleration, 1.0),
            ("m s^-2", Acceleration, 1.0),
            ("g", Acceleration, 9.80665),
        ];
        for (u, q, f) in cases {
            let (qq, ff) = Quantity::from_unit(u).unwrap_or_else(|| panic!("{u}"));
            assert_eq!(qq, q, "{u}");
            assert!((ff / f - 1.0).abs() < 1e-12, "{u}");
        }
        for u in ["", "V", "mV", "N", "counts"] {
            assert_eq!(Quantity::from_unit(u), None, "{u}");
        }
    }
}
