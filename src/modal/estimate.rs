//! The estimator on a test: poles by LSCF in sub-bands, stabilized and selected, refined by
//! maximum likelihood, residues and shapes by LSFD, screened, and a second sweep over what the
//! model leaves for modes hidden beside stronger ones.

use super::bands::sub_band_modes;
use super::lscf::LscfError;
use super::lsfd::{fit, ModeShapeEstimate};
use super::refine_local::refine_local;
use super::screen::{evidence, line_spacing, screen, MIN_PEAK_TO_MISFIT};
use super::stabilization::{SelectedMode, StabilityOptions, StablePole};
use super::test_frfs::TestFrfs;
use crate::progress::{watch, Counter, Progress};
use num_complex::Complex64;

/// Highest order of the second sweep, over the misfit.
const SECOND_SWEEP_MAX_ORDER: usize = 40;

/// The band fitted extends past each edge of the band asked for by this fraction of the
/// edge's frequency (and at least [`EDGE_MARGIN_LINES`] lines), where the FRFs have lines: a
/// mode is kept only where its resonance f (1 ± 2ζ) lies inside the band fitted
/// (`inside_band`), so a mode just inside an asked edge with ζ up to 5 % is fitted with
/// its whole resonance, and its skirt is not left to residual terms and spurious poles.
pub const EDGE_MARGIN: f64 = 0.1;

/// At least this many lines of margin past an asked edge.
pub const EDGE_MARGIN_LINES: f64 = 20.0;

/// An FRF resynthesised from the modes with an error over the band above this, %, gets a
/// warning naming the band, and the band's modes are flagged: its residual is not noise.
pub const RESYNTHESIS_WARNING_PCT: f64 = 20.0;

/// One component of an estimated mode shape.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShapeComponent {
    /// The recording as given.
    pub recording: String,
    /// Its response channel.
    pub channel: String,
    /// Real part of the normalised shape.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
    /// Real part of the residue as fitted, in the FRF's unit × rad/s (the scale the
    /// normalised shape drops, for modal scaling at a driving point: [`super::scaling`]).
    pub residue_re: f64,
    /// Its imaginary part.
    pub residue_im: f64,
}

/// A mode estimated from the whole test.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EstimatedMode {
    /// Natural frequency, Hz: the cluster's median refined by maximum likelihood over all FRFs.
    pub frequency_hz: f64,
    /// Damping ratio (refined likewise; the response window's added decay removed).
    pub damping_ratio: f64,
    /// Spread of the frequency across orders (standard deviation), Hz.
    pub frequency_spread_hz: f64,
    /// Spread of the damping ratio across orders.
    pub damping_spread: f64,
    /// Orders in which it is stable.
    pub orders: usize,
    /// Modal phase collinearity of its shape.
    pub mpc: f64,
    /// Mean phase deviation of its shape, degrees (0 for a normal mode).
    pub mpd_deg: f64,
    /// How far its peak stands out of what the model leaves unexplained around it
    /// ([`ModeShapeEstimate::peak_to_misfit`]).
    pub peak_to_misfit: f64,
    /// The shape over the test's FRFs: largest component 1, its phase 0.
    pub shape: Vec<ShapeComponent>,
    /// Set where the modal model does not resynthesise the band's FRFs
    /// ([`RESYNTHESIS_WARNING_PCT`]): the mode may be wrong.
    pub doubtful: bool,
}

/// The estimator's result for a test.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModalEstimate {
    /// The band asked for (its modes are these), Hz.
    pub band_hz: (f64, f64),
    /// The band fitted, Hz: the one asked for widened by [`EDGE_MARGIN`] where the FRFs
    /// have lines.
    pub fitted_band_hz: (f64, f64),
    /// What the user must be told: a band whose resynthesis error exceeds
    /// [`RESYNTHESIS_WARNING_PCT`].
    pub warnings: Vec<String>,
    /// The selected modes, ascending.
    pub modes: Vec<EstimatedMode>,
    /// Every pole of every order, for a stabilization diagram or one's own selection.
    pub diagram: Vec<StablePole>,
    /// Fitted on free-decay spectra (no force): shape components compare only within one
    /// recording.
    pub response_only: bool,
    /// How well the modal model resynthesises each FRF over the band.
    pub fit: Vec<FrfFit>,
    /// What the model leaves of each FRF (measured − resynthesised on the band's lines, 0
    /// elsewhere): the resynthesised FRF is the measured one less this.
    #[serde(skip)]
    pub misfit: Vec<Vec<Complex64>>,
    /// The poles set aside from `modes`: stationary lines, poles the force does not excite,
    /// suspension modes ([`mod@super::set_aside`]; empty until it runs).
    pub set_aside: super::set_aside::SetAside,
}

