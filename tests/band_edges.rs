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
