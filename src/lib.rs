//! rotormodal: experimental modal testing of rotors, from the hammer test to a verified
//! model, after *Dynamic Modeling and Experimental Verification on the Rotor-Armature Structure
//! of a Steam Turbine-Generator Unit* (the paper).
//!
//! * [`model`]: the rotor (rotor files, the validated [`model::Rotor`]) and its computations:
//!   the exact (mesh-free) multi-stepped Timoshenko solver with the paper's indicators
//!   h(ω) = 1/cond Q and q(ω) = det Q, mode shapes, sensitivities, the finite-element
//!   cross-check, whirl at speed and Campbell diagrams.
//! * [`signal`]: hammer-test recordings (CSV/TSV, WAV, LabVIEW LVM, UFF 58, .npy), hits,
//!   windows, FRFs and peaks.
//! * [`order`]: run-up and coast-down recordings: speed profile from the tachometer, computed
//!   order tracking, critical speeds (API 684 amplification factor), forward/backward whirl.
//! * [`identify`]: unknown rotor numbers from measured frequencies (the paper's section 5),
//!   with uncertainty.
//! * [`synth`]: hammer-test recordings made from a rotor model (modal superposition).
//! * [`campaign`]: a whole test campaign file: recordings → measured modes → identification.
//! * [`report`]: tables, SVG figures and the report folder.
//! * [`freqlist`]: lists of frequencies in text or JSON.
//! * [`progress`]: what long computations report while they run (steps, starts done).
//! * [`error`]: whose fault an error is (input or internal), for every error type.
//! * [`setting`]: the names of the settings that messages ask for, shared by every front end.
//!
//! `model` and `signal` know nothing of each other, of reports or of the command line; the
//! arrows run from the command line and the campaign down. The binary (`src/main.rs`,
//! `src/cli/`) only parses arguments, calls the library and prints.
//!
//! A rotor file to its natural frequencies:
//!
//! ```
//! use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
//! let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/exciter.toml");
//! let rotor = Rotor::from_file(&path, &[]).unwrap();
//! let modes = ExactSolver::new(&rotor)
//!     .natural_frequencies(SearchLimit::Count { count: 5, fmax_hz: None })
//!     .unwrap();
//! // The paper's Table 6 model column: 111.68, 168.50, 216.36, 387.32, 601.49 Hz.
//! assert!((modes.frequencies_hz[0] - 111.68).abs() < 0.01);
//! assert_eq!(modes.rigid_body_modes, 2);
//! ```
//!
//! A hammer recording to its peaks:
//!
//! ```
//! use rotormodal::signal::analysis::{analyze_file, ChainOptions};
//! use rotormodal::signal::spectrum::Analyzer;
//! use rotormodal::signal::io::ReadOptions;
//! let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("recordings/exciter/hit-C.wav");
//! let mut chain = ChainOptions::default();
//! chain.peaks.fmax_hz = Some(1000.0);
//! let r = analyze_file(&path, &ReadOptions::default(), &chain, &mut Analyzer::new()).unwrap();
//! let f: Vec<f64> = r.channels[0].peaks.iter().map(|p| p.frequency_hz).collect();
//! // The paper's Table 2 first mode, 103.1 Hz.
//! assert!((f[0] - 103.1).abs() < 0.05, "{f:?}");
//! ```

// `!(x > 0.0)` and its kin reject NaN on purpose: `x <= 0.0` would let it through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// The build stamp: the crate's version and a hash of the source it was compiled from
/// (`0.1.0+src.3f9a1b2c4d5e`, made by `build.rs` over `src/`, `Cargo.toml`, `Cargo.lock`).
/// Two builds of the same version give the same numbers only if their stamps are equal; the
/// binary prints it with `--version`, the Python package as `rotormodal.build`.
pub const BUILD: &str = env!("ROTORMODAL_BUILD");

/// The git commit the build was made from (`+changes` when its sources differ from the
/// commit; `unknown` outside a git checkout): where to find the source of [`BUILD`].
pub const BUILD_COMMIT: &str = env!("ROTORMODAL_BUILD_COMMIT");

/// What `rotormodal --version` prints after the program's name, and `rotormodal.build` is:
/// the [`BUILD`] stamp and the [`BUILD_COMMIT`].
pub const BUILD_LINE: &str = concat!(
    env!("ROTORMODAL_BUILD"),
    " (git ",
    env!("ROTORMODAL_BUILD_COMMIT"),
    ")"
);

pub mod campaign;
pub mod correlate;
pub mod diagnose;
pub mod error;
pub mod freqlist;
pub mod identify;
pub mod modal;
pub mod model;
pub mod order;
pub mod progress;
pub mod report;
pub(crate) mod rng;
pub mod setting;
pub mod signal;
pub mod synth;
