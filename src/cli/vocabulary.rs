//! The command line's words for the library's settings: where a library message says "give
//! `sample_rate`" to a campaign file's or a script's user, the terminal shows "give
//! --sample-rate" (installed by [`use_flags`] before any work).

use rotormodal::setting::{name_settings_as, Setting};

/// From now on, library messages name settings by their flags.
pub fn use_flags() {
    name_settings_as(flag);
}

/// The flag that gives `s`.
fn flag(s: Setting) -> &'static str {
    match s {
        Setting::SampleRate => "--sample-rate",
        Setting::TimeUnit => "--time-unit",
        Setting::Force => "--force",
        Setting::Response => "--response",
        Setting::Scale => "--scale",
        Setting::Fmin => "--fmin",
        Setting::Fmax => "--fmax",
        Setting::MinProminence => "--min-prominence",
        Setting::MinHeight => "--min-height",
        Setting::Set => "--set",
        Setting::Free => "--free",
        Setting::Bounds => "--bounds",
        Setting::Measured => "--measured",
        Setting::ElementLength => "--element-length",
        Setting::Points => "--points",
        Setting::Hit => "--hit",
        Setting::Damping => "--damping",
        Setting::At => "--at",
        Setting::Pairing => "--pairing",
        Setting::Objective => "--objective",
        Setting::ShapeWeight => "--shape-weight",
        Setting::Starts => "--starts",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flag_is_a_long_option_spelt_from_its_key() {
        for s in Setting::ALL {
            assert_eq!(flag(s), format!("--{}", s.key().replace('_', "-")));
        }
    }
}
