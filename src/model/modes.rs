//! Mode shapes: deflection W(x) and rotation Φ(x) along the shaft and each sleeve at a natural
//! frequency, from the null vector of the exact solver's K(ω) (equivalent to the null vector
//! {c} of Q(ω), eq. 19) and the exact field inside every zone.

use super::error::ModelError;
use super::exact::ExactSolver;
use super::field::ElementStiffness;
use super::point::RotorPoint;
use std::f64::consts::PI;

/// One sample of a mode shape.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ShapePoint {
    /// Position from the body's left end, m.
    pub x_m: f64,
    /// Deflection, normalised so that the largest |W| over all bodies is 1.
    pub w: f64,
    /// Rotation of the cross-section, rad per unit of normalised deflection.
    pub phi: f64,
}

/// A mode shape sampled along every body.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModeShape {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// The shaft's deflection and rotation.
    pub shaft: Vec<ShapePoint>,
    /// (sleeve name, samples), x measured from the shaft's left end.
    pub sleeves: Vec<(String, Vec<ShapePoint>)>,
    /// Modal mass ∫ρA W² + ρI Φ² dx + Σ m W² + J Φ² of the normalised shape, kg.
    pub modal_mass_kg: f64,
}

impl ModeShape {
    /// W at `x_m` on the shaft, by linear interpolation between samples.
    pub fn shaft_deflection_at(&self, x_m: f64) -> f64 {
        interpolate(&self.shaft, x_m)
    }
}

impl ModeShape {
    /// W at `point` (on the shaft or a sleeve), by linear interpolation between the body's
    /// samples; `None` on a sleeve the shape does not have.
    pub fn deflection_at(&self, point: &RotorPoint) -> Option<f64> {
        match point.sleeve_name() {
            None => Some(self.shaft_deflection_at(point.x_m)),
            Some(name) => {
                let (_, p) = self.sleeves.iter().find(|(n, _)| n == name)?;
                Some(interpolate(p, point.x_m))
            }
        }
    }
}

/// W at `x_m` by linear interpolation between samples (the end values beyond them).
fn interpolate(p: &[ShapePoint], x_m: f64) -> f64 {
    match p.iter().position(|s| s.x_m >= x_m) {
        None => p.last().map_or(0.0, |s| s.w),
        Some(0) => p[0].w,
        Some(i) => {
            let (a, b) = (p[i - 1], p[i]);
            if b.x_m == a.x_m {
                b.w
            } else {
                a.w + (b.w - a.w) * (x_m - a.x_m) / (b.x_m - a.x_m)
            }
        }
    }
}

impl<'r> ExactSolver<'r> {
    /// The mode shape at the natural frequency `frequency_hz`, with about `samples` points
    /// along the shaft.
    ///
    /// # Errors
    /// [`ModelError::Numerical`] when the null vector of K(ω) cannot be computed.
    pub fn mode_shape(&self, frequency_hz: f64, samples: usize) -> Result<ModeShape, ModelError> {
        Ok(self.mode_shape_at(frequency_hz, samples, &[])?.0)
    }

    /// The mode shape as [`ExactSolver::mode_shape`], and the shaft's deflection W at each of
    /// `at_m` (m from the shaft's left end), evaluated exactly from the field inside its zone
    /// (no interpolation) and normalised as the shape.
    ///
    /// # Errors
    /// [`ModelError::BadSetting`] for a position off the shaft; otherwise as
    /// [`ExactSolver::mode_shape`].
    pub fn mode_shape_at(
        &self,
        frequency_hz: f64,
        samples: usize,
        at_m: &[f64],
    ) -> Result<(ModeShape, Vec<f64>), ModelError> {
        let points: Vec<RotorPoint> = at_m.iter().map(|x| RotorPoint::shaft(*x)).collect();
        self.mode_shape_at_points(frequency_hz, samples, &points)
    }

