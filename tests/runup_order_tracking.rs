//! Run-up analysis against closed forms: a pure order on a chirping speed (amplitude and phase
//! exact), and synthetic coast-downs whose 1× response is a known sum of modes, with a missing
//! and a doubled keyphasor pulse and white noise, for the critical speeds, the API 684
//! amplification factors and the forward/backward whirl of an anisotropic rotor.

mod common;
use num_complex::Complex64;
use rotormodal::order::{
    analyze_runup, CriticalOptions, Direction, RunupAnalysis, RunupOptions, TachKind, TachOptions,
    TrackOptions,
};
use rotormodal::synth::{simulate_runup, Runup};

fn coastdown(start: f64, end: f64, duration: f64, noise_db: Option<f64>, seed: u64) -> Runup {
    Runup {
        start_rpm: start,
        end_rpm: end,
        duration_s: duration,
        sample_rate_hz: 5120.0,
        pulses_per_rev: 1,
        missing_pulses: vec![37],
        doubled_pulses: vec![411],
        noise_db,
        seed,
    }
}

fn options(orders: Vec<f64>, probes: Option<(usize, usize)>) -> RunupOptions {
    RunupOptions {
        tach: TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        },
        track: TrackOptions {
            orders,
            ..TrackOptions::default()
        },
        critical: CriticalOptions::default(),
        probes,
    }
}

fn analyse(r: &Runup, h: &[&dyn Fn(f64) -> Complex64], o: &RunupOptions) -> RunupAnalysis {
    let s = simulate_runup(r, h);
    let names = ["x", "y", "z"];
    let ch: Vec<(&str, &[f64])> = s
        .channels
        .iter()
        .enumerate()
        .map(|(i, c)| (names[i], c.as_slice()))
        .collect();
    analyze_runup(("keyphasor", &s.keyphasor), &ch, r.sample_rate_hz, o).unwrap()
}

#[test]
fn a_pure_order_on_a_chirping_speed_has_its_amplitude_to_half_a_percent_and_phase_to_a_degree() {
    // x = A cos(θ − φ) with θ from a speed falling linearly from 3600 to 600 rpm in 12 s.
    let (a, phi) = (3.7e-5, 40f64.to_radians());
    let h = move |_w: f64| Complex64::from_polar(a, -phi);
    let r = coastdown(3600.0, 600.0, 12.0, None, 0);
    let res = analyse(&r, &[&h], &options(vec![1.0, 2.0], None));
    assert_eq!(res.profile.repairs.missing, 1);
    assert_eq!(res.profile.repairs.doubled, 1);
    let pts = &res.channels[0].track.points;
    assert!(pts.len() > 300, "{} points", pts.len());
    let (mut worst_a, mut worst_p): (f64, f64) = (0.0, 0.0);
    for p in pts {
        let c = p.phasors[0];
        worst_a = worst_a.max((c.norm() / a - 1.0).abs());
        let dp = (-c.arg() - phi).to_degrees();
        worst_p = worst_p.max(((dp + 180.0).rem_euclid(360.0) - 180.0).abs());
        assert!(
            p.phasors[1].norm() < 1e-3 * a,
            "order 2 leaks: {}",
            p.phasors[1].norm()
        );
    }
    eprintln!(
        "pure order: worst amplitude {:.4} %, phase {worst_p:.3}°",
        100.0 * worst_a
    );
    assert!(worst_a < 0.005, "amplitude off by {:.4} %", 100.0 * worst_a);
    assert!(worst_p < 1.0, "phase off by {worst_p:.3}°");
}

/// Unbalance response of a sum of modes: Σ r²/(1 − r² + 2iζr), r = Ω/ω_j (rpm, ζ).
fn modes_response(modes: &[(f64, f64)], scale: f64) -> impl Fn(f64) -> Complex64 + '_ {
    move |w: f64| {
        let rpm = w * 30.0 / std::f64::consts::PI;
        modes
            .iter()
            .map(|&(wn, z)| {
                let r = rpm / wn;
                Complex64::new(r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * z * r)
            })
            .sum::<Complex64>()
            * scale
    }
}

/// The closed form's amplitude peaks (rpm) between 1000 and 3000 rpm, on a 0.01 rpm grid.
fn closed_form_peaks(h: &dyn Fn(f64) -> Complex64) -> Vec<f64> {
    let n = 200_001;
    let rpm: Vec<f64> = (0..n).map(|i| 1000.0 + 0.01 * i as f64).collect();
    let a: Vec<f64> = rpm
        .iter()
        .map(|r| h(r * std::f64::consts::PI / 30.0).norm())
        .collect();
    (1..n - 1)
        .filter(|&i| a[i] > a[i - 1] && a[i] >= a[i + 1])
        .map(|i| rpm[i])
        .collect()
}

