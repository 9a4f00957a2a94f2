//! Tables and plots of results. Knows the model's result types, never the command line.

pub mod campaign;
pub mod figures;
pub mod identification;
pub mod plot;
pub mod table;

pub use plot::PlotError;
pub use table::{Format, Table};
