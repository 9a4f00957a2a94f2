//! rotormodal: experimental modal testing of rotors.
//!
//! * [`model`]: the exact (mesh-free) multi-stepped Timoshenko rotor model of the paper
//!   (`../shared/seeds`, sections 3-4 and the appendix): rotor files, the coefficient matrix
//!   Q(ω), the indicators h(ω) = 1/cond Q and q(ω) = det Q, natural frequencies and mode shapes.
//! * [`report`]: tables and SVG plots of the results.
//!
//! `model` knows nothing of reports or of the command line; the binary (`src/main.rs`,
//! `src/cli/`) only parses arguments, calls the library and prints.

// `!(x > 0.0)` and its kin reject NaN on purpose: `x <= 0.0` would let it through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![forbid(unsafe_code)]

pub mod campaign;
pub mod freqlist;
pub mod identify;
pub mod model;
pub mod report;
pub(crate) mod rng;
pub mod signal;
pub mod synth;
