//! `peaks` with its default method, the modal estimator: the JSON contract of issue 16
//! (`frequencies_hz`, `damping_ratios`, `recordings` kept; `modes` with shapes in the same
//! order), `--count`, response-only recordings with several hits, and the peak picker where
//! the estimator cannot run.
mod common;

const FILES: [&str; 3] = [
    "recordings/exciter/hit-A.csv",
    "recordings/exciter/hit-B.wav",
    "recordings/exciter/hit-C.wav",
];

#[test]
fn the_json_gives_modes_with_shapes_named_by_recording_and_channel_in_table_order() {
    let mut args = vec!["peaks"];
    args.extend(FILES);
    args.extend(["--fmax", "1000", "--format", "json"]);
    let v = common::cli_json(&args);
    assert_eq!(v["method"], "lscf");
    let f = v["frequencies_hz"].as_array().unwrap();
    let z = v["damping_ratios"].as_array().unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(f.len(), 5);
    assert_eq!(v["recordings"].as_array().unwrap().len(), 3);
    for ((m, f), z) in modes.iter().zip(f).zip(z) {
        assert_eq!(m["frequency_hz"], *f);
        assert_eq!(m["damping_ratio"], *z);
        let shape = m["shape"].as_array().unwrap();
        let recordings: Vec<&str> = shape
            .iter()
            .map(|c| c["recording"].as_str().unwrap())
            .collect();
        // The paths as given on the command line, one component per recording's channel.
        assert_eq!(recordings, FILES);
        assert!(shape
            .iter()
            .all(|c| c["channel"] == "acceleration" && c["re"].is_f64() && c["im"].is_f64()));
        assert!(m["mpc"].as_f64().unwrap() > 0.99);
    }
}

#[test]
fn count_keeps_the_modes_that_stand_out_most_in_frequency_order() {
    let mut args = vec!["peaks"];
    args.extend(FILES);
    args.extend(["--fmax", "1000", "--format", "json"]);
    let all = common::cli_json(&args);
    args.extend(["--count", "3"]);
    let three = common::cli_json(&args);
    let modes = three["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let mut standing: Vec<f64> = all["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["peak_to_misfit"].as_f64().unwrap())
        .collect();
    standing.sort_by(|a, b| b.total_cmp(a));
    for m in modes {
        assert!(m["peak_to_misfit"].as_f64().unwrap() >= standing[2]);
    }
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] < w[1]), "{f:?}");
}

/// hit-A.csv without its force column: three hits seen only by the accelerometer.
fn response_only(dir: &std::path::Path) -> std::path::PathBuf {
    let wav = common::repo("recordings/exciter/hit-A.csv");
    let text = std::fs::read_to_string(wav).unwrap();
    let mut out = String::new();
    for l in text.lines() {
        let cols: Vec<&str> = l.split(',').collect();
        out.push_str(&format!("{},{}\n", cols[0], cols[2]));
    }
    let path = dir.join("response-only.csv");
    std::fs::write(&path, out).unwrap();
    path
}

#[test]
fn a_response_only_recording_gives_every_hit_and_the_modes_from_its_free_decays() {
    let dir = tempfile::tempdir().unwrap();
    let path = response_only(dir.path());
    let v = common::cli_json(&[
        "peaks",
        path.to_str().unwrap(),
        "--fmax",
        "1000",
        "--format",
        "json",
    ]);
    assert_eq!(v["recordings"][0]["hits"], 3, "{}", v["recordings"][0]);
    assert_eq!(v["lscf"]["response_only"], true);
    let f = common::floats(&v["frequencies_hz"]);
    assert_eq!(f.len(), 5, "{f:?}");
    for (g, t) in f.iter().zip([103.1, 173.4, 232.8, 389.1, 610.9]) {
        assert!((g - t).abs() / t < 5e-4, "{t} Hz found at {g}");
    }
}

#[test]
fn recordings_with_and_without_a_force_get_the_peak_pickers_modes_and_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let path = response_only(dir.path());
    let (code, out, err) = common::cli(&[
        "peaks",
        FILES[2],
        path.to_str().unwrap(),
        "--fmax",
        "1000",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("the modal estimator cannot run") && err.contains("peak picker"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert!(v.get("method").is_none() && v.get("lscf").is_none());
    assert_eq!(v["frequencies_hz"].as_array().unwrap().len(), 5);
}

#[test]
fn the_modes_resynthesise_each_frf_within_a_few_percent_and_the_plot_shows_it() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("resynthesis.svg");
    let mut args = vec!["peaks"];
    args.extend(FILES);
    let svg_arg = svg.to_str().unwrap().to_string();
    args.extend([
        "--fmax",
        "1000",
        "--format",
        "json",
        "--resynthesis",
        &svg_arg,
    ]);
    let v = common::cli_json(&args);
    let fit = v["lscf"]["fit"].as_array().unwrap();
    assert_eq!(fit.len(), 3);
    for (x, file) in fit.iter().zip(FILES) {
        assert_eq!(x["recording"], file);
        // 40 dB recordings: the model of five modes and two residuals leaves the noise, a
        // few per cent of |H| over the band.
        let e = x["error_pct"].as_f64().unwrap();
        assert!(e > 0.0 && e < 5.0, "{file}: {e} %");
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("<svg") && text.contains("resynthesis") && text.contains("% error"));
}

#[test]
fn records_cut_short_by_close_hits_are_said_to_limit_the_line_spacing() {
    // ζ 0.1 % at 103 Hz rings for seconds; ten hits 0.55 s apart leave half a second each.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("close-hits.wav");
    let (code, _, err) = common::cli(&[
        "synth",
        common::repo("models/exciter.toml").to_str().unwrap(),
        "--hit",
        "0.02",
        "--response",
        "3.12",
        "--damping",
        "0.001",
        "--duration",
        "6",
        "--hits",
        "10",
        "--noise-db",
        "50",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let (code, _, err) = common::cli(&["peaks", out.to_str().unwrap(), "--fmax", "700"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("as the time between hits allows") && err.contains("Hz apart"),
        "{err}"
    );
}
