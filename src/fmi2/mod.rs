//! FMI 2.0 export: the C symbols (abi.rs) and the model description with its GUID
//! (description.rs), over the runtime in src/fmi and the models in src/export.

pub mod abi;
pub mod description;
