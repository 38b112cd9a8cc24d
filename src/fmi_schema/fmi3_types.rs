//! The FMI 3.0 callback types that the exporter (src/fmi3) and the importer (src/import) share.

use std::ffi::{c_char, c_int, c_void};

/// fmi3LogMessageCallback (no format and no instance name, unlike FMI 2's logger).
pub type LogMessage = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// fmi3IntermediateUpdateCallback.
pub type IntermediateUpdate =
    unsafe extern "C" fn(*mut c_void, f64, bool, bool, bool, bool, *mut bool, *mut f64);
