//! Tables, exports and plots of results: every format a result is printed or written in
//! (text, Markdown, CSV, JSON, SVG). Knows the library's result types, never the command line.

pub mod animation;
pub mod campaign;
mod campaign_html;
pub mod campaign_modal;
pub mod campbell;
pub mod columns;
pub mod compare;
pub mod diagnosis;
pub mod figures;
mod figures_frf;
mod figures_runup;
pub mod identification;
pub mod page;
pub mod peaks;
pub mod plot;
mod plot_kinds;
mod plot_matrix;
pub mod runup;
mod runup_angle;
mod runup_model;
pub mod runup_section;
pub mod schema;
pub mod set_aside;
pub mod spectrum;
pub mod table;
pub mod uff;
mod uff_records;

pub use figures_runup::runup_figures;
pub use plot::PlotError;
pub use table::{Format, Table};
