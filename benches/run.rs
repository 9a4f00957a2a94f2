//! The end-to-end `run` on the shipped campaign (three recordings, signal chain, 8-start
//! identification), without writing the report folder. Everything from reading the campaign
//! file on is timed.
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let campaign =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("recordings/exciter/test.toml");
    c.bench_function("run recordings/exciter/test.toml (no report folder)", |b| {
        b.iter(|| rotormodal::campaign::run(&campaign, false, &mut |_| {}).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(60));
    targets = bench
}
criterion_main!(benches);
