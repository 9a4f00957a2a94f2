//! The end-to-end `run` on the shipped campaign (three recordings, signal chain, 8-start
//! identification), without and with writing the report folder (figures, h/q scan, shapes).
//! Everything from reading the campaign file on is timed.
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let campaign =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("recordings/exciter/test.toml");
    c.bench_function("run recordings/exciter/test.toml (no report folder)", |b| {
        b.iter(|| rotormodal::campaign::run(&campaign, false, &mut |_| {}).unwrap())
    });
    let dir = tempfile::tempdir().unwrap();
    c.bench_function(
        "run recordings/exciter/test.toml (with the report folder)",
        |b| {
            b.iter(|| {
                let r = rotormodal::campaign::run(&campaign, false, &mut |_| {}).unwrap();
                rotormodal::report::campaign::write_folder(&r, dir.path()).unwrap()
            })
        },
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(10));
    targets = bench
}
criterion_main!(benches);