/// Seeds per noise level; every one must pass, at any `ROTORMODAL_SEED_OFFSET` (checked at
/// unset, 7 and 1000). The 0.3 % and 10 % bounds are several standard errors wide at 20 dB;
/// the significance tests that tell a critical from a noise bump (the lag's rise through an
/// amplitude peak, ≥ 5 SE where resonances stand ≥ 20 and bumps ≤ 2; a phase turn without an
/// amplitude peak, ≥ 8 SE where the 8 % mode stands ≥ 20 and noise ≤ 4.3) were set on 600
/// simulated tracks of other seeds, so a failure here is a real change, not a rare draw.
const SEEDS: u64 = 10;

#[test]
fn two_criticals_ten_percent_apart_are_found_to_a_third_of_a_percent_with_af_to_ten_percent() {
    let modes = [(2000.0, 0.02), (2200.0, 0.02)];
    let h = modes_response(&modes, 50e-6);
    let truth = closed_form_peaks(&h);
    assert_eq!(truth.len(), 2);
    let (mut worst_speed, mut worst_af) = (0.0_f64, 0.0_f64);
    for db in [40.0, 20.0] {
        for s in 0..SEEDS {
            let r = coastdown(3000.0, 1000.0, 60.0, Some(db), common::seed(10 + s));
            let res = analyse(&r, &[&h], &options(vec![1.0], None));
            let c = &res.channels[0].criticals;
            assert_eq!(c.len(), 2, "{db} dB seed {s}: {c:#?}");
            for (k, m) in c.iter().enumerate() {
                let err = (m.speed_rpm / truth[k] - 1.0).abs();
                assert!(
                    err < 0.003,
                    "{db} dB: critical {k} at {} vs {}",
                    m.speed_rpm,
                    truth[k]
                );
                let af = m.amplification_factor.expect("both half-power points");
                let want = 1.0 / (2.0 * modes[k].1);
                worst_speed = worst_speed.max(err);
                worst_af = worst_af.max((af / want - 1.0).abs());
                assert!((af / want - 1.0).abs() < 0.10, "{db} dB: AF {af} vs {want}");
                let dphi = m.phase_change_deg.unwrap();
                assert!((dphi - 90.0).abs() < 25.0, "phase change {dphi}");
            }
        }
    }
    eprintln!(
        "two criticals 10 % apart: worst speed {:.3} %, AF {:.1} %",
        100.0 * worst_speed,
        100.0 * worst_af
    );
}

#[test]
fn an_eight_percent_critical_has_its_af_to_ten_percent_and_a_close_neighbour_is_not_overclaimed() {
    let single = [(2000.0, 0.08)];
    let h = modes_response(&single, 50e-6);
    let truth = closed_form_peaks(&h);
    let pair = [(2000.0, 0.02), (2200.0, 0.08)];
    let h2 = modes_response(&pair, 50e-6);
    let truth2 = closed_form_peaks(&h2);
    for db in [40.0, 20.0] {
        for s in 0..SEEDS {
            let r = coastdown(3000.0, 1000.0, 60.0, Some(db), common::seed(20 + s));
            let res = analyse(&r, &[&h, &h2], &options(vec![1.0], None));
            // Noise bumps low on the flank (whose amplitude falls to 1/√2 by the flank's own
            // slope) are not criticals: the phase does not turn through them.
            let c = &res.channels[0].criticals;
            assert_eq!(c.len(), 1, "{db} dB seed {s}: {c:#?}");
            assert!(
                (c[0].speed_rpm / truth[0] - 1.0).abs() < 0.003,
                "{} vs {}",
                c[0].speed_rpm,
                truth[0]
            );
            let af = c[0].amplification_factor.unwrap();
            eprintln!(
                "8 % mode {db} dB seed {s}: speed {:.3} %, AF {:.1} %",
                100.0 * (c[0].speed_rpm / truth[0] - 1.0),
                100.0 * (af / 6.25 - 1.0)
            );
            assert!((af / 6.25 - 1.0).abs() < 0.10, "{db} dB: AF {af}");
            // The 8 % mode 10 % above a 2 % one: its amplitude never falls to 1/√2 of its
            // peak below it, and its top stands 1 % above the valley (about one standard error
            // of the smoothed amplitude at 20 dB), so it is found by its phase turn or its
            // one-sided peak; either way no AF is claimed for it, and a note says why.
            let c2 = &res.channels[1].criticals;
            assert_eq!(c2.len(), 2, "{db} dB seed {s}: {c2:#?}");
            assert!(
                (c2[0].speed_rpm / truth2[0] - 1.0).abs() < 0.003,
                "{db} dB: {} vs {}",
                c2[0].speed_rpm,
                truth2[0]
            );
            assert!((c2[0].amplification_factor.unwrap() * 0.04 - 1.0).abs() < 0.10);
            // The 8 % mode's top is flat to 1 % over ±50 rpm: its speed (amplitude peak or
            // fastest phase turn, 2200 to 2300 rpm) is asserted within 5 % of the amplitude
            // peak only; it claims no AF and says why.
            let c = &c2[1];
            assert!(
                (c.speed_rpm / truth2[1] - 1.0).abs() < 0.05,
                "{db} dB seed {s}: {} vs {}",
                c.speed_rpm,
                truth2[1]
            );
            assert!(
                c.amplification_factor.is_none() && !c.notes.is_empty(),
                "{c:#?}"
            );
            eprintln!(
                "2 % beside 8 % {db} dB seed {s}: 2 % mode speed {:.3} %, AF {:.1} %; 8 % mode at {:.0} rpm ({:.2} % from its flat top's peak), no AF",
                100.0 * (c2[0].speed_rpm / truth2[0] - 1.0),
                100.0 * (c2[0].amplification_factor.unwrap() * 0.04 - 1.0),
                c.speed_rpm,
                100.0 * (c.speed_rpm / truth2[1] - 1.0)
            );
        }
    }
}

