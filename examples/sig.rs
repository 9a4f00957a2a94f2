use rotormodal::signal::analysis::*;
use rotormodal::signal::io::ReadOptions;
use rotormodal::signal::spectrum::Analyzer;
use rotormodal::synth::*;
fn main() {
    let modes: Vec<ModalTerm> = [(103.1, 0.01, 1.0), (173.4, 0.008, -0.6), (232.8, 0.012, 0.8), (389.1, 0.006, 0.5), (610.9, 0.01, -0.7), (0.0, 0.0, 0.3)]
        .iter().map(|&(f, z, r)| ModalTerm { frequency_hz: f, damping_ratio: z, residue_per_kg: r * 1e-3 }).collect();
    let t = HammerTest { sample_rate_hz: 5120.0, duration_s: 12.0, hit_times_s: vec![0.5, 4.5, 8.5], pulse_s: 0.0008, peak_force_n: 500.0, double_hit: None, clip_fraction: None, noise_db: std::env::var("NOISE").ok().map(|v| v.parse().unwrap()), seed: 7 };
    let s = simulate(&modes, &t);
    for (fmt, p) in [(OutputFormat::Wav16, "/tmp/syn.wav"), (OutputFormat::Csv, "/tmp/syn.csv")] {
        write_recording(p.as_ref(), fmt, 5120.0, &s.force_n, &s.acceleration_m_s2, None).unwrap();
        let mut an = Analyzer::new();
        let mut o = ChainOptions::default(); o.peaks.min_height_db = 0.0; o.peaks.min_prominence_db = 3.0; let r = analyze_file(p.as_ref(), &ReadOptions::default(), &o, &mut an).unwrap();
        println!("{p}: hits {}", r.hits.len());
        for c in &r.channels { for pk in c.peaks.iter().filter(|p| p.prominence_db > 8.0 || (p.frequency_hz > 590.0 && p.frequency_hz < 630.0)) { println!("  {} {:.4} zeta {:?} prom {:.1} h {:.1} {:?} coh {:?}", c.kind, pk.frequency_hz, pk.damping_ratio, pk.prominence_db, pk.height_db, pk.method, pk.coherence); } }
    }
}
