//! `identify --measured runup.json --free stations.0.k_w,stations.0.c_w`: one bearing's
//! stiffness and damping both fitted to the measured critical speeds and amplification
//! factors of a coast-down. Until the model's AF was the half-power AF of its own unbalance
//! response at the probe (on the run-up's speed grid, by its steps), the measured AF was set
//! against 1/(2ζ): on the two-disk rotor of the run-up trial the stiffness came back 3.5 %
//! off (5.5 standard errors) with no warning, χ² = 486 on 10 degrees of freedom; on the
//! exciter the continuous half-power AF (without the grid's steps) still left it 2–4
//! standard errors low.
mod common;
use common::{cli, cli_json, seed};
use std::path::Path;

const DAMPING: [&str; 4] = common::BEARING_DAMPING;

/// The trial's two-disk shaft on damped bearings (k_w 1e7 N/m, c_w 3e4 N s/m).
const TWO_DISK: &str = r#"name = "Two-disk shaft on damped bearings"
[units]
length = "m"
[materials.steel]
youngs_modulus = 211e9
density = 7810
poisson_ratio = 0.3
[shaft]
material = "steel"
sections = [ { length = 0.25, outer_diameter = 0.05 }, { length = 0.5, outer_diameter = 0.05 }, { length = 0.5, outer_diameter = 0.05 }, { length = 0.25, outer_diameter = 0.05 } ]
left = "free"
right = "free"
[[stations]]
name = "brg1"
position = 0.0
k_w = 1e7
c_w = 3e4
[[stations]]
name = "disk1"
position = 0.25
mass = 32.6
diametral_inertia = 0.2
polar_inertia = 0.4
[[stations]]
name = "disk2"
position = 1.25
mass = 32.6
diametral_inertia = 0.2
polar_inertia = 0.4
[[stations]]
name = "brg2"
position = 1.5
k_w = 1e7
c_w = 3e4
"#;

/// (value/truth − 1, (value − truth)/se, se_linear) of k_w and c_w, and whether every
/// model AF was the half-power AF of the response at the probe.
type Draw = ([(f64, f64, bool); 2], bool);

