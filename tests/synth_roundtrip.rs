//! Recordings made from the model go back to the model: synth, then peaks, then identify.
mod common;
use rotormodal::identify::{identify, IdentifyOptions, Parameter};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec, SearchLimit};
use rotormodal::signal::analysis::{analyze_file, combine_files, ChainOptions};
use rotormodal::signal::io::ReadOptions;
use rotormodal::signal::spectrum::Analyzer;
use rotormodal::synth::{modal_terms, simulate, write_recording, HammerTest, OutputFormat};

fn test(seed: u64) -> HammerTest {
    HammerTest {
        sample_rate_hz: 2560.0,
        duration_s: 12.0,
        hit_times_s: vec![0.5, 4.33, 8.17],
        pulse_s: 0.001,
        peak_force_n: 2000.0,
        double_hit: None,
        clip_fraction: None,
        noise_db: Some(50.0),
        seed,
    }
}

/// A 16-bit WAV of a hammer test at `hit_m` with the response at C (3.12 m), through the chain
/// up to 1 kHz.
fn hammer_test(
    rotor: &rotormodal::model::Rotor,
    hit_m: f64,
    path: &std::path::Path,
    an: &mut Analyzer,
    seed: u64,
) -> rotormodal::signal::analysis::FileResult {
    let terms = modal_terms(
        rotor,
        &RotorPoint::shaft(hit_m),
        &RotorPoint::shaft(3.12),
        5,
        None,
        &[0.008],
    )
    .unwrap();
    let s = simulate(&terms, &test(seed));
    write_recording(
        path,
        OutputFormat::Wav16,
        2560.0,
        &s.force_n,
        &s.acceleration_m_s2,
        None,
    )
    .unwrap();
    let mut o = ChainOptions::default();
    o.peaks.fmax_hz = Some(1000.0);
    analyze_file(path, &ReadOptions::default(), &o, an).unwrap()
}

