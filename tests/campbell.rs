//! The rotating rotor: the spinning exact solver at rest, against the FE model with its
//! gyroscopic matrix, the tracking of crossing whirl lines and the critical speeds against
//! closed forms, and the `campbell` command.

mod common;
use common::random::arb_rotor_with;
use common::{cli, load, rel, repo};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rotormodal::model::campbell::{campbell, CampbellOptions, RAD_S_PER_RPM};
use rotormodal::model::exact::Whirl;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions, FeWhirlSolver};
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
use std::f64::consts::PI;

fn band(fmax_hz: f64) -> SearchLimit {
    SearchLimit::Band {
        fmin_hz: 0.0,
        fmax_hz,
    }
}

fn speeds(rpm_to: f64, steps: usize) -> Vec<f64> {
    (0..steps)
        .map(|k| rpm_to * k as f64 / (steps - 1) as f64 * RAD_S_PER_RPM)
        .collect()
}

#[test]
fn spinning_solvers_at_rest_equal_the_non_rotating_solvers() {
    for file in [
        "models/exciter.toml",
        "models/exciter-bearings.toml",
        "models/stepped-rotor-bearings.toml",
    ] {
        let rotor = load(file, &[]);
        let rest = ExactSolver::new(&rotor)
            .natural_frequencies(band(900.0))
            .unwrap();
        assert!(rest.frequencies_hz.len() >= 3, "{file}");
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let s = ExactSolver::spinning(&rotor, 0.0, whirl).unwrap();
            assert_eq!(s.natural_frequencies(band(900.0)).unwrap(), rest, "{file}");
        }
        // The FE whirl solver (Sturm bisection on K − ω²M + γωG) against the FE eigensolver
        // (subspace iteration on K, M): two algorithms on the same matrices.
        let fe = fe_natural_frequencies(&rotor, FeOptions::default(), band(900.0)).unwrap();
        let w = FeWhirlSolver::new(&rotor, FeOptions::default()).unwrap();
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let f = w.frequencies(0.0, whirl, 900.0).unwrap();
            assert_eq!(f.rigid_body_modes, fe.rigid_body_modes, "{file}");
            assert_eq!(f.frequencies_hz.len(), fe.frequencies_hz.len(), "{file}");
            for (a, b) in f.frequencies_hz.iter().zip(&fe.frequencies_hz) {
                assert!(rel(*a, *b) < 1e-9, "{file}: {a} vs {b}");
            }
        }
        // And the Campbell diagram's first speed is the rest solution, both directions (to
        // rounding: it searches a wider band, so its stretches differ).
        let c = diagram(&rotor, &[0.0, 100.0], 900.0, &[]);
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let at = c.at(0, whirl);
            assert_eq!(at.len(), rest.frequencies_hz.len(), "{file}");
            for (a, b) in at.iter().zip(&rest.frequencies_hz) {
                assert!(rel(*a, *b) < 1e-12, "{file}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn exact_and_fe_campbell_of_the_exciter_on_bearings_agree_within_0_05_percent() {
    let rotor = load("models/exciter-bearings.toml", &[]);
    let grid = speeds(3600.0, 13);
    let c = diagram(&rotor, &grid, 600.0, &[1.0]);
    let fe = FeWhirlSolver::new(&rotor, FeOptions::default()).unwrap();
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for (k, &w) in grid.iter().enumerate() {
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let exact = c.at(k, whirl);
            let f = fe.frequencies(w, whirl, 600.0).unwrap().frequencies_hz;
            assert_eq!(exact.len(), f.len(), "{} rpm {whirl:?}", w / RAD_S_PER_RPM);
            for (a, b) in exact.iter().zip(&f) {
                worst = worst.max(rel(*b, *a));
                compared += 1;
            }
        }
    }
    assert!(compared >= 13 * 2 * 5, "{compared}");
    assert!(worst < 5e-4, "largest deviation {:.5} %", 100.0 * worst);
    // The gyroscopic split is there to compare: the conical mode moves by several per cent.
    let f2 = c.lines.iter().find(|l| l.label == "F2").unwrap();
    let b2 = c.lines.iter().find(|l| l.label == "B2").unwrap();
    let split = f2.frequencies_hz[12].unwrap() / b2.frequencies_hz[12].unwrap() - 1.0;
    assert!(split > 0.05, "split {split}");
}

