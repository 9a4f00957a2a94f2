//! Complex (non-proportionally damped) modes: a roving-hammer test (hits at P0, P1, P2, the
//! accelerometer at P2) of five modes whose residues turn by 30° to 60° across the hit points,
//! as a rotor in fluid-film bearings or with joint damping has them. The poles do not depend
//! on the residues' phase, so the estimator must give them as it does for real modes, and the
//! shapes with their phases (MAC against the complex truth, MPC and MPD those of the truth).
mod common;
use common::complex::{residue, response, ComplexTerm};
use num_complex::Complex64;
use rotormodal::modal::{analyze_inputs, mac, mpc, mpd_deg, StabilityOptions, TestFrfs};
use rotormodal::signal::analysis::ChainOptions;
use rotormodal::signal::io::{recording_from_arrays, Input, ReadOptions};
use std::path::PathBuf;

const FS: f64 = 5120.0;

/// Frequency Hz, damping ratio, real shape at P0, P1, P2 (Table 2's frequencies).
const MODES: &[(f64, f64, [f64; 3])] = &[
    (103.1, 0.010, [1.0, 0.6, -0.4]),
    (173.4, 0.008, [0.5, -1.0, 0.8]),
    (232.8, 0.012, [1.0, 0.3, 0.7]),
    (389.1, 0.006, [0.3, 1.0, -0.9]),
    (610.9, 0.010, [-0.8, 0.9, 1.0]),
];

/// The phase of mode `m`'s residue for a hit at `p`: 30°, 45° or 60°, differing across the
/// hit points of every mode.
fn phase_rad(m: usize, p: usize) -> f64 {
    (30.0 + 15.0 * ((m + p) % 3) as f64).to_radians()
}

/// The complex shape of mode `m` over the hit points (its residues at P2).
fn truth_shape(m: usize) -> Vec<Complex64> {
    (0..3)
        .map(|p| MODES[m].2[p] * MODES[m].2[2] * Complex64::from_polar(1.0, phase_rad(m, p)))
        .collect()
}

fn recordings(seed: u64, db: f64) -> Vec<(PathBuf, Input)> {
    let t = common::hammer_test(FS, 5, 4.0, 0.0008, seed);
    let force = rotormodal::synth::simulate(&[], &t).force_n;
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    (0..3)
        .map(|p| {
            let terms: Vec<ComplexTerm> = MODES
                .iter()
                .enumerate()
                .map(|(m, (f, z, s))| ComplexTerm {
                    frequency_hz: *f,
                    damping_ratio: *z,
                    residue: residue(*f, *z, 1e-3 * s[p] * s[2], phase_rad(m, p)),
                })
                .collect();
            let mut a = response(&terms, &force, FS);
            let mut fo = force.clone();
            common::add_noise(&mut fo, Some(db), &mut gauss);
            common::add_noise(&mut a, Some(db), &mut gauss);
            let name = format!("hit_p{p}.csv");
            let channels = vec![
                ("force".to_string(), "N".to_string(), fo),
                ("acc_p2".to_string(), "m/s^2".to_string(), a),
            ];
            let rec = recording_from_arrays(&name, FS, channels, &ReadOptions::default()).unwrap();
            (PathBuf::from(name), Input::Time(rec))
        })
        .collect()
}

/// Over six seeds at 40 dB every mode is found, within 0.05 % in frequency and 5 % in damping,
/// its shape with MAC ≥ 0.99 against the complex truth and MPC/MPD within 0.05/5° of the
/// truth's (rule: every mode in every seed; the bounds).
#[test]
fn complex_modes_with_residue_phases_of_30_to_60_degrees_are_found_without_bias() {
    let (mut worst_f, mut worst_z, mut worst_mac) = (0.0f64, 0.0f64, 1.0f64);
    for n in 1..=6 {
        let seed = common::seed(n);
        let files = analyze_inputs(recordings(seed, 40.0), &ChainOptions::default()).unwrap();
        let test = TestFrfs::gather(&files).unwrap();
        let e = test
            .estimate(None, None, &StabilityOptions::default())
            .unwrap();
        let list: Vec<String> = e
            .modes
            .iter()
            .map(|m| {
                format!(
                    "{:.3} Hz ζ {:.5} MPC {:.3}",
                    m.frequency_hz, m.damping_ratio, m.mpc
                )
            })
            .collect();
        assert_eq!(e.modes.len(), MODES.len(), "seed {seed}: {list:?}");
        for (m, (got, (f, z, _))) in e.modes.iter().zip(MODES).enumerate() {
            let df = (got.frequency_hz - f).abs() / f;
            let dz = (got.damping_ratio - z).abs() / z;
            let shape: Vec<Complex64> = got
                .shape
                .iter()
                .map(|c| Complex64::new(c.re, c.im))
                .collect();
            let truth = truth_shape(m);
            let m_ac = mac(&shape, &truth);
            assert!(
                df <= 5e-4,
                "seed {seed}: {f} Hz at {:.4} ({list:?})",
                got.frequency_hz
            );
            assert!(
                dz <= 0.05,
                "seed {seed}: {f} Hz ζ {:.5} vs {z}",
                got.damping_ratio
            );
            assert!(m_ac >= 0.99, "seed {seed}: {f} Hz MAC {m_ac:.4}");
            assert!(
                (got.mpc - mpc(&truth)).abs() <= 0.05
                    && (got.mpd_deg - mpd_deg(&truth)).abs() <= 5.0,
                "seed {seed}: {f} Hz MPC {:.3} MPD {:.1}° vs the truth's {:.3} {:.1}°",
                got.mpc,
                got.mpd_deg,
                mpc(&truth),
                mpd_deg(&truth)
            );
            worst_f = worst_f.max(df);
            worst_z = worst_z.max(dz);
            worst_mac = worst_mac.min(m_ac);
        }
    }
    eprintln!(
        "complex modes, 40 dB: worst frequency error {:.4} %, damping {:.1} %, MAC {:.4} over 6 seeds",
        100.0 * worst_f,
        100.0 * worst_z,
        worst_mac
    );
}
