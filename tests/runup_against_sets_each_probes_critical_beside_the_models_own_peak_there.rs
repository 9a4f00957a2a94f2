//! `runup --against --unbalance M` sets each probe's measured critical beside the peak of the
//! model's own unbalance response at that probe, not beside the crossing of the damped whirl
//! frequency with the order line: the two differ by the other modes' shares at the probe and
//! by the damping. On the paper's stepped rotor on damped bearings (a rotor file the other
//! run-up tests do not use), run up (not down) with two pulses per revolution, the second
//! critical's crossing is 6017 rpm and its peak at the probe 6086 rpm: the table said the
//! measured critical was 1.2 % from the model where the model was the record's own.

mod common;
use common::{cli, cli_json, repo, seed};

/// The stepped rotor of models/stepped-rotor-bearings.toml with its end bearings as stations
/// carrying damping (c_w), which a run-up through a critical needs.
fn damped_stepped_rotor(dir: &std::path::Path) -> String {
    let text = std::fs::read_to_string(repo("models/stepped-rotor-bearings.toml")).unwrap();
    let mut out: String = text
        .lines()
        .map(|l| {
            if l.starts_with("left = ") {
                "left = { k_w = 0, k_theta = 0 }".to_string()
            } else if l.starts_with("right = ") {
                "right = { k_w = 0, k_theta = 0 }".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    for (name, pos) in [("de", 0), ("nde", 190)] {
        out.push_str(&format!(
            "\n\n[[stations]]\nname = \"{name} bearing\"\nposition = {pos}\nk_w = 1e8\nc_w = 2e4\n"
        ));
    }
    let p = dir.join("stepped-damped.toml");
    std::fs::write(&p, out).unwrap();
    p.display().to_string()
}

/// Rule, over 3 seeds at 40 dB: every critical with an AF (two per probe at 0.35 m, the first
/// at 0.95 m, where the second mode has its node) is within 0.2 % (the figure for the
/// model's criticals) of the model's, and the model's is said to be the response peak at the
/// probe. The crossing is 1.1 % below the second peak, so a table set beside it fails.
#[test]
fn a_run_up_of_the_stepped_rotor_gives_both_criticals_within_a_fifth_of_a_percent_of_the_models_peaks(
) {
    let dir = tempfile::tempdir().unwrap();
    let rotor = damped_stepped_rotor(dir.path());
    let wav = dir.path().join("up.wav").display().to_string();
    for s in 0..3 {
        let sd = seed(700 + s).to_string();
        let (code, _, err) = cli(&[
            "synth",
            &rotor,
            "--runup",
            "--rpm",
            "1000:8000",
            "--duration",
            "30",
            "--unbalance",
            "0.35:0.001:45",
            "--probe-at",
            "0.95,0.35",
            "--noise-db",
            "40",
            "--keyphasor-pulses",
            "2",
            "--seed",
            &sd,
            "--out",
            &wav,
        ]);
        assert_eq!(code, Some(0), "{err}");
        let v = cli_json(&[
            "runup",
            &wav,
            "--pulses-per-rev",
            "2",
            "--probes",
            "x@0.35,y@0.35",
            "--rotor",
            &rotor,
            "--against",
            "--unbalance",
            "0.35",
            "--format",
            "json",
        ]);
        let crit: Vec<&serde_json::Value> = v["runups"][0]["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["amplification_factor"].is_f64())
            .collect();
        let second = crit
            .iter()
            .filter(|c| c["speed_rpm"].as_f64().unwrap() > 5000.0)
            .count();
        assert_eq!((crit.len(), second), (6, 2), "seed {s}: {crit:#?}");
        for c in crit {
            let err = c["model_error_pct"].as_f64().unwrap();
            eprintln!(
                "seed {s} {}: {:.1} rpm, model {:.1} ({}), {err:.3} %",
                c["channel"],
                c["speed_rpm"].as_f64().unwrap(),
                c["model_rpm"].as_f64().unwrap(),
                c["model"]
            );
            assert!(err.abs() < 0.2, "seed {s}: {c:#?}");
            assert!(
                c["model"].as_str().unwrap().starts_with("response peak at"),
                "{c}"
            );
        }
    }
}
