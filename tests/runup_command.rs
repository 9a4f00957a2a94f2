//! `rotormodal runup` end to end on the shipped coast-down (recordings/exciter-runup/, made by
//! `synth --runup` from the exciter's model): the file regenerates byte for byte, the
//! measured critical speeds sit within 0.2 % of the model's, the fitted unbalance is the one
//! put in, the figures are written, and bad input gets a clear error with exit code 2.
mod common;
use common::{cli, cli_json, repo};

const RECORDING: &str = "recordings/exciter-runup/coastdown.wav";
const DAMPING: [&str; 4] = ["--set", "stations.0.c_w=3e6", "--set", "stations.1.c_w=3e6"];

#[test]
fn the_shipped_coastdown_is_regenerated_sample_for_sample_by_its_readme_command() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("coastdown.wav");
    let readme = std::fs::read_to_string(repo("recordings/exciter-runup/README.md")).unwrap();
    let line = readme
        .lines()
        .find(|l| l.starts_with("rotormodal synth"))
        .expect("the README gives the command");
    let mut args: Vec<String> = line.split_whitespace().skip(1).map(String::from).collect();
    let o = args.iter().position(|a| a == "--out").unwrap();
    args[o + 1] = out.display().to_string();
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = cli(&refs);
    assert_eq!(code, Some(0), "{err}");
    let made = std::fs::read(&out).unwrap();
    let shipped = std::fs::read(repo(RECORDING)).unwrap();
    common::assert_same_wav(&made, &shipped);
}

