//! The FMI 3.0 C API of the same library: every function of the standard's headers (Model
//! Exchange, Co-Simulation, and Scheduled Execution refused), over the same instances as the
//! FMI 2 API (src/fmi: the registries, the panic guard, the model chosen by the token).
//! Only raw pointers here; the state machine is fmi/instance.rs, whose messages name the FMI 3
//! functions in an instance made through this API.
//!
//! What FMI 3 adds on top: Float64 arrays (`states`, `actuators`, value references after the
//! scalars) expanded to their elements; Enumerations through fmi3Get/SetInt64; the
//! intermediate update (at each internal step the FMU calls the master back; the master may
//! then read the intermediate outputs and set the intermediate inputs, served from the step's
//! own values without touching the busy instance); early return where a step fails; adjoint
//! derivatives from the directional ones.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::export::catalogue::new_model;
use crate::fmi::Described;
use crate::fmi::component::Intermediate;
use crate::fmi::description3::time_vr;
use crate::fmi::ffi::{cstring, null_error, slice, slice_mut, text};
use crate::fmi::instance::{Sink, Status, legal};
use crate::fmi::live::LiveInstance;
use crate::fmi::registry::{BUSY, ERROR, Handle, INSTANCES, OK, free_instance, guarded, with};
use crate::fmi::shared::symbol;
use crate::fmi::shared::{derivatives_as, output_derivatives_as, transition_symbol};
use crate::fmi::variables::{Causality, Store, Value, VarType};
use crate::fmi_schema::api::Api;
use std::collections::BTreeMap;
use std::ffi::{c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

type Fmi3Status = c_int;

pub use crate::fmi_schema::fmi3_types::{IntermediateUpdate, LogMessage};

/// What an FMI 3 master passed at instantiation.
#[derive(Clone, Copy)]
pub struct Callbacks {
    env: usize,
    logger: Option<LogMessage>,
    intermediate: Option<IntermediateUpdate>,
    early_return_allowed: bool,
}

/// The master's logMessage (FMI 3 passes no instance name and no format).
struct Sink3 {
    logger: Option<LogMessage>,
    env: usize,
}

impl Sink for Sink3 {
    fn log(&self, _instance: &str, status: Status, category: &str, message: &str) {
        if let Some(logger) = self.logger {
            let (c, m) = (cstring(category), cstring(message));
            // SAFETY: the master's C function, live CStrings.
            unsafe {
                logger(
                    self.env as *mut c_void,
                    status as c_int,
                    c.as_ptr(),
                    m.as_ptr(),
                )
            };
        }
    }
}

/// An instance inside its intermediate-update callback: where its step's values are.
#[derive(Clone, Copy)]
struct Slot {
    /// The step's store (a `*mut Store` as an address: only dereferenced on the stepping
    /// thread, inside the callback, while fmi3DoStep does not use it).
    store: usize,
    desc: &'static Described,
    settable: bool,
    env: usize,
    logger: Option<LogMessage>,
}

static SLOTS: Mutex<BTreeMap<usize, Slot>> = Mutex::new(BTreeMap::new());

fn slot(c: *mut c_void) -> Option<Slot> {
    SLOTS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .get(&(c as usize))
        .copied()
}

/// The intermediate update as the component calls it: publish the step's values, call the
/// master back, withdraw them.
struct Relay {
    key: usize,
    callback: IntermediateUpdate,
    desc: &'static Described,
    settable: bool,
    env: usize,
    logger: Option<LogMessage>,
}

impl Intermediate for Relay {
    fn active(&self) -> bool {
        true
    }
    fn at(&mut self, t: f64, store: &mut Store, finished: bool) {
        let s = Slot {
            store: store as *mut Store as usize,
            desc: self.desc,
            settable: self.settable,
            env: self.env,
            logger: self.logger,
        };
        SLOTS
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(self.key, s);
        BUSY.add(self.key as *mut c_void);
        let (mut early, mut early_time) = (false, t);
        // SAFETY: the master's callback; it may call fmi3Get/SetFloat64 on this instance, which
        // reach the store through the slot only.
        unsafe {
            (self.callback)(
                self.env as *mut c_void,
                t,
                self.settable,
                true,
                finished,
                false,
                &mut early,
                &mut early_time,
            )
        };
        BUSY.remove(self.key as *mut c_void);
        SLOTS
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .remove(&self.key);
    }
}

fn slot_error(s: &Slot, message: &str) -> Fmi3Status {
    Sink3 {
        logger: s.logger,
        env: s.env,
    }
    .log("", Status::Error, "logStatusError", message);
    ERROR
}

/// The scalar variables behind value references: an array's elements in its place.
fn expand<'a>(desc: &Described, vrs: &'a [u32]) -> std::borrow::Cow<'a, [u32]> {
    let n = desc.info.variables.len();
    if vrs.iter().all(|&vr| (vr as usize) < n) {
        // Scalars only (the usual call): no copy.
        return std::borrow::Cow::Borrowed(vrs);
    }
    let mut out = Vec::with_capacity(vrs.len());
    for &vr in vrs {
        match (vr as usize)
            .checked_sub(n)
            .and_then(|k| desc.info.arrays.get(k))
        {
            Some(a) => out.extend(a.elements.iter().map(|&i| i as u32)),
            None => out.push(vr),
        }
    }
    std::borrow::Cow::Owned(out)
}

