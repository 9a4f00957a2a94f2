//! Peak picking: local maxima of the magnitude that stand out from an estimated noise floor and
//! from their neighbourhood (prominence, as in scipy's find_peaks), refined to sub-bin accuracy
//! by a local single-pole fit of the complex spectrum, which also gives the damping ratio.
//!
//! The fit: near a mode the DFT of a decaying response is X_k = R / (1 − λ z_k⁻¹) with
//! z_k = e^{iω_kΔt} and λ = e^{pΔt}, p = −σ + iω_d, which is linear in (λ, R):
//! X_k = λ X_k z_k⁻¹ + R, solved by complex least squares over the bins of the peak. FRFs given on a frequency
//! axis (UFF) use the continuous form iω_k H_k = p H_k + R. The response window's added decay
//! rate is subtracted from σ before ζ = σ/ω_n. Where the fit fails (a peak too flat or too
//! close to another), a parabola through the three highest bins (in dB) gives the frequency and
//! the half-power bandwidth the damping.

use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// How the complex data near a peak relate to the mode's pole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PoleModel {
    /// DFT of a sampled record with step `dt_s` (spectra and FRFs computed here) whose response
    /// starts `delay_samples` into the record (the pre-trigger; 0 for FRFs, where it cancels).
    Discrete {
        /// Sample interval, s.
        dt_s: f64,
        /// Pre-trigger samples before the response starts.
        delay_samples: usize,
    },
    /// A function of continuous frequency (measured FRFs read from a file).
    Continuous,
}

/// Which refinement gave a peak's frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FitMethod {
    /// A single-pole fit to the complex spectrum around the peak.
    PoleFit,
    /// A parabola through the log magnitude at the peak bin and its neighbours (where the
    /// pole fit is not trusted).
    Parabola,
}

/// Peak-picking options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakOptions {
    /// Lower end of the band, Hz (default 0).
    pub fmin_hz: Option<f64>,
    /// Upper end of the band, Hz (default: the Nyquist frequency).
    pub fmax_hz: Option<f64>,
    /// Keep the `count` strongest peaks.
    pub count: Option<usize>,
    /// A peak must rise this far above the higher of its two flanking minima, dB.
    pub min_prominence_db: f64,
    /// … and this far above the estimated noise floor, dB.
    pub min_height_db: f64,
}

impl Default for PeakOptions {
    fn default() -> Self {
        PeakOptions {
            fmin_hz: None,
            fmax_hz: None,
            count: None,
            min_prominence_db: 10.0,
            min_height_db: 15.0,
        }
    }
}

/// One picked peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Undamped natural frequency ω_n/2π of the fitted pole, Hz.
    pub frequency_hz: f64,
    /// Modal damping ratio after the window correction; None where it could not be estimated.
    pub damping_ratio: Option<f64>,
    /// The frequency of the highest bin.
    pub bin_frequency_hz: f64,
    /// |X| or |H1| at the peak bin.
    pub magnitude: f64,
    /// Prominence over the higher of the two flanking minima, dB.
    pub prominence_db: f64,
    /// Height above the noise floor estimate, dB.
    pub height_db: f64,
    /// Coherence at the peak bin (with a force channel).
    pub coherence: Option<f64>,
    /// How the frequency and damping were refined.
    pub method: FitMethod,
}

fn db(x: f64) -> f64 {
    20.0 * x.max(1e-300).log10()
}

/// Noise floor in dB per bin: the 10th percentile of each eighth of the band, interpolated.
/// Wide blocks keep a lightly damped mode's skirts, which can fill a narrow block, from being
/// taken for the floor; the percentile follows a coloured noise floor across the band.
pub fn noise_floor_db(level_db: &[f64]) -> Vec<f64> {
    let n = level_db.len();
    if n == 0 {
        return Vec::new();
    }
    let blocks = 8.min(n);
    let size = n.div_ceil(blocks);
    let mut centers = Vec::new();
    let mut values = Vec::new();
    for b in 0..blocks {
        let (lo, hi) = (b * size, ((b + 1) * size).min(n));
        if lo >= hi {
            break;
        }
        let mut v: Vec<f64> = level_db[lo..hi].to_vec();
        let tenth = v.len() / 10;
        values.push(*v.select_nth_unstable_by(tenth, f64::total_cmp).1);
        centers.push(0.5 * (lo + hi - 1) as f64);
    }
    (0..n)
        .map(|i| {
            let x = i as f64;
            match centers.iter().position(|c| *c >= x) {
                None => *values.last().unwrap_or(&0.0),
                Some(0) => values[0],
                Some(j) => {
                    let t = (x - centers[j - 1]) / (centers[j] - centers[j - 1]);
                    values[j - 1] + t * (values[j] - values[j - 1])
                }
            }
        })
        .collect()
}

