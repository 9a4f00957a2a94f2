//! What `campbell` and `runup` leave out, or cannot vouch for, is said in their output: the
//! whirl roots a heavy damping could not be followed into, a model with no critical in the
//! measured range, a tachometer whose pulses per revolution look wrong, the channels' unit on
//! the figures' axes, and one label per critical the probes share on the Campbell figure.
mod common;
use common::cli;

const ROTOR: &str = "models/exciter-bearings.toml";
const DAMPING: [&str; 4] = ["--set", "stations.0.c_w=3e6", "--set", "stations.1.c_w=3e6"];

fn coastdown(out: &str, rpm: &str, pulses: &str) {
    coastdown_at(out, rpm, pulses, ("12", "10240"));
}

fn coastdown_at(out: &str, rpm: &str, pulses: &str, (duration, fs): (&str, &str)) {
    let mut a = vec![
        "synth",
        ROTOR,
        "--runup",
        "--rpm",
        rpm,
        "--duration",
        duration,
        "--fs",
        fs,
        "--unbalance",
        "2.2105:0.002:30",
        "--probe-at",
        "0.377",
        "--noise-db",
        "40",
        "--keyphasor-pulses",
        pulses,
        "--seed",
        "3",
        "--out",
        out,
    ];
    a.extend(DAMPING);
    let (code, _, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
}

fn runup(file: &str, extra: &[&str]) -> (String, String) {
    let mut a = vec!["runup", file, "--rotor", ROTOR, "--against"];
    a.extend(DAMPING);
    a.extend(extra);
    let (code, out, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    (String::from_utf8(out).unwrap(), err)
}

/// The exciter with c_w = 3e6 N s/m: its roots near 320 Hz are not followed into the damping
/// (exit 0). The text output names them in a table (not only on standard error), JSON lists
/// them under `unfollowed`.
#[test]
fn campbell_names_the_roots_it_could_not_follow_in_its_output() {
    let mut a = vec!["campbell", ROTOR, "--speeds", "0:4000:5"];
    a.extend(DAMPING);
    let (code, out, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8(out).unwrap();
    let at = text
        .find("roots left out of the diagram")
        .unwrap_or_else(|| panic!("{text}"));
    let table = &text[at..];
    for w in ["forward", "backward", "320.", "0.0", "4000.0", "overdamped"] {
        assert!(table.contains(w), "`{w}` in {table}");
    }
    a.extend(["--format", "json"]);
    let (_, out, _) = cli(&a);
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let u = v["unfollowed"].as_array().unwrap();
    assert!(!u.is_empty(), "{v}");
    assert!(
        u.iter().all(|r| r["undamped_hz"].as_f64().unwrap() > 300.0),
        "{u:?}"
    );
}

/// A coast-down from 1500 rpm never reaches the exciter's critical (2208 rpm, above 1.15 ×
/// the top measured speed, about 1720): a sentence says the model has none there, not an empty table; one from 2600 rpm
/// has it in the model's list but not in the record's range, and says so.
#[test]
fn a_model_without_a_critical_in_the_measured_range_is_said_so() {
    let dir = tempfile::tempdir().unwrap();
    let low = dir.path().join("low.wav").display().to_string();
    coastdown(&low, "1500:600", "1");
    let (out, _) = runup(&low, &[]);
    assert!(
        out.contains("no critical speed of the tracked orders from rest to 172"),
        "{out}"
    );
    assert!(!out.contains("model_rpm  frequency_hz"), "{out}");
    let mid = dir.path().join("mid.wav").display().to_string();
    coastdown(&mid, "2000:600", "1");
    let (out, _) = runup(&mid, &[]);
    assert!(out.contains("none inside the measured"), "{out}");
}

/// A keyphasor of two pulses per revolution read as one doubles every speed: the 1× sits at
/// order 1/2, the tracked order turns by half a turn per revolution, and a warning names
/// --pulses-per-rev;
/// read with --pulses-per-rev 2 there is no warning. A wheel of 36 marks read as one at 3000
/// rpm gives 108 000 rpm: warned about too.
#[test]
fn a_wrong_pulses_per_rev_is_hinted_at() {
    let dir = tempfile::tempdir().unwrap();
    let two = dir.path().join("two.wav").display().to_string();
    coastdown(&two, "3600:600", "2");
    let (_, err) = runup(&two, &[]);
    assert!(
        err.contains("not steady from one revolution to the next")
            && err.contains("--pulses-per-rev 1"),
        "{err}"
    );
    let (_, err) = runup(&two, &["--pulses-per-rev", "2"]);
    assert!(!err.contains("--pulses-per-rev"), "{err}");
    let many = dir.path().join("many.wav").display().to_string();
    coastdown_at(&many, "3000:2900", "36", ("1", "153600"));
    let (code, _, err) = cli(&["runup", &many]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("up to 108") && err.contains("--pulses-per-rev N"),
        "{err}"
    );
}

/// The Bode, polar and whirl figures' amplitude axes carry the channels' unit (the synthetic
/// probes' `m`), and the Campbell figure one label for the four probes' one critical.
#[test]
fn figures_label_their_axes_with_the_channel_unit_and_a_shared_critical_once() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("fig");
    let plot_s = plot.display().to_string();
    runup(
        "recordings/exciter-runup/coastdown.wav",
        &["--probes", "x@2.95,y@2.95", "--plot", &plot_s],
    );
    let svg = |n: &str| std::fs::read_to_string(plot.join(format!("coastdown-{n}.svg"))).unwrap();
    assert!(svg("bode").contains("amplitude (m)"), "bode axis");
    assert!(svg("polar").contains("Re (m)"), "polar axis");
    assert!(svg("whirl").contains("amplitude (m)"), "whirl axis");
    let c = svg("campbell");
    assert_eq!(c.matches("measured").count(), 1, "one label: {c}");
    assert!(c.contains("(4 channels)"), "{c}");
}