/// The fit of the modal model to one FRF.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrfFit {
    /// The recording as given.
    pub recording: String,
    /// Its response channel.
    pub channel: String,
    /// ‖H − Ĥ‖ / ‖H‖ over the band's lines, %.
    pub error_pct: f64,
}

/// The sweeps' diagram, the modes kept, their shapes and the final misfit of each FRF.
type Swept = (
    Vec<StablePole>,
    Vec<SelectedMode>,
    Vec<ModeShapeEstimate>,
    Vec<Vec<Complex64>>,
);

/// Whether a selected pole's resonance, f (1 ± 2ζ) (twice its half-power bandwidth), lies
/// inside the fitted band [lo, hi]: one whose resonance runs past an edge cannot be told from
/// the residual terms that stand for the modes outside (the denominator of a poly-reference
/// fit, with references × order poles, otherwise puts well-damped poles on the edge's
/// curvature that pass every other test).
fn inside_band(p: super::lscf::Pole, lo: f64, hi: f64) -> bool {
    let (f, z) = (p.frequency_hz, p.damping_ratio);
    f * (1.0 - 2.0 * z) >= lo && f * (1.0 + 2.0 * z) <= hi
}

impl EstimatedMode {
    /// The structure's pole −ζω_n + iω_n√(1 − ζ²), rad/s (the response window's decay
    /// removed, as the frequency and damping ratio are).
    pub fn lambda(&self) -> Complex64 {
        let wn = 2.0 * std::f64::consts::PI * self.frequency_hz;
        let z = self.damping_ratio;
        Complex64::new(-z * wn, wn * (1.0 - z * z).max(0.0).sqrt())
    }

    /// The fitted residues over the test's FRFs, in their order.
    pub fn residues(&self) -> Vec<Complex64> {
        self.shape
            .iter()
            .map(|c| Complex64::new(c.residue_re, c.residue_im))
            .collect()
    }
}

impl ModalEstimate {
    /// Keeps the `count` modes that stand out most ([`EstimatedMode::peak_to_misfit`]), in
    /// ascending frequency.
    pub fn keep_strongest(&mut self, count: usize) {
        if self.modes.len() <= count {
            return;
        }
        let mut by: Vec<usize> = (0..self.modes.len()).collect();
        by.sort_by(|&a, &b| {
            self.modes[b]
                .peak_to_misfit
                .total_cmp(&self.modes[a].peak_to_misfit)
        });
        let mut keep: Vec<usize> = by.into_iter().take(count).collect();
        keep.sort_unstable();
        let modes = std::mem::take(&mut self.modes);
        self.modes = modes
            .into_iter()
            .enumerate()
            .filter(|(i, _)| keep.binary_search(i).is_ok())
            .map(|(_, m)| m)
            .collect();
    }
}

impl TestFrfs {
    /// Refines `selected` by maximum likelihood, fits their residues, drops the poles that are
    /// not modes ([`screen`]) and fits the rest again.
    /// Returns the modes kept, their shapes and what the model leaves of each FRF.
    #[allow(clippy::type_complexity)]
    fn fit_and_screen(
        &self,
        refs: &[&[Complex64]],
        mut selected: Vec<SelectedMode>,
        lo: f64,
        hi: f64,
    ) -> Result<
        (
            Vec<SelectedMode>,
            Vec<ModeShapeEstimate>,
            Vec<Vec<Complex64>>,
        ),
        LscfError,
    > {
        let f = &self.frequencies_hz;
        for _ in 0..2 {
            let clustered: Vec<_> = selected.iter().map(|m| m.pole).collect();
            let poles = refine_local(f, refs, &clustered, lo, hi)?;
            let (shapes, left) = fit(f, refs, &poles, lo, hi)?;
            let warranted = evidence(f, refs, &poles, (lo, hi), &left, self.added_decay_rate)?;
            let keep: Vec<bool> = screen(&shapes, line_spacing(f), self.added_decay_rate)
                .into_iter()
                .zip(&shapes)
                .zip(warranted)
                .map(|((k, s), w)| k && w && inside_band(s.pole, lo, hi))
                .collect();
            if keep.iter().all(|k| *k) {
                return Ok((selected, shapes, left));
            }
            selected = selected
                .into_iter()
                .zip(&keep)
                .filter_map(|(m, k)| k.then_some(m))
                .collect();
        }
        let clustered: Vec<_> = selected.iter().map(|m| m.pole).collect();
        let poles = refine_local(f, refs, &clustered, lo, hi)?;
        let (shapes, left) = fit(f, refs, &poles, lo, hi)?;
        Ok((selected, shapes, left))
    }

