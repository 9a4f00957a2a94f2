//! Order tracking against a closed form over the whole record, first revolutions included: a
//! pure order 1, x = A cos(θ − φ), on a speed that falls linearly, exponentially or along a
//! curved law from 3600 to 600 rpm in 12 s, with a square keyphasor (vertical edges, so the
//! edge times are known only to the sample and are smoothed, `order/edge_fit.rs`). The
//! run-up trial found the phase up to 3° off over the first five revolutions of an
//! exponential coast-down where nothing was stated for them (the edge fit's window, slid
//! inward at the record's start, put the edge at its side, where a quadratic's bias is
//! largest), and block speeds 0.18–0.30 % off where 0.091 % was stated (taken from differences of the smoothed edge times rather than
//! from the fit's slopes, which carry the stated resolution).
mod common;
use common::seed;
use rotormodal::order::{
    analyze_runup, CriticalOptions, RunupOptions, TachKind, TachOptions, TrackOptions,
};
use std::f64::consts::PI;

const FS: f64 = 5120.0;
const T: f64 = 12.0;
const W0: f64 = 3600.0 * PI / 30.0;
const W1: f64 = 600.0 * PI / 30.0;

/// The speed laws: (Ω(t), θ(t) − θ(0)), rad/s and rad.
#[derive(Clone, Copy, Debug)]
enum Law {
    Linear,
    Exponential,
    Curved,
}

impl Law {
    fn speed_and_angle(self, t: f64) -> (f64, f64) {
        match self {
            Law::Linear => {
                let c = (W1 - W0) / T;
                (W0 + c * t, W0 * t + 0.5 * c * t * t)
            }
            Law::Exponential => {
                let tau = T / (W0 / W1).ln();
                (W0 * (-t / tau).exp(), W0 * tau * (1.0 - (-t / tau).exp()))
            }
            Law::Curved => {
                // Ω = Ω0 + ct + 0.3 c t(t − T)/T: slower at first, faster at the end.
                let c = (W1 - W0) / T;
                let w = W0 + c * t + 0.3 * c * t * (t - T) / T;
                let th =
                    W0 * t + c * t * t / 2.0 + 0.3 * c * (t.powi(3) / 3.0 - T * t * t / 2.0) / T;
                (w, th)
            }
        }
    }
}

/// Rules, per law over 2 seeds (each its own start angle and phase φ, so the edges fall
/// differently on the samples): every point's amplitude within 0.5 % (the figure), the
/// first revolutions included; its phase within 1° (the figure) inside, and within
/// the stated `end_phase_error_deg` (the quantisation's worst case through the fit's weights,
/// about 3° at 3600 rpm and 5120 Hz: the first edge's time is known to no better than its
/// narrow window allows) over the first and last `end_revolutions`; each point's speed within
/// the stated resolution (`EdgeFit::speed_error_relative` inside, `end_speed_error_relative`
/// over the first and last `end_revolutions`, plus the speed's change over half a block, the
/// point's own smear, which the resolution does not cover).
#[test]
fn a_pure_order_with_a_square_keyphasor_is_within_its_stated_phase_and_speed_resolution_at_every_point(
) {
    for law in [Law::Linear, Law::Exponential, Law::Curved] {
        for n in 0..2 {
            let s = seed(450 + n);
            let th0 = 2.0 * PI * (s as f64 * 0.618_033_988_75).fract();
            let phi = ((s * 37) % 360) as f64;
            check(law, th0, phi);
        }
    }
}

fn check(law: Law, th0: f64, phi_deg: f64) {
    let a = 1e-4;
    let n = (T * FS) as usize;
    let (mut kp, mut x) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for j in 0..n {
        let (_, th) = law.speed_and_angle(j as f64 / FS);
        let th = th + th0;
        // The pulse is high over the first tenth of each revolution: its leading edge at θ = 2πk.
        kp.push(if (th / (2.0 * PI)).fract() < 0.1 {
            5.0
        } else {
            0.0
        });
        x.push(a * (th - phi_deg.to_radians()).cos());
    }
    let o = RunupOptions {
        tach: TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        },
        track: TrackOptions::default(),
        critical: CriticalOptions::default(),
        probes: None,
    };
    let res = analyze_runup(("keyphasor", &kp), &[("x", &x)], FS, &o).unwrap();
    let fit = res
        .profile
        .edge_fit
        .expect("a square keyphasor's edges are smoothed");
    let pts = &res.channels[0].track.points;
    let (t_first, t_last) = (pts[0].time_s, pts[pts.len() - 1].time_s);
    let (mut worst_a, mut worst_p, mut worst_in, mut worst_end) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut worst_end_p = 0.0f64;
    for p in pts {
        let c = p.phasors[0];
        worst_a = worst_a.max((c.norm() / a - 1.0).abs());
        let dp = -c.arg().to_degrees() - phi_deg;
        let ep = ((dp + 180.0).rem_euclid(360.0) - 180.0).abs();
        let (w, _) = law.speed_and_angle(p.time_s);
        let truth = w * 30.0 / PI;
        let e = (p.speed_rpm / truth - 1.0).abs();
        // Half a block's speed change, relative: the point averages the speed over it.
        let dt = 60.0 / truth;
        let (w_a, _) = law.speed_and_angle((p.time_s - 0.5 * dt).max(0.0));
        let (w_b, _) = law.speed_and_angle(p.time_s + 0.5 * dt);
        let smear = 0.5 * (w_a - w_b).abs() / w;
        let revs_from_end = ((p.time_s - t_first).min(t_last - p.time_s)) * truth / 60.0;
        if revs_from_end > fit.end_revolutions + 1.0 {
            worst_in = worst_in.max(e / (fit.speed_error_relative + smear));
            worst_p = worst_p.max(ep);
        } else {
            worst_end = worst_end.max(e / (fit.end_speed_error_relative + smear));
            worst_end_p = worst_end_p.max(ep / fit.end_phase_error_deg.max(1.0));
        }
    }
    eprintln!(
        "{law:?}, start {th0:.2} rad, φ {phi_deg}°: amplitude {:.3} %, phase {worst_p:.2}° inside and {worst_end_p:.2} of the stated {:.1}° at the ends, speed inside {worst_in:.2} and at the ends {worst_end:.2} of the stated ({:.3} %, {:.2} % over {:.0} revolutions)",
        100.0 * worst_a,
        fit.end_phase_error_deg,
        100.0 * fit.speed_error_relative,
        100.0 * fit.end_speed_error_relative,
        fit.end_revolutions
    );
    assert!(worst_a < 0.005, "{law:?}: amplitude off by {worst_a}");
    assert!(worst_p < 1.0, "{law:?}: phase off by {worst_p}°");
    assert!(
        worst_end_p <= 1.0,
        "{law:?}: phase at the ends {worst_end_p} of the stated"
    );
    assert!(
        worst_in <= 1.0,
        "{law:?}: speed {worst_in} times the stated resolution"
    );
    assert!(
        worst_end <= 1.0,
        "{law:?}: speed at the ends {worst_end} times the stated"
    );
}