/// How far over [`noise_floor_db`] a line of noise alone rises with probability
/// `false_alarm` over `lines` lines searched, dB, for a power spectrum averaged over
/// `averages` records. Each line of such a spectrum is its mean times a Gamma(n, n) variable
/// (a χ² of 2n degrees of freedom over 2n: the sum of n records' |X|², each exponential for
/// Gaussian noise), so the floor (its 10th percentile) stands at the Gamma's 10 % quantile
/// times the mean and the threshold at its 1 − `false_alarm`/`lines` quantile (Bonferroni over
/// the lines: adjacent windowed lines are correlated, which makes it conservative). One record:
/// 19–20 dB over the floor for 100–1000 lines at 1 %; five: 8–9 dB. A floor raised by modes'
/// skirts only raises the threshold.
pub fn noise_peak_threshold_db(averages: usize, lines: usize, false_alarm: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Gamma};
    let n = averages.max(1) as f64;
    let p = (false_alarm / lines.max(1) as f64).clamp(1e-12, 0.5);
    Gamma::new(n, n).map_or(f64::INFINITY, |g| {
        10.0 * (g.inverse_cdf(1.0 - p) / g.inverse_cdf(0.1)).log10()
    })
}

/// Complex linear least squares min Σ_k |y_k − Σ_j a_j b_j(k)|² by the normal equations.
fn complex_ls(basis: &[Vec<Complex64>], y: &[Complex64]) -> Option<Vec<Complex64>> {
    let m = basis.len();
    let a = nalgebra::DMatrix::<Complex64>::from_fn(m, m, |i, j| {
        basis[i]
            .iter()
            .zip(&basis[j])
            .map(|(bi, bj)| bi.conj() * bj)
            .sum()
    });
    let r = nalgebra::DVector::<Complex64>::from_fn(m, |i, _| {
        basis[i].iter().zip(y).map(|(bi, yk)| bi.conj() * yk).sum()
    });
    let x = a.lu().solve(&r)?;
    x.iter()
        .all(|v| v.re.is_finite() && v.im.is_finite())
        .then(|| x.iter().copied().collect())
}