/// A disk at mid-span of a nearly massless pinned-pinned EB shaft: translation (√(k_t/m), no
/// gyroscopic effect) and tilt (k_θ − I_dω² ± I_pΩω = 0) are decoupled by symmetry, so the
/// forward tilt line rises through the translation line: a true crossing.
fn jeffcott() -> (Rotor, f64, f64, f64, f64, f64) {
    let (m, id, ip) = (20.0, 10.0, 18.0);
    let (rotor, kt, kr) = common::disk_on_massless_shaft(m, id, ip);
    (rotor, kt, kr, m, id, ip)
}

/// The Campbell diagram of `rotor` on `grid` up to `fmax_hz` with critical speeds of `orders`.
fn diagram(
    rotor: &Rotor,
    grid: &[f64],
    fmax_hz: f64,
    orders: &[f64],
) -> rotormodal::model::Campbell {
    campbell(
        rotor,
        grid,
        &CampbellOptions {
            fmax_hz,
            orders: orders.to_vec(),
        },
        &|_, _| {},
    )
    .unwrap()
}

#[test]
fn crossing_whirl_lines_keep_their_identity_and_critical_speeds_match_closed_forms() {
    let (rotor, kt, kr, m, id, ip) = jeffcott();
    let wt = (kt / m).sqrt();
    let grid = speeds(4500.0, 31);
    let c = diagram(&rotor, &grid, 200.0, &[1.0]);
    let tilt = |spin: f64, sign: f64| {
        (sign * ip * spin + (ip * ip * spin * spin + 4.0 * id * kr).sqrt())
            / (2.0 * id)
            / (2.0 * PI)
    };
    // The tilt starts below the translation and crosses it near 1040 rpm.
    assert!(tilt(0.0, 1.0) < wt / (2.0 * PI) && tilt(grid[30], 1.0) > wt / (2.0 * PI));
    let forward: Vec<_> = c
        .lines
        .iter()
        .filter(|l| l.whirl == Whirl::Forward)
        .collect();
    assert_eq!(forward.len(), 2, "{:?}", c.lines);
    let (mut saw_translation, mut saw_tilt) = (false, false);
    for line in &forward {
        let f: Vec<f64> = line.frequencies_hz.iter().map(|f| f.unwrap()).collect();
        if f.iter().all(|x| rel(*x, wt / (2.0 * PI)) < 1e-6) {
            saw_translation = true;
        } else if f
            .iter()
            .zip(&grid)
            .all(|(x, &w)| rel(*x, tilt(w, 1.0)) < 1e-6)
        {
            saw_tilt = true;
        }
    }
    assert!(
        saw_translation && saw_tilt,
        "lines swapped at the crossing: {forward:?}"
    );
    // Critical speeds: translation at Ω = √(k_t/m) forward and backward; backward tilt where
    // k_θ = (I_d + I_p)Ω²; the forward tilt (I_p > I_d) never meets 1×.
    let mut expect = vec![
        (Whirl::Backward, (kr / (id + ip)).sqrt()),
        (Whirl::Forward, wt),
        (Whirl::Backward, wt),
    ];
    expect.sort_by(|a, b| a.1.total_cmp(&b.1));
    assert_eq!(c.critical_speeds.len(), 3, "{:?}", c.critical_speeds);
    let mut got: Vec<_> = c.critical_speeds.iter().collect();
    got.sort_by(|a, b| {
        a.speed_rad_s
            .total_cmp(&b.speed_rad_s)
            .then((a.whirl == Whirl::Forward).cmp(&(b.whirl == Whirl::Forward)))
    });
    for (g, (whirl, w)) in got.iter().zip(&expect) {
        assert!(rel(g.speed_rad_s, *w) < 1e-6, "{g:?} vs {w} rad/s");
        assert!(rel(g.speed_rpm, w / RAD_S_PER_RPM) < 1e-6);
        assert!(rel(g.frequency_hz, w / (2.0 * PI)) < 1e-6);
        if (g.speed_rad_s - wt).abs() > 1e-3 * wt {
            assert_eq!(g.whirl, *whirl);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, rng_seed: RngSeed::Fixed(0x9e0_2026), failure_persistence: None, ..ProptestConfig::default() })]

    /// Random rotors (2-8 sections, a sleeve, a disk station, ends from free to clamped) at a
    /// random speed: the k-th forward whirl frequency is at least the k-th one at rest and the
    /// k-th backward one at most (min–max of the positive root of the hyperbolic pencil), and
    /// the FE model with its gyroscopic matrix agrees within 0.05 %; with a damper of
    /// 10 to 1e4 N s/m at the station, the damped roots of both agree too.
    #[test]
    fn whirl_brackets_the_rest_frequencies_and_fe_agrees(
        r in arb_rotor_with(8, true, 2.0),
        rpm in 1000.0f64..30_000.0,
        c_exp in 1.0f64..4.0,
    ) {
        let spin = rpm * RAD_S_PER_RPM;
        let rest = ExactSolver::new(&r).natural_frequencies(SearchLimit::Count { count: 6, fmax_hz: None }).unwrap();
        prop_assume!(rest.frequencies_hz.len() == 6 && rest.frequencies_hz[0] > 1.0);
        let top = rest.frequencies_hz[5] * 1.02;
        let f = ExactSolver::spinning(&r, spin, Whirl::Forward).unwrap().natural_frequencies(band(top)).unwrap();
        let b = ExactSolver::spinning(&r, spin, Whirl::Backward).unwrap().natural_frequencies(band(top)).unwrap();
        let rest_all = ExactSolver::new(&r).natural_frequencies(band(top)).unwrap();
        // Forward: rigid tilts become a precession root, so compare by index over all roots.
        let all = |n: &rotormodal::model::NaturalFrequencies| {
            let mut v = vec![0.0; n.rigid_body_modes];
            v.extend(&n.frequencies_hz);
            v
        };
        let (fa, ra, ba) = (all(&f), all(&rest_all), all(&b));
        prop_assert!(fa.len() <= ra.len() && ra.len() <= ba.len());
        for (k, x) in fa.iter().enumerate() {
            prop_assert!(*x >= ra[k] * (1.0 - 1e-9), "forward {} below rest {}", x, ra[k]);
        }
        for (k, x) in ra.iter().enumerate() {
            prop_assert!(ba[k] <= x * (1.0 + 1e-9), "backward {} above rest {}", ba[k], x);
        }
        let fe = FeWhirlSolver::new(&r, FeOptions::default()).unwrap();
        for (whirl, exact) in [(Whirl::Forward, &f), (Whirl::Backward, &b)] {
            let g = fe.frequencies(spin, whirl, top).unwrap();
            let e: Vec<f64> = exact.frequencies_hz.iter().copied().filter(|x| *x > 1.0).collect();
            let g: Vec<f64> = g.frequencies_hz.into_iter().filter(|x| *x > 1.0).collect();
            for (x, y) in e.iter().zip(&g) {
                prop_assert!(rel(*y, *x) < 5e-4, "{:?}: FE {} vs exact {}", whirl, y, x);
            }
        }
        if !r.stations().is_empty() {
            let d = common::edited(&r, |p| p.stations[0].c_w = 10f64.powf(c_exp));
            let fe = FeWhirlSolver::new(&d, FeOptions::default()).unwrap();
            let s = ExactSolver::spinning(&d, spin, Whirl::Forward).unwrap();
            let e: Vec<f64> = s.natural_frequencies(band(top)).unwrap().frequencies_hz.into_iter().filter(|x| *x > 1.0).take(3).collect();
            let g: Vec<f64> = fe.frequencies(spin, Whirl::Forward, top).unwrap().frequencies_hz.into_iter().filter(|x| *x > 1.0).take(3).collect();
            for (x, y) in e.iter().zip(&g) {
                let (a, b) = (s.damped_root(*x).unwrap(), fe.damped_root(spin, Whirl::Forward, *y).unwrap());
                prop_assert!(rel(b.frequency_hz, a.frequency_hz) < 5e-4, "damped: FE {:?} vs exact {:?}", b, a);
                prop_assert!((b.damping_ratio - a.damping_ratio).abs() <= 1e-2 * a.damping_ratio.abs() + 1e-9, "damped: FE {:?} vs exact {:?}", b, a);
            }
        }
    }
}

