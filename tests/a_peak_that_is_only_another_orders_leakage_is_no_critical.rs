//! A peak of one order that is only the leakage of another order changing within a revolution
//! is no critical: on a fast coast-down through a 2 % critical the 1×'s phasor turns by a
//! fifth of its circle per revolution there, and a block's DFT puts 4–5 % of it into order 2
//! (the run-up trial listed such 2× "criticals" with AF 50–100). A real 2× critical, away
//! from the 1×'s, is kept; and k marks counted as more (`--pulses-per-rev` too large) put the
//! 1× at a higher order, with a warning naming the right count.
mod common;
use num_complex::Complex64;
use rotormodal::order::{
    analyze_runup, CriticalOptions, RunupOptions, TachKind, TachOptions, TrackOptions,
};
use rotormodal::synth::{simulate_runup, Runup};
use std::io::Write;

/// One mode's unbalance response r²/(1 − r² + 2iζr), r = Ω/ω (rpm), scaled to 1e-4.
fn mode(wn_rpm: f64, zeta: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let r = w * 30.0 / std::f64::consts::PI / wn_rpm;
        1e-4 * Complex64::new(r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * zeta * r)
    }
}

/// 3600 → 600 rpm in 10 s at 5120 Hz (the trial's fast coast-down: the 2 % critical's
/// half-power band crossed in 9 revolutions), a missing and a doubled pulse.
fn fast(seed: u64, pulses_per_rev: usize) -> Runup {
    Runup {
        start_rpm: 3600.0,
        end_rpm: 600.0,
        duration_s: 10.0,
        sample_rate_hz: 5120.0,
        pulses_per_rev,
        missing_pulses: vec![37],
        doubled_pulses: vec![211],
        noise_db: Some(40.0),
        seed,
    }
}

fn options(orders: Vec<f64>) -> RunupOptions {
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
        probes: None,
    }
}

/// Five seeds, every one must pass (at any `ROTORMODAL_SEED_OFFSET`): the phantom 2× peaks
/// stood 0.9–1.1 times the leakage bound against the 3 required, the 1× critical some 100
/// standard errors out of its own floor, so neither is a rare draw.
#[test]
fn the_leakage_of_a_fast_sweeps_1x_into_order_2_is_not_listed_as_a_critical() {
    let h = mode(2000.0, 0.02);
    let peak = 2000.0 / (1.0f64 - 2.0 * 0.02 * 0.02).sqrt();
    for n in 0..5 {
        let r = fast(common::seed(40 + n), 1);
        let s = simulate_runup(&r, &[&h]);
        let res = analyze_runup(
            ("keyphasor", &s.keyphasor),
            &[("x", &s.channels[0])],
            r.sample_rate_hz,
            &options(vec![1.0, 2.0]),
        )
        .unwrap();
        let ch = &res.channels[0];
        let listed: Vec<(f64, f64)> = ch
            .criticals
            .iter()
            .map(|c| (c.order, c.speed_rpm))
            .collect();
        assert_eq!(
            listed.len(),
            1,
            "seed {n}: {listed:?}, notes {:?}",
            ch.notes
        );
        assert_eq!(listed[0].0, 1.0, "{listed:?}");
        assert!(common::rel(listed[0].1, peak) < 0.003, "{listed:?}");
        assert_eq!(
            ch.track.orders,
            vec![1.0, 2.0],
            "the track holds the orders asked for"
        );
    }
}

/// A 2× excitation of the same mode (an order-2 critical at 1000 rpm, 20 % of the 1×'s
/// amplitude) is listed within 0.3 % of its closed-form peak, 3 seeds. The coast-down takes
/// 60 s (the 2× band, 40 rpm of shaft speed at 1000 rpm, is crossed in 13 revolutions; in
/// 10 s it is crossed in 2, which one-revolution blocks cannot resolve).
#[test]
fn a_real_2x_critical_away_from_the_1x_is_kept() {
    let h = mode(2000.0, 0.02);
    let peak2 = 1000.0 / (1.0f64 - 2.0 * 0.02 * 0.02).sqrt();
    for n in 0..3 {
        let mut r = fast(common::seed(50 + n), 1);
        r.duration_s = 60.0;
        let s = simulate_runup(&r, &[&h]);
        let fs = r.sample_rate_hz;
        let x: Vec<f64> = s.channels[0]
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let t = i as f64 / fs;
                let w = r.speed_rad_s(t);
                // The 2× force grows as Ω² like the unbalance's: H at 2Ω, a fifth of the 1×'s.
                v + 0.2 * (h(2.0 * w) / 4.0 * Complex64::from_polar(1.0, 2.0 * r.angle_rad(t))).re
            })
            .collect();
        let res = analyze_runup(
            ("keyphasor", &s.keyphasor),
            &[("x", &x)],
            fs,
            &options(vec![1.0, 2.0]),
        )
        .unwrap();
        let twos: Vec<f64> = res.channels[0]
            .criticals
            .iter()
            .filter(|c| c.order == 2.0)
            .map(|c| c.speed_rpm)
            .collect();
        assert_eq!(
            twos.len(),
            1,
            "seed {n}: {twos:?} {:?}",
            res.channels[0].notes
        );
        assert!(
            common::rel(twos[0], peak2) < 0.003,
            "{twos:?} against {peak2}"
        );
    }
}

fn write_csv(path: &std::path::Path, r: &Runup, s: &rotormodal::synth::RunupSignals) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    writeln!(f, "time,keyphasor,x@0.5 [um]").unwrap();
    for i in 0..s.keyphasor.len() {
        let t = i as f64 / r.sample_rate_hz;
        writeln!(
            f,
            "{t:.7},{:.4},{:.6e}",
            s.keyphasor[i],
            1e6 * s.channels[0][i]
        )
        .unwrap();
    }
}

/// A wheel of 4 marks read as 8: the 1× shows at order 2 (order 1 holds its leakage and the
/// noise, 1/1500 of order 2's power here against the 1/100 the warning needs); no critical is
/// listed on order 1, and a warning names `--pulses-per-rev 4`, with which the critical is
/// found within 0.3 %.
#[test]
fn too_many_pulses_per_rev_are_warned_about_and_list_no_phantom_critical() {
    let d = tempfile::tempdir().unwrap();
    let mut r = fast(common::seed(60), 4);
    r.duration_s = 20.0;
    let h = mode(2000.0, 0.02);
    let s = simulate_runup(&r, &[&h]);
    let path = d.path().join("ppr4.csv");
    write_csv(&path, &r, &s);
    let p = path.to_str().unwrap();
    let run = |ppr: &str| {
        let (code, out, stderr) =
            common::cli(&["runup", p, "--pulses-per-rev", ppr, "--format", "json"]);
        assert_eq!(code, Some(0), "{stderr}");
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        (v["runups"][0]["critical_speeds"].clone(), stderr)
    };
    let (crit8, err8) = run("8");
    assert_eq!(crit8.as_array().unwrap().len(), 0, "{crit8}");
    assert!(err8.contains("--pulses-per-rev 4"), "{err8}");
    let (crit4, err4) = run("4");
    assert!(!err4.contains("--pulses-per-rev 2"), "{err4}");
    let speed = crit4[0]["speed_rpm"].as_f64().unwrap();
    assert!(
        common::rel(speed, 2000.0 / (1.0f64 - 8e-4).sqrt()) < 0.003,
        "{crit4}"
    );
}
