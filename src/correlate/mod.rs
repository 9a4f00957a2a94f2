//! Test–model correlation: the modal assurance criterion between measured (complex) and model
//! (real) shapes at the measuring points, the AutoMAC of a measured set, the cross-MAC of two
//! tests, and pairing measured with model modes by shape. Between the model and the signal's
//! results: it knows shapes as numbers at points, neither rotors nor recordings.

pub mod mac;
pub mod pairing;
pub mod placement;

pub use mac::{auto_mac, close_pairs, cross_mac, mac_matrix, mac_real};
pub use pairing::{pair_by_mac, MacPair, DEFAULT_MAC_THRESHOLD};
pub use placement::{
    evaluate_points, model_shapes_at, place_points, standard_errors, Placement,
    MIN_SPACING_FRACTION,
};
