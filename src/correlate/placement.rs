//! Where to measure: points on the shaft that make a model's first modes most distinguishable
//! (the smallest largest off-diagonal AutoMAC of their exact shapes there), and what shapes at
//! given points would tell about free parameters (the Fisher information of the frequencies
//! and of the shapes at the points, from central differences of the exact model).

use super::mac::auto_mac;
use crate::model::{ExactSolver, ModelError, Rotor, RotorSpec, SearchLimit};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Candidate positions along the shaft for [`place_points`].
const CANDIDATES: usize = 61;

/// Proposed points and how well they tell the modes apart.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Placement {
    /// The points, ascending, m from the shaft's left end.
    pub positions_m: Vec<f64>,
    /// The model modes' frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// AutoMAC of the model shapes at the points.
    pub auto_mac: Vec<Vec<f64>>,
    /// Its largest off-diagonal value.
    pub worst: f64,
}

/// The largest off-diagonal entry of an AutoMAC (0 for one mode).
fn worst(auto: &[Vec<f64>]) -> f64 {
    let mut w: f64 = 0.0;
    for (i, row) in auto.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            if i != j {
                w = w.max(*v);
            }
        }
    }
    w
}

/// The first `modes` flexible frequencies of `rotor` and each mode's W at `at_m` (one row per
/// mode; exact, each mode normalised so that its largest |W| along all bodies is 1).
///
/// # Errors
/// [`ModelError`] for positions off the shaft or shapes that cannot be computed.
pub fn model_shapes_at(
    rotor: &Rotor,
    modes: usize,
    at_m: &[f64],
) -> Result<(Vec<f64>, Vec<Vec<f64>>), ModelError> {
    let solver = ExactSolver::new(rotor);
    let f = solver
        .natural_frequencies(SearchLimit::Count {
            count: modes,
            fmax_hz: None,
        })?
        .frequencies_hz;
    let w = f
        .iter()
        .map(|fr| Ok(solver.mode_shape_at(*fr, 300, at_m)?.1))
        .collect::<Result<Vec<_>, ModelError>>()?;
    Ok((f, w))
}

fn as_complex(w: &[Vec<f64>], pick: &[usize]) -> Vec<Vec<Complex64>> {
    w.iter()
        .map(|row| pick.iter().map(|&k| Complex64::new(row[k], 0.0)).collect())
        .collect()
}

/// The AutoMAC of the first `modes` model modes at `at_m`.
///
/// # Errors
/// [`ModelError`] for positions off the shaft or shapes that cannot be computed.
pub fn evaluate_points(rotor: &Rotor, modes: usize, at_m: &[f64]) -> Result<Placement, ModelError> {
    let (f, w) = model_shapes_at(rotor, modes, at_m)?;
    let all: Vec<usize> = (0..at_m.len()).collect();
    let auto = auto_mac(&as_complex(&w, &all));
    Ok(Placement {
        positions_m: at_m.to_vec(),
        frequencies_hz: f,
        worst: worst(&auto),
        auto_mac: auto,
    })
}

/// Points of a placement are never closer than this fraction of the shaft's length (three
/// candidate steps): two points closer than that see nearly the same shape components.
pub const MIN_SPACING_FRACTION: f64 = 0.05;

/// Random starts of the exchange besides the greedy one.
const RESTARTS: usize = 24;

/// Exchange passes per start at most (each pass tries every point against every candidate).
const MAX_PASSES: usize = 50;

/// (worst off-diagonal AutoMAC, sum of off-diagonals) of the candidates `pick`, lower better.
type Score = (f64, f64);

fn better(a: Score, b: Score) -> bool {
    a.0 < b.0 - 1e-12 || (a.0 <= b.0 + 1e-12 && a.1 < b.1 - 1e-12)
}

/// The placement search over the candidate grid: shapes `w` (a row per mode, a column per
/// candidate), candidates closer than `gap` steps excluded from one set.
struct Search<'a> {
    w: &'a [Vec<f64>],
    n: usize,
    gap: usize,
}

