//! FRFs held in memory (a matrix of outputs × inputs, as sdypy-EMA's `Model(frf, freq)` or
//! pyFRF give them) as a test for the estimator, with no file in between: the entry the Python
//! package's `estimate_modes` calls. The estimator itself is [`TestFrfs::estimate`], unchanged.

use super::estimate::ModalEstimate;
use super::lscf::LscfError;
use super::stabilization::StabilityOptions;
use super::test_frfs::TestFrfs;
use num_complex::Complex64;

/// A matrix of FRFs on one frequency axis: `frfs[o * inputs + i]` is output `o` over input
/// `i`, each labelled (output, input) as the estimate's shape components are.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfMatrix {
    /// The frequency lines, Hz, ascending, at least 0.
    pub frequencies_hz: Vec<f64>,
    /// Outputs × inputs FRFs, output-major, each as long as the axis.
    pub frfs: Vec<Vec<Complex64>>,
    /// Number of inputs (references); 1 for FRFs of one reference or of a roving hammer.
    pub inputs: usize,
    /// (output, input) name of each FRF.
    pub labels: Vec<(String, String)>,
    /// The decay rate a response window added to every pole, 1/s (0 for FRFs not windowed;
    /// [`TestFrfs::added_decay_rate`] for FRFs a recording gave).
    pub added_decay_rate: f64,
}

impl FrfMatrix {
    /// The matrix as the estimator's test: each output a row over the inputs (a
    /// poly-reference fit when there are two or more), the band's top the last line.
    ///
    /// # Errors
    /// [`LscfError::Data`] (an input error) saying what was expected and found: an axis that
    /// is empty, not ascending or not finite; FRFs of another length than the axis, with
    /// values that are not finite, or not outputs × inputs of them; labels not one per FRF; a
    /// negative or non-finite decay rate.
    pub fn into_test(self) -> Result<TestFrfs, LscfError> {
        let bad = |m: String| Err(LscfError::Data(m));
        let f = &self.frequencies_hz;
        if f.len() < 2 {
            return bad(format!(
                "frequency_hz: expected at least 2 lines, found {}",
                f.len()
            ));
        }
        if let Some(k) = (0..f.len()).find(|&k| !(f[k].is_finite() && f[k] >= 0.0)) {
            return bad(format!(
                "frequency_hz[{k}]: expected a finite frequency of at least 0 Hz, found {}",
                f[k]
            ));
        }
        if let Some(k) = (1..f.len()).find(|&k| f[k] <= f[k - 1]) {
            return bad(format!(
                "frequency_hz: expected ascending lines, found {} after {} at line {k}",
                f[k],
                f[k - 1]
            ));
        }
        if self.inputs == 0 || self.frfs.is_empty() || self.frfs.len() % self.inputs != 0 {
            return bad(format!(
                "expected outputs × inputs FRFs ({} inputs), found {}",
                self.inputs,
                self.frfs.len()
            ));
        }
        if self.labels.len() != self.frfs.len() {
            return bad(format!(
                "expected one label per FRF ({}), found {}",
                self.frfs.len(),
                self.labels.len()
            ));
        }
        for (j, h) in self.frfs.iter().enumerate() {
            if h.len() != f.len() {
                return bad(format!(
                    "FRF {j}: expected {} lines (as frequency_hz), found {}",
                    f.len(),
                    h.len()
                ));
            }
            if let Some(k) = h
                .iter()
                .position(|x| !(x.re.is_finite() && x.im.is_finite()))
            {
                return bad(format!(
                    "FRF {j}, line {k}: expected a finite value, found {}",
                    h[k]
                ));
            }
        }
        if !(self.added_decay_rate.is_finite() && self.added_decay_rate >= 0.0) {
            return bad(format!(
                "decay_rate: expected a rate of at least 0 1/s, found {}",
                self.added_decay_rate
            ));
        }
        let outputs = self.frfs.len() / self.inputs;
        let rows = (0..outputs)
            .map(|o| (0..self.inputs).map(|i| o * self.inputs + i).collect())
            .collect();
        Ok(TestFrfs {
            band_top_hz: f[f.len() - 1],
            coherence: vec![None; self.frfs.len()],
            frequencies_hz: self.frequencies_hz,
            frfs: self.frfs,
            labels: self.labels,
            added_decay_rate: self.added_decay_rate,
            response_only: false,
            rows,
        })
    }

    /// The estimator on the matrix, as `peaks` runs it on a test's FRFs
    /// ([`estimate_files`](super::estimate_files)): the modes on [fmin_hz, fmax_hz] with the
    /// default stability options, and with `count` the strongest kept.
    ///
    /// # Errors
    /// As [`FrfMatrix::into_test`] and [`TestFrfs::estimate`].
    pub fn estimate(
        self,
        fmin_hz: Option<f64>,
        fmax_hz: Option<f64>,
        count: Option<usize>,
    ) -> Result<(TestFrfs, ModalEstimate), LscfError> {
        let test = self.into_test()?;
        let mut e = test.estimate(fmin_hz, fmax_hz, &StabilityOptions::default())?;
        if let Some(n) = count {
            e.keep_strongest(n);
        }
        Ok((test, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn matrix(n: usize) -> FrfMatrix {
        FrfMatrix {
            frequencies_hz: (0..n).map(|k| k as f64).collect(),
            frfs: vec![vec![Complex64::new(1.0, 0.0); n]; 2],
            inputs: 1,
            labels: vec![("a".into(), "x".into()), ("b".into(), "x".into())],
            added_decay_rate: 0.0,
        }
    }

    #[test]
    fn a_descending_axis_is_an_input_error_that_names_the_line() {
        let mut m = matrix(8);
        m.frequencies_hz[3] = 1.0;
        let e = m.into_test().unwrap_err();
        assert!(
            e.is_input_error() && e.to_string().contains("line 3"),
            "{e}"
        );
    }

    #[test]
    fn frfs_that_are_not_outputs_times_inputs_are_refused() {
        let mut m = matrix(8);
        m.inputs = 3;
        assert!(m.into_test().unwrap_err().to_string().contains("3 inputs"));
    }

    #[test]
    fn each_output_is_a_row_over_the_inputs() {
        let mut m = matrix(8);
        m.inputs = 2;
        let t = m.into_test().unwrap();
        assert_eq!(t.rows, vec![vec![0, 1]]);
        assert_eq!(t.band_top_hz, 7.0);
    }
}
