//! What the FMI 2.0 and FMI 3.0 export layers share, beneath both: the words of each API
//! (api.rs), the registry of live instances and states with the panic guard (registry.rs), the
//! checked reading of C arguments (ffi.rs) and the function bodies both APIs call (shared.rs).
//! fmi2/abi.rs and fmi3/abi.rs are the C symbols over these, in their own words.

pub mod api;
pub(crate) mod description;
pub(crate) mod ffi;
pub(crate) mod registry;
pub(crate) mod shared;
