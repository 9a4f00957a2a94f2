//! Identification with measured and model modes paired by MAC inside the loop (issue 17): a
//! measured set that misses a mode (at a node of every point, or simply not excited) is
//! mispaired by order and fitted wrongly; by shape the missed model mode stays unpaired and
//! the parameters come back.
mod common;
use num_complex::Complex64;
use rotormodal::identify::{identify, IdentifyOptions, Pairing, Parameter, PointShapes};
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec};

const FREE: [&str; 2] = ["sleeves.armature.contact.k_w", "materials.armature.density"];
/// Points A, B, C of the paper and a fourth, D, off the nodes that make modes 2 and 4 look
/// alike at A, B, C.
const AT: [f64; 4] = [0.02, 1.57, 3.12, 2.4];

/// The exciter model's modes 1, 2, 3 and 5 (mode 4 missed) at the file's values: frequencies
/// and exact shapes at the points.
fn measured_without_mode_4() -> (Vec<f64>, PointShapes) {
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = ExactSolver::new(&rotor);
    let f = common::first_modes(&rotor, 5);
    let keep = [0usize, 1, 2, 4];
    let shapes = keep
        .iter()
        .map(|&k| {
            let w = solver.mode_shape_at(f[k], 2, &AT).unwrap().1;
            // Measured shapes come with an arbitrary complex scale.
            w.iter()
                .map(|v| Complex64::from_polar(0.37, 0.8) * v)
                .collect()
        })
        .collect();
    (
        keep.iter().map(|&k| f[k]).collect(),
        PointShapes {
            points: AT.iter().map(|x| RotorPoint::shaft(*x)).collect(),
            shapes,
        },
    )
}

fn fit(pairing: Pairing) -> (Vec<f64>, Vec<f64>, rotormodal::identify::Identification) {
    let mut spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let truth: Vec<f64> = FREE.iter().map(|p| spec.get(p).unwrap().unwrap()).collect();
    // Started 30 % and 15 % off.
    let mut start = spec.clone();
    start.set_number(FREE[0], 1.3 * truth[0]).unwrap();
    start.set_number(FREE[1], 0.85 * truth[1]).unwrap();
    let mut s = start.clone();
    let params: Vec<Parameter> = FREE
        .iter()
        .map(|p| Parameter::new(&mut s, p, None).unwrap())
        .collect();
    let (f, shapes) = measured_without_mode_4();
    let o = IdentifyOptions {
        pairing,
        shapes: Some(shapes),
        starts: 1,
        ..IdentifyOptions::default()
    };
    let r = identify(&start, &params, &f, &o, &mut |_, _| {}).unwrap();
    (truth, r.parameters.iter().map(|p| p.value).collect(), r)
}

#[test]
fn a_missed_mode_is_left_unpaired_by_shape_and_the_parameters_come_back() {
    let (truth, got, r) = fit(Pairing::Mac);
    for (k, (g, t)) in got.iter().zip(&truth).enumerate() {
        assert!((g - t).abs() / t < 1e-4, "{}: {g} vs {t}", FREE[k]);
    }
    let modes: Vec<usize> = r.pairs.iter().map(|p| p.model_mode).collect();
    assert_eq!(modes, [1, 2, 3, 5], "model mode 4 has no measured partner");
}

#[test]
fn pairing_the_same_set_by_order_misfits_it() {
    let (truth, got, r) = fit(Pairing::Order);
    let off = got
        .iter()
        .zip(&truth)
        .map(|(g, t)| (g - t).abs() / t)
        .fold(0.0, f64::max);
    assert!(
        off > 0.05 || r.rms_error_pct > 1.0,
        "by order the 4th measured mode (model 5) is fitted as model 4: {got:?} vs {truth:?}, RMS {} %",
        r.rms_error_pct
    );
}

#[test]
fn pairing_by_mac_without_shapes_is_refused_by_name() {
    let spec = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let mut s = spec.clone();
    let params = vec![Parameter::new(&mut s, FREE[0], None).unwrap()];
    let o = IdentifyOptions {
        pairing: Pairing::Mac,
        ..IdentifyOptions::default()
    };
    let e = identify(&spec, &params, &[103.1, 173.4], &o, &mut |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("pairing"), "{e}");
    assert!(e.is_input_error());
}
