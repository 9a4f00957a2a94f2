//! Rotation: the whirl root set of one direction at one speed, a damped root's continuation,
//! and the whole Campbell diagram (tracking, critical speeds) of the exciter on its bearings.
//! Setup (reading the rotor file) is excluded; everything from planning the solver on is timed.
use criterion::{criterion_group, criterion_main, Criterion};
use rotormodal::model::campbell::{campbell, CampbellOptions, RAD_S_PER_RPM};
use rotormodal::model::exact::Whirl;
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
use std::hint::black_box;

fn load(path: &str, sets: &[(&str, &str)]) -> Rotor {
    let sets: Vec<(String, String)> = sets
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    Rotor::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path),
        &sets,
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let rotor = load("models/exciter-bearings.toml", &[]);
    let damped = load(
        "models/exciter-bearings.toml",
        &[("stations.0.c_w", "2e5"), ("stations.1.c_w", "2e5")],
    );
    let spin = 3600.0 * RAD_S_PER_RPM;
    let band = SearchLimit::Band {
        fmin_hz: 0.0,
        fmax_hz: 600.0,
    };
    c.bench_function(
        "exciter on bearings, forward whirl below 600 Hz at 3600 rpm",
        |b| {
            b.iter(|| {
                ExactSolver::spinning(&rotor, black_box(spin), Whirl::Forward)
                    .unwrap()
                    .natural_frequencies(band)
                    .unwrap()
            })
        },
    );
    let s = ExactSolver::spinning(&damped, spin, Whirl::Forward).unwrap();
    let f2 = s.natural_frequencies(band).unwrap().frequencies_hz[1];
    c.bench_function(
        "damped root (mode 2, c_w = 2e5 N s/m) from its undamped root",
        |b| b.iter(|| s.damped_root(black_box(f2)).unwrap()),
    );
    let speeds: Vec<f64> = (0..37).map(|k| 100.0 * k as f64 * RAD_S_PER_RPM).collect();
    let options = CampbellOptions {
        fmax_hz: 600.0,
        orders: vec![1.0],
    };
    let mut g = c.benchmark_group("Campbell diagram, exciter on bearings, 37 speeds to 3600 rpm");
    g.bench_function("undamped", |b| {
        b.iter(|| campbell(&rotor, &speeds, &options, &|_, _| {}).unwrap())
    });
    g.bench_function("damped bearings", |b| {
        b.iter(|| campbell(&damped, &speeds, &options, &|_, _| {}).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(6));
    targets = bench
}
criterion_main!(benches);
