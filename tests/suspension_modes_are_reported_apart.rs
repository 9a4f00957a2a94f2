//! A free-free test's suspension modes (the rotor bouncing on its soft supports) are reported
//! apart from the flexible modes: `suspension_modes`, with their ratio to the first flexible
//! mode, a warning above 0.1, and a line under Table 2; never in Table 2 (on main a bounce
//! was missing from every table). Rule (every seed of three): one suspension mode
//! within 3 % of the bounce, its ratio to the first flexible mode (103.1 Hz) within 3 %, no
//! mode under 50 Hz in Table 2, every flexible mode within 0.1 %.
#[path = "common/background.rs"]
mod background;
mod common;
use background::{estimate_with, every_mode_found, listed, peaks_under_30_hz, Added, Mode, BASE};
use rotormodal::report::{peaks, Format};
use rotormodal::signal::analysis::combine_files;
use rotormodal::signal::analysis::ChainOptions;

fn check(bounce_hz: f64, warned: bool) {
    let mut modes: Vec<Mode> = vec![(bounce_hz, 0.02, [1.0, 1.0, 1.0])];
    modes.extend_from_slice(BASE);
    for n in 1..=3 {
        let seed = common::seed(n);
        let (files, e) = estimate_with(
            &modes,
            &[2],
            &Added::default(),
            seed,
            &ChainOptions::default(),
        );
        let list = listed(&e);
        assert!(every_mode_found(&e, BASE, 1e-3), "seed {seed}: {list:?}");
        assert!(
            e.modes.iter().all(|m| m.frequency_hz > 50.0),
            "seed {seed}: {list:?}"
        );
        let s = &e.set_aside.suspension_modes;
        let low: Vec<String> = files
            .iter()
            .flat_map(|f| f.channels.iter().flat_map(|c| c.peaks.iter()))
            .filter(|p| p.frequency_hz < 30.0)
            .map(|p| format!("{:.2}", p.frequency_hz))
            .collect();
        assert_eq!(
            s.len(),
            1,
            "seed {seed}: {s:?}; the peak picker's peaks under 30 Hz: {low:?}"
        );
        let ratio = bounce_hz / 103.1;
        assert!(
            (s[0].frequency_hz - bounce_hz).abs() <= 0.03 * bounce_hz
                && (s[0].ratio_to_first_flexible - ratio).abs() <= 0.03 * ratio,
            "seed {seed}: {s:?}"
        );
        assert_eq!(
            !e.set_aside.warnings.is_empty(),
            warned,
            "seed {seed}: {:?}",
            e.set_aside.warnings
        );
        let text = peaks::render_with(&files, &combine_files(&files, None), Some(&e), Format::Text)
            .unwrap();
        assert!(text.contains("Suspension modes"), "{text}");
        let json: serde_json::Value = serde_json::from_str(
            &peaks::render_with(&files, &combine_files(&files, None), Some(&e), Format::Json)
                .unwrap(),
        )
        .unwrap();
        assert_eq!(json["suspension_modes"].as_array().map(Vec::len), Some(1));
        eprintln!("seed {seed}: {s:?}");
    }
}

#[test]
fn a_bounce_at_4_hz_is_a_suspension_mode_not_a_flexible_one() {
    check(4.0, false);
}

/// Fails: neither the estimator nor the peak picker sees a 1.6 Hz bounce (ζ 2 %) in these
/// records (no peak under 30 Hz, whether the records are left to the chain or set to 3.9 s):
/// the signal chain's record and window leave it unresolved, upstream of the suspension rule.
#[test]
#[ignore = "the 1.6 Hz bounce is not resolved by the signal chain (issue 27)"]
fn a_bounce_at_1_6_hz_is_a_suspension_mode_not_a_flexible_one() {
    check(1.6, false);
}

#[test]
fn a_suspension_mode_above_a_tenth_of_the_first_flexible_mode_is_warned_about() {
    check(12.0, true);
}

#[test]
fn a_mode_a_cantilevers_ratio_below_the_next_is_flexible_not_a_suspension_mode() {
    // A clamped-free beam's first two modes are (4.694/1.875)² = 6.27 apart: a first mode at
    // 103.1/6.27 = 16.4 Hz, hit and quiet before the hit, stays in the modes (a gap rule of 4
    // took it for a bounce).
    let mut modes: Vec<Mode> = vec![(16.44, 0.01, [1.0, 0.7, 0.4])];
    modes.extend_from_slice(BASE);
    for n in 1..=3 {
        let seed = common::seed(n);
        let (_, e) = estimate_with(
            &modes,
            &[2],
            &Added::default(),
            seed,
            &ChainOptions::default(),
        );
        let list = listed(&e);
        assert!(every_mode_found(&e, &modes, 1e-3), "seed {seed}: {list:?}");
        assert!(
            e.set_aside.suspension_modes.is_empty(),
            "seed {seed}: {:?}",
            e.set_aside.suspension_modes
        );
    }
}

