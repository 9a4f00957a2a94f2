//! Which fitted poles are modes of the structure: the physical and statistical checks after
//! the joint fit.

use super::lsfd::ModeShapeEstimate;

/// A selected pole whose peak stands less than this far out of the local misfit of the
/// model is dropped ([`ModeShapeEstimate::peak_to_misfit`](super::lsfd::ModeShapeEstimate)).
pub const MIN_PEAK_TO_MISFIT: f64 = 5.0;

/// A selected pole whose shape over three or more FRFs has a modal phase collinearity below
/// this is dropped: a pole fitted to noise has residues of random phase, a structure's mode
/// (of a rotor at rest, lightly damped) residues in phase or opposite.
pub const MIN_MPC: f64 = 0.5;

/// A weaker pole this many lines or fewer from a mode that does not decay within the record
/// is taken for its leakage sidelobe.
pub const SIDELOBE_LINES: f64 = 5.0;

/// A pole whose damping ratio (the structure's, the response window's decay removed) is at
/// least this is not a mode of a structure: the selection's bound
/// ([`StabilityOptions::max_damping`](super::StabilityOptions)) applies to the stabilized
/// poles, and this one to the refined ones, which may have moved past it.
pub const MAX_DAMPING: f64 = 0.2;

/// The spacing of the frequency lines, Hz (0 for fewer than two).
pub(crate) fn line_spacing(frequencies_hz: &[f64]) -> f64 {
    match frequencies_hz {
        [a, b, ..] => b - a,
        _ => 0.0,
    }
}

/// Which fitted poles are modes of the structure. Dropped: poles that do not stand out of the
/// model's misfit ([`MIN_PEAK_TO_MISFIT`]); poles less damped than the response window made
/// every mode; poles whose own damping ratio (the window's decay removed) is
/// [`MAX_DAMPING`] or more; shapes of scattered phase over three or more FRFs ([`MIN_MPC`]); the skirt of
/// a stronger mode (a pole at least twice as damped whose half-power band, ±ζf, holds the
/// stronger one); and leakage sidelobes (a weaker pole within [`SIDELOBE_LINES`] lines of a
/// mode that does not decay within the record, σT < 3 with T = 1/Δf: measured FRFs of very
/// light modes, whose skirts a rational model cannot follow).
pub(crate) fn screen(shapes: &[ModeShapeEstimate], df_hz: f64, added_decay_rate: f64) -> Vec<bool> {
    let peak = |s: &ModeShapeEstimate| {
        let sigma = -s.pole.lambda().re;
        s.residues.iter().map(|r| r.norm()).fold(0.0, f64::max) / sigma
    };
    shapes
        .iter()
        .map(|s| {
            let (f, z, sigma) = (
                s.pole.frequency_hz,
                s.pole.damping_ratio,
                -s.pole.lambda().re,
            );
            let shadowed = shapes.iter().any(|o| {
                let fo = o.pole.frequency_hz;
                let stronger = peak(o) > peak(s);
                let skirt = z >= 2.0 * o.pole.damping_ratio && (fo - f).abs() <= z * f;
                let under_resolved = df_hz > 0.0 && -o.pole.lambda().re / df_hz < 3.0;
                let sidelobe = under_resolved && (fo - f).abs() <= SIDELOBE_LINES * df_hz;
                !std::ptr::eq(o, s) && stronger && (skirt || sidelobe)
            });
            let own = {
                let l = s.pole.lambda();
                let l = num_complex::Complex64::new(l.re + added_decay_rate, l.im);
                -l.re / l.norm().max(f64::MIN_POSITIVE)
            };
            s.peak_to_misfit >= MIN_PEAK_TO_MISFIT
                && sigma > added_decay_rate
                && own < MAX_DAMPING
                && (s.shape.len() < 3 || s.mpc >= MIN_MPC)
                && !shadowed
        })
        .collect()
}
