//! The model as the fit sees it: residuals and their Jacobian at a point u = ln(parameters).
//!
//! Frequencies come from the exact solver, warm-started: each trial point's roots are polished
//! next to the accepted point's roots moved by the first-order prediction f + (df/du)·Δu and
//! certified by the Wittrick–Williams count (a cold search where certification fails). The
//! Jacobian of the frequency residuals is analytic (implicit differentiation of det K at each
//! root, `ExactSolver::frequency_derivatives`), so no root set is solved for it.

use super::objective::{
    condition_residuals, pair, pair_by_shape, Objective, Pairing, PointShapes, EXTRA_MODES,
};
use super::shapes::{residual_derivative, residual_rows};
use crate::model::{ExactSolver, ModelError, RootGuess, Rotor, RotorSpec, SearchLimit};
use nalgebra::{DMatrix, DVector};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Step in ln(parameter) for the derivatives of det K (central differences) and for the
/// forward-difference Jacobian of the condition objective.
const LOG_STEP: f64 = 1e-4;
const CONDITION_STEP: f64 = 1e-6;

/// The fit's view of the rotor: which numbers move, what is measured, how modes are paired.
pub(crate) struct Problem<'a> {
    pub base: &'a RotorSpec,
    pub paths: Vec<String>,
    pub measured: &'a [f64],
    pub objective: Objective,
    pub pairing: Pairing,
    /// The measured shapes, for pairing by MAC and for the shape objective.
    pub shapes: Option<&'a PointShapes>,
    /// The measured shapes as real unit vectors, for the shape objective.
    pub measured_units: Vec<Vec<f64>>,
    /// Weight of the shape residuals against the relative frequency errors.
    pub shape_weight: f64,
    /// Model evaluations (root sets or indicator sweeps), over every start.
    pub evaluations: &'a AtomicUsize,
}

