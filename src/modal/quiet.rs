//! The spectrum of a quiet segment at any frequency ([`Background`](crate::signal::background::Background)):
//! a Hann-windowed projection, whose sidelobes (falling 18 dB per octave) keep the strong
//! modes' lines out of the level measured between them.

use num_complex::Complex64;

/// Offsets, in the segment's bins (fs / length), of the lines whose median is the noise floor
/// beside a frequency: past the Hann window's main lobe (±2 bins) of a line at it.
pub(crate) const FLOOR_BINS: std::ops::RangeInclusive<usize> = 3..=8;

/// Fewest floor lines (both sides, inside (0, Nyquist)) for a floor.
const MIN_FLOOR_LINES: usize = 4;

/// A segment ready for projections: its samples times a Hann window.
pub(crate) struct Segment<'a> {
    samples: &'a [f64],
    window: Vec<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
}

impl<'a> Segment<'a> {
    /// `samples` at `sample_rate_hz`.
    pub fn new(samples: &'a [f64], sample_rate_hz: f64) -> Segment<'a> {
        let n = samples.len();
        let window = (0..n)
            .map(|i| {
                let s = (std::f64::consts::PI * (i as f64 + 0.5) / n as f64).sin();
                s * s
            })
            .collect();
        Segment {
            samples,
            window,
            sample_rate_hz,
        }
    }

    /// The segment's bin spacing, Hz.
    pub fn bin_hz(&self) -> f64 {
        self.sample_rate_hz / self.samples.len().max(1) as f64
    }

    /// Σ x h e^(−iωt) at `f_hz` (a phasor rotated sample by sample, renormalised every 1024
    /// steps against drift).
    pub fn projection(&self, f_hz: f64) -> Complex64 {
        let step = Complex64::from_polar(
            1.0,
            -2.0 * std::f64::consts::PI * f_hz / self.sample_rate_hz,
        );
        let mut z = Complex64::new(1.0, 0.0);
        let mut sum = Complex64::new(0.0, 0.0);
        for (i, (x, h)) in self.samples.iter().zip(&self.window).enumerate() {
            sum += z * (x * h);
            z *= step;
            if i % 1024 == 1023 {
                z /= z.norm();
            }
        }
        sum
    }

    /// The power of a sinusoid's amplitude at `f_hz`: |2 Σ x h e^(−iωt) / Σ h|² (a line of
    /// amplitude A gives A², whatever the segment's length).
    pub fn line_power(&self, f_hz: f64) -> f64 {
        let s: f64 = self.window.iter().sum();
        (2.0 * self.projection(f_hz) / s.max(f64::MIN_POSITIVE)).norm_sqr()
    }

    /// The noise's power per sample at `f_hz` (the two-sided spectrum of a stationary noise:
    /// σ² for white noise of variance σ²), from the lines [`FLOOR_BINS`] bins either side:
    /// |Σ x h e^(−iωt)|² / Σ h², their median over ln 2 (the mean of an exponential variable,
    /// robust to a line among them). `None` with fewer than four lines in (0, Nyquist).
    pub fn noise_power(&self, f_hz: f64) -> Option<f64> {
        let energy: f64 = self.window.iter().map(|h| h * h).sum();
        let nyquist = 0.5 * self.sample_rate_hz;
        let mut p: Vec<f64> = FLOOR_BINS
            .flat_map(|k| [-(k as f64), k as f64])
            .map(|k| f_hz + k * self.bin_hz())
            .filter(|g| *g > self.bin_hz() && *g < nyquist - self.bin_hz())
            .map(|g| self.projection(g).norm_sqr() / energy.max(f64::MIN_POSITIVE))
            .collect();
        if p.len() < MIN_FLOOR_LINES {
            return None;
        }
        p.sort_by(f64::total_cmp);
        let n = p.len();
        let median = if n % 2 == 1 {
            p[n / 2]
        } else {
            0.5 * (p[n / 2 - 1] + p[n / 2])
        };
        Some(median / std::f64::consts::LN_2)
    }

    /// The power per sample at `f_hz` itself (as [`noise_power`](Self::noise_power), over
    /// the lines at f and half a bin either side): a narrowband noise's, which the floor
    /// beside it misses.
    pub fn power_at(&self, f_hz: f64) -> f64 {
        let energy: f64 = self.window.iter().map(|h| h * h).sum();
        [-0.5, 0.0, 0.5]
            .iter()
            .map(|k| self.projection(f_hz + k * self.bin_hz()).norm_sqr())
            .sum::<f64>()
            / (3.0 * energy.max(f64::MIN_POSITIVE))
    }

    /// The floor beside `f_hz` in the units of [`line_power`](Self::line_power): what a
    /// noise-only line there shows on average.
    pub fn floor_line_power(&self, f_hz: f64) -> Option<f64> {
        let s: f64 = self.window.iter().sum();
        let energy: f64 = self.window.iter().map(|h| h * h).sum();
        self.noise_power(f_hz)
            .map(|q| 4.0 * q * energy / (s * s).max(f64::MIN_POSITIVE))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_gives_its_amplitude_squared_and_white_noise_its_variance() {
        let fs = 1000.0;
        let n = 2000;
        let line: Vec<f64> = (0..n)
            .map(|i| 0.3 * (2.0 * std::f64::consts::PI * 50.0 * i as f64 / fs + 0.4).sin())
            .collect();
        let s = Segment::new(&line, fs);
        assert!(
            (s.line_power(50.0) - 0.09).abs() < 1e-6,
            "{}",
            s.line_power(50.0)
        );
        // xorshift noise, uniform on (−√3, √3): variance 1.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let noise: Vec<f64> = (0..n)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                3f64.sqrt() * (2.0 * (state >> 11) as f64 / (1u64 << 53) as f64 - 1.0)
            })
            .collect();
        let q = Segment::new(&noise, fs).noise_power(200.0).unwrap();
        // A median of 12 exponential lines: within a factor 2 of the truth.
        assert!(q > 0.5 && q < 2.0, "{q}");
    }
}
