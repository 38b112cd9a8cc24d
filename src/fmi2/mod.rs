//! FMI 2.0 export, and what FMI 3.0 export shares with it: the C ABI (abi.rs), the generic
//! instance for Co-Simulation and Model Exchange (instance.rs), the components and variable
//! tables of the FMUs (forward_fmu.rs: NpsAuv; inverse_fmu.rs with inverse_table.rs and
//! inverse_state.rs: NpsAuvInverse of a case; plant_inverse_fmu.rs with plant_table.rs: the
//! inverse FMU of a plant case; trivial_fmu.rs: a benchmark reference) and the model description
//! generated from them (description.rs).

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
