//! The bounded Levenberg–Marquardt: every start converges on the paper's data, the optima it
//! reports are converged ones, the analytic frequency derivatives equal central differences of
//! whole root sets, and the parallel starts give the serial result.
//!
//! Which is which: the derivative and warm-root tests are validation (each compares with an
//! independent computation: central differences, a cold root search). The optimum's values
//! and standard errors in `every_start_converges_on_the_shipped_campaigns_frequencies` are a
//! DRIFT GUARD, pinned to the program's own earlier output (no independent truth exists for
//! the paper's data): they catch an unintended change of the fit, not an error in it.
mod common;
use rotormodal::identify::{identify, IdentifyOptions, Parameter};
use rotormodal::model::{ExactSolver, Rotor, RotorSpec, SearchLimit};

const TABLE2: [f64; 5] = [103.104, 173.404, 232.799, 389.108, 610.907];
const FREE: [&str; 4] = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
];

fn problem() -> (RotorSpec, Vec<Parameter>) {
    let mut s = RotorSpec::from_file(&common::repo("models/exciter.toml")).unwrap();
    let bounds = [Some((10e9, 130e9)), Some((3000.0, 9000.0)), None, None];
    let p = FREE
        .iter()
        .zip(bounds)
        .map(|(p, b)| Parameter::new(&mut s, p, b).unwrap())
        .collect();
    (s, p)
}

#[test]
fn every_start_converges_on_the_shipped_campaigns_frequencies() {
    let (s, p) = problem();
    let r = identify(&s, &p, &TABLE2, &IdentifyOptions::default(), &mut |_, _| {}).unwrap();
    assert_eq!(r.starts.len(), 8);
    for (i, st) in r.starts.iter().enumerate() {
        assert_eq!(st.error, None, "start {i} failed");
        assert!(st.converged, "start {i} did not converge: {st:?}");
    }
    assert!(r.converged);
    // Every reported optimum is where some converged start ended.
    for a in &r.alternatives {
        assert!(r.starts.iter().any(|st| st.converged
            && st
                .values
                .iter()
                .zip(&a.values)
                .all(|(x, y)| (x / y).ln().abs() < 0.05)));
    }
    // Drift guard, not validation: the best optimum of the RMS-5.01 % basin as the program
    // printed it in session 1 (1e-4 relative); the standard errors likewise.
    let before = [8.294140e10, 5.374744e3, 4.529183e8, 2.658193e8];
    for (p, b) in r.parameters.iter().zip(before) {
        let v = p.value;
        assert!(common::rel(v, b) < 1e-4, "{v} vs {b}");
    }
    let se_before = [4.388e11, 4.797e3, 1.570e8, 2.718e8];
    for (p, b) in r.parameters.iter().zip(se_before) {
        let v = p.standard_error;
        assert!(common::rel(v, b) < 1e-3, "{v} vs {b}");
    }
}

#[test]
fn parallel_starts_give_the_serial_result() {
    let (s, p) = problem();
    let o = IdentifyOptions::default();
    let parallel = identify(&s, &p, &TABLE2, &o, &mut |_, _| {}).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let serial = pool.install(|| identify(&s, &p, &TABLE2, &o, &mut |_, _| {}).unwrap());
    assert_eq!(parallel, serial);
}

fn rotor_at(s: &RotorSpec, u: &[f64]) -> Rotor {
    let mut s = s.clone();
    for (p, x) in FREE.iter().zip(u) {
        s.set_number(p, x.exp()).unwrap();
    }
    s.build().unwrap()
}

fn modes(r: &Rotor) -> Vec<f64> {
    ExactSolver::new(r)
        .natural_frequencies(SearchLimit::Count {
            count: 6,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz
}

#[test]
fn analytic_frequency_derivatives_equal_central_differences_of_root_sets() {
    let (s, _) = problem();
    for u in [
        [
            (76.9e9f64).ln(),
            6035f64.ln(),
            4.13e8f64.ln(),
            3.11e8f64.ln(),
        ],
        // Soft contact, but not so soft that the armature bounces quasi-rigidly (a mode many
        // times below the bending modes is only resolved to ~ε‖K‖/k: README, known limits).
        [(20e9f64).ln(), 8000f64.ln(), 3e7f64.ln(), 3e6f64.ln()],
        [(120e9f64).ln(), 3500f64.ln(), 1e11f64.ln(), 1e10f64.ln()],
    ] {
        let base = rotor_at(&s, &u);
        let f = modes(&base);
        let h = 1e-4;
        let perturbed: Vec<(Rotor, Rotor)> = (0..4)
            .map(|k| {
                let (mut a, mut b) = (u, u);
                a[k] += h;
                b[k] -= h;
                (rotor_at(&s, &a), rotor_at(&s, &b))
            })
            .collect();
        let pairs: Vec<(&Rotor, &Rotor)> = perturbed.iter().map(|(a, b)| (a, b)).collect();
        let d = ExactSolver::new(&base)
            .frequency_derivatives(&f, &pairs, &[h; 4])
            .unwrap()
            .expect("same zones");
        for k in 0..4 {
            let hd = 1e-4;
            let (mut a, mut b) = (u, u);
            a[k] += hd;
            b[k] -= hd;
            let (fa, fb) = (modes(&rotor_at(&s, &a)), modes(&rotor_at(&s, &b)));
            for i in 0..f.len() {
                let fd = (fa[i] - fb[i]) / (2.0 * hd);
                // Relative to the mode's own frequency: df/dln p in Hz.
                let err = (d[(i, k)] - fd).abs() / f[i];
                assert!(
                    err < 1e-6,
                    "mode {i}, parameter {k}: {} vs {fd} (u = {u:?})",
                    d[(i, k)]
                );
            }
        }
    }
}

#[test]
fn warm_roots_are_the_cold_roots() {
    let (s, _) = problem();
    let u0 = [
        (76.9e9f64).ln(),
        6035f64.ln(),
        4.13e8f64.ln(),
        3.11e8f64.ln(),
    ];
    let f0 = modes(&rotor_at(&s, &u0));
    for step in [1e-4, 1e-2, 0.1, 0.3] {
        let u = [u0[0] + step, u0[1] - step, u0[2] + 2.0 * step, u0[3] - step];
        let r = rotor_at(&s, &u);
        let cold = modes(&r);
        let guesses: Vec<rotormodal::model::RootGuess> = f0
            .iter()
            .map(|&frequency_hz| rotormodal::model::RootGuess {
                frequency_hz,
                relative_width: 1e-3,
            })
            .collect();
        let warm = ExactSolver::new(&r)
            .natural_frequencies_near(&guesses)
            .unwrap()
            .unwrap_or_else(|| panic!("step {step} did not certify"));
        for (w, c) in warm.iter().zip(&cold) {
            assert!(common::rel(*w, *c) < 1e-12, "step {step}: {w} vs {c}");
        }
    }
}
