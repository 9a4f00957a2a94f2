//! What the LSFD fit ([`fit`]) loses when one of its poles is dropped, for every pole from one
//! QR factorisation of the fit with all of them (the evidence screen's leave-one-out,
//! [`evidence`](super::screen)).
//!
//! With the design A = QR (2 × lines rows, p columns), the fit with every pole leaves
//! e = P⊥b of an FRF b, and the fit without pole r (its two columns S dropped, A₋) leaves
//! e₋ = P⊥₋b. Both are projections, and span(A₋) = Q span(R₋) with R₋ the columns of R but
//! S, so e₋ − e = (P − P₋) b = Q (I − Q₋Q₋ᵀ) Qᵀb, Q₋ the orthonormal basis of R₋'s columns
//! (Björck, *Numerical Methods for Least Squares Problems*, 1996, §3.2 on deleting columns).
//! Per pole that is a QR of a p × (p − 2) matrix and a product with Q per FRF, where a refit
//! costs an SVD of the whole 2 × lines × (p − 2) design. Where R is too near singular for
//! its columns' span to be trusted (a diagonal entry below 10⁻¹⁰ of the largest, the
//! refinement's test for poles that have met), each pole is dropped by a refit.

use super::lscf::{LscfError, Pole};
use super::lsfd::{band_lines, design, fit, stacked};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Q and R of a design and Qᵀb of each FRF.
type Factors = (DMatrix<f64>, DMatrix<f64>, Vec<DVector<f64>>);

/// The fit with every pole, factorised once, from which each pole is dropped.
pub(crate) struct LeaveOneOut<'a> {
    frequencies_hz: &'a [f64],
    frfs: &'a [&'a [Complex64]],
    poles: &'a [Pole],
    band_hz: (f64, f64),
    /// The lines of the band.
    lines: Vec<usize>,
    /// Q, R of the design and Qᵀb of each FRF; `None` where R is too near singular.
    factors: Option<Factors>,
}

impl<'a> LeaveOneOut<'a> {
    /// The LSFD fit of `poles` to `frfs` over `band_hz` (as [`fit`]), factorised.
    pub(crate) fn new(
        frequencies_hz: &'a [f64],
        frfs: &'a [&'a [Complex64]],
        poles: &'a [Pole],
        band_hz: (f64, f64),
    ) -> Self {
        let lines = band_lines(frequencies_hz, band_hz.0, band_hz.1);
        let (a, _) = design(frequencies_hz, &lines, poles);
        let factors = (a.nrows() >= a.ncols() && a.ncols() > 0)
            .then(|| {
                super::refine::cholesky_qr2(&a).unwrap_or_else(|| {
                    let qr = a.qr();
                    (qr.q(), qr.r())
                })
            })
            .and_then(|(q, r)| {
                let diag: Vec<f64> = (0..r.ncols()).map(|i| r[(i, i)].abs()).collect();
                let big = diag.iter().copied().fold(0.0, f64::max);
                if diag.iter().any(|d| !(*d > 1e-10 * big)) {
                    return None;
                }
                let y = frfs.iter().map(|h| q.tr_mul(&stacked(h, &lines))).collect();
                Some((q, r, y))
            });
        LeaveOneOut {
            frequencies_hz,
            frfs,
            poles,
            band_hz,
            lines,
            factors,
        }
    }

    /// The lines of the band, in order: the positions of [`change`](Self::change)'s values.
    pub(crate) fn lines(&self) -> &[usize] {
        &self.lines
    }

    /// How each FRF's misfit changes at the band's lines when pole `r` is dropped: the misfit
    /// of the fit without it less `misfit` (the fit with every pole, as [`fit`] leaves it).
    ///
    /// # Errors
    /// As [`fit`], where the pole is dropped by a refit.
    pub(crate) fn change(
        &self,
        r: usize,
        misfit: &[Vec<Complex64>],
    ) -> Result<Vec<Vec<Complex64>>, LscfError> {
        let Some((q, rr, y)) = &self.factors else {
            let others: Vec<Pole> = (0..self.poles.len())
                .filter(|&k| k != r)
                .map(|k| self.poles[k])
                .collect();
            let (lo, hi) = self.band_hz;
            let (_, without) = fit(self.frequencies_hz, self.frfs, &others, lo, hi)?;
            return Ok(without
                .iter()
                .zip(misfit)
                .map(|(w, m)| self.lines.iter().map(|&k| w[k] - m[k]).collect())
                .collect());
        };
        let keep: Vec<usize> = (0..rr.ncols())
            .filter(|&c| c != 2 * r && c != 2 * r + 1)
            .collect();
        let q_minus = rr.select_columns(keep.iter()).qr().q();
        let n = self.lines.len();
        Ok(y.iter()
            .map(|y| {
                let d = q * (y - &q_minus * q_minus.tr_mul(y));
                (0..n).map(|i| Complex64::new(d[i], d[i + n])).collect()
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The downdate gives what a refit without the pole leaves, to rounding, on three poles
    /// (two of them 2 % apart) in a noisy FRF pair.
    #[test]
    fn dropping_a_pole_by_the_downdate_leaves_what_a_refit_leaves() {
        let poles = [
            Pole {
                frequency_hz: 100.0,
                damping_ratio: 0.01,
            },
            Pole {
                frequency_hz: 102.0,
                damping_ratio: 0.02,
            },
            Pole {
                frequency_hz: 300.0,
                damping_ratio: 0.005,
            },
        ];
        let f: Vec<f64> = (0..2000).map(|k| 0.25 * k as f64).collect();
        let frf = |gain: f64, phase: f64| -> Vec<Complex64> {
            f.iter()
                .enumerate()
                .map(|(k, fk)| {
                    let s = Complex64::new(0.0, 2.0 * PI * fk);
                    let h: Complex64 = poles
                        .iter()
                        .enumerate()
                        .map(|(r, p)| {
                            let l = p.lambda();
                            let res = Complex64::from_polar(gain * (r + 1) as f64, phase);
                            res / (s - l) + res.conj() / (s - l.conj())
                        })
                        .sum();
                    // Deterministic "noise": a fixed pseudo-random sequence.
                    let e = ((k * 7919) % 1000) as f64 / 1000.0 - 0.5;
                    h + Complex64::new(1e-3 * e, -1e-3 * e)
                })
                .collect()
        };
        let (h1, h2) = (frf(1.0, 0.3), frf(-0.5, -0.2));
        let frfs: Vec<&[Complex64]> = vec![&h1, &h2];
        let band = (50.0, 400.0);
        let (_, misfit) = fit(&f, &frfs, &poles, band.0, band.1).unwrap();
        let loo = LeaveOneOut::new(&f, &frfs, &poles, band);
        assert!(loo.factors.is_some());
        for r in 0..poles.len() {
            let fast = loo.change(r, &misfit).unwrap();
            let others: Vec<Pole> = (0..3).filter(|&k| k != r).map(|k| poles[k]).collect();
            let (_, without) = fit(&f, &frfs, &others, band.0, band.1).unwrap();
            for j in 0..2 {
                let size: f64 = fast[j].iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
                let diff: f64 = loo
                    .lines()
                    .iter()
                    .zip(&fast[j])
                    .map(|(&k, d)| (without[j][k] - misfit[j][k] - d).norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                assert!(diff <= 1e-8 * size, "pole {r}, FRF {j}: {diff} vs {size}");
            }
        }
    }
}
