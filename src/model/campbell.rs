//! Campbell diagram: whirl frequencies against running speed, lines tracked by mode shape, and
//! the critical speeds where a whirl line meets an excitation order n·Ω.
//!
//! # Method
//! At every speed the exact spinning solver ([`ExactSolver::spinning`]) gives all forward and
//! all backward whirl frequencies below the band (with a margin, so that lines leaving the band
//! are still followed). Each root's mode shape is reduced to a fingerprint (W and L·Φ at fixed
//! points of the shaft and of every sleeve) and joined to the line of the previous speed with
//! the largest modal assurance criterion, best pairs first: crossing lines keep their identity
//! because their shapes differ, not their order.
//!
//! Critical speeds do not come from the tracked lines. For order n they are the speeds Ω at
//! which n·Ω is a whirl frequency, i.e. the zeros of det K_Ω(nΩ); the count of whirl roots below
//! nΩ changes by one at each, so bisection on that count between grid speeds isolates every
//! crossing and Brent's method on the determinant locates it to rounding.

use super::campbell_fingerprint::{fingerprint, mac};
use super::error::ModelError;
use super::exact::{ExactSolver, SearchLimit, Whirl};
use super::roots::brent;
use super::rotor::Rotor;
use std::f64::consts::PI;

/// rad/s per rpm.
pub const RAD_S_PER_RPM: f64 = PI / 30.0;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// Top of the band, Hz.
    pub fmax_hz: f64,
    /// Excitation orders for critical speeds (1 = synchronous).
    pub orders: Vec<f64>,
}

/// One tracked whirl line.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CampbellLine {
    /// `F1`, `F2`, … forward and `B1`, … backward, numbered by frequency where the line starts.
    pub label: String,
    /// Forward or backward whirl.
    pub whirl: Whirl,
    /// Per speed: the whirl frequency, Hz (the damped natural frequency ω_d/2π when the
    /// supports are damped), or `None` where the line is outside the band.
    pub frequencies_hz: Vec<Option<f64>>,
    /// Per speed: the damping ratio ζ = σ/|μ| (0 without support damping).
    pub damping_ratios: Vec<Option<f64>>,
}

/// A speed at which a whirl line meets an excitation order.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CriticalSpeed {
    /// The line met, or `"?"` where no tracked line is near (should not happen); empty (and
    /// left out of JSON) where no lines were tracked (`critical_speeds` alone).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub line: String,
    /// The whirl direction of the line that meets the order line.
    pub whirl: Whirl,
    /// Excitation order (1 = synchronous).
    pub order: f64,
    /// Running speed, rad/s.
    pub speed_rad_s: f64,
    /// Running speed, rpm.
    pub speed_rpm: f64,
    /// Whirl frequency there, Hz (= order × speed).
    pub frequency_hz: f64,
}

/// The diagram.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Campbell {
    /// The running speeds, rad/s.
    pub speeds_rad_s: Vec<f64>,
    /// Top of the band, Hz.
    pub fmax_hz: f64,
    /// Whirl lines tracked across speeds by mode shape.
    pub lines: Vec<CampbellLine>,
    /// Where a line meets an order line.
    pub critical_speeds: Vec<CriticalSpeed>,
    /// Roots at zero frequency per direction at the top speed (forward, backward).
    pub zero_roots: (usize, usize),
    /// True when the supports carry damping: frequencies are damped natural frequencies.
    pub damped: bool,
    /// Undamped roots whose damped continuation could not be followed (a mode the damping
    /// makes overdamped, or nearly): left out of the lines at those speeds.
    pub unfollowed: Vec<UnfollowedRoot>,
}

/// A whirl root left out of the diagram at one speed: its continuation into the damping
/// failed (the root's real part went to zero — an overdamped mode — or it could not be told
/// from a neighbour's).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnfollowedRoot {
    /// Running speed, rpm.
    pub speed_rpm: f64,
    /// The whirl direction.
    pub whirl: Whirl,
    /// The undamped root it was continued from, Hz.
    pub undamped_hz: f64,
    /// Why it could not be followed.
    pub why: String,
}

impl Campbell {
    /// The running speeds, rpm.
    pub fn speeds_rpm(&self) -> Vec<f64> {
        self.speeds_rad_s
            .iter()
            .map(|w| w / RAD_S_PER_RPM)
            .collect()
    }

