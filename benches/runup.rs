//! A 60 s, 4-channel (two X/Y probe pairs), 25.6 kHz coast-down from 3600 to 600 rpm, with a
//! keyphasor, analysed in memory: the speed profile, order tracking of 1× and 2× on every
//! channel, the critical speeds and the whirl of a probe pair (`order::analyze_runup`, what
//! `rotormodal runup` does after reading the file). The target is ≤ 1 s. Setup (making the
//! signals) excluded.
use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use rotormodal::order::{
    analyze_runup, CriticalOptions, RunupOptions, TachKind, TachOptions, TrackOptions,
};
use rotormodal::synth::{simulate_runup, Runup};

/// Two modes (2000 rpm, 2 %; 2900 rpm, 4 %) as seen by a probe of gain `g`.
fn response(g: f64) -> impl Fn(f64) -> Complex64 {
    move |w: f64| {
        let rpm = w * 30.0 / std::f64::consts::PI;
        [(2000.0, 0.02), (2900.0, 0.04)]
            .iter()
            .map(|&(n, z): &(f64, f64)| {
                let r = rpm / n;
                Complex64::new(r * r, 0.0) / Complex64::new(1.0 - r * r, 2.0 * z * r)
            })
            .sum::<Complex64>()
            * g
            * 1e-5
    }
}

fn bench(c: &mut Criterion) {
    let r = Runup {
        start_rpm: 3600.0,
        end_rpm: 600.0,
        duration_s: 60.0,
        sample_rate_hz: 25600.0,
        pulses_per_rev: 1,
        missing_pulses: vec![500],
        doubled_pulses: vec![900],
        noise_db: Some(40.0),
        seed: 3,
    };
    let (h1, h2) = (response(1.0), response(0.6));
    let h1y = |w: f64| h1(w) * Complex64::new(0.0, -1.0);
    let h2y = |w: f64| h2(w) * Complex64::new(0.0, -1.0);
    let s = simulate_runup(&r, &[&h1, &h1y, &h2, &h2y]);
    let names = ["x1", "y1", "x2", "y2"];
    let channels: Vec<(&str, &[f64])> = names
        .iter()
        .zip(&s.channels)
        .map(|(n, x)| (*n, x.as_slice()))
        .collect();
    let o = RunupOptions {
        tach: TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        },
        track: TrackOptions {
            orders: vec![1.0, 2.0],
            ..TrackOptions::default()
        },
        critical: CriticalOptions {
            operating_rpm: Some(3000.0),
            ..CriticalOptions::default()
        },
        probes: Some((0, 1)),
    };
    let mut g = c.benchmark_group("runup");
    g.sample_size(10);
    g.bench_function("coastdown_60s_4ch_25k6", |b| {
        b.iter(|| {
            analyze_runup(("keyphasor", &s.keyphasor), &channels, r.sample_rate_hz, &o).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
