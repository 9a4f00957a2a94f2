//! The modal terms of a rotor model between a hit point and a response point: mass-normalised
//! mode shapes of the exact solver (and the rigid-body modes of a free rotor).

use super::hammer::ModalTerm;
use crate::model::{ExactSolver, ModelError, Rotor, RotorPoint, SearchLimit};
use crate::setting::Setting;

/// Mass, centre of mass and diametral inertia about it of the whole rotor (shaft, sleeves,
/// stations), for the rigid-body modes.
fn rigid_properties(rotor: &Rotor) -> (f64, f64, f64) {
    let mut parts: Vec<(f64, f64, f64, f64)> = Vec::new(); // (mass, x, own inertia about x, 0)
    let mut add_body = |start: f64, body: &crate::model::Body| {
        let mut x = start;
        for s in &body.sections {
            let m = rotor.material(s);
            let mass = m.density_kg_m3 * s.area_m2() * s.length_m;
            // A uniform segment: ρA L³/12 about its centre, plus ρI L.
            let own = mass * s.length_m * s.length_m / 12.0
                + m.density_kg_m3 * s.second_moment_m4() * s.length_m;
            parts.push((mass, x + 0.5 * s.length_m, own, 0.0));
            x += s.length_m;
        }
    };
    add_body(0.0, &rotor.shaft);
    for sl in &rotor.sleeves {
        add_body(sl.start_m, &sl.body);
    }
    for st in &rotor.stations {
        parts.push((st.mass_kg, st.position_m, st.diametral_inertia_kg_m2, 0.0));
    }
    let m: f64 = parts.iter().map(|p| p.0).sum();
    let xc = parts.iter().map(|p| p.0 * p.1).sum::<f64>() / m;
    let j = parts.iter().map(|p| p.2 + p.0 * (p.1 - xc).powi(2)).sum();
    (m, xc, j)
}

/// Modal terms between `hit` and `response` (points on the shaft or a sleeve):
/// the first `count` flexible modes, their frequencies replaced by `frequencies_hz` where
/// given (shapes kept), damping ratios from `damping` (one value for all, or one per mode), and
/// for a free rotor its two rigid-body modes.
///
/// # Errors
/// [`ModelError::BadSetting`] for a hit or response point off its body or damping ratios
/// outside (0, 1); [`ModelError::Numerical`] when a mode shape cannot be computed.
pub fn modal_terms(
    rotor: &Rotor,
    hit: &RotorPoint,
    response: &RotorPoint,
    count: usize,
    frequencies_hz: Option<&[f64]>,
    damping: &[f64],
) -> Result<Vec<ModalTerm>, ModelError> {
    for (name, p) in [(Setting::Hit, hit), (Setting::Response, response)] {
        if let Err(ModelError::BadSetting {
            expected, found, ..
        }) = rotor.locate(p)
        {
            return Err(ModelError::setting(name, "", expected, found));
        }
    }
    let (hit_m, response_m) = (rotor.snap(hit).x_m, rotor.snap(response).x_m);
    if damping.is_empty() || damping.iter().any(|z| !(*z > 0.0 && *z < 1.0)) {
        return Err(ModelError::setting(
            Setting::Damping,
            "",
            "damping ratios in (0, 1)",
            format!("{damping:?}"),
        ));
    }
    let n = frequencies_hz.map_or(count, |f| f.len());
    let solver = ExactSolver::new(rotor);
    let nf = solver.natural_frequencies(SearchLimit::Count {
        count: n,
        fmax_hz: None,
    })?;
    if nf.frequencies_hz.len() < n {
        return Err(ModelError::Numerical(format!(
            "the model has only {} modes below {:.0} Hz",
            nf.frequencies_hz.len(),
            nf.searched_to_hz
        )));
    }
    let mut out = Vec::new();
    for (k, &f_model) in nf.frequencies_hz.iter().enumerate().take(n) {
        let shape = solver.mode_shape(f_model, 600)?;
        let residue = deflection(&shape, hit, f_model)? * deflection(&shape, response, f_model)?
            / shape.modal_mass_kg;
        let f = frequencies_hz.map_or(f_model, |v| v[k]);
        let z = if damping.len() == 1 {
            damping[0]
        } else {
            *damping.get(k).ok_or_else(|| {
                ModelError::setting(
                    Setting::Damping,
                    "",
                    format!("one value or {n} values"),
                    format!("{} values", damping.len()),
                )
            })?
        };
        out.push(ModalTerm {
            frequency_hz: f,
            damping_ratio: z,
            residue_per_kg: residue,
        });
    }
    if nf.rigid_body_modes == 2
        && rotor
            .sleeves
            .iter()
            .all(|s| s.contact.iter().any(|z| z.k_w > 0.0))
    {
        let (m, xc, j) = rigid_properties(rotor);
        out.push(ModalTerm {
            frequency_hz: 0.0,
            damping_ratio: 0.0,
            residue_per_kg: 1.0 / m + (hit_m - xc) * (response_m - xc) / j,
        });
    }
    Ok(out)
}

/// W of `shape` at `p`. Both points were located on the rotor, so the shape has their bodies;
/// a shape without one is a solver fault, said as such rather than read as a node (0).
fn deflection(
    shape: &crate::model::ModeShape,
    p: &RotorPoint,
    f_model: f64,
) -> Result<f64, ModelError> {
    shape.deflection_at(p).ok_or_else(|| {
        ModelError::Numerical(format!(
            "the mode shape at {f_model:.3} Hz has no body `{}` for the point at {} m",
            p.sleeve_name().unwrap_or("shaft"),
            p.x_m
        ))
    })
}
