//! Tables, exports and plots of results: every format a result is printed or written in
//! (text, Markdown, CSV, JSON, SVG). Knows the library's result types, never the command line.

pub mod campaign;
pub mod campaign_modal;
pub mod campbell;
pub mod compare;
pub mod diagnosis;
pub mod figures;
pub mod identification;
pub mod peaks;
pub mod plot;
pub mod spectrum;
pub mod table;
pub mod uff;
mod uff_records;

pub use plot::PlotError;
pub use table::{Format, Table};
