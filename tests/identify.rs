//! Identification (paper section 5): Table 2 in, Tables 5 and 6 out, and recovery of known
//! parameters from the model's own frequencies.
mod common;
use rotormodal::identify::{
    identify, IdentifyOptions, Objective, Pairing, Parameter, PointShapes, Warning,
};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec, SearchLimit};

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
            // Only a warning that names the parameter excuses it.
            let flagged = r.warnings.iter().any(|w| match w {
                Warning::IllConditioned { weak, .. } => weak.iter().any(|p| p == name),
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

/// The MAC of two real shapes.
fn mac(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    d * d / (a.iter().map(|x| x * x).sum::<f64>() * b.iter().map(|x| x * x).sum::<f64>())
}

#[test]
fn a_measured_mode_no_model_mode_has_the_shape_of_stays_out_of_the_objective() {
    // The model's own five modes at a known (density, k_w), their shapes at seven points, and
    // a spurious 256 Hz mode (common-mode noise) whose shape no model mode has: paired by
    // nearest frequency it would pull the fit; left out, the truth comes back exactly.
    let mut s = spec();
    let free = [FREE[1], FREE[2]];
    let p: Vec<Parameter> = free
        .iter()
        .map(|x| Parameter::new(&mut s, x, None).unwrap())
        .collect();
    let truth = [6500.0, 5.0e8];
    let mut t = s.clone();
    for (x, v) in free.iter().zip(truth) {
        t.set_number(x, v).unwrap();
    }
    let rotor = t.build().unwrap();
    let solver = ExactSolver::new(&rotor);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: 5,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    let points: Vec<RotorPoint> = [0.02, 0.4, 0.8, 1.57, 2.0, 2.6, 3.12]
        .iter()
        .map(|x| RotorPoint::shaft(*x))
        .collect();
    let mut shapes: Vec<Vec<f64>> = f
        .iter()
        .map(|x| solver.deflections_at(*x, &points).unwrap())
        .collect();
    // A shape at the seven points orthogonal to the five model modes' (Gram–Schmidt).
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for w in &shapes {
        let mut v = w.clone();
        for b in &basis {
            let d: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        basis.push(v.iter().map(|x| x / n).collect());
    }
    let mut spurious = vec![1.0, -0.3, 0.5, 0.2, -0.7, 0.4, 1.0];
    for b in &basis {
        let d: f64 = spurious.iter().zip(b).map(|(x, y)| x * y).sum();
        spurious.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
    }
    // The premise: no model mode has the spurious shape (MAC below the 0.6 threshold).
    assert!(shapes.iter().all(|w| mac(w, &spurious) < 0.6));
    let at = f.iter().position(|x| *x > 256.0).unwrap();
    let mut measured = f.clone();
    measured.insert(at, 256.0);
    shapes.insert(at, spurious);
    let o = IdentifyOptions {
        pairing: Pairing::Auto,
        starts: 2,
        shapes: Some(PointShapes {
            points,
            shapes: shapes
                .iter()
                .map(|w| {
                    w.iter()
                        .map(|x| num_complex::Complex64::new(*x, 0.0))
                        .collect()
                })
                .collect(),
        }),
        ..IdentifyOptions::default()
    };
    let r = identify(&s, &p, &measured, &o, &mut |_, _| {}).unwrap();
    assert_eq!(r.left_out, vec![at + 1], "{:?}", r.warnings);
    assert_eq!(r.pairs[at].model_mode, 0);
    assert!(r
        .warnings
        .iter()
        .any(|w| matches!(w, Warning::LeftOut { .. })));
    for (q, v) in r.parameters.iter().zip(truth) {
        assert!(
            (q.value - v).abs() / v < 1e-3,
            "{}: {} vs {v}",
            q.path,
            q.value
        );
    }
}

#[test]
fn failed_starts_are_kept_counted_and_warned_about() {
    // The sleeve's start free between 800 and 3000 mm: beyond about 1780 mm the 1361 mm
    // armature overhangs the 3140 mm shaft and the model cannot be built, so the random starts
    // drawn there fail while the file's value (849.5 mm) runs.
    let mut s = spec();
    let p = vec![Parameter::new(&mut s, "sleeves.armature.start", Some((800.0, 3000.0))).unwrap()];
    let o = IdentifyOptions {
        starts: 8,
        ..IdentifyOptions::default()
    };
    let r = identify(&s, &p, &TABLE2, &o, &mut |_, _| {}).unwrap();
    assert_eq!(r.starts.len(), 8, "every start is in the result");
    let failed = r.starts.iter().filter(|st| st.error.is_some()).count();
    assert!(failed >= 1, "{:?}", r.starts);
    assert!(r.starts[0].error.is_none());
    assert!(
        r.warnings.iter().any(
            |w| matches!(w, Warning::StartsFailed { failed: n, starts: 8, .. } if *n == failed)
        ),
        "{:?}",
        r.warnings
    );
    let v = serde_json::to_value(&r).unwrap();
    let errors = v["starts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|st| st["error"].is_string())
        .count();
    assert_eq!(errors, failed);
}
