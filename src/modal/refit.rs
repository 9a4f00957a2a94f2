//! The modes fitted again once poles beside them are set aside.
//!
//! The screens of [`mod@super::set_aside`] run on the finished estimate: a pole they drop
//! (one the force does not excite, a stationary line) was in the maximum-likelihood
//! refinement and the LSFD fit with the modes, and where it sat within a mode's resonance it
//! shared that mode's peak. Noise at 20 dB can split one mode's peak into two poles, one of
//! which the excitation screen then calls unexcited; the mode kept was fitted beside its other
//! half and lands off its peak (216.36 Hz read as 215.64 Hz, 6.6 of its reported standard
//! uncertainties, beside a pole at 217.38 Hz set aside; `tests/uncertainties_match_the_scatter.rs`
//! at seed offset 4242). So where a dropped pole lay within [`NEAR_BANDWIDTHS`] half-power
//! bandwidths of a mode kept, the modes kept are refined and fitted again without it.

use super::estimate::{listed, resynthesis_warnings, ModalEstimate};
use super::lscf::{LscfError, Pole};
use super::lsfd::fit;
use super::refine_local::refine_local;
use super::test_frfs::TestFrfs;
use num_complex::Complex64;
use std::f64::consts::PI;

/// A dropped pole within this many half-power bandwidths (2ζf) of a mode kept shared its
/// resonance.
pub const NEAR_BANDWIDTHS: f64 = 3.0;

/// Whether a pole at `dropped_hz` shared the resonance of one of `e`'s modes.
pub fn shared_a_resonance(e: &ModalEstimate, dropped_hz: f64) -> bool {
    e.modes.iter().any(|m| {
        (m.frequency_hz - dropped_hz).abs()
            <= NEAR_BANDWIDTHS * 2.0 * m.damping_ratio * m.frequency_hz
    })
}

impl TestFrfs {
    /// Refines `e`'s modes and fits their residues again on the band `e` was fitted on, with
    /// no other pole beside them; frequencies, damping, shapes, MPC, MPD, the misfit and the
    /// resynthesis warnings follow (its other warnings stay), the spreads across orders stay the
    /// sweep's. Modes the refinement moves out of the band asked for or to ζ ≥
    /// [`MAX_DAMPING`] are dropped, as the estimate drops them.
    ///
    /// # Errors
    /// As [`refine`](super::refine::refine) and [`fit`].
    ///
    /// [`MAX_DAMPING`]: super::screen::MAX_DAMPING
    pub fn refit(&self, e: &mut ModalEstimate) -> Result<(), LscfError> {
        if e.modes.is_empty() {
            return Ok(());
        }
        let added = self.added_decay_rate;
        // The modes report the structure's poles (the window's decay removed); the FRFs hold
        // the window's.
        let poles: Vec<Pole> = e
            .modes
            .iter()
            .map(|m| {
                let w = 2.0 * PI * m.frequency_hz;
                let l = Complex64::new(
                    -m.damping_ratio * w - added,
                    w * (1.0 - m.damping_ratio * m.damping_ratio).max(0.0).sqrt(),
                );
                Pole {
                    frequency_hz: l.norm() / (2.0 * PI),
                    damping_ratio: -l.re / l.norm(),
                }
            })
            .collect();
        let refs: Vec<&[Complex64]> = self.frfs.iter().map(Vec::as_slice).collect();
        let (fit_lo, fit_hi) = e.fitted_band_hz;
        let f = &self.frequencies_hz;
        let poles = refine_local(f, &refs, &poles, fit_lo, fit_hi)?;
        let (shapes, left) = fit(f, &refs, &poles, fit_lo, fit_hi)?;
        let (lo, hi) = e.band_hz;
        let mut keep = Vec::with_capacity(shapes.len());
        for (m, s) in e.modes.iter_mut().zip(&shapes) {
            (m.frequency_hz, m.damping_ratio) = self.structures(s.pole);
            m.mpc = s.mpc;
            m.mpd_deg = s.mpd_deg;
            m.peak_to_misfit = s.peak_to_misfit;
            for (c, (z, r)) in m.shape.iter_mut().zip(s.shape.iter().zip(&s.residues)) {
                (c.re, c.im, c.residue_re, c.residue_im) = (z.re, z.im, r.re, r.im);
            }
            keep.push(listed(m.frequency_hz, m.damping_ratio, (lo, hi)));
        }
        let mut k = keep.iter();
        e.modes.retain(|_| *k.next().unwrap_or(&true));
        // Only the resynthesis warnings follow the new fit; the estimate's other warnings (the
        // merged poles' notes) stay.
        let before = resynthesis_warnings(&e.fit, lo, hi);
        e.fit = self.fit_errors(&left, lo, hi);
        let after = resynthesis_warnings(&e.fit, lo, hi);
        let doubtful = !after.is_empty();
        e.warnings.retain(|w| !before.contains(w));
        e.warnings.splice(0..0, after);
        for m in &mut e.modes {
            m.doubtful = doubtful;
        }
        e.misfit = left;
        Ok(())
    }
}
