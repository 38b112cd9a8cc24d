//! The co-simulation master over the importer: run one FMU (`invsim simulate`: simulate.rs, the
//! Model Exchange integrator me_run.rs, the recorded results record.rs) or a connected system of
//! FMUs (`invsim cosim`: system.rs reads SSP, OSP and JSON systems, coupling.rs the connections,
//! graph.rs their order, cosim.rs the stepping), with progress on long runs (progress.rs).

pub mod cosim;
pub mod coupling;
pub mod graph;
pub mod me_run;
pub mod progress;
pub mod record;
mod rosenbrock;
pub mod simulate;
pub mod system;