/// fmi3GetFloat64 / fmi3SetFloat64 inside the intermediate-update callback.
unsafe fn intermediate_access(
    c: *mut c_void,
    f: &str,
    vrs: &[u32],
    get: Option<&mut [f64]>,
    set: Option<&[f64]>,
) -> Fmi3Status {
    let Some(s) = slot(c) else {
        return ERROR;
    };
    let info = &s.desc.info;
    let expanded = expand(s.desc, vrs);
    let elements: &[u32] = &expanded;
    let n = get.as_ref().map_or(set.map_or(0, |v| v.len()), |v| v.len());
    if elements.len() != n {
        return slot_error(
            &s,
            &format!(
                "{f}: nValues is {n}, the value references stand for {} values",
                elements.len()
            ),
        );
    }
    for &e in elements {
        let i = e as usize;
        let ok = info.intermediate.contains(&i)
            && (get.is_some() || (s.settable && info.variables[i].causality == Causality::Input));
        if !ok {
            let what = info
                .variables
                .get(i)
                .map_or(format!("value reference {e}"), |v| v.name.clone());
            return slot_error(
                &s,
                &format!(
                    "{f} in intermediate update mode: {what} cannot be {} now (the variables \
                     marked intermediateUpdate=\"true\" can: outputs read, inputs set when the \
                     FMU asks for them)",
                    if get.is_some() { "read" } else { "set" }
                ),
            );
        }
    }
    // SAFETY: the slot is published only while its step is inside the callback, on this
    // thread; fmi3DoStep does not touch the store until the callback returns.
    let store = unsafe { &mut *(s.store as *mut Store) };
    if let Some(out) = get {
        for (o, &e) in out.iter_mut().zip(elements) {
            *o = store.real(e as usize);
        }
        return OK;
    }
    let values = set.unwrap_or(&[]);
    for (&v, &e) in values.iter().zip(elements) {
        let var = &info.variables[e as usize];
        if !v.is_finite() || var.min.is_some_and(|m| v < m) || var.max.is_some_and(|m| v > m) {
            return slot_error(
                &s,
                &format!(
                    "{f}: {} = {v} refused: expected a finite number in [{}, {}]",
                    var.name,
                    var.min.unwrap_or(f64::NEG_INFINITY),
                    var.max.unwrap_or(f64::INFINITY)
                ),
            );
        }
    }
    for (&v, &e) in values.iter().zip(elements) {
        store.set_real(e as usize, v);
    }
    OK
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// The resources folder of an FMI 3 resourcePath (a path, not a URI; NULL: none).
fn resources_of(path: Option<String>, sink: &dyn Sink, name: &str) -> Option<std::path::PathBuf> {
    let p = std::path::PathBuf::from(path?);
    if p.as_os_str().is_empty() {
        return None;
    }
    if !p.exists() {
        sink.log(
            name,
            Status::Warning,
            "logStatusWarning",
            &format!(
                "resourcePath {} does not exist (an inverse FMU then runs its built-in default case)",
                p.display()
            ),
        );
        return None;
    }
    Some(p)
}

unsafe fn instantiate(
    function: &str,
    instance_name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    logging_on: bool,
    callbacks: Callbacks,
    model_exchange: bool,
) -> *mut c_void {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let sink = Sink3 {
            logger: callbacks.logger,
            env: callbacks.env,
        };
        // SAFETY: NUL-terminated strings from the master, or NULL.
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let fail = |sink: &dyn Sink, msg: &str| {
            sink.log(&name, Status::Error, "logStatusError", msg);
            std::ptr::null_mut::<c_void>()
        };
        if name.is_empty() {
            return fail(&sink, &format!("{function}: instanceName is empty or NULL"));
        }
        let Some(token) = (unsafe { text(token) }) else {
            return fail(&sink, &format!("{function}: instantiationToken is NULL"));
        };
        let resources = resources_of(unsafe { text(resource_path) }, &sink, &name);
        let model = match new_model(
            function,
            "instantiationToken",
            &name,
            Box::new(sink),
            logging_on,
            &token,
            resources.as_deref(),
            model_exchange,
        ) {
            Ok(m) => m,
            Err((sink, e)) => return fail(sink.as_ref(), &e),
        };
        let mut handle = Handle {
            model,
            strings: Vec::new(),
            api_data: Some(Box::new(callbacks)),
        };
        with!(handle, i => i.set_api(Api::Fmi3));
        let p = Box::into_raw(Box::new(handle)) as *mut c_void;
        INSTANCES.add(p);
        p
    }));
    r.unwrap_or(std::ptr::null_mut())
}

