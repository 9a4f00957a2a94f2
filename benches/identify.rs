//! One start of the four-parameter identification on the exciter (Table 2 in), setup excluded.
use criterion::{criterion_group, criterion_main, Criterion};
use rotormodal::identify::{identify, IdentifyOptions, Parameter};
use rotormodal::model::RotorSpec;

fn bench(c: &mut Criterion) {
    let mut spec = RotorSpec::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/exciter.toml"),
    )
    .unwrap();
    let free = [
        "materials.armature.youngs_modulus",
        "materials.armature.density",
        "sleeves.armature.contact.k_w",
        "sleeves.armature.contact.k_theta",
    ];
    let bounds = [Some((10e9, 130e9)), Some((3000.0, 9000.0)), None, None];
    let params: Vec<Parameter> = free
        .iter()
        .zip(bounds)
        .map(|(p, b)| Parameter::new(&mut spec, p, b).unwrap())
        .collect();
    let measured = [103.1, 173.4, 232.8, 389.1, 610.9];
    let o = IdentifyOptions {
        starts: 1,
        ..IdentifyOptions::default()
    };
    c.bench_function(
        "identify, 4 parameters, one start (exciter, Table 2)",
        |b| b.iter(|| identify(&spec, &params, &measured, &o, &mut |_, _| {}).unwrap()),
    );
    // The eight starts of the shipped campaign, on every core and on one (the per-start
    // figure is the one-thread time over 8).
    let eight = IdentifyOptions::default();
    c.bench_function("identify, 4 parameters, 8 starts (all cores)", |b| {
        b.iter(|| identify(&spec, &params, &measured, &eight, &mut |_, _| {}).unwrap())
    });
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    c.bench_function("identify, 4 parameters, 8 starts (one thread)", |b| {
        b.iter(|| {
            one.install(|| identify(&spec, &params, &measured, &eight, &mut |_, _| {}).unwrap())
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(5));
    targets = bench
}
criterion_main!(benches);
