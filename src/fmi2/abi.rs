//! The FMI 2.0 C API: 44 functions (25 common, 9 for Co-Simulation, 10 for Model Exchange; the
//! standard's headers declare no more). With fmi3/abi.rs the only place with raw pointers. Every
//! function catches panics, checks its instance and state pointers against the registries of live
//! ones and the calling state, then calls safe code in instance.rs. The library serves four
//! models, picked by fmi2Instantiate from the GUID and the resources: NpsAuv, NpsAuvInverse (of a
//! case), the inverse FMU of a plant case, and a trivial benchmark FMU. What FMI 3 shares with it
//! (the registry, the handles, the shared bodies) is in crate::fmi, beneath both.

#![allow(clippy::missing_safety_doc)]

use crate::export::catalogue::new_model;
use crate::fmi::ffi::{cstring, null_error, slice, slice_mut, text};
pub use crate::fmi::ffi::{uri_to_path, uri_to_path_on};
use crate::fmi::instance::{Phase, Sink, Status, legal};
use crate::fmi::registry::{Handle, INSTANCES, OK, free_instance, guarded, with};
pub use crate::fmi::registry::{live_instances, live_states};
use crate::fmi::shared::symbol;
use crate::fmi::shared::*;
use crate::fmi::variables::{Value, VarType};
use std::ffi::{c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

pub(crate) type Fmi2Status = c_int;

/// The logger and callbacks as a master passes them (shared with the importer).
pub use crate::fmi_schema::fmi2_types::VariadicLogger as Logger;
pub type CallbackFunctions = crate::fmi_schema::fmi2_types::CallbackFunctions<Logger>;

/// The master's logger, copied at instantiation (the callback struct is only valid then).
pub(crate) struct CSink {
    logger: Option<Logger>,
    env: usize,
}

impl Sink for CSink {
    fn log(&self, instance: &str, status: Status, category: &str, message: &str) {
        if let Some(logger) = self.logger {
            // The message goes as the format with every '%' doubled and no further arguments:
            // a printf-style master prints it unchanged, and a master that reads only the fixed
            // arguments (it cannot read C varargs, as a Rust importer) still gets the text.
            let (i, c) = (cstring(instance), cstring(category));
            let m = cstring(&message.replace('%', "%%"));
            // SAFETY: the logger is the master's C function; every pointer is a live CString
            // and the format has no conversion that would read an argument.
            unsafe {
                logger(
                    self.env as *mut c_void,
                    i.as_ptr(),
                    status as c_int,
                    c.as_ptr(),
                    m.as_ptr(),
                )
            };
        }
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-NULL callback struct is valid for the duration of this call.
        let cb = unsafe { functions.as_ref() };
        let sink = CSink {
            logger: cb.and_then(|f| f.logger),
            env: cb.map_or(0, |f| f.component_environment as usize),
        };
        // SAFETY: NUL-terminated strings from the master, or NULL.
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let fail = |msg: &str| {
            sink.log(&name, Status::Error, "logStatusError", msg);
            std::ptr::null_mut::<c_void>()
        };
        if name.is_empty() {
            return fail("fmi2Instantiate: instanceName is empty or NULL");
        }
        // fmi2ModelExchange = 0, fmi2CoSimulation = 1.
        if fmu_type != 0 && fmu_type != 1 {
            return fail(&format!(
                "fmi2Instantiate: fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            ));
        }
        let model_exchange = fmu_type == 0;
        let Some(guid) = (unsafe { text(guid) }) else {
            return fail("fmi2Instantiate: fmuGUID is NULL");
        };
        let mut resources = None;
        if let Some(loc) = unsafe { text(resource_location) } {
            match uri_to_path(&loc) {
                None => {
                    return fail(&format!(
                        "fmi2Instantiate: fmuResourceLocation '{loc}' is not a file URI (file:///path)"
                    ));
                }
                Some(p) if !std::path::Path::new(&p).exists() => sink.log(
                    &name,
                    Status::Warning,
                    "logStatusWarning",
                    &format!(
                        "fmuResourceLocation {p} does not exist (an inverse FMU then runs its built-in default case)"
                    ),
                ),
                Some(p) => resources = Some(std::path::PathBuf::from(p)),
            }
        }
        let model = match new_model(
            "fmi2Instantiate",
            "fmuGUID",
            &name,
            Box::new(sink),
            logging_on != 0,
            &guid,
            resources.as_deref(),
            model_exchange,
        ) {
            Ok(m) => m,
            Err((sink, e)) => {
                sink.log(&name, Status::Error, "logStatusError", &e);
                return std::ptr::null_mut();
            }
        };
        let p = Box::into_raw(Box::new(Handle {
            model,
            strings: Vec::new(),
            api_data: None,
        })) as *mut c_void;
        INSTANCES.add(p);
        p
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    unsafe { free_instance(c) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    logging_on: c_int,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2SetDebugLogging", legal::ALWAYS) { return s as c_int; }
                let Some(cats) = slice(categories, n) else { return null_error(i, "fmi2SetDebugLogging", "categories"); };
                let mut names = Vec::new();
                for &p in cats {
                    match text(p) { Some(t) => names.push(t), None => return null_error(i, "fmi2SetDebugLogging", "a category") }
                }
                i.set_debug_logging(logging_on != 0, &names) as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: c_int,
    stop_time: f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2SetupExperiment", legal::SETUP) { return s as c_int; }
                i.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)) as c_int
            })
        })
    }
}

