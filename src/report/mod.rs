//! Reporting at the edge: the summary of an inverse run (JSON) and its plot (PNG). Reads the
//! results of the inverse layer; computes nothing the other layers need.

pub mod panel;
#[cfg(feature = "native")]
pub mod plot;
pub mod summary;
