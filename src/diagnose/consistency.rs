//! Whether two campaigns are of one rotor: their geometry compared (not their names), since a
//! later test of another rotor compared as if it were the baseline gives confident nonsense.

use crate::model::{ModelError, Rotor, RotorSpec};

/// Relative difference beyond which a length or a volume is another rotor's.
pub const GEOMETRY_TOLERANCE: f64 = 0.005;

/// Volume of a body's sections, m³.
fn volume(sections: &[crate::model::Section]) -> f64 {
    sections
        .iter()
        .map(|s| {
            std::f64::consts::FRAC_PI_4
                * (s.outer_diameter_m.powi(2) - s.inner_diameter_m.powi(2))
                * s.length_m
        })
        .sum()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

/// Why `later` is not `baseline`'s rotor (shaft length, shaft volume, sleeves and their
/// volumes, stations compared within [`GEOMETRY_TOLERANCE`]), or `None` where it is.
///
/// # Errors
/// [`ModelError`] where either rotor cannot be built.
pub fn different_rotor(
    baseline: &RotorSpec,
    later: &RotorSpec,
) -> Result<Option<String>, ModelError> {
    let (a, b): (Rotor, Rotor) = (baseline.build()?, later.build()?);
    if rel(a.length_m(), b.length_m()) > GEOMETRY_TOLERANCE {
        return Ok(Some(format!(
            "its shaft is {:.4} m long, the baseline's {:.4} m",
            b.length_m(),
            a.length_m()
        )));
    }
    let (va, vb) = (volume(&a.shaft().sections), volume(&b.shaft().sections));
    if rel(va, vb) > GEOMETRY_TOLERANCE {
        return Ok(Some(format!(
            "its shaft's volume is {:.5} m³, the baseline's {va:.5} m³",
            vb
        )));
    }
    if a.sleeves().len() != b.sleeves().len() || a.stations().len() != b.stations().len() {
        return Ok(Some(format!(
            "it has {} sleeve(s) and {} station(s), the baseline {} and {}",
            b.sleeves().len(),
            b.stations().len(),
            a.sleeves().len(),
            a.stations().len()
        )));
    }
    for (sa, sb) in a.sleeves().iter().zip(b.sleeves()) {
        let (x, y) = (volume(&sa.body.sections), volume(&sb.body.sections));
        if rel(x, y) > GEOMETRY_TOLERANCE {
            return Ok(Some(format!(
                "its sleeve {} has a volume of {y:.5} m³, the baseline's {} {x:.5} m³",
                sb.name, sa.name
            )));
        }
    }
    Ok(None)
}

/// Each campaign's shape points that the other lacks (by name and position), and the count
/// shared; `None` where either measured no shapes.
fn unshared(
    base: &crate::campaign::CampaignResult,
    r: &crate::campaign::CampaignResult,
) -> Option<(Vec<String>, Vec<String>, usize)> {
    let a = base.modal.as_ref()?.shapes.as_ref().ok()?;
    let b = r.modal.as_ref()?.shapes.as_ref().ok()?;
    let missing =
        |p: &crate::campaign::MeasuredShapes, q: &crate::campaign::MeasuredShapes| -> Vec<String> {
            p.points
                .iter()
                .zip(&p.locations)
                .filter(|(n, x)| {
                    !q.points
                        .iter()
                        .zip(&q.locations)
                        .any(|(m, y)| m == *n && y == *x)
                })
                .map(|(n, _)| n.clone())
                .collect()
        };
    let (ma, mb) = (missing(a, b), missing(b, a));
    let shared = a.points.len() - ma.len();
    Some((ma, mb, shared))
}

/// Where the shapes were compared at some of the points only: which each campaign has that
/// the other lacks (a point renamed or moved), if any.
pub(super) fn shapes_partly_shared(
    base: &crate::campaign::CampaignResult,
    r: &crate::campaign::CampaignResult,
) -> Option<String> {
    let (ma, mb, shared) = unshared(base, r)?;
    (shared >= 2 && !(ma.is_empty() && mb.is_empty())).then(|| {
        let none = || "none".to_string();
        format!(
            "the shapes were compared at the {shared} point(s) both campaigns have by name and position only; not shared: the baseline's {}, this one's {}",
            if ma.is_empty() { none() } else { ma.join(", ") },
            if mb.is_empty() { none() } else { mb.join(", ") }
        )
    })
}

/// Why the shapes of two campaigns that both measured some cannot be compared, if so.
pub(super) fn shapes_unused(
    base: &crate::campaign::CampaignResult,
    r: &crate::campaign::CampaignResult,
) -> Option<String> {
    let (_, _, shared) = unshared(base, r)?;
    let a = base.modal.as_ref()?.shapes.as_ref().ok()?;
    let b = r.modal.as_ref()?.shapes.as_ref().ok()?;
    (shared < 2).then(|| {
        format!(
            "the shapes were not used: the campaigns share {shared} point(s) by name and position (the baseline's {}; this one's {}), two are needed",
            a.points.join(", "),
            b.points.join(", ")
        )
    })
}
/// The sleeve `--locate` names is one of the baseline rotor's (checked before the later
/// campaigns run): else the path, the sleeves the rotor has and the nearest name.
pub(super) fn check_sleeve(
    base: &crate::campaign::CampaignResult,
    baseline: &std::path::Path,
    o: &super::DiagnoseOptions,
) -> Result<(), crate::campaign::CampaignError> {
    let Some((sleeve, _, _)) = &o.locate else {
        return Ok(());
    };
    let names: Vec<&str> = base.rotor.sleeves.iter().map(|s| s.name.as_str()).collect();
    if names.contains(&sleeve.as_str()) {
        return Ok(());
    }
    Err(crate::campaign::CampaignError::NoSuchSleeve {
        path: baseline.display().to_string(),
        sleeve: sleeve.clone(),
        sleeves: names.iter().map(|n| n.to_string()).collect(),
        suggestion: crate::model::suggest(sleeve, &names),
    })
}