impl Handle {
    fn callbacks(&self) -> Callbacks {
        self.api_data
            .as_ref()
            .and_then(|d| d.downcast_ref::<Callbacks>())
            .copied()
            .unwrap_or(Callbacks {
                env: 0,
                logger: None,
                intermediate: None,
                early_return_allowed: false,
            })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    env: *mut c_void,
    log_message: Option<LogMessage>,
) -> *mut c_void {
    let cb = Callbacks {
        env: env as usize,
        logger: log_message,
        intermediate: None,
        early_return_allowed: false,
    };
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            instance_name,
            token,
            resource_path,
            logging_on,
            cb,
            true,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    early_return_allowed: bool,
    _required_intermediate: *const u32,
    _n_required: usize,
    env: *mut c_void,
    log_message: Option<LogMessage>,
    intermediate_update: Option<IntermediateUpdate>,
) -> *mut c_void {
    if event_mode_used {
        let sink = Sink3 {
            logger: log_message,
            env: env as usize,
        };
        sink.log(
            "",
            Status::Error,
            "logStatusError",
            "fmi3InstantiateCoSimulation: eventModeUsed = true, but this FMU has no event mode \
             (hasEventMode=\"false\": it has no events); instantiate with eventModeUsed = false",
        );
        return std::ptr::null_mut();
    }
    let cb = Callbacks {
        env: env as usize,
        logger: log_message,
        intermediate: intermediate_update,
        early_return_allowed,
    };
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            instance_name,
            token,
            resource_path,
            logging_on,
            cb,
            false,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    env: *mut c_void,
    log_message: Option<LogMessage>,
    _clock_update: *const c_void,
    _lock: *const c_void,
    _unlock: *const c_void,
) -> *mut c_void {
    Sink3 {
        logger: log_message,
        env: env as usize,
    }
    .log(
        "",
        Status::Error,
        "logStatusError",
        "fmi3InstantiateScheduledExecution: this FMU offers no Scheduled Execution (it has no \
         clocks); instantiate it for Co-Simulation or Model Exchange",
    );
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: *mut c_void) {
    unsafe { free_instance(c) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: *mut c_void,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3SetDebugLogging";
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                let Some(ptrs) = slice(categories, n) else { return null_error(i, f, "categories"); };
                let mut cats = Vec::with_capacity(n);
                for &p in ptrs {
                    match text(p) { Some(t) => cats.push(t), None => return null_error(i, f, "a category") }
                }
                i.set_debug_logging(logging_on, &cats) as c_int
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3EnterInitializationMode";
                if let Err(s) = i.check(f, legal::SETUP) { return s as c_int; }
                let stop = stop_time_defined.then_some(stop_time);
                match i.setup_experiment(start_time, stop) {
                    Status::Ok => i.enter_initialization() as c_int,
                    s => s as c_int,
                }
            })
        })
    }
}