    /// The relative misfit of each FRF over [lo, hi], %.
    pub(super) fn fit_errors(&self, misfit: &[Vec<Complex64>], lo: f64, hi: f64) -> Vec<FrfFit> {
        let band: Vec<usize> = (0..self.frequencies_hz.len())
            .filter(|&k| self.frequencies_hz[k] >= lo && self.frequencies_hz[k] <= hi)
            .collect();
        self.frfs
            .iter()
            .zip(misfit)
            .zip(&self.labels)
            .map(|((h, m), (recording, channel))| {
                let e: f64 = band.iter().map(|&k| m[k].norm_sqr()).sum();
                let d: f64 = band.iter().map(|&k| h[k].norm_sqr()).sum();
                FrfFit {
                    recording: recording.clone(),
                    channel: channel.clone(),
                    error_pct: 100.0 * (e / d.max(f64::MIN_POSITIVE)).sqrt(),
                }
            })
            .collect()
    }

    /// The sub-band sweeps, the joint fit and screening, then one more sweep over what the
    /// model leaves: a weak mode beside a strong one (1 % apart, a fifth of its residue) hides
    /// in its skirt, and in the misfit stands alone; its new modes are fitted with the others
    /// and screened alike. The diagram holds the poles of both sweeps.
    #[allow(clippy::type_complexity)]
    fn sweep_fit_and_sweep_again(
        &self,
        refs: &[&[Complex64]],
        asked: (f64, f64),
        (lo, hi): (f64, f64),
        o: &StabilityOptions,
        progress: &mut dyn Progress,
    ) -> Result<Swept, LscfError> {
        let f = &self.frequencies_hz;
        let o = &StabilityOptions {
            line_spacing_hz: line_spacing(f),
            ..o.clone()
        };
        progress.stage("modal estimation: poles over the model orders");
        let (mut diagram, mut selected) = self.sweep(refs, asked, (lo, hi), o, progress)?;
        selected.retain(|m| inside_band(m.pole, lo, hi));
        progress.stage("modal estimation: refining the modes and fitting their shapes");
        let (kept, shapes, left) = self.fit_and_screen(refs, selected, lo, hi)?;
        let rest: Vec<&[Complex64]> = left.iter().map(|h| h.as_slice()).collect();
        // What is left holds few modes: orders to 40 suffice.
        let mut second = o.clone();
        second.orders.retain(|n| *n <= SECOND_SWEEP_MAX_ORDER);
        progress.stage("modal estimation: poles of what the modes leave");
        let (extra_diagram, mut extra) = self.sweep(&rest, asked, (lo, hi), &second, progress)?;
        extra.retain(|m| inside_band(m.pole, lo, hi));
        let mut new: Vec<SelectedMode> = extra
            .into_iter()
            .filter(|m| {
                kept.iter().all(|k| {
                    (k.pole.frequency_hz - m.pole.frequency_hz).abs()
                        > 2.0 * o.cluster_gap_hz(&k.pole, &m.pole)
                })
            })
            .collect();
        // Only candidates that stand out in a fit with the modes kept (poles as the sweep
        // gave them; half the final screen's margin) go on to the refined joint fit: on
        // noise-free data the misfit is rounding, and its stable poles are many.
        if !new.is_empty() {
            let mut poles: Vec<_> = kept.iter().map(|m| m.pole).collect();
            poles.extend(new.iter().map(|m| m.pole));
            let (joint, _) = fit(f, refs, &poles, lo, hi)?;
            let standing: Vec<bool> = joint[kept.len()..]
                .iter()
                .map(|s| s.peak_to_misfit >= 0.5 * MIN_PEAK_TO_MISFIT)
                .collect();
            new = new
                .into_iter()
                .zip(standing)
                .filter_map(|(m, k)| k.then_some(m))
                .collect();
        }
        if new.is_empty() {
            return Ok((diagram, kept, shapes, left));
        }
        diagram.extend(extra_diagram);
        let mut selected = kept;
        selected.extend(new);
        selected.sort_by(|a, b| a.pole.frequency_hz.total_cmp(&b.pole.frequency_hz));
        progress.stage("modal estimation: refining the modes found again");
        let (kept, shapes, left) = self.fit_and_screen(refs, selected, lo, hi)?;
        Ok((diagram, kept, shapes, left))
    }

