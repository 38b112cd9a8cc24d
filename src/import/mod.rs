//! The FMI importer: open an .fmu safely (archive.rs), read its model description into typed
//! structures (description.rs, built by description2.rs from FMI 2.0 and description3.rs from FMI
//! 3.0, chosen by parse.rs), load its binary for this platform (platform.rs, library.rs) and drive instances (Co-Simulation
//! or Model Exchange) through a safe API that follows the FMI state machine (instance.rs over one
//! binding per FMI version). The master that runs FMUs is src/master; plant inversion src/plant.
//! Separate from the export side: it works on any FMI 2.0 or 3.0 FMU.

pub mod archive;
mod binding;
mod binding2;
mod binding3;
pub mod description;
mod description2;
mod description3;
pub mod host;
pub mod instance;
pub mod library;
mod parse;
pub mod platform;
mod remote;
mod wire;
mod xml_shared;

pub use description::ModelDescription;
pub use instance::{Fmu, Instance, Isolation};