transition_symbol!(
    fmi3ExitInitializationMode,
    legal::EXIT_INIT,
    exit_initialization
);
transition_symbol!(fmi3Terminate, legal::TERMINATE, terminate);
transition_symbol!(fmi3Reset, legal::RESET, reset);

/// A function for something this FMU does not have (clocks, configuration, event mode in
/// Co-Simulation): an error saying so, once the instance is known.
unsafe fn absent(c: *mut c_void, f: &str, why: &str) -> Fmi3Status {
    unsafe {
        guarded(
            c,
            |h| with!(h, i => i.error(&format!("{f}: {why}")) as c_int),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(c: *mut c_void) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3EnterEventMode";
                if !i.model_exchange() {
                    return i.error(&format!("{f}: this Co-Simulation FMU has no event mode (hasEventMode=\"false\")")) as c_int;
                }
                if let Err(s) = i.check_me(f, legal::ENTER_EVENT) { return s as c_int; }
                i.enter_event_mode() as c_int
            })
        })
    }
}

const NO_CLOCKS: &str = "this FMU has no clocks (it has no events: clocks are not needed)";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: *mut c_void) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3EnterConfigurationMode",
            "this FMU has no structural parameters",
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: *mut c_void) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3ExitConfigurationMode",
            "this FMU has no structural parameters",
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: *mut c_void) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3EvaluateDiscreteStates",
            "not provided (providesEvaluateDiscreteStates=\"false\"; the FMU has no discrete states)",
        )
    }
}

macro_rules! no_clock_fn {
    ($fname:ident, $($arg:ident : $ty:ty),*) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: *mut c_void, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe { absent(c, stringify!($fname), NO_CLOCKS) }
        }
    };
}

no_clock_fn!(fmi3GetClock, _vr: *const u32, _n: usize, _v: *mut bool);
no_clock_fn!(fmi3SetClock, _vr: *const u32, _n: usize, _v: *const bool);
no_clock_fn!(fmi3GetIntervalDecimal, _vr: *const u32, _n: usize, _i: *mut f64, _q: *mut c_int);
no_clock_fn!(fmi3GetIntervalFraction, _vr: *const u32, _n: usize, _counter: *mut u64, _r: *mut u64, _q: *mut c_int);
no_clock_fn!(fmi3GetShiftDecimal, _vr: *const u32, _n: usize, _s: *mut f64);
no_clock_fn!(fmi3GetShiftFraction, _vr: *const u32, _n: usize, _counter: *mut u64, _r: *mut u64);
no_clock_fn!(fmi3SetIntervalDecimal, _vr: *const u32, _n: usize, _i: *const f64);
no_clock_fn!(fmi3SetIntervalFraction, _vr: *const u32, _n: usize, _counter: *const u64, _r: *const u64);
no_clock_fn!(fmi3SetShiftDecimal, _vr: *const u32, _n: usize, _s: *const f64);
no_clock_fn!(fmi3SetShiftFraction, _vr: *const u32, _n: usize, _counter: *const u64, _r: *const u64);
no_clock_fn!(fmi3ActivateModelPartition, _clock: u32, _t: f64);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: *mut c_void,
    _vr: u32,
    _n: *mut usize,
) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3GetNumberOfVariableDependencies",
            "not provided (providesPerElementDependencies=\"false\"): the model description's ModelStructure lists each output's dependencies",
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: *mut c_void,
    _dependent: u32,
    _element_of_dependent: *mut usize,
    _independents: *mut u32,
    _element_of_independents: *mut usize,
    _kinds: *mut c_int,
    _n: usize,
) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3GetVariableDependencies",
            "not provided (providesPerElementDependencies=\"false\"): the model description's ModelStructure lists each output's dependencies",
        )
    }
}

