//! FE cross-check: the whole solve (mesh, assembly, subspace iteration, Sturm check) of the first
//! 10 modes with the default mesh.
use criterion::{criterion_group, criterion_main, Criterion};
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{Rotor, SearchLimit};

fn load(path: &str) -> Rotor {
    Rotor::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path),
        &[],
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let limit = SearchLimit::Count {
        count: 10,
        fmax_hz: None,
    };
    for (name, path) in [
        ("Table 4 rotor", "models/stepped-rotor.toml"),
        ("exciter", "models/exciter.toml"),
    ] {
        let r = load(path);
        c.bench_function(
            &format!("FE solve, first 10 modes, default mesh ({name})"),
            |b| b.iter(|| fe_natural_frequencies(&r, FeOptions::default(), limit).unwrap()),
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(4));
    targets = bench
}
criterion_main!(benches);
