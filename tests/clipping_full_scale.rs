//! Clipping is judged at the converter's full scale where the file states it (integer WAV),
//! not at the record's own maximum: a beating response (two modes 1.5 % apart, whose envelope
//! comes back to nearly its first peak in beat after beat) that peaks 5 % below full scale is
//! not clipped, and the same response clipped at 60 % of its peak by the converter is, in
//! every hit.
mod common;
use rotormodal::signal::hits::{find_hits, HitOptions};
use rotormodal::signal::io::{read, write_wav, ReadOptions, WavFormat};
use rotormodal::synth::{simulate, ModalTerm};

const FS: f64 = 5120.0;

/// A three-hit recording with the response scaled to `peak_fraction` of the converter's full
/// scale and clipped at the full scale, as an int24 WAV; the warnings of its hits.
fn clip_warnings(peak_fraction: f64, seed: u64) -> Vec<String> {
    let t = common::hammer_test(FS, 3, 4.0, 0.0008, seed);
    // Two lightly damped modes 3 Hz apart: the response beats at 3 Hz for seconds.
    let modes = [
        ModalTerm {
            frequency_hz: 200.0,
            damping_ratio: 0.0005,
            residue_per_kg: 1e-3,
        },
        ModalTerm {
            frequency_hz: 203.0,
            damping_ratio: 0.0005,
            residue_per_kg: 1e-3,
        },
    ];
    let s = simulate(&modes, &t);
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let (mut f, mut a) = (s.force_n, s.acceleration_m_s2);
    common::add_noise(&mut f, Some(45.0), &mut gauss);
    common::add_noise(&mut a, Some(45.0), &mut gauss);
    let peak = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let full = peak / peak_fraction;
    a.iter_mut().for_each(|v| *v = v.clamp(-full, full));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("beating.wav");
    write_wav(
        &path,
        FS as u32,
        &[("force", "N", &f), ("acc", "m/s^2", &a)],
        &[600.0, full],
        WavFormat::Int24,
    )
    .unwrap();
    let input = read(&path, &ReadOptions::default()).unwrap();
    let rotormodal::signal::io::Input::Time(rec) = input else {
        panic!("a WAV is a time recording")
    };
    let hits = find_hits(&rec, &HitOptions::default()).unwrap();
    hits.hits
        .iter()
        .flat_map(|h| h.warnings.iter().cloned())
        .filter(|w| w.contains("clipped"))
        .collect()
}

/// Rule: over five seeds, no clipping warning for the response 5 % below full scale, and all
/// three hits warned where 40 % of it is cut off (no seed may fail either way).
#[test]
fn a_beating_channel_five_percent_below_full_scale_is_not_clipped_and_a_cut_one_is() {
    for n in 1..=5 {
        let seed = common::seed(n);
        let w = clip_warnings(0.95, seed);
        assert!(w.is_empty(), "seed {seed}: {w:?}");
        let w = clip_warnings(1.0 / 0.6, seed);
        assert_eq!(w.len(), 3, "seed {seed}: {w:?}");
    }
}