impl Search<'_> {
    fn score(&self, pick: &[usize]) -> Score {
        let a = auto_mac(&as_complex(self.w, pick));
        let off: f64 = a
            .iter()
            .enumerate()
            .flat_map(|(i, r)| r.iter().enumerate().filter(move |(j, _)| *j != i))
            .map(|(_, v)| *v)
            .sum();
        (worst(&a), off)
    }

    /// Candidate `k` keeps the minimum spacing from every point of `pick` but `skip`.
    fn fits(&self, pick: &[usize], k: usize, skip: Option<usize>) -> bool {
        pick.iter()
            .enumerate()
            .all(|(i, &p)| Some(i) == skip || p.abs_diff(k) >= self.gap)
    }

    /// Greedy: the best spaced pair exhaustively, then one point at a time.
    fn greedy(&self, count: usize) -> Option<Vec<usize>> {
        let mut best: Option<(Vec<usize>, Score)> = None;
        for i in 0..self.n {
            for j in i + self.gap..self.n {
                let s = self.score(&[i, j]);
                if best.as_ref().is_none_or(|b| better(s, b.1)) {
                    best = Some((vec![i, j], s));
                }
            }
        }
        let mut pick = best?.0;
        while pick.len() < count {
            let k = (0..self.n)
                .filter(|&k| self.fits(&pick, k, None))
                .map(|k| {
                    let mut t = pick.clone();
                    t.push(k);
                    (k, self.score(&t))
                })
                .reduce(|a, b| if better(b.1, a.1) { b } else { a })?
                .0;
            pick.push(k);
        }
        Some(pick)
    }

    /// A random spaced set of `count` candidates (`None` after 1000 failed draws).
    fn random(&self, count: usize, rng: &mut crate::rng::XorShift64) -> Option<Vec<usize>> {
        for _ in 0..1000 {
            let mut pick = Vec::with_capacity(count);
            for _ in 0..20 * count {
                let k = ((rng.next_f64() * self.n as f64) as usize).min(self.n - 1);
                if self.fits(&pick, k, None) {
                    pick.push(k);
                }
                if pick.len() == count {
                    return Some(pick);
                }
            }
        }
        None
    }

    /// Fedorov's exchange: replace any point by any spaced candidate while that improves the
    /// score, at most [`MAX_PASSES`] passes.
    fn exchange(&self, mut pick: Vec<usize>) -> (Vec<usize>, Score) {
        let mut s = self.score(&pick);
        for _ in 0..MAX_PASSES {
            let mut improved = false;
            for i in 0..pick.len() {
                for k in 0..self.n {
                    if pick.contains(&k) || !self.fits(&pick, k, Some(i)) {
                        continue;
                    }
                    let mut t = pick.clone();
                    t[i] = k;
                    let st = self.score(&t);
                    if better(st, s) {
                        (pick, s, improved) = (t, st, true);
                    }
                }
            }
            if !improved {
                break;
            }
        }
        (pick, s)
    }
}

/// `count` (≥ 2) points among 61 evenly spaced along the shaft, never closer than
/// [`MIN_SPACING_FRACTION`] of its length, that make the first `modes` model modes most
/// distinguishable (the smallest largest off-diagonal AutoMAC; ties: the smallest sum of
/// off-diagonal values): the greedy set and 24 seeded random sets, each improved by
/// Fedorov's exchange (Fedorov, *Theory of Optimal Experiments*, 1972, §3.2) until no single
/// swap helps; the best of them.
///
/// # Errors
/// [`ModelError`] when the shapes cannot be computed; [`ModelError::BadSetting`]-style
/// invalid input for fewer than 2 points, no mode, or more points than fit at that spacing.
pub fn place_points(rotor: &Rotor, modes: usize, count: usize) -> Result<Placement, ModelError> {
    let gap = (MIN_SPACING_FRACTION * (CANDIDATES - 1) as f64).round() as usize;
    let fit = (CANDIDATES - 1) / gap + 1;
    if count < 2 || modes == 0 || count > fit {
        return Err(ModelError::setting(
            crate::setting::Setting::Points,
            "",
            format!(
                "at least 2 points (at most {fit}, {:.0} % of the shaft apart) and 1 mode",
                100.0 * MIN_SPACING_FRACTION
            ),
            format!("{count} points, {modes} modes"),
        ));
    }
    let l = rotor.length_m();
    let grid: Vec<f64> = (0..CANDIDATES)
        .map(|k| l * k as f64 / (CANDIDATES - 1) as f64)
        .collect();
    let (_, w) = model_shapes_at(rotor, modes, &grid)?;
    let search = Search {
        w: &w,
        n: CANDIDATES,
        gap,
    };
    let mut rng = crate::rng::XorShift64::from_seed(2026);
    let mut starts: Vec<Vec<usize>> = search.greedy(count).into_iter().collect();
    starts.extend((0..RESTARTS).filter_map(|_| search.random(count, &mut rng)));
    let mut pick = starts
        .into_iter()
        .map(|p| search.exchange(p))
        .reduce(|a, b| if better(b.1, a.1) { b } else { a })
        .map(|x| x.0)
        .unwrap_or_default();
    pick.sort_unstable();
    let at: Vec<f64> = pick.iter().map(|&k| grid[k]).collect();
    evaluate_points(rotor, modes, &at)
}

