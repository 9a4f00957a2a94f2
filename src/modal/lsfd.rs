//! Residues and mode shapes at the measured points by least-squares frequency-domain fitting
//! (LSFD): with the poles fixed, each FRF is linear in its residues,
//! H(ω) = Σ_r [ R_r / (iω − λ_r) + R_r* / (iω − λ_r*) ] + L / (iω)² + U + V iω,
//! L and U the lower and upper residuals (modes below and above the band), all complex,
//! solved per FRF by a bounded SVD. V iω is what complex modes leave in an accelerance (or
//! mobility): s² R/(s − λ) = λ²R/(s − λ) + λR + R s, and the pair's R s + R* s = 2 Re(R) s
//! vanishes only for a normal mode (R imaginary). Without it a fit to complex modes forces
//! them towards normal ones, biasing their damping (`tests/complex_modes.rs`).

use super::lscf::{LscfError, Pole};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A mode's shape over the FRFs (one component per FRF, in their order).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShapeEstimate {
    /// The pole it belongs to.
    pub pole: Pole,
    /// The residues as fitted, in the FRFs' unit × rad/s.
    pub residues: Vec<Complex64>,
    /// The residues normalised: largest component 1 with phase 0.
    pub shape: Vec<Complex64>,
    /// Modal phase collinearity (1: a real, normal mode; Pappa, Elliott and Schenk 1993).
    pub mpc: f64,
    /// Mean phase deviation, degrees ([`mpd_deg`]).
    pub mpd_deg: f64,
    /// The mode's peak |R| / σ over the RMS misfit of the whole model within ±2 % of its
    /// frequency (at least ±5 lines), in the FRF where that ratio is largest: how far the
    /// mode stands out of what the model cannot explain. A pole that fits noise stands at a
    /// few; a measured mode at 20 dB stands at tens.
    pub peak_to_misfit: f64,
}

/// Real unknowns of the residual terms L, U and V (their real and imaginary parts).
pub(crate) const RESIDUAL_TERMS: usize = 6;

/// The real design matrix of the LSFD model at the Laplace variables `s` (iω of each line),
/// unscaled: rows the real then the imaginary parts at each line; columns Re and Im of each
/// residue, of L, of U and of V (2 × modes + [`RESIDUAL_TERMS`]). Filled column by column
/// (the matrix's storage order): on the 24 778 lines of a 30 s record, building it line by
/// line through a row of complex values each was a fifth of the estimator's time.
pub(crate) fn design_matrix(s: &[Complex64], lambdas: &[Complex64]) -> DMatrix<f64> {
    let n = s.len();
    let nm = lambdas.len();
    let i = Complex64::new(0.0, 1.0);
    let mut m = DMatrix::<f64>::zeros(2 * n, 2 * nm + RESIDUAL_TERMS);
    let mut put = |col: usize, value: &dyn Fn(Complex64) -> Complex64| {
        let mut column = m.column_mut(col);
        for (k, &sk) in s.iter().enumerate() {
            let c = value(sk);
            column[k] = c.re;
            column[k + n] = c.im;
        }
    };
    for (r, l) in lambdas.iter().enumerate() {
        // R = x + iy: R/(s−λ) + R*/(s−λ*) = x (a + b) + y i (a − b).
        put(2 * r, &|s| 1.0 / (s - l) + 1.0 / (s - l.conj()));
        put(2 * r + 1, &|s| i * (1.0 / (s - l) - 1.0 / (s - l.conj())));
    }
    put(2 * nm, &|s| 1.0 / (s * s));
    put(2 * nm + 1, &|s| i / (s * s));
    put(2 * nm + 2, &|_| Complex64::new(1.0, 0.0));
    put(2 * nm + 3, &|_| i);
    put(2 * nm + 4, &|s| s);
    put(2 * nm + 5, &|s| i * s);
    m
}

