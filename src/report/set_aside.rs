//! The poles the estimator set aside ([`SetAside`]) as lines under Table 2, for `peaks` and
//! `run`: each with the figures that put it there.

use crate::modal::SetAside;

/// One line per kind of pole set aside (none when nothing was).
pub fn lines(s: &SetAside) -> Vec<String> {
    let mut out = Vec::new();
    let mut fundamentals: Vec<f64> = Vec::new();
    for l in &s.harmonics {
        if !fundamentals.contains(&l.fundamental_hz) {
            fundamentals.push(l.fundamental_hz);
        }
    }
    for f0 in fundamentals {
        let of: Vec<_> = s
            .harmonics
            .iter()
            .filter(|l| l.fundamental_hz == f0)
            .collect();
        let list: Vec<String> = of
            .iter()
            .map(|l| format!("{:.2} (×{})", l.frequency_hz, l.order))
            .collect();
        let lo = of
            .iter()
            .map(|l| l.before_over_floor_db)
            .fold(f64::INFINITY, f64::min);
        let tail = of
            .iter()
            .map(|l| l.tail_to_before_db.abs())
            .fold(0.0, f64::max);
        out.push(format!(
            "Harmonics of {f0:.2} Hz, not modes: {} Hz (before the first hit {lo:.0} dB or more over the noise floor, in the decay tails within {tail:.1} dB of that)",
            list.join(", ")
        ));
    }
    out.extend(unexcited_lines(s));
    if !s.suspension_modes.is_empty() {
        let list: Vec<String> = s
            .suspension_modes
            .iter()
            .map(|m| {
                let z = m
                    .damping_ratio
                    .map_or(String::new(), |z| format!("ζ {:.2} %, ", 100.0 * z));
                format!(
                    "{:.2} Hz ({z}{:.3} of the first flexible mode)",
                    m.frequency_hz, m.ratio_to_first_flexible
                )
            })
            .collect();
        out.push(format!(
            "Suspension modes (rigid body on the suspension, not in Table 2; first flexible mode {:.1} Hz): {}",
            s.suspension_modes[0].first_flexible_hz,
            list.join(", ")
        ));
    }
    out.extend(s.notes.iter().map(|n| format!("Not screened: {n}")));
    out
}

/// One line per reason a pole was set aside as not excited by the force (none when none was).
fn unexcited_lines(s: &SetAside) -> Vec<String> {
    let mut out = Vec::new();
    use crate::modal::excitation_screen::{
        UnexcitedReason, MIN_PEAK_TO_NOISE, MIN_RAISE_OVER_BEFORE,
    };
    let db = |ratio: f64| 10.0 * ratio.log10();
    for (reason, sentence) in [
        (
            UnexcitedReason::BelowNoise,
            format!("Poles the force does not excite, not modes (their peak stands less than {:.0} dB over the noise measured before the first hit)", db(MIN_PEAK_TO_NOISE)),
        ),
        (
            UnexcitedReason::ThereBeforeTheHit,
            format!("Lines below the first flexible mode that were there before the first hit, the background's, not suspension modes (the hit raises their peak less than {:.0} dB over that stretch's level there)", db(MIN_RAISE_OVER_BEFORE)),
        ),
        (
            UnexcitedReason::NoPeakOutOfTheNoise,
            format!("Poles below the first flexible mode without a peak out of the noise in any recording (a false-alarm rate of {:.0} % over the lines searched in all), not suspension modes", 100.0 * crate::modal::suspension::FALSE_ALARM),
        ),
    ] {
        let list: Vec<String> = s
            .not_excited
            .iter()
            .filter(|p| p.reason == reason)
            .map(|p| {
                let coherence = p.channel_coherence_before.map_or(String::new(), |g| {
                    format!(", channels' coherence before the hit {g:.2}")
                });
                let peak = match (reason, p.peak_to_noise_db.is_finite()) {
                    (UnexcitedReason::NoPeakOutOfTheNoise, true) => {
                        format!("highest peak {:.1} dB over the floor", p.peak_to_noise_db)
                    }
                    (UnexcitedReason::NoPeakOutOfTheNoise, false) => {
                        "no peak picked there".to_string()
                    }
                    (_, true) => format!("peak {:.1} dB over the noise", p.peak_to_noise_db),
                    (_, false) => "no force and quiet stretch to compare its peak with".to_string(),
                };
                let mpc = if p.mpc.is_finite() {
                    format!(", MPC {:.3}", p.mpc)
                } else {
                    String::new()
                };
                format!("{:.2} Hz ({peak}{mpc}{coherence})", p.frequency_hz)
            })
            .collect();
        if !list.is_empty() {
            out.push(format!("{sentence}: {}", list.join(", ")));
        }
    }
    out
}
