//! Real measurements from other labs (`../shared/data/realworld/`, read in place; a missing
//! file fails the test unless `ROTORMODAL_SKIP_REAL_DATA=1` says to skip it).
mod common;
use rotormodal::signal::analysis::{analyze_file, combine_files, ChainOptions};
use rotormodal::signal::io::ReadOptions;
use rotormodal::signal::spectrum::Analyzer;

use common::{near, realworld as data};

#[test]
fn arts_lab_cantilever_gives_the_frequencies_of_its_record() {
    let Some(p) = data("arts-lab-cantilever-beam-impulse/timeseries_data.lvm") else {
        return;
    };
    let mut o = ChainOptions::default();
    o.peaks.fmax_hz = Some(150.0);
    let r = analyze_file(&p, &ReadOptions::default(), &o, &mut Analyzer::new()).unwrap();
    let f: Vec<f64> = r.channels[0].peaks.iter().map(|p| p.frequency_hz).collect();
    assert!(near(&f, 6.62, 0.005 * 6.62), "{f:?}");
    assert!(near(&f, 41.4, 0.005 * 41.4), "{f:?}");
    // This record's third mode is 116.9 Hz (Hann FFTs of the first 1–10 s after the impulse:
    // 116.85–116.99 Hz); the published 117.5 Hz belongs to an earlier record (SOURCE.md and the
    // realworld README say so).
    assert!(near(&f, 116.9, 0.005 * 116.9), "{f:?}");
    // From the printed time column (6 decimals): 1651.6129 Hz to within its rounding.
    assert!((r.sample_rate_hz.unwrap() - 51200.0 / 31.0).abs() < 1e-3);
}

#[test]
fn pyuff_measured_frfs_give_the_free_free_beam_peaks() {
    let Some(p) = data("ladisk-pyuff-measured-frf-uff58/measurement.uff") else {
        return;
    };
    let r = analyze_file(
        &p,
        &ReadOptions::default(),
        &ChainOptions::default(),
        &mut Analyzer::new(),
    )
    .unwrap();
    assert_eq!(r.channels.len(), 3);
    let m = combine_files(&[r], None);
    for f in [52.0, 142.0, 279.0, 460.0, 687.0, 959.0] {
        assert!(
            near(&m.frequencies_hz, f, 1.0),
            "{f} in {:?}",
            m.frequencies_hz
        );
    }
    assert!(m.modes.iter().all(|x| x.found_in.len() == 3));
}

#[test]
fn pyfrf_hammer_records_give_h1_peaks_with_coherence() {
    let Some(dir) = data("ladisk-pyfrf-impact-hammer") else {
        return;
    };
    let mut files = Vec::new();
    let mut an = Analyzer::new();
    for i in 1..=5 {
        let r = analyze_file(
            &dir.join(format!("measurements_{i}.npy")),
            &ReadOptions::default(),
            &ChainOptions::default(),
            &mut an,
        )
        .unwrap();
        assert_eq!(r.channels[0].kind, "H1");
        assert!((r.sample_rate_hz.unwrap() - 25600.0).abs() < 1e-6);
        files.push(r);
    }
    let m = combine_files(&files, None);
    for f in [
        810.0, 900.0, 2640.0, 3669.0, 4128.0, 4164.0, 4392.0, 5031.0, 5074.0,
    ] {
        assert!(
            near(&m.frequencies_hz, f, 3.0),
            "{f} in {:?}",
            m.frequencies_hz
        );
    }
    // One hit per file: H1's coherence is reported (and trivially 1).
    assert!(files[0].channels[0]
        .peaks
        .iter()
        .all(|p| p.coherence.is_some()));
}

#[test]
fn ladisk_lvm_with_two_hits_gives_h1_peaks_with_coherence_for_both_accelerometers() {
    let Some(p) = data("ladisk-lvm-impact-3ch/long_single_header_multi_ch.lvm") else {
        return;
    };
    let r = analyze_file(
        &p,
        &ReadOptions::default(),
        &ChainOptions::default(),
        &mut Analyzer::new(),
    )
    .unwrap();
    assert_eq!(r.hits.len(), 2);
    assert!(
        (r.sample_rate_hz.unwrap() - 1024.0).abs() < 1e-9,
        "Delta_X 0.000977 is 1/1024 s rounded"
    );
    assert_eq!(r.channels.len(), 2);
    for c in &r.channels {
        let f: Vec<f64> = c.peaks.iter().map(|p| p.frequency_hz).collect();
        assert!(
            near(&f, 160.6, 1.5) && near(&f, 339.7, 1.5),
            "{}: {f:?}",
            c.channel
        );
        assert!(c
            .peaks
            .iter()
            .filter(|p| (p.frequency_hz - 339.7).abs() < 1.5)
            .all(|p| p.coherence.unwrap() > 0.9));
    }
}
