use super::error::SignalError;
use crate::setting::Setting;
use num_complex::Complex64;

/// What a channel measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// The hammer force.
    Force,
    /// A response (acceleration, velocity or displacement).
    Response,
    /// Read but not used.
    Ignored,
}

/// One sampled channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// As the file names it (or `chN`).
    pub name: String,
    /// As stated by the file (or `--scale`d), e.g. "N", "g", "m/s^2"; empty when unknown.
    pub unit: String,
    /// Force, response or ignored.
    pub role: Role,
    /// The samples, in `unit`.
    pub samples: Vec<f64>,
    /// The largest magnitude the acquisition could represent, where the format says (integer
    /// WAV full scale); used for the clipping check.
    pub full_scale: Option<f64>,
}

impl Channel {
    /// A channel as a reader makes it: no role yet (assigned from names and options later),
    /// no known full scale.
    pub fn unassigned(name: String, unit: String, samples: Vec<f64>) -> Channel {
        Channel {
            name,
            unit,
            role: Role::Ignored,
            samples,
            full_scale: None,
        }
    }
}

/// A time recording: equally sampled channels of equal length.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Where it came from (for messages).
    pub source: String,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// The channels, the time column removed.
    pub channels: Vec<Channel>,
    /// Things worth knowing about how the file was read (rounded header values and such).
    pub notes: Vec<String>,
}

/// The highest sample rate a recording may state, Hz. Vibration DAQs sample at up to a few
/// hundred kHz; a rate far above that is a unit or typing error, and the spectra sized from
/// it (lines per Hz of band) would ask for gigabytes: refused, not allocated.
pub const MAX_SAMPLE_RATE_HZ: f64 = 1e7;

/// A stated rate as a user wrote it, in exponent form where the plain digits would run on.
pub(crate) fn shown_rate(hz: f64) -> String {
    if hz.abs() >= 1e9 {
        format!("{hz:e}")
    } else {
        format!("{hz}")
    }
}

impl Recording {
    /// Samples per channel.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, |c| c.samples.len())
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Length, s.
    pub fn duration_s(&self) -> f64 {
        self.len() as f64 / self.sample_rate_hz
    }

    /// The force channel, if any.
    pub fn force(&self) -> Option<&Channel> {
        self.channels.iter().find(|c| c.role == Role::Force)
    }

    /// The response channels.
    pub fn responses(&self) -> impl Iterator<Item = &Channel> {
        self.channels.iter().filter(|c| c.role == Role::Response)
    }

    /// Checks what every consumer relies on: a positive finite rate, channels of equal
    /// length, finite samples, at most one force channel and at least one response.
    ///
    /// # Errors
    /// [`SignalError`] naming the channel that is missing, empty or not finite.
    pub fn validate(&self) -> Result<(), SignalError> {
        let p = &self.source;
        if !(self.sample_rate_hz.is_finite()
            && self.sample_rate_hz > 0.0
            && self.sample_rate_hz <= MAX_SAMPLE_RATE_HZ)
        {
            return Err(SignalError::format(
                p,
                format!(
                    "expected a sample rate above 0 and at most {MAX_SAMPLE_RATE_HZ:e} Hz, found {} Hz",
                    shown_rate(self.sample_rate_hz)
                ),
            ));
        }
        if self.channels.is_empty() {
            return Err(SignalError::format(p, "the recording has no channels"));
        }
        let n = self.len();
        for c in &self.channels {
            if c.samples.len() != n {
                return Err(SignalError::channel(
                    p,
                    &c.name,
                    format!(
                        "expected {n} samples like the other channels, found {}",
                        c.samples.len()
                    ),
                ));
            }
            if let Some(i) = c.samples.iter().position(|x| !x.is_finite()) {
                return Err(SignalError::channel(
                    p,
                    &c.name,
                    format!("sample {i} is {}; expected finite numbers", c.samples[i]),
                ));
            }
        }
        if n < 16 {
            return Err(SignalError::format(
                p,
                format!("expected a recording of at least 16 samples, found {n}"),
            ));
        }
        if self
            .channels
            .iter()
            .filter(|c| c.role == Role::Force)
            .count()
            > 1
        {
            return Err(SignalError::format(
                p,
                format!(
                    "more than one force channel; choose one with {}",
                    Setting::Force
                ),
            ));
        }
        if self.responses().next().is_none() {
            return Err(SignalError::format(
                p,
                format!("no response channel; name one with {}", Setting::Response),
            ));
        }
        Ok(())
    }
}

/// A measured FRF read as such (UFF dataset 58), which goes straight to peak picking.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredFrf {
    /// Its name (from the file's header).
    pub name: String,
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Complex FRF values.
    pub values: Vec<Complex64>,
}
