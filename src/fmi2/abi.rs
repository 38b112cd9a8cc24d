//! The FMI 2.0 Co-Simulation C API: all 36 functions. The only place with raw pointers. Every
//! function catches panics, checks NULL pointers and the calling state, then calls safe code in
//! instance.rs. The library serves both FMUs: fmi2Instantiate picks the model by its GUID.

#![allow(clippy::missing_safety_doc)]

use super::component::Component;
use super::forward_fmu::ForwardFmu;
use super::instance::{Instance, Phase, Sink, Status, legal};
use super::inverse_fmu::InverseFmu;
use super::trivial_fmu::TrivialFmu;
use super::variables::{Value, VarType};
use std::any::Any;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

type Fmi2Status = c_int;
const ERROR: Fmi2Status = Status::Error as c_int;
const OK: Fmi2Status = Status::Ok as c_int;

/// fmi2CallbackLogger: C-variadic; called with the message as a format that converts nothing.
pub type Logger = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// The master's logger, copied at instantiation (the callback struct is only valid then).
struct CSink {
    logger: Option<Logger>,
    env: usize,
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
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

enum Model {
    Forward(Box<Instance<ForwardFmu>>),
    Inverse(Box<Instance<InverseFmu>>),
    Trivial(Box<Instance<TrivialFmu>>),
}

/// What fmi2Component points to.
struct Handle {
    model: Model,
    /// Strings returned by fmi2GetString stay valid until the next call.
    strings: Vec<CString>,
}

macro_rules! with {
    ($h:expr, $i:ident => $body:expr) => {
        match &mut $h.model {
            Model::Forward($i) => $body,
            Model::Inverse($i) => $body,
            Model::Trivial($i) => $body,
        }
    };
}

/// Run `f` on the instance behind `c`, catching panics.
unsafe fn guarded(c: *mut c_void, f: impl FnOnce(&mut Handle) -> Fmi2Status) -> Fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-NULL fmi2Component is a Handle created by fmi2Instantiate and not yet freed
    // (the master's obligation); it is used by one thread at a time.
    let h = unsafe { &mut *(c as *mut Handle) };
    match catch_unwind(AssertUnwindSafe(|| f(h))) {
        Ok(s) => s,
        Err(_) => {
            with!(h, i => { let _ = i.error("internal error (panic caught); the instance is unusable"); i.phase = Phase::Error; });
            ERROR
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the master passes an array of n elements (FMI 2.0 calling convention).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`, and the array is the master's output buffer.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-NULL fmi2String is a NUL-terminated C string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

fn null_error<C: Component>(i: &Instance<C>, function: &str, what: &str) -> Fmi2Status {
    i.error(&format!("{function}: {what} is NULL")) as c_int
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Percent-decode a file URI to a path: file:///abs/path or file:/abs/path.
pub fn uri_to_path(uri: &str) -> Option<String> {
    let rest = uri
        .strip_prefix("file://")
        .map(|r| r.strip_prefix("localhost").unwrap_or(r))
        .or_else(|| uri.strip_prefix("file:"))?;
    if !rest.starts_with('/') {
        return None;
    }
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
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
        if fmu_type != 1 {
            return fail(
                "fmi2Instantiate: this FMU supports Co-Simulation only (fmuType must be fmi2CoSimulation)",
            );
        }
        let Some(guid) = (unsafe { text(guid) }) else {
            return fail("fmi2Instantiate: fmuGUID is NULL");
        };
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
                    &format!("fmuResourceLocation {p} does not exist (no resources are needed)"),
                ),
                Some(_) => {}
            }
        }
        let on = logging_on != 0;
        let model = if guid == ForwardFmu::described().guid {
            Model::Forward(Box::new(Instance::new(&name, Box::new(sink), on)))
        } else if guid == InverseFmu::described().guid {
            Model::Inverse(Box::new(Instance::new(&name, Box::new(sink), on)))
        } else if guid == TrivialFmu::described().guid {
            Model::Trivial(Box::new(Instance::new(&name, Box::new(sink), on)))
        } else {
            return fail(&format!(
                "fmi2Instantiate: fmuGUID {guid} matches neither NpsAuv ({}) nor NpsAuvInverse ({}): the binary and modelDescription.xml do not belong together",
                ForwardFmu::described().guid,
                InverseFmu::described().guid
            ));
        };
        Box::into_raw(Box::new(Handle {
            model,
            strings: Vec::new(),
        })) as *mut c_void
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: created by Box::into_raw in fmi2Instantiate, freed once (master's obligation).
        drop(unsafe { Box::from_raw(c as *mut Handle) });
    }));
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2EnterInitializationMode", legal::SETUP) { return s as c_int; }
                i.enter_initialization() as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2ExitInitializationMode", legal::EXIT_INIT) { return s as c_int; }
                i.exit_initialization() as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2Terminate", legal::TERMINATE) { return s as c_int; }
                i.terminate() as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2Reset", legal::RESET) { return s as c_int; }
                i.reset() as c_int
            })
        })
    }
}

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
                        let vals: Vec<Value> = vals.iter().map($conv).collect();
                        i.set(f, &$types, vrs, vals) as c_int
                    })
                })
            }
        }
    };
}

setter!(fmi2SetReal, f64, [VarType::Real], |v: &f64| Value::Real(*v));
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
                i.set(f, &[VarType::String], vrs, vals) as c_int
            })
        })
    }
}

type StateBox = Box<dyn Any + Send>;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2GetFMUstate", legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, "fmi2GetFMUstate", "FMUstate"); }
                let snap = i.snapshot();
                if (*state).is_null() {
                    *state = Box::into_raw(Box::new(snap)) as *mut c_void;
                } else {
                    // SAFETY: a non-NULL state given back to us was made by this library.
                    *(*state as *mut StateBox) = snap;
                }
                OK
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2SetFMUstate", legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, "fmi2SetFMUstate", "FMUstate"); }
                // SAFETY: made by fmi2GetFMUstate or fmi2DeSerializeFMUstate of this library.
                let snap = &*(state as *const StateBox);
                i.restore(snap.as_ref()) as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2FreeFMUstate", legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, "fmi2FreeFMUstate", "FMUstate"); }
                if !(*state).is_null() {
                    // SAFETY: made by this library, freed once.
                    drop(Box::from_raw(*state as *mut StateBox));
                    *state = std::ptr::null_mut();
                }
                OK
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2SerializedFMUstateSize";
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() || size.is_null() { return null_error(i, f, "FMUstate or size"); }
                let snap = &*(state as *const StateBox);
                match i.serialize(snap.as_ref()) {
                    Ok(b) => { *size = b.len(); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2SerializeFMUstate";
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() || bytes.is_null() { return null_error(i, f, "FMUstate or buffer"); }
                let snap = &*(state as *const StateBox);
                match i.serialize(snap.as_ref()) {
                    Ok(b) if b.len() == size => {
                        std::ptr::copy_nonoverlapping(b.as_ptr(), bytes, size);
                        OK
                    }
                    Ok(b) => i.error(&format!("{f}: buffer of {size} bytes, the state needs {}", b.len())) as c_int,
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2DeSerializeFMUstate";
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, f, "FMUstate"); }
                let Some(b) = slice(bytes, size) else { return null_error(i, f, "serializedState"); };
                match i.deserialize(b) {
                    Ok(snap) => {
                        if (*state).is_null() {
                            *state = Box::into_raw(Box::new(snap)) as *mut c_void;
                        } else {
                            *(*state as *mut StateBox) = snap;
                        }
                        OK
                    }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: *mut c_void,
    unknown: *const u32,
    nu: usize,
    known: *const u32,
    nk: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2GetDirectionalDerivative";
                if let Err(s) = i.check(f, legal::GET) { return s as c_int; }
                let (Some(u), Some(k), Some(seed), Some(out)) =
                    (slice(unknown, nu), slice(known, nk), slice(dv_known, nk), slice_mut(dv_unknown, nu))
                else {
                    return null_error(i, f, "an array");
                };
                match i.directional(u, k, seed) {
                    Ok(v) => { out.copy_from_slice(&v); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *mut f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2GetRealOutputDerivatives";
                if let Err(s) = i.check(f, legal::OUTPUT_DERIVATIVES) { return s as c_int; }
                let (Some(vrs), Some(ord), Some(out)) = (slice(vr, n), slice(order, n), slice_mut(value, n)) else {
                    return null_error(i, f, "vr, order or value");
                };
                match i.output_derivatives(vrs, ord) {
                    Ok(v) => { out.copy_from_slice(&v); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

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
        guarded(
            c,
            |h| with!(h, i => i.error("fmi2CancelStep: this FMU steps synchronously (nothing to cancel)") as c_int),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: *mut c_void,
    _kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2GetStatus", legal::STATUS) { return s as c_int; }
                i.error("fmi2GetStatus: no asynchronous step is pending (fmi2DoStep never returns fmi2Pending)") as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: *mut c_void,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2GetRealStatus";
                if let Err(s) = i.check(f, legal::STATUS) { return s as c_int; }
                if value.is_null() { return null_error(i, f, "value"); }
                if kind == 2 {
                    *value = i.last_successful_time();
                    OK
                } else {
                    i.error(&format!("{f}: status kind {kind} has no Real value (only fmi2LastSuccessfulTime)")) as c_int
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: *mut c_void,
    kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2GetIntegerStatus", legal::STATUS) { return s as c_int; }
                i.error(&format!("fmi2GetIntegerStatus: status kind {kind} has no Integer value")) as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi2GetBooleanStatus";
                if let Err(s) = i.check(f, legal::STATUS) { return s as c_int; }
                if value.is_null() { return null_error(i, f, "value"); }
                if kind == 3 {
                    *value = c_int::from(i.phase == Phase::Terminated);
                    OK
                } else {
                    i.error(&format!("{f}: status kind {kind} has no Boolean value (only fmi2Terminated)")) as c_int
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: *mut c_void,
    kind: c_int,
    _value: *mut *const c_char,
) -> Fmi2Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check("fmi2GetStringStatus", legal::STATUS) { return s as c_int; }
                i.error(&format!("fmi2GetStringStatus: status kind {kind} has no String value")) as c_int
            })
        })
    }
}
