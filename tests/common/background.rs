//! Simulated roving-hammer tests with what a laboratory adds to the structure's response:
//! mains hum and its harmonics, noise common to the accelerometers, a quiet stretch before the
//! first hit. Hits at P0, P1, P2 (one recording each, five hits 4 s apart, the first at 2 s),
//! accelerometers at `responses`; residue of mode r for a hit at p read at q: φ_r(p) φ_r(q).
#![allow(dead_code)]
use rotormodal::modal::{analyze_inputs, estimate_files, ModalEstimate};
use rotormodal::signal::analysis::{ChainOptions, FileResult};
use rotormodal::signal::io::{recording_from_arrays, Input, ReadOptions};
use rotormodal::synth::{simulate, HammerTest, ModalTerm};
use std::path::PathBuf;

/// A mode: frequency Hz, damping ratio, shape at P0, P1, P2.
pub type Mode = (f64, f64, [f64; 3]);

/// Table 2's frequencies with assorted damping and shapes (as tests/hammer_cases.rs).
pub const BASE: &[Mode] = &[
    (103.1, 0.010, [1.0, 0.6, -0.4]),
    (173.4, 0.008, [0.5, -1.0, 0.8]),
    (232.8, 0.012, [1.0, 0.3, 0.7]),
    (389.1, 0.006, [0.3, 1.0, -0.9]),
    (610.9, 0.010, [-0.8, 0.9, 1.0]),
];

pub const SAMPLE_RATE_HZ: f64 = 5120.0;

/// What is added to each response channel besides its own noise (40 dB below its peak).
#[derive(Clone, Default)]
pub struct Added {
    /// Mains hum: fundamental Hz, harmonics 1..=n, the k-th of amplitude 1/k of the
    /// fundamental's, which is `db` below the channel's peak.
    pub hum: Option<(f64, usize, f64)>,
    /// Noise common to every channel of a recording: narrowband (a second-order resonance
    /// driven by white noise, as a floor's vibration) at each (Hz, ζ), plus white noise at 0.3
    /// of it, each `db` below the first channel's peak.
    pub common: Option<(Vec<(f64, f64)>, f64)>,
    /// A mode still ringing from a knock before the record began: (Hz, ζ, dB below the
    /// channel's peak at the record's start), its free decay through the whole record.
    pub ring: Option<(f64, f64, f64)>,
    /// The response channels' own noise, dB below each one's peak (default 40).
    pub noise_db: Option<f64>,
}

fn test(seed: u64) -> HammerTest {
    HammerTest {
        sample_rate_hz: SAMPLE_RATE_HZ,
        duration_s: 2.0 + 4.0 * 5.0,
        hit_times_s: (0..5).map(|k| 2.0 + 4.0 * k as f64).collect(),
        pulse_s: 0.0008,
        peak_force_n: 500.0,
        double_hit: None,
        clip_fraction: None,
        noise_db: None,
        seed,
    }
}