impl Problem<'_> {
    /// Model modes computed per evaluation: the measured count, plus spares for pairing.
    pub fn model_modes(&self) -> usize {
        self.measured.len()
            + if matches!(self.pairing, Pairing::Auto | Pairing::Mac) {
                EXTRA_MODES
            } else {
                0
            }
    }

    pub fn rotor(&self, u: &[f64]) -> Result<Rotor, ModelError> {
        let mut spec = self.base.clone();
        for (p, x) in self.paths.iter().zip(u) {
            spec.set_number(p, x.exp())?;
        }
        spec.build()
    }

    /// The first `model_modes()` flexible frequencies of the rotor at `u`, Hz; polished next
    /// to `guesses` where given and certifiable.
    pub fn frequencies(
        &self,
        u: &[f64],
        guesses: Option<&[RootGuess]>,
    ) -> Result<Vec<f64>, ModelError> {
        self.frequencies_of(&self.rotor(u)?, guesses)
    }

    /// [`Problem::frequencies`] of the rotor at u already built (`rotor`).
    fn frequencies_of(
        &self,
        rotor: &Rotor,
        guesses: Option<&[RootGuess]>,
    ) -> Result<Vec<f64>, ModelError> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let solver = ExactSolver::new(rotor);
        if let Some(g) = guesses {
            if let Some(f) = solver.natural_frequencies_near(g)? {
                return Ok(f);
            }
        }
        let nf = solver.natural_frequencies(SearchLimit::Count {
            count: self.model_modes(),
            fmax_hz: None,
        })?;
        if nf.frequencies_hz.len() < self.model_modes() {
            return Err(ModelError::Numerical(
                "fewer model modes than measured frequencies".into(),
            ));
        }
        Ok(nf.frequencies_hz)
    }

    /// The rotors at u ± h along each ln(parameter), for the derivatives.
    fn perturbed(&self, u: &[f64]) -> Result<Vec<(Rotor, Rotor)>, ModelError> {
        // Built in parallel, each independent of the others (the same rotors on any number of
        // threads; the first failure in parameter order is the one reported).
        use rayon::prelude::*;
        (0..u.len())
            .into_par_iter()
            .map(|k| {
                let mut up = u.to_vec();
                let mut dn = u.to_vec();
                up[k] += LOG_STEP;
                dn[k] -= LOG_STEP;
                Ok((self.rotor(&up)?, self.rotor(&dn)?))
            })
            .collect::<Vec<Result<_, ModelError>>>()
            .into_iter()
            .collect()
    }

    /// df/du: Hz per unit of ln(parameter), one row per model mode; `plus_minus` from
    /// [`Problem::perturbed`].
    pub fn frequency_jacobian(
        &self,
        u: &[f64],
        f: &[f64],
        plus_minus: &[(Rotor, Rotor)],
    ) -> Result<DMatrix<f64>, ModelError> {
        let rotor = self.rotor(u)?;
        let solver = ExactSolver::new(&rotor);
        let pairs: Vec<(&Rotor, &Rotor)> = plus_minus.iter().map(|(a, b)| (a, b)).collect();
        let steps = vec![LOG_STEP; u.len()];
        if let Some(d) = solver.frequency_derivatives(f, &pairs, &steps)? {
            return Ok(d);
        }
        // A parameter that changes the zones' kind (a boundary crossing another): central
        // differences of whole root sets, warm-started from the roots at u.
        let mut d = DMatrix::zeros(f.len(), u.len());
        for k in 0..u.len() {
            let mut up = u.to_vec();
            let mut dn = u.to_vec();
            up[k] += LOG_STEP;
            dn[k] -= LOG_STEP;
            let near: Vec<RootGuess> = f
                .iter()
                .map(|&frequency_hz| RootGuess {
                    frequency_hz,
                    relative_width: 1e-4,
                })
                .collect();
            let fp = self.frequencies(&up, Some(&near))?;
            let fm = self.frequencies(&dn, Some(&near))?;
            for i in 0..f.len() {
                d[(i, k)] = (fp[i] - fm[i]) / (2.0 * LOG_STEP);
            }
        }
        Ok(d)
    }

    /// The shape residuals (a row per point, per measured mode; zeros for an unpaired one) of
    /// the rotor at `u` with frequencies `f` paired as `idx`; `nudge` moves each paired
    /// frequency first (the first-order prediction at a neighbouring `u`). `known` holds the
    /// model's W at the points where already computed (pairing by MAC), a row per mode.
    fn shape_rows(
        &self,
        rotor: &Rotor,
        f: &[f64],
        idx: &[Option<usize>],
        nudge: impl Fn(usize) -> f64,
        known: Option<&[Vec<f64>]>,
    ) -> Result<Vec<f64>, ModelError> {
        let Some(shapes) = self.shapes else {
            return Ok(Vec::new());
        };
        let solver = ExactSolver::new(rotor);
        let mut rows = Vec::with_capacity(idx.len() * shapes.points.len());
        for (unit, j) in self.measured_units.iter().zip(idx) {
            match (j, known) {
                (Some(j), Some(w)) => rows.extend(residual_rows(unit, &w[*j], self.shape_weight)),
                (Some(j), None) => {
                    let w = solver.deflections_at(f[*j] + nudge(*j), &shapes.points)?;
                    rows.extend(residual_rows(unit, &w, self.shape_weight));
                }
                (None, _) => rows.extend(std::iter::repeat_n(0.0, unit.len())),
            }
        }
        Ok(rows)
    }

    /// df/du of every model mode and d(shape rows)/du from the shape derivatives of the
    /// paired modes (Nelson's method), in one pass over the modes
    /// ([`ExactSolver::frequency_and_shape_derivatives`]: df/du the numbers of
    /// [`Problem::frequency_jacobian`]); `None` without measured shapes or where those cannot
    /// be formed (then [`Problem::frequency_jacobian`] and [`Problem::shape_jacobian`]).
    fn nelson_jacobians(
        &self,
        u: &[f64],
        f: &[f64],
        idx: &[Option<usize>],
        plus_minus: &[(Rotor, Rotor)],
    ) -> Result<Option<Jacobians>, ModelError> {
        let Some(shapes) = self.shapes else {
            return Ok(None);
        };
        let rotor = self.rotor(u)?;
        let solver = ExactSolver::new(&rotor);
        let shaped: Vec<bool> = (0..f.len()).map(|j| idx.contains(&Some(j))).collect();
        let pairs: Vec<(&Rotor, &Rotor)> = plus_minus.iter().map(|(a, b)| (a, b)).collect();
        let steps = vec![LOG_STEP; u.len()];
        let Some((d, sens)) =
            solver.frequency_and_shape_derivatives(f, &shaped, &pairs, &steps, &shapes.points)?
        else {
            return Ok(None);
        };
        let np = shapes.points.len();
        let mut js = DMatrix::zeros(idx.len() * np, u.len());
        for (i, (unit, j)) in self.measured_units.iter().zip(idx).enumerate() {
            let Some(s) = j.and_then(|j| sens[j].as_ref()) else {
                continue;
            };
            let rows = residual_derivative(unit, &s.unit, &s.derivatives, self.shape_weight);
            js.view_mut((i * np, 0), (np, u.len())).copy_from(&rows);
        }
        Ok(Some((d, js)))
    }

    /// d(shape rows)/du by central differences, each neighbour's shapes taken at its
    /// first-order frequencies f ± (df/du)·h (the error of that prediction, O(h²), moves the
    /// null vector by as little).
    fn shape_jacobian(
        &self,
        u: &[f64],
        f: &[f64],
        d: &DMatrix<f64>,
        idx: &[Option<usize>],
    ) -> Result<DMatrix<f64>, ModelError> {
        let mut cols = Vec::with_capacity(u.len());
        for k in 0..u.len() {
            let mut up = u.to_vec();
            let mut dn = u.to_vec();
            up[k] += LOG_STEP;
            dn[k] -= LOG_STEP;
            let (rotor_up, rotor_dn) = (self.rotor(&up)?, self.rotor(&dn)?);
            let rp = self.shape_rows(&rotor_up, f, idx, |j| d[(j, k)] * LOG_STEP, None)?;
            let rm = self.shape_rows(&rotor_dn, f, idx, |j| -d[(j, k)] * LOG_STEP, None)?;
            cols.push(
                rp.iter()
                    .zip(&rm)
                    .map(|(a, b)| (a - b) / (2.0 * LOG_STEP))
                    .collect::<Vec<_>>(),
            );
        }
        let rows = cols.first().map_or(0, Vec::len);
        Ok(DMatrix::from_fn(rows, u.len(), |i, k| cols[k][i]))
    }

    /// Which model mode each measured frequency is paired with (`None`: no model mode's
    /// shape is its, with pairing by MAC), the rotor at `u` having the frequencies `f`.
    pub fn pairs(&self, u: &[f64], f: &[f64]) -> Result<Vec<Option<usize>>, ModelError> {
        if let (Pairing::Mac, Some(shapes)) = (self.pairing, self.shapes) {
            return Ok(pair_by_shape(&self.rotor(u)?, f, self.measured, shapes)?.0);
        }
        let idx = pair(self.measured, f, self.pairing).ok_or_else(|| {
            ModelError::Numerical("fewer model modes than measured frequencies".into())
        })?;
        Ok(idx.into_iter().map(Some).collect())
    }
}

