//! invsim: inverse simulation of the NPS AUV II underwater vehicle by high-gain feedback, shipped
//! as FMI 2.0 co-simulation components.
//!
//! Layers (data flows down): [`model`] (physics) -> [`simulation`] (RK4, input signals, forward
//! runs) -> inverse and analysis (later) ; [`io`] reads and writes files at the edge.

pub mod analysis;
pub mod case;
pub mod error;
pub mod fmi2;
pub mod fmi2_types;
pub mod import;
pub mod inverse;
pub mod io;
pub mod model;
pub mod package;
pub mod report;
pub mod scalar;
pub mod simulation;
pub mod units;

pub use error::Error;
