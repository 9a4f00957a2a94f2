//! Modal parameter estimation from FRFs: poles over a sweep of model orders (LSCF), their
//! stabilization and automatic selection, residues and mode shapes at the measured points
//! (LSFD). Beside `signal/`, which gives the FRFs; it knows nothing of rotors or reports.
//!
//! Not yet wired into `peaks` and `run` (issue 16 continues): the estimator and its tests.

pub mod lscf;
pub mod lsfd;
pub mod stabilization;

pub use lscf::{Lscf, LscfError, Pole};
pub use lsfd::{mac, mpc, residues, ModeShapeEstimate};
pub use stabilization::{
    select, stabilization, SelectedMode, Stability, StabilityOptions, StablePole,
};
