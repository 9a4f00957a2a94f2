//! The signal chain against synthetic hammer tests whose modes are known.
mod common;
use rotormodal::signal::analysis::{analyze_file, ChainOptions};
use rotormodal::signal::io::ReadOptions;
use rotormodal::signal::spectrum::Analyzer;
use rotormodal::synth::{simulate, write_recording, HammerTest, ModalTerm, OutputFormat};

/// Table 2's frequencies with assorted damping and residues, plus a rigid-body mode.
fn modes() -> Vec<ModalTerm> {
    [
        (103.1, 0.010, 1.0),
        (173.4, 0.008, -0.6),
        (232.8, 0.012, 0.8),
        (389.1, 0.006, 0.5),
        (610.9, 0.010, -0.7),
        (0.0, 0.0, 0.3),
    ]
    .iter()
    .map(|&(f, z, r)| ModalTerm {
        frequency_hz: f,
        damping_ratio: z,
        residue_per_kg: r * 1e-3,
    })
    .collect()
}

fn test(noise_db: Option<f64>) -> HammerTest {
    test_seeded(noise_db, common::seed(7))
}

fn test_seeded(noise_db: Option<f64>, seed: u64) -> HammerTest {
    HammerTest {
        sample_rate_hz: 5120.0,
        duration_s: 20.0,
        hit_times_s: vec![0.5, 4.5, 8.5, 12.5, 16.5],
        pulse_s: 0.0008,
        peak_force_n: 500.0,
        double_hit: None,
        clip_fraction: None,
        noise_db,
        seed,
    }
}

/// Simulates the test, writes it in `format` and runs the chain with default options.
fn record_and_analyze(
    m: &[ModalTerm],
    t: &HammerTest,
    format: OutputFormat,
    path: &std::path::Path,
) -> rotormodal::signal::analysis::FileResult {
    let s = simulate(m, t);
    write_recording(
        path,
        format,
        t.sample_rate_hz,
        &s.force_n,
        &s.acceleration_m_s2,
        None,
    )
    .unwrap();
    analyze_file(
        path,
        &ReadOptions::default(),
        &ChainOptions::default(),
        &mut Analyzer::new(),
    )
    .unwrap()
}

/// The worst relative frequency error and the worst relative damping error of one recording,
/// after asserting that it gives every mode, nothing else, and coherence above 0.99.
fn worst_errors(format: OutputFormat, ext: &str, t: &HammerTest) -> (f64, f64) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("hits.{ext}"));
    let r = record_and_analyze(&modes(), t, format, &path);
    assert_eq!(r.hits.len(), 5, "seed {}", t.seed);
    assert!(r.warnings.is_empty(), "seed {}: {:?}", t.seed, r.warnings);
    let peaks = &r.channels[0].peaks;
    let truth: Vec<ModalTerm> = modes()
        .into_iter()
        .filter(|m| m.frequency_hz > 0.0)
        .collect();
    assert_eq!(
        peaks.len(),
        truth.len(),
        "seed {}: every mode and nothing else: {:?}",
        t.seed,
        peaks.iter().map(|p| p.frequency_hz).collect::<Vec<_>>()
    );
    let (mut df, mut dz) = (0.0_f64, 0.0_f64);
    for (p, m) in peaks.iter().zip(truth) {
        df = df.max((p.frequency_hz - m.frequency_hz).abs() / m.frequency_hz);
        let z = p.damping_ratio.expect("damping estimated");
        dz = dz.max((z - m.damping_ratio).abs() / m.damping_ratio);
        assert!(p.coherence.unwrap() > 0.99, "seed {}", t.seed);
    }
    (df, dz)
}

/// Median and the 90 % range (5th to 95th percentile, nearest rank) of `x`.
fn spread(x: &mut [f64]) -> (f64, f64, f64) {
    x.sort_by(f64::total_cmp);
    let at = |q: f64| x[((q * (x.len() - 1) as f64).round()) as usize];
    (at(0.5), at(0.05), at(0.95))
}

/// Runs the chain on `seeds` noise draws and asserts that the worst frequency and damping
/// errors of every draw stay within the tolerances (the rule: the claim holds on every seed,
/// not on a median). Prints the median and 90 % range, the figures docs/validation.md quotes.
fn check_over_seeds(
    format: OutputFormat,
    ext: &str,
    noise_db: f64,
    seeds: u64,
    rel_tol: f64,
    zeta_tol: f64,
) {
    let (mut f, mut z) = (Vec::new(), Vec::new());
    for k in 0..seeds {
        let t = test_seeded(Some(noise_db), common::seed(100 + k));
        let (df, dz) = worst_errors(format, ext, &t);
        f.push(df);
        z.push(dz);
    }
    let (fm, f5, f95) = spread(&mut f);
    let (zm, z5, z95) = spread(&mut z);
    println!(
        "{ext} at {noise_db} dB over {seeds} seeds: worst frequency error median {:.4} % \
         (90 % range {:.4}-{:.4} %), worst damping error median {:.1} % ({:.1}-{:.1} %)",
        100.0 * fm,
        100.0 * f5,
        100.0 * f95,
        100.0 * zm,
        100.0 * z5,
        100.0 * z95
    );
    assert!(
        f[f.len() - 1] <= rel_tol,
        "worst frequency error {:e}",
        f[f.len() - 1]
    );
    assert!(
        z[z.len() - 1] <= zeta_tol,
        "worst damping error {:e}",
        z[z.len() - 1]
    );
}