transition_symbol!(
    fmi2EnterInitializationMode,
    legal::SETUP,
    enter_initialization
);
transition_symbol!(
    fmi2ExitInitializationMode,
    legal::EXIT_INIT,
    exit_initialization
);
transition_symbol!(fmi2Terminate, legal::TERMINATE, terminate);
transition_symbol!(fmi2Reset, legal::RESET, reset);

macro_rules! getter {
    ($fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: *mut c_void,
            vr: *const u32,
            n: usize,
            value: *mut $cty,
        ) -> Fmi2Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        let f = stringify!($fname);
                        if let Err(s) = i.check(f, legal::GET) { return s as c_int; }
                        let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                            return null_error(i, f, "vr or value");
                        };
                        match i.get(f, &$types, vrs) {
                            Ok(vals) => {
                                for (o, v) in out.iter_mut().zip(vals) { *o = $conv(&v); }
                                OK
                            }
                            Err(s) => s as c_int,
                        }
                    })
                })
            }
        }
    };
}

getter!(fmi2GetReal, f64, [VarType::Real], |v: &Value| v.real());
getter!(
    fmi2GetInteger,
    c_int,
    [VarType::Integer, VarType::Enumeration("")],
    |v: &Value| v.integer()
);
getter!(fmi2GetBoolean, c_int, [VarType::Boolean], |v: &Value| {
    c_int::from(v.boolean())
});

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            let strings = &mut h.strings;
            with!(h, i => {
                let f = "fmi2GetString";
                if let Err(s) = i.check(f, legal::GET) { return s as c_int; }
                let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                    return null_error(i, f, "vr or value");
                };
                match i.get(f, &[VarType::String], vrs) {
                    Ok(vals) => {
                        strings.clear();
                        for v in vals { strings.push(cstring(v.text())); }
                        for (o, s) in out.iter_mut().zip(strings.iter()) { *o = s.as_ptr(); }
                        OK
                    }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

macro_rules! setter {
    ($fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: *mut c_void,
            vr: *const u32,
            n: usize,
            value: *const $cty,
        ) -> Fmi2Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        let f = stringify!($fname);
                        if let Err(s) = i.check(f, legal::SET) { return s as c_int; }
                        let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                            return null_error(i, f, "vr or value");
                        };
                        let conv = $conv;
                        i.set(f, &$types, vrs, &|k| conv(&vals[k])) as c_int
                    })
                })
            }
        }
    };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2SetReal";
                if let Err(s) = i.check(f, legal::SET) { return s as c_int; }
                let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                    return null_error(i, f, "vr or value");
                };
                i.set_reals(f, vrs, vals) as c_int
            })
        })
    }
}
setter!(
    fmi2SetInteger,
    c_int,
    [VarType::Integer, VarType::Enumeration("")],
    |v: &c_int| Value::Integer(*v)
);
setter!(fmi2SetBoolean, c_int, [VarType::Boolean], |v: &c_int| {
    Value::Boolean(*v != 0)
});

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2SetString";
                if let Err(s) = i.check(f, legal::SET) { return s as c_int; }
                let (Some(vrs), Some(ptrs)) = (slice(vr, n), slice(value, n)) else {
                    return null_error(i, f, "vr or value");
                };
                let mut vals = Vec::with_capacity(n);
                for &p in ptrs {
                    match text(p) { Some(t) => vals.push(Value::String(t)), None => return null_error(i, f, "a string value") }
                }
                i.set(f, &[VarType::String], vrs, &|k| vals[k].clone()) as c_int
            })
        })
    }
}