/// Narrowband noise: white noise through the resonance (f, ζ), scaled to unit RMS.
fn resonant_noise(n: usize, f_hz: f64, zeta: f64, gauss: &mut impl FnMut() -> f64) -> Vec<f64> {
    let w = 2.0 * std::f64::consts::PI * f_hz;
    let r = (-zeta * w / SAMPLE_RATE_HZ).exp();
    let th = w * (1.0 - zeta * zeta).sqrt() / SAMPLE_RATE_HZ;
    let (a1, a2) = (2.0 * r * th.cos(), -r * r);
    let (mut y1, mut y2) = (0.0, 0.0);
    let y: Vec<f64> = (0..n)
        .map(|_| {
            let v = a1 * y1 + a2 * y2 + gauss();
            y2 = y1;
            y1 = v;
            v
        })
        .collect();
    let rms = (y.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    y.into_iter().map(|v| v / rms).collect()
}

/// The recordings of the test of `modes` with `added`, accelerometers at `responses`.
pub fn recordings(
    modes: &[Mode],
    responses: &[usize],
    added: &Added,
    seed: u64,
) -> Vec<(PathBuf, Input)> {
    let t = test(seed);
    let n = (t.duration_s * SAMPLE_RATE_HZ).round() as usize;
    let mut gauss = crate::common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    (0..3)
        .map(|p| {
            let mut channels = Vec::new();
            let mut common = vec![0.0; n];
            for (qi, &q) in responses.iter().enumerate() {
                let terms: Vec<ModalTerm> = modes
                    .iter()
                    .map(|(f, z, s)| ModalTerm {
                        frequency_hz: *f,
                        damping_ratio: *z,
                        residue_per_kg: 1e-3 * s[p] * s[q],
                    })
                    .collect();
                let s = simulate(&terms, &t);
                if channels.is_empty() {
                    let mut f = s.force_n.clone();
                    crate::common::add_noise(&mut f, Some(40.0), &mut gauss);
                    channels.push(("force".to_string(), "N".to_string(), f));
                }
                let mut a = s.acceleration_m_s2;
                let peak = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
                if let (0, Some((lines, db))) = (qi, &added.common) {
                    let sd = peak * 10f64.powf(-db / 20.0);
                    common.iter_mut().for_each(|v| *v = 0.3 * sd * gauss());
                    for (f, z) in lines {
                        let y = resonant_noise(n, *f, *z, &mut gauss);
                        common.iter_mut().zip(&y).for_each(|(c, v)| *c += sd * v);
                    }
                }
                crate::common::add_noise(&mut a, Some(added.noise_db.unwrap_or(40.0)), &mut gauss);
                if let Some((f, z, db)) = added.ring {
                    let amp = peak * 10f64.powf(-db / 20.0);
                    let w = 2.0 * std::f64::consts::PI * f;
                    let wd = w * (1.0 - z * z).sqrt();
                    for (i, v) in a.iter_mut().enumerate() {
                        let tt = i as f64 / SAMPLE_RATE_HZ;
                        *v += amp * (-z * w * tt).exp() * (wd * tt + 0.7).sin();
                    }
                }
                a.iter_mut().zip(&common).for_each(|(v, c)| *v += c);
                if let Some((f0, harmonics, db)) = added.hum {
                    let amp = peak * 10f64.powf(-db / 20.0);
                    for (i, v) in a.iter_mut().enumerate() {
                        let tt = i as f64 / SAMPLE_RATE_HZ;
                        for k in 1..=harmonics {
                            let kf = k as f64;
                            *v += amp / kf
                                * (2.0 * std::f64::consts::PI * kf * f0 * tt + 0.3 * kf).sin();
                        }
                    }
                }
                channels.push((format!("acc_p{q}"), "m/s^2".to_string(), a));
            }
            let name = format!("hit_p{p}.csv");
            let rec =
                recording_from_arrays(&name, SAMPLE_RATE_HZ, channels, &ReadOptions::default())
                    .unwrap();
            (PathBuf::from(name), Input::Time(rec))
        })
        .collect()
}

/// The test analysed and estimated as `peaks` does (its screens included).
pub fn estimate(
    modes: &[Mode],
    responses: &[usize],
    added: &Added,
    seed: u64,
) -> (Vec<FileResult>, ModalEstimate) {
    estimate_with(modes, responses, added, seed, &ChainOptions::default())
}

/// As [`estimate`], with the signal chain's options `chain`.
pub fn estimate_with(
    modes: &[Mode],
    responses: &[usize],
    added: &Added,
    seed: u64,
    chain: &ChainOptions,
) -> (Vec<FileResult>, ModalEstimate) {
    let files = analyze_inputs(recordings(modes, responses, added, seed), chain).unwrap();
    let (_, e) = estimate_files(&files, None, None, None).unwrap();
    (files, e)
}

/// The estimate's modes as text, for failure messages.
pub fn listed(e: &ModalEstimate) -> Vec<String> {
    e.modes
        .iter()
        .map(|m| {
            format!(
                "{:.2} Hz ζ {:.4} MPC {:.3}",
                m.frequency_hz, m.damping_ratio, m.mpc
            )
        })
        .collect()
}

/// Whether every mode of `truth` is among the estimate's modes within `tol` (relative).
pub fn every_mode_found(e: &ModalEstimate, truth: &[Mode], tol: f64) -> bool {
    truth.iter().all(|(f, _, _)| {
        e.modes
            .iter()
            .any(|m| (m.frequency_hz - f).abs() <= tol * f)
    })
}

/// The peak picker's peaks under 30 Hz in `files` (frequency and height over its floor), for
/// failure messages about suspension modes.
pub fn peaks_under_30_hz(files: &[FileResult]) -> Vec<String> {
    files
        .iter()
        .flat_map(|f| f.channels.iter().flat_map(|c| c.peaks.iter()))
        .filter(|p| p.frequency_hz < 30.0)
        .map(|p| format!("{:.2} ({:.1} dB)", p.frequency_hz, p.height_db))
        .collect()
}