/// The lines of `frequencies_hz` in [fmin_hz, fmax_hz] above 0 Hz.
pub(crate) fn band_lines(frequencies_hz: &[f64], fmin_hz: f64, fmax_hz: f64) -> Vec<usize> {
    (0..frequencies_hz.len())
        .filter(|&k| {
            frequencies_hz[k] >= fmin_hz && frequencies_hz[k] <= fmax_hz && frequencies_hz[k] > 0.0
        })
        .collect()
}

/// The real design matrix of the LSFD fit (rows: real then imaginary parts at each line;
/// columns: Re and Im of each residue, of L, of U and of V), its columns scaled to unit norm (the
/// residual terms and the residues differ by many decades), and the scales.
pub(crate) fn design(
    frequencies_hz: &[f64],
    lines: &[usize],
    poles: &[Pole],
) -> (DMatrix<f64>, Vec<f64>) {
    let unknowns = 2 * poles.len() + RESIDUAL_TERMS;
    let lambdas: Vec<Complex64> = poles.iter().map(|p| p.lambda()).collect();
    let s: Vec<Complex64> = lines
        .iter()
        .map(|&k| Complex64::new(0.0, 2.0 * PI * frequencies_hz[k]))
        .collect();
    let a = design_matrix(&s, &lambdas);
    let scale: Vec<f64> = (0..unknowns)
        .map(|c| a.column(c).norm().max(1e-300))
        .collect();
    let mut a = a;
    for (c, s) in scale.iter().enumerate() {
        a.column_mut(c).unscale_mut(*s);
    }
    (a, scale)
}

/// An FRF's values at `lines`, stacked as the design's rows are: real parts, then imaginary.
pub(crate) fn stacked(h: &[Complex64], lines: &[usize]) -> DVector<f64> {
    let n = lines.len();
    DVector::from_fn(2 * n, |row, _| {
        let v = h[lines[row % n]];
        if row < n {
            v.re
        } else {
            v.im
        }
    })
}

/// Residues of `poles` in every FRF over [fmin_hz, fmax_hz], and the shapes they make.
///
/// # Errors
/// [`LscfError::Data`] for fewer lines than unknowns; [`LscfError::Numerical`] when the SVD
/// does not converge.
pub fn residues(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    poles: &[Pole],
    fmin_hz: f64,
    fmax_hz: f64,
) -> Result<Vec<ModeShapeEstimate>, LscfError> {
    Ok(fit(frequencies_hz, frfs, poles, fmin_hz, fmax_hz)?.0)
}

/// As [`residues`], with what the model leaves of each FRF (measured − fitted on the band's
/// lines, 0 elsewhere), where modes the poles missed still stand out.
///
/// # Errors
/// As [`residues`].
pub fn fit(
    frequencies_hz: &[f64],
    frfs: &[&[Complex64]],
    poles: &[Pole],
    fmin_hz: f64,
    fmax_hz: f64,
) -> Result<(Vec<ModeShapeEstimate>, Vec<Vec<Complex64>>), LscfError> {
    let lines = band_lines(frequencies_hz, fmin_hz, fmax_hz);
    let nm = poles.len();
    // Real unknowns: Re, Im of each residue and of the residual terms.
    let unknowns = 2 * nm + RESIDUAL_TERMS;
    if 2 * lines.len() < unknowns {
        return Err(LscfError::Data(format!(
            "{} lines for {nm} modes: too few to fit the residues",
            lines.len()
        )));
    }
    let (a, scale) = design(frequencies_hz, &lines, poles);
    let n = lines.len();
    let solver = Solver::new(&a, unknowns)?;
    let mut per_mode: Vec<Vec<Complex64>> = vec![Vec::with_capacity(frfs.len()); nm];
    let mut standout = vec![0.0f64; nm];
    let mut left = Vec::with_capacity(frfs.len());
    for h in frfs {
        let b = stacked(h, &lines);
        let (x, misfit) = solver.solve(&a, &b)?;
        let mut rest = vec![Complex64::new(0.0, 0.0); h.len()];
        for (row, &k) in lines.iter().enumerate() {
            rest[k] = Complex64::new(misfit[row], misfit[row + n]);
        }
        left.push(rest);
        for r in 0..nm {
            let res = Complex64::new(x[2 * r] / scale[2 * r], x[2 * r + 1] / scale[2 * r + 1]);
            // The misfit is floored at 1e-6 of the data there: below that it is rounding,
            // and poles "standing out" of rounding are not modes.
            let at = |v: &DVector<f64>| local_rms(frequencies_hz, &lines, v, poles[r].frequency_hz);
            let rms = at(&misfit).max(1e-6 * at(&b));
            let sigma = -poles[r].lambda().re;
            standout[r] = standout[r].max(res.norm() / sigma / rms.max(f64::MIN_POSITIVE));
            per_mode[r].push(res);
        }
    }
    let shapes = poles
        .iter()
        .zip(per_mode)
        .zip(standout)
        .map(|((p, res), peak_to_misfit)| {
            let big = res
                .iter()
                .copied()
                .max_by(|a, b| a.norm().total_cmp(&b.norm()))
                .unwrap_or(Complex64::new(1.0, 0.0));
            let shape: Vec<Complex64> = res.iter().map(|r| r / big).collect();
            ModeShapeEstimate {
                pole: *p,
                mpc: mpc(&shape),
                mpd_deg: mpd_deg(&shape),
                residues: res,
                shape,
                peak_to_misfit,
            }
        })
        .collect();
    Ok((shapes, left))
}

