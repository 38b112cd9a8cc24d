//! FMI 3.0 export from the same catalogue as FMI 2.0: the C API of the same library and the same
//! instances (the model description: src/fmi/description3.rs). An FMU is FMI 2 or FMI 3 by the
//! model description it carries; the binary serves both.

pub mod abi;
