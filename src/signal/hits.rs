//! Finding the hits in a continuous recording: trigger on the force channel (or, without one,
//! on the response onset), a pre-trigger, one record per hit of a common length; warnings for
//! double hits and clipping, which reject the hit from the average.

use super::error::SignalError;
use super::recording::{Recording, Role};

/// How hits are found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HitOptions {
    /// Trigger level as a fraction of the largest force (or response) excursion.
    pub trigger_fraction: f64,
    /// Samples kept before the trigger, s.
    pub pretrigger_s: f64,
    /// Hits closer than this are one hit (and the later excursion a double hit), s.
    pub min_separation_s: f64,
    /// Upper limit of the record after each trigger, s (default: 1.5 times the time the first
    /// hit's response takes to decay into the noise, at most up to the next hit).
    pub record_s: Option<f64>,
}

impl Default for HitOptions {
    fn default() -> Self {
        HitOptions {
            trigger_fraction: 0.2,
            pretrigger_s: 0.005,
            min_separation_s: 0.25,
            record_s: None,
        }
    }
}

/// One hit: where its record starts and what was wrong with it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Hit {
    /// 1-based, in recording order.
    pub number: usize,
    /// First sample of its record (the pre-trigger before the trigger).
    pub start: usize,
    /// Sample where the trigger level was crossed.
    pub trigger: usize,
    /// Samples of the force pulse above 5 % of its peak (0 without force).
    pub pulse_samples: usize,
    /// Largest force of its pulse (0 without force), in the force channel's unit.
    pub peak_force: f64,
    /// False when left out of the averages (double hit, overload, too weak).
    pub accepted: bool,
    /// Why it was left out, or what is doubtful.
    pub warnings: Vec<String>,
}

/// The hits of a recording and their common record length (samples).
#[derive(Debug, Clone, PartialEq)]
pub struct Hits {
    /// Every hit in order.
    pub hits: Vec<Hit>,
    /// Samples per hit record.
    pub record_len: usize,
    /// What is doubtful about the hits as a whole.
    pub warnings: Vec<String>,
}

impl Hits {
    /// The hits used in the averages.
    pub fn accepted(&self) -> impl Iterator<Item = &Hit> {
        self.hits.iter().filter(|h| h.accepted)
    }
}

fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v
        .iter()
        .step_by((v.len() / 20000).max(1))
        .copied()
        .collect();
    if s.is_empty() {
        return 0.0;
    }
    // Selection, not a sort: the same element in O(n).
    let mid = s.len() / 2;
    *s.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// Separate visits to within the noise of a record's extreme that make a flat top (clipping):
/// an unclipped decaying response reaches its peak once or twice (beating modes).
const FLAT_TOP_VISITS: usize = 4;

/// Whether the hit record `x` of a channel is clipped, with the evidence. Where the file
/// states the converter's full scale (integer WAV), two samples at it are a clip, and the
/// record's own maximum never is (a beating response 5 % below full scale comes back near
/// its first peak in beat after beat). An amplifier overloaded before the converter leaves
/// no sample at full scale but a flat top ([`flat_top`]), looked for in either case.
fn clipping(x: &[f64], full_scale: Option<f64>) -> Option<String> {
    if let Some(f) = full_scale {
        let at = x.iter().filter(|v| v.abs() >= 0.999 * f).count();
        if at >= 2 {
            return Some(format!("{at} samples at full scale"));
        }
    }
    flat_top(x)
}