/// The least-squares solution of a design: by its thin QR from Cholesky QR twice
/// ([`cholesky_qr2`](super::refine::cholesky_qr2), matrix products: on the 50 000 stacked
/// rows of a 30 s record the SVD's Householder steps took most of a fit's time), or by the
/// bounded SVD where that QR is not orthonormal to rounding or R is near singular (a
/// diagonal entry below 1e-10 of the largest: the SVD then drops the directions under 1e-12
/// of the largest singular value, which the QR cannot). Where the QR is taken the design's
/// condition number is below about 1e7, so the SVD would drop nothing and both give the
/// same solution to rounding.
enum Solver {
    Qr(DMatrix<f64>, DMatrix<f64>),
    Svd(Box<nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>>),
}

impl Solver {
    fn new(a: &DMatrix<f64>, unknowns: usize) -> Result<Solver, LscfError> {
        if let Some((q, r)) = super::refine::cholesky_qr2(a) {
            let diag: Vec<f64> = (0..r.ncols()).map(|i| r[(i, i)].abs()).collect();
            let big = diag.iter().copied().fold(0.0, f64::max);
            if diag.iter().all(|d| *d > 1e-10 * big) {
                return Ok(Solver::Qr(q, r));
            }
        }
        a.clone()
            .try_svd(true, true, f64::EPSILON, 100 * unknowns)
            .map(|s| Solver::Svd(Box::new(s)))
            .ok_or_else(|| LscfError::Numerical("the LSFD SVD did not converge".into()))
    }

    /// The parameters x and the misfit b − A x.
    fn solve(
        &self,
        a: &DMatrix<f64>,
        b: &DVector<f64>,
    ) -> Result<(DVector<f64>, DVector<f64>), LscfError> {
        match self {
            Solver::Qr(q, r) => {
                let qtb = q.tr_mul(b);
                let x = r
                    .solve_upper_triangular(&qtb)
                    .ok_or_else(|| LscfError::Numerical("LSFD: a singular R".into()))?;
                Ok((x, b - q * qtb))
            }
            Solver::Svd(svd) => {
                let x = svd
                    .solve(b, 1e-12)
                    .map_err(|e| LscfError::Numerical(format!("LSFD: {e}")))?;
                let misfit = b - a * &x;
                Ok((x, misfit))
            }
        }
    }
}