/// A clean record (noise 60 dB under the peak) of a rotor still bouncing at 4 Hz from a knock
/// before the record began (its ring 60 dB under the response's peak at the record's start,
/// 22–25 dB over the floor in the quiet stretch before the first hit): the hits raise it far
/// over that level, so it is a suspension mode, not the background's (main filed such a
/// bounce under "poles the force does not excite … less than 10 dB over the noise" beside its
/// own figure, 104.6 dB). Rule (every seed of three): the line there before the hit, one
/// suspension mode within 3 % of 4 Hz, nothing set aside under 10 Hz, and every pole set
/// aside stands under the level its sentence states.
#[test]
fn a_bounce_still_ringing_from_an_earlier_knock_is_a_suspension_mode() {
    use rotormodal::modal::excitation_screen::{
        UnexcitedReason, MIN_PEAK_TO_NOISE, MIN_RAISE_OVER_BEFORE,
    };
    let mut modes: Vec<Mode> = vec![(4.0, 0.02, [1.0, 1.0, 1.0])];
    modes.extend_from_slice(BASE);
    let added = Added {
        ring: Some((4.0, 0.02, 60.0)),
        noise_db: Some(60.0),
        ..Added::default()
    };
    for n in 1..=3 {
        let seed = common::seed(n);
        let (files, e) = estimate_with(&modes, &[2], &added, seed, &ChainOptions::default());
        let s = &e.set_aside;
        let low = peaks_under_30_hz(&files);
        let raise = rotormodal::modal::excitation_screen::line_to_noise(4.0, &files)
            .map(|z| 10.0 * z.log10());
        let backgrounds: Vec<_> = files.iter().filter_map(|f| f.background.as_ref()).collect();
        let before = rotormodal::modal::stationary_lines::evidence(&backgrounds, 4.0)
            .map(|e| 10.0 * (e.before / e.floor).log10());
        // The case main misfiled: the line there before the hit (6 dB over the floor).
        assert!(
            before.is_some_and(|b| b >= 6.0),
            "seed {seed}: the ring before the hit stands {before:?} dB over the floor"
        );
        eprintln!(
            "seed {seed}: {:?}; set aside {:?}; peaks under 30 Hz {low:?}; the line before the hit {before:?} dB over the floor, H1 at 4 Hz {raise:?} dB over the noise it predicts; modes {:?}",
            s.suspension_modes,
            s.not_excited,
            listed(&e)
        );
        assert!(
            every_mode_found(&e, BASE, 1e-3),
            "seed {seed}: {:?}",
            listed(&e)
        );
        assert!(
            s.suspension_modes.len() == 1
                && (s.suspension_modes[0].frequency_hz - 4.0).abs() <= 0.12,
            "seed {seed}: {:?}; set aside {:?}",
            s.suspension_modes,
            s.not_excited
        );
        assert!(
            s.not_excited.iter().all(|p| p.frequency_hz > 10.0),
            "seed {seed}: {:?}",
            s.not_excited
        );
        for p in &s.not_excited {
            let limit = match p.reason {
                UnexcitedReason::BelowNoise => MIN_PEAK_TO_NOISE,
                UnexcitedReason::ThereBeforeTheHit => MIN_RAISE_OVER_BEFORE,
                UnexcitedReason::NoPeakOutOfTheNoise => continue,
            };
            assert!(
                p.peak_to_noise_db.is_nan() || p.peak_to_noise_db < 10.0 * limit.log10(),
                "seed {seed}: {p:?} contradicts its sentence"
            );
        }
    }
}

/// No bounce in the test, response noise 20 dB under each channel's peak: the noise's own
/// peaks under the first flexible mode are not suspension modes. Rule: no suspension mode in
/// any seed of twenty (ten each in two tests, to run side by side).
fn no_suspension_mode_from_noise(seeds: std::ops::RangeInclusive<u64>) {
    let added = Added {
        noise_db: Some(20.0),
        ..Added::default()
    };
    let mut false_seeds = Vec::new();
    for n in seeds {
        let seed = common::seed(n);
        let (files, e) = estimate_with(BASE, &[2], &added, seed, &ChainOptions::default());
        let low = peaks_under_30_hz(&files);
        eprintln!(
            "seed {seed}: suspension modes {:?}; peaks under 30 Hz {low:?}",
            e.set_aside
                .suspension_modes
                .iter()
                .map(|s| format!("{:.2} Hz ({:?})", s.frequency_hz, s.source))
                .collect::<Vec<_>>()
        );
        if !e.set_aside.suspension_modes.is_empty() {
            false_seeds.push(seed);
        }
    }
    assert!(
        false_seeds.is_empty(),
        "false suspension modes in seeds {false_seeds:?}"
    );
}

#[test]
fn noise_at_20_db_gives_no_suspension_mode_seeds_1_to_10() {
    no_suspension_mode_from_noise(1..=10);
}

#[test]
fn noise_at_20_db_gives_no_suspension_mode_seeds_11_to_20() {
    no_suspension_mode_from_noise(11..=20);
}
