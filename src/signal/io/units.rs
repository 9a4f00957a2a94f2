//! The units a recording's channels may state, and their conversion to SI on reading: every
//! consumer (H1, mass-normalised shapes, a campaign combining files) sees N, m/s², m/s, m or V,
//! whatever the file said (kN, lbf, g, mm/s², in/s, mV, …). Factors: exact by definition
//! (standard gravity 9.806 65 m/s², 1 in = 0.0254 m, 1 lbf = 4.448 221 615 260 5 N; NIST SP 811,
//! appendix B).

use crate::signal::error::SignalError;
use crate::signal::recording::{Channel, Role};

/// What a channel's unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Quantity {
    Force,
    Acceleration,
    Velocity,
    Displacement,
    Voltage,
}

impl Quantity {
    fn si(self) -> &'static str {
        match self {
            Quantity::Force => "N",
            Quantity::Acceleration => "m/s^2",
            Quantity::Velocity => "m/s",
            Quantity::Displacement => "m",
            Quantity::Voltage => "V",
        }
    }

    pub(crate) fn word(self) -> &'static str {
        match self {
            Quantity::Force => "a force",
            Quantity::Acceleration => "an acceleration",
            Quantity::Velocity => "a velocity",
            Quantity::Displacement => "a displacement",
            Quantity::Voltage => "a voltage",
        }
    }
}

const G: f64 = 9.806_65;
const INCH: f64 = 0.0254;
const FOOT: f64 = 0.3048;
const LBF: f64 = 4.448_221_615_260_5;

/// (symbol as normalised by [`normal`], factor to SI, quantity).
const TABLE: &[(&str, f64, Quantity)] = &[
    ("n", 1.0, Quantity::Force),
    ("kn", 1e3, Quantity::Force),
    ("mn", 1e-3, Quantity::Force),
    ("lbf", LBF, Quantity::Force),
    ("lb", LBF, Quantity::Force),
    ("kgf", G, Quantity::Force),
    ("m/s^2", 1.0, Quantity::Acceleration),
    ("mm/s^2", 1e-3, Quantity::Acceleration),
    ("cm/s^2", 1e-2, Quantity::Acceleration),
    ("ft/s^2", FOOT, Quantity::Acceleration),
    ("in/s^2", INCH, Quantity::Acceleration),
    ("g", G, Quantity::Acceleration),
    ("gn", G, Quantity::Acceleration),
    ("mg", 1e-3 * G, Quantity::Acceleration),
    ("m/s", 1.0, Quantity::Velocity),
    ("mm/s", 1e-3, Quantity::Velocity),
    ("cm/s", 1e-2, Quantity::Velocity),
    ("in/s", INCH, Quantity::Velocity),
    ("ips", INCH, Quantity::Velocity),
    ("ft/s", FOOT, Quantity::Velocity),
    ("m", 1.0, Quantity::Displacement),
    ("cm", 1e-2, Quantity::Displacement),
    ("mm", 1e-3, Quantity::Displacement),
    ("um", 1e-6, Quantity::Displacement),
    ("nm", 1e-9, Quantity::Displacement),
    ("in", INCH, Quantity::Displacement),
    ("mil", 1e-3 * INCH, Quantity::Displacement),
    ("mils", 1e-3 * INCH, Quantity::Displacement),
    ("ft", FOOT, Quantity::Displacement),
    ("v", 1.0, Quantity::Voltage),
    ("mv", 1e-3, Quantity::Voltage),
];

/// The units accepted, as a message lists them.
pub(crate) const ACCEPTED: &str = "N, kN, mN, lbf, kgf (force); m/s^2, mm/s^2, cm/s^2, ft/s^2, in/s^2, g, mg (acceleration); m/s, mm/s, cm/s, in/s, ft/s (velocity); m, cm, mm, um, nm, in, mil, ft (displacement); V, mV (a sensor's voltage); or none";

/// A unit as the table spells it: lower case, no blanks, brackets or quotes, `µ` as `u`,
/// squares written `^2` (`m/s²`, `m/s2`, `m/s/s`, `m s^-2`, `m·s⁻²` alike).
fn normal(unit: &str) -> String {
    let u: String = unit
        .trim()
        .trim_matches(['"', '[', ']', '(', ')'])
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_lowercase()
        .replace(['µ', 'μ'], "u")
        .replace(['·', '*'], "")
        .replace("sec", "s")
        .replace("⁻²", "^-2")
        .replace('²', "^2");
    let u = u.replace("/s/s", "/s^2").replace("^-2", "^2");
    let u = match u.strip_suffix("s^2").or_else(|| u.strip_suffix("s2")) {
        Some(head) if !head.ends_with('/') && !head.is_empty() && !head.ends_with('^') => {
            format!("{}/s^2", head.trim_end_matches('/'))
        }
        Some(head) => format!("{head}s^2"),
        None => u.clone(),
    };
    match u.strip_suffix("s^-1").or_else(|| u.strip_suffix("s-1")) {
        Some(head) => format!("{head}/s"),
        None => u,
    }
}

