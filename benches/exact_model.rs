//! Exact model: one evaluation of the indicators and of the Sturm count, and the full root set.
//! Setup (reading the rotor file, planning the solver) is excluded unless a name says "cold".
use criterion::{criterion_group, criterion_main, Criterion};
use rotormodal::model::{ExactSolver, PaperMatrix, Rotor, SearchLimit};
use std::f64::consts::PI;
use std::hint::black_box;

fn load(path: &str) -> Rotor {
    Rotor::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path),
        &[],
    )
    .unwrap()
}

/// A 40-section stepped rotor (the Table 3 rotor's steps repeated), to show growth with sections.
fn long_rotor(n: usize) -> Rotor {
    let d = [24, 50, 40, 46, 36, 54, 36, 46, 40, 50, 24];
    let l = [20, 15, 15, 20, 20, 10, 20, 20, 15, 15, 20];
    let sections: Vec<String> = (0..n)
        .map(|i| {
            format!(
                "{{ length = {}, outer_diameter = {} }}",
                l[i % 11],
                d[i % 11]
            )
        })
        .collect();
    Rotor::from_toml_str(&format!(
        "name = \"{n} sections\"\n[units]\nlength = \"cm\"\n[materials.steel]\nyoungs_modulus = 210e9\ndensity = 7800\npoisson_ratio = 0.3\n[shaft]\nmaterial = \"steel\"\nsections = [{}]\n",
        sections.join(", ")
    ))
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let stepped = load("models/stepped-rotor.toml");
    let exciter = load("models/exciter.toml");
    let long40 = long_rotor(40);

    let p = PaperMatrix::new(&exciter);
    c.bench_function("paper h and q at one frequency (exciter)", |b| {
        b.iter(|| p.indicators(black_box(2.0 * PI * 150.0)).unwrap())
    });
    let p4 = PaperMatrix::new(&stepped);
    c.bench_function("paper h and q at one frequency (Table 4 rotor)", |b| {
        b.iter(|| p4.indicators(black_box(2.0 * PI * 2500.0)).unwrap())
    });
    let s = ExactSolver::new(&stepped);
    c.bench_function(
        "Sturm count at one frequency (Table 4 rotor, plan for 5 kHz)",
        |b| b.iter(|| s.count_below(black_box(2.0 * PI * 5000.0))),
    );

    let mut g = c.benchmark_group("full root set");
    g.bench_function("Table 4 rotor, all modes below 5 kHz", |b| {
        b.iter(|| {
            ExactSolver::new(&stepped)
                .natural_frequencies(SearchLimit::Band {
                    fmin_hz: 0.0,
                    fmax_hz: 5000.0,
                })
                .unwrap()
        })
    });
    g.bench_function("exciter, first 10 modes", |b| {
        b.iter(|| {
            ExactSolver::new(&exciter)
                .natural_frequencies(SearchLimit::Count {
                    count: 10,
                    fmax_hz: None,
                })
                .unwrap()
        })
    });
    g.bench_function("40-section rotor, all modes below 5 kHz", |b| {
        b.iter(|| {
            ExactSolver::new(&long40)
                .natural_frequencies(SearchLimit::Band {
                    fmin_hz: 0.0,
                    fmax_hz: 5000.0,
                })
                .unwrap()
        })
    });
    g.finish();

    // How the work grows: sections at a fixed band, and the band for a fixed rotor. Each
    // point also prints the number of modes found, since the cost is per root.
    // Per root the cost is linear in the sections (banded K, one stretch stiffness per kind of
    // zone); the number of roots below 2 kHz also grows with the sections, since the rotor
    // gets longer, so the whole root set grows about as n².
    let mut g = c.benchmark_group("scaling with sections (all modes below 2 kHz)");
    g.sample_size(10);
    for n in [10, 50, 200, 1000] {
        let r = long_rotor(n);
        let modes = ExactSolver::new(&r)
            .natural_frequencies(SearchLimit::Band {
                fmin_hz: 0.0,
                fmax_hz: 2000.0,
            })
            .unwrap()
            .frequencies_hz
            .len();
        g.bench_function(format!("{n} sections, {modes} modes"), |b| {
            b.iter(|| {
                ExactSolver::new(&r)
                    .natural_frequencies(SearchLimit::Band {
                        fmin_hz: 0.0,
                        fmax_hz: 2000.0,
                    })
                    .unwrap()
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("scaling with band (Table 4 rotor)");
    for f in [1000.0, 2500.0, 5000.0, 10000.0] {
        let modes = ExactSolver::new(&stepped)
            .natural_frequencies(SearchLimit::Band {
                fmin_hz: 0.0,
                fmax_hz: f,
            })
            .unwrap()
            .frequencies_hz
            .len();
        g.bench_function(format!("below {f} Hz, {modes} modes"), |b| {
            b.iter(|| {
                ExactSolver::new(&stepped)
                    .natural_frequencies(SearchLimit::Band {
                        fmin_hz: 0.0,
                        fmax_hz: f,
                    })
                    .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
