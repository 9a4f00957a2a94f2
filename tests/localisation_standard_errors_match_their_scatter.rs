//! The localisation's standard errors against the scatter of its estimates over noise
//! repeats (issue 28: "reported standard errors within a factor of 1.5 of the scatter over
//! ≥ 10 noise repeats"). The data are the model's own, so the test isolates the
//! localisation's error propagation (the regularised fit, its bias and the unregularised
//! information it takes the larger of) from the estimator's: the exciter's contact in five
//! zones, zone 2 (0-based) at half both springs, the first five modes' relative frequency
//! shifts with Gaussian noise of σ_f and the unit shapes at five shaft points with Gaussian
//! noise of σ_s on every component of both tests, each row's uncertainty given as exactly
//! that noise (seeds through `common::seed`). Two noise levels: σ_f = 2·10⁻⁴, σ_s = 0.003
//! (a 40 dB test's) and σ_f = 10⁻³, σ_s = 0.02 (a 20 dB test's).
//!
//! Rule: over 16 repeats, for every zone the data determine (`separable`) and the global
//! factor, the error of ln k about the truth divided by its reported standard error.
//! - The root mean square of those ratios, pooled, at most 1.5 and at least 1/2. A correct
//!   standard error gives 1. The factors of one repeat are correlated (zones trade off along
//!   the valley the modes cannot see), so the pooled mean square is χ² with between 16 and
//!   16·k degrees of freedom over their count; even at the worst, 16, it exceeds 1.5² with
//!   P ≈ 0.003.
//! - No single ratio beyond the two-sided Bonferroni level for a 10⁻³ chance over all N
//!   ratios checked, Φ⁻¹(1 − 10⁻³/(2N)): 4.4 for N = 96. A fixed 4.0 failed at seed offset
//!   1000 (4.23 of 72, the 20 dB zone 4 at 1.209 ± 0.054) where 60 repeats of the same
//!   draws gave every zone's RMS error/se within 0.96–1.19: the rule, not the error, was
//!   off (P ≈ 0.5 % per level for a correct one).
//!
//! The lower bound is one-sided on purpose: a zone's standard error is the larger of the
//! regularised and the unregularised one (`diagnose/locate.rs`), an upper bound by
//! construction, and an overstated error makes the verdict "cannot tell" more often, never a
//! wrong zone. Measured (pooled RMS, largest ratio): printed by the test.
mod common;
use num_complex::Complex64;
use rotormodal::diagnose::{locate, LocateInput};
use rotormodal::identify::PointShapes;
use rotormodal::model::{ExactSolver, RotorPoint, RotorSpec, SearchLimit};

const ZONES: usize = 5;
const MODES: usize = 5;
const REPEATS: usize = 16;
const POINTS_M: [f64; 5] = [0.02, 0.8, 1.57, 2.3, 3.12];

fn spec_with(factors: &[f64]) -> RotorSpec {
    let path = common::repo("models/exciter.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut s = RotorSpec::from_toml_str(&text, "models/exciter.toml").unwrap();
    s.split_contact("armature", ZONES).unwrap();
    for (i, f) in factors.iter().enumerate() {
        for field in ["k_w", "k_theta"] {
            let p = format!("sleeves.armature.contact.{i}.{field}");
            let v = s.get(&p).unwrap().unwrap();
            s.set_number(&p, v * f).unwrap();
        }
    }
    s
}

/// The first modes' frequencies and their deflections at the points.
fn modes_of(spec: &RotorSpec, points: &[RotorPoint]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let rotor = spec.build().unwrap();
    let solver = ExactSolver::new(&rotor);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: MODES,
            fmax_hz: None,
        })
        .unwrap()
        .frequencies_hz;
    let w = solver.deflections_of_modes(&f, points).unwrap();
    (f, w)
}

/// A unit vector with Gaussian noise of `sigma` on each component.
fn noisy_shapes(w: &[Vec<f64>], sigma: f64, g: &mut impl FnMut() -> f64) -> Vec<Vec<Complex64>> {
    w.iter()
        .map(|m| {
            let n = m.iter().map(|x| x * x).sum::<f64>().sqrt();
            m.iter()
                .map(|x| Complex64::new(x / n + sigma * g(), 0.0))
                .collect()
        })
        .collect()
}

