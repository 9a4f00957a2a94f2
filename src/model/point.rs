//! Points on a rotor's bodies: where a test measures and where the model is evaluated.

use super::error::ModelError;
use super::rotor::Rotor;
use crate::setting::Setting;
use std::fmt;

/// The body a point lies on.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Carrier {
    /// The shaft (the beam the sleeves sit on).
    Shaft,
    /// The sleeve of this name (a `[[sleeves]]` entry), e.g. an armature one can hit.
    Sleeve(String),
}

/// A point on the shaft or on a sleeve, `x_m` from the shaft's left end in both cases (so a
/// point on a sleeve and the shaft point under it share one position).
#[derive(Debug, Clone, PartialEq)]
pub struct RotorPoint {
    /// The body.
    pub on: Carrier,
    /// Position, m from the shaft's left end.
    pub x_m: f64,
}

impl RotorPoint {
    /// A point on the shaft.
    pub fn shaft(x_m: f64) -> Self {
        RotorPoint {
            on: Carrier::Shaft,
            x_m,
        }
    }

    /// A point on the sleeve `name`.
    pub fn sleeve(name: impl Into<String>, x_m: f64) -> Self {
        RotorPoint {
            on: Carrier::Sleeve(name.into()),
            x_m,
        }
    }

    /// The sleeve's name, or `None` on the shaft.
    pub fn sleeve_name(&self) -> Option<&str> {
        match &self.on {
            Carrier::Shaft => None,
            Carrier::Sleeve(n) => Some(n),
        }
    }
}

impl serde::Serialize for RotorPoint {
    /// `{"body": "shaft" | sleeve name, "x_m": …}`.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("RotorPoint", 2)?;
        st.serialize_field("body", self.sleeve_name().unwrap_or("shaft"))?;
        st.serialize_field("x_m", &self.x_m)?;
        st.end()
    }
}

impl fmt::Display for RotorPoint {
    /// `1.570 m` on the shaft, `armature@1.570 m` on a sleeve.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.on {
            Carrier::Shaft => write!(f, "{:.3} m", self.x_m),
            Carrier::Sleeve(n) => write!(f, "{n}@{:.3} m", self.x_m),
        }
    }
}

/// A point written as text that is not `X` or `SLEEVE@X` (X in m).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "expected a position in m (`1.57`) or a sleeve and a position (`armature@1.57`), found `{0}`"
)]
pub struct RotorPointSyntax(pub String);

impl std::str::FromStr for RotorPoint {
    type Err = RotorPointSyntax;

    /// `1.57` (on the shaft) or `armature@1.57` (on the sleeve `armature`), m from the
    /// shaft's left end.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || RotorPointSyntax(s.to_string());
        let (on, x) = match s.split_once('@') {
            None => (Carrier::Shaft, s),
            Some((name, x)) if !name.trim().is_empty() => {
                (Carrier::Sleeve(name.trim().to_string()), x)
            }
            Some(_) => return Err(bad()),
        };
        let x_m: f64 = x.trim().parse().map_err(|_| bad())?;
        if !x_m.is_finite() {
            return Err(bad());
        }
        Ok(RotorPoint { on, x_m })
    }
}

/// The least distance past a body's end a point still counts as on it, m: the rounding of the
/// rotor file's unit conversion and of the sum of its sections (a point at the end in the
/// file's units, 3.14 m on a 3140 mm shaft, may come out 4e-16 m beyond the summed length).
pub const END_TOLERANCE_M: f64 = 1e-9;

/// The most a point is moved onto its body's end, m: half a millimetre, half the unit rotor
/// files state their lengths in (and sensors are placed to), so no point is moved further
/// than the files' own rounding, and one a millimetre beyond the end is refused.
pub const END_TOLERANCE_MAX_M: f64 = 0.5e-3;

/// How far past a body's end the position `x_m` may lie and still be on it: half a unit in
/// its last stated decimal (the shortest decimal that reads back as `x_m`, what the campaign
/// file, `--at` or Python gave: `3.14` is 3.14 ± 0.005 m, `3.1401` 3.1401 ± 0.00005 m),
/// between [`END_TOLERANCE_M`] and [`END_TOLERANCE_MAX_M`].
pub fn end_tolerance_m(x_m: f64) -> f64 {
    let written = format!("{x_m:e}");
    let (mantissa, exponent) = written.split_once('e').unwrap_or((&written, "0"));
    let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let half_digit = 0.5 * 10f64.powi(exponent - decimals);
    half_digit.clamp(END_TOLERANCE_M, END_TOLERANCE_MAX_M)
}

impl Rotor {
    /// `point` moved onto its body's nearer end when it lies within [`end_tolerance_m`]
    /// beyond it (else unchanged): what the solvers evaluate.
    pub fn snap(&self, point: &RotorPoint) -> RotorPoint {
        let (a, b) = match &point.on {
            Carrier::Shaft => (0.0, self.length_m()),
            Carrier::Sleeve(name) => match self.sleeves.iter().find(|s| &s.name == name) {
                Some(s) => (s.start_m, s.end_m()),
                None => return point.clone(),
            },
        };
        let x = point.x_m;
        let tolerance = end_tolerance_m(x);
        let x_m = if x < a && a - x <= tolerance {
            a
        } else if x > b && x - b <= tolerance {
            b
        } else {
            x
        };
        RotorPoint {
            on: point.on.clone(),
            x_m,
        }
    }

    /// Where `point` is (ends compared within [`end_tolerance_m`]): `None` on the shaft, or
    /// the index of its sleeve in [`Rotor::sleeves`].
    ///
    /// # Errors
    /// [`ModelError::BadSetting`] for a point off its body or on a sleeve the rotor does not
    /// have.
    pub fn locate(&self, point: &RotorPoint) -> Result<Option<usize>, ModelError> {
        let length = self.length_m();
        let x = self.snap(point).x_m;
        match &point.on {
            Carrier::Shaft if (0.0..=length).contains(&x) => Ok(None),
            Carrier::Shaft => Err(ModelError::setting(
                Setting::At,
                "",
                format!("positions on the shaft, 0 to {length:.4} m"),
                format!("{x} m"),
            )),
            Carrier::Sleeve(name) => {
                let Some(si) = self.sleeves.iter().position(|s| &s.name == name) else {
                    let names: Vec<&str> = self.sleeves.iter().map(|s| s.name.as_str()).collect();
                    return Err(ModelError::setting(
                        Setting::At,
                        "",
                        format!("a sleeve of the rotor ({})", names.join(", ")),
                        format!("\"{name}\""),
                    ));
                };
                let s = &self.sleeves[si];
                if (s.start_m..=s.end_m()).contains(&x) {
                    Ok(Some(si))
                } else {
                    Err(ModelError::setting(
                        Setting::At,
                        "",
                        format!(
                            "positions on the sleeve {name}, {:.4} to {:.4} m",
                            s.start_m,
                            s.end_m()
                        ),
                        format!("{x} m"),
                    ))
                }
            }
        }
    }
}