    /// The mode shape as [`ExactSolver::mode_shape`], and the deflection W of the body each
    /// point names (the shaft, or a sleeve's own W, which differs from the shaft's under it by
    /// the contact layer's deflection), exact and normalised as the shape.
    ///
    /// # Errors
    /// [`ModelError::BadSetting`] for a point off its body or on a sleeve the rotor does not
    /// have; otherwise as [`ExactSolver::mode_shape`].
    pub fn mode_shape_at_points(
        &self,
        frequency_hz: f64,
        samples: usize,
        points: &[RotorPoint],
    ) -> Result<(ModeShape, Vec<f64>), ModelError> {
        let body = points
            .iter()
            .map(|p| self.rotor().locate(p))
            .collect::<Result<Vec<_>, _>>()?;
        let points: Vec<RotorPoint> = points.iter().map(|p| self.rotor().snap(p)).collect();
        let points = points.as_slice();
        let length = self.rotor().length_m();
        let omega = 2.0 * PI * frequency_hz;
        let mesh = self.mesh(omega);
        let u = self.null_vector(&mesh, omega)?;
        let mut at_w = vec![vec![f64::NAN; points.len()]];
        let per = |l: f64| (((samples.max(2) as f64) * l / length).ceil() as usize).max(2);
        let mut shaft = Vec::new();
        let mut sleeves: Vec<(String, Vec<ShapePoint>)> = self
            .rotor()
            .sleeves
            .iter()
            .map(|s| (s.name.clone(), Vec::new()))
            .collect();
        let mut mass = 0.0;
        for e in &mesh.elements {
            self.deflections_in(e, None, omega, &[&u], points, &body, &mut at_w)?;
            let n = per(e.length_m);
            let xi: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
            let states = self.element_states(e, omega, &u, &xi)?;
            let zone = &self.zones()[e.zone];
            let h = states[0].len() / 2;
            let dx = e.length_m / n as f64;
            // Simpson-free trapezoid on a fine grid is enough for a modal mass.
            let beams: Vec<(usize, usize, f64, f64)> = {
                let mut v = vec![(
                    0usize,
                    1usize,
                    zone.shaft.props.rho_a,
                    zone.shaft.props.rho_i,
                )];
                if let Some((_, s, _)) = &zone.sleeve {
                    v.push((2, 3, s.props.rho_a, s.props.rho_i));
                }
                v
            };
            for (k, s) in states.iter().enumerate() {
                let x = e.x0_m + xi[k] * e.length_m;
                let wgt = if k == 0 || k == n { 0.5 } else { 1.0 } * dx;
                for &(iw, ip, ra, ri) in &beams {
                    mass += wgt * (ra * s[iw] * s[iw] + ri * s[ip] * s[ip]);
                }
                let skip_first = k == 0 && !shaft.is_empty();
                if !skip_first {
                    shaft.push(ShapePoint {
                        x_m: x,
                        w: s[0],
                        phi: s[1],
                    });
                }
                if let Some((si, _, _)) = &zone.sleeve {
                    let list = &mut sleeves[*si].1;
                    if !(k == 0
                        && list
                            .last()
                            .is_some_and(|p: &ShapePoint| (p.x_m - x).abs() < 1e-12))
                    {
                        list.push(ShapePoint {
                            x_m: x,
                            w: s[2],
                            phi: s[3],
                        });
                    }
                }
                let _ = h;
            }
        }
        for node in &mesh.nodes {
            for (d, t) in &node.terms {
                let w = d[0].map_or(0.0, |i| u[i]);
                let p = d[1].map_or(0.0, |i| u[i]);
                mass += t.mass * w * w + t.inertia * p * p;
            }
        }
        let all = shaft
            .iter()
            .chain(sleeves.iter().flat_map(|(_, v)| v.iter()));
        let peak = all.fold((0.0f64, 0.0f64), |(m, sgn), p| {
            if p.w.abs() > m {
                (p.w.abs(), p.w.signum())
            } else {
                (m, sgn)
            }
        });
        if peak.0 == 0.0 || !peak.0.is_finite() {
            return Err(ModelError::Numerical(format!(
                "the mode shape at {frequency_hz:.6} Hz has no deflection"
            )));
        }
        let s = peak.1 / peak.0;
        for p in shaft
            .iter_mut()
            .chain(sleeves.iter_mut().flat_map(|(_, v)| v.iter_mut()))
        {
            p.w *= s;
            p.phi *= s;
        }
        let mut at_w = at_w.pop().unwrap_or_default();
        if let Some(i) = at_w.iter().position(|w| w.is_nan()) {
            return Err(ModelError::Numerical(format!(
                "the point {} lies in no element of its body",
                points[i]
            )));
        }
        at_w.iter_mut().for_each(|w| *w *= s);
        Ok((
            ModeShape {
                frequency_hz,
                shaft,
                sleeves,
                modal_mass_kg: mass * s * s,
            },
            at_w,
        ))
    }
}

