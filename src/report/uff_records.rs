//! The records of the UFF datasets rotormodal writes, field for field as the UFF
//! specification (SDRC/University of Cincinnati) lays them out and pyuff writes them:
//! 164 units, 15 nodes, 58 / 58b functions at nodal DOF, 55 data at nodes.

use super::uff::{UffEncoding, UffFrf, UffPoint};
use crate::modal::FrfKind;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::io::Write as _;

/// One dataset 58's content.
pub(super) struct FrfRecord<'a> {
    pub label: String,
    pub note: String,
    pub mapping: String,
    pub info: &'a UffFrf,
    pub kind: Option<FrfKind>,
    pub f0: f64,
    pub df: f64,
    pub values: &'a [Complex64],
}

/// One dataset 55's content.
pub(super) struct ModeRecord {
    pub number: usize,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    pub mpc: f64,
    pub nodes: Vec<i64>,
    pub values: Vec<Complex64>,
    /// Real values, 1/√kg (normal mode of modal mass 1), rather than a complex unit shape.
    pub mass_normalised: bool,
}

// `write!` into a Vec<u8> cannot fail: the results are dropped.

/// Dataset 164: SI units (m, N, K; factors 1), as Testlab writes for an SI project.
pub(super) fn units_dataset(out: &mut Vec<u8>) {
    let _ = write!(out, "    -1\n   164\n");
    let _ = writeln!(out, "{:>10}{:<20}{:>10}", 1, "SI - mks (m N K)", 1);
    let _ = writeln!(
        out,
        "{:>25}{:>25}{:>25}\n{:>25}",
        "1.0000000000000000D+00",
        "1.0000000000000000D+00",
        "1.0000000000000000D+00",
        "2.7315000000000000D+02"
    );
    let _ = writeln!(out, "    -1");
}

/// Dataset 15: each point's node at (x along the shaft, 0, 0), m, in the global system.
pub(super) fn geometry_dataset(out: &mut Vec<u8>, points: &[UffPoint]) {
    let _ = write!(out, "    -1\n    15\n");
    for p in points {
        let _ = writeln!(
            out,
            "{:>10}{:>10}{:>10}{:>10}{:>13.5E}{:>13.5E}{:>13.5E}",
            p.node.number, 0, 0, 0, p.x_m, 0.0, 0.0
        );
    }
    let _ = writeln!(out, "    -1");
}

/// Record 8–11's specific data type and length/force exponents of an FRF's numerator: 12
/// acceleration, 11 velocity, 8 displacement (length exponent 1) in SI; 0 (unknown)
/// otherwise, its unit named in the label.
fn numerator(kind: Option<FrfKind>) -> (i32, i32) {
    match kind {
        Some(FrfKind::Accelerance) => (12, 1),
        Some(FrfKind::Mobility) => (11, 1),
        Some(FrfKind::Receptance) => (8, 1),
        None => (0, 0),
    }
}

fn field(s: &str, width: usize) -> String {
    let s = if s.trim().is_empty() {
        "NONE"
    } else {
        s.trim()
    };
    s.chars().take(width).collect()
}