/// Picks the peaks of `magnitude` (amplitude, not dB) on `freqs`, refining each with `complex`
/// (the data whose magnitude it is, or a proxy with the same poles).
pub fn pick(
    freqs: &[f64],
    magnitude: &[f64],
    complex: &[Complex64],
    model: PoleModel,
    added_decay_rate: f64,
    coherence: Option<&[f64]>,
    o: &PeakOptions,
) -> Vec<Peak> {
    let n = freqs.len();
    if n < 5 {
        return Vec::new();
    }
    let df = freqs[1] - freqs[0];
    let fmin = o.fmin_hz.unwrap_or(0.0).max(freqs[0] + 2.0 * df);
    let fmax = o
        .fmax_hz
        .unwrap_or(f64::INFINITY)
        .min(freqs[n - 1] - 2.0 * df);
    let lo = freqs.iter().position(|f| *f >= fmin).unwrap_or(n);
    let hi = freqs.iter().rposition(|f| *f <= fmax).map_or(0, |i| i + 1);
    if hi <= lo + 3 {
        return Vec::new();
    }
    let level: Vec<f64> = magnitude[lo..hi].iter().map(|m| db(*m)).collect();
    let floor = noise_floor_db(&level);
    let m = level.len();
    let mut peaks = Vec::new();
    for i in 1..m - 1 {
        // A maximum, plateaus counted once at their left end.
        if !(level[i] > level[i - 1] && level[i] >= level[i + 1]) {
            continue;
        }
        let mut j = i + 1;
        while j < m && level[j] == level[i] {
            j += 1;
        }
        if j < m && level[j] > level[i] {
            continue;
        }
        let mut left_min = level[i];
        let mut a = i;
        while a > 0 && level[a - 1] <= level[i] {
            a -= 1;
            left_min = left_min.min(level[a]);
        }
        let mut right_min = level[i];
        let mut b = i;
        while b + 1 < m && level[b + 1] <= level[i] {
            b += 1;
            right_min = right_min.min(level[b]);
        }
        let prominence = level[i] - left_min.max(right_min);
        let height = level[i] - floor[i];
        if prominence >= o.min_prominence_db && height >= o.min_height_db {
            peaks.push((i + lo, prominence, height));
        }
    }
    if let Some(c) = o.count {
        peaks.sort_by(|x, y| y.2.total_cmp(&x.2));
        peaks.truncate(c);
    }
    peaks.sort_by_key(|p| p.0);
    peaks
        .into_iter()
        .map(|(k, prominence, height)| {
            refine(
                freqs,
                magnitude,
                complex,
                model,
                added_decay_rate,
                k,
                lo,
                hi,
                prominence,
                height,
                coherence.map(|c| c[k]),
            )
        })
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn refine(
    freqs: &[f64],
    mag: &[f64],
    c: &[Complex64],
    model: PoleModel,
    added: f64,
    k: usize,
    lo: usize,
    hi: usize,
    prominence: f64,
    height: f64,
    coherence: Option<f64>,
) -> Peak {
    let df = freqs[1] - freqs[0];
    let half = mag[k] / 2f64.sqrt();
    // Half-power points, not crossing a valley.
    let mut l = k;
    while l > lo && mag[l - 1] >= half && mag[l - 1] <= mag[l] {
        l -= 1;
    }
    let mut r = k;
    while r + 1 < hi && mag[r + 1] >= half && mag[r + 1] <= mag[r] {
        r += 1;
    }
    let width = (r - l).max(1);
    let span = (width + width / 2).clamp(4, 12);
    let (mut a, mut b) = (k.saturating_sub(span).max(lo), (k + span).min(hi - 1));
    // Stay on this peak's own slopes.
    while a < k && (a + 1..=k).any(|i| mag[i] < mag[i - 1]) {
        a += 1;
    }
    while b > k && (k..b).any(|i| mag[i + 1] > mag[i]) {
        b -= 1;
    }
    let idx: Vec<usize> = (a..=b).collect();
    // One pole plus a constant background (the other modes and the conjugate pole), both
    // forms linear in the unknowns (a sloped background fits the noise instead):
    //   discrete:   X = λ X/z + A + B/z          (background C: A = R + C, B = −Cλ)
    //   continuous: iωH = p H + A + C iω          (A = R − Cp)
    // The equation error of these forms weights bins by |1 − λ/z| (|iω − p|), small at the
    // peak; two Steiglitz–McBride passes divide it out, turning the fit into an output-error
    // fit that noise biases far less.
    let pole = if idx.len() >= 4 {
        let one = Complex64::new(1.0, 0.0);
        let mut est: Option<Complex64> = None;
        for _ in 0..3 {
            let next = match model {
                PoleModel::Discrete {
                    dt_s,
                    delay_samples,
                } => {
                    // A record that starts `delay_samples` before the response: undo the delay.
                    let zinv: Vec<Complex64> = idx
                        .iter()
                        .map(|&i| Complex64::from_polar(1.0, -2.0 * PI * freqs[i] * dt_s))
                        .collect();
                    let w: Vec<f64> = zinv
                        .iter()
                        .map(|zi| {
                            est.map_or(1.0, |p| {
                                1.0 / (one - (p * dt_s).exp() * zi).norm().max(1e-12)
                            })
                        })
                        .collect();
                    let y: Vec<Complex64> = idx
                        .iter()
                        .zip(&zinv)
                        .zip(&w)
                        .map(|((&i, zi), wk)| c[i] * zi.powf(-(delay_samples as f64)) * *wk)
                        .collect();
                    let u: Vec<Complex64> = y.iter().zip(&zinv).map(|(v, zi)| v * zi).collect();
                    let ones: Vec<Complex64> = w.iter().map(|wk| one * *wk).collect();
                    let zw: Vec<Complex64> = zinv.iter().zip(&w).map(|(z, wk)| z * *wk).collect();
                    complex_ls(&[u, ones, zw], &y)
                        .and_then(|x| (x[0].norm() > 0.0).then(|| x[0].ln() / dt_s))
                }
                PoleModel::Continuous => {
                    let iw: Vec<Complex64> = idx
                        .iter()
                        .map(|&i| Complex64::new(0.0, 2.0 * PI * freqs[i]))
                        .collect();
                    let w: Vec<f64> = iw
                        .iter()
                        .map(|s| est.map_or(1.0, |p| 1.0 / (s - p).norm().max(1e-300)))
                        .collect();
                    let h: Vec<Complex64> = idx.iter().zip(&w).map(|(&i, wk)| c[i] * *wk).collect();
                    let y: Vec<Complex64> = h.iter().zip(&iw).map(|(a, b)| a * b).collect();
                    let ones: Vec<Complex64> = w.iter().map(|wk| one * *wk).collect();
                    let iww: Vec<Complex64> = iw.iter().zip(&w).map(|(s, wk)| s * *wk).collect();
                    complex_ls(&[h, ones, iww], &y).map(|x| x[0])
                }
            };
            match next {
                Some(p) if p.re.is_finite() && p.im.is_finite() => est = Some(p),
                _ => break,
            }
        }
        est
    } else {
        None
    };
    let accepted = pole.and_then(|p| {
        let wd = p.im;
        let sigma = -p.re - added;
        let fd = wd / (2.0 * PI);
        let wn = (wd * wd + sigma * sigma).sqrt();
        let zeta = sigma / wn;
        let inside = fd >= freqs[a] - df && fd <= freqs[b] + df;
        (inside && wd > 0.0 && zeta > 0.0 && zeta < 0.5).then_some((wn / (2.0 * PI), zeta))
    });
    let (frequency_hz, damping_ratio, method) = match accepted {
        Some((f, z)) => (f, Some(z), FitMethod::PoleFit),
        None => {
            let (y0, y1, y2) = (db(mag[k - 1]), db(mag[k]), db(mag[k + 1]));
            let den = y0 - 2.0 * y1 + y2;
            let delta = if den != 0.0 {
                (0.5 * (y0 - y2) / den).clamp(-0.5, 0.5)
            } else {
                0.0
            };
            let f = freqs[k] + delta * df;
            let zeta = (r > l && width >= 2).then(|| {
                let bw = (r - l) as f64 * df;
                (bw / (2.0 * f) - added / (2.0 * PI * f)).max(0.0)
            });
            (f, zeta.filter(|z| *z > 0.0), FitMethod::Parabola)
        }
    };
    Peak {
        frequency_hz,
        damping_ratio,
        bin_frequency_hz: freqs[k],
        magnitude: mag[k],
        prominence_db: prominence,
        height_db: height,
        coherence,
        method,
    }
}

/// The same mode seen in several recordings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CombinedMode {
    /// Mean frequency over the recordings, Hz.
    pub frequency_hz: f64,
    /// Standard deviation of the recordings' frequencies (0 when seen once), Hz.
    pub spread_hz: f64,
    /// Median damping ratio over the recordings that gave one.
    pub damping_ratio: Option<f64>,
    /// Indices of the recordings where the mode was found.
    pub found_in: Vec<usize>,
    /// Its height above the noise floor in each recording where found, dB.
    pub height_db: Vec<f64>,
}

