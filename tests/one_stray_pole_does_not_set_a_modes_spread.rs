//! A mode's spread across model orders is its uncertainty. Whether one stray pole of one order
//! joins its cluster is a threshold decision (its stability label, the chaining gap), so it
//! must not set the spread: the shipped hit-C.wav, regenerated with scale factors 5e-14 off,
//! moved mode 3's spread from 0.011 to 0.101 Hz, and on the shipped test mode 1's 24 poles
//! scatter by 0.006 Hz while one pole 0.2 Hz off made its spread 0.058 Hz.
mod common;
use rotormodal::modal::lscf::Pole;
use rotormodal::modal::{select, Stability, StabilityOptions, StablePole};

/// 25 orders of one mode at 232.8 Hz (ζ 0.8 %) scattering by `sigma_hz`, and, when `stray`,
/// one more pole 0.2 Hz off in one order.
fn diagram(seed: u64, sigma_hz: f64, stray: bool) -> Vec<StablePole> {
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let mut d: Vec<StablePole> = (0..25)
        .map(|k| StablePole {
            order: 6 + 2 * k,
            pole: Pole {
                frequency_hz: 232.8 + sigma_hz * gauss(),
                damping_ratio: 0.008 * (1.0 + 0.01 * gauss()),
            },
            stability: Stability::Stable,
        })
        .collect();
    if stray {
        d.push(StablePole {
            order: 52,
            pole: Pole {
                frequency_hz: 232.6,
                damping_ratio: 0.0079,
            },
            stability: Stability::Stable,
        });
    }
    d.sort_by_key(|p| p.order);
    d
}

#[test]
#[ignore = "open (issue 27): a spread over the inliers (5 robust σ of the median) passes this but left 9 of 10 seeds of hammer_cases' merged 0.3 % pair with a spread too small to cover both modes"]
fn one_pole_0_2_hz_off_among_25_leaves_the_spread_of_the_others() {
    // Rule, in each of ten seeds: one mode; its spread with the stray pole within 10 % of the
    // spread without it (on main: 5–7 times it); and the spread without it within 40 % of
    // the scatter drawn (0.006 Hz; 25 draws estimate σ within ±30 % at 2.6 σ of their own).
    let o = StabilityOptions::default();
    for n in 1..=10 {
        let seed = common::seed(n);
        let with = select(&diagram(seed, 0.006, true), &o);
        let without = select(&diagram(seed, 0.006, false), &o);
        assert_eq!((with.len(), without.len()), (1, 1), "seed {seed}: {with:?}");
        let (a, b) = (with[0].frequency_spread_hz, without[0].frequency_spread_hz);
        assert!(
            (a - b).abs() <= 0.1 * b,
            "seed {seed}: {a} with the stray pole, {b} without"
        );
        assert!((b - 0.006).abs() <= 0.4 * 0.006, "seed {seed}: {b}");
    }
}