#[test]
fn noiseless_wav_float_recording_gives_the_modes_exactly() {
    let (df, dz) = worst_errors(OutputFormat::WavF32, "wav", &test(None));
    // 2.5e-6 measured: the bias of the peak interpolation, no noise involved.
    assert!(df <= 3e-6 && dz <= 0.01, "{df:e} {dz:e}");
}

#[test]
fn sixteen_bit_wav_at_40_db_gives_frequencies_within_0_05_percent_and_damping_within_10_percent_on_every_one_of_ten_seeds(
) {
    check_over_seeds(OutputFormat::Wav16, "wav", 40.0, 10, 5e-4, 0.10);
}

#[test]
fn csv_at_40_db_gives_frequencies_within_0_05_percent_and_damping_within_10_percent_on_every_one_of_ten_seeds(
) {
    check_over_seeds(OutputFormat::Csv, "csv", 40.0, 10, 5e-4, 0.10);
}

/// Over ten noise draws (the rule: every draw, every mode within 0.05 %).
#[test]
fn response_only_recording_gives_the_modes_from_the_spectrum() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("free_decay.csv");
    let mut worst = Vec::new();
    for k in 0..10 {
        let mut t = test_seeded(Some(40.0), common::seed(200 + k));
        t.hit_times_s = vec![0.5];
        t.duration_s = 6.0;
        let s = simulate(&modes(), &t);
        // Only the response, as from an accelerometer without a hammer channel.
        let mut csv = String::from("time_s,acc [m/s^2]\n");
        for (k, a) in s.acceleration_m_s2.iter().enumerate() {
            csv.push_str(&format!("{},{a:e}\n", k as f64 / t.sample_rate_hz));
        }
        std::fs::write(&path, csv).unwrap();
        let mut o = ChainOptions::default();
        o.peaks.fmax_hz = Some(1000.0);
        let r = analyze_file(&path, &ReadOptions::default(), &o, &mut Analyzer::new()).unwrap();
        let f: Vec<f64> = r.channels[0].peaks.iter().map(|p| p.frequency_hz).collect();
        assert_eq!(r.channels[0].kind, "spectrum");
        assert_eq!(f.len(), 5, "seed {}: {f:?}", t.seed);
        let truth = [103.1, 173.4, 232.8, 389.1, 610.9];
        worst.push(
            f.iter()
                .zip(truth)
                .map(|(g, m)| (g - m).abs() / m)
                .fold(0.0, f64::max),
        );
    }
    let (m, lo, hi) = spread(&mut worst);
    println!(
        "response only at 40 dB over 10 seeds: worst frequency error median {:.4} % (90 % range {:.4}-{:.4} %)",
        100.0 * m,
        100.0 * lo,
        100.0 * hi
    );
    assert!(worst[9] < 5e-4, "worst {:e}", worst[9]);
}

#[test]
fn double_hit_and_clipping_are_warned_about_and_rejected() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.wav");
    let mut t = test(Some(60.0));
    t.double_hit = Some((2, 0.004, 0.4));
    let s = simulate(&modes(), &t);
    // Clip the response of hit 4 by giving the WAV a full scale below its peak there.
    let mut a = s.acceleration_m_s2.clone();
    let peak = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let i4 = (12.5 * t.sample_rate_hz) as usize;
    for v in &mut a[i4..i4 + 200] {
        *v *= 3.0;
    }
    write_recording(
        &path,
        OutputFormat::Wav16,
        t.sample_rate_hz,
        &s.force_n,
        &a,
        Some([1.05 * 500.0, 1.05 * peak]),
    )
    .unwrap();
    let r = analyze_file(
        &path,
        &ReadOptions::default(),
        &ChainOptions::default(),
        &mut Analyzer::new(),
    )
    .unwrap();
    let w = r.warnings.join("\n");
    assert!(w.contains("hit 2: double hit"), "{w}");
    assert!(w.contains("hit 4: channel `acceleration` clipped"), "{w}");
    let accepted: Vec<usize> = r
        .hits
        .iter()
        .filter(|h| h.accepted)
        .map(|h| h.number)
        .collect();
    assert_eq!(accepted, vec![1, 3, 5]);
}

#[test]
fn a_hit_at_a_node_of_a_mode_gives_no_peak_for_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("node.wav");
    let mut m = modes();
    m[2].residue_per_kg = 0.0; // 232.8 Hz: hit at its node
    let t = test(Some(40.0));
    let r = record_and_analyze(&m, &t, OutputFormat::Wav16, &path);
    let f: Vec<f64> = r.channels[0].peaks.iter().map(|p| p.frequency_hz).collect();
    assert_eq!(f.len(), 4, "{f:?}");
    assert!(f.iter().all(|x| (x - 232.8).abs() > 5.0));
}
