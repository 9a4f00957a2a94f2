//! How long a hit rings, frequency by frequency: the time after which every component of the
//! response that stood clear of the noise has decayed into it. The envelope of the whole
//! response (the peak picker's record rule) follows the strongest modes, which are often the
//! highest and the quickest to decay; the record a modal estimator needs is set by the
//! longest-ringing mode, usually the lowest.

use realfft::RealFftPlanner;

/// Components this far above their noise floor at the start count (power ratio, 20 dB).
const SIGNIFICANT: f64 = 100.0;
/// … and ring until they fall below this (power ratio, 10 dB).
const AUDIBLE: f64 = 10.0;

/// The time from the start of `x` (a response from its hit on, up to the next hit) until its
/// last significant component has fallen below 10 dB over its noise floor, s; `None` when `x`
/// is too short to tell (fewer than 8 frames of ~50 ms) or some component still rings in the
/// last quarter, where the noise floor is measured (then the whole of `x` is needed).
///
/// Short-time spectra: Hann frames of about 50 ms (a power of two), half overlapping; the
/// noise floor of each line is the median power of the last quarter's frames; a line rings
/// while the mean power of three consecutive frames exceeds its threshold.
pub fn ringing_time_s(x: &[f64], sample_rate_hz: f64) -> Option<f64> {
    let frame = ((0.05 * sample_rate_hz) as usize)
        .next_power_of_two()
        .max(64);
    let hop = frame / 2;
    if x.len() < frame + 7 * hop {
        return None;
    }
    let frames = (x.len() - frame) / hop + 1;
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(frame);
    let hann: Vec<f64> = (0..frame)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / frame as f64).cos())
        .collect();
    let mut input = fft.make_input_vec();
    let mut output = fft.make_output_vec();
    let power: Vec<Vec<f64>> = (0..frames)
        .map(|j| {
            let seg = &x[j * hop..j * hop + frame];
            let mean = seg.iter().sum::<f64>() / frame as f64;
            for (i, v) in input.iter_mut().enumerate() {
                *v = (seg[i] - mean) * hann[i];
            }
            // Lengths match the plan, so this cannot fail.
            let _ = fft.process(&mut input, &mut output);
            output.iter().map(|c| c.norm_sqr()).collect()
        })
        .collect();
    let tail_from = frames - (frames / 4).max(2);
    let lines = frame / 2 + 1;
    let mut last = 0usize;
    for k in 1..lines {
        let mut tail: Vec<f64> = power[tail_from..].iter().map(|p| p[k]).collect();
        tail.sort_by(f64::total_cmp);
        let floor = tail[tail.len() / 2];
        let start = power[..3].iter().map(|p| p[k]).fold(0.0, f64::max);
        if floor <= 0.0 || start < SIGNIFICANT * floor {
            continue;
        }
        // Three frames together: one frame's noise power exceeds ten times its median
        // once in a thousand frames, three frames' mean almost never.
        let rings = (0..frames - 2)
            .rposition(|j| {
                (power[j][k] + power[j + 1][k] + power[j + 2][k]) / 3.0 > AUDIBLE * floor
            })
            .unwrap_or(0);
        last = last.max(rings);
    }
    if last >= tail_from {
        return None;
    }
    Some(((last * hop + frame) as f64) / sample_rate_hz)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two decays in white noise: a strong one at 2 kHz that is gone in 0.1 s and a weak one
    /// at 40 Hz (σ = 2.5 1/s) that rings for seconds; the ringing time follows the weak one
    /// (and the strong one's broadband first frame, gone into the noise at once, does not
    /// count).
    #[test]
    fn the_longest_ringing_component_sets_the_time() {
        let fs = 8192.0;
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut noise = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let x: Vec<f64> = (0..(8.0 * fs) as usize)
            .map(|i| {
                let t = i as f64 / fs;
                let pi2 = 2.0 * std::f64::consts::PI;
                (-60.0 * t).exp() * (pi2 * 2000.0 * t).sin()
                    + 0.05 * (-2.5 * t).exp() * (pi2 * 40.0 * t).sin()
                    + 1e-4 * noise()
            })
            .collect();
        let t = ringing_time_s(&x, fs).expect("decays within the record");
        // The 40 Hz line of a 512-sample Hann frame starts (A N / 4)² = 41 over a noise
        // floor σ² Σw² = 1.6e-7 (uniform noise, σ = 1e-4/√12): 84 dB, 74 dB above the
        // 10 dB threshold, which its power (decaying at 2σ = 5 1/s, 21.7 dB/s) crosses after
        // 3.4 s; within a frame of that.
        assert!((3.0..3.9).contains(&t), "{t} s");
    }
}
