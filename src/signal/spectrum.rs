//! Spectra of hits: windows, realfft transforms planned once per length and reused across hits
//! and channels, averaged auto spectra, the synchronous (complex) average, and with a force
//! channel the FRF estimates H1 = S_fx/S_ff and H2 = S_xx/S_xf and the coherence
//! γ² = |S_fx|²/(S_ff S_xx).

use super::hits::Hits;
use super::recording::{Recording, Role};
use super::window::{force_window, WindowKind};
use num_complex::Complex64;
use realfft::RealFftPlanner;
use std::sync::Arc;

/// How hits are transformed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumOptions {
    /// Window of the response channels (the force always gets the force window).
    pub window: WindowKind,
    /// FFT length as a multiple of the record (zero padding), at least 1.
    pub zero_pad: usize,
}

/// The exponential response window's value at the record end, by default.
pub const DEFAULT_EXP_END: f64 = 0.05;

impl Default for SpectrumOptions {
    fn default() -> Self {
        SpectrumOptions {
            window: WindowKind::Exponential {
                end_value: DEFAULT_EXP_END,
            },
            zero_pad: 1,
        }
    }
}

/// Spectra of one response channel, averaged over the accepted hits.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelSpectrum {
    /// The channel's name.
    pub name: String,
    /// Its unit.
    pub unit: String,
    /// Averaged auto spectrum |X|² (scaled by Δt², i.e. of the continuous transform).
    pub power: Vec<f64>,
    /// Synchronous average of X (the hits are aligned on their trigger).
    pub mean: Vec<Complex64>,
    /// H1 = S_fx / S_ff (with a force).
    pub h1: Option<Vec<Complex64>>,
    /// H2 = S_xx / S_xf (with a force).
    pub h2: Option<Vec<Complex64>>,
    /// Coherence γ² = H1 / H2 (with a force).
    pub coherence: Option<Vec<f64>>,
    /// Without a force: the average over the hits of the spectrum of the free decay (the
    /// record from where the impact is over, windowed as the responses are). A free decay is
    /// a sum of the structure's exponentials, so its spectrum has the poles of the FRF and,
    /// over channels of one hit, residues in proportion to the mode shapes; the average over
    /// hits keeps both whatever each hit's strength and timing.
    pub free_decay: Option<Vec<Complex64>>,
}

/// The spectra of one recording.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectra {
    /// The file.
    pub source: String,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Bin frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Bin spacing, Hz.
    pub df_hz: f64,
    /// Averaged auto spectrum of the force (with a force).
    pub force_power: Option<Vec<f64>>,
    /// The force channel's unit (with a force).
    pub force_unit: Option<String>,
    /// Per response channel.
    pub responses: Vec<ChannelSpectrum>,
    /// Number of hits averaged.
    pub averages: usize,
    /// Decay rate added to every mode by the response window, 1/s.
    pub added_decay_rate: f64,
    /// Samples per hit record.
    pub record_len: usize,
    /// FFT length (the record zero-padded).
    pub fft_len: usize,
}

/// Reuses FFT plans across hits, channels and recordings.
#[derive(Default)]
pub struct Analyzer {
    planner: RealFftPlanner<f64>,
    plans: Vec<(usize, Arc<dyn realfft::RealToComplex<f64>>)>,
}

impl Analyzer {
    /// An analyzer with no FFT plans yet (they are made on first use and kept).
    pub fn new() -> Analyzer {
        Analyzer::default()
    }

    fn plan(&mut self, n: usize) -> Arc<dyn realfft::RealToComplex<f64>> {
        if let Some((_, p)) = self.plans.iter().find(|(m, _)| *m == n) {
            return p.clone();
        }
        let p = self.planner.plan_fft_forward(n);
        self.plans.push((n, p.clone()));
        p
    }

