//! Band edges: a band asked for with modes just inside its edges (100.5 Hz in 100–1000 Hz,
//! and 997 Hz) gives them, and the modes between, each once: the estimator fits a band wider
//! than the one asked and reports the modes inside it.
mod common;
use common::roving::{frfs, recordings, Mode};
use rotormodal::modal::StabilityOptions;

const MODES: &[Mode] = &[
    (100.5, 0.008, [1.0, 0.6, -0.4]),
    (320.0, 0.010, [0.5, -1.0, 0.8]),
    (610.0, 0.010, [-0.8, 0.9, 1.0]),
    (997.0, 0.008, [0.3, 1.0, -0.9]),
];

/// Rule: in every one of five seeds, the four modes and nothing else in the asked band, each
/// within 0.1 % in frequency and 10 % in damping (the hammer cases' tolerances, doubled in
/// frequency for the edge modes' skirts outside the asked band).
#[test]
fn modes_at_both_edges_of_an_asked_band_are_found_and_none_is_split() {
    for n in 1..=5 {
        let seed = common::seed(n);
        let test = frfs(recordings(MODES, 5120.0, 5, 40.0, seed, &|_, _| 0.0));
        let e = test
            .estimate(Some(100.0), Some(1000.0), &StabilityOptions::default())
            .unwrap();
        let list: Vec<String> = e
            .modes
            .iter()
            .map(|m| format!("{:.2} Hz ζ {:.4}", m.frequency_hz, m.damping_ratio))
            .collect();
        assert_eq!(
            e.band_hz,
            (100.0, 1000.0),
            "the band reported is the one asked"
        );
        assert_eq!(e.modes.len(), MODES.len(), "seed {seed}: {list:?}");
        for (got, (f, z, _)) in e.modes.iter().zip(MODES) {
            assert!(
                (got.frequency_hz - f).abs() / f <= 1e-3
                    && (got.damping_ratio - z).abs() / z <= 0.1,
                "seed {seed}: {f} Hz: {list:?}"
            );
        }
        assert!(e.warnings.is_empty(), "seed {seed}: {:?}", e.warnings);
    }
}

/// The shipped recordings' FRFs, estimated on [first line, `fmax_hz`].
fn shipped(fmax_hz: f64) -> rotormodal::modal::ModalEstimate {
    let paths: Vec<_> = ["hit-A.csv", "hit-B.wav", "hit-C.wav"]
        .iter()
        .map(|f| common::repo("recordings/exciter").join(f))
        .collect();
    let files = rotormodal::modal::analyze_test(
        &paths,
        &Default::default(),
        &rotormodal::signal::analysis::ChainOptions::default(),
    )
    .unwrap();
    rotormodal::modal::estimate_files(&files, None, Some(fmax_hz), None)
        .unwrap()
        .1
}

/// `peaks … --fmax 620` with the fifth mode at 610.9 Hz (ζ 0.8 %, its half-power band to
/// 615.8 Hz): main lost it and resynthesised the FRFs with 65–87 % errors without a
/// warning. Fitted to 682 Hz, all five modes come back within 0.02 % of the recordings'
/// truth (Table 2) and the FRFs within 5 %. Cut at 560 Hz, the mode's skirt is in the band and
/// no pole of the fit stands for it: each FRF's error is over the 20 % threshold, and the
/// warning names the band.
#[test]
fn a_band_edge_just_above_a_mode_keeps_it_and_one_through_its_skirt_is_warned_about() {
    let e = shipped(620.0);
    let f: Vec<f64> = e.modes.iter().map(|m| m.frequency_hz).collect();
    let truth = [103.1, 173.4, 232.8, 389.1, 610.9];
    assert_eq!(f.len(), truth.len(), "{f:?}");
    for (g, t) in f.iter().zip(truth) {
        assert!((g - t).abs() / t < 2e-4, "{t} Hz found at {g}");
    }
    assert!(e.fit.iter().all(|x| x.error_pct < 5.0), "{:?}", e.fit);
    assert!(e.warnings.is_empty(), "{:?}", e.warnings);
    assert!(e.modes.iter().all(|m| !m.doubtful));

    let e = shipped(560.0);
    assert_eq!(e.warnings.len(), 3, "{:?}", e.warnings);
    for w in &e.warnings {
        assert!(w.contains("to 560.0 Hz") && w.contains("over 20 %"), "{w}");
    }
    assert!(e.modes.iter().all(|m| m.doubtful));
}
