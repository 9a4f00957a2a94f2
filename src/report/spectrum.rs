//! The spectra of one recording as CSV: frequency, autospectra and, with a force, H1 (real,
//! imaginary, magnitude, phase), |H2| and coherence per response; or measured FRFs as read.

use crate::signal::analysis::ChainData;

/// The CSV `spectrum` writes.
pub fn csv(data: &ChainData) -> String {
    let mut csv = String::new();
    match data {
        ChainData::Spectra(s) => {
            let mut head = vec!["frequency_hz".to_string()];
            if s.force_power.is_some() {
                head.push("force_autospectrum".into());
            }
            for c in &s.responses {
                head.push(format!("{}_autospectrum", c.name));
                if c.h1.is_some() {
                    for k in [
                        "h1_re",
                        "h1_im",
                        "h1_abs",
                        "h1_phase_rad",
                        "h2_abs",
                        "coherence",
                    ] {
                        head.push(format!("{}_{k}", c.name));
                    }
                }
            }
            csv.push_str(&head.join(","));
            csv.push('\n');
            for i in 0..s.frequencies_hz.len() {
                let mut row = vec![format!("{}", s.frequencies_hz[i])];
                if let Some(f) = &s.force_power {
                    row.push(format!("{:e}", f[i]));
                }
                for c in &s.responses {
                    row.push(format!("{:e}", c.power[i]));
                    if let (Some(h1), Some(h2), Some(g)) = (&c.h1, &c.h2, &c.coherence) {
                        row.extend([
                            format!("{:e}", h1[i].re),
                            format!("{:e}", h1[i].im),
                            format!("{:e}", h1[i].norm()),
                            format!("{:.6}", h1[i].arg()),
                            format!("{:e}", h2[i].norm()),
                            format!("{:.6}", g[i]),
                        ]);
                    }
                }
                csv.push_str(&row.join(","));
                csv.push('\n');
            }
        }
        ChainData::Frf(frfs) => {
            csv.push_str("frf,frequency_hz,re,im,abs,phase_rad\n");
            for f in frfs {
                for (x, v) in f.frequencies_hz.iter().zip(&f.values) {
                    csv.push_str(&format!(
                        "{},{},{:e},{:e},{:e},{:.6}\n",
                        f.name,
                        x,
                        v.re,
                        v.im,
                        v.norm(),
                        v.arg()
                    ));
                }
            }
        }
    }
    csv
}
