//! Test–model correlation: the MAC against closed-form shapes, its invariances, pairing by
//! shape, and the shipped campaign's MAC matrix (what it says about the paper's pairing).
mod common;
use num_complex::Complex64;
use rotormodal::correlate::{mac_matrix, mac_real, pair_by_mac};
use rotormodal::model::ExactSolver;

const EB: &str = "[theory]\nshear_deformation = false\nrotary_inertia = false";

/// The free-free Euler–Bernoulli beam's r-th flexible shape at x (Blevins, Table 8-1).
fn free_free(beta_l: f64, l: f64, x: f64) -> f64 {
    let b = beta_l / l;
    let s = (beta_l.cosh() - beta_l.cos()) / (beta_l.sinh() - beta_l.sin());
    (b * x).cosh() + (b * x).cos() - s * ((b * x).sinh() + (b * x).sin())
}

#[test]
fn the_mac_of_exact_model_shapes_against_the_free_free_beams_closed_form_is_its_own_to_1e_9() {
    let (l, d) = (2.0, 0.05);
    let beam = common::uniform_beam(l, d, "free", "free", EB);
    let at = [0.05, 0.9, 1.85];
    let beta_l = [
        4.730_040_744_862_704,
        7.853_204_624_095_838,
        10.995_607_838_001_671,
    ];
    let solver = ExactSolver::new(&beam);
    let f = common::first_modes(&beam, 3);
    let model: Vec<Vec<f64>> = f
        .iter()
        .map(|f| solver.mode_shape_at(*f, 2, &at).unwrap().1)
        .collect();
    let closed: Vec<Vec<Complex64>> = beta_l
        .iter()
        .map(|b| {
            at.iter()
                .map(|x| Complex64::new(free_free(*b, l, *x), 0.0))
                .collect()
        })
        .collect();
    let closed_real: Vec<Vec<f64>> = closed
        .iter()
        .map(|c| c.iter().map(|v| v.re).collect())
        .collect();
    let got = mac_matrix(&closed, &model);
    let want = mac_matrix(&closed, &closed_real);
    for i in 0..3 {
        assert!(
            (got[i][i] - 1.0).abs() < 1e-9,
            "diagonal {i}: {}",
            got[i][i]
        );
        for j in 0..3 {
            assert!(
                (got[i][j] - want[i][j]).abs() < 1e-9,
                "MAC[{i}][{j}] {} vs the closed form's {}",
                got[i][j],
                want[i][j]
            );
        }
    }
}

#[test]
fn the_mac_does_not_change_with_the_scale_and_phase_of_the_measured_shape() {
    let mut g = common::gaussian(0x5eed_1234_9876_abcd);
    for _ in 0..200 {
        let phi: Vec<Complex64> = (0..4).map(|_| Complex64::new(g(), 0.1 * g())).collect();
        let psi: Vec<f64> = (0..4).map(|_| g()).collect();
        let c = Complex64::from_polar(10f64.powf(3.0 * g()), std::f64::consts::PI * g());
        let scaled: Vec<Complex64> = phi.iter().map(|v| v * c).collect();
        let (a, b) = (mac_real(&phi, &psi), mac_real(&scaled, &psi));
        assert!((a - b).abs() < 1e-12 * a.max(1e-300), "{a} vs {b}");
        assert!((0.0..=1.0 + 1e-12).contains(&a));
    }
}

#[test]
fn pairing_by_mac_leaves_a_measured_mode_without_a_partner_unpaired_and_lets_frequency_break_ties()
{
    // Measured mode 1 is no model mode's; measured modes 0 and 2 look alike at the points
    // (each 0.985 with its own model mode, 0.99 with the other's): frequency decides, where
    // MAC alone would swap them.
    let mac = vec![
        vec![0.985, 0.10, 0.00, 0.99],
        vec![0.20, 0.30, 0.40, 0.10],
        vec![0.99, 0.05, 0.10, 0.985],
    ];
    let measured = [100.0, 150.0, 400.0];
    let model = [101.0, 160.0, 250.0, 395.0];
    let p = pair_by_mac(&mac, &measured, &model, 0.6);
    assert_eq!(p[0].model, Some(0));
    assert_eq!(p[1].model, None);
    assert!((p[1].mac - 0.40).abs() < 1e-12, "the best MAC is reported");
    assert_eq!(p[2].model, Some(3));
}

#[test]
fn the_shipped_campaign_pairs_by_shape_as_the_paper_did_and_warns_where_three_points_cannot_tell_modes_apart(
) {
    let r = rotormodal::campaign::run(
        &common::repo("recordings/exciter/test.toml"),
        false,
        &mut |_| {},
    )
    .unwrap();
    let c = r.correlation.as_ref().expect("shapes at A, B, C");
    for (i, p) in c.pairs.iter().enumerate() {
        assert_eq!(p.model, Some(i), "measured mode {} by shape", i + 1);
        assert!(c.matrix[i][i] >= 0.99, "MAC[{i}][{i}] = {}", c.matrix[i][i]);
    }
    // Modes 2 and 4 both have a node near B: at A, B, C they are one shape.
    assert!(c.auto_mac[1][3] > 0.95, "AutoMAC 2-4 {}", c.auto_mac[1][3]);
    assert!(r
        .warnings
        .iter()
        .any(|w| w.contains("measured modes 2 and 4") && w.contains("look alike")));
    let t6 = rotormodal::report::campaign::table6(&r).unwrap();
    assert_eq!(t6.header.last().map(String::as_str), Some("mac"));
    let v = rotormodal::report::campaign::json(&r).unwrap();
    assert_eq!(v["mac"]["matrix"].as_array().unwrap().len(), 5);
    assert!(v["identification"]["pairs"][0]["mac"].as_f64().unwrap() > 0.99);
}

#[test]
fn a_measured_mode_left_unpaired_by_the_identification_gets_no_pairing_warning_and_no_panic() {
    use rotormodal::campaign::Correlation;
    use rotormodal::correlate::MacPair;
    let c = Correlation {
        points: vec!["A".into(), "B".into()],
        measured_hz: vec![100.0, 200.0],
        model_hz: vec![101.0, 199.0],
        model_at_points: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        matrix: vec![vec![0.99, 0.01], vec![0.01, 0.99]],
        auto_mac: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        pairs: vec![
            MacPair {
                measured: 0,
                model: Some(0),
                mac: 0.99,
            },
            MacPair {
                measured: 1,
                model: Some(1),
                mac: 0.99,
            },
        ],
        threshold: 0.6,
    };
    // Measured mode 2 unpaired by the identification, mode 1 paired against its shape.
    let w = c.warnings(Some(&[Some(1), None]));
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("measured mode 1") && w[0].contains("model mode 2"),
        "{w:?}"
    );
}