/// Get values of `types` for `vrs` (arrays expanded), checking nValues.
fn get_values(
    i: &mut dyn crate::fmi::live::LiveInstance,
    f: &str,
    types: &[VarType],
    vrs: &[u32],
    n_values: usize,
) -> Result<Vec<Value>, c_int> {
    i.check(f, legal::GET).map_err(|s| s as c_int)?;
    let elements = expand(i.described(), vrs);
    if elements.len() != n_values {
        return Err(i.error(&format!(
            "{f}: nValues is {n_values}, the value references stand for {} values",
            elements.len()
        )) as c_int);
    }
    let time = time_vr(&i.described().info);
    if types == [VarType::Real] && elements.contains(&time) {
        // The independent variable: the instance's time, the others as usual.
        let mut out = Vec::with_capacity(elements.len());
        for &e in elements.iter() {
            if e == time {
                out.push(Value::Real(i.current_time()));
            } else {
                out.extend(i.get(f, types, &[e]).map_err(|s| s as c_int)?);
            }
        }
        return Ok(out);
    }
    i.get(f, types, &elements).map_err(|s| s as c_int)
}

/// Set values of `types` for `vrs` (arrays expanded), checking nValues.
fn set_values(
    i: &mut dyn crate::fmi::live::LiveInstance,
    f: &str,
    types: &[VarType],
    vrs: &[u32],
    n_values: usize,
    value: &dyn Fn(usize) -> Value,
) -> c_int {
    if let Err(s) = i.check(f, legal::SET) {
        return s as c_int;
    }
    let elements = expand(i.described(), vrs);
    if elements.len() != n_values {
        return i.error(&format!(
            "{f}: nValues is {n_values}, the value references stand for {} values",
            elements.len()
        )) as c_int;
    }
    if let [VarType::Real] = types {
        // Float64: the short path for inputs (the values are Value::Real).
        let vals: Vec<f64> = (0..n_values).map(|k| value(k).real()).collect();
        return i.set_reals(f, &elements, &vals) as c_int;
    }
    i.set(f, types, &elements, value) as c_int
}

macro_rules! getter {
    ($fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        getter!(#[unsafe(no_mangle)] pub extern "C" $fname, $cty, $types, $conv);
    };
    (#[$attr:meta] $vis:vis extern "C" $fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        #[$attr]
        $vis unsafe extern "C" fn $fname(
            c: *mut c_void,
            vr: *const u32,
            nvr: usize,
            value: *mut $cty,
            n_values: usize,
        ) -> Fmi3Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        let f = stringify!($fname);
                        let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, n_values)) else {
                            return null_error(i, f, "valueReferences or values");
                        };
                        match get_values(i, f, &$types, vrs, n_values) {
                            Ok(vals) => {
                                let conv = $conv;
                                for (o, v) in out.iter_mut().zip(vals) {
                                    match conv(&v) {
                                        Ok(x) => *o = x,
                                        Err(e) => return i.error(&format!("{f}: {e}")) as c_int,
                                    }
                                }
                                OK
                            }
                            Err(s) => s,
                        }
                    })
                })
            }
        }
    };
}

macro_rules! setter {
    ($fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        setter!(#[unsafe(no_mangle)] pub extern "C" $fname, $cty, $types, $conv);
    };
    (#[$attr:meta] $vis:vis extern "C" $fname:ident, $cty:ty, $types:expr, $conv:expr) => {
        #[$attr]
        $vis unsafe extern "C" fn $fname(
            c: *mut c_void,
            vr: *const u32,
            nvr: usize,
            value: *const $cty,
            n_values: usize,
        ) -> Fmi3Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        let f = stringify!($fname);
                        let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(value, n_values)) else {
                            return null_error(i, f, "valueReferences or values");
                        };
                        let conv = $conv;
                        set_values(i, f, &$types, vrs, n_values, &|k| conv(&vals[k]))
                    })
                })
            }
        }
    };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        if BUSY.contains(c) {
            let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, n_values)) else {
                return ERROR;
            };
            return intermediate_access(c, "fmi3GetFloat64", vrs, Some(out), None);
        }
        fmi3_get_float64(c, vr, nvr, value, n_values)
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        if BUSY.contains(c) {
            let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(value, n_values)) else {
                return ERROR;
            };
            return intermediate_access(c, "fmi3SetFloat64", vrs, None, Some(vals));
        }
        fmi3_set_float64(c, vr, nvr, value, n_values)
    }
}