fn fit(rotor: &str, json: &str, sets: &[&str], truth: [f64; 2]) -> Draw {
    let mut a = vec![
        "identify",
        rotor,
        "--measured",
        json,
        "--free",
        "stations.0.k_w,stations.0.c_w",
        "--format",
        "json",
    ];
    a.extend(sets);
    let v = cli_json(&a);
    let p = v["parameters"].as_array().unwrap();
    let one = |k: usize| {
        let (x, se) = (
            p[k]["value"].as_f64().unwrap(),
            p[k]["se"].as_f64().unwrap(),
        );
        let linear = p[k]["se_linear"].as_bool().unwrap();
        (x / truth[k] - 1.0, (x - truth[k]) / se, linear)
    };
    let like = v["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .all(|q| q["af_half_power"].as_bool() == Some(true));
    ([one(0), one(1)], like)
}

/// The exciter's coast-down of noise seed `s` (40 dB), its run-up JSON, and the fit from
/// k_w = 1.5e9.
fn exciter_draw(s: u64, dir: &Path) -> Draw {
    let wav = dir.join(format!("e{s}.wav")).display().to_string();
    let sd = s.to_string();
    let mut a = common::exciter_coastdown(&sd, &wav);
    a.extend(DAMPING);
    let (code, _, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    let rotor = common::EXCITER_BEARINGS;
    let json = dir.join(format!("e{s}.json"));
    let against = common::exciter_runup_against(&wav, &[]);
    std::fs::write(&json, serde_json::to_string(&against).unwrap()).unwrap();
    let mut sets = vec!["--set", "stations.0.k_w=1.5e9"];
    sets.extend(DAMPING);
    fit(rotor, &json.display().to_string(), &sets, [1e9, 3e6])
}

/// The trial's two-disk coast-down (6000 → 500 rpm in 30 s, 40 dB, a missing and a doubled
/// pulse) of seed `s`, fitted from k_w = 1.5e7, c_w = 5e4.
fn two_disk_draw(s: u64, dir: &Path) -> Draw {
    let rotor = dir.join("twodisk.toml");
    let rotor = rotor.display().to_string();
    let wav = dir.join(format!("t{s}.wav")).display().to_string();
    let sd = s.to_string();
    let (code, _, err) = cli(&[
        "synth",
        &rotor,
        "--runup",
        "--rpm",
        "6000:500",
        "--duration",
        "30",
        "--unbalance",
        "0.25:0.0005:45",
        "--probe-at",
        "0.0,0.75",
        "--noise-db",
        "40",
        "--missing-pulse",
        "100",
        "--doubled-pulse",
        "500",
        "--seed",
        &sd,
        "--out",
        &wav,
    ]);
    assert_eq!(code, Some(0), "{err}");
    let v = cli_json(&[
        "runup",
        &wav,
        "--probes",
        "x@0.75,y@0.75",
        "--rotor",
        &rotor,
        "--against",
        "--unbalance",
        "0.25",
        "--format",
        "json",
    ]);
    let json = dir.join(format!("t{s}.json"));
    std::fs::write(&json, serde_json::to_string(&v).unwrap()).unwrap();
    let sets = [
        "--set",
        "stations.0.k_w=1.5e7",
        "--set",
        "stations.0.c_w=5e4",
    ];
    fit(&rotor, &json.display().to_string(), &sets, [1e7, 3e4])
}

/// Rules, over 6 exciter draws and 3 two-disk draws. Every stiffness within 2 % of the truth
/// (the issue's figure; its SE is 0.1 %) and every damping within 2 %; every model AF the
/// half-power AF of the response at the probe, and every SE marked linear. The standard
/// errors cover the scatter: no draw beyond 3.5 SE, and the RMS of (value − truth)/SE over
/// the draws, per parameter, between 0.3 and 2 (for honest SEs it is about 1; over 9 draws
/// below 0.3 or above 2 has probability under 0.1 % either way: χ² on 9 degrees of freedom
/// below 0.8 or above 36). Seen: stiffness within 0.17 %, |z| ≤ 1.7; damping within 0.7 %,
/// |z| ≤ 3.2.
#[test]
fn stiffness_and_damping_of_one_bearing_come_back_within_two_percent_and_their_standard_errors() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("twodisk.toml"), TWO_DISK).unwrap();
    let draws: Vec<(String, Draw)> = std::thread::scope(|sc| {
        let d = dir.path();
        let mut h: Vec<_> = (0..6)
            .map(|n| {
                let s = seed(420 + n);
                (
                    format!("exciter seed {s}"),
                    sc.spawn(move || exciter_draw(s, d)),
                )
            })
            .collect();
        h.extend((0..3).map(|n| {
            let s = seed(430 + n);
            (
                format!("two-disk seed {s}"),
                sc.spawn(move || two_disk_draw(s, d)),
            )
        }));
        h.into_iter()
            .map(|(name, h)| (name, h.join().unwrap()))
            .collect()
    });
    let mut sum_z2 = [0.0; 2];
    for (name, (p, like)) in &draws {
        eprintln!(
            "{name}: k_w {:+.3} % ({:+.2} se), c_w {:+.3} % ({:+.2} se)",
            100.0 * p[0].0,
            p[0].1,
            100.0 * p[1].0,
            p[1].1
        );
        assert!(
            *like,
            "{name}: a model AF was not the response's half-power AF"
        );
        for (k, &(rel, z, linear)) in p.iter().enumerate() {
            assert!(rel.abs() < 0.02, "{name}: parameter {k} off by {rel}");
            assert!(
                z.abs() < 3.5,
                "{name}: parameter {k} {z} standard errors off"
            );
            assert!(linear, "{name}: parameter {k} not marked linear");
            sum_z2[k] += z * z;
        }
    }
    for (k, s) in sum_z2.iter().enumerate() {
        let rms = (s / draws.len() as f64).sqrt();
        assert!(
            (0.3..=2.0).contains(&rms),
            "parameter {k}: RMS of the errors over their SEs {rms}"
        );
    }
}
