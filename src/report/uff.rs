//! The test's FRFs and the estimated modes as a Universal File (ASCII), so that other modal
//! tools open them: one dataset 58 per FRF (function type 4, complex double ordinates on even
//! frequency lines, numerator acceleration or the response's unit, denominator force) and one
//! dataset 55 per mode (complex eigenvalue analysis, three complex translations per node, the
//! measured one in z; as pyuff and other tools read them).
//!
//! The measured points are numbered 1, 2, … in the FRFs' order: dataset 58 number k has
//! response node k and names its recording and channel in its first ID line; component k of
//! every mode shape is node k's z. [`read_uff_modes`](crate::signal::io::read_uff_modes) reads the
//! datasets 55 back.

use crate::modal::{ModalEstimate, TestFrfs};
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The UFF text: datasets 58 for `test`'s FRFs, then datasets 55 for `estimate`'s modes.
pub fn uff_text(test: &TestFrfs, estimate: &ModalEstimate) -> String {
    let mut out = String::new();
    let (f0, df) = match test.frequencies_hz.as_slice() {
        [a, b, ..] => (*a, b - a),
        [a] => (*a, 0.0),
        [] => (0.0, 0.0),
    };
    for (k, (h, (rec, ch))) in test.frfs.iter().zip(&test.labels).enumerate() {
        frf_dataset(&mut out, test, k + 1, h, &format!("{rec} {ch}"), f0, df);
    }
    for (r, m) in estimate.modes.iter().enumerate() {
        mode_dataset(&mut out, r + 1, m);
    }
    out
}

/// Writes [`uff_text`] to `path`.
///
/// # Errors
/// [`ReportError::Io`](super::campaign::ReportError::Io) when the file cannot be written.
pub fn write_uff(
    path: &std::path::Path,
    test: &TestFrfs,
    estimate: &ModalEstimate,
) -> Result<(), super::campaign::ReportError> {
    std::fs::write(path, uff_text(test, estimate)).map_err(|e| super::campaign::ReportError::Io {
        action: "write",
        path: path.display().to_string(),
        source: e,
    })
}

/// Dataset 58 of FRF `h` (point `node`, named `label`) on the even lines from `f0` by `df`.
fn frf_dataset(
    out: &mut String,
    test: &TestFrfs,
    node: usize,
    h: &[num_complex::Complex64],
    label: &str,
    f0: f64,
    df: f64,
) {
    // `write!` into a String cannot fail.
    // The exponential window's decay is in the FRFs (the modes of the datasets 55 have
    // it removed); ID line 2 says how much.
    let _ = write!(
        out,
        "    -1\n    58\n{label}\nrotormodal {}; the response window adds {:.6e} 1/s to every pole\nNONE\nNONE\nNONE\n",
        if test.response_only {
            "free-decay spectrum (response-only)"
        } else {
            "FRF H1"
        },
        test.added_decay_rate
    );
    let _ = writeln!(
        out,
        "{:>5}{:>10}{:>5}{:>10} {:<10}{:>10}{:>4} {:<10}{:>10}{:>4}",
        4, node, 1, 0, "point", node, 3, "hammer", 0, 3
    );
    let _ = writeln!(
        out,
        "{:>10}{:>10}{:>10}{:>13.5E}{:>13.5E}{:>13.5E}",
        6,
        h.len(),
        1,
        f0,
        df,
        0.0
    );
    // Records 8 to 11: abscissa (18 frequency), numerator (12 acceleration), denominator (13
    // excitation force), z axis (none).
    for (kind, axis, unit) in [
        (18, "Frequency", "Hz"),
        (12, "Response", "response unit"),
        (13, "Force", "N"),
        (0, "NONE", "NONE"),
    ] {
        let _ = writeln!(
            out,
            "{kind:>10}{:>5}{:>5}{:>5} {axis:<20} {unit:<20}",
            0, 0, 0
        );
    }
    for pair in h.chunks(2) {
        for v in pair {
            let _ = write!(out, "{:>20.11E}{:>20.11E}", v.re, v.im);
        }
        out.push('\n');
    }
    out.push_str("    -1\n");
}

/// Dataset 55 of mode `number`: its eigenvalue and its shape, node k's z from component k.
fn mode_dataset(out: &mut String, number: usize, m: &crate::modal::EstimatedMode) {
    let w = 2.0 * PI * m.frequency_hz;
    let (re, im) = (
        -m.damping_ratio * w,
        w * (1.0 - m.damping_ratio.powi(2)).sqrt(),
    );
    let _ = writeln!(
        out,
        "    -1\n    55\nrotormodal mode {} {:.6} Hz\ndamping ratio {:.6e}, MPC {:.4}\nNONE\nNONE\nNONE",
        number,
        m.frequency_hz,
        m.damping_ratio,
        m.mpc
    );
    // Structural model, complex eigenvalue analysis, three translations per node (the
    // measured direction is z, direction 3 of the datasets 58: what other tools read),
    // displacement, complex single precision.
    let _ = writeln!(
        out,
        "{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}",
        1, 3, 2, 8, 5, 3
    );
    let _ = writeln!(out, "{:>10}{:>10}{:>10}{:>10}", 2, 6, 1, number);
    let _ = writeln!(
        out,
        "{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}",
        re, im, 0.0, 0.0, 0.0, 0.0
    );
    for (k, c) in m.shape.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>10}\n{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}",
            k + 1,
            0.0,
            0.0,
            0.0,
            0.0,
            c.re,
            c.im
        );
    }
    out.push_str("    -1\n");
}