// Float64 outside an intermediate update: not exported (fmi3Get/SetFloat64 dispatch here).
getter!(#[inline] extern "C" fmi3_get_float64, f64, [VarType::Real], |v: &Value| Ok::<
    f64,
    String,
>(
    v.real()
));
setter!(#[inline] extern "C" fmi3_set_float64, f64, [VarType::Real], |v: &f64| {
    Value::Real(*v)
});
getter!(fmi3GetInt32, i32, [VarType::Integer], |v: &Value| Ok::<
    i32,
    String,
>(
    v.integer()
));
setter!(fmi3SetInt32, i32, [VarType::Integer], |v: &i32| {
    Value::Integer(*v)
});
getter!(
    fmi3GetInt64,
    i64,
    [VarType::Enumeration("")],
    |v: &Value| Ok::<i64, String>(i64::from(v.integer()))
);
setter!(fmi3SetInt64, i64, [VarType::Enumeration("")], |v: &i64| {
    // Out of i32 range: an item that cannot exist (the enumeration check refuses it).
    Value::Integer(i32::try_from(*v).unwrap_or(i32::MIN))
});
getter!(fmi3GetBoolean, bool, [VarType::Boolean], |v: &Value| Ok::<
    bool,
    String,
>(
    v.boolean()
));
setter!(fmi3SetBoolean, bool, [VarType::Boolean], |v: &bool| {
    Value::Boolean(*v)
});

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut *const c_char,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            let strings = &mut h.strings;
            with!(h, i => {
                let f = "fmi3GetString";
                let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(value, n_values)) else {
                    return null_error(i, f, "valueReferences or values");
                };
                match get_values(i, f, &[VarType::String], vrs, n_values) {
                    Ok(vals) => {
                        strings.clear();
                        for v in vals { strings.push(cstring(v.text())); }
                        for (o, s) in out.iter_mut().zip(strings.iter()) { *o = s.as_ptr(); }
                        OK
                    }
                    Err(s) => s,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const *const c_char,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3SetString";
                let (Some(vrs), Some(ptrs)) = (slice(vr, nvr), slice(value, n_values)) else {
                    return null_error(i, f, "valueReferences or values");
                };
                let mut vals = Vec::with_capacity(n_values);
                for &p in ptrs {
                    match text(p) { Some(t) => vals.push(Value::String(t)), None => return null_error(i, f, "a string value") }
                }
                set_values(i, f, &[VarType::String], vrs, n_values, &|k| vals[k].clone())
            })
        })
    }
}

/// Get/Set of a type this FMU has no variables of: nothing to do for none, else an error.
unsafe fn no_such_type(c: *mut c_void, f: &str, nvr: usize, vr: *const u32) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if nvr == 0 {
                    return match i.check(f, legal::GET | legal::SET) { Ok(()) => OK, Err(s) => s as c_int };
                }
                let first = slice(vr, nvr).and_then(|v| v.first().copied());
                i.error(&format!(
                    "{f}: value reference {} is not a variable of this type: this FMU's variables are \
                     Float64, Int32, Enumeration (fmi3Get/SetInt64), Boolean and String",
                    first.map_or("(NULL)".to_string(), |v| v.to_string())
                )) as c_int
            })
        })
    }
}