/// A flat top: a clipped decaying response holds its extreme in cycle after cycle, where an
/// unclipped one reaches near it a few times (beats, light damping). Visits: runs of samples
/// within a band 2δ of the extreme, δ = 3σ (σ the noise, robustly, from the record's last
/// third; at most 3 % of the extreme, where that third still rings), a new visit only after
/// leaving by more than 4δ, so the noise on a clipped top (whose level sits some σ below the
/// record's noisy extreme) neither leaves the band nor splits a visit. At least
/// [`FLAT_TOP_VISITS`] visits to either sign's extreme, and flat: a sinusoid stays within a band b of its peak A for a
/// fraction √(2b/A)/π of its period, a top clipped at c A for acos(c)/π; the median visit,
/// first to last sample in the band, must last twice the sinusoid's share of the shortest
/// time between visits (about one period of what reaches the top). Without noise (δ = 0)
/// a visit is a run of samples at exactly the extreme, which an unclipped record reaches once.
fn flat_top(x: &[f64]) -> Option<String> {
    let (mx, mn) = x
        .iter()
        .fold((f64::NEG_INFINITY, f64::INFINITY), |(a, b), v| {
            (a.max(*v), b.min(*v))
        });
    let ext = if mx.abs() >= mn.abs() { mx } else { mn };
    if ext == 0.0 || !ext.is_finite() {
        return None;
    }
    let tail = &x[x.len() * 2 / 3..];
    let mid = median(tail);
    let dev: Vec<f64> = tail.iter().map(|v| (v - mid).abs()).collect();
    let delta = (3.0 * 1.4826 * median(&dev)).min(0.03 * ext.abs());
    let band = 2.0 * delta;
    // Both signs: a converter or an amplifier clips both, and the noise picks the side of the
    // record's extreme.
    let (mut count, mut share) = (0, Vec::new());
    for level in [ext, -ext] {
        let v = visits(x, level, band);
        count += v.len();
        // The shortest time between visits is about one period of what reaches the top.
        let Some(period) = v.windows(2).map(|w| w[1].0 - w[0].0).min() else {
            continue;
        };
        share.extend(
            v.iter()
                .map(|(a, b)| (b - a + 1) as f64 / period.max(1) as f64),
        );
    }
    if count < FLAT_TOP_VISITS || share.is_empty() {
        return None;
    }
    share.sort_by(f64::total_cmp);
    let held = share[share.len() / 2];
    let sine = (2.0 * band / ext.abs()).sqrt() / std::f64::consts::PI;
    (held >= 2.0 * sine).then(|| {
        format!(
            "a flat top: {count} separate visits within {band:.2e} of its extremes ±{:.4e}, each held for {:.0} % of a period (a sinusoid's peak {:.0} %)",
            ext.abs(),
            100.0 * held,
            100.0 * sine
        )
    })
}

/// The visits of `x` to `level`: (first, last) sample of each run within `band` of it, a new
/// run only after leaving by more than twice the band.
fn visits(x: &[f64], level: f64, band: f64) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    let mut inside = false;
    for (i, v) in x.iter().enumerate() {
        let d = (*v - level).abs();
        if d <= band {
            match out.last_mut() {
                Some(last) if inside => last.1 = i,
                _ => out.push((i, i)),
            }
            inside = true;
        } else if d > 2.0 * band {
            inside = false;
        }
    }
    out
}

/// Trigger, pulse and double-hit levels stay this many noise deviations above the baseline.
const NOISE_MULTIPLE: f64 = 6.0;