impl ExactSolver<'_> {
    /// W at each point of the mode at the natural frequency `frequency_hz`, in the null
    /// vector's own scale (not normalised): for MAC and unit-shape comparisons, which ignore
    /// the scale, at the cost of one null vector and the elements holding the points.
    ///
    /// # Errors
    /// As [`ExactSolver::mode_shape_at_points`].
    pub fn deflections_at(
        &self,
        frequency_hz: f64,
        points: &[RotorPoint],
    ) -> Result<Vec<f64>, ModelError> {
        let omega = 2.0 * PI * frequency_hz;
        let mesh = self.mesh(omega);
        let u = self.null_vector(&mesh, omega)?;
        self.deflections_with(&mesh, omega, &u, points)
    }

    /// [`ExactSolver::deflections_at`] for several natural frequencies at once: one mesh for
    /// all (planned for the highest; its stretch counts cost an eigenvalue problem per zone),
    /// the modes in parallel. The same shapes as one by one, to rounding.
    ///
    /// # Errors
    /// As [`ExactSolver::deflections_at`].
    pub fn deflections_of_modes(
        &self,
        frequencies_hz: &[f64],
        points: &[RotorPoint],
    ) -> Result<Vec<Vec<f64>>, ModelError> {
        use rayon::prelude::*;
        let top = 2.0 * PI * frequencies_hz.iter().copied().fold(0.0, f64::max);
        let mesh = self.mesh(top);
        frequencies_hz
            .par_iter()
            .map(|f| {
                let omega = 2.0 * PI * f;
                let u = self.null_vector(&mesh, omega)?;
                self.deflections_with(&mesh, omega, &u, points)
            })
            .collect()
    }

    /// W at each point of the dof vector `u` of `mesh` at `omega` (linear in `u`).
    pub(crate) fn deflections_with(
        &self,
        mesh: &super::mesh::Mesh,
        omega: f64,
        u: &nalgebra::DVector<f64>,
        points: &[RotorPoint],
    ) -> Result<Vec<f64>, ModelError> {
        Ok(self
            .deflections_each(mesh, omega, &[u], points, None, None)?
            .pop()
            .unwrap_or_default())
    }

    /// [`ExactSolver::deflections_with`] for several dof vectors at once (each stretch's
    /// stiffness and exponentials formed once; the same numbers as one vector at a time), a
    /// row of W per vector. With `wanted`, only the points marked are solved and the others
    /// are 0. `known`: the stretch stiffnesses of `mesh` at `omega` where already formed
    /// ([`ExactSolver::stretch_matrices`]; the same numbers as forming them here).
    pub(crate) fn deflections_each(
        &self,
        mesh: &super::mesh::Mesh,
        omega: f64,
        us: &[&nalgebra::DVector<f64>],
        points: &[RotorPoint],
        wanted: Option<&[bool]>,
        known: Option<&[Option<ElementStiffness<f64>>]>,
    ) -> Result<Vec<Vec<f64>>, ModelError> {
        let body = points
            .iter()
            .map(|p| self.rotor().locate(p))
            .collect::<Result<Vec<_>, _>>()?;
        let points: Vec<RotorPoint> = points.iter().map(|p| self.rotor().snap(p)).collect();
        let points = points.as_slice();
        let mut at: Vec<Vec<f64>> = us.iter().map(|_| vec![f64::NAN; points.len()]).collect();
        if let Some(wanted) = wanted {
            for row in &mut at {
                for (x, w) in row.iter_mut().zip(wanted) {
                    if !w {
                        *x = 0.0;
                    }
                }
            }
        }
        for e in &mesh.elements {
            let ke = known.and_then(|k| k[mesh.zone_kind[e.zone]].as_ref());
            self.deflections_in(e, ke, omega, us, points, &body, &mut at)?;
        }
        // A point the elements' rounding left between two of them is no number to return.
        if let Some(i) = at.first().and_then(|w| w.iter().position(|w| w.is_nan())) {
            return Err(ModelError::Numerical(format!(
                "the point {} lies in no element of its body",
                points[i]
            )));
        }
        Ok(at)
    }

    /// Fills `at[v]` (a row per vector of `us`) for the points inside element `e` not yet
    /// filled (NaN; the first element that holds a point on a boundary takes it: W is
    /// continuous there), on the point's body (`body`: `None` the shaft, or the sleeve's index).
    #[allow(clippy::too_many_arguments)]
    fn deflections_in(
        &self,
        e: &super::mesh::Element,
        ke: Option<&ElementStiffness<f64>>,
        omega: f64,
        us: &[&nalgebra::DVector<f64>],
        points: &[RotorPoint],
        body: &[Option<usize>],
        at: &mut [Vec<f64>],
    ) -> Result<(), ModelError> {
        let Some(first) = at.first() else {
            return Ok(());
        };
        let sleeve = self.zones()[e.zone].sleeve.as_ref().map(|(si, _, _)| *si);
        let mine: Vec<usize> = (0..points.len())
            .filter(|&i| {
                let x = points[i].x_m;
                first[i].is_nan()
                    && x >= e.x0_m
                    && x <= e.x0_m + e.length_m
                    && (body[i].is_none() || body[i] == sleeve)
            })
            .collect();
        if mine.is_empty() {
            return Ok(());
        }
        let xi: Vec<f64> = mine
            .iter()
            .map(|&i| ((points[i].x_m - e.x0_m) / e.length_m).clamp(0.0, 1.0))
            .collect();
        let states = self.element_states_each(e, ke, omega, us, &xi)?;
        for (row, states) in at.iter_mut().zip(&states) {
            for (k, st) in states.iter().enumerate() {
                // The state holds the shaft's W and Φ, then the sleeve's.
                row[mine[k]] = if body[mine[k]].is_some() {
                    st[2]
                } else {
                    st[0]
                };
            }
        }
        Ok(())
    }
}
