//! FMI 2.0 Co-Simulation export: the C ABI (abi.rs, the only place with raw pointers), one
//! generic co-simulation instance (instance.rs), the variable tables of the two FMUs
//! (forward_fmu.rs: NpsAuv; inverse_fmu.rs: NpsAuvInverse; trivial_fmu.rs: a benchmark
//! reference) and the model description generated
//! from them. Never used by the importer.

pub mod abi;
pub mod component;
pub mod description;
pub mod forward_fmu;
pub mod instance;
pub mod inverse_fmu;
pub mod inverse_state;
pub mod inverse_table;
pub mod plant_inverse_fmu;
pub mod plant_table;
pub mod state_bytes;
pub mod tables;
pub mod trivial_fmu;
pub mod variables;

pub use component::{Component, Described};
pub use forward_fmu::ForwardFmu;
pub use inverse_fmu::InverseFmu;
pub use trivial_fmu::TrivialFmu;