    /// The structure's frequency, Hz, and damping ratio of the fitted pole `p`: the window's
    /// decay is in the data (and so in the poles LSFD fits with); the modes report the
    /// structure's, σ = ζω_n less the added rate.
    pub(super) fn structures(&self, p: super::lscf::Pole) -> (f64, f64) {
        let l = p.lambda();
        let true_l = Complex64::new(l.re + self.added_decay_rate, l.im);
        let w = true_l.norm();
        (w / (2.0 * std::f64::consts::PI), -true_l.re / w)
    }

    /// `fitted` (modes, their shapes, the misfit) with the neighbours the FRFs cannot tell
    /// from one mode merged ([`mod@super::merge`]) and fitted again, round after round until
    /// none are (three poles on one drifting peak merge in two rounds), each merged mode's
    /// spread widened to cover every pole it stands for; a note for each.
    #[allow(clippy::type_complexity)]
    fn merge_indistinct(
        &self,
        refs: &[&[Complex64]],
        fitted: (
            Vec<SelectedMode>,
            Vec<ModeShapeEstimate>,
            Vec<Vec<Complex64>>,
        ),
        (lo, hi): (f64, f64),
    ) -> Result<
        (
            Vec<SelectedMode>,
            Vec<ModeShapeEstimate>,
            Vec<Vec<Complex64>>,
            Vec<String>,
        ),
        LscfError,
    > {
        let (mut selected, mut shapes, mut misfit) = fitted;
        let mut ranges: Vec<(f64, f64)> = Vec::new();
        for _ in 0..selected.len() {
            let Some((merged, pairs)) = super::merge::merge_indistinct(&selected, &shapes) else {
                break;
            };
            (selected, shapes, misfit) = self.fit_and_screen(refs, merged, lo, hi)?;
            ranges = super::merge::widen(ranges, &pairs);
        }
        let notes = cover_merged_pairs(&mut selected, &shapes, &ranges);
        Ok((selected, shapes, misfit, notes))
    }

    /// The band asked for, [fmin_hz, fmax_hz] within the FRFs' lines (default: the first line
    /// above 0 to the band top), and the band fitted: widened by [`EDGE_MARGIN`] (at least
    /// [`EDGE_MARGIN_LINES`]) within the first line and the band top.
    fn bands(&self, fmin_hz: Option<f64>, fmax_hz: Option<f64>) -> (f64, f64, f64, f64) {
        let first = self
            .frequencies_hz
            .iter()
            .copied()
            .find(|f| *f > 0.0)
            .unwrap_or(0.0);
        let lo = fmin_hz.unwrap_or(first).max(first);
        let hi = fmax_hz
            .unwrap_or(self.band_top_hz)
            .min(self.band_top_hz.max(lo));
        let df = line_spacing(&self.frequencies_hz);
        let margin = |f: f64| (EDGE_MARGIN * f).max(EDGE_MARGIN_LINES * df);
        let (fit_lo, fit_hi) = (
            (lo - margin(lo)).max(first),
            (hi + margin(hi)).min(self.band_top_hz.max(hi)),
        );
        (lo, hi, fit_lo, fit_hi)
    }