/// A unit that states none (`-`, `NONE` as UFF writes it, `EU` unset).
pub(crate) fn is_no_unit(unit: &str) -> bool {
    matches!(normal(unit).as_str(), "" | "-" | "none" | "n/a" | "na")
}

/// The SI unit, factor and quantity of `unit`; `None` for a unit not in the table.
pub(crate) fn to_si(unit: &str) -> Option<(f64, &'static str, Quantity)> {
    let n = normal(unit);
    TABLE
        .iter()
        .find(|(s, _, _)| *s == n)
        .map(|&(_, f, q)| (f, q.si(), q))
}

/// Each force and response channel's samples (and full scale) in SI, its unit renamed, with
/// a note per converted channel (returned: which were); a channel whose unit is not its
/// role's quantity (a force stated in g) is kept as it is, with a note. A used channel whose unit is not in the table is refused: its numbers
/// could be in any scale, and the FRFs and shapes from it with them.
pub(crate) fn channels_to_si(
    channels: &mut [Channel],
    source: &str,
    notes: &mut Vec<String>,
) -> Result<Vec<bool>, SignalError> {
    let mut converted = vec![false; channels.len()];
    for (c, done) in channels
        .iter_mut()
        .zip(converted.iter_mut())
        .filter(|(c, _)| c.role != Role::Ignored)
    {
        if is_no_unit(&c.unit) {
            c.unit.clear();
            continue;
        }
        let Some((factor, si, q)) = to_si(&c.unit) else {
            return Err(SignalError::channel(
                source,
                &c.name,
                format!(
                    "unit `{}` is not one rotormodal reads; expected {ACCEPTED} (a name's brackets hold its unit: rename a column like `acc (top)` to `acc top`)",
                    c.unit
                ),
            ));
        };
        let role = if c.role == Role::Force {
            "force"
        } else {
            "response"
        };
        let fits = match c.role {
            Role::Force => matches!(q, Quantity::Force | Quantity::Voltage),
            _ => q != Quantity::Force,
        };
        if !fits {
            // A unit at odds with the channel's role is more likely a mislabel than a
            // measurement: its numbers are kept as they are, and the FRFs are not SI.
            notes.push(format!(
                "the {role} channel `{}` is stated in {}, {}: its numbers are taken as they are, not converted (check the channel's unit or its role)",
                c.name,
                c.unit,
                q.word()
            ));
            continue;
        }
        if factor != 1.0 {
            c.samples.iter_mut().for_each(|x| *x *= factor);
            if let Some(fs) = c.full_scale.as_mut() {
                *fs *= factor;
            }
            notes.push(format!(
                "channel `{}` is in {}: read as {si} (× {factor})",
                c.name, c.unit
            ));
            *done = true;
        }
        c.unit = si.to_string();
    }
    Ok(converted)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every spelling of one unit names the same entry; the factors are the definitions'.
    #[test]
    fn spellings_of_a_unit_convert_alike() {
        for u in [
            "m/s^2",
            "m/s²",
            "m/s2",
            "m/s/s",
            "m s^-2",
            "[m/s^2]",
            "M/S^2",
            "m·s⁻²",
        ] {
            assert_eq!(to_si(u).map(|t| t.1), Some("m/s^2"), "{u}");
        }
        assert_eq!(to_si("g").map(|t| t.0), Some(9.806_65));
        assert_eq!(to_si("kN").map(|t| (t.0, t.1)), Some((1e3, "N")));
        assert_eq!(to_si("µm").map(|t| t.0), Some(1e-6));
        assert_eq!(to_si("in/s").map(|t| t.2), Some(Quantity::Velocity));
        assert_eq!(to_si("mm/s").map(|t| t.2), Some(Quantity::Velocity));
        assert_eq!(to_si("Pa"), None);
        assert_eq!(to_si("Point 3"), None);
        assert!(is_no_unit("NONE") && is_no_unit("") && is_no_unit(" - "));
    }
}