#[test]
fn the_exciter_coastdown_finds_the_models_critical_within_a_fifth_of_a_percent() {
    let dir = tempfile::tempdir().unwrap();
    let plots = dir.path().join("fig");
    let p = plots.display().to_string();
    let mut args = vec![
        "runup",
        RECORDING,
        "--probes",
        "x@2.95,y@2.95",
        "--orders",
        "1,2",
        "--operating-rpm",
        "3000",
        "--rotor",
        "models/exciter-bearings.toml",
        "--against",
        "--unbalance",
        "2.2105",
        "--plot",
        &p,
        "--format",
        "json",
    ];
    args.extend(DAMPING);
    let v = cli_json(&args);
    let r = &v["runups"][0];
    assert_eq!(r["tach"]["repairs"]["missing"], 1);
    assert_eq!(r["tach"]["repairs"]["doubled"], 1);
    let pt = &r["channels"][0]["points"][100];
    assert!(pt["speed_rpm"].as_f64().unwrap() > 600.0);
    assert_eq!(pt["orders"][1]["order"], 2.0);
    assert!(pt["orders"][0]["amplitude"].is_f64() && pt["orders"][0]["phase_deg"].is_f64());
    // One critical (the forward first bending mode) seen by each of the four probes, with
    // its AF; noise bumps low on a flank may be listed beside it without an AF and with a
    // note (docs/runup.md, known weaknesses), and are not asserted.
    let crit: Vec<&serde_json::Value> = r["critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["amplification_factor"].is_f64())
        .collect();
    assert_eq!(crit.len(), 4, "{crit:#?}");
    for c in crit {
        assert_eq!(c["order"], 1.0);
        let err = c["model_error_pct"].as_f64().unwrap();
        assert!(err.abs() < 0.2, "{}: {err} %", c["channel"]);
        let af = c["amplification_factor"].as_f64().unwrap();
        eprintln!(
            "exciter coast-down {}: {} rpm against the model's {} ({err:.3} %), AF {af:.2}",
            c["channel"], c["speed_rpm"], c["model_rpm"]
        );
        assert!(c["amplification_factor_se"].as_f64().unwrap() < 0.1 * af);
        assert!(c["half_power_rpm"][0].as_f64().unwrap() < c["speed_rpm"].as_f64().unwrap());
        assert!(c["required_margin_pct"].is_f64() && c["separation_margin_pct"].is_f64());
        assert_eq!(c["margin"], "met");
    }
    // The model's response is linear in the unbalance: the least-squares one is the one put
    // in (0.002 kg m at 30°) to the noise's and the tracking's error.
    for b in r["against"]["bode"].as_array().unwrap() {
        let u = b["unbalance_kg_m"].as_f64().unwrap();
        assert!((u / 0.002 - 1.0).abs() < 0.01, "{b:#?}");
        assert!((b["unbalance_angle_deg"].as_f64().unwrap() - 30.0).abs() < 1.0);
        assert!(b["residual_pct"].as_f64().unwrap() < 3.0);
    }
    for f in ["bode", "polar", "order-map", "whirl", "campbell"] {
        let svg = std::fs::read_to_string(plots.join(format!("coastdown-{f}.svg"))).unwrap();
        assert!(svg.contains("plot-area"), "{f}");
    }
}

fn noise_csv(dir: &std::path::Path) -> String {
    let mut g = common::gaussian(common::seed(7));
    let mut s = String::from("time_s,a,b\n");
    for k in 0..4000 {
        s.push_str(&format!("{},{},{}\n", k as f64 / 1000.0, g(), g()));
    }
    let p = dir.join("noise.csv");
    std::fs::write(&p, s).unwrap();
    p.display().to_string()
}

#[test]
fn an_unusable_tachometer_and_missing_channels_are_clear_errors_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let f = noise_csv(dir.path());
    let (code, _, err) = cli(&["runup", &f]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("no tachometer channel") && err.contains("--tach"),
        "{err}"
    );
    let (code, _, err) = cli(&["runup", &f, "--tach", "a"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("tachometer channel `a`: unusable"), "{err}");
    let (code, _, err) = cli(&["runup", &f, "--tach", "nosuch"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("nosuch"), "{err}");
    let (code, _, err) = cli(&["runup", RECORDING, "--probes", "x@2.95,z"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--probes") && err.contains("y@2.95"), "{err}");
    let (code, _, err) = cli(&["runup", RECORDING, "--against"]);
    assert_eq!(code, Some(2), "{err}");
}

/// The coast-down was made with k_w = 1e9 N/m at both bearings; the drive-end one starts
/// 50 % off. The first critical moves by only 0.035 % per 1 % of this stiffness (a shaft
/// bending mode on stiff bearings), so 2 % of stiffness is 0.07 % (1.5 rpm) of critical speed:
/// the model's quantity must be what the probes measure, the peak of its unbalance response at
/// each probe (the crossing of the order line differs from those by up to 0.09 %: 4.8 % off in
/// stiffness). Asserted: within 2 % and within two of the fit's standard errors.
#[test]
fn identify_takes_the_measured_criticals_and_brings_the_bearing_stiffness_back_within_two_percent()
{
    let dir = tempfile::tempdir().unwrap();
    let mut args = vec![
        "runup",
        RECORDING,
        "--rotor",
        "models/exciter-bearings.toml",
        "--against",
        "--unbalance",
        "2.2105",
        "--format",
        "json",
    ];
    args.extend(DAMPING);
    let (code, json, err) = cli(&args);
    assert_eq!(code, Some(0), "{err}");
    let measured = dir.path().join("runup.json");
    std::fs::write(&measured, json).unwrap();
    let m = measured.display().to_string();
    args = vec![
        "identify",
        "models/exciter-bearings.toml",
        "--set",
        "stations.0.k_w=1.5e9",
        "--measured",
        &m,
        "--free",
        "stations.0.k_w",
        "--format",
        "json",
    ];
    args.extend(DAMPING);
    let v = cli_json(&args);
    let p = &v["parameters"][0];
    let (k, se) = (p["value"].as_f64().unwrap(), p["se"].as_f64().unwrap());
    assert!(v["converged"].as_bool().unwrap());
    eprintln!(
        "k_w from the measured criticals: {k:.5e} ± {se:.2e} N/m ({:.3} % off 1e9)",
        100.0 * (k / 1e9 - 1.0)
    );
    assert!((k / 1e9 - 1.0).abs() < 0.02, "{k} ± {se}");
    assert!((k - 1e9).abs() < 2.0 * se, "{k} ± {se}");
    let pairs = v["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 4, "{pairs:?}");
    for q in pairs {
        assert!(q["response_peak"].as_bool().unwrap(), "{q}");
        assert!(q["error_pct"].as_f64().unwrap().abs() < 0.05, "{q}");
    }
}
