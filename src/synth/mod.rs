//! Hammer-test recordings made by modal superposition: known modes in, force and acceleration
//! out, with the imperfections of a real test (noise, quantisation, double hits, clipping) on
//! request. The signal chain is tested against these; `synth` (the command) feeds them with a
//! rotor model's modes.

mod hammer;
mod model;
mod runup;
mod write;

pub use hammer::{simulate, HammerTest, ModalTerm, Simulated};
pub use model::modal_terms;
pub use runup::{model_runup, simulate_runup, Measure, ModelRunup, Runup, RunupSignals};
pub use write::{write_channels, write_csv, write_recording, OutputFormat};
