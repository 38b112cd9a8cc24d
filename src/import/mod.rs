//! The FMI 2.0 importer and master: open an .fmu safely, read its model description into typed
//! structures, load its binary, drive instances (Co-Simulation or Model Exchange) through a safe
//! API that follows the FMI state machine; run one FMU (`invsim simulate`) or a connected system
//! of Co-Simulation FMUs (`invsim cosim`). Separate from the export side: it works on any FMI 2.0
//! FMU.

pub mod archive;
mod binding;
mod binding2;
mod binding3;
pub mod cosim;
pub mod coupling;
pub mod cs_plant;
pub mod description;
mod description3;
pub mod graph;
pub mod instance;
pub mod library;
pub mod me_run;
pub mod plant;
pub mod plant_problem;
pub mod platform;
pub mod progress;
mod raw_description;
pub mod record;
pub mod simulate;
pub mod system;

pub use description::ModelDescription;
pub use instance::{Fmu, Instance};