/// df/du (a row per model mode) and d(shape rows)/du.
type Jacobians = (DMatrix<f64>, DMatrix<f64>);

/// A point of the fit with everything the next step needs.
#[derive(Debug, Clone)]
pub(crate) struct Point {
    pub u: Vec<f64>,
    pub residuals: Vec<f64>,
    /// Model frequencies at u (frequency objective), Hz.
    pub frequencies: Vec<f64>,
    /// The model mode paired with each measured one at u (frequency objectives).
    pub pairs: Vec<Option<usize>>,
}

impl Point {
    pub fn cost(&self) -> f64 {
        self.residuals.iter().map(|x| x * x).sum()
    }
}

/// One start's evaluator: remembers the last accepted point and its frequency derivatives, so
/// that trial points are solved warm.
pub(crate) struct Evaluator<'p, 'a> {
    pub problem: &'p Problem<'a>,
    /// (accepted u, its frequencies, df/du) for the prediction of a trial's roots.
    anchor: Option<(Vec<f64>, Vec<f64>, DMatrix<f64>)>,
}

impl<'p, 'a> Evaluator<'p, 'a> {
    pub fn new(problem: &'p Problem<'a>) -> Self {
        Evaluator {
            problem,
            anchor: None,
        }
    }

    pub fn point(&self, u: &[f64]) -> Result<Point, ModelError> {
        let p = self.problem;
        match p.objective {
            Objective::Condition => {
                p.evaluations.fetch_add(1, Ordering::Relaxed);
                let v: Vec<f64> = u.iter().map(|x| x.exp()).collect();
                Ok(Point {
                    u: u.to_vec(),
                    residuals: condition_residuals(p.base, &p.paths, &v, p.measured)?,
                    frequencies: Vec::new(),
                    pairs: Vec::new(),
                })
            }
            Objective::Frequency | Objective::FrequencyShape => {
                let guesses = self.anchor.as_ref().map(|(ua, fa, d)| {
                    let du = DVector::from_iterator(u.len(), u.iter().zip(ua).map(|(a, b)| a - b));
                    let pred = d * du;
                    // The first-order prediction errs by about the square of the relative
                    // change: the first bracket is a few times that.
                    let g: Vec<RootGuess> = fa
                        .iter()
                        .zip(pred.iter())
                        .map(|(f, x)| RootGuess {
                            frequency_hz: f + x,
                            relative_width: 4.0 * (x / f).powi(2) + 1e-7,
                        })
                        .collect();
                    // A prediction that reorders or crosses zero is no guess at all.
                    if g.windows(2).any(|w| w[1].frequency_hz <= w[0].frequency_hz)
                        || g.iter().any(|x| x.frequency_hz <= 0.0)
                    {
                        fa.iter()
                            .map(|&frequency_hz| RootGuess {
                                frequency_hz,
                                relative_width: 1e-2,
                            })
                            .collect()
                    } else {
                        g
                    }
                });
                // One rotor for the roots, the pairing and the shape rows.
                let rotor = p.rotor(u)?;
                let f = p.frequencies_of(&rotor, guesses.as_deref())?;
                let (idx, known) = match (p.pairing, p.shapes) {
                    (Pairing::Mac, Some(shapes)) => {
                        let (idx, w) = pair_by_shape(&rotor, &f, p.measured, shapes)?;
                        (idx, Some(w))
                    }
                    _ => (p.pairs(u, &f)?, None),
                };
                // An unpaired measured mode (by MAC) adds nothing.
                let mut residuals: Vec<f64> = p
                    .measured
                    .iter()
                    .zip(&idx)
                    .map(|(m, j)| j.map_or(0.0, |j| (f[j] - m) / m))
                    .collect();
                if p.objective == Objective::FrequencyShape {
                    residuals.extend(p.shape_rows(&rotor, &f, &idx, |_| 0.0, known.as_deref())?);
                }
                Ok(Point {
                    u: u.to_vec(),
                    residuals,
                    frequencies: f,
                    pairs: idx,
                })
            }
        }
    }