    /// [`sub_band_modes`] with the model orders solved counted to `progress` ("orders").
    fn sweep(
        &self,
        refs: &[&[Complex64]],
        asked: (f64, f64),
        fitted: (f64, f64),
        o: &StabilityOptions,
        progress: &mut dyn Progress,
    ) -> Result<(Vec<StablePole>, Vec<SelectedMode>), LscfError> {
        let (done, total) = (Counter::default(), Counter::default());
        let f = &self.frequencies_hz;
        watch(
            || sub_band_modes(f, refs, &self.rows, asked, fitted, o, (&done, &total)),
            || {
                if total.get() > 0 {
                    progress.advance(done.get(), total.get(), "orders");
                }
            },
        )
    }

    /// Poles over the orders of `o`, the selected modes and their shapes, on
    /// [fmin_hz, fmax_hz] (default: the first line above 0 to the band top).
    ///
    /// # Errors
    /// As [`Lscf::new`](super::Lscf::new), [`Lscf::poles`](super::Lscf::poles) and
    /// [`residues`](super::residues).
    pub fn estimate(
        &self,
        fmin_hz: Option<f64>,
        fmax_hz: Option<f64>,
        o: &StabilityOptions,
    ) -> Result<ModalEstimate, LscfError> {
        self.estimate_with_progress(fmin_hz, fmax_hz, o, &mut |_: &str| {})
    }

    /// As [`estimate`](Self::estimate), its steps and the model orders of its sweeps reported
    /// to `progress`.
    ///
    /// # Errors
    /// As [`estimate`](Self::estimate).
    pub fn estimate_with_progress(
        &self,
        fmin_hz: Option<f64>,
        fmax_hz: Option<f64>,
        o: &StabilityOptions,
        progress: &mut dyn Progress,
    ) -> Result<ModalEstimate, LscfError> {
        let (lo, hi, fit_lo, fit_hi) = self.bands(fmin_hz, fmax_hz);
        let refs: Vec<&[Complex64]> = self.frfs.iter().map(|h| h.as_slice()).collect();
        let (diagram, mut selected, mut shapes, mut misfit) =
            self.sweep_fit_and_sweep_again(&refs, (lo, hi), (fit_lo, fit_hi), o, progress)?;
        progress.stage("modal estimation: trying each mode as two");
        if let Some(split) = super::split::split_unresolved(
            &self.frequencies_hz,
            &refs,
            &selected,
            &shapes,
            (fit_lo, fit_hi),
            self.added_decay_rate,
        )? {
            (selected, shapes, misfit) = self.fit_and_screen(&refs, split, fit_lo, fit_hi)?;
        }
        let notes;
        (selected, shapes, misfit, notes) =
            self.merge_indistinct(&refs, (selected, shapes, misfit), (fit_lo, fit_hi))?;
        let fit = self.fit_errors(&misfit, lo, hi);
        let corrected = |p| self.structures(p);
        let mut warnings = resynthesis_warnings(&fit, lo, hi);
        let doubtful = !warnings.is_empty();
        warnings.extend(notes);
        let modes = selected
            .iter()
            .zip(shapes)
            .map(|(m, s)| (m, corrected(s.pole), s))
            // The screen's bound holds for the modes as listed: the last refinement may move a
            // pole past it (the LADISK record gave 8.27 Hz at ζ 0.48 once each mode was tried
            // as two).
            .filter(|(_, (f, z), _)| listed(*f, *z, (lo, hi)))
            .map(|(m, (frequency_hz, damping_ratio), s)| EstimatedMode {
                frequency_hz,
                damping_ratio,
                frequency_spread_hz: m.frequency_spread_hz,
                damping_spread: m.damping_spread,
                orders: m.orders,
                mpc: s.mpc,
                mpd_deg: s.mpd_deg,
                peak_to_misfit: s.peak_to_misfit,
                shape: self
                    .labels
                    .iter()
                    .zip(s.shape.iter().zip(&s.residues))
                    .map(|((rec, ch), (c, r))| ShapeComponent {
                        recording: rec.clone(),
                        channel: ch.clone(),
                        re: c.re,
                        im: c.im,
                        residue_re: r.re,
                        residue_im: r.im,
                    })
                    .collect(),
                doubtful,
            })
            .collect();
        Ok(ModalEstimate {
            band_hz: (lo, hi),
            fitted_band_hz: (fit_lo, fit_hi),
            warnings,
            modes,
            diagram,
            response_only: self.response_only,
            fit,
            misfit,
            set_aside: Default::default(),
        })
    }
}