crate::fmi::shared::fmu_state_symbols!(
    fmi2GetFMUstate,
    fmi2SetFMUstate,
    fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize,
    fmi2SerializeFMUstate,
    fmi2DeSerializeFMUstate
);

symbol!(fmi2GetDirectionalDerivative(c: *mut c_void, unknown: *const u32, nu: usize, known: *const u32, nk: usize, dv_known: *const f64, dv_unknown: *mut f64) => derivatives_as(c, unknown, nu, known, nk, dv_known, dv_unknown, false));

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *const f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2SetRealInputDerivatives";
                if let Err(s) = i.check(f, legal::INPUT_DERIVATIVES) { return s as c_int; }
                let (Some(vrs), Some(ord), Some(vals)) = (slice(vr, n), slice(order, n), slice(value, n)) else {
                    return null_error(i, f, "vr, order or value");
                };
                i.input_derivatives(vrs, ord, vals) as c_int
            })
        })
    }
}

symbol!(fmi2GetRealOutputDerivatives(c: *mut c_void, vr: *const u32, n: usize, order: *const c_int, value: *mut f64) => output_derivatives_as(c, vr, n, order, value, n, "vr, order or value"));

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    t: f64,
    h: f64,
    _no_set_prior: c_int,
) -> Fmi2Status {
    unsafe {
        guarded(c, |hd| {
            with!(hd, i => {
                if let Err(s) = i.check("fmi2DoStep", legal::DO_STEP) { return s as c_int; }
                i.do_step(t, h) as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> Fmi2Status {
    unsafe {
        // Legal only in stepInProgress, which this FMU never enters (DoStep is synchronous).
        guarded(
            c,
            |h| with!(h, i => match i.check("fmi2CancelStep", legal::NEVER) { Err(s) => s as c_int, Ok(()) => OK }),
        )
    }
}

// Model Exchange (NpsAuv only; an instance made for Co-Simulation refuses these with a message).

pub use crate::fmi_schema::fmi2_types::EventInfo as EventInfoC;

macro_rules! me_simple {
    ($fname:ident, $mask:expr, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: *mut c_void) -> Fmi2Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        if let Err(s) = i.check_me(stringify!($fname), $mask) { return s as c_int; }
                        i.$method() as c_int
                    })
                })
            }
        }
    };
}

