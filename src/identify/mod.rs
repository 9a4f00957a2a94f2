//! Identification of unknown rotor parameters from measured natural frequencies (paper section
//! 5, eq. 22-24): any numbers of the rotor file, addressed by their `--set` paths, fitted in log
//! space within positive bounds by multi-start Levenberg–Marquardt, with standard errors,
//! correlations, singular values and the alternative optima other starts reached.

mod bode;
mod critical_linearity;
mod criticals;
mod criticals_af;
mod criticals_read;
mod evaluate;
mod fit;
mod lm;
mod objective;
mod options;
mod parameters;
mod probe_scatter;
mod result;
mod shapes;
mod starts;
mod unpaired;
mod warnings;
mod weight;

pub use bode::{compare_bode, BodeComparison};
pub use criticals::{
    identify_from_criticals, model_criticals, model_peak_rpm, nearest_critical, CriticalFit,
    CriticalPair, CriticalParameter, MeasuredCriticalSpeed,
};
pub use criticals_af::{half_power_af, model_af, HalfPower};
pub use criticals_read::{is_runup_json, read_measured_criticals};
pub use fit::{identify, identify_with_progress, IdentifyOptions};
pub use objective::{Objective, Pairing, PointShapes};
pub use parameters::{default_bounds, Parameter};
pub use result::{
    Alternative, FittedParameter, FrequenciesOnly, Identification, Pair, StartSummary, Warning,
};
pub use shapes::measured_unit as unit_real;
pub use weight::{MeasuredUncertainty, ResidualScatter, MAX_REFITS, WEIGHT_RANGE};
