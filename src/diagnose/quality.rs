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
//! The H1s' coherence γ² is the other measure of a shape's quality: an H1 averaged over n
//! hits has a random relative error √((1 − γ²)/((n − 1)γ²)) (Bendat & Piersol, *Random
//! Data*, 2010, eq. 9.90). A mode's coherence here is the mean γ² over its half-power band in
//! each FRF averaged over two or more hits, weighted over the FRFs by the mode's |residue|²
//! (a node's low coherence is a small component's, which its measured uncertainty already
//! carries). Below [`COHERENCE_LIMIT`] (at three hits a random error of 24 %, beyond what a
//! first-order uncertainty describes) the shape doubts the verdict as a low MPC does.
//!
//! Measured on the exciter (hits A, B, C, five modes): MPC 0.98–1.00 at 30 dB, 0.85–0.91 at
//! 20 dB; the H1s' band coherence at their strongest FRFs 0.998–1.000 at 40 dB, 0.97–0.997
//! at 30 dB, 0.60–0.98 at 20 dB (a hit near a node: 0.88 at 30 dB, 0.41 at 20 dB).

use super::Shift;
use crate::campaign::CampaignResult;

/// The lowest modal phase collinearity of a shape the localisation trusts.
pub const MPC_LIMIT: f64 = 0.9;

/// The lowest residue-weighted band coherence γ² of a shape the localisation trusts.
pub const COHERENCE_LIMIT: f64 = 0.9;

/// Mode `i`'s (0-based) coherence in `m` (the module's doc); `None` where no FRF averaged two
/// or more hits.
fn coherence(m: &crate::campaign::CampaignModal, i: usize) -> Option<f64> {
    let e = m.estimate.modes.get(i)?;
    let f = &m.test.frequencies_hz;
    let half_hz =
        e.frequency_hz * e.damping_ratio + m.test.added_decay_rate / (2.0 * std::f64::consts::PI);
    let residues = e.residues();
    let (mut num, mut den) = (0.0, 0.0);
    for (k, g) in m.test.coherence.iter().enumerate() {
        let averaged = m
            .frf_points
            .get(k)
            .and_then(Option::as_ref)
            .map_or(0, |p| p.averages);
        let (Some(g), true) = (g, averaged >= 2) else {
            continue;
        };
        let n = g.len().min(f.len());
        let mut lines: Vec<usize> = (0..n)
            .filter(|&j| (f[j] - e.frequency_hz).abs() <= half_hz)
            .collect();
        if lines.len() < 3 {
            let c = f[..n].partition_point(|x| *x < e.frequency_hz);
            lines = (c.saturating_sub(1)..(c + 2).min(n)).collect();
        }
        if lines.is_empty() {
            continue;
        }
        let mean = lines.iter().map(|&j| g[j]).sum::<f64>() / lines.len() as f64;
        let w = residues.get(k).map_or(0.0, |r| r.norm_sqr());
        num += w * mean;
        den += w;
    }
    (den > 0.0).then(|| num / den)
}

/// Why the shapes of the shifts' modes (baseline `mode`, later `partner`) cannot support a
/// located change, if they cannot: one sentence part per doubtful shape (MPC, coherence).
pub(super) fn doubts(base: &CampaignResult, r: &CampaignResult, shifts: &[Shift]) -> Vec<String> {
    fn shapes(x: &CampaignResult) -> Option<&crate::campaign::MeasuredShapes> {
        x.modal.as_ref().and_then(|m| m.shapes.as_ref().ok())
    }
    let (Some(a), Some(b)) = (shapes(base), shapes(r)) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for s in shifts {
        for (which, x, set, k) in [
            ("baseline", base, a, s.mode),
            ("later test", r, b, s.partner),
        ] {
            let Some(m) = set.modes.get(k - 1) else {
                continue;
            };
            if m.mpc < MPC_LIMIT {
                out.push(format!(
                    "mode {k} of the {which} ({:.1} Hz) has MPC {:.2}",
                    m.frequency_hz, m.mpc
                ));
            }
            let g = x.modal.as_ref().and_then(|modal| coherence(modal, k - 1));
            if let Some(g) = g.filter(|g| *g < COHERENCE_LIMIT) {
                out.push(format!(
                    "mode {k} of the {which} ({:.1} Hz) has coherence {g:.2} over its half-power band",
                    m.frequency_hz
                ));
            }
        }
    }
    out
}