me_simple!(fmi2EnterEventMode, legal::ENTER_EVENT, enter_event_mode);
me_simple!(
    fmi2EnterContinuousTimeMode,
    legal::EVENT_MODE,
    enter_continuous_time_mode
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: *mut c_void,
    info: *mut EventInfoC,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2NewDiscreteStates";
                if let Err(s) = i.check_me(f, legal::EVENT_MODE) { return s as c_int; }
                let Some(out) = info.as_mut() else { return null_error(i, f, "fmi2eventInfo"); };
                match i.new_discrete_states() {
                    Ok(e) => {
                        *out = EventInfoC {
                            new_discrete_states_needed: c_int::from(e.new_discrete_states_needed),
                            terminate_simulation: c_int::from(e.terminate_simulation),
                            nominals_of_continuous_states_changed: c_int::from(e.nominals_changed),
                            values_of_continuous_states_changed: c_int::from(e.values_changed),
                            next_event_time_defined: c_int::from(e.next_event_time.is_some()),
                            next_event_time: e.next_event_time.unwrap_or(0.0),
                        };
                        OK
                    }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: *mut c_void,
    _no_set_fmu_state_prior: c_int,
    enter_event_mode: *mut c_int,
    terminate_simulation: *mut c_int,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2CompletedIntegratorStep";
                if let Err(s) = i.check_me(f, legal::CONTINUOUS_MODE) { return s as c_int; }
                let (Some(e), Some(t)) = (enter_event_mode.as_mut(), terminate_simulation.as_mut()) else {
                    return null_error(i, f, "enterEventMode or terminateSimulation");
                };
                match i.completed_integrator_step() {
                    Ok((ev, term)) => {
                        *e = c_int::from(ev);
                        *t = c_int::from(term);
                        OK
                    }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

// Model Exchange bodies shared by the FMI 2 and FMI 3 APIs.

crate::fmi::shared::me_symbols!(
    fmi2SetTime,
    fmi2SetContinuousStates,
    fmi2GetDerivatives,
    fmi2GetContinuousStates,
    fmi2GetNominalsOfContinuousStates,
    fmi2GetEventIndicators
);

/// fmi2StatusKind values.
const DO_STEP_STATUS: c_int = 0;
const PENDING_STATUS: c_int = 1;
const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

fn kind_name(kind: c_int) -> String {
    match kind {
        DO_STEP_STATUS => "fmi2DoStepStatus".into(),
        PENDING_STATUS => "fmi2PendingStatus".into(),
        LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".into(),
        TERMINATED => "fmi2Terminated".into(),
        k => format!("{k} (not an fmi2StatusKind)"),
    }
}

/// A status the FMU cannot give: fmi2Discard, as the standard asks (section 4.2.3).
fn unavailable(
    i: &dyn crate::fmi::live::LiveInstance,
    function: &str,
    kind: c_int,
    why: &str,
) -> Fmi2Status {
    let msg = format!(
        "{function}: status {} is not available: {why}",
        kind_name(kind)
    );
    i.log(Status::Discard, "logStatusDiscard", &msg);
    Status::Discard as c_int
}

/// The status functions share the state check and the NULL check of the value pointer.
unsafe fn status_call<T>(
    c: *mut c_void,
    f: &'static str,
    value: *mut T,
    body: impl FnOnce(&mut Handle, &mut T) -> Fmi2Status,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            let ok = with!(h, i => {
                if let Err(s) = i.check(f, legal::STATUS) { Err(s as c_int) }
                else if value.is_null() { Err(null_error(i, f, "value")) }
                else { Ok(()) }
            });
            match ok {
                // SAFETY: non-NULL pointer to the master's variable.
                Ok(()) => body(h, &mut *value),
                Err(s) => s,
            }
        })
    }
}

/// A status function: the value of the one `kind` it has (`$get` of the instance `$i`), or
/// Discard with `$why` for any other.
macro_rules! status_symbol {
    ($name:ident, $ty:ty, $why:literal $(, $kind:ident => |$i:ident| $get:expr)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: *mut c_void, kind: c_int, value: *mut $ty) -> Fmi2Status {
            unsafe {
                status_call(c, stringify!($name), value, |h, _v| {
                    with!(h, i => {
                        $(if kind == $kind {
                            let $i = &*i;
                            *_v = $get;
                            return OK;
                        })?
                        unavailable(&*i, stringify!($name), kind, $why)
                    })
                })
            }
        }
    };
}

status_symbol!(
    fmi2GetStatus,
    c_int,
    "fmi2DoStep is synchronous and never returns fmi2Pending"
);
status_symbol!(
    fmi2GetRealStatus,
    f64,
    "the Real status is fmi2LastSuccessfulTime only",
    LAST_SUCCESSFUL_TIME => |i| i.last_successful_time()
);
status_symbol!(
    fmi2GetIntegerStatus,
    c_int,
    "FMI 2.0 defines no Integer status"
);
// After a discarded step the instance cannot go on: its fmi2Terminated asks the master to stop.
status_symbol!(
    fmi2GetBooleanStatus,
    c_int,
    "the Boolean status is fmi2Terminated only",
    TERMINATED => |i| c_int::from(matches!(i.phase(), Phase::Terminated | Phase::StepFailed))
);
status_symbol!(
    fmi2GetStringStatus,
    *const c_char,
    "fmi2PendingStatus is never set (no asynchronous step)"
);
