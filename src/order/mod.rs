//! Order tracking of run-up and coast-down recordings: the shaft's speed profile from a
//! tachometer or keyphasor channel, computed order tracking (resampling at constant shaft-angle
//! increments), the 1× (and other orders') amplitude and phase against speed, critical speeds
//! from the 1× Bode data with API 684's amplification factor and separation margin, and forward
//! and backward whirl from an X/Y probe pair.
//!
//! This room sits beside [`crate::signal`] and knows no rotor: what a measured critical speed
//! is compared with is the caller's business.

mod analysis;
mod critical;
mod edge_fit;
mod error;
mod half_power;
mod leakage;
mod margin;
mod phase_turn;
mod profile;
mod quantity;
mod rpm_signal;
mod tach;
mod track;
mod whirl;

pub use analysis::{analyze_runup, ChannelRunup, RunupAnalysis, RunupOptions};
pub use critical::{critical_speeds, CriticalOptions, MeasuredCritical};
pub use edge_fit::EdgeFit;
pub use error::OrderError;
pub use half_power::grid_half_power_af;
pub use margin::{required_margin_pct, separation_margin_pct};
pub use profile::{PulseRepairs, SpeedProfile};
pub use quantity::Quantity;
pub use rpm_signal::RpmNoise;
pub use tach::{speed_profile, TachKind, TachOptions};
pub use track::{track_orders, OrderMap, OrderPoint, OrderTrack, Resolution, TrackOptions};
pub use whirl::{whirl_track, Direction, WhirlPoint, WhirlSummary};

/// Shaft speed conversions: rpm per (rev/s).
pub const RPM_PER_HZ: f64 = 60.0;