    /// The Jacobian of the residuals at `x` (which becomes the anchor for warm starts).
    pub fn jacobian(&mut self, x: &Point) -> Result<DMatrix<f64>, ModelError> {
        let p = self.problem;
        match p.objective {
            Objective::Condition => {
                let mut j = DMatrix::zeros(x.residuals.len(), x.u.len());
                for k in 0..x.u.len() {
                    let mut up = x.u.clone();
                    up[k] += CONDITION_STEP;
                    let r = self.point(&up)?.residuals;
                    for i in 0..r.len() {
                        j[(i, k)] = (r[i] - x.residuals[i]) / CONDITION_STEP;
                    }
                }
                Ok(j)
            }
            Objective::Frequency | Objective::FrequencyShape => {
                let plus_minus = p.perturbed(&x.u)?;
                let idx = &x.pairs;
                let with_shapes = p.objective == Objective::FrequencyShape;
                let nelson = if with_shapes {
                    p.nelson_jacobians(&x.u, &x.frequencies, idx, &plus_minus)?
                } else {
                    None
                };
                let (d, js) = match nelson {
                    Some((d, js)) => (d, Some(js)),
                    None => {
                        let d = p.frequency_jacobian(&x.u, &x.frequencies, &plus_minus)?;
                        let js = match (with_shapes, p.shapes) {
                            (false, _) => None,
                            (true, None) => Some(DMatrix::zeros(0, x.u.len())),
                            (true, Some(_)) => {
                                Some(p.shape_jacobian(&x.u, &x.frequencies, &d, idx)?)
                            }
                        };
                        (d, js)
                    }
                };
                let nf = p.measured.len();
                let mut j = DMatrix::from_fn(nf, x.u.len(), |i, k| {
                    idx[i].map_or(0.0, |m| d[(m, k)] / p.measured[i])
                });
                if let Some(js) = js {
                    j = j.resize_vertically(nf + js.nrows(), 0.0);
                    j.rows_mut(nf, js.nrows()).copy_from(&js);
                }
                self.anchor = Some((x.u.clone(), x.frequencies.clone(), d));
                Ok(j)
            }
        }
    }
}