#[test]
fn forward_and_backward_whirl_are_told_apart_on_anisotropic_supports() {
    // x and y planes with their own modes (2000 and 2200 rpm, 2 %); the unbalance force
    // mε Ω² (cos θ, sin θ): X = Re(H_x u e^{iθ}), Y = Re(−i H_y u e^{iθ}).
    let hx_modes = [(2000.0, 0.02)];
    let hy_modes = [(2200.0, 0.02)];
    let hx = modes_response(&hx_modes, 50e-6);
    let hy0 = modes_response(&hy_modes, 50e-6);
    let hy = |w: f64| hy0(w) * Complex64::new(0.0, -1.0);
    // Closed form: backward where |H_x − H_y| > |H_x + H_y|, i.e. Re(H_x conj H_y) < 0.
    let back = |rpm: f64| {
        let w = rpm * std::f64::consts::PI / 30.0;
        (hx(w) * hy0(w).conj()).re < 0.0
    };
    let grid: Vec<f64> = (0..20_001).map(|i| 1000.0 + 0.1 * i as f64).collect();
    let lo = *grid.iter().find(|&&r| back(r)).unwrap();
    let hi = *grid.iter().rev().find(|&&r| back(r)).unwrap();
    for db in [40.0, 20.0] {
        for s in 0..SEEDS {
            let r = coastdown(3000.0, 1000.0, 60.0, Some(db), common::seed(30 + s));
            let res = analyse(&r, &[&hx, &hy], &options(vec![1.0], Some((0, 1))));
            let w = res.whirl.as_ref().unwrap();
            assert_eq!(
                w.backward_ranges_rpm.len(),
                1,
                "{db} dB: {:?}",
                w.backward_ranges_rpm
            );
            let [a, b] = w.backward_ranges_rpm[0];
            assert!(
                (a / lo - 1.0).abs() < 0.01 && (b / hi - 1.0).abs() < 0.01,
                "[{a}, {b}] vs [{lo}, {hi}]"
            );
            let at = |rpm: f64| {
                w.points
                    .iter()
                    .min_by(|p, q| {
                        (p.speed_rpm - rpm)
                            .abs()
                            .total_cmp(&(q.speed_rpm - rpm).abs())
                    })
                    .unwrap()
                    .direction
            };
            assert_eq!(at(1500.0), Direction::Forward);
            assert_eq!(at(0.5 * (lo + hi)), Direction::Backward);
            assert_eq!(at(2800.0), Direction::Forward);
            let (cx, cy) = (&res.channels[0].criticals, &res.channels[1].criticals);
            assert_eq!((cx.len(), cy.len()), (1, 1), "{cx:#?} {cy:#?}");
            eprintln!(
                "whirl {db} dB seed {s}: backward [{a:.1}, {b:.1}] rpm vs [{lo:.1}, {hi:.1}]; criticals x {:.3} %, y {:.3} %",
                100.0 * (cx[0].speed_rpm / closed_form_peaks(&hx)[0] - 1.0),
                100.0 * (cy[0].speed_rpm / closed_form_peaks(&hy)[0] - 1.0)
            );
            assert!((cx[0].speed_rpm / closed_form_peaks(&hx)[0] - 1.0).abs() < 0.003);
            assert!((cy[0].speed_rpm / closed_form_peaks(&hy)[0] - 1.0).abs() < 0.003);
        }
    }
}
