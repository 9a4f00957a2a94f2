//! A text recording's first column as exports write it: ISO 8601 timestamps with a zone (`Z`,
//! `+01:00`), a time column under any of the names the reader accepts (and the message when
//! there is none lists them all), and a column numbering the samples (`Sample`, `index`, `n`,
//! `#`), which is never analysed as a response.
mod common;

const FS: f64 = 2560.0;
/// The one mode of the synthetic recordings, Hz, and its decay rate, 1/s (ζ = 2/(2π·100)).
const F_HZ: f64 = 100.0;
const DECAY: f64 = 2.0;

/// A hit at 0.5 s and the response of one mode at [`F_HZ`], a row per sample: `first(i)` the
/// first cell of row i.
fn recording(dir: &std::path::Path, header: &str, first: impl Fn(usize) -> String) -> String {
    let mut text = format!("{header},force,acc\n");
    for i in 0..(2.0 * FS) as usize {
        let t = i as f64 / FS - 0.5;
        let force = if (1280..1283).contains(&i) {
            100.0
        } else {
            0.0
        };
        let acc = if t >= 0.0 {
            (-DECAY * t).exp() * (2.0 * std::f64::consts::PI * F_HZ * t).sin()
        } else {
            0.0
        };
        text.push_str(&format!("{},{force},{acc:.6e}\n", first(i)));
    }
    let path = dir.join(format!("{}.csv", header.replace(['/', ' ', '#'], "_")));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn peaks(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = vec!["peaks", "--method", "peak", "--format", "json"];
    all.extend_from_slice(args);
    let (code, out, err) = common::cli(&all);
    let json = serde_json::from_slice(&out).unwrap_or(serde_json::Value::Null);
    (code, json, err)
}

/// The channels analysed and the first mode found.
fn channels_and_mode(json: &serde_json::Value) -> (Vec<String>, f64) {
    let names = json["recordings"][0]["channels"]
        .as_array()
        .map(|c| {
            c.iter()
                .map(|c| c["channel"].as_str().unwrap_or("").to_string())
                .collect()
        })
        .unwrap_or_default();
    let f = json["modes"][0]["frequency_hz"]
        .as_f64()
        .unwrap_or(f64::NAN);
    (names, f)
}

#[test]
fn iso_timestamps_with_a_zone_are_a_time_column() {
    let dir = tempfile::tempdir().unwrap();
    for zone in ["Z", "+01:00", "-0530"] {
        let p = recording(dir.path(), "Time", |i| {
            format!("2026-03-01T10:15:{:09.6}{zone}", 10.0 + i as f64 / FS)
        });
        let (code, json, err) = peaks(&[&p]);
        assert_eq!(code, Some(0), "{zone}: {err}");
        let (channels, f) = channels_and_mode(&json);
        assert_eq!(channels, ["acc"], "{zone}");
        assert!((f - F_HZ).abs() < 0.05, "{zone}: {f} Hz");
    }
}

/// The names the reader takes as a time column (with a unit where it has one in exports).
const TIME_HEADERS: &[(&str, &str)] = &[
    ("time", "time"),
    ("t", "t"),
    ("X_Value", "x_value"),
    ("seconds", "seconds"),
    ("sec", "sec"),
    ("X-axis (s)", "x-axis"),
    ("X axis", "x axis"),
    ("Zeit", "zeit"),
    ("time_s", "time"),
];

#[test]
fn every_time_column_name_accepted_is_read_and_listed_when_there_is_none() {
    let dir = tempfile::tempdir().unwrap();
    for (header, _) in TIME_HEADERS {
        let p = recording(dir.path(), header, |i| format!("{:.9}", i as f64 / FS));
        let (code, json, err) = peaks(&[&p]);
        assert_eq!(code, Some(0), "{header}: {err}");
        assert_eq!(channels_and_mode(&json).0, ["acc"], "{header}");
    }
    let p = recording(dir.path(), "when", |i| format!("{:.9}", i as f64 / FS));
    let (code, _, err) = peaks(&[&p]);
    assert_eq!(code, Some(2), "{err}");
    for (_, name) in TIME_HEADERS {
        assert!(
            err.contains(&format!("`{name}`")),
            "`{name}` not listed: {err}"
        );
    }
    assert!(
        err.contains("timestamps") && err.contains("--sample-rate"),
        "{err}"
    );
}

#[test]
fn a_sample_index_column_is_never_analysed_as_a_response() {
    let dir = tempfile::tempdir().unwrap();
    for header in ["Sample", "index", "n", "#"] {
        let p = recording(dir.path(), header, |i| (i + 1).to_string());
        // Without a rate: refused, saying what is needed.
        let (code, _, err) = peaks(&[&p]);
        assert_eq!(code, Some(2), "{header}: {err}");
        assert!(
            err.contains(&format!("column `{header}` numbers the samples"))
                && err.contains("time column")
                && err.contains("--sample-rate"),
            "{header}: {err}"
        );
        // With the file's rate given: the samples at that rate, the index column not analysed.
        let (code, json, err) = peaks(&[&p, "--sample-rate", "2560"]);
        assert_eq!(code, Some(0), "{header}: {err}");
        let (channels, f) = channels_and_mode(&json);
        assert_eq!(channels, ["acc"], "{header}");
        assert!((f - F_HZ).abs() < 0.05, "{header}: {f} Hz");
    }
    // Beside a time column, the index column is dropped and the time column gives the rate.
    let mut text = String::from("Sample,time,force,acc\n");
    let body = std::fs::read_to_string(recording(dir.path(), "time", |i| {
        format!("{:.9}", i as f64 / FS)
    }))
    .unwrap();
    for (i, line) in body.lines().skip(1).enumerate() {
        text.push_str(&format!("{i},{line}\n"));
    }
    let p = dir.path().join("both.csv");
    std::fs::write(&p, text).unwrap();
    let (code, json, err) = peaks(&[p.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(channels_and_mode(&json).0, ["acc"]);
}