macro_rules! absent_type {
    ($get:ident, $set:ident, $cty:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: *mut c_void,
            vr: *const u32,
            nvr: usize,
            _value: *mut $cty,
            _n_values: usize,
        ) -> Fmi3Status {
            unsafe { no_such_type(c, stringify!($get), nvr, vr) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: *mut c_void,
            vr: *const u32,
            nvr: usize,
            _value: *const $cty,
            _n_values: usize,
        ) -> Fmi3Status {
            unsafe { no_such_type(c, stringify!($set), nvr, vr) }
        }
    };
}

absent_type!(fmi3GetFloat32, fmi3SetFloat32, f32);
absent_type!(fmi3GetInt8, fmi3SetInt8, i8);
absent_type!(fmi3GetUInt8, fmi3SetUInt8, u8);
absent_type!(fmi3GetInt16, fmi3SetInt16, i16);
absent_type!(fmi3GetUInt16, fmi3SetUInt16, u16);
absent_type!(fmi3GetUInt32, fmi3SetUInt32, u32);
absent_type!(fmi3GetUInt64, fmi3SetUInt64, u64);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    _sizes: *mut usize,
    _value: *mut *const u8,
    _n_values: usize,
) -> Fmi3Status {
    unsafe { no_such_type(c, "fmi3GetBinary", nvr, vr) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    _sizes: *const usize,
    _value: *const *const u8,
    _n_values: usize,
) -> Fmi3Status {
    unsafe { no_such_type(c, "fmi3SetBinary", nvr, vr) }
}

// FMU state: the FMI 2 bodies (fmi2/abi.rs), under the FMI 3 names.

crate::fmi::shared::fmu_state_symbols!(
    fmi3GetFMUState,
    fmi3SetFMUState,
    fmi3FreeFMUState,
    fmi3SerializedFMUStateSize,
    fmi3SerializeFMUState,
    fmi3DeserializeFMUState
);

/// fmi3GetDirectionalDerivative / fmi3GetAdjointDerivative: scalar knowns and unknowns, so the
/// seed and sensitivity counts must match them; then the FMI 2 body.
#[allow(clippy::too_many_arguments)]
unsafe fn derivatives3(
    c: *mut c_void,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
    adjoint: bool,
    f: &str,
) -> Fmi3Status {
    let (seeds, sens) = if adjoint { (nu, nk) } else { (nk, nu) };
    if n_seed != seeds || n_sensitivity != sens {
        return unsafe {
            guarded(c, |h| {
                with!(h, i => i.error(&format!(
                    "{f}: nSeed {n_seed} and nSensitivity {n_sensitivity} must be {seeds} and {sens} (the knowns and unknowns are scalars)"
                )) as c_int)
            })
        };
    }
    unsafe { derivatives_as(c, unknowns, nu, knowns, nk, seed, sensitivity, adjoint, f) }
}

symbol!(fmi3GetDirectionalDerivative(c: *mut c_void, unknowns: *const u32, nu: usize, knowns: *const u32, nk: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) => derivatives3(c, unknowns, nu, knowns, nk, seed, n_seed, sensitivity, n_sensitivity, false));

symbol!(fmi3GetAdjointDerivative(c: *mut c_void, unknowns: *const u32, nu: usize, knowns: *const u32, nk: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) => derivatives3(c, unknowns, nu, knowns, nk, seed, n_seed, sensitivity, n_sensitivity, true));

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(c: *mut c_void) -> Fmi3Status {
    unsafe {
        absent(
            c,
            "fmi3EnterStepMode",
            "this FMU has no event mode (hasEventMode=\"false\"): it enters step mode at fmi3ExitInitializationMode",
        )
    }
}

symbol!(fmi3GetOutputDerivatives(c: *mut c_void, vr: *const u32, nvr: usize, order: *const i32, value: *mut f64, n_values: usize) => output_derivatives_as(c, vr, nvr, order, value, n_values, "valueReferences, orders or values"));

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: *mut c_void,
    t: f64,
    h: f64,
    _no_set_prior: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    unsafe {
        guarded(c, |hd| {
            let cb = hd.callbacks();
            with!(hd, i => {
                let f = "fmi3DoStep";
                if let Err(s) = i.check(f, legal::DO_STEP) { return s as c_int; }
                let (Some(ev), Some(term), Some(early), Some(last)) = (
                    event_handling_needed.as_mut(),
                    terminate_simulation.as_mut(),
                    early_return.as_mut(),
                    last_successful_time.as_mut(),
                ) else {
                    return null_error(i, f, "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime");
                };
                let desc = i.described();
                let out = match cb.intermediate {
                    Some(callback) if !desc.info.intermediate.is_empty() => {
                        let settable = desc
                            .info
                            .intermediate
                            .iter()
                            .any(|&k| desc.info.variables[k].causality == Causality::Input);
                        let mut relay = Relay {
                            key: c as usize,
                            callback,
                            desc,
                            settable,
                            env: cb.env,
                            logger: cb.logger,
                        };
                        i.do_step_with(t, h, &mut relay, cb.early_return_allowed)
                    }
                    _ => i.do_step_with(t, h, &mut crate::fmi::component::NoIntermediate, cb.early_return_allowed),
                };
                *ev = false;
                *term = out.terminate;
                *early = out.early_return;
                *last = out.last_successful_time;
                out.status as c_int
            })
        })
    }
}