/// Whether a mode of the structure's frequency `frequency_hz` and damping ratio `zeta` is
/// listed among the modes of the band asked for: inside it, and under the screen's damping
/// bound ([`MAX_DAMPING`](super::screen::MAX_DAMPING)).
pub(super) fn listed(frequency_hz: f64, zeta: f64, (lo, hi): (f64, f64)) -> bool {
    frequency_hz >= lo && frequency_hz <= hi && zeta < super::screen::MAX_DAMPING
}

/// Each mode of `selected` (refined to `shapes`) that stands for the poles merged over one of
/// `ranges` (the nearest to the range's middle, within its width of it) with its spread
/// widened to cover them ([`covering_spread`](super::merge::covering_spread)); a note for each.
fn cover_merged_pairs(
    selected: &mut [SelectedMode],
    shapes: &[ModeShapeEstimate],
    ranges: &[(f64, f64)],
) -> Vec<String> {
    let mut notes = Vec::new();
    for &(a, b) in ranges {
        let mid = 0.5 * (a + b);
        let Some(k) = (0..selected.len().min(shapes.len()))
            .filter(|&k| (shapes[k].pole.frequency_hz - mid).abs() <= b - a)
            .min_by(|&x, &y| {
                (shapes[x].pole.frequency_hz - mid)
                    .abs()
                    .total_cmp(&(shapes[y].pole.frequency_hz - mid).abs())
            })
        else {
            continue;
        };
        let f = shapes[k].pole.frequency_hz;
        let spread = super::merge::covering_spread(f, selected[k].frequency_spread_hz, (a, b));
        selected[k].frequency_spread_hz = spread;
        notes.push(super::merge::note(f, spread, (a, b)));
    }
    notes
}

/// A warning for each FRF that the modes of [lo, hi] resynthesise with an error over
/// [`RESYNTHESIS_WARNING_PCT`], naming the band.
pub(super) fn resynthesis_warnings(fit: &[FrfFit], lo: f64, hi: f64) -> Vec<String> {
    fit.iter()
        .filter(|x| x.error_pct > RESYNTHESIS_WARNING_PCT)
        .map(|x| {
            format!(
                "the modes of {lo:.1} to {hi:.1} Hz resynthesise {} {} with a {:.0} % error (over {RESYNTHESIS_WARNING_PCT:.0} %): modes may be missing or wrong there",
                x.recording, x.channel, x.error_pct
            )
        })
        .collect()
}

/// The estimator on a test's analysed recordings, as `peaks` runs it: their FRFs gathered
/// ([`TestFrfs::gather`]), the modes estimated on [fmin_hz, fmax_hz] with the default
/// stability options, and with `count` the strongest kept.
///
/// # Errors
/// As [`TestFrfs::gather`] and [`TestFrfs::estimate`]; input errors
/// ([`LscfError::is_input_error`]) mean a test the estimator cannot take, where the peak
/// picker's modes are the answer.
pub fn estimate_files(
    files: &[crate::signal::analysis::FileResult],
    fmin_hz: Option<f64>,
    fmax_hz: Option<f64>,
    count: Option<usize>,
) -> Result<(TestFrfs, ModalEstimate), LscfError> {
    estimate_files_with_progress(files, fmin_hz, fmax_hz, count, &mut |_: &str| {})
}

/// As [`estimate_files`], its steps and the model orders of its sweeps reported to
/// `progress`.
///
/// # Errors
/// As [`estimate_files`].
pub fn estimate_files_with_progress(
    files: &[crate::signal::analysis::FileResult],
    fmin_hz: Option<f64>,
    fmax_hz: Option<f64>,
    count: Option<usize>,
    progress: &mut dyn Progress,
) -> Result<(TestFrfs, ModalEstimate), LscfError> {
    let test = TestFrfs::gather(files)?;
    let mut e =
        test.estimate_with_progress(fmin_hz, fmax_hz, &StabilityOptions::default(), progress)?;
    super::set_aside::set_aside(files, &test, &mut e);
    if let Some(n) = count {
        e.keep_strongest(n);
    }
    Ok((test, e))
}