#[test]
fn campbell_command_states_rpm_and_rad_s_and_draws_the_diagram() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("campbell.svg");
    let (code, out, err) = cli(&[
        "campbell",
        "models/exciter-bearings.toml",
        "--speeds",
        "0:3600:7",
        "--fmax",
        "400",
        "--against",
        "fe",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8(out).unwrap();
    for needle in [
        "speed_rpm",
        "speed_rad_s",
        "F1_hz",
        "B1_hz",
        "critical speeds",
        "FE cross-check",
        "376.991",
    ] {
        assert!(text.contains(needle), "missing {needle}:\n{text}");
    }
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("<svg") && s.contains("running speed (rpm") && s.contains("rad/s"));
    let (code, out, err) = cli(&[
        "campbell",
        "models/exciter-bearings.toml",
        "--speeds",
        "0:3600:7",
        "--fmax",
        "400",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["speeds_rpm"].as_array().unwrap().len(), 7);
    assert!((v["speeds_rad_s"][6].as_f64().unwrap() - 3600.0 * PI / 30.0).abs() < 1e-9);
    assert!(v["critical_speeds"][0]["speed_rpm"].as_f64().unwrap() > 2000.0);
    assert!(repo("models/exciter-bearings.toml").exists());
    // Damped bearings: CSV carries each line's damping ratio beside its frequency.
    let (code, out, err) = cli(&[
        "campbell",
        "models/exciter-bearings.toml",
        "--speeds",
        "0:3600:3",
        "--fmax",
        "200",
        "--set",
        "stations.0.c_w=2e5",
        "--format",
        "csv",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let csv = String::from_utf8(out).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("speed_rpm,speed_rad_s,F1_hz,F1_zeta"),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 4);
}

#[test]
fn campbell_command_rejects_bad_speed_ranges_with_exit_code_2() {
    for (speeds, needle) in [
        ("0:3600", "found 2 field(s)"),
        ("0:3600:1", "STEPS must be 2"),
        ("3600:0:5", "0 <= RPM_FROM < RPM_TO"),
        ("0:fast:5", "RPM_TO `fast`"),
    ] {
        let (code, _, err) = cli(&[
            "campbell",
            "models/exciter-bearings.toml",
            "--speeds",
            speeds,
        ]);
        assert_eq!(code, Some(2), "{speeds}: {err}");
        assert!(
            err.contains(needle) && err.contains("RPM_FROM:RPM_TO:STEPS"),
            "{speeds}: {err}"
        );
    }
}

/// The Jeffcott disk with viscous damping at the disk itself: translation solves
/// k_t − mμ² + icμ = 0 and tilt k_θ − I_dμ² ± I_pΩμ + ic_θμ = 0, μ = ω_d + iσ.
#[test]
fn damped_disk_whirl_matches_the_complex_quadratics() {
    let (rotor, kt, kr, m, id, ip) = jeffcott();
    let (c, ct) = (400.0, 150.0);
    let rotor = common::edited(&rotor, |r| {
        r.stations[0].c_w = c;
        r.stations[0].c_theta = ct;
    });
    use num_complex::Complex64;
    let i = Complex64::new(0.0, 1.0);
    let root = |a: f64, b: Complex64, k: f64| {
        // a μ² − b μ − k = 0, the root with Re > 0.
        (b + (b * b + 4.0 * a * k).sqrt()) / (2.0 * a)
    };
    for rpm in [0.0, 2000.0, 4000.0] {
        let spin = rpm * RAD_S_PER_RPM;
        for (whirl, gyro) in [(Whirl::Forward, spin), (Whirl::Backward, -spin)] {
            let s = ExactSolver::spinning(&rotor, spin, whirl).unwrap();
            let undamped = s.natural_frequencies(band(200.0)).unwrap().frequencies_hz;
            assert_eq!(undamped.len(), 2);
            let mut expect = vec![root(m, i * c, kt), root(id, gyro * ip + i * ct, kr)];
            expect.sort_by(|a, b| a.re.total_cmp(&b.re));
            let mut got: Vec<_> = undamped
                .iter()
                .map(|&f| s.damped_root(f).unwrap())
                .collect();
            got.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
            for (g, e) in got.iter().zip(&expect) {
                assert!(
                    rel(g.frequency_hz, e.re / (2.0 * PI)) < 1e-6,
                    "{rpm} {whirl:?}: {g:?} vs {e}"
                );
                assert!(
                    rel(g.decay_rate_1_s, e.im) < 1e-6,
                    "{rpm} {whirl:?}: {g:?} vs {e}"
                );
                assert!(rel(g.damping_ratio, e.im / e.norm()) < 1e-6);
            }
        }
    }
}

/// With the damper at the disk, the translation line stays at its damped frequency
/// ω_d = √(4mk_t − c²)/2m at every speed, so it meets 1× exactly there, forward and backward.
#[test]
fn damped_critical_speed_is_where_the_damped_frequency_meets_the_running_speed() {
    let (rotor, kt, _, m, _, _) = jeffcott();
    let c = 400.0;
    let rotor = common::edited(&rotor, |r| r.stations[0].c_w = c);
    let wd = (4.0 * m * kt - c * c).sqrt() / (2.0 * m);
    let d = diagram(&rotor, &speeds(4500.0, 16), 200.0, &[1.0]);
    assert!(d.damped);
    let near: Vec<_> = d
        .critical_speeds
        .iter()
        .filter(|s| (s.speed_rad_s - wd).abs() < 0.01 * wd)
        .collect();
    assert_eq!(near.len(), 2, "{:?}", d.critical_speeds);
    for s in near {
        assert!(rel(s.speed_rad_s, wd) < 1e-6, "{s:?} vs {wd} rad/s");
        assert!(rel(s.frequency_hz, wd / (2.0 * PI)) < 1e-6);
    }
}

#[test]
fn damped_bearings_give_the_same_whirl_roots_in_exact_and_fe() {
    let rotor = load(
        "models/exciter-bearings.toml",
        &[("stations.0.c_w", 2e5), ("stations.1.c_w", 2e5)],
    );
    assert!(rotor.is_damped());
    let fe = FeWhirlSolver::new(&rotor, FeOptions::default()).unwrap();
    for rpm in [0.0, 3600.0] {
        let spin = rpm * RAD_S_PER_RPM;
        for whirl in [Whirl::Forward, Whirl::Backward] {
            let s = ExactSolver::spinning(&rotor, spin, whirl).unwrap();
            let exact = s.natural_frequencies(band(400.0)).unwrap().frequencies_hz;
            let fe_u = fe.frequencies(spin, whirl, 400.0).unwrap().frequencies_hz;
            assert_eq!(exact.len(), fe_u.len());
            assert!(exact.len() >= 5);
            for (a, b) in exact.iter().zip(&fe_u) {
                let x = s.damped_root(*a).unwrap();
                let y = fe.damped_root(spin, whirl, *b).unwrap();
                assert!(
                    rel(y.frequency_hz, x.frequency_hz) < 5e-4,
                    "{rpm} {whirl:?}: {x:?} vs {y:?}"
                );
                assert!(
                    rel(y.damping_ratio, x.damping_ratio) < 1e-3,
                    "{rpm} {whirl:?}: {x:?} vs {y:?}"
                );
                assert!(x.damping_ratio > 0.0);
                eprintln!(
                    "{rpm} {whirl:?} {:.4} Hz ζ {:.5}: FE {:+.2e} / {:+.2e}",
                    x.frequency_hz,
                    x.damping_ratio,
                    y.frequency_hz / x.frequency_hz - 1.0,
                    y.damping_ratio / x.damping_ratio - 1.0
                );
            }
        }
    }
    // Without damping the continuation returns the undamped root itself.
    let plain = load("models/exciter-bearings.toml", &[]);
    let s = ExactSolver::spinning(&plain, 300.0, Whirl::Forward).unwrap();
    for f in s.natural_frequencies(band(400.0)).unwrap().frequencies_hz {
        let d = s.damped_root(f).unwrap();
        assert!(
            rel(d.frequency_hz, f) < 1e-10 && d.damping_ratio.abs() < 1e-10,
            "{f}: {d:?}"
        );
    }
}

/// A free rotor at speed: the rigid translation stays at zero, the rigid tilt becomes a
/// forward precession growing in proportion to the speed, nothing meets 1× below the first
/// bending mode (112 Hz > 60 Hz), and no spurious critical speed comes from the rigid roots.
#[test]
fn free_rotor_precesses_forward_and_has_no_critical_speed_below_its_bending_modes() {
    let rotor = load("models/exciter.toml", &[]);
    let c = diagram(&rotor, &speeds(3600.0, 7), 300.0, &[1.0]);
    assert!(c.critical_speeds.is_empty(), "{:?}", c.critical_speeds);
    assert_eq!(c.zero_roots, (1, 2));
    let precession = c
        .lines
        .iter()
        .find(|l| l.whirl == Whirl::Forward && l.frequencies_hz[1].is_some_and(|f| f < 20.0))
        .expect("a forward precession line");
    let slope: Vec<f64> = (1..7)
        .map(|k| precession.frequencies_hz[k].unwrap() * 2.0 * PI / c.speeds_rad_s[k])
        .collect();
    for s in &slope {
        assert!(
            rel(*s, slope[0]) < 2e-2 && *s > 0.05 && *s < 1.0,
            "{slope:?}"
        );
    }
}
