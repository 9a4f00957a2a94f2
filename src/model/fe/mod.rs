//! The finite-element cross-check: 2-node Timoshenko beam elements with the exact static
//! (interdependent) interpolation of Friedman & Kosmatka (1993), consistent translational and
//! rotary mass, point springs and masses at nodes, and the sleeves' distributed contact springs
//! as consistent coupling matrices between coincident shaft and sleeve elements, and at speed the
//! consistent gyroscopic matrix (`whirl`). It shares no code with the exact solver beyond the
//! validated rotor description (and, at speed, its structural count of rigid motions and the
//! 1-D root polisher).

mod banded;
mod campbell_check;
mod element;
mod estimate;
mod mesh;
mod solve;
mod whirl;

pub use campbell_check::{check_campbell, CampbellCheck};
pub use estimate::FeEstimate;
pub use mesh::{FeMesh, FeOptions};
pub use solve::{fe_natural_frequencies, FeResult};
pub use whirl::{FeWhirl, FeWhirlSolver};