/// Finds the hits of `rec`.
///
/// # Errors
/// [`SignalError::Analysis`] when no hit can be found or none is usable.
pub fn find_hits(rec: &Recording, o: &HitOptions) -> Result<Hits, SignalError> {
    let fs = rec.sample_rate_hz;
    let n = rec.len();
    let pre = (o.pretrigger_s * fs).round() as usize;
    let sep = ((o.min_separation_s * fs).round() as usize).max(1);
    let (signal, is_force) = match rec.force() {
        Some(f) => (&f.samples, true),
        None => (
            &rec.responses()
                .next()
                .expect("validated recording has a response")
                .samples,
            false,
        ),
    };
    let base = median(signal);
    let mag: Vec<f64> = signal.iter().map(|x| (x - base).abs()).collect();
    let peak = mag.iter().copied().fold(0.0, f64::max);
    let what = if is_force {
        "force channel"
    } else {
        "response"
    };
    if peak == 0.0 {
        return Err(SignalError::Analysis {
            path: rec.source.clone(),
            message: format!("the {what} is constant: no hit to find"),
        });
    }
    // The noise of the channel, robustly: 1.4826 × the median absolute deviation (the hits
    // are a small fraction of the samples). The trigger stays clear of it, so a noisy force
    // channel gives its hits and not a hit at every noise peak.
    let noise = 1.4826 * median(&mag);
    let level = (o.trigger_fraction * peak).max(NOISE_MULTIPLE * noise);
    let mut triggers = Vec::new();
    if is_force {
        let mut i = 0;
        while i < n {
            if mag[i] >= level {
                triggers.push(i);
                i += sep;
            } else {
                i += 1;
            }
        }
    } else {
        triggers = response_onsets(&mag, fs, level, noise, sep);
    }
    if is_force {
        // A force that is "hit" everywhere (noise of the same size as the peak) has no hits.
        let above = mag.iter().filter(|m| **m >= level).count();
        if above > n / 5 {
            return Err(SignalError::Analysis {
                path: rec.source.clone(),
                message: format!("the force channel shows no distinct hit ({:.0} % of its samples are above the trigger level); is it really the hammer?", 100.0 * above as f64 / n as f64),
            });
        }
    }
    if triggers.is_empty() {
        // The trigger's floor (NOISE_MULTIPLE noise deviations) is above every sample: noise
        // only, on the force or, without one, on the response.
        let excursion = peak / noise.max(f64::MIN_POSITIVE);
        let message = if is_force {
            format!("the force channel shows no distinct hit (its largest excursion is {excursion:.1} times its noise deviation); is it really the hammer?")
        } else {
            format!("no hit in the response `{}`: nothing rises above {NOISE_MULTIPLE} times its noise deviation (its largest excursion is {excursion:.1} times it), so no response decays after a hit and there is nothing to estimate; is it a hammer test?", rec.responses().next().map_or("", |c| c.name.as_str()))
        };
        return Err(SignalError::Analysis {
            path: rec.source.clone(),
            message,
        });
    }
    let mut starts: Vec<usize> = triggers.iter().map(|t| t.saturating_sub(pre)).collect();
    let mut warnings = Vec::new();
    // A recording stopped soon after its last hit: keep the complete hits, leave that one out.
    if starts.len() >= 2 {
        let last = starts.len() - 1;
        let others = (0..last)
            .map(|k| starts[k + 1] - starts[k])
            .min()
            .unwrap_or(0);
        let tail = n - starts[last];
        if 2 * tail < others {
            warnings.push(format!(
                "{}: the recording stops {:.3} s after hit {} (the others have {:.3} s); that hit is left out",
                rec.source,
                (n - triggers[last]) as f64 / fs,
                last + 1,
                others as f64 / fs
            ));
            starts.pop();
            triggers.pop();
        }
    }
    let mut record_len = (0..starts.len())
        .map(|k| starts.get(k + 1).copied().unwrap_or(n) - starts[k])
        .min()
        .unwrap_or(0);
    if let Some(r) = o.record_s {
        record_len = record_len.min((r * fs).round() as usize + pre);
    }
    if is_force {
        // Pulses clear of the noise that stay below the trigger: weak hits, left out; say so.
        let floor = (NOISE_MULTIPLE * noise).max(0.02 * peak);
        let mut weak = Vec::new();
        let mut k = 0;
        while k < n {
            if mag[k] >= floor && mag[k] < level && triggers.iter().all(|&t| k.abs_diff(t) > sep) {
                let top = mag[k..(k + sep).min(n)].iter().copied().fold(0.0, f64::max);
                if top < level {
                    weak.push(format!(
                        "{:.3} s ({:.0} %)",
                        k as f64 / fs,
                        100.0 * top / peak
                    ));
                }
                k += sep;
            } else {
                k += 1;
            }
        }
        if !weak.is_empty() {
            warnings.push(format!(
                "{}: {} weak hit(s) left out, below the trigger at {:.0} % of the strongest: at {}",
                rec.source,
                weak.len(),
                100.0 * level / peak,
                weak.iter().take(5).cloned().collect::<Vec<_>>().join(", ")
            ));
        }
    }
    if o.record_s.is_none() {
        if let Some(end) = decay_end(rec, triggers[0], starts[0] + record_len) {
            // Keep 1.5 times the decay into the noise: the rest adds noise and no signal.
            let keep = (triggers[0] - starts[0]) + (1.5 * (end - triggers[0]) as f64) as usize;
            record_len = record_len.min(keep.max((0.05 * fs) as usize));
        }
    }
    if record_len < 64 {
        return Err(SignalError::Analysis {
            path: rec.source.clone(),
            message: format!("the record after the hit is only {record_len} samples ({:.4} s); expected at least 64", record_len as f64 / fs),
        });
    }
    let mut hits = Vec::new();
    for (k, (&t, &s)) in triggers.iter().zip(&starts).enumerate() {
        let end = s + record_len;
        let hp = mag[t..end].iter().copied().take(sep).fold(0.0, f64::max);
        let mut h = Hit {
            number: k + 1,
            start: s,
            trigger: t,
            pulse_samples: 0,
            peak_force: if is_force { hp } else { 0.0 },
            accepted: true,
            warnings: Vec::new(),
        };
        if is_force {
            let low = (0.05 * hp).max(0.5 * NOISE_MULTIPLE * noise);
            let mut p = t;
            while p < end && mag[p] >= low {
                p += 1;
            }
            h.pulse_samples = p - t;
            // A second excursion after the pulse: a double hit.
            let quiet = p + h.pulse_samples.max(2);
            let second = (0.1 * hp).max(NOISE_MULTIPLE * noise);
            if let Some(q) = (quiet..end).find(|&q| mag[q] >= second) {
                h.warnings.push(format!(
                    "hit {}: double hit {:.4} s after the first impact ({:.0} % of its force)",
                    h.number,
                    (q - t) as f64 / fs,
                    100.0 * mag[q..end.min(q + sep)].iter().copied().fold(0.0, f64::max) / hp
                ));
                h.accepted = false;
            }
        }
        for c in rec.channels.iter().filter(|c| c.role != Role::Ignored) {
            let x = &c.samples[s..end];
            if let Some(detail) = clipping(x, c.full_scale) {
                h.warnings.push(format!(
                    "hit {}: channel `{}` clipped ({detail})",
                    h.number, c.name
                ));
                h.accepted = false;
            }
        }
        hits.push(h);
    }
    if hits.iter().all(|h| !h.accepted) {
        warnings.push(format!(
            "every hit of {} has a warning; all {} are used anyway",
            rec.source,
            hits.len()
        ));
        for h in &mut hits {
            h.accepted = true;
        }
    }
    Ok(Hits {
        hits,
        record_len,
        warnings,
    })
}

