//! The four-parameter identification on the exciter (Table 2 in), setup excluded: one start,
//! 8 starts, 8 starts with shapes in the objective.
use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use rotormodal::identify::{identify, IdentifyOptions, Objective, Pairing, Parameter, PointShapes};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec, SearchLimit};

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
    // With shapes (issue 29): the model's own shapes at the test's points A, B, C as the
    // measured ones, shapes in the objective, pairing by MAC, 8 starts: the identification
    // `run` does, without the signal chain.
    let rotor = spec.build().unwrap();
    let solver = ExactSolver::new(&rotor);
    let points = vec![
        RotorPoint::shaft(0.02),
        RotorPoint::shaft(1.57),
        RotorPoint::shaft(3.12),
    ];
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: measured.len(),
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    let shapes = PointShapes {
        points: points.clone(),
        shapes: solver
            .deflections_of_modes(&f, &points)
            .unwrap()
            .into_iter()
            .map(|w| w.into_iter().map(|x| Complex64::new(x, 0.0)).collect())
            .collect(),
    };
    let with_shapes = IdentifyOptions {
        objective: Objective::FrequencyShape,
        pairing: Pairing::Mac,
        shapes: Some(shapes),
        ..IdentifyOptions::default()
    };
    c.bench_function(
        "identify with shapes (frequency+shape, MAC), 8 starts (all cores)",
        |b| b.iter(|| identify(&spec, &params, &measured, &with_shapes, &mut |_, _| {}).unwrap()),
    );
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
