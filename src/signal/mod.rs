//! The experimental half: recordings in (CSV/TSV/text, WAV, LabVIEW LVM, UFF 58, NumPy .npy),
//! hits cut and windowed, spectra and FRFs (H1, H2, coherence) by realfft, and peaks picked with
//! sub-bin accuracy into measured natural frequencies and damping ratios.
//!
//! Knows nothing of rotor models, reports or the command line.

pub mod analysis;
pub mod background;
mod error;
pub mod hits;
pub mod io;
pub mod peaks;
mod recording;
pub mod ringing;
pub mod spectrum;
pub mod window;

pub use error::SignalError;
pub use recording::{Channel, MeasuredFrf, Recording, Role};