    /// The whirl frequencies of one direction at speed index `k`, ascending, Hz.
    pub fn at(&self, k: usize, whirl: Whirl) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .lines
            .iter()
            .filter(|l| l.whirl == whirl)
            .filter_map(|l| l.frequencies_hz[k])
            .collect();
        v.sort_by(f64::total_cmp);
        v
    }
}

/// Margin above the band within which lines are still tracked.
const TRACK_MARGIN: f64 = 1.3;

/// Roots and fingerprints of one direction at one speed.
struct Snapshot {
    /// (frequency, damping ratio) per root: undamped roots with ζ = 0, or their damped
    /// continuations (`None` where it could not be followed).
    roots: Vec<Option<(f64, f64)>>,
    prints: Vec<Vec<f64>>,
    zero_roots: usize,
    unfollowed: Vec<UnfollowedRoot>,
}

fn snapshot(rotor: &Rotor, spin: f64, whirl: Whirl, fmax_hz: f64) -> Result<Snapshot, ModelError> {
    let solver = ExactSolver::spinning(rotor, spin, whirl)?;
    let nf = solver.natural_frequencies(SearchLimit::Band {
        fmin_hz: 0.0,
        fmax_hz: fmax_hz * TRACK_MARGIN,
    })?;
    let mut prints = Vec::with_capacity(nf.frequencies_hz.len());
    let mut roots = Vec::with_capacity(nf.frequencies_hz.len());
    let mut unfollowed = Vec::new();
    for &f in &nf.frequencies_hz {
        // Shapes of the undamped roots: tracking needs real, comparable fingerprints.
        prints.push(fingerprint(rotor, &solver.mode_shape(f, 96)?));
        roots.push(if rotor.is_damped() {
            match solver.damped_root(f) {
                Ok(d) => Some((d.frequency_hz, d.damping_ratio)),
                Err(ModelError::Numerical(why)) => {
                    unfollowed.push(UnfollowedRoot {
                        speed_rpm: spin / RAD_S_PER_RPM,
                        whirl,
                        undamped_hz: f,
                        why,
                    });
                    None
                }
                Err(e) => return Err(e),
            }
        } else {
            Some((f, 0.0))
        });
    }
    Ok(Snapshot {
        roots,
        prints,
        zero_roots: nf.rigid_body_modes,
        unfollowed,
    })
}

/// Checks a speed list: finite, ≥ 0, strictly ascending, at least two.
///
/// # Errors
/// [`ModelError::Invalid`] unless the speeds are finite, ≥ 0 and increasing.
pub fn validate_speeds(speeds_rad_s: &[f64]) -> Result<(), ModelError> {
    if speeds_rad_s.len() < 2 {
        return Err(ModelError::invalid(
            "speeds",
            "at least 2 speeds",
            speeds_rad_s.len(),
        ));
    }
    for (i, w) in speeds_rad_s.iter().enumerate() {
        if !(w.is_finite() && *w >= 0.0) {
            return Err(ModelError::invalid(
                format!("speeds[{i}]"),
                "a finite speed >= 0",
                format!("{:.6} rpm", w / RAD_S_PER_RPM),
            ));
        }
        if i > 0 && *w <= speeds_rad_s[i - 1] {
            return Err(ModelError::invalid(
                format!("speeds[{i}]"),
                "speeds in strictly ascending order",
                format!(
                    "{:.6} rpm after {:.6} rpm",
                    w / RAD_S_PER_RPM,
                    speeds_rad_s[i - 1] / RAD_S_PER_RPM
                ),
            ));
        }
    }
    Ok(())
}