/// Dataset 58 (or 58b) of one FRF on the even lines from `f0` by `df`.
pub(super) fn frf_dataset(out: &mut Vec<u8>, r: &FrfRecord, encoding: UffEncoding) {
    let bytes = r.values.len() * 16;
    match encoding {
        UffEncoding::Ascii => {
            let _ = writeln!(out, "    -1\n    58");
        }
        // Byte order 1 (little endian), floating point format 2 (IEEE 754), 11 ASCII lines
        // of header, the number of bytes of data.
        UffEncoding::Binary => {
            let _ = writeln!(
                out,
                "    -1\n    58b{:>6}{:>6}{:>12}{:>12}{:>6}{:>6}{:>12}{:>12}",
                1, 2, 11, bytes, 0, 0, 0, 0
            );
        }
    }
    for id in [&r.label, &r.note, "NONE", &r.mapping, "NONE"] {
        let _ = writeln!(out, "{:<80}", field(id, 80));
    }
    let i = r.info;
    let _ = writeln!(
        out,
        "{:>5}{:>10}{:>5}{:>10} {:<10}{:>10}{:>4} {:<10}{:>10}{:>4}",
        4,
        1,
        0,
        0,
        field(&i.response.name, 10),
        i.response.number,
        3,
        field(&i.reference.name, 10),
        i.reference.number,
        3
    );
    let _ = writeln!(
        out,
        "{:>10}{:>10}{:>10}{:>13.5E}{:>13.5E}{:>13.5E}",
        6,
        r.values.len(),
        1,
        r.f0,
        r.df,
        0.0
    );
    let (num_type, num_len) = numerator(r.kind);
    let force_exp = i32::from(i.force_unit.trim() == "N");
    for (kind, len, force, axis, unit) in [
        (18, 0, 0, "Frequency", "Hz"),
        (num_type, num_len, 0, "Response", i.response_unit.as_str()),
        (13, 0, force_exp, "Force", i.force_unit.as_str()),
        (0, 0, 0, "NONE", "NONE"),
    ] {
        let _ = writeln!(
            out,
            "{kind:>10}{len:>5}{force:>5}{:>5} {:<20} {:<20}",
            0,
            field(axis, 20),
            field(unit, 20)
        );
    }
    match encoding {
        UffEncoding::Ascii => {
            for pair in r.values.chunks(2) {
                for v in pair {
                    let _ = write!(out, "{:>20.11E}{:>20.11E}", v.re, v.im);
                }
                out.push(b'\n');
            }
        }
        UffEncoding::Binary => {
            for v in r.values {
                out.extend_from_slice(&v.re.to_le_bytes());
                out.extend_from_slice(&v.im.to_le_bytes());
            }
            out.push(b'\n');
        }
    }
    let _ = writeln!(out, "    -1");
}

/// Dataset 55 of one mode: structural model, displacement, three translations per node (the
/// measured direction z, as in the datasets 58).
pub(super) fn mode_dataset(out: &mut Vec<u8>, m: &ModeRecord) {
    let _ = writeln!(
        out,
        "    -1\n    55\n{:<80}\n{:<80}\n{:<80}\nNONE\nNONE",
        format!("rotormodal mode {} {:.6} Hz", m.number, m.frequency_hz),
        format!("damping ratio {:.6e}, MPC {:.4}", m.damping_ratio, m.mpc),
        if m.mass_normalised {
            "mass-normalised shape, 1/sqrt(kg)"
        } else {
            "unit shape (largest component 1)"
        }
    );
    if m.mass_normalised {
        // Normal mode (2), real (2): frequency, modal mass 1 kg, viscous damping ratio, 0.
        let _ = writeln!(
            out,
            "{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}",
            1, 2, 2, 8, 2, 3
        );
        let _ = writeln!(out, "{:>10}{:>10}{:>10}{:>10}", 2, 4, 1, m.number);
        let _ = writeln!(
            out,
            "{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}",
            m.frequency_hz, 1.0, m.damping_ratio, 0.0
        );
        for (n, v) in m.nodes.iter().zip(&m.values) {
            let _ = writeln!(out, "{n:>10}\n{:>13.5E}{:>13.5E}{:>13.5E}", 0.0, 0.0, v.re);
        }
    } else {
        let w = 2.0 * PI * m.frequency_hz;
        let z = m.damping_ratio;
        let (re, im) = (-z * w, w * (1.0 - z * z).max(0.0).sqrt());
        // Complex eigenvalue (3), complex single precision (5).
        let _ = writeln!(
            out,
            "{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}",
            1, 3, 2, 8, 5, 3
        );
        let _ = writeln!(out, "{:>10}{:>10}{:>10}{:>10}", 2, 6, 1, m.number);
        let _ = writeln!(
            out,
            "{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}",
            re, im, 0.0, 0.0, 0.0, 0.0
        );
        for (n, c) in m.nodes.iter().zip(&m.values) {
            let _ = writeln!(
                out,
                "{n:>10}\n{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}{:>13.5E}",
                0.0, 0.0, 0.0, 0.0, c.re, c.im
            );
        }
    }
    let _ = writeln!(out, "    -1");
}
