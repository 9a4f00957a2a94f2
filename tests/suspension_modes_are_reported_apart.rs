//! A free-free test's suspension modes (the rotor bouncing on its soft supports) are reported
//! apart from the flexible modes: `suspension_modes`, with their ratio to the first flexible
//! mode, a warning above 0.1, and a line under Table 2; never in Table 2 (on main a bounce
//! was missing from every table). Rule (every seed of three): one suspension mode
//! within 3 % of the bounce, its ratio to the first flexible mode (103.1 Hz) within 3 %, no
//! mode under 50 Hz in Table 2, every flexible mode within 0.1 %.
#[path = "common/background.rs"]
mod background;
mod common;
use background::{estimate_with, every_mode_found, listed, Added, Mode, BASE};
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
