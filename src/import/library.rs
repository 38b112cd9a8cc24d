//! Loading an FMU's binary and resolving its FMI 2.0 functions in three groups (FMI 3.0: the
//! Co-Simulation functions the importer calls, one group): those every FMU
//! exports, the Co-Simulation ones and the Model Exchange ones (a missing one is an error naming
//! it; an interface the run does not use is not looked up). The functions of a capability an
//! FMU need not have (FMU state and its serialisation, directional derivatives, input and output
//! derivatives, the status queries) are looked up optionally: real exporters omit them when
//! they declare no such capability, and a run that never calls them has no need of them. The function pointers stay valid while the library is loaded: the [`Api`] keeps
//! the library and is shared by every instance of the FMU.

use crate::error::ImportError;
use std::ffi::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};

pub type Component = *mut c_void;
pub type Status = c_int;

/// The non-variadic logger this importer passes (it reads only the fixed arguments).
pub use crate::fmi_schema::fmi2_types::FixedLogger as Logger;

/// fmi2CallbackFunctions with that logger.
pub type Callbacks = crate::fmi_schema::fmi2_types::CallbackFunctions<Logger>;

/// The loader's own reason (libloading keeps dlerror()'s text in the error's source), and what
/// to do where the reason is a known one.
fn loader_message(e: &libloading::Error) -> String {
    let mut m = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(s) = src {
        m = format!("{m}: {s}");
        src = s.source();
    }
    if m.contains("undefined symbol: _Py") || m.contains("undefined symbol: Py") {
        m.push_str(
            " (the binary expects the Python runtime in the host process, as FMUs built with \
             PythonFMU do: run with LD_PRELOAD set to the libpython3.x.so of the Python it was \
             built for, e.g. LD_PRELOAD=$(python3 -c \"import sysconfig as s; print(s.get_config_var('LIBDIR') + '/' + s.get_config_var('LDLIBRARY'))\"))",
        );
    }
    m
}

