//! The modal estimator on 3 FRFs × 4000 lines: LSCF over orders 4 to 80, stabilization and
//! selection, then LSFD residues (issue 16's budget: ≤ 50 ms; sdypy-EMA takes 0.6–0.9 s); and
//! the whole of `TestFrfs::estimate` as `peaks --method lscf` runs it (sub-band sweeps to
//! order 80, maximum-likelihood refinement, screening, the second sweep over the misfit).
use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use rotormodal::modal::{residues, select, stabilization, Lscf, StabilityOptions, TestFrfs};
use std::f64::consts::PI;

fn frfs() -> (Vec<f64>, Vec<Vec<Complex64>>) {
    let modes = [
        (100.0, 0.01),
        (150.0, 0.0005),
        (300.0, 0.02),
        (303.0, 0.02),
        (600.0, 0.06),
    ];
    let f: Vec<f64> = (0..4000).map(|k| 0.25 * k as f64).collect();
    let h = (0..3)
        .map(|p| {
            f.iter()
                .map(|&fk| {
                    let w = 2.0 * PI * fk;
                    modes
                        .iter()
                        .enumerate()
                        .map(|(r, (fr, z))| {
                            let wr = 2.0 * PI * fr;
                            let s = ((r + 1) as f64 * (p + 1) as f64).sin();
                            s / Complex64::new(wr * wr - w * w, 2.0 * z * wr * w)
                        })
                        .sum()
                })
                .collect()
        })
        .collect();
    (f, h)
}

fn bench(c: &mut Criterion) {
    let (f, h) = frfs();
    let refs: Vec<&[Complex64]> = h.iter().map(|v| v.as_slice()).collect();
    let o = StabilityOptions {
        orders: (4..=80).step_by(2).collect(),
        ..StabilityOptions::default()
    };
    c.bench_function(
        "LSCF orders 4-80 + selection + LSFD, 3 FRFs x 4000 lines",
        |b| {
            b.iter(|| {
                let lscf = Lscf::new(&f, &refs, 50.0, 950.0, 80).unwrap();
                let modes = select(&stabilization(&lscf, &o).unwrap(), &o);
                let poles: Vec<_> = modes.iter().map(|m| m.pole).collect();
                residues(&f, &refs, &poles, 50.0, 950.0).unwrap()
            })
        },
    );
}

fn bench_estimate(c: &mut Criterion) {
    let (f, h) = frfs();
    let test = TestFrfs {
        labels: (0..h.len())
            .map(|p| ("bench".into(), format!("p{p}")))
            .collect(),
        coherence: vec![None; h.len()],
        frequencies_hz: f,
        frfs: h,
        band_top_hz: 950.0,
        added_decay_rate: 0.0,
        response_only: false,
        rows: (0..3).map(|k| vec![k]).collect(),
    };
    let o = StabilityOptions {
        orders: (4..=80).step_by(2).collect(),
        ..StabilityOptions::default()
    };
    c.bench_function(
        "TestFrfs::estimate to order 80 (sub-bands, ML refinement, screening, second sweep), 3 FRFs x 4000 lines",
        |b| b.iter(|| test.estimate(Some(50.0), Some(950.0), &o).unwrap()),
    );
}

criterion_group!(benches, bench, bench_estimate);
criterion_main!(benches);
