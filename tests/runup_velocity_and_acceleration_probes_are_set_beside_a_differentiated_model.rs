//! A run-up measured by velocity pickups or accelerometers is compared with the model's
//! response differentiated to match (the unit says what a channel measures, or --quantity):
//! the fitted unbalance is the one put in and identify brings the bearing stiffness back; a
//! unit that says nothing is said so, not fitted as a displacement. And the model's own
//! limits are stated: an undamped model's run-up is refused naming c_w, its Bode fit says the
//! response at a critical is unbounded, a heavily damped Campbell diagram is drawn, and node
//! positions printed in an error read back.
mod common;
use common::{cli, cli_json};

const DAMPING: [&str; 4] = common::BEARING_DAMPING;
const ROTOR: &str = common::EXCITER_BEARINGS;

fn synth(out: &str, measure: &str, damped: bool) -> (Option<i32>, String) {
    let mut a = common::exciter_coastdown("5", out);
    a.extend(["--measure", measure]);
    if damped {
        a.extend(DAMPING);
    }
    let (code, _, err) = cli(&a);
    (code, err)
}

fn against(file: &str, extra: &[&str]) -> serde_json::Value {
    common::exciter_runup_against(file, extra)
}

/// Rule: the unbalance fitted on every channel within 2 % of the 0.002 kg m put in, for
/// velocity and acceleration (the displacement's is tested in runup_command.rs); identify
/// from the accelerometers' criticals brings k_w back within 2 % and three standard errors
/// (one draw: two would fail one honest draw in twenty; this one stands 2.3 off, the
/// criticals' own bias being half a standard error).
#[test]
fn velocity_and_acceleration_runups_give_back_the_unbalance_and_the_bearing_stiffness() {
    let dir = tempfile::tempdir().unwrap();
    for measure in ["velocity", "acceleration"] {
        let f = dir.path().join(format!("{measure}.csv"));
        let f = f.display().to_string();
        let (code, err) = synth(&f, measure, true);
        assert_eq!(code, Some(0), "{err}");
        let v = against(&f, &[]);
        let r = &v["runups"][0];
        let bode = r["against"]["bode"].as_array().unwrap();
        assert_eq!(bode.len(), 4, "{r}");
        for b in bode {
            let u = b["unbalance_kg_m"].as_f64().unwrap();
            assert!((u / 0.002 - 1.0).abs() < 0.02, "{measure}: {b}");
        }
        for c in r["critical_speeds"].as_array().unwrap() {
            assert_eq!(c["quantity"], measure, "{c}");
        }
        if measure != "acceleration" {
            continue;
        }
        let json = dir.path().join("runup.json");
        std::fs::write(&json, serde_json::to_string(&v).unwrap()).unwrap();
        let j = json.display().to_string();
        let mut a = vec![
            "identify",
            ROTOR,
            "--set",
            "stations.0.k_w=1.5e9",
            "--measured",
            &j,
            "--free",
            "stations.0.k_w",
            "--format",
            "json",
        ];
        a.extend(DAMPING);
        let fit = cli_json(&a);
        let p = &fit["parameters"][0];
        let (k, se) = (p["value"].as_f64().unwrap(), p["se"].as_f64().unwrap());
        assert!((k / 1e9 - 1.0).abs() < 0.02, "{k} ± {se}");
        assert!((k - 1e9).abs() < 3.0 * se, "{k} ± {se}");
    }
}

#[test]
fn a_unit_that_does_not_say_what_a_channel_measures_is_not_fitted_as_a_displacement() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("acc.csv");
    let f = f.display().to_string();
    let (code, err) = synth(&f, "acceleration", true);
    assert_eq!(code, Some(0), "{err}");
    // The same recording with its units replaced by volts.
    let text = std::fs::read_to_string(&f).unwrap().replace("m/s^2", "V");
    std::fs::write(&f, text).unwrap();
    let v = against(&f, &[]);
    let ag = &v["runups"][0]["against"];
    assert!(ag["bode"].as_array().unwrap().is_empty(), "{ag}");
    let notes = ag["notes"].to_string();
    assert!(
        notes.contains("does not say") && notes.contains("--quantity"),
        "{notes}"
    );
    let v = against(&f, &["--quantity", "acceleration"]);
    for b in v["runups"][0]["against"]["bode"].as_array().unwrap() {
        let u = b["unbalance_kg_m"].as_f64().unwrap();
        assert!((u / 0.002 - 1.0).abs() < 0.02, "{b}");
    }
}

