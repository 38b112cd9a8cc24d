//! FMI 3.0 export from the same catalogue as FMI 2.0: the model description (description.rs)
//! and the C API (abi.rs) of the same library and the same instances. An FMU is FMI 2 or FMI 3
//! by the model description it carries; the binary serves both.

pub mod abi;
pub mod description;
