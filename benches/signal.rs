//! The signal chain on a 60 s, 3-channel (force + 2 accelerometers), 51.2 kHz hammer recording,
//! as CSV (~190 MB) and as 16-bit WAV (~18 MB), written once to target/bench-data/.
//! Times, each stage on its own: reading CSV, WAV and LVM (criterion reports MB/s); the spectrum
//! and FRF of one hit; peak picking with pole fits on one FRF; and the whole `peaks` chain per
//! file (read, hits, windows, FFT, H1/H2/coherence, peaks). Setup (writing the files) excluded.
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
    // An LVM of the first 10 s (LabVIEW text: header, X_Value column).
    let lvm = data_dir().join("hammer-10s-3ch.lvm");
    if !lvm.exists() {
        let rec = match read(&csv, &o).unwrap() {
            rotormodal::signal::io::Input::Time(r) => r,
            _ => unreachable!(),
        };
        let n = (10.0 * FS) as usize;
        let mut w = std::io::BufWriter::new(std::fs::File::create(&lvm).unwrap());
        write!(w, "LabVIEW Measurement\t\nSeparator\tTab\nDecimal_Separator\t.\n***End_of_Header***\t\n\t\nChannels\t3\t\nSamples\t{n}\t\nDelta_X\t{}\t\n***End_of_Header***\t\nX_Value\tforce\tacc1\tacc2\tComment\n", 1.0 / FS).unwrap();
        for k in 0..n {
            writeln!(
                w,
                "{:.8e}\t{:.8e}\t{:.8e}\t{:.8e}",
                k as f64 / FS,
                rec.channels[0].samples[k],
                rec.channels[1].samples[k],
                rec.channels[2].samples[k]
            )
            .unwrap();
        }
    }
    let mut g = c.benchmark_group("read LVM");
    g.sample_size(10);
    g.throughput(Throughput::Bytes(std::fs::metadata(&lvm).unwrap().len()));
    g.bench_function("LVM 10 s x 3 ch x 51.2 kHz", |b| {
        b.iter(|| read(&lvm, &o).unwrap())
    });
    g.finish();

    // One hit's FRF (H1, H2, coherence of 2 responses), plans reused; and peak picking on it.
    let rec = match read(&wav, &o).unwrap() {
        rotormodal::signal::io::Input::Time(r) => r,
        _ => unreachable!(),
    };
    let mut hits = rotormodal::signal::hits::find_hits(&rec, &Default::default()).unwrap();
    hits.hits.truncate(1);
    let mut an = Analyzer::new();
    let so = rotormodal::signal::spectrum::SpectrumOptions::default();
    let _ = an.spectra(&rec, &hits, &so);
    c.bench_function(
        "spectrum and FRF of one hit (3 ch, record of one hit)",
        |b| b.iter(|| an.spectra(&rec, &hits, &so)),
    );
    let s = an.spectra(&rec, &hits, &so);
    let h1 = s.responses[0].h1.clone().unwrap();
    let mag: Vec<f64> = s.responses[0].power.iter().map(|v| v.sqrt()).collect();
    let model = rotormodal::signal::peaks::PoleModel::Discrete {
        dt_s: 1.0 / FS,
        delay_samples: 0,
    };
    let po = rotormodal::signal::peaks::PeakOptions {
        fmax_hz: Some(8000.0),
        ..Default::default()
    };
    c.bench_function("peak picking with pole fits on one FRF", |b| {
        b.iter(|| {
            rotormodal::signal::peaks::pick(
                &s.frequencies_hz,
                &mag,
                &h1,
                model,
                s.added_decay_rate,
                s.responses[0].coherence.as_deref(),
                &po,
            )
        })
    });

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