// Model Exchange (NpsAuv only; a Co-Simulation instance refuses these with a message).

macro_rules! me_simple {
    ($fname:ident, $mask:expr, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: *mut c_void) -> Fmi3Status {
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

me_simple!(
    fmi3EnterContinuousTimeMode,
    legal::EVENT_MODE,
    enter_continuous_time_mode
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: *mut c_void,
    update_needed: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_defined: *mut bool,
    next_time: *mut f64,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3UpdateDiscreteStates";
                if let Err(s) = i.check_me(f, legal::EVENT_MODE) { return s as c_int; }
                let (Some(a), Some(b), Some(cn), Some(d), Some(e), Some(t)) = (
                    update_needed.as_mut(), terminate.as_mut(), nominals_changed.as_mut(),
                    values_changed.as_mut(), next_defined.as_mut(), next_time.as_mut(),
                ) else {
                    return null_error(i, f, "an output argument");
                };
                match i.new_discrete_states() {
                    Ok(ev) => {
                        *a = ev.new_discrete_states_needed;
                        *b = ev.terminate_simulation;
                        *cn = ev.nominals_changed;
                        *d = ev.values_changed;
                        *e = ev.next_event_time.is_some();
                        *t = ev.next_event_time.unwrap_or(0.0);
                        OK
                    }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: *mut c_void,
    _no_set_prior: bool,
    enter_event_mode: *mut bool,
    terminate_simulation: *mut bool,
) -> Fmi3Status {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let f = "fmi3CompletedIntegratorStep";
                if let Err(s) = i.check_me(f, legal::CONTINUOUS_MODE) { return s as c_int; }
                let (Some(e), Some(t)) = (enter_event_mode.as_mut(), terminate_simulation.as_mut()) else {
                    return null_error(i, f, "enterEventMode or terminateSimulation");
                };
                match i.completed_integrator_step() {
                    Ok((ev, term)) => { *e = ev; *t = term; OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

crate::fmi::shared::me_symbols!(
    fmi3SetTime,
    fmi3SetContinuousStates,
    fmi3GetContinuousStateDerivatives,
    fmi3GetContinuousStates,
    fmi3GetNominalsOfContinuousStates,
    fmi3GetEventIndicators
);

macro_rules! me_count {
    ($fname:ident, $count:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: *mut c_void, n: *mut usize) -> Fmi3Status {
            unsafe {
                guarded(c, |h| {
                    with!(h, i => {
                        let f = stringify!($fname);
                        if let Err(s) = i.check_me(f, legal::ALWAYS) { return s as c_int; }
                        let Some(n) = n.as_mut() else { return null_error(i, f, "the count"); };
                        *n = $count(&*i);
                        OK
                    })
                })
            }
        }
    };
}

me_count!(fmi3GetNumberOfContinuousStates, |i: &dyn LiveInstance| i
    .state_count());
me_count!(fmi3GetNumberOfEventIndicators, |_i: &dyn LiveInstance| {
    0usize
});