/// The Campbell diagram of `rotor` at `speeds_rad_s`; `progress(done, total)` after each speed.
///
/// # Errors
/// [`ModelError::Invalid`] for bad speeds or options; [`ModelError::Numerical`] when a
/// whirl root cannot be located.
pub fn campbell(
    rotor: &Rotor,
    speeds_rad_s: &[f64],
    options: &CampbellOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Campbell, ModelError> {
    validate_speeds(speeds_rad_s)?;
    if !(options.fmax_hz > 0.0 && options.fmax_hz.is_finite()) {
        return Err(ModelError::invalid(
            "fmax",
            "a finite frequency > 0 Hz",
            format!("{} Hz", options.fmax_hz),
        ));
    }
    for (i, n) in options.orders.iter().enumerate() {
        if !(n.is_finite() && *n > 0.0) {
            return Err(ModelError::invalid(
                format!("orders[{i}]"),
                "an excitation order > 0",
                n,
            ));
        }
    }
    // Speeds are independent: solve them on all cores, then track in order.
    let jobs: Vec<(usize, Whirl)> = (0..speeds_rad_s.len())
        .flat_map(|k| [(k, Whirl::Forward), (k, Whirl::Backward)])
        .collect();
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(jobs.len());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let mut results: Vec<Option<Result<Snapshot, ModelError>>> =
        (0..jobs.len()).map(|_| None).collect();
    std::thread::scope(|s| {
        let chunks: Vec<_> = results
            .chunks_mut(jobs.len().div_ceil(threads))
            .enumerate()
            .collect();
        let per = jobs.len().div_ceil(threads);
        for (c, chunk) in chunks {
            let jobs = &jobs;
            let done = &done;
            s.spawn(move || {
                for (i, slot) in chunk.iter_mut().enumerate() {
                    let (k, whirl) = jobs[c * per + i];
                    *slot = Some(snapshot(rotor, speeds_rad_s[k], whirl, options.fmax_hz));
                    if whirl == Whirl::Backward {
                        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                        progress(d, speeds_rad_s.len());
                    }
                }
            });
        }
    });
    let mut snaps: Vec<Snapshot> = Vec::with_capacity(jobs.len());
    for r in results {
        snaps.push(r.expect("every job ran")?);
    }
    let unfollowed: Vec<UnfollowedRoot> = snaps
        .iter()
        .flat_map(|s| s.unfollowed.iter().cloned())
        .collect();
    let mut lines = Vec::new();
    let mut zero_roots = (0, 0);
    for (d, whirl) in [Whirl::Forward, Whirl::Backward].into_iter().enumerate() {
        let series: Vec<&Snapshot> = (0..speeds_rad_s.len()).map(|k| &snaps[2 * k + d]).collect();
        let last = series.last().expect("two speeds at least").zero_roots;
        match whirl {
            Whirl::Forward => zero_roots.0 = last,
            Whirl::Backward => zero_roots.1 = last,
        }
        lines.extend(track(&series, whirl, options.fmax_hz));
    }
    let mut critical_speeds =
        critical_speeds(rotor, speeds_rad_s, &options.orders, options.fmax_hz)?;
    for c in &mut critical_speeds {
        c.line = nearest_line(&lines, speeds_rad_s, c.whirl, c.speed_rad_s, c.frequency_hz);
    }
    Ok(Campbell {
        speeds_rad_s: speeds_rad_s.to_vec(),
        fmax_hz: options.fmax_hz,
        lines,
        critical_speeds,
        zero_roots,
        damped: rotor.is_damped(),
        unfollowed,
    })
}

/// The damped line's crossing of order × speed near the undamped one at (`w`, `f_hz`): the
/// secant method on Re μ(Ω) − nΩ, μ the damped root continued from the undamped root nearest
/// the last estimate.
fn damped_crossing(
    rotor: &Rotor,
    whirl: Whirl,
    order: f64,
    w: f64,
    f_hz: f64,
) -> Result<(f64, f64), ModelError> {
    let mut near = f_hz;
    let mut g = |spin: f64| -> Result<f64, ModelError> {
        let s = ExactSolver::spinning(rotor, spin, whirl)?;
        let nf = s.natural_frequencies(SearchLimit::Band {
            fmin_hz: 0.0,
            fmax_hz: 1.5 * near,
        })?;
        let u = nf
            .frequencies_hz
            .iter()
            .copied()
            .min_by(|a, b| (a - near).abs().total_cmp(&(b - near).abs()))
            .ok_or_else(|| {
                ModelError::Numerical(format!(
                    "no whirl root near {near:.3} Hz at {:.1} rpm",
                    spin / RAD_S_PER_RPM
                ))
            })?;
        near = u;
        Ok(2.0 * PI * s.damped_root(u)?.frequency_hz - order * spin)
    };
    let (mut x0, mut x1) = (w, w * (1.0 + 1e-3));
    let (mut g0, mut g1) = (g(x0)?, g(x1)?);
    for _ in 0..40 {
        if g1 == g0 {
            break;
        }
        let x2 = x1 - g1 * (x1 - x0) / (g1 - g0);
        if !(x2.is_finite() && x2 > 0.0) {
            return Err(ModelError::Numerical(format!(
                "the damped critical speed near {:.1} rpm did not converge",
                w / RAD_S_PER_RPM
            )));
        }
        (x0, g0) = (x1, g1);
        x1 = x2;
        g1 = g(x1)?;
        if (x1 - x0).abs() <= 1e-12 * x1 {
            break;
        }
    }
    Ok((x1, order * x1 / (2.0 * PI)))
}

/// Joins the roots of consecutive speeds into lines by MAC, best pairs first.
fn track(series: &[&Snapshot], whirl: Whirl, fmax_hz: f64) -> Vec<CampbellLine> {
    let n = series.len();
    // (roots per speed, last fingerprint, active)
    type Root = Option<(f64, f64)>;
    let mut lines: Vec<(Vec<Root>, Vec<f64>, bool)> = Vec::new();
    for (k, snap) in series.iter().enumerate() {
        let active: Vec<usize> = (0..lines.len()).filter(|&i| lines[i].2).collect();
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for &li in &active {
            for (r, p) in snap.prints.iter().enumerate() {
                pairs.push((mac(&lines[li].1, p), li, r));
            }
        }
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut line_used = vec![false; lines.len()];
        let mut root_line: Vec<Option<usize>> = vec![None; snap.roots.len()];
        for (m, li, r) in pairs {
            // Below 0.5 the shapes share too little to call them the same mode.
            if m < 0.5 || line_used[li] || root_line[r].is_some() {
                continue;
            }
            line_used[li] = true;
            root_line[r] = Some(li);
        }
        for &li in &active {
            if !line_used[li] {
                lines[li].2 = false;
            }
        }
        for (r, &f) in snap.roots.iter().enumerate() {
            let li = match root_line[r] {
                Some(li) => li,
                None => {
                    lines.push((vec![None; n], Vec::new(), true));
                    lines.len() - 1
                }
            };
            lines[li].0[k] = f;
            lines[li].1 = snap.prints[r].clone();
        }
    }
    // Keep lines that are in the band somewhere; number them by where they start.
    let mut kept: Vec<Vec<Root>> = lines
        .into_iter()
        .map(|(f, _, _)| {
            f.into_iter()
                .map(|x| x.filter(|v| v.0 <= fmax_hz))
                .collect::<Vec<_>>()
        })
        .filter(|f| f.iter().any(Option::is_some))
        .collect();
    let start = |f: &Vec<Root>| -> (usize, f64) {
        let k = f.iter().position(Option::is_some).unwrap_or(0);
        (k, f[k].map_or(f64::INFINITY, |r| r.0))
    };
    kept.sort_by(|a, b| {
        let (ka, fa) = start(a);
        let (kb, fb) = start(b);
        ka.cmp(&kb).then(fa.total_cmp(&fb))
    });
    let prefix = match whirl {
        Whirl::Forward => "F",
        Whirl::Backward => "B",
    };
    kept.into_iter()
        .enumerate()
        .map(|(i, roots)| CampbellLine {
            label: format!("{prefix}{}", i + 1),
            whirl,
            frequencies_hz: roots.iter().map(|r| r.map(|r| r.0)).collect(),
            damping_ratios: roots.iter().map(|r| r.map(|r| r.1)).collect(),
        })
        .collect()
}

/// Speeds in the grid's range at which `order`·Ω is a whirl frequency below `fmax_hz`:
/// (speed rad/s, frequency Hz).
fn crossings(
    rotor: &Rotor,
    speeds: &[f64],
    whirl: Whirl,
    order: f64,
    fmax_hz: f64,
) -> Result<Vec<(f64, f64)>, ModelError> {
    let top = *speeds.last().expect("validated");
    let w_top = (order * top).min(2.0 * PI * fmax_hz);
    let base = ExactSolver::spinning(rotor, top, whirl)?;
    // One mesh for every speed: planned for the highest spin and frequency, it is valid for
    // all lower ones (the stretch bound grows with both), and keeps det K continuous in Ω.
    let mesh = base.mesh(w_top.max(1e-6));
    let at = |spin: f64| base.with_gyro(whirl.signed(spin));
    let count =
        |spin: f64| -> Result<usize, ModelError> { at(spin).negatives(&mesh, order * spin) };
    // From rest, start just above it: at Ω → 0 the rigid motions' roots (zero, or a
    // precession growing like Ω) sit at the rounding level of K, where the count is noise. A
    // thousandth of the first speed step keeps them resolved and misses only crossings below
    // order × that speed, i.e. of nothing but those rigid-motion roots.
    let lo = if speeds[0] > 0.0 {
        speeds[0]
    } else {
        1e-3 * speeds[1]
    };
    let hi = top.min(2.0 * PI * fmax_hz / order);
    if hi <= lo {
        return Ok(Vec::new());
    }
    let mut grid: Vec<f64> = speeds
        .iter()
        .copied()
        .filter(|w| *w > lo && *w < hi)
        .collect();
    grid.insert(0, lo);
    grid.push(hi);
    let mut out = Vec::new();
    let mut stack: Vec<(f64, usize, f64, usize)> = Vec::new();
    let mut prev = (grid[0], count(grid[0])?);
    for &w in &grid[1..] {
        let c = count(w)?;
        if c != prev.1 {
            stack.push((prev.0, prev.1, w, c));
        }
        prev = (w, c);
    }
    while let Some((a, ca, b, cb)) = stack.pop() {
        if ca.abs_diff(cb) == 1 || b - a <= 1e-12 * b {
            let log_ref = at(a).factor(&mesh, order * a)?.log_abs_det;
            let f = |spin: f64| at(spin).scaled_det(&mesh, order * spin, log_ref);
            let w = brent(a, b, f(a)?, f(b)?, &f).map_err(|e| {
                e.into_model(|| {
                    format!(
                        "critical speed between {:.3} and {:.3} rpm",
                        a / RAD_S_PER_RPM,
                        b / RAD_S_PER_RPM
                    )
                })
            })?;
            out.push((w, order * w / (2.0 * PI)));
            continue;
        }
        let m = 0.5 * (a + b);
        let cm = count(m)?;
        if cm != ca {
            stack.push((a, ca, m, cm));
        }
        if cm != cb {
            stack.push((m, cm, b, cb));
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

/// The tracked line of `whirl` closest to `frequency_hz` at speed `w` (linear between grid
/// speeds).
fn nearest_line(
    lines: &[CampbellLine],
    speeds: &[f64],
    whirl: Whirl,
    w: f64,
    frequency_hz: f64,
) -> String {
    let k = speeds
        .windows(2)
        .position(|p| w >= p[0] && w <= p[1])
        .unwrap_or(speeds.len() - 2);
    let t = (w - speeds[k]) / (speeds[k + 1] - speeds[k]);
    lines
        .iter()
        .filter(|l| l.whirl == whirl)
        .filter_map(|l| {
            let (a, b) = (l.frequencies_hz[k], l.frequencies_hz[k + 1]);
            let f = match (a, b) {
                (Some(a), Some(b)) => a + t * (b - a),
                (Some(a), None) => a,
                (None, Some(b)) => b,
                (None, None) => return None,
            };
            Some(((f - frequency_hz).abs(), l.label.clone()))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map_or_else(|| "?".to_string(), |(_, l)| l)
}

/// The critical speeds of `orders` between the first and last of `speeds_rad_s` (a grid fine
/// enough that no whirl line meets an order line twice between neighbours), without the
/// whirl lines: the crossings of [`campbell`] (damped where the supports are), `line` empty.
///
/// # Errors
/// As [`campbell`].
pub fn critical_speeds(
    rotor: &Rotor,
    speeds_rad_s: &[f64],
    orders: &[f64],
    fmax_hz: f64,
) -> Result<Vec<CriticalSpeed>, ModelError> {
    validate_speeds(speeds_rad_s)?;
    let mut out = Vec::new();
    for &order in orders {
        if !(order.is_finite() && order > 0.0) {
            return Err(ModelError::invalid(
                "orders",
                "an excitation order > 0",
                order,
            ));
        }
        for whirl in [Whirl::Forward, Whirl::Backward] {
            for (w, f) in crossings(rotor, speeds_rad_s, whirl, order, fmax_hz)? {
                let (w, f) = if rotor.is_damped() {
                    damped_crossing(rotor, whirl, order, w, f)?
                } else {
                    (w, f)
                };
                out.push(CriticalSpeed {
                    line: String::new(),
                    whirl,
                    order,
                    speed_rad_s: w,
                    speed_rpm: w / RAD_S_PER_RPM,
                    frequency_hz: f,
                });
            }
        }
    }
    out.sort_by(|a, b| a.speed_rad_s.total_cmp(&b.speed_rad_s));
    Ok(out)
}
