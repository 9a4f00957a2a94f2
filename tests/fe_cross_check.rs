//! The FE cross-check against the exact solver (two methods that share no solver code).
mod common;
use common::random::arb_rotor_with;
use common::*;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};

fn fe(r: &Rotor, h: f64, n: usize) -> Vec<f64> {
    let res = fe_natural_frequencies(
        r,
        FeOptions::with_element_length(h),
        SearchLimit::Count {
            count: n,
            fmax_hz: None,
        },
    )
    .unwrap();
    assert_eq!(res.frequencies_hz.len(), n);
    assert_eq!(
        res.rigid_body_modes,
        ExactSolver::new(r).rigid_body_modes(),
        "rigid-body modes"
    );
    res.frequencies_hz
}

fn worst(r: &Rotor, h: f64, n: usize) -> f64 {
    let exact = first_modes(r, n);
    exact
        .iter()
        .zip(fe(r, h, n))
        .map(|(e, f)| rel(f, *e))
        .fold(0.0, f64::max)
}

#[test]
fn default_mesh_agrees_with_exact_within_0_01_percent_on_the_shipped_models() {
    for m in ["models/stepped-rotor.toml", "models/exciter.toml"] {
        let r = load(m, &[]);
        let h = FeOptions::default().element_length_for(&r);
        let exact = first_modes(&r, 10);
        let fe = fe_natural_frequencies(
            &r,
            FeOptions::default(),
            SearchLimit::Count {
                count: 10,
                fmax_hz: None,
            },
        )
        .unwrap();
        let w = exact
            .iter()
            .zip(&fe.frequencies_hz)
            .map(|(e, f)| rel(*f, *e))
            .fold(0.0, f64::max);
        eprintln!(
            "{m}: FE (h = {h} m) vs exact, first 10 modes: worst {:.4} %",
            100.0 * w
        );
        assert!(w < 1e-4, "{m}: {:.4} %", 100.0 * w);
    }
}

#[test]
fn halving_the_element_length_reduces_the_difference_about_fourfold() {
    // Exact-static-interpolation elements turn into linear shear-beam elements once they are
    // short against the diameter, so the error falls as h², not h⁴.
    for m in ["models/stepped-rotor.toml", "models/exciter.toml"] {
        let r = load(m, &[]);
        let e: Vec<f64> = [0.04, 0.02, 0.01]
            .iter()
            .map(|&h| worst(&r, h, 10))
            .collect();
        for w in e.windows(2) {
            let ratio = w[0] / w[1];
            eprintln!("{m}: error ratio on halving {ratio:.2}");
            assert!((3.2..=5.0).contains(&ratio), "{m}: {e:?}");
        }
    }
}

#[test]
fn fe_with_six_sevenths_matches_the_ansys_column_of_table4() {
    let cases: [(f64, f64, [f64; 9]); 4] = [
        (
            0.0,
            0.0,
            [
                512.9, 1251.7, 2017.4, 2694.5, 3194.1, 3766.2, 4281.7, 4344.6, 4546.5,
            ],
        ),
        (
            1e11,
            1e5,
            [
                190.6, 617.9, 1095.9, 1744.9, 2516.1, 3369.0, 4001.2, 4293.2, 4451.1,
            ],
        ),
        (
            1e8,
            1e8,
            [
                50.3, 120.3, 557.5, 1298.4, 2084.7, 2804.7, 3309.0, 3823.5, 4303.1,
            ],
        ),
        (
            1e4,
            1e10,
            [
                123.1, 596.5, 1355.9, 2173.5, 2967.9, 3507.4, 3925.1, 4339.6, 4421.1,
            ],
        ),
    ];
    for (kw, kt, ansys) in cases {
        let r = load(
            "models/stepped-rotor.toml",
            &[
                ("materials.steel.shear_coefficient", 6.0 / 7.0),
                ("shaft.left.k_w", kw),
                ("shaft.left.k_theta", kt),
                ("shaft.right.k_w", kw),
                ("shaft.right.k_theta", kt),
            ],
        );
        // ANSYS used 1 cm elements; so does this check.
        let f: Vec<f64> = fe(&r, 0.01, 10)
            .into_iter()
            .filter(|f| *f > 10.0)
            .take(9)
            .collect();
        for (i, (g, a)) in f.iter().zip(ansys).enumerate() {
            assert!(
                rel(*g, a) < 0.0015,
                "k_w={kw:e} k_θ={kt:e} mode {}: {g:.1} vs ANSYS {a}",
                i + 1
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, rng_seed: RngSeed::Fixed(0xfe_2026), failure_persistence: None, ..ProptestConfig::default() })]

    /// Random rotors: 2-10 sections, hollow and solid, ends free, pinned, clamped or on springs
    /// of 0 to 1e12, with and without a sleeve and a station (disk, springs). Quasi-rigid modes below 1 Hz are left out: the
    /// FE eigensolver counts as rigid what lies at the rounding level of its largest eigenvalue.
    #[test]
    fn fe_and_exact_agree_on_random_rotors(r in arb_rotor_with(10, true, -2.0)) {
        let exact: Vec<f64> = ExactSolver::new(&r).natural_frequencies(SearchLimit::Count { count: 10, fmax_hz: None }).unwrap()
            .frequencies_hz.into_iter().filter(|f| *f > 1.0).take(6).collect();
        prop_assume!(exact.len() == 6);
        let top = exact[5] * 1.01;
        let fe = fe_natural_frequencies(&r, FeOptions::default(), SearchLimit::Band { fmin_hz: 1.0, fmax_hz: top }).unwrap();
        let f: Vec<f64> = fe.frequencies_hz.into_iter().take(6).collect();
        prop_assert_eq!(f.len(), 6, "{:?} vs {:?}", f, exact);
        for (g, e) in f.iter().zip(&exact) {
            prop_assert!(rel(*g, *e) < 5e-4, "FE {} vs exact {} ({:.4} %)", g, e, 100.0 * rel(*g, *e));
        }
    }
}
