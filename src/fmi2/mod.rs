//! FMI 2.0 export: the C symbols, over the runtime in src/fmi (whose description2.rs writes the
//! model description and its GUID) and the models in src/export.

pub mod abi;