/// RMS of the stacked `misfit` (real parts, then imaginary, on `lines`) within ±2 % of
/// `f_hz`, or over the 11 lines around it where ±2 % holds fewer.
fn local_rms(frequencies_hz: &[f64], lines: &[usize], misfit: &DVector<f64>, f_hz: f64) -> f64 {
    let n = lines.len();
    let near: Vec<usize> = (0..n)
        .filter(|&k| (frequencies_hz[lines[k]] - f_hz).abs() <= 0.02 * f_hz)
        .collect();
    let centre = lines
        .partition_point(|&k| frequencies_hz[k] < f_hz)
        .min(n - 1);
    let span: Vec<usize> = if near.len() >= 11 {
        near
    } else {
        (centre.saturating_sub(5)..(centre + 6).min(n)).collect()
    };
    (span
        .iter()
        .map(|&k| misfit[k].powi(2) + misfit[k + n].powi(2))
        .sum::<f64>()
        / span.len().max(1) as f64)
        .sqrt()
}

/// Σ re², Σ im², Σ re·im of a shape's components: its scatter in the complex plane.
fn scatter(shape: &[Complex64]) -> (f64, f64, f64) {
    shape.iter().fold((0.0, 0.0, 0.0), |(xx, yy, xy), c| {
        (xx + c.re * c.re, yy + c.im * c.im, xy + c.re * c.im)
    })
}

/// Modal phase collinearity of a complex shape: ((λ₁ − λ₂)/(λ₁ + λ₂))² of the 2 × 2 matrix of
/// its real and imaginary parts' products.
pub fn mpc(shape: &[Complex64]) -> f64 {
    let (sxx, syy, sxy) = scatter(shape);
    let tr = sxx + syy;
    if tr == 0.0 {
        return 0.0;
    }
    let disc = ((sxx - syy).powi(2) + 4.0 * sxy * sxy).sqrt();
    (disc / tr).powi(2)
}

/// Mean phase deviation of a complex shape, degrees: the magnitude-weighted mean angle between
/// its components and the straight line through the origin that fits them best in the complex
/// plane (the principal axis of the 2 × 2 matrix of [`mpc`]; Reynders, Houbrechts and De
/// Roeck, "Fully automated (operational) modal analysis", MSSP 29, 2012). 0 for a real
/// (normal) mode, up to 45° for scattered phases.
pub fn mpd_deg(shape: &[Complex64]) -> f64 {
    let (sxx, syy, sxy) = scatter(shape);
    // The principal axis's angle.
    let theta = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let axis = Complex64::from_polar(1.0, theta);
    let (mut weighted, mut total) = (0.0, 0.0);
    for c in shape {
        let m = c.norm();
        if m == 0.0 {
            continue;
        }
        // The angle to the line (either direction along it), in [0, π/2].
        let along = ((c * axis.conj()).re / m).abs().min(1.0);
        weighted += m * along.acos();
        total += m;
    }
    if total == 0.0 {
        return 0.0;
    }
    (weighted / total).to_degrees()
}

/// The modal assurance criterion of two shapes: |φᴴψ|² / (φᴴφ ψᴴψ).
pub fn mac(phi: &[Complex64], psi: &[Complex64]) -> f64 {
    let dot: Complex64 = phi.iter().zip(psi).map(|(a, b)| a.conj() * b).sum();
    let na: f64 = phi.iter().map(|a| a.norm_sqr()).sum();
    let nb: f64 = psi.iter().map(|b| b.norm_sqr()).sum();
    dot.norm_sqr() / (na * nb)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two equal components 30° apart: the best line bisects them, each 15° off it.
    #[test]
    fn the_mean_phase_deviation_of_two_components_30_degrees_apart_is_15() {
        let s = [
            Complex64::from_polar(1.0, 0.0),
            Complex64::from_polar(1.0, 30f64.to_radians()),
        ];
        assert!((mpd_deg(&s) - 15.0).abs() < 1e-12, "{}", mpd_deg(&s));
        // A real shape of mixed signs (a normal mode) has none, at any global phase.
        let c = Complex64::from_polar(2.0, 1.1);
        let real = [c * 1.0, c * -0.4, c * 0.7];
        assert!(mpd_deg(&real) < 1e-9);
        assert!((mpc(&real) - 1.0).abs() < 1e-12);
    }
}
