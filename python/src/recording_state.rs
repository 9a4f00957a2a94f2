//! A [`Recording`] rebuilt from its pickled state, so that recordings travel to the workers
//! of multiprocessing, Dask or Ray as read.

use crate::{err, input, Recording};
use pyo3::prelude::*;
use rotormodal::signal::{Recording as RustRecording, Role};

/// A pickled [`Recording`]: source, sample rate, (name, unit, role, samples as little-endian
/// doubles, full scale) per channel, notes.
pub type RecordingState = (String, f64, Vec<ChannelState>, Vec<String>);

/// A pickled channel: name, unit, role, samples as little-endian doubles, full scale.
pub type ChannelState = (String, String, String, Vec<u8>, Option<f64>);

/// A [`Recording`] from its pickled state (`Recording.__reduce__`), checked as it is rebuilt.
#[pyfunction]
pub fn _recording(
    source: String,
    sample_rate: f64,
    channels: Vec<ChannelState>,
    notes: Vec<String>,
) -> PyResult<Recording> {
    let channels = channels
        .into_iter()
        .map(|(name, unit, role, bytes, full_scale)| {
            let role = match role.as_str() {
                "force" => Role::Force,
                "response" => Role::Response,
                "ignored" => Role::Ignored,
                other => {
                    return Err(input(format!(
                    "Recording state: expected a role force, response or ignored, found {other:?}"
                )))
                }
            };
            if bytes.len() % 8 != 0 {
                return Err(input(format!(
                    "Recording state: expected samples as 8-byte doubles, found {} bytes",
                    bytes.len()
                )));
            }
            let samples = bytes
                .chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
                .collect();
            Ok(rotormodal::signal::Channel {
                name,
                unit,
                role,
                samples,
                full_scale,
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    let rec = RustRecording {
        source,
        sample_rate_hz: sample_rate,
        channels,
        notes,
    };
    rec.validate().map_err(err)?;
    Ok(Recording { rec })
}
