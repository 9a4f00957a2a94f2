//! A roving-hammer test of known real modes (hits at P0, P1, P2, an accelerometer at P2; the
//! residue of mode r for a hit at p is φ_r(p) φ_r(P2)), noise `db` below each channel's peak,
//! and anything else added to the response by `extra` (hum, a second channel's noise).
use rotormodal::modal::{analyze_inputs, TestFrfs};
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{recording_from_arrays, Input, ReadOptions};
use rotormodal::synth::{simulate, ModalTerm};
use std::path::PathBuf;

/// Frequency Hz, damping ratio, shape at P0, P1, P2.
pub type Mode = (f64, f64, [f64; 3]);

/// The recordings of the test at `fs` with `hits` hits 4 s apart; `extra(p, t_s)` is added
/// to the response of the hit at P`p` at time `t_s`.
pub fn recordings(
    modes: &[Mode],
    fs: f64,
    hits: usize,
    db: f64,
    seed: u64,
    extra: &dyn Fn(usize, f64) -> f64,
) -> Vec<(PathBuf, Input)> {
    recordings_at(modes, &[(fs, 4.0); 3], hits, db, seed, extra)
}

/// As [`recordings`], the hit at P`p` recorded at `rates[p].0` Hz with its hits `rates[p].1`
/// s apart.
pub fn recordings_at(
    modes: &[Mode],
    rates: &[(f64, f64); 3],
    hits: usize,
    db: f64,
    seed: u64,
    extra: &dyn Fn(usize, f64) -> f64,
) -> Vec<(PathBuf, Input)> {
    let mut gauss = super::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    (0..3)
        .map(|p| {
            let (fs, spacing) = rates[p];
            let t = super::hammer_test(fs, hits, spacing, 0.0008, seed);
            let terms: Vec<ModalTerm> = modes
                .iter()
                .map(|(f, z, s)| ModalTerm {
                    frequency_hz: *f,
                    damping_ratio: *z,
                    residue_per_kg: 1e-3 * s[p] * s[2],
                })
                .collect();
            let sim = simulate(&terms, &t);
            let (mut f, mut a) = (sim.force_n, sim.acceleration_m_s2);
            super::add_noise(&mut f, Some(db), &mut gauss);
            super::add_noise(&mut a, Some(db), &mut gauss);
            for (k, v) in a.iter_mut().enumerate() {
                *v += extra(p, k as f64 / fs);
            }
            let name = format!("hit_p{p}.csv");
            let channels = vec![
                ("force".to_string(), "N".to_string(), f),
                ("acc_p2".to_string(), "m/s^2".to_string(), a),
            ];
            let rec = recording_from_arrays(&name, fs, channels, &ReadOptions::default()).unwrap();
            (PathBuf::from(name), Input::Time(rec))
        })
        .collect()
}

/// The test's FRFs.
pub fn frfs(inputs: Vec<(PathBuf, Input)>) -> TestFrfs {
    let files = analyze_inputs(inputs, &ChainOptions::default()).unwrap();
    TestFrfs::gather(&files).unwrap()
}
