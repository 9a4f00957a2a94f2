//! The signal chain on a 60 s, 3-channel (force + 2 accelerometers), 51.2 kHz hammer recording,
//! as CSV (~190 MB) and as 16-bit WAV (~18 MB), written once to target/bench-data/.
//! Times: reading only (criterion reports MB/s), and the whole `peaks` chain per file
//! (read, hits, windows, FFT, H1/H2/coherence, peak picking). Setup (writing the files) excluded.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rotormodal::signal::analysis::{analyze_file, ChainOptions};
use rotormodal::signal::io::{read, write_wav, ReadOptions, WavFormat};
use rotormodal::signal::spectrum::Analyzer;
use rotormodal::synth::{simulate, HammerTest, ModalTerm};
use std::io::Write;
use std::path::{Path, PathBuf};

pub const FS: f64 = 51200.0;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench-data")
}

/// Writes the recording once: 12 hits, modes between 100 Hz and 6 kHz, 50 dB noise.
fn files() -> (PathBuf, PathBuf) {
    let dir = data_dir();
    let (csv, wav) = (
        dir.join("hammer-60s-3ch.csv"),
        dir.join("hammer-60s-3ch.wav"),
    );
    if csv.exists() && wav.exists() {
        return (csv, wav);
    }
    std::fs::create_dir_all(&dir).unwrap();
    let test = HammerTest {
        sample_rate_hz: FS,
        duration_s: 60.0,
        hit_times_s: (0..12).map(|k| 0.5 + 5.0 * k as f64).collect(),
        pulse_s: 0.0002,
        peak_force_n: 1000.0,
        double_hit: None,
        clip_fraction: None,
        noise_db: Some(50.0),
        seed: 5,
    };
    let modes = |sign: f64| -> Vec<ModalTerm> {
        [
            (103.1, 0.01, 1.0),
            (389.1, 0.008, -0.6),
            (1210.0, 0.006, 0.5),
            (2650.0, 0.005, -0.4),
            (4100.0, 0.004, 0.3),
            (5900.0, 0.004, -0.3),
        ]
        .iter()
        .map(|&(f, z, r)| ModalTerm {
            frequency_hz: f,
            damping_ratio: z,
            residue_per_kg: sign * r * 1e-3,
        })
        .collect()
    };
    let a = simulate(&modes(1.0), &test);
    let b = simulate(
        &modes(-0.7),
        &HammerTest {
            seed: 6,
            ..test.clone()
        },
    );
    let mut w = std::io::BufWriter::new(std::fs::File::create(&csv).unwrap());
    writeln!(w, "time_s,force [N],acc1 [m/s^2],acc2 [m/s^2]").unwrap();
    for k in 0..a.force_n.len() {
        writeln!(
            w,
            "{:.8e},{:.8e},{:.8e},{:.8e}",
            k as f64 / FS,
            a.force_n[k],
            a.acceleration_m_s2[k],
            b.acceleration_m_s2[k]
        )
        .unwrap();
    }
    drop(w);
    let peak = |x: &[f64]| x.iter().map(|v| v.abs()).fold(0.0, f64::max) * 1.05;
    write_wav(
        &wav,
        FS as u32,
        &[
            ("force", "N", &a.force_n),
            ("acc1", "m/s^2", &a.acceleration_m_s2),
            ("acc2", "m/s^2", &b.acceleration_m_s2),
        ],
        &[
            peak(&a.force_n),
            peak(&a.acceleration_m_s2),
            peak(&b.acceleration_m_s2),
        ],
        WavFormat::Int16,
    )
    .unwrap();
    (csv, wav)
}

fn bench(c: &mut Criterion) {
    let (csv, wav) = files();
    let o = ReadOptions::default();
    let mut g = c.benchmark_group("read");
    g.sample_size(10);
    g.throughput(Throughput::Bytes(std::fs::metadata(&csv).unwrap().len()));
    g.bench_function("CSV 60 s x 3 ch x 51.2 kHz", |b| {
        b.iter(|| read(&csv, &o).unwrap())
    });
    g.throughput(Throughput::Bytes(std::fs::metadata(&wav).unwrap().len()));
    g.bench_function("WAV16 60 s x 3 ch x 51.2 kHz", |b| {
        b.iter(|| read(&wav, &o).unwrap())
    });
    g.finish();
    let mut g = c.benchmark_group("peaks pipeline");
    g.sample_size(10);
    let chain = ChainOptions::default();
    g.bench_function("WAV16 60 s x 3 ch (read, 12 hits, H1, peaks)", |b| {
        b.iter(|| analyze_file(&wav, &o, &chain, &mut Analyzer::new()).unwrap())
    });
    g.bench_function("CSV 60 s x 3 ch (read, 12 hits, H1, peaks)", |b| {
        b.iter(|| analyze_file(&csv, &o, &chain, &mut Analyzer::new()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
