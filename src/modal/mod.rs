//! Modal parameter estimation from FRFs: poles over a sweep of model orders (LSCF), their
//! stabilization and automatic selection, residues and mode shapes at the measured points
//! (LSFD). Beside `signal/`, which gives the FRFs; it knows nothing of rotors or reports.
//!
//! A test's FRFs ([`TestFrfs`]) → sub-band LSCF sweeps (sub-bands) → stabilization and
//! clustering ([`mod@stabilization`]) → maximum-likelihood refinement ([`mod@refine`]) → LSFD residues
//! and shapes ([`lsfd`]) → screening ([`screen`]) → a second sweep over the misfit
//! ([`estimate`]). `peaks` runs it (its default method) on the FRFs of all recordings.

mod bands;
pub mod estimate;
pub mod excitation_screen;
pub mod frf_matrix;
mod leave_one_out;
pub mod lscf;
pub mod lsfd;
mod merge;
mod quiet;
pub mod refine;
mod refine_local;
pub mod refit;
pub mod scaling;
pub mod screen;
pub mod set_aside;
pub mod split;
pub mod stabilization;
pub mod stationary_lines;
pub mod suspension;
pub mod test_frfs;

pub use estimate::{
    estimate_files, estimate_files_with_progress, EstimatedMode, FrfFit, ModalEstimate,
    ShapeComponent,
};
pub use frf_matrix::FrfMatrix;
pub use lscf::{Lscf, LscfError, Pole};
pub use lsfd::{mac, mpc, mpd_deg, residues, ModeShapeEstimate};
pub use refine::{refine, Refined};
pub use scaling::{mass_normalised, FrfKind};
pub use set_aside::{set_aside, SetAside};
pub use stabilization::{
    select, stabilization, SelectedMode, Stability, StabilityOptions, StablePole,
};
pub use test_frfs::{analyze_inputs, analyze_test, common_record, TestFrfs};
