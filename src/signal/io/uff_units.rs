//! The units of a UFF dataset 58: records 9 (ordinate, or an FRF's numerator) and 10 (an
//! FRF's denominator) give the data type, the length and force exponents and a units label
//! (I10, 3I5, 2(1X, A20)); dataset 164 gives the file's unit system as factors that divide
//! its values into SI (length, force). A label rotormodal knows wins; without one, the
//! exponents and dataset 164 say it (UFF reference, datasets 58 and 164).

use super::units::{is_no_unit, to_si, ACCEPTED};
use crate::signal::error::SignalError;

/// One axis record (9 or 10) of a dataset 58.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct AxisUnits {
    /// Exponent of length in the data's unit (1 for an acceleration, 0 for a force).
    pub length_exp: i32,
    /// Exponent of force.
    pub force_exp: i32,
    /// The units label, empty where the record says `NONE` or nothing.
    pub label: String,
}

impl AxisUnits {
    /// Parses an axis record: the fixed columns where the line is long enough, else the
    /// fields by blanks (the label as the sixth).
    pub fn parse(line: &str) -> AxisUnits {
        let ints: Vec<i32> = line
            .split_whitespace()
            .take(4)
            .map(|t| t.parse().unwrap_or(0))
            .collect();
        let label = match line.get(47..) {
            Some(rest) if line.is_char_boundary(47) => rest.chars().take(20).collect::<String>(),
            _ => line.split_whitespace().nth(5).unwrap_or("").to_string(),
        };
        let label = label.trim().to_string();
        AxisUnits {
            length_exp: ints.get(1).copied().unwrap_or(0),
            force_exp: ints.get(2).copied().unwrap_or(0),
            label: if is_no_unit(&label) {
                String::new()
            } else {
                label
            },
        }
    }

    /// The factor to SI of this axis's values, and the SI unit where the label names one:
    /// from the label where it names a unit, else from the exponents and the file's unit
    /// system (`system`: length and force factors of dataset 164, 1 for SI).
    pub fn to_si(
        &self,
        system: (f64, f64),
        name: &str,
        line: usize,
    ) -> Result<(f64, Option<&'static str>), SignalError> {
        if self.label.is_empty() {
            let f = system.0.powi(-self.length_exp) * system.1.powi(-self.force_exp);
            return Ok((f, None));
        }
        match to_si(&self.label) {
            Some((f, si, _)) => Ok((f, Some(si))),
            None => Err(SignalError::line(
                name,
                line,
                format!("units label `{}`: expected {ACCEPTED}", self.label),
            )),
        }
    }
}

/// The length and force factors of a dataset 164 whose record 1 is `lines[h]` (record 2
/// holds length, force, temperature, temperature offset); (1, 1) where they are missing.
pub(super) fn system_factors(lines: &[&str], h: usize) -> (f64, f64) {
    let numbers: Vec<f64> = lines
        .get(h + 1)
        .map(|l| {
            l.split_whitespace()
                .filter_map(super::uff::fortran_number)
                .collect()
        })
        .unwrap_or_default();
    match numbers.as_slice() {
        [l, f, ..] if *l > 0.0 && *f > 0.0 && l.is_finite() && f.is_finite() => (*l, *f),
        _ => (1.0, 1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_records_give_their_exponents_and_label() {
        let a =
            AxisUnits::parse("        12    1    0    0 Response             g                   ");
        assert_eq!((a.length_exp, a.force_exp, a.label.as_str()), (1, 0, "g"));
        assert_eq!(
            a.to_si((1.0, 1.0), "f", 9).unwrap(),
            (9.806_65, Some("m/s^2"))
        );
        let none =
            AxisUnits::parse("        12    1    0    0 NONE                 NONE                ");
        assert_eq!(none.label, "");
        // A mm-N file: acceleration in mm/s² is divided by 1000 into m/s².
        assert_eq!(none.to_si((1000.0, 1.0), "f", 9).unwrap(), (1e-3, None));
        let odd =
            AxisUnits::parse("        12    1    0    0 Response             furlong/s^2         ");
        assert!(odd.to_si((1.0, 1.0), "f", 9).is_err());
    }
}