#[test]
fn an_undamped_model_is_refused_for_a_runup_and_its_bode_fit_says_why_it_leaves_criticals_out() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("undamped.wav");
    let (code, err) = synth(&f.display().to_string(), "displacement", false);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("c_w") && err.contains("unbounded"), "{err}");
    assert!(!f.exists(), "a file was written");
    // The shipped (damped) coast-down against the model without its damping.
    let v = cli_json(&[
        "runup",
        "recordings/exciter-runup/coastdown.wav",
        "--rotor",
        ROTOR,
        "--against",
        "--unbalance",
        "2.2105",
        "--format",
        "json",
    ]);
    let ag = &v["runups"][0]["against"];
    let notes = ag["notes"].to_string();
    assert!(
        notes.contains("unbounded") && notes.contains("c_w"),
        "{notes}"
    );
    for b in ag["bode"].as_array().unwrap() {
        for m in b["model"].as_array().unwrap() {
            let rpm = m[0].as_f64().unwrap();
            assert!(
                (rpm / 2182.6 - 1.0).abs() > 0.05,
                "fitted at {rpm} rpm: {b}"
            );
        }
    }
}

#[test]
fn a_heavily_damped_campbell_diagram_is_drawn_not_an_internal_error() {
    let mut a = vec![
        "campbell",
        ROTOR,
        "--speeds",
        "0:4500:10",
        "--format",
        "json",
    ];
    a.extend(DAMPING);
    let (code, out, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert!(!v["lines"].as_array().unwrap().is_empty(), "{v}");
}

#[test]
fn every_node_position_an_error_prints_is_accepted_when_typed_back() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.wav").display().to_string();
    let (code, _, err) = cli(&[
        "synth",
        ROTOR,
        "--runup",
        "--rpm",
        "3600:600",
        "--duration",
        "2",
        "--fs",
        "5120",
        "--unbalance",
        "2.2:0.002",
        "--probe-at",
        "2.95",
        "--out",
        &out,
        "--set",
        "stations.0.c_w=3e6",
    ]);
    assert_eq!(code, Some(2), "{err}");
    let list = err
        .split("section end), m: ")
        .nth(1)
        .and_then(|s| s.split(", found").next())
        .unwrap_or_else(|| panic!("{err}"));
    let rotor = common::load(ROTOR, &[("stations.0.c_w", 3e6)]);
    for p in list.split(", ") {
        let x: f64 = p
            .trim()
            .parse()
            .unwrap_or_else(|_| panic!("`{p}` in {err}"));
        let u = rotormodal::model::Unbalance {
            position_m: x,
            amount_kg_m: 1e-3,
            angle_deg: 0.0,
        };
        rotormodal::model::unbalance_response(&rotor, &u, &[x], &[100.0])
            .unwrap_or_else(|e| panic!("{p} printed, refused when typed back: {e}"));
    }
}

/// The X and Y probes of one bearing see the same peak: they read it within their standard
/// errors (they were 1 rpm and 0.9 in AF apart where the noise said 0.1 and 0.06, from the
/// leak of the signal's mirror image into a one-revolution DFT, which turns with the probe's
/// phase). With both bearings' stiffness free the pair is nearly degenerate (the two
/// bearings' peak difference has a minimum near the truth): the fit lies along a curved
/// valley, its linearised standard errors are marked as not describing it (`se_linear`
/// false: one SE along the valley raises χ² by 2.6 and 3.7, not 1), and they still cover
/// the truth within 3.5.
/// Rule: every X/Y pair's critical speeds within 3 combined standard errors, AFs too.
#[test]
fn the_probes_of_one_bearing_agree_within_their_standard_errors_and_identify_covers_the_truth() {
    let dir = tempfile::tempdir().unwrap();
    let v = against("recordings/exciter-runup/coastdown.wav", &[]);
    let c = v["runups"][0]["critical_speeds"]
        .as_array()
        .unwrap()
        .clone();
    for pos in ["0.377", "2.95"] {
        let at = |axis: &str| {
            c.iter()
                .find(|x| x["channel"] == format!("{axis}@{pos}"))
                .unwrap_or_else(|| panic!("{axis}@{pos} in {c:?}"))
                .clone()
        };
        let (x, y) = (at("x"), at("y"));
        for (key, se) in [
            ("speed_rpm", "speed_se_rpm"),
            ("amplification_factor", "amplification_factor_se"),
        ] {
            let d = x[key].as_f64().unwrap() - y[key].as_f64().unwrap();
            let s = x[se].as_f64().unwrap().hypot(y[se].as_f64().unwrap());
            assert!(d.abs() < 3.0 * s, "{pos} {key}: {d} vs se {s}");
        }
    }
    let json = serde_json::to_string(&v).unwrap();
    let m = dir.path().join("runup.json");
    std::fs::write(&m, json).unwrap();
    let m = m.display().to_string();
    let mut a = vec![
        "identify",
        ROTOR,
        "--set",
        "stations.0.k_w=1.5e9",
        "--set",
        "stations.1.k_w=1.5e9",
        "--measured",
        &m,
        "--free",
        "stations.0.k_w,stations.1.k_w",
        "--format",
        "json",
    ];
    a.extend(DAMPING);
    let v = cli_json(&a);
    for p in v["parameters"].as_array().unwrap() {
        let (k, se) = (p["value"].as_f64().unwrap(), p["se"].as_f64().unwrap());
        assert!((k - 1e9).abs() < 3.5 * se, "{p}");
        assert_eq!(p["se_linear"], false, "{p}");
    }
}
