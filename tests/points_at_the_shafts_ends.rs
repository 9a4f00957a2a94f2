//! A point written at the shaft's end in the file's precision is on the shaft (3.14 m on the
//! 3140 mm exciter, 0 at its left end), one a measurable distance beyond it is refused: in
//! the library call Python's `Rotor.shapes_at` makes, in `modes --at` and in a campaign's
//! `[points]`. The rule (`rotormodal::model::end_tolerance_m`): half a unit in the point's last
//! stated decimal, at most half a millimetre.
mod common;
use rotormodal::model::{end_tolerance_m, ExactSolver, RotorPoint};

/// (position as written, on the shaft?) for the exciter's 3.140 m shaft.
const CASES: [(&str, bool); 8] = [
    ("3.14", true),
    ("0", true),
    ("3.1400004", false),
    ("3.1401", false),
    ("3.141", false),
    ("3.15", false),
    ("-0.001", false),
    ("-0.0001", false),
];

#[test]
fn the_tolerance_is_half_the_last_stated_decimal_at_most_half_a_millimetre() {
    assert_eq!(end_tolerance_m(3.1401), 0.5e-4);
    assert_eq!(end_tolerance_m(3.15), 0.5e-3);
    assert_eq!(end_tolerance_m(3.1400004), 0.5e-7);
    assert!((end_tolerance_m(3.0) - 0.5e-3).abs() < 1e-18);
}

#[test]
fn the_library_call_python_makes_takes_the_ends_and_refuses_beyond() {
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 1)[0];
    for (x, on) in CASES {
        let at = [RotorPoint::shaft(x.parse().unwrap())];
        let r = solver.mode_shape_at_points(f, 300, &at);
        assert_eq!(r.is_ok(), on, "{x}: {:?}", r.err());
    }
}

#[test]
fn modes_at_takes_the_ends_and_refuses_beyond() {
    for (x, on) in CASES {
        let at = format!("--at={x}");
        let (code, _, err) = common::cli(&["modes", "models/exciter.toml", "--count", "1", &at]);
        assert_eq!(code, Some(if on { 0 } else { 2 }), "{x}: {err}");
    }
}

#[test]
fn a_point_stated_to_the_centimetre_is_on_a_shaft_that_ends_within_half_a_millimetre_of_it() {
    // The first section 0.4 mm shorter: the shaft ends at 3.1396 m. `3.14` (± 5 mm as written)
    // is on its end; `3.1401` (± 0.05 mm) is 0.5 mm beyond and refused. With the former fixed
    // 1 nm both were refused.
    for (x, code) in [("3.14", 0), ("3.1401", 2)] {
        let at = format!("--at={x}");
        let (c, _, err) = common::cli(&[
            "modes",
            "models/exciter.toml",
            "--set",
            "shaft.sections.0.length=281.6",
            "--count",
            "1",
            &at,
        ]);
        assert_eq!(c, Some(code), "{x}: {err}");
    }
}

#[test]
fn a_campaign_takes_a_point_at_the_end_and_refuses_one_beyond() {
    let dir = tempfile::tempdir().unwrap();
    for (x, on) in [("3.14", true), ("3.141", false)] {
        let campaign = dir.path().join("test.toml");
        std::fs::write(
            &campaign,
            format!(
                "rotor = \"{}\"\n[points]\nA = 0.02\nE = {x}\n[[recordings]]\nfile = \"{}\"\nhit = \"A\"\nresponse = \"E\"\n[signal]\nfmax = 1000.0\n",
                common::repo("models/exciter.toml").display(),
                common::repo("recordings/exciter/hit-A.csv").display()
            ),
        )
        .unwrap();
        let (code, _, err) = common::cli(&["run", campaign.to_str().unwrap(), "--format", "json"]);
        if on {
            assert_eq!(code, Some(0), "{x}: {err}");
        } else {
            assert_eq!(code, Some(2), "{x}: {err}");
            assert!(err.contains("points.E"), "{err}");
        }
    }
}
