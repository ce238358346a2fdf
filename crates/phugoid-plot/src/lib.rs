//! Report-ready plots of phugoid results, in SVG and PNG (chosen by the file extension), drawn
//! with plotters and a bundled font so that they render on a machine without system fonts.

#![warn(missing_docs)]

pub mod bode;
pub mod error;
pub mod fonts;
pub mod handling;
pub mod locus;
pub mod response;
pub mod roots;
pub mod simulation;
pub mod stability_diagram;
pub mod trim_curve;

pub use error::PlotError;
