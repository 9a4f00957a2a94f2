//! The settings that library messages ask the caller to give or change, named once.
//!
//! The library speaks of its own inputs: a message that wants the sample rate says
//! "give `sample_rate`", with the key that campaign files and the Python package use. A front
//! end may name the settings in its own words, once, before any message is made
//! ([`name_settings_as`]): the command line installs its flags, so the same message reaches a
//! terminal as "give --sample-rate". Messages are formatted with those words when they are
//! made; nothing rewrites text afterwards (a channel named `force` stays `force`).

use std::fmt;
use std::sync::OnceLock;

static NAMER: OnceLock<fn(Setting) -> &'static str> = OnceLock::new();

/// Names every setting in messages by `namer` from now on (a front end calls this once at
/// start-up; later calls are ignored). Without it, a setting is its [`Setting::key`] in
/// backticks.
pub fn name_settings_as(namer: fn(Setting) -> &'static str) {
    let _ = NAMER.set(namer);
}

/// A setting a message refers to. `Display` writes its key in backticks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    /// Sample rate of a file that does not state it, Hz.
    SampleRate,
    /// Unit of a text file's time column.
    TimeUnit,
    /// Which channel is the hammer force.
    Force,
    /// Which channels (or, for a synthetic test, which point) are the response.
    Response,
    /// A channel's sensitivity factor.
    Scale,
    /// Lower end of the analysed band, Hz.
    Fmin,
    /// Upper end of the analysed band, Hz.
    Fmax,
    /// Least prominence of a peak, dB.
    MinProminence,
    /// Least height of a peak above the noise floor, dB.
    MinHeight,
    /// An override of a rotor-file number by its path.
    Set,
    /// The parameters to identify.
    Free,
    /// The search bounds of an identified parameter.
    Bounds,
    /// The measured frequencies an identification fits.
    Measured,
    /// FE element length, m.
    ElementLength,
    /// Number of points of a scan.
    Points,
    /// Hit position of a synthetic test, m.
    Hit,
    /// Modal damping ratios of a synthetic test.
    Damping,
    /// Positions on the shaft where a mode shape is evaluated, m.
    At,
    /// How measured and model modes are paired in an identification.
    Pairing,
    /// What an identification minimises.
    Objective,
    /// Weight of the shape residuals against the frequency errors in an identification.
    ShapeWeight,
    /// Number of starts of an identification.
    Starts,
}

impl Setting {
    /// Every setting.
    pub const ALL: [Setting; 22] = [
        Setting::SampleRate,
        Setting::TimeUnit,
        Setting::Force,
        Setting::Response,
        Setting::Scale,
        Setting::Fmin,
        Setting::Fmax,
        Setting::MinProminence,
        Setting::MinHeight,
        Setting::Set,
        Setting::Free,
        Setting::Bounds,
        Setting::Measured,
        Setting::ElementLength,
        Setting::Points,
        Setting::Hit,
        Setting::Damping,
        Setting::At,
        Setting::Pairing,
        Setting::Objective,
        Setting::ShapeWeight,
        Setting::Starts,
    ];

    /// The library's name for it (the campaign file's key where it has one).
    pub fn key(self) -> &'static str {
        match self {
            Setting::SampleRate => "sample_rate",
            Setting::TimeUnit => "time_unit",
            Setting::Force => "force",
            Setting::Response => "response",
            Setting::Scale => "scale",
            Setting::Fmin => "fmin",
            Setting::Fmax => "fmax",
            Setting::MinProminence => "min_prominence",
            Setting::MinHeight => "min_height",
            Setting::Set => "set",
            Setting::Free => "free",
            Setting::Bounds => "bounds",
            Setting::Measured => "measured",
            Setting::ElementLength => "element_length",
            Setting::Points => "points",
            Setting::Hit => "hit",
            Setting::Damping => "damping",
            Setting::At => "at",
            Setting::Pairing => "pairing",
            Setting::Objective => "objective",
            Setting::ShapeWeight => "shape_weight",
            Setting::Starts => "starts",
        }
    }
}

impl fmt::Display for Setting {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match NAMER.get() {
            Some(namer) => f.write_str(namer(*self)),
            None => write!(f, "`{}`", self.key()),
        }
    }
}
