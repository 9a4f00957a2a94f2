//! Run-up input at the edges of what the analysis allows gets an answer, never a panic:
//! orders above the recording's Nyquist at the top speed are refused naming `orders` (an
//! alias, or no bin at all: 1000 panicked with an index out of bounds), and a synthetic
//! run-up from rest (`--rpm 0:N`) is simulated (its speed grid's spacing was zero).
mod common;

#[test]
fn orders_above_the_recordings_nyquist_are_refused_naming_the_option() {
    for order in ["60", "1000"] {
        let (code, _, stderr) = common::cli(&[
            "runup",
            "recordings/exciter-runup/coastdown.wav",
            "--orders",
            order,
        ]);
        assert_eq!(code, Some(2), "order {order}: {stderr}");
        assert!(
            stderr.contains("orders") && stderr.contains("Nyquist") && stderr.contains(order),
            "{stderr}"
        );
    }
}

#[test]
fn a_synthetic_run_up_from_rest_is_simulated() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("from-rest.wav");
    let (code, _, stderr) = common::cli(&[
        "synth",
        "models/exciter-bearings.toml",
        "--set",
        "stations.0.c_w=3e6",
        "--set",
        "stations.1.c_w=3e6",
        "--runup",
        "--rpm",
        "0:3600",
        "--duration",
        "10",
        "--fs",
        "5120",
        "--unbalance",
        "2.2105:0.002",
        "--probe-at",
        "0.377,2.95",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(std::fs::metadata(&out).unwrap().len() > 1000);
}

/// An undamped run-up through a critical is refused with damping suggested only where the
/// rotor is supported: the exciter's two bearing stations by index and name; on a rotor whose
/// bearings are the shaft ends' springs (no damping field) and whose one station is a disk,
/// no `stations.0.c_w` (a damper tying the disk to the ground) but how to model a bearing.
#[test]
fn an_undamped_runup_is_told_to_damp_its_bearings_never_its_disk() {
    let d = tempfile::tempdir().unwrap();
    let run = |model: &str, unbalance: &str, probe: &str| {
        let out = d.path().join("undamped.csv");
        let (code, _, stderr) = common::cli(&[
            "synth",
            model,
            "--runup",
            "--rpm",
            "500:6000",
            "--unbalance",
            unbalance,
            "--probe-at",
            probe,
            "--out",
            &out.display().to_string(),
        ]);
        assert_eq!(code, Some(2), "{model}: {stderr}");
        assert!(!out.exists(), "{model}: a file was written");
        stderr
    };
    let bearings = run("models/exciter-bearings.toml", "1.57:1e-3", "0.377");
    for part in [
        "stations.0.c_w",
        "drive-end bearing",
        "stations.1.c_w",
        "non-drive-end bearing",
    ] {
        assert!(bearings.contains(part), "{part}: {bearings}");
    }
    let disk = run("models/stepped-rotor-bearings.toml", "0.95:1e-4", "0.95");
    assert!(!disk.contains("stations.0.c_w"), "{disk}");
    assert!(
        disk.contains("`left`/`right`") && disk.contains("as a station with k_w and c_w"),
        "{disk}"
    );
}
