//! Identification (paper section 5): Table 2 in, Tables 5 and 6 out, and recovery of known
//! parameters from the model's own frequencies.
mod common;
use rotormodal::identify::{identify, IdentifyOptions, Objective, Parameter, Warning};
use rotormodal::model::{ExactSolver, RotorSpec, SearchLimit};

const TABLE2: [f64; 5] = [103.1, 173.4, 232.8, 389.1, 610.9];
const FREE: [&str; 4] = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
];

fn spec() -> RotorSpec {
    RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap()
}

fn params(spec: &mut RotorSpec, rho_lo: f64) -> Vec<Parameter> {
    let bounds = [Some((10e9, 130e9)), Some((rho_lo, 9000.0)), None, None];
    FREE.iter()
        .zip(bounds)
        .map(|(p, b)| Parameter::new(spec, p, b).unwrap())
        .collect()
}

#[test]
fn table2_with_physical_bounds_fits_no_worse_than_the_paper() {
    let mut s = spec();
    let p = params(&mut s, 3000.0);
    let r = identify(&s, &p, &TABLE2, &IdentifyOptions::default(), &mut |_, _| {}).unwrap();
    // The paper's Table 6: RMS of (8.1, -2.8, -7.4, -0.4, -0.9) % = 5.1 %.
    assert!(r.rms_error_pct <= 5.1, "RMS {:.2} %", r.rms_error_pct);
    assert_eq!(r.pairs.len(), 5);
    assert_eq!(r.parameters.len(), 4);
    assert!(r.parameters.iter().all(|p| p.standard_error > 0.0));
    assert!(r
        .correlation
        .iter()
        .enumerate()
        .all(|(i, row)| (row[i] - 1.0).abs() < 1e-9));
    assert!(r.parameters[1].value >= 3000.0 && r.parameters[1].value <= 9000.0);
    // E_a hardly moves the five frequencies: reported as poorly determined.
    assert!(
        r.warnings.iter().any(|w| match w {
            Warning::PoorlyDetermined { parameters } => parameters
                .iter()
                .any(|(p, _)| p == "materials.armature.youngs_modulus"),
            Warning::IllConditioned { weak, .. } => weak
                .iter()
                .any(|p| p == "materials.armature.youngs_modulus"),
            _ => false,
        }),
        "{:?}",
        r.warnings
    );
}

#[test]
fn loose_bounds_find_the_light_armature_and_warn_about_it() {
    let mut s = spec();
    let p = params(&mut s, 500.0);
    let r = identify(&s, &p, &TABLE2, &IdentifyOptions::default(), &mut |_, _| {}).unwrap();
    assert!(
        r.parameters[1].value < 3000.0,
        "density {}",
        r.parameters[1].value
    );
    assert!(r.rms_error_pct < 3.0, "RMS {:.2} %", r.rms_error_pct);
    assert!(r.alternatives.len() >= 2);
    assert!(
        r.alternatives.iter().skip(1).any(|a| a.values[1] > 3000.0),
        "the paper-like optimum is listed beside it"
    );
    assert!(
        r.warnings
            .iter()
            .any(|w| matches!(w, Warning::BestNotFromFile { .. })),
        "{:?}",
        r.warnings
    );
}

fn model_frequencies(s: &RotorSpec, values: &[f64]) -> Vec<f64> {
    let mut t = s.clone();
    for (p, v) in FREE.iter().zip(values) {
        t.set_number(p, *v).unwrap();
    }
    let rotor = t.build().unwrap();
    ExactSolver::new(&rotor)
        .natural_frequencies(SearchLimit::Count {
            count: 5,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz
}

#[test]
fn parameters_are_recovered_from_the_models_own_frequencies_or_flagged() {
    let mut s = spec();
    let p = params(&mut s, 3000.0);
    // Seeded sets within the bounds.
    let sets = [
        [60e9, 7000.0, 3e8, 2e8],
        [110e9, 4000.0, 8e8, 5e8],
        [30e9, 8500.0, 1.5e8, 1e9],
    ];
    for truth in sets {
        let f = model_frequencies(&s, &truth);
        let o = IdentifyOptions {
            starts: 4,
            ..IdentifyOptions::default()
        };
        let r = identify(&s, &p, &f, &o, &mut |_, _| {}).unwrap();
        assert!(
            r.rms_error_pct < 1e-3,
            "exact data fit exactly: {:.2e} %",
            r.rms_error_pct
        );
        for (k, name) in FREE.iter().enumerate() {
            let e = (r.parameters[k].value - truth[k]).abs() / truth[k];
            let flagged = r.warnings.iter().any(|w| match w {
                Warning::IllConditioned { .. } => true,
                Warning::PoorlyDetermined { parameters } => {
                    parameters.iter().any(|(p, _)| p == name)
                }
                Warning::Correlated { a, b, .. } => a == name || b == name,
                _ => false,
            });
            assert!(
                e < 0.005 || flagged,
                "{name}: {} vs {} ({:.2} %) and not flagged: {:?}",
                r.parameters[k].value,
                truth[k],
                100.0 * e,
                r.warnings
            );
        }
    }
}

#[test]
fn condition_objective_stays_at_its_own_optimum() {
    // At the Table 5 parameters h(ω) vanishes at the model's own frequencies: eq. (24)'s
    // optimum. Started there, the condition objective stays there.
    let mut s = spec();
    let p = params(&mut s, 3000.0);
    let truth = [76943391600.0, 6035.0, 413397935.0, 311125997.0];
    let f = model_frequencies(&s, &truth);
    let o = IdentifyOptions {
        objective: Objective::Condition,
        starts: 1,
        ..IdentifyOptions::default()
    };
    let r = identify(&s, &p, &f, &o, &mut |_, _| {}).unwrap();
    for k in 0..4 {
        assert!(
            (r.parameters[k].value - truth[k]).abs() / truth[k] < 1e-3,
            "{}: {} vs {}",
            FREE[k],
            r.parameters[k].value,
            truth[k]
        );
    }
    assert!(r.rms_error_pct < 1e-3);
}

#[test]
fn identify_command_reads_peaks_json_and_prints_the_json_contract() {
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("peaks.json");
    std::fs::write(&m, r#"{"frequencies_hz": [103.1, 173.4, 232.8, 389.1, 610.9], "damping_ratios": [null, null, null, null, null]}"#).unwrap();
    let v = common::cli_json(&[
        "identify",
        "models/exciter.toml",
        "--measured",
        m.to_str().unwrap(),
        "--free",
        &FREE.join(","),
        "--bounds",
        "materials.armature.youngs_modulus=10e9:130e9",
        "--bounds",
        "materials.armature.density=3000:9000",
        "--starts",
        "3",
        "--format",
        "json",
    ]);
    for k in [
        "parameters",
        "standard_errors",
        "pairs",
        "rms_error_pct",
        "max_error_pct",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    let pair = &v["pairs"][0];
    for k in ["measured_hz", "model_hz", "error_pct", "model_mode"] {
        assert!(pair.get(k).is_some(), "missing pairs[0].{k}");
    }
    assert!(v["parameters"]["materials.armature.density"]
        .as_f64()
        .is_some());
}
