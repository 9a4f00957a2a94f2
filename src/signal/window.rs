//! Windows for hammer tests (force and exponential) and for general use (Hann, flat-top,
//! rectangular). The exponential window multiplies the response by e^{−t/τ}, which adds 1/τ to
//! every mode's decay rate; [`WindowKind::added_decay_rate`] gives it so that damping ratios
//! can be corrected (ζ = (σ_measured − 1/τ)/ω_n).

use std::f64::consts::PI;

/// Window applied to a response channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WindowKind {
    /// No window (a transient that has died out within the record).
    Rectangular,
    /// Hann (raised cosine).
    Hann,
    /// Flat-top (amplitude-true peaks, wide main lobe).
    FlatTop,
    /// e^{−t/τ} with τ such that the window ends at `end_value` (0.01: 1 % at the record end).
    Exponential {
        /// The window's value at the record end, in (0, 1].
        end_value: f64,
    },
}

impl WindowKind {
    /// τ for a record of `duration_s`, if exponential.
    pub fn tau_s(&self, duration_s: f64) -> Option<f64> {
        match *self {
            WindowKind::Exponential { end_value } => Some(duration_s / (1.0 / end_value).ln()),
            _ => None,
        }
    }

    /// The decay rate (1/s) the window adds to every mode.
    pub fn added_decay_rate(&self, duration_s: f64) -> f64 {
        self.tau_s(duration_s).map_or(0.0, |t| 1.0 / t)
    }

    /// The window values for `n` samples at `sample_rate_hz`.
    pub fn values(&self, n: usize, sample_rate_hz: f64) -> Vec<f64> {
        let nn = n.max(2) as f64;
        match *self {
            WindowKind::Rectangular => vec![1.0; n],
            WindowKind::Hann => (0..n)
                .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / (nn - 1.0)).cos())
                .collect(),
            WindowKind::FlatTop => {
                let a = [
                    0.215_578_95,
                    0.416_631_58,
                    0.277_263_158,
                    0.083_578_947,
                    0.006_947_368,
                ];
                (0..n)
                    .map(|i| {
                        let x = 2.0 * PI * i as f64 / (nn - 1.0);
                        a[0] - a[1] * x.cos() + a[2] * (2.0 * x).cos() - a[3] * (3.0 * x).cos()
                            + a[4] * (4.0 * x).cos()
                    })
                    .collect()
            }
            WindowKind::Exponential { .. } => self.values_from_trigger(n, sample_rate_hz, 0),
        }
    }
}

impl WindowKind {
    /// As [`WindowKind::values`], an exponential window starting at sample `trigger` (1 over
    /// the pre-trigger): its decay then starts with the response, so that it scales no FRF but
    /// only adds its decay rate. (Decaying from the record's start, it would scale every
    /// residue by e^(−pre-trigger/τ), 0.5 % with the defaults: a bias in mass-normalised
    /// shapes.) The other windows are symmetric over the record and unchanged.
    pub fn values_from_trigger(&self, n: usize, sample_rate_hz: f64, trigger: usize) -> Vec<f64> {
        match *self {
            WindowKind::Exponential { .. } => {
                let tau = self
                    .tau_s(n as f64 / sample_rate_hz)
                    .unwrap_or(f64::INFINITY);
                (0..n)
                    .map(|i| (-(i.saturating_sub(trigger) as f64) / sample_rate_hz / tau).exp())
                    .collect()
            }
            _ => self.values(n, sample_rate_hz),
        }
    }
}

/// The force window: 1 over the pulse (up to `end` samples), then a short cosine taper to 0,
/// so that noise on the hammer channel after the impact does not enter the FRF.
pub fn force_window(n: usize, end: usize, taper: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if i <= end {
                1.0
            } else if i <= end + taper {
                0.5 + 0.5 * (PI * (i - end) as f64 / taper.max(1) as f64).cos()
            } else {
                0.0
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_window_ends_at_its_end_value_and_adds_its_rate() {
        let w = WindowKind::Exponential { end_value: 0.01 };
        let v = w.values(1001, 1000.0);
        let end = v[1000];
        assert!((end - 0.01f64.powf(1000.0 / 1001.0)).abs() < 1e-12);
        let tau = w.tau_s(1001.0 / 1000.0).unwrap();
        assert!((w.added_decay_rate(1.001) - 1.0 / tau).abs() < 1e-12);
    }
}