macro_rules! api {
    ($(#[$doc:meta])* $api:ident {
        $($field:ident : $name:literal => fn($($arg:ty),*) $(-> $ret:ty)?;)*
    } $(optional {
        $($ofield:ident : $oname:literal => fn($($oarg:ty),*) $(-> $oret:ty)?;)*
    })?) => {
        $(#[$doc])*
        pub struct $api {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
            $($(
                /// Looked up optionally: None where the binary does not export it (a run that
                /// calls it is refused then, naming the function and the capability flag).
                pub $ofield: Option<unsafe extern "C" fn($($oarg),*) $(-> $oret)?>,
            )*)?
            pub path: PathBuf,
            _lib: libloading::Library,
        }

        impl $api {
            /// Load `path` (a library loaded before is shared, not loaded twice) and resolve
            /// every required function of this group (the optional ones where exported).
            pub fn load(path: &Path) -> Result<$api, ImportError> {
                let err = |message: String| ImportError::Library { library: path.to_path_buf(), message };
                if !path.exists() {
                    return Err(err(format!(
                        "the FMU has no binary for this platform (binaries/{}/<modelIdentifier>.{})",
                        super::platform::HOST_PLATFORMS[0].0,
                        super::platform::HOST_PLATFORMS[0].1
                    )));
                }
                // SAFETY: loading a library runs its initialisers; an FMU binary is trusted code
                // once the user chooses to run it (as in every FMI master).
                let lib = unsafe { libloading::Library::new(path) }.map_err(|e| err(loader_message(&e)))?;
                $(
                    // SAFETY: the symbol has the FMI signature declared in the standard's headers.
                    let $field = *unsafe { lib.get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>(concat!($name, "\0").as_bytes()) }
                        .map_err(|_| err(format!("the binary does not export {}", $name)))?;
                )*
                $($(
                    // SAFETY: as above.
                    let $ofield = unsafe { lib.get::<unsafe extern "C" fn($($oarg),*) $(-> $oret)?>(concat!($oname, "\0").as_bytes()) }
                        .ok()
                        .map(|f| *f);
                )*)?
                Ok($api { $($field,)* $($($ofield,)*)? path: path.to_path_buf(), _lib: lib })
            }
        }
    };
}

api! {
    /// The FMI 2.0 functions every FMU exports, whatever its interface.
    Api {
    get_types_platform: "fmi2GetTypesPlatform" => fn() -> *const c_char;
    get_version: "fmi2GetVersion" => fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" => fn(Component, c_int, usize, *const *const c_char) -> Status;
    instantiate: "fmi2Instantiate" => fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component;
    free_instance: "fmi2FreeInstance" => fn(Component);
    setup_experiment: "fmi2SetupExperiment" => fn(Component, c_int, f64, f64, c_int, f64) -> Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fn(Component) -> Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fn(Component) -> Status;
    terminate: "fmi2Terminate" => fn(Component) -> Status;
    reset: "fmi2Reset" => fn(Component) -> Status;
    get_real: "fmi2GetReal" => fn(Component, *const u32, usize, *mut f64) -> Status;
    get_integer: "fmi2GetInteger" => fn(Component, *const u32, usize, *mut c_int) -> Status;
    get_boolean: "fmi2GetBoolean" => fn(Component, *const u32, usize, *mut c_int) -> Status;
    get_string: "fmi2GetString" => fn(Component, *const u32, usize, *mut *const c_char) -> Status;
    set_real: "fmi2SetReal" => fn(Component, *const u32, usize, *const f64) -> Status;
    set_integer: "fmi2SetInteger" => fn(Component, *const u32, usize, *const c_int) -> Status;
    set_boolean: "fmi2SetBoolean" => fn(Component, *const u32, usize, *const c_int) -> Status;
    set_string: "fmi2SetString" => fn(Component, *const u32, usize, *const *const c_char) -> Status;
    }
    optional {
    get_fmu_state: "fmi2GetFMUstate" => fn(Component, *mut *mut c_void) -> Status;
    set_fmu_state: "fmi2SetFMUstate" => fn(Component, *mut c_void) -> Status;
    free_fmu_state: "fmi2FreeFMUstate" => fn(Component, *mut *mut c_void) -> Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(Component, *mut c_void, *mut usize) -> Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fn(Component, *mut c_void, *mut u8, usize) -> Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(Component, *const u8, usize, *mut *mut c_void) -> Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(Component, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> Status;
    }
}

api! {
    /// The Co-Simulation functions.
    CsApi {
    do_step: "fmi2DoStep" => fn(Component, f64, f64, c_int) -> Status;
    }
    optional {
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fn(Component, *const u32, usize, *const c_int, *const f64) -> Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fn(Component, *const u32, usize, *const c_int, *mut f64) -> Status;
    cancel_step: "fmi2CancelStep" => fn(Component) -> Status;
    get_status: "fmi2GetStatus" => fn(Component, c_int, *mut c_int) -> Status;
    get_real_status: "fmi2GetRealStatus" => fn(Component, c_int, *mut f64) -> Status;
    get_integer_status: "fmi2GetIntegerStatus" => fn(Component, c_int, *mut c_int) -> Status;
    get_boolean_status: "fmi2GetBooleanStatus" => fn(Component, c_int, *mut c_int) -> Status;
    get_string_status: "fmi2GetStringStatus" => fn(Component, c_int, *mut *const c_char) -> Status;
    }
}

pub use crate::fmi_schema::fmi2_types::EventInfo;

api! {
    /// The Model Exchange functions.
    MeApi {
    enter_event_mode: "fmi2EnterEventMode" => fn(Component) -> Status;
    new_discrete_states: "fmi2NewDiscreteStates" => fn(Component, *mut EventInfo) -> Status;
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode" => fn(Component) -> Status;
    completed_integrator_step: "fmi2CompletedIntegratorStep" => fn(Component, c_int, *mut c_int, *mut c_int) -> Status;
    set_time: "fmi2SetTime" => fn(Component, f64) -> Status;
    set_continuous_states: "fmi2SetContinuousStates" => fn(Component, *const f64, usize) -> Status;
    get_derivatives: "fmi2GetDerivatives" => fn(Component, *mut f64, usize) -> Status;
    get_event_indicators: "fmi2GetEventIndicators" => fn(Component, *mut f64, usize) -> Status;
    get_continuous_states: "fmi2GetContinuousStates" => fn(Component, *mut f64, usize) -> Status;
    get_nominals_of_continuous_states: "fmi2GetNominalsOfContinuousStates" => fn(Component, *mut f64, usize) -> Status;
    }
}

pub use crate::fmi_schema::fmi3_types::LogMessage as LogMessage3;

api! {
    /// The FMI 3.0 functions this importer calls on a Co-Simulation FMU.
    Api3 {
    instantiate_co_simulation: "fmi3InstantiateCoSimulation" => fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, *const u32, usize, *mut c_void, Option<LogMessage3>, *const c_void) -> Component;
    free_instance: "fmi3FreeInstance" => fn(Component);
    enter_initialization_mode: "fmi3EnterInitializationMode" => fn(Component, bool, f64, f64, bool, f64) -> Status;
    exit_initialization_mode: "fmi3ExitInitializationMode" => fn(Component) -> Status;
    terminate: "fmi3Terminate" => fn(Component) -> Status;
    reset: "fmi3Reset" => fn(Component) -> Status;
    get_float64: "fmi3GetFloat64" => fn(Component, *const u32, usize, *mut f64, usize) -> Status;
    set_float64: "fmi3SetFloat64" => fn(Component, *const u32, usize, *const f64, usize) -> Status;
    get_float32: "fmi3GetFloat32" => fn(Component, *const u32, usize, *mut f32, usize) -> Status;
    set_float32: "fmi3SetFloat32" => fn(Component, *const u32, usize, *const f32, usize) -> Status;
    get_int8: "fmi3GetInt8" => fn(Component, *const u32, usize, *mut i8, usize) -> Status;
    set_int8: "fmi3SetInt8" => fn(Component, *const u32, usize, *const i8, usize) -> Status;
    get_uint8: "fmi3GetUInt8" => fn(Component, *const u32, usize, *mut u8, usize) -> Status;
    set_uint8: "fmi3SetUInt8" => fn(Component, *const u32, usize, *const u8, usize) -> Status;
    get_int16: "fmi3GetInt16" => fn(Component, *const u32, usize, *mut i16, usize) -> Status;
    set_int16: "fmi3SetInt16" => fn(Component, *const u32, usize, *const i16, usize) -> Status;
    get_uint16: "fmi3GetUInt16" => fn(Component, *const u32, usize, *mut u16, usize) -> Status;
    set_uint16: "fmi3SetUInt16" => fn(Component, *const u32, usize, *const u16, usize) -> Status;
    get_uint32: "fmi3GetUInt32" => fn(Component, *const u32, usize, *mut u32, usize) -> Status;
    set_uint32: "fmi3SetUInt32" => fn(Component, *const u32, usize, *const u32, usize) -> Status;
    get_uint64: "fmi3GetUInt64" => fn(Component, *const u32, usize, *mut u64, usize) -> Status;
    set_uint64: "fmi3SetUInt64" => fn(Component, *const u32, usize, *const u64, usize) -> Status;
    get_int32: "fmi3GetInt32" => fn(Component, *const u32, usize, *mut i32, usize) -> Status;
    set_int32: "fmi3SetInt32" => fn(Component, *const u32, usize, *const i32, usize) -> Status;
    get_int64: "fmi3GetInt64" => fn(Component, *const u32, usize, *mut i64, usize) -> Status;
    set_int64: "fmi3SetInt64" => fn(Component, *const u32, usize, *const i64, usize) -> Status;
    get_boolean: "fmi3GetBoolean" => fn(Component, *const u32, usize, *mut bool, usize) -> Status;
    set_boolean: "fmi3SetBoolean" => fn(Component, *const u32, usize, *const bool, usize) -> Status;
    get_string: "fmi3GetString" => fn(Component, *const u32, usize, *mut *const c_char, usize) -> Status;
    set_string: "fmi3SetString" => fn(Component, *const u32, usize, *const *const c_char, usize) -> Status;
    get_binary: "fmi3GetBinary" => fn(Component, *const u32, usize, *mut usize, *mut *const u8, usize) -> Status;
    set_binary: "fmi3SetBinary" => fn(Component, *const u32, usize, *const usize, *const *const u8, usize) -> Status;
    enter_event_mode: "fmi3EnterEventMode" => fn(Component) -> Status;
    update_discrete_states: "fmi3UpdateDiscreteStates" => fn(Component, *mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Status;
    enter_step_mode: "fmi3EnterStepMode" => fn(Component) -> Status;
    do_step: "fmi3DoStep" => fn(Component, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Status;
    }
    optional {
    get_fmu_state: "fmi3GetFMUState" => fn(Component, *mut *mut c_void) -> Status;
    set_fmu_state: "fmi3SetFMUState" => fn(Component, *mut c_void) -> Status;
    free_fmu_state: "fmi3FreeFMUState" => fn(Component, *mut *mut c_void) -> Status;
    get_output_derivatives: "fmi3GetOutputDerivatives" => fn(Component, *const u32, usize, *const i32, *mut f64, usize) -> Status;
    get_directional_derivative: "fmi3GetDirectionalDerivative" => fn(Component, *const u32, usize, *const u32, usize, *const f64, usize, *mut f64, usize) -> Status;
    }
}

api! {
    /// The FMI 3.0 Model Exchange functions (looked up only for a Model Exchange run).
    Me3Api {
    instantiate_model_exchange: "fmi3InstantiateModelExchange" => fn(*const c_char, *const c_char, *const c_char, bool, bool, *mut c_void, Option<LogMessage3>) -> Component;
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode" => fn(Component) -> Status;
    completed_integrator_step: "fmi3CompletedIntegratorStep" => fn(Component, bool, *mut bool, *mut bool) -> Status;
    set_time: "fmi3SetTime" => fn(Component, f64) -> Status;
    set_continuous_states: "fmi3SetContinuousStates" => fn(Component, *const f64, usize) -> Status;
    get_derivatives: "fmi3GetContinuousStateDerivatives" => fn(Component, *mut f64, usize) -> Status;
    get_event_indicators: "fmi3GetEventIndicators" => fn(Component, *mut f64, usize) -> Status;
    get_continuous_states: "fmi3GetContinuousStates" => fn(Component, *mut f64, usize) -> Status;
    }
}
