//! `identify --measured` on the exciter's coast-downs, several noise draws: the drive-end
//! bearing stiffness alone comes back within 2 % (the figure), and with both bearings'
//! stiffness free (a nearly degenerate pair: both move the critical the same way) the standard
//! errors cover the truth as often as they say. Until the measured peak speed was taken from
//! a cubic of 1/a² (a single mode's reciprocal is a quadratic), the cubic through the amplitude
//! itself put the peak 0.1–0.3 rpm low as the points fell on the speed grid, the same for the
//! X and Y probe of one bearing: both stiffnesses 1–3 standard errors off in most draws.
mod common;
use common::{cli, cli_json, seed};

const ROTOR: &str = common::EXCITER_BEARINGS;
const DAMPING: [&str; 4] = common::BEARING_DAMPING;
const SEEDS: u64 = 6;

type Fit = Vec<(f64, f64, bool)>;

/// The fitted (value, se, se_linear) of each free path, one free and both free, from a fresh
/// coast-down of noise seed `s`.
fn draw(s: u64, dir: &std::path::Path) -> (Fit, Fit) {
    let wav = dir.join(format!("c{s}.wav")).display().to_string();
    let seed = s.to_string();
    let mut a = common::exciter_coastdown(&seed, &wav);
    a.extend(DAMPING);
    let (code, _, err) = cli(&a);
    assert_eq!(code, Some(0), "{err}");
    let json = dir.join(format!("c{s}.json"));
    let against = common::exciter_runup_against(&wav, &[]);
    std::fs::write(&json, serde_json::to_string(&against).unwrap()).unwrap();
    let json = json.display().to_string();
    let fit = |free: &[&str]| -> Vec<(f64, f64, bool)> {
        let mut a = vec!["identify", ROTOR, "--measured", &json, "--format", "json"];
        let starts: Vec<String> = free.iter().map(|p| format!("{p}=1.5e9")).collect();
        for p in &starts {
            a.extend(["--set", p]);
        }
        let list = free.join(",");
        a.extend(["--free", &list]);
        a.extend(DAMPING);
        cli_json(&a)["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                (
                    p["value"].as_f64().unwrap(),
                    p["se"].as_f64().unwrap(),
                    p["se_linear"].as_bool().unwrap(),
                )
            })
            .collect()
    };
    (
        fit(&["stations.0.k_w"]),
        fit(&["stations.0.k_w", "stations.1.k_w"]),
    )
}

/// Rules. One stiffness free: within 2 % of 1e9 N/m in every draw (its SE is 0.3–0.5 %),
/// within 3 standard errors, and its SE linear. Both free: the pair is nearly degenerate
/// (both move the critical alike; the difference between the bearings' criticals has a
/// minimum close to the truth, so a draw below it puts the fit there with a singular
/// Jacobian, and one above it far along a curved valley): where the SEs are marked linear,
/// of those values at most 2 in 12 outside 2 standard errors (honest ones put 5 % there: 3 or
/// more of 12 has probability 2 %) and none outside 3.5; where they are not, the note says
/// so; and any draw whose SE does not cover the truth within 3.5 must be marked.
#[test]
fn one_stiffness_comes_back_within_two_percent_and_two_are_covered_or_marked() {
    let dir = tempfile::tempdir().unwrap();
    let draws: Vec<_> = std::thread::scope(|sc| {
        let h: Vec<_> = (0..SEEDS)
            .map(|n| {
                let d = dir.path();
                sc.spawn(move || draw(seed(300 + n), d))
            })
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut outside2 = 0;
    let z = |k: f64, se: f64| (k - 1e9) / se;
    for (n, (one, both)) in draws.iter().enumerate() {
        let (k, se, linear) = one[0];
        eprintln!(
            "seed {n}: one free {:.4}e9 ± {:.4}e9 ({:+.2} se, linear {linear}); both {}",
            k / 1e9,
            se / 1e9,
            z(k, se),
            both.iter()
                .map(|(k, se, l)| format!(
                    "{:.4}e9 ± {:.4}e9 ({:+.2} se, linear {l})",
                    k / 1e9,
                    se / 1e9,
                    z(*k, *se)
                ))
                .collect::<Vec<_>>()
                .join(", ")
        );
        assert!((k / 1e9 - 1.0).abs() < 0.02, "seed {n}: {k} ± {se}");
        assert!(z(k, se).abs() < 3.0 && linear, "seed {n}: {k} ± {se}");
        for &(k, se, linear) in both {
            if linear {
                assert!(z(k, se).abs() < 3.5, "seed {n}: {k} ± {se} marked linear");
                outside2 += usize::from(z(k, se).abs() > 2.0);
            }
        }
    }
    assert!(outside2 <= 2, "{outside2} of {} outside 2 se", 2 * SEEDS);
}