/// A new hit on a response: its 1 ms RMS envelope jumps to at least this many times the
/// largest envelope of the 20 ms before (a free decay, beating modes included, changes by a
/// few per cent from one millisecond to the next; an impact raises it from the ring-down of
/// the last hit at once).
const ONSET_JUMP: f64 = 3.0;

/// The hits of a response-only recording: onsets of its envelope (1 ms RMS windows) that reach
/// the trigger level of their own hit (`level` scaled to the envelope) and jump by
/// [`ONSET_JUMP`] over the 20 ms before, at least `sep` samples apart. The trigger is the
/// first sample of the onset where |x| reaches `level` relative to that hit's peak, as for a
/// single free decay.
fn response_onsets(mag: &[f64], fs: f64, level: f64, noise: f64, sep: usize) -> Vec<usize> {
    let n = mag.len();
    let w = ((0.001 * fs).round() as usize).max(4);
    let env: Vec<f64> = (0..n / w)
        .map(|j| (mag[j * w..(j + 1) * w].iter().map(|v| v * v).sum::<f64>() / w as f64).sqrt())
        .collect();
    let peak = mag.iter().copied().fold(0.0, f64::max);
    // The level on the envelope: a sinusoid's RMS is its peak over √2; the strongest hit sets
    // the fraction, the noise the floor.
    let env_level = (level / 2f64.sqrt()).max(NOISE_MULTIPLE * noise);
    let look = ((0.02 * fs) as usize / w).max(2);
    let mut onsets = Vec::new();
    let mut j = 0;
    while j < env.len() {
        let before = env[j.saturating_sub(look + 1)..j.saturating_sub(1)]
            .iter()
            .copied()
            .fold(0.0, f64::max);
        if env[j] >= env_level && env[j] >= ONSET_JUMP * before {
            // The trigger: the first sample from the window before that reaches the level,
            // taken relative to this hit's own peak (the next 20 ms).
            let from = j.saturating_sub(1) * w;
            let to = ((j + look) * w).min(n);
            let hit_peak = mag[from..to].iter().copied().fold(0.0, f64::max);
            let own = (level / peak * hit_peak).max(NOISE_MULTIPLE * noise);
            let t = (from..to).find(|&k| mag[k] >= own).unwrap_or(j * w);
            onsets.push(t);
            j = (t + sep) / w + 1;
        } else {
            j += 1;
        }
    }
    if onsets.is_empty() {
        // No clean onset (a record that starts mid-decay): the first sample at the level.
        onsets.extend((0..n).find(|&k| mag[k] >= level));
    }
    onsets
}

/// The sample after `trigger` where the first response's envelope (RMS over 10 ms) has fallen
/// for good below three times the noise level (the median envelope of the last fifth).
fn decay_end(rec: &Recording, trigger: usize, end: usize) -> Option<usize> {
    let x = &rec.responses().next()?.samples;
    let w = ((0.01 * rec.sample_rate_hz) as usize).max(8);
    if end <= trigger + 10 * w {
        return None;
    }
    let env: Vec<f64> = (trigger..end - w)
        .step_by(w)
        .map(|i| (x[i..i + w].iter().map(|v| v * v).sum::<f64>() / w as f64).sqrt())
        .collect();
    let tail = &env[env.len() * 4 / 5..];
    let noise = median(tail);
    if noise <= 0.0 {
        return None;
    }
    let last_loud = env.iter().rposition(|e| *e > 3.0 * noise)?;
    // Only worth it when the decay ends well before the record does.
    (last_loud < env.len() * 3 / 5).then_some(trigger + (last_loud + 1) * w)
}