/// Relative standard errors (of ln parameter) the first `modes` frequencies (relative noise
/// `frequency_noise`) and, with `at_m`, the unit-norm shapes there (noise `shape_noise` of
/// the norm) could give the `free` numbers of `spec` at its values: the Fisher information
/// from central differences (1e-4 in ln parameter) of the exact model. `None` for a parameter
/// the data cannot determine at all (a singular information matrix).
///
/// # Errors
/// [`ModelError`] for an unknown path, a rotor that does not build or shapes that cannot be
/// computed.
pub fn standard_errors(
    spec: &RotorSpec,
    free: &[String],
    modes: usize,
    at_m: Option<&[f64]>,
    (frequency_noise, shape_noise): (f64, f64),
) -> Result<Vec<Option<f64>>, ModelError> {
    const STEP: f64 = 1e-4;
    let at = at_m.unwrap_or(&[]);
    let response = |k: Option<(usize, f64)>| -> Result<(Vec<f64>, Vec<Vec<f64>>), ModelError> {
        let mut s = spec.clone();
        if let Some((k, d)) = k {
            // Named as what it is here, a free parameter, not a `--set`.
            let v = s
                .get(&free[k])
                .map_err(|e| match e {
                    ModelError::BadSet { path, message } => {
                        ModelError::BadParameter { path, message }
                    }
                    other => other,
                })?
                .ok_or_else(|| {
                    ModelError::setting(
                        crate::setting::Setting::Free,
                        &free[k],
                        "a number the rotor file sets",
                        "no value",
                    )
                })?;
            s.set_number(&free[k], v * d.exp())?;
        }
        let (f, w) = model_shapes_at(&s.build()?, modes, at)?;
        // Unit norm, the largest component positive: the shape as a test measures it.
        let w = w
            .into_iter()
            .map(|row| {
                let n = row.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
                let big = row
                    .iter()
                    .copied()
                    .fold(0.0f64, |a, x| if x.abs() > a.abs() { x } else { a });
                row.iter().map(|x| x / n * big.signum()).collect()
            })
            .collect();
        Ok((f, w))
    };
    let (f0, _) = response(None)?;
    let rows = f0.len() * (1 + at.len());
    let mut j = DMatrix::<f64>::zeros(rows, free.len());
    for k in 0..free.len() {
        let (fu, su) = response(Some((k, STEP)))?;
        let (fd, sd) = response(Some((k, -STEP)))?;
        for i in 0..f0.len() {
            j[(i, k)] = (fu[i] - fd[i]) / (2.0 * STEP) / f0[i] / frequency_noise;
            for p in 0..at.len() {
                j[(f0.len() + i * at.len() + p, k)] =
                    (su[i][p] - sd[i][p]) / (2.0 * STEP) / shape_noise;
            }
        }
    }
    let fisher = j.transpose() * &j;
    Ok(match fisher.try_inverse() {
        Some(c) => (0..free.len())
            .map(|k| (c[(k, k)] >= 0.0).then(|| c[(k, k)].sqrt()))
            .collect(),
        None => vec![None; free.len()],
    })
}
