//! The FMI runtime beneath both C APIs: the generic instance with its state machine
//! (instance.rs), the component trait the exported models implement (component.rs), the
//! variable table and value store (variables.rs), FMU-state bytes (state_bytes.rs), the words of
//! each API (api.rs), the registry of live instances and states with the panic guard
//! (registry.rs), the checked reading of C arguments (ffi.rs), the function bodies both APIs call
//! (shared.rs), what both model descriptions write alike (description.rs) and each version's
//! modelDescription.xml (description2.rs with the content GUID, description3.rs). fmi2/ and
//! fmi3/ are the C symbols over these, in their own words; src/export holds the models they
//! serve.

pub mod component;
pub(crate) mod description;
pub mod description2;
pub mod description3;
pub(crate) mod ffi;
pub mod instance;
pub mod live;
pub(crate) mod registry;
pub(crate) mod shared;
pub mod state_bytes;
pub mod variables;

pub use component::{Component, Described};
