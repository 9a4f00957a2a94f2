//! The modal estimator (`estimate_files`, as `peaks` runs it after the signal chain) on long
//! records and many modes (issue 27's speed targets): the real ARTS cantilever (49.6 s,
//! response only, 30 s records, 24 778 lines; target ≤ 1 s), the five 1 s pyFRF records
//! (target ≤ 0.5 s), and the hammer cases' 24 modes over three decades (20 Hz–10 kHz, fs
//! 25.6 kHz, three recordings of five hits 4 s apart, 40 dB; target ≤ 3 s). The signal chain
//! runs once, outside the timing. Compare with main by running this bench on each tree in the
//! same session (`cargo bench --bench modal_long`); the real records are skipped where
//! `../shared/data/realworld/` is absent.
use criterion::{criterion_group, criterion_main, Criterion};
use rotormodal::modal::{analyze_inputs, analyze_test, estimate_files};
use rotormodal::signal::analysis::{ChainOptions, FileResult};
use rotormodal::signal::io::{recording_from_arrays, ForceChannel, Input, ReadOptions};
use rotormodal::synth::{simulate, HammerTest, ModalTerm};
use std::path::PathBuf;
use std::time::Duration;

fn real(rel: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data/realworld")
        .join(rel);
    p.exists().then_some(p)
}

fn analysed(paths: &[PathBuf]) -> Vec<FileResult> {
    analyze_test(paths, &ReadOptions::default(), &ChainOptions::default()).unwrap()
}

/// The hammer cases' 24 modes (`tests/hammer_cases.rs::twenty_four`): f_k = 20 · 500^(k/23)
/// Hz, ζ 1 %, shapes sin a, cos 1.7a, 1 (a = 0.7k + 0.3) at P0, P1, P2; hits at P0, P1, P2,
/// accelerometer at P2; noise 40 dB below each channel's peak.
fn twenty_four() -> Vec<FileResult> {
    let modes: Vec<(f64, [f64; 3])> = (0..24)
        .map(|k| {
            let a = 0.7 * k as f64 + 0.3;
            (
                20.0 * 500f64.powf(k as f64 / 23.0),
                [a.sin(), (1.7 * a).cos(), 1.0],
            )
        })
        .collect();
    let inputs = (0..3)
        .map(|p| {
            let terms: Vec<ModalTerm> = modes
                .iter()
                .map(|(f, s)| ModalTerm {
                    frequency_hz: *f,
                    damping_ratio: 0.01,
                    residue_per_kg: 1e-3 * s[p] * s[2],
                })
                .collect();
            let t = HammerTest {
                sample_rate_hz: 25600.0,
                duration_s: 20.5,
                hit_times_s: (0..5).map(|k| 0.5 + 4.0 * k as f64).collect(),
                pulse_s: 0.00005,
                peak_force_n: 500.0,
                double_hit: None,
                clip_fraction: None,
                noise_db: Some(40.0),
                seed: 11 + p as u64,
            };
            let s = simulate(&terms, &t);
            let channels = vec![
                ("force".to_string(), "N".to_string(), s.force_n),
                (
                    "acc_p2".to_string(),
                    "m/s^2".to_string(),
                    s.acceleration_m_s2,
                ),
            ];
            let name = format!("hit_p{p}.csv");
            let read = ReadOptions {
                force: ForceChannel::Auto,
                ..ReadOptions::default()
            };
            let rec = recording_from_arrays(&name, 25600.0, channels, &read).unwrap();
            (PathBuf::from(name), Input::Time(rec))
        })
        .collect();
    analyze_inputs(inputs, &ChainOptions::default()).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("estimator on long records");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    if let Some(p) = real("arts-lab-cantilever-beam-impulse/timeseries_data.lvm") {
        let files = analysed(&[p]);
        g.bench_function("ARTS cantilever, 49.6 s response only", |b| {
            b.iter(|| estimate_files(&files, None, None, None).unwrap())
        });
    }
    if let Some(dir) = real("ladisk-pyfrf-impact-hammer") {
        let paths: Vec<PathBuf> = (1..=5)
            .map(|i| dir.join(format!("measurements_{i}.npy")))
            .collect();
        let files = analysed(&paths);
        g.bench_function("pyFRF, 5 x 1 s at 25.6 kHz", |b| {
            b.iter(|| estimate_files(&files, None, None, None).unwrap())
        });
    }
    let files = twenty_four();
    g.bench_function("24 modes over three decades, 3 x 20 s at 25.6 kHz", |b| {
        b.iter(|| estimate_files(&files, None, None, None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