/// One draw: the recordings at A, B and C with noise `seed`, Table 2 from them, and the two
/// parameters identified from 30 % off; returns their relative errors.
fn roundtrip_errors(spec: &RotorSpec, seed: u64) -> [f64; 2] {
    // The truth: the shipped exciter model; identify two of its parameters back from
    // recordings at A, B and C, starting from values 30 % off.
    let rotor = spec.build().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    let mut an = Analyzer::new();
    for (k, x) in [0.02, 1.57, 3.12].iter().enumerate() {
        files.push(hammer_test(
            &rotor,
            *x,
            &dir.path().join(format!("hit{k}.wav")),
            &mut an,
            seed,
        ));
    }
    let measured = combine_files(&files, None).frequencies_hz;
    let exact = ExactSolver::new(&rotor)
        .natural_frequencies(SearchLimit::Count {
            count: 5,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    assert_eq!(measured.len(), 5, "seed {seed}: {measured:?}");
    for (m, e) in measured.iter().zip(&exact) {
        assert!(
            (m - e).abs() / e < 2e-4,
            "seed {seed}: measured {m} vs model {e}"
        );
    }
    let free = ["materials.armature.density", "sleeves.armature.contact.k_w"];
    let truth = [6035.0, 413397935.0];
    let mut start = spec.clone();
    start.set_number(free[0], truth[0] * 1.3).unwrap();
    start.set_number(free[1], truth[1] * 0.7).unwrap();
    let mut s2 = start.clone();
    let params: Vec<Parameter> = free
        .iter()
        .map(|p| Parameter::new(&mut s2, p, None).unwrap())
        .collect();
    let r = identify(
        &start,
        &params,
        &measured,
        &IdentifyOptions {
            starts: 3,
            ..IdentifyOptions::default()
        },
        &mut |_, _| {},
    )
    .unwrap();
    [0, 1].map(|k| (r.parameters[k].value - truth[k]).abs() / truth[k])
}

/// Ten noise draws; the rule: every draw within 1 % (the spread is printed).
#[test]
fn synth_peaks_identify_recovers_the_models_parameters_within_1_percent() {
    let spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let names = ["density", "k_w"];
    let mut errors = [Vec::new(), Vec::new()];
    for k in 0..10 {
        let e = roundtrip_errors(&spec, common::seed(3 + k));
        for j in 0..2 {
            errors[j].push(e[j]);
        }
    }
    for (j, e) in errors.iter_mut().enumerate() {
        e.sort_by(f64::total_cmp);
        println!(
            "{}: error over 10 seeds median {:.3} %, range {:.3}-{:.3} %",
            names[j],
            100.0 * e[5],
            100.0 * e[0],
            100.0 * e[9]
        );
        assert!(e[9] < 0.01, "{}: worst {:.2} %", names[j], 100.0 * e[9]);
    }
}

#[test]
fn a_hit_at_a_node_computed_from_the_mode_shape_gives_no_peak_for_that_mode() {
    let rotor = RotorSpec::from_file(&common::repo("models/exciter.toml"))
        .unwrap()
        .build()
        .unwrap();
    let solver = ExactSolver::new(&rotor);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: 4,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    // The node of mode 4 near the middle of the rotor, by bisection on its deflection.
    let shape = solver.mode_shape(f[3], 2000).unwrap();
    let (mut a, mut b) = (1.3, 1.8);
    assert!(shape.shaft_deflection_at(a).signum() != shape.shaft_deflection_at(b).signum());
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if shape.shaft_deflection_at(m).signum() == shape.shaft_deflection_at(a).signum() {
            a = m
        } else {
            b = m
        }
    }
    let node = 0.5 * (a + b);
    let dir = tempfile::tempdir().unwrap();
    let r = hammer_test(
        &rotor,
        node,
        &dir.path().join("node.wav"),
        &mut Analyzer::new(),
        common::seed(3),
    );
    let found: Vec<f64> = r.channels[0].peaks.iter().map(|p| p.frequency_hz).collect();
    assert!(
        found.iter().all(|x| (x - f[3]).abs() > 2.0),
        "mode 4 at {} Hz should be absent: {found:?}",
        f[3]
    );
    assert!(
        found.iter().any(|x| (x - f[0]).abs() < 0.5),
        "mode 1 is there: {found:?}"
    );
}

#[test]
fn shipped_recordings_give_table2_with_each_points_own_list() {
    let dir = common::repo("recordings/exciter");
    let mut an = Analyzer::new();
    let mut o = ChainOptions::default();
    o.peaks.fmax_hz = Some(1000.0);
    let files: Vec<_> = ["hit-A.csv", "hit-B.wav", "hit-C.wav"]
        .iter()
        .map(|f| analyze_file(&dir.join(f), &ReadOptions::default(), &o, &mut an).unwrap())
        .collect();
    let m = combine_files(&files, None);
    for (g, p) in m
        .frequencies_hz
        .iter()
        .zip([103.1, 173.4, 232.8, 389.1, 610.9])
    {
        assert!((g - p).abs() / p < 0.001, "{g} vs {p}");
    }
    // B, in the middle of the rotor, sits at a node of mode 4 (389.1 Hz).
    let b: Vec<f64> = files[1].channels[0]
        .peaks
        .iter()
        .map(|p| p.frequency_hz)
        .collect();
    assert!(b.iter().all(|x| (x - 389.1).abs() > 2.0), "{b:?}");
    let c: Vec<f64> = files[2].channels[0]
        .peaks
        .iter()
        .map(|p| p.frequency_hz)
        .collect();
    assert_eq!(c.len(), 5);
}

#[test]
fn synth_command_is_reproducible_from_its_seed_and_rebuilds_the_shipped_recording() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("hit-C.wav");
    // The command line of recordings/exciter/README.md for hit C.
    assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .args([
            "synth",
            "models/exciter.toml",
            "--hit",
            "3.12",
            "--response",
            "3.12",
            "--frequencies",
            "103.1,173.4,232.8,389.1,610.9",
            "--damping",
            "0.008",
            "--fs",
            "2560",
            "--duration",
            "12",
            "--hits",
            "3",
            "--pulse-ms",
            "1",
            "--force",
            "2000",
            "--noise-db",
            "50",
            "--format",
            "wav16",
            "--seed",
            "13",
            "--out",
        ])
        .arg(&out)
        .current_dir(common::repo(""))
        .assert()
        .success();
    let shipped = std::fs::read(common::repo("recordings/exciter/hit-C.wav")).unwrap();
    // Same command and seed: the same samples, the scale factors to their last digits.
    common::assert_same_wav(&std::fs::read(&out).unwrap(), &shipped);
}
