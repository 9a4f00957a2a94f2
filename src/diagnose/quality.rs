//! Whether the recordings can support a located change: the data-quality gate of the
//! localisation.
//!
//! The localisation compares real unit shapes (`identify::unit_real`): the measured complex
//! shape projected on its principal direction. A free-free rotor's modes are real normal
//! modes to within their light damping, so a modal phase collinearity (MPC, 1 for a real
//! shape) well below 1 says that the shape's phase is mostly noise or the estimate is not of
//! one mode; its real projection then varies between tests by more than its component
//! uncertainties describe (they are linearised about a collinear shape). Below
//! [`MPC_LIMIT`] in either campaign, for any mode the localisation uses, no zone is called
//! changed and the verdict says why ("cannot tell"): a located zone from such shapes would be
//! reported at a confidence the recordings do not have.
//!
//! Measured on the exciter (hits A, B, C, five modes): MPC 0.98–1.00 at 30 dB, 0.85–0.91 at
//! 20 dB.

use super::Shift;
use crate::campaign::CampaignResult;

/// The lowest modal phase collinearity of a shape the localisation trusts.
pub const MPC_LIMIT: f64 = 0.9;

/// Why the shapes of the shifts' modes (baseline `mode`, later `partner`) cannot support a
/// located change, if they cannot: one sentence part per doubtful shape.
pub(super) fn doubts(base: &CampaignResult, r: &CampaignResult, shifts: &[Shift]) -> Vec<String> {
    fn shapes(x: &CampaignResult) -> Option<&crate::campaign::MeasuredShapes> {
        x.modal.as_ref().and_then(|m| m.shapes.as_ref().ok())
    }
    let (Some(a), Some(b)) = (shapes(base), shapes(r)) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for s in shifts {
        for (which, set, k) in [("baseline", a, s.mode), ("later test", b, s.partner)] {
            if let Some(m) = set.modes.get(k - 1) {
                if m.mpc < MPC_LIMIT {
                    out.push(format!(
                        "mode {k} of the {which} ({:.1} Hz) has MPC {:.2}",
                        m.frequency_hz, m.mpc
                    ));
                }
            }
        }
    }
    out
}
