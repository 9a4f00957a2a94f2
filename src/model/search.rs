//! The vocabulary of a root search: where to look, what was found, which way the rotor whirls.

/// The most modes a [`SearchLimit::Count`] may ask for. The search's cost grows with the
/// square of the count (each root's bracket is bisected on a mesh fine enough for the highest
/// one: 100 modes of the exciter take 0.15 s, 300 take 1 s), and a beam's thousandth mode lies
/// far beyond the frequencies where Timoshenko theory describes a real rotor; a larger count
/// is refused rather than left to run for hours. A band ([`SearchLimit::Band`]) holding more
/// is refused too, its modes counted (Sylvester's law) before any is located.
pub const MAX_MODE_COUNT: usize = 1000;

/// [`ModelError::Invalid`] for a count outside 1 to [`MAX_MODE_COUNT`].
pub(crate) fn check_count(count: usize) -> Result<(), super::ModelError> {
    if (1..=MAX_MODE_COUNT).contains(&count) {
        Ok(())
    } else {
        Err(super::ModelError::invalid(
            "count",
            format!("1 to {MAX_MODE_COUNT} modes (for more, a band: --fmax)"),
            count,
        ))
    }
}

/// Where to look for natural frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchLimit {
    /// Every flexible mode in `[fmin_hz, fmax_hz]`.
    Band {
        /// Lower end, Hz.
        fmin_hz: f64,
        /// Upper end, Hz.
        fmax_hz: f64,
    },
    /// The first `count` flexible modes (1 to [`MAX_MODE_COUNT`]), searching upward (at most
    /// to `fmax_hz`, if given).
    Count {
        /// How many.
        count: usize,
        /// Where the search stops even if fewer were found, Hz.
        fmax_hz: Option<f64>,
    },
}

/// The result of a root search.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalFrequencies {
    /// Flexible natural frequencies, ascending, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Rigid-body modes (zero frequency), counted and not listed.
    pub rigid_body_modes: usize,
    /// Modes the search asked for but did not find below the upper limit.
    pub missing: usize,
    /// Upper frequency searched, Hz.
    pub searched_to_hz: f64,
}

/// Direction of whirl relative to the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// The orbit turns with the spin.
    Forward,
    /// The orbit turns against the spin.
    Backward,
}

impl Whirl {
    /// The signed spin γ of the field equations: +Ω forward, −Ω backward.
    pub(crate) fn signed(self, spin_rad_s: f64) -> f64 {
        match self {
            Whirl::Forward => spin_rad_s,
            Whirl::Backward => -spin_rad_s,
        }
    }

    /// `forward` or `backward`.
    pub fn name(self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
        }
    }
}
