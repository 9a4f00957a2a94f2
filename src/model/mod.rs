//! The rotor model: description (materials, sections, the validated [`Rotor`]) kept apart from
//! the computation (the exact solver, the paper's indicators, mode shapes).
//!
//! Units are SI throughout: metres, pascals, kilograms, radians per second unless a name says
//! `_hz`.

mod band;
mod boundary;
pub mod damped;
pub(crate) mod eigen;
mod error;
pub(crate) mod expm;
mod factor;
mod field;
mod material;
mod mesh;
mod rigid;
mod roots;
mod rotor;
mod search;
mod section;
mod spec;
mod transfer;
mod transfer_coupled;
mod zone;

pub mod analysis;
pub mod campbell;
mod campbell_fingerprint;
pub mod exact;
pub mod fe;
pub mod modes;
pub mod paper;
pub mod point;
mod sensitivity;
mod shape_sensitivity;
pub mod unbalance;
pub use sensitivity::RootGuess;
pub use shape_sensitivity::{Derivatives, ShapeSensitivity};

pub use analysis::{Indicator, ModeResult, ModesReport, ScanPoint};
pub use boundary::EndCondition;
pub use campbell::{
    campbell, critical_speeds, Campbell, CampbellLine, CampbellOptions, CriticalSpeed,
    RAD_S_PER_RPM,
};
pub use damped::DampedRoot;
pub use error::ModelError;
pub use exact::{ExactSolver, NaturalFrequencies, SearchLimit, Whirl, MAX_MODE_COUNT};
pub use material::Material;
pub use modes::{ModeShape, ShapePoint};
pub use paper::{Indicators, PaperMatrix};
pub use point::{
    end_tolerance_m, Carrier, RotorPoint, RotorPointSyntax, END_TOLERANCE_M, END_TOLERANCE_MAX_M,
};
pub use rotor::{Body, Contact, ContactZone, Rotor, RotorParts, Sleeve, Station};
pub use section::{BeamProperties, Section, Theory};
pub(crate) use spec::suggest;
pub use spec::{
    ContactSpec, ContactZoneSpec, EndSpec, EndWord, LengthUnit, MaterialSpec, RotorSpec,
    SectionSpec, SetValue, ShaftSpec, SleeveSpec, SpringsSpec, StationSpec, TheorySpec,
    UniformContactSpec, UnitsSpec,
};
pub use unbalance::{unbalance_response, Unbalance};
pub use zone::{Zone, ZoneBeam};
