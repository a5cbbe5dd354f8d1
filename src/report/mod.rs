//! Reports: the demo that reproduces the paper end to end (`rps3 demo`), its figures (SVG via
//! plotters) and its Markdown.
//!
//! - [`table1`]: Table 1 with certificates, against the printed values (embedded);
//! - [`singularity`]: the z = 3 singularity curves (a plot: marching squares on D);
//! - [`aspects_plot`]: the aspects as a stack of slices z = const of the certified cover;
//! - [`cusp_curves`]: the trajectories' joint-space loops with the cusp curves they go around;
//! - [`demo`]: the sections, the report folder, `report.md`;
//! - [`design_scan`]: the DV, counts and cusps across designs h/g (`rps3 design-scan`);
//! - [`check`]: whether a committed report folder is what the current code makes.

pub mod aspect_classes_plot;
pub mod aspects_plot;
pub mod check;
pub mod cusp_curves;
pub mod demo;
pub mod design_scan;
pub mod singularity;
pub mod table1;

pub use check::{compare_reports, ReportDiff};
pub use demo::{markdown, numbers_block, run_demo, run_demo_with, DemoReport, SECTIONS, Section, SectionState, NUMBERS_BEGIN, NUMBERS_END};
pub use table1::{numbers_markdown, printed_table1, reproduce_table1, Table1Om, TABLE1_JSON};
