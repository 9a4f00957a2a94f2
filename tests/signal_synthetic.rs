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
    HammerTest {
        sample_rate_hz: 5120.0,
        duration_s: 20.0,
        hit_times_s: vec![0.5, 4.5, 8.5, 12.5, 16.5],
        pulse_s: 0.0008,
        peak_force_n: 500.0,
        double_hit: None,
        clip_fraction: None,
        noise_db,
        seed: 7,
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

fn check(format: OutputFormat, ext: &str, noise_db: Option<f64>, rel_tol: f64, zeta_tol: f64) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(format!("hits.{ext}"));
    let t = test(noise_db);
    let r = record_and_analyze(&modes(), &t, format, &path);
    assert_eq!(r.hits.len(), 5);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let peaks = &r.channels[0].peaks;
    let truth: Vec<ModalTerm> = modes()
        .into_iter()
        .filter(|m| m.frequency_hz > 0.0)
        .collect();
    assert_eq!(
        peaks.len(),
        truth.len(),
        "every mode and nothing else: {:?}",
        peaks.iter().map(|p| p.frequency_hz).collect::<Vec<_>>()
    );
    let df = t.sample_rate_hz / (4.0 * t.sample_rate_hz);
    for (p, m) in peaks.iter().zip(truth) {
        let tol = (rel_tol * m.frequency_hz).max(0.1 * df);
        assert!(
            (p.frequency_hz - m.frequency_hz).abs() <= tol,
            "{} Hz vs {} Hz",
            p.frequency_hz,
            m.frequency_hz
        );
        let z = p.damping_ratio.expect("damping estimated");
        assert!(
            (z - m.damping_ratio).abs() <= zeta_tol * m.damping_ratio,
            "ζ {} vs {} at {} Hz",
            z,
            m.damping_ratio,
            m.frequency_hz
        );
        assert!(p.coherence.unwrap() > 0.99);
    }
}

#[test]
fn noiseless_wav_float_recording_gives_the_modes_exactly() {
    check(OutputFormat::WavF32, "wav", None, 2e-6, 0.01);
}

#[test]
fn sixteen_bit_wav_at_40_db_gives_frequencies_within_0_05_percent_and_damping_within_10_percent() {
    check(OutputFormat::Wav16, "wav", Some(40.0), 5e-4, 0.10);
}

#[test]
fn csv_at_40_db_gives_frequencies_within_0_05_percent_and_damping_within_10_percent() {
    check(OutputFormat::Csv, "csv", Some(40.0), 5e-4, 0.10);
}

#[test]
fn response_only_recording_gives_the_modes_from_the_spectrum() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("free_decay.csv");
    let mut t = test(Some(40.0));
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
    assert_eq!(f.len(), 5, "{f:?}");
    for (g, m) in f.iter().zip([103.1, 173.4, 232.8, 389.1, 610.9]) {
        assert!((g - m).abs() / m < 5e-4, "{g} vs {m}");
    }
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
