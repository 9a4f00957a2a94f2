//! Whirl frequencies of spinning rotors against closed forms: the pinned-pinned uniform
//! Timoshenko shaft (sine modes, a quartic per mode number) and a Jeffcott-like disk at the
//! middle of a nearly massless shaft (translation unaffected, tilt split by I_pΩ).

mod common;
use common::rel;
use rotormodal::model::{ExactSolver, Rotor, SearchLimit, Whirl};
use std::f64::consts::PI;

const E: f64 = 210e9;
const RHO: f64 = 7800.0;
const NU: f64 = 0.3;

fn whirl_hz(rotor: &Rotor, spin_rad_s: f64, whirl: Whirl, fmax_hz: f64) -> Vec<f64> {
    ExactSolver::spinning(rotor, spin_rad_s, whirl)
        .unwrap()
        .natural_frequencies(SearchLimit::Band {
            fmin_hz: 0.0,
            fmax_hz,
        })
        .unwrap()
        .frequencies_hz
}

/// Positive roots ω of the pinned-pinned sine-mode determinant for mode number n:
/// (κGAβ² − ρAω²)(EIβ² + κGA − ρI(ω² − 2γω)) − (κGAβ)² = 0, by bisection on a fine grid.
fn pinned_pinned_roots(l: f64, d: f64, gyro: f64, fmax_hz: f64) -> Vec<f64> {
    let a = PI * d * d / 4.0;
    let i = PI * d.powi(4) / 64.0;
    let g = E / (2.0 * (1.0 + NU));
    let kappa = 6.0 * (1.0 + NU) / (7.0 + 6.0 * NU); // eq. (2), solid section
    let kga = kappa * g * a;
    let wmax = 2.0 * PI * fmax_hz;
    let mut roots = Vec::new();
    for n in 1..200 {
        let beta = n as f64 * PI / l;
        let det = |w: f64| {
            (kga * beta * beta - RHO * a * w * w)
                * (E * i * beta * beta + kga - RHO * i * (w * w - 2.0 * gyro * w))
                - (kga * beta).powi(2)
        };
        let steps = 20000;
        let mut found = false;
        for k in 0..steps {
            let (mut x0, mut x1) = (
                wmax * k as f64 / steps as f64,
                wmax * (k + 1) as f64 / steps as f64,
            );
            if x0 == 0.0 {
                x0 = 1e-9;
            }
            let (mut f0, f1) = (det(x0), det(x1));
            if f0.signum() == f1.signum() {
                continue;
            }
            for _ in 0..200 {
                let m = 0.5 * (x0 + x1);
                let fm = det(m);
                if fm.signum() == f0.signum() {
                    x0 = m;
                    f0 = fm;
                } else {
                    x1 = m;
                }
            }
            roots.push(0.5 * (x0 + x1) / (2.0 * PI));
            found = true;
        }
        if !found && beta.powi(2) * (E * i / (RHO * a)).sqrt() > 4.0 * wmax {
            break;
        }
    }
    roots.sort_by(f64::total_cmp);
    roots
}

fn shaft(l: f64, d: f64, extra: &str) -> Rotor {
    Rotor::from_toml_str(&format!(
        r#"
name = "pinned-pinned"
[materials.steel]
youngs_modulus = {E}
density = {RHO}
poisson_ratio = {NU}
[shaft]
material = "steel"
sections = [ {{ length = {l}, outer_diameter = {d} }} ]
left = "pinned"
right = "pinned"
{extra}
"#
    ))
    .unwrap()
}

#[test]
fn pinned_pinned_timoshenko_shaft_whirls_as_the_sine_mode_quartic() {
    // A stubby shaft (L/D = 4) so that rotary inertia, and with it the gyroscopic split, is large.
    let (l, d) = (0.8, 0.2);
    let rotor = shaft(l, d, "");
    let fmax = 6000.0;
    for rpm in [0.0, 30_000.0, 120_000.0] {
        let spin = rpm * PI / 30.0;
        for (whirl, gyro) in [(Whirl::Forward, spin), (Whirl::Backward, -spin)] {
            let exact = whirl_hz(&rotor, spin, whirl, fmax);
            let closed = pinned_pinned_roots(l, d, gyro, fmax);
            assert!(closed.len() >= 3, "{closed:?}");
            eprintln!("{rpm} rpm {whirl:?}: {exact:?}");
            assert_eq!(
                exact.len(),
                closed.len(),
                "{rpm} rpm {whirl:?}: {exact:?} vs {closed:?}"
            );
            for (a, b) in exact.iter().zip(&closed) {
                assert!(rel(*a, *b) < 1e-6, "{rpm} rpm {whirl:?}: {a} vs {b} Hz");
            }
        }
    }
}

#[test]
fn forward_whirl_rises_and_backward_falls_with_speed() {
    let rotor = shaft(0.8, 0.2, "");
    let rest = whirl_hz(&rotor, 0.0, Whirl::Forward, 3000.0);
    let spin = 60_000.0 * PI / 30.0;
    let fw = whirl_hz(&rotor, spin, Whirl::Forward, 3000.0);
    let bw = whirl_hz(&rotor, spin, Whirl::Backward, 3000.0);
    assert!(fw[0] > rest[0] && bw[0] < rest[0], "{fw:?} {rest:?} {bw:?}");
}

#[test]
fn disk_at_mid_span_splits_only_its_tilt_mode() {
    // A thin EB shaft (density 1e-9 of steel) carrying a disk at mid-span: the translation mode
    // √(k_t/m), k_t = 48EI/L³, does not feel the spin; the tilt mode solves
    // k_θ − I_d ω² ± I_p Ω ω = 0 with k_θ = 12EI/L.
    let (m, id, ip) = (20.0, 0.25, 0.5);
    let (rotor, kt, kr) = common::disk_on_massless_shaft(m, id, ip);
    let translation = (kt / m).sqrt() / (2.0 * PI);
    for rpm in [0.0, 3000.0, 20_000.0] {
        let spin: f64 = rpm * PI / 30.0;
        let tilt_f = (ip * spin + (ip * ip * spin * spin + 4.0 * id * kr).sqrt()) / (2.0 * id);
        let tilt_b = (-ip * spin + (ip * ip * spin * spin + 4.0 * id * kr).sqrt()) / (2.0 * id);
        for (whirl, tilt) in [(Whirl::Forward, tilt_f), (Whirl::Backward, tilt_b)] {
            let tilt = tilt / (2.0 * PI);
            let mut expect = vec![translation, tilt];
            expect.sort_by(f64::total_cmp);
            let got = whirl_hz(&rotor, spin, whirl, 1.5 * expect[1]);
            assert_eq!(got.len(), 2, "{rpm} rpm {whirl:?}: {got:?}");
            for (a, b) in got.iter().zip(&expect) {
                assert!(rel(*a, *b) < 1e-6, "{rpm} rpm {whirl:?}: {a} vs {b} Hz");
            }
        }
    }
}
