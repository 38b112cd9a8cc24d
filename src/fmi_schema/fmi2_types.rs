//! The FMI 2.0 C types that the exporter (src/fmi2), the importer (src/import) and the tests
//! share: the status codes, fmi2CallbackFunctions and the two logger signatures.

use std::ffi::{c_char, c_int, c_void};

/// fmi2Status values.
pub mod status {
    use std::ffi::c_int;
    pub const OK: c_int = 0;
    pub const WARNING: c_int = 1;
    pub const DISCARD: c_int = 2;
    pub const ERROR: c_int = 3;
    pub const FATAL: c_int = 4;
    pub const PENDING: c_int = 5;
}

/// fmi2CallbackLogger as the standard declares it (C-variadic). The FMUs call it with the
/// message as a format that converts nothing.
pub type VariadicLogger = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// A logger that reads only the fixed arguments (what a Rust master can define).
pub type FixedLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// fmi2CallbackFunctions, with the logger type `L` (the same layout for either).
#[repr(C)]
pub struct CallbackFunctions<L> {
    pub logger: Option<L>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// fmi2EventInfo, as fmi2NewDiscreteStates fills it (Model Exchange).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}
