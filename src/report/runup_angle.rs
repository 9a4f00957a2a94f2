//! How sure a run-up's angles are: with N pulses per revolution and none distinguished the
//! record's first pulse, θ = 0, may be any of the N marks, so a phase or a fitted unbalance
//! angle is known only to a multiple of 360°/N; an rpm signal gives no angle at all.

use crate::order::TachKind;

/// The multiple of degrees an angle measured against the tachometer is known to: 0 for one
/// pulse per revolution, 360/N for N pulses none of which is distinguished (the record's
/// first pulse, θ = 0, may be any of them), 360 for an rpm signal (angles relative to the
/// record's start, not to a mark on the shaft).
pub fn phase_ambiguity_deg(kind: TachKind, pulses_per_rev: usize) -> f64 {
    match kind {
        TachKind::Rpm => 360.0,
        TachKind::Pulses if pulses_per_rev > 1 => 360.0 / pulses_per_rev as f64,
        TachKind::Pulses => 0.0,
    }
}

/// A fitted angle with the others it cannot be told from (`ambiguity_deg` apart).
pub(super) fn angle_text(angle_deg: f64, ambiguity_deg: f64) -> String {
    let wrap = |a: f64| {
        let r = a.rem_euclid(360.0);
        if r > 180.0 {
            r - 360.0
        } else {
            r
        }
    };
    if ambiguity_deg >= 360.0 {
        format!("{angle_deg:.1} (arbitrary)")
    } else if (ambiguity_deg - 180.0).abs() < 1e-9 {
        format!("{angle_deg:.1} or {:.1}", wrap(angle_deg + 180.0))
    } else if ambiguity_deg > 0.0 {
        format!("{angle_deg:.1} + k·{ambiguity_deg:.0}")
    } else {
        format!("{angle_deg:.1}")
    }
}

/// The sentence beside the fitted angles: why they are known only to a multiple.
pub(super) fn angle_caveat(ambiguity_deg: f64) -> String {
    if ambiguity_deg >= 360.0 {
        "; the angle is arbitrary: with no once-per-revolution mark the phases are relative to the record's start, not to a mark on the shaft".into()
    } else if ambiguity_deg > 0.0 {
        format!(
            "; the angle is known only to a multiple of {ambiguity_deg:.0}°: with {} pulses per revolution and none distinguished, the record's first pulse may be any of them, so the heavy spot may be at any of the angles given",
            (360.0 / ambiguity_deg).round()
        )
    } else {
        String::new()
    }
}