/// Clusters the peaks of several recordings into one list of modes: peaks closer than
/// `rel_tol` relative (or `abs_tol_hz`) are one mode, at most one peak per recording each.
pub fn combine(per_recording: &[Vec<Peak>], rel_tol: f64, abs_tol_hz: f64) -> Vec<CombinedMode> {
    let mut all: Vec<(f64, usize, Peak)> = per_recording
        .iter()
        .enumerate()
        .flat_map(|(r, ps)| ps.iter().map(move |p| (p.frequency_hz, r, *p)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut groups: Vec<Vec<(usize, Peak)>> = Vec::new();
    for (f, r, p) in all {
        let joins = groups.last().is_some_and(|g| {
            let mean = g.iter().map(|x| x.1.frequency_hz).sum::<f64>() / g.len() as f64;
            (f - mean).abs() <= (rel_tol * mean).max(abs_tol_hz) && !g.iter().any(|x| x.0 == r)
        });
        if joins {
            groups.last_mut().expect("checked").push((r, p));
        } else {
            groups.push(vec![(r, p)]);
        }
    }
    groups
        .into_iter()
        .map(|g| {
            let n = g.len() as f64;
            let mean = g.iter().map(|x| x.1.frequency_hz).sum::<f64>() / n;
            let spread = (g
                .iter()
                .map(|x| (x.1.frequency_hz - mean).powi(2))
                .sum::<f64>()
                / n)
                .sqrt();
            let z: Vec<f64> = g.iter().filter_map(|x| x.1.damping_ratio).collect();
            CombinedMode {
                frequency_hz: mean,
                spread_hz: spread,
                damping_ratio: (!z.is_empty()).then(|| z.iter().sum::<f64>() / z.len() as f64),
                found_in: g.iter().map(|x| x.0).collect(),
                height_db: g.iter().map(|x| x.1.height_db).collect(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_noise_threshold_of_one_record_is_the_exponentials_closed_form() {
        // One record: each line exponential, quantile −ln(1 − q) of its mean.
        for (lines, alpha) in [(100, 0.01), (1000, 0.05)] {
            let closed = 10.0 * ((lines as f64 / alpha).ln() / -(0.9f64.ln())).log10();
            let t = noise_peak_threshold_db(1, lines, alpha);
            assert!((t - closed).abs() < 1e-6, "{t} vs {closed}");
        }
        // More records average the noise: a lower threshold, falling with their number.
        let t: Vec<f64> = [1, 2, 5, 20]
            .iter()
            .map(|n| noise_peak_threshold_db(*n, 100, 0.01))
            .collect();
        assert!(t.windows(2).all(|w| w[1] < w[0]), "{t:?}");
    }
}
