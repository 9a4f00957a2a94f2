//! Modal parameter estimation from FRFs: poles over a sweep of model orders (LSCF), their
//! stabilization and automatic selection, residues and mode shapes at the measured points
//! (LSFD). Beside `signal/`, which gives the FRFs; it knows nothing of rotors or reports.
//!
//! `peaks --method lscf` runs it on the FRFs of all recordings; it is not yet the default nor
//! in `run` (issue 16 continues).

pub mod lscf;
pub mod lsfd;
pub mod stabilization;
pub mod test_frfs;

pub use lscf::{Lscf, LscfError, Pole};
pub use lsfd::{mac, mpc, residues, ModeShapeEstimate};
pub use stabilization::{
    select, stabilization, SelectedMode, Stability, StabilityOptions, StablePole,
};
pub use test_frfs::{analyze_test, EstimatedMode, ModalEstimate, ShapeComponent, TestFrfs};