/// Pooled RMS of error / se over the repeats, and the largest single ratio.
fn scatter_over_se(sigma_f: f64, sigma_s: f64, seed: u64) -> (f64, f64, usize) {
    let truth = [1.0, 1.0, 0.5, 1.0, 1.0];
    let points: Vec<RotorPoint> = POINTS_M.iter().map(|&x| RotorPoint::shaft(x)).collect();
    let model = spec_with(&[1.0; ZONES]);
    let (f0, w0) = modes_of(&model, &points);
    let (f1, w1) = modes_of(&spec_with(&truth), &points);
    let mut g = common::gaussian(common::seed(seed));
    let (mut sum, mut count, mut worst) = (0.0, 0usize, 0f64);
    for _ in 0..REPEATS {
        let shifts: Vec<(usize, f64, f64)> = (0..MODES)
            .map(|j| {
                let s = f1[j] / f0[j] - 1.0 + sigma_f * g();
                (j, s, sigma_f)
            })
            .collect();
        let a = PointShapes {
            points: points.clone(),
            shapes: noisy_shapes(&w0, sigma_s, &mut g),
        };
        let b = PointShapes {
            points: points.clone(),
            shapes: noisy_shapes(&w1, sigma_s, &mut g),
        };
        let inp = LocateInput {
            model: &model,
            sleeve: "armature",
            zones: ZONES,
            separate: false,
            shifts,
            shapes: Some((a, b)),
            shape_noise: sigma_s,
            shape_sigma: Some(vec![vec![sigma_s * 2f64.sqrt(); POINTS_M.len()]; MODES]),
            family_level: 0.05,
        };
        let l = locate(&inp).unwrap();
        let mut ratios: Vec<f64> = l
            .zones
            .iter()
            .filter(|z| z.separable)
            .map(|z| (z.k_w_ratio.ln() - truth[z.zone].ln()) / (z.k_w_ratio_se / z.k_w_ratio))
            .collect();
        ratios.push(
            l.global.modulus_ratio.ln() / (l.global.modulus_ratio_se / l.global.modulus_ratio),
        );
        let zs: Vec<String> = l
            .zones
            .iter()
            .map(|z| {
                format!(
                    "{:.3}±{:.3}{}",
                    z.k_w_ratio,
                    z.k_w_ratio_se,
                    if z.separable { "" } else { "?" }
                )
            })
            .collect();
        println!(
            "σ_f {sigma_f}, σ_s {sigma_s}: {zs:?}, E × {:.4} ± {:.4}",
            l.global.modulus_ratio, l.global.modulus_ratio_se
        );
        for r in ratios {
            sum += r * r;
            count += 1;
            worst = worst.max(r.abs());
        }
    }
    ((sum / count as f64).sqrt(), worst, count)
}

/// The |z| a standard normal exceeds with probability `alpha / n` (two-sided): the largest
/// of `n` correct ratios stays below it with probability at least 1 − `alpha`.
fn bonferroni_bound(n: usize, alpha: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal};
    Normal::standard().inverse_cdf(1.0 - alpha / (2.0 * n as f64))
}

#[test]
fn zone_standard_errors_match_the_scatter_of_sixteen_repeats_at_two_noise_levels() {
    for (sigma_f, sigma_s, seed) in [(2e-4, 0.003, 4100), (1e-3, 0.02, 4200)] {
        let (rms, worst, n) = scatter_over_se(sigma_f, sigma_s, seed);
        println!("σ_f {sigma_f}, σ_s {sigma_s}: RMS error/se {rms:.2} over {n} factor estimates, largest {worst:.2}");
        assert!(
            (0.5..=1.5).contains(&rms),
            "σ_f {sigma_f}, σ_s {sigma_s}: RMS error/se {rms:.2}"
        );
        let bound = bonferroni_bound(n, 1e-3);
        assert!(
            worst <= bound,
            "a factor {worst:.2} standard errors off (bound {bound:.2} for {n} ratios)"
        );
    }
}