    /// Averaged spectra (and FRFs with a force channel) of the accepted hits of `rec`.
    pub fn spectra(&mut self, rec: &Recording, hits: &Hits, o: &SpectrumOptions) -> Spectra {
        let fs = rec.sample_rate_hz;
        let len = hits.record_len;
        let nfft = len * o.zero_pad.max(1);
        let plan = self.plan(nfft);
        let nbins = nfft / 2 + 1;
        let dt = 1.0 / fs;
        // The response window by the trigger's place in the record (the same for every hit
        // but one cut short at the recording's start).
        let mut resp_window: (usize, Vec<f64>) = (usize::MAX, Vec::new());
        // A free decay's window starts with it.
        let decay_window = o.window.values(len, fs);
        let mut input = plan.make_input_vec();
        let mut output = plan.make_output_vec();
        let mut scratch = plan.make_scratch_vec();
        // `offset` is subtracted before windowing: the mean for responses, the median for the
        // hammer (whose mean is pulled up by the pulse itself).
        let mut transform = |x: &[f64],
                             offset: f64,
                             w: &[f64],
                             input: &mut Vec<f64>,
                             output: &mut Vec<Complex64>|
         -> Vec<Complex64> {
            let mean = offset;
            for (i, v) in input.iter_mut().enumerate() {
                *v = if i < x.len() {
                    (x[i] - mean) * w[i]
                } else {
                    0.0
                };
            }
            // Lengths always match the plan, so this cannot fail.
            let _ = plan.process_with_scratch(input, output, &mut scratch);
            output.iter().map(|c| c * dt).collect()
        };
        let force = rec.channels.iter().find(|c| c.role == Role::Force);
        let responses: Vec<_> = rec
            .channels
            .iter()
            .filter(|c| c.role == Role::Response)
            .collect();
        let mut sff = force.map(|_| vec![0.0; nbins]);
        let mut out: Vec<ChannelSpectrum> = responses
            .iter()
            .map(|c| ChannelSpectrum {
                name: c.name.clone(),
                unit: c.unit.clone(),
                power: vec![0.0; nbins],
                mean: vec![Complex64::new(0.0, 0.0); nbins],
                h1: force.map(|_| vec![Complex64::new(0.0, 0.0); nbins]), // holds S_fx until the end
                h2: force.map(|_| vec![Complex64::new(0.0, 0.0); nbins]),
                coherence: None,
                free_decay: force
                    .is_none()
                    .then(|| vec![Complex64::new(0.0, 0.0); nbins]),
            })
            .collect();
        let mut count = 0;
        for h in hits.accepted() {
            count += 1;
            let s = h.start;
            if resp_window.0 != h.trigger - h.start {
                let at = h.trigger - h.start;
                resp_window = (at, o.window.values_from_trigger(len, fs, at));
            }
            let resp_window = &resp_window.1;
            let fx = force.map(|f| {
                let end = (h.trigger - h.start) + h.pulse_samples + h.pulse_samples.max(4);
                let w = force_window(len, end.min(len - 1), h.pulse_samples.max(4));
                // The hammer's baseline is the median, not the mean, of its record.
                let seg = &f.samples[s..s + len];
                let mut v: Vec<f64> = seg.to_vec();
                let mid = v.len() / 2;
                let med = *v.select_nth_unstable_by(mid, f64::total_cmp).1;
                transform(seg, med, &w, &mut input, &mut output)
            });
            if let (Some(fx), Some(sff)) = (&fx, sff.as_mut()) {
                for (a, b) in sff.iter_mut().zip(fx) {
                    *a += b.norm_sqr();
                }
            }
            // Without a force, the free decay starts once the impact is over: twice the time
            // from the trigger to the largest response of the first 20 ms (the middle of a
            // half-sine pulse, or later), taken on the first response.
            let free_from = match (force, responses.first()) {
                (None, Some(r)) => {
                    let t = h.trigger;
                    let to = (t + (0.02 * fs) as usize).min(s + len);
                    let top = (t..to)
                        .max_by(|a, b| r.samples[*a].abs().total_cmp(&r.samples[*b].abs()))
                        .unwrap_or(t);
                    Some((t + 2 * (top - t) + 1).min(s + len - 8))
                }
                _ => None,
            };
            for (spec, ch) in out.iter_mut().zip(&responses) {
                let seg = &ch.samples[s..s + len];
                let mean = seg.iter().sum::<f64>() / len as f64;
                if let (Some(from), Some(acc)) = (free_from, spec.free_decay.as_mut()) {
                    let tail = &ch.samples[from..s + len];
                    let y = transform(tail, mean, &decay_window, &mut input, &mut output);
                    acc.iter_mut().zip(&y).for_each(|(a, v)| *a += v);
                }
                let x = transform(seg, mean, resp_window, &mut input, &mut output);
                for (k, xk) in x.iter().enumerate().take(nbins) {
                    spec.power[k] += xk.norm_sqr();
                    spec.mean[k] += *xk;
                }
                if let Some(fx) = &fx {
                    let sfx = spec.h1.as_mut().expect("force present");
                    let sxf = spec.h2.as_mut().expect("force present");
                    for k in 0..nbins {
                        sfx[k] += fx[k].conj() * x[k];
                        sxf[k] += x[k].conj() * fx[k];
                    }
                }
            }
        }
        let c = count.max(1) as f64;
        if let Some(sff) = sff.as_mut() {
            sff.iter_mut().for_each(|v| *v /= c);
        }
        for spec in &mut out {
            spec.power.iter_mut().for_each(|v| *v /= c);
            spec.mean.iter_mut().for_each(|v| *v /= c);
            if let Some(d) = spec.free_decay.as_mut() {
                d.iter_mut().for_each(|v| *v /= c);
            }
            if let Some(sff) = &sff {
                let sfx: Vec<Complex64> = spec
                    .h1
                    .take()
                    .expect("force present")
                    .iter()
                    .map(|v| v / c)
                    .collect();
                let sxf: Vec<Complex64> = spec
                    .h2
                    .take()
                    .expect("force present")
                    .iter()
                    .map(|v| v / c)
                    .collect();
                let tiny = 1e-300;
                spec.h1 = Some((0..nbins).map(|k| sfx[k] / sff[k].max(tiny)).collect());
                spec.h2 = Some(
                    (0..nbins)
                        .map(|k| {
                            if sxf[k].norm() > 0.0 {
                                spec.power[k] / sxf[k]
                            } else {
                                Complex64::new(0.0, 0.0)
                            }
                        })
                        .collect(),
                );
                spec.coherence = Some(
                    (0..nbins)
                        .map(|k| (sfx[k].norm_sqr() / (sff[k] * spec.power[k]).max(tiny)).min(1.0))
                        .collect(),
                );
            }
        }
        Spectra {
            source: rec.source.clone(),
            sample_rate_hz: fs,
            frequencies_hz: (0..nbins).map(|k| k as f64 * fs / nfft as f64).collect(),
            df_hz: fs / nfft as f64,
            force_power: sff,
            force_unit: rec.force().map(|c| c.unit.clone()),
            responses: out,
            averages: count,
            added_decay_rate: o.window.added_decay_rate(len as f64 / fs),
            record_len: len,
            fft_len: nfft,
        }
    }
}
