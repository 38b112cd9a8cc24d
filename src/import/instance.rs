//! A typed, safe API over an imported FMU: [`Fmu::open`] unpacks, parses and loads; an
//! [`Instance`] follows the FMI state machine in its methods, collects the FMU's log messages,
//! and frees itself on drop (the library unloads when the last instance and the Fmu are gone).

use super::archive::{MAX_UNPACKED, TempDir, unpack};
pub use super::binding::StepEnd;
use super::binding::{Binding, Call, Experiment};
use super::binding2::Fmi2Binding;
use super::binding3::Fmi3Binding;
use super::description::ModelDescription;
use super::library::{Api, Api3, Callbacks, CsApi, EventInfo, Me3Api, MeApi};
use super::platform::{platform_binary, platform_binary3};
pub use super::remote::Isolation;
use super::remote::RemoteBinding;
use super::wire::Mode;
use crate::error::ImportError;
use crate::fmi_schema::api::Func;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Instances alive in this process (for leak tests).
pub static LIVE_INSTANCES: AtomicUsize = AtomicUsize::new(0);

/// An opened FMU: its unpacked files, description and loaded binary.
pub struct Fmu {
    pub md: ModelDescription,
    /// The FMI 2.0 functions every FMU exports (None for an FMI 3.0 FMU).
    api: Option<Arc<Api>>,
    /// An FMI 3.0 FMU's common and Co-Simulation functions.
    api3: Option<Arc<Api3>>,
    /// An FMI 3.0 FMU's Model Exchange functions, or why they could not be loaded.
    me3: Result<Arc<Me3Api>, String>,
    /// The interfaces' functions, or why they could not be loaded (an error only when used).
    cs: Result<Arc<CsApi>, String>,
    me: Result<Arc<MeApi>, String>,
    dir: Arc<TempDir>,
    /// Where set, every instance runs in a process of its own (remote.rs); the binary is not
    /// loaded into this one.
    isolation: Option<Isolation>,
}

/// Whether an instance in event mode may return early from a step (FMI 3's earlyReturnAllowed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum EarlyReturn {
    Allowed,
    Not,
}

/// The FMI 2.0 interface an instance is made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// A log message from an instance.
#[derive(Clone, Debug, PartialEq)]
pub struct LogMessage {
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// What an instance's log callbacks write to (their component environment). `sink` comes first:
/// the C logger (src/import/logger.c) finds it there to hand over the formatted text.
#[repr(C)]
struct LogContext {
    sink: crate::fmi_schema::fmi2_types::FixedLogger,
    messages: Mutex<Vec<LogMessage>>,
    echo: bool,
}

impl LogContext {
    fn new(echo: bool) -> Box<LogContext> {
        Box::new(LogContext {
            sink: logger,
            messages: Mutex::new(Vec::new()),
            echo,
        })
    }
}

unsafe extern "C" {
    /// The C-variadic fmi2CallbackLogger of src/import/logger.c: formats the message with its
    /// arguments and calls the environment's `sink` with the text.
    fn invsim_import_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// [`invsim_import_logger`] as the callback type the FMU is given (the same function pointer:
/// the FMU calls it C-variadic, as the standard declares it).
fn variadic_logger() -> crate::fmi_schema::fmi2_types::FixedLogger {
    let f: crate::fmi_schema::fmi2_types::VariadicLogger = invsim_import_logger;
    // SAFETY: both are C function pointers of one size; the FMU calls it with the variadic
    // convention it was defined with (fmi2CallbackLogger), never through the fixed type.
    unsafe {
        std::mem::transmute::<
            crate::fmi_schema::fmi2_types::VariadicLogger,
            crate::fmi_schema::fmi2_types::FixedLogger,
        >(f)
    }
}

/// Where every log message of an instance arrives as text: from the C logger (FMI 2, the message
/// formatted with its arguments) or from the FMI 3 logMessage (text already).
unsafe extern "C" fn logger(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogContext this module passed at instantiation; it outlives the
    // instance. The strings are NUL-terminated C strings or NULL.
    let ctx = unsafe { &*(env as *const LogContext) };
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let m = LogMessage {
        status,
        category: text(category),
        message: text(message),
    };
    if ctx.echo {
        eprintln!("[{}] {}", m.category, m.message);
    }
    if let Ok(mut v) = ctx.messages.lock() {
        v.push(m);
    }
}

/// The FMI 3 logMessage passed to every FMI 3 FMU (the same context as [`logger`]).
unsafe extern "C" fn logger3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: as for `logger`; FMI 3 sends the message as text, not a format.
    unsafe { logger(env, std::ptr::null(), status, category, message) }
}

use crate::fmi_schema::fmi2_types::status::WARNING;

// The C runtime's allocator, which every Rust program on these platforms links already.
unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// fmi2CallbackAllocateMemory: zeroed memory from the C runtime, as the standard asks
/// (FMUs from Modelica and bond-graph tools refuse to instantiate without it). A request for
/// nothing returns NULL, which the standard allows.
unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    if n == 0 || size == 0 {
        return std::ptr::null_mut();
    }
    // SAFETY: calloc checks n * size for overflow and returns NULL on failure.
    unsafe { calloc(n, size) }
}

/// fmi2CallbackFreeMemory: gives back what [`allocate_memory`] returned (NULL is ignored).
unsafe extern "C" fn free_memory(p: *mut c_void) {
    if !p.is_null() {
        // SAFETY: p came from calloc through allocate_memory.
        unsafe { free(p) }
    }
}

impl Fmu {
    /// Open an .fmu: unpack it safely, parse and validate its description, load its binary.
    pub fn open(path: &Path) -> Result<Fmu, ImportError> {
        Self::open_with_limit(path, MAX_UNPACKED)
    }

    /// [`Fmu::open`] with a limit on the unpacked size \[bytes\].
    pub fn open_with_limit(path: &Path, limit: u64) -> Result<Fmu, ImportError> {
        Self::load(path, unpack(path, limit)?)
    }

    /// An FMU another process unpacked into `dir` (an isolated FMU's process: the importer that
    /// started it unpacked the .fmu and removes the folder).
    pub fn open_unpacked(dir: &Path) -> Result<Fmu, ImportError> {
        Self::load(dir, TempDir::borrowed(dir))
    }

    /// The FMU unpacked in `dir` (from `path`, for messages): its description read, its binary
    /// loaded.
    fn load(path: &Path, dir: TempDir) -> Result<Fmu, ImportError> {
        let md_path = dir.path.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path).map_err(|_| ImportError::Archive {
            path: path.to_path_buf(),
            message: "no modelDescription.xml at the root of the archive".into(),
        })?;
        let md = ModelDescription::parse(&xml)?;
        let cs_id = md.cs.as_ref().map(|c| c.model_identifier.clone());
        let me_id = md.me.as_ref().map(|c| c.model_identifier.clone());
        if let (Some(a), Some(b)) = (&cs_id, &me_id)
            && a != b
        {
            return Err(ImportError::Description(format!(
                "the CoSimulation ({a}) and ModelExchange ({b}) modelIdentifiers differ: this \
                 importer loads one binary per FMU"
            )));
        }
        let id = cs_id.or(me_id).unwrap_or_default();
        if md.fmi_version.starts_with("3.") {
            let lib = platform_binary3(&dir.path, &id);
            missing_binary(path, &dir.path, &lib)?;
            let api3 = Api3::load(&lib)?;
            let me3 = if md.me.is_some() {
                Me3Api::load(&lib).map(Arc::new).map_err(|e| e.to_string())
            } else {
                Err(format!(
                    "{} does not offer Model Exchange (no ModelExchange element)",
                    md.model_name
                ))
            };
            let fmi2 = format!("{} is an FMI 3.0 FMU: no FMI 2 functions", md.model_name);
            return Ok(Fmu {
                cs: Err(fmi2.clone()),
                me: Err(fmi2),
                me3,
                md,
                api: None,
                api3: Some(Arc::new(api3)),
                dir: Arc::new(dir),
                isolation: None,
            });
        }
        let lib = platform_binary(&dir.path, &id);
        missing_binary(path, &dir.path, &lib)?;
        let api = Api::load(&lib)?;
        let group = |offered: bool, what: &str| {
            if offered {
                Ok(())
            } else {
                Err(format!("{} does not offer {what}", md.model_name))
            }
        };
        let cs = group(md.cs.is_some(), "Co-Simulation")
            .and_then(|_| CsApi::load(&lib).map_err(|e| e.to_string()))
            .map(Arc::new);
        let me = group(md.me.is_some(), "Model Exchange")
            .and_then(|_| MeApi::load(&lib).map_err(|e| e.to_string()))
            .map(Arc::new);
        Ok(Fmu {
            md,
            api: Some(Arc::new(api)),
            api3: None,
            me3: Err("an FMI 2.0 FMU".into()),
            cs,
            me,
            dir: Arc::new(dir),
            isolation: None,
        })
    }

    /// Open an .fmu whose instances each run in a process of their own (`iso`): unpacked and
    /// its description read here, its binary loaded only in those processes, so that a crash,
    /// an abort or a hang in the FMU ends the run with an error instead of taking this process
    /// down.
    pub fn open_isolated(path: &Path, iso: Isolation) -> Result<Fmu, ImportError> {
        let dir = unpack(path, MAX_UNPACKED)?;
        let xml = std::fs::read_to_string(dir.path.join("modelDescription.xml")).map_err(|_| {
            ImportError::Archive {
                path: path.to_path_buf(),
                message: "no modelDescription.xml at the root of the archive".into(),
            }
        })?;
        let md = ModelDescription::parse(&xml)?;
        let id = md
            .cs
            .as_ref()
            .map(|c| c.model_identifier.clone())
            .or(md.me.as_ref().map(|m| m.model_identifier.clone()))
            .unwrap_or_default();
        let lib = if md.fmi_version.starts_with("3.") {
            platform_binary3(&dir.path, &id)
        } else {
            platform_binary(&dir.path, &id)
        };
        missing_binary(path, &dir.path, &lib)?;
        let not_here = || "the binary is loaded in the FMU's own process (--isolate)".to_string();
        Ok(Fmu {
            md,
            api: None,
            api3: None,
            me3: Err(not_here()),
            cs: Err(not_here()),
            me: Err(not_here()),
            dir: Arc::new(dir),
            isolation: Some(iso),
        })
    }

    /// An instance in the FMU's own process (an FMU opened with [`Fmu::open_isolated`]).
    fn instantiate_remote(
        &self,
        mode: Mode,
        name: &str,
        echo: bool,
    ) -> Result<Instance, ImportError> {
        let iso = self
            .isolation
            .as_ref()
            .ok_or_else(|| ImportError::Usage("not an isolated FMU".into()))?;
        match mode {
            Mode::CoSimulation => {
                self.md.co_simulation()?;
            }
            Mode::ModelExchange if self.md.me.is_none() => {
                return Err(ImportError::Usage(format!(
                    "{} does not offer Model Exchange (no ModelExchange element)",
                    self.md.model_name
                )));
            }
            _ => {}
        }
        let api = if self.md.fmi_version.starts_with("3.") {
            crate::fmi_schema::api::Api::Fmi3
        } else {
            crate::fmi_schema::api::Api::Fmi2
        };
        let b = RemoteBinding::spawn(
            iso,
            &self.dir.path,
            &self.md.model_name,
            api,
            mode,
            name,
            echo,
        )?;
        LIVE_INSTANCES.fetch_add(1, Ordering::SeqCst);
        Ok(Instance {
            name: name.to_string(),
            relay: None,
            b: Box::new(b),
            _dir: self.dir.clone(),
            // The component lives in the other process; the binding never reads this pointer.
            c: std::ptr::dangling_mut::<c_void>(),
            ctx: LogContext::new(echo),
            _callbacks: Box::new(no_callbacks()),
            strings: Vec::new(),
            saved: std::ptr::null_mut(),
            experiment: Experiment::default(),
        })
    }

    /// What the description declares of the optional capabilities, for an instance of Model
    /// Exchange (`me`) or Co-Simulation.
    fn declared(&self, me: bool) -> super::binding::Declared {
        match (me, &self.md.me, &self.md.cs) {
            (true, Some(m), _) => super::binding::Declared {
                state: m.get_set_state,
                directional: m.directional_derivative,
                ..Default::default()
            },
            (false, _, Some(c)) => super::binding::Declared {
                state: c.get_set_state,
                directional: c.directional_derivative,
                input_derivatives: c.interpolate_inputs,
                output_derivatives: c.max_output_derivative_order > 0,
            },
            _ => Default::default(),
        }
    }

    /// The unpacked folder (valid while this Fmu or one of its instances lives).
    pub fn dir(&self) -> &Path {
        &self.dir.path
    }

    /// A new Co-Simulation instance.
    pub fn instantiate(
        &self,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance, ImportError> {
        self.instantiate_for(Interface::CoSimulation, name, logging_on, echo)
    }

    /// A new instance for `interface`.
    pub fn instantiate_for(
        &self,
        interface: Interface,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance, ImportError> {
        if self.isolation.is_some() {
            let mode = match interface {
                Interface::CoSimulation => Mode::CoSimulation,
                Interface::ModelExchange => Mode::ModelExchange,
            };
            return self.instantiate_remote(mode, name, echo);
        }
        let usage = |m: &String| ImportError::Usage(m.clone());
        if let Some(api3) = &self.api3 {
            if interface == Interface::ModelExchange {
                let me3 = self.me3.clone().map_err(|m| usage(&m))?;
                return self.instantiate3_me(api3.clone(), me3, name, logging_on, echo);
            }
            return self.instantiate3(api3.clone(), name, logging_on, echo, false, None);
        }
        let api = self
            .api
            .clone()
            .ok_or_else(|| usage(&"no FMI 2 functions".to_string()))?;
        let (cs, me) = match interface {
            Interface::CoSimulation => {
                self.md.co_simulation()?;
                (Some(self.cs.clone().map_err(|m| usage(&m))?), None)
            }
            Interface::ModelExchange => (None, Some(self.me.clone().map_err(|m| usage(&m))?)),
        };
        let ctx = LogContext::new(echo);
        let callbacks = Box::new(Callbacks {
            logger: Some(variadic_logger()),
            allocate_memory: Some(allocate_memory),
            free_memory: Some(free_memory),
            step_finished: None,
            component_environment: &*ctx as *const LogContext as *mut c_void,
        });
        let cname = CString::new(name)
            .map_err(|_| ImportError::Usage("instance name contains NUL".into()))?;
        let guid = CString::new(self.md.guid.clone()).unwrap_or_default();
        let uri = CString::new(file_uri(&self.dir.path.join("resources"))).unwrap_or_default();
        // SAFETY: all pointers are live for the call; the callbacks and their environment are
        // kept by the Instance for its whole life.
        let call = |logging: bool| {
            // SAFETY: all pointers are live for the call; the callbacks and their environment
            // are kept by the Instance for its whole life.
            unsafe {
                (api.instantiate)(
                    cname.as_ptr(),
                    match interface {
                        Interface::ModelExchange => 0,
                        Interface::CoSimulation => 1,
                    },
                    guid.as_ptr(),
                    uri.as_ptr(),
                    &*callbacks,
                    0,
                    c_int::from(logging),
                )
            }
        };
        let mut c = call(logging_on);
        if c.is_null() && !logging_on && ctx.messages.lock().is_ok_and(|m| m.is_empty()) {
            // Many FMUs log nothing with logging off, not even why they refuse: ask again with
            // logging on, so that the error says what the FMU said.
            c = call(true);
            if !c.is_null() {
                // SAFETY: c was just returned by fmi2Instantiate; set logging back off.
                unsafe { (api.set_debug_logging)(c, 0, 0, std::ptr::null()) };
            }
        }
        if c.is_null() {
            return Err(refused(name, "fmi2Instantiate", &ctx));
        }
        LIVE_INSTANCES.fetch_add(1, Ordering::SeqCst);
        Ok(Instance {
            name: name.to_string(),
            relay: None,
            b: Box::new(Fmi2Binding {
                declared: self.declared(me.is_some()),
                api,
                cs,
                me,
            }),
            _dir: self.dir.clone(),
            c,
            ctx,
            _callbacks: callbacks,
            strings: Vec::new(),
            saved: std::ptr::null_mut(),
            experiment: Experiment::default(),
        })
    }

    /// An FMI 3.0 Co-Simulation instance (no event mode, no early return, no intermediate
    /// update: the master steps it as an FMI 2 one).
    /// A Co-Simulation instance of an FMI 3.0 FMU that provides intermediate update, with this
    /// importer's intermediate-update callback: values can then be relayed from its intermediate
    /// outputs, or into its intermediate inputs, at every intermediate point
    /// ([`Instance::relay_outputs`], [`Instance::relay_inputs`]).
    pub fn instantiate_relaying(&self, name: &str) -> Result<Instance, ImportError> {
        if self.isolation.is_some() {
            return Err(ImportError::Usage(format!(
                "{}: intermediate update (--intermediate) calls back into invsim from inside \
                 the FMU's step, which an isolated FMU cannot (run without --isolate)",
                self.md.model_name
            )));
        }
        match &self.api3 {
            Some(api3) if !self.md.fmi3_intermediate.is_empty() => {
                self.instantiate3(api3.clone(), name, false, false, true, None)
            }
            _ => Err(ImportError::Usage(format!(
                "{} provides no FMI 3 intermediate update",
                self.md.model_name
            ))),
        }
    }

    /// An FMI 3.0 Model Exchange instance.
    fn instantiate3_me(
        &self,
        api3: Arc<Api3>,
        me3: Arc<Me3Api>,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance, ImportError> {
        let ctx = LogContext::new(echo);
        let cname = CString::new(name)
            .map_err(|_| ImportError::Usage("instance name contains NUL".into()))?;
        let token = CString::new(self.md.guid.clone()).unwrap_or_default();
        let resources = CString::new(self.resources3()).unwrap_or_default();
        // SAFETY: all pointers are live for the call; the log context is kept by the Instance.
        let c = unsafe {
            (me3.instantiate_model_exchange)(
                cname.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                logging_on,
                &*ctx as *const LogContext as *mut c_void,
                Some(logger3),
            )
        };
        if c.is_null() {
            return Err(refused(name, "fmi3InstantiateModelExchange", &ctx));
        }
        LIVE_INSTANCES.fetch_add(1, Ordering::SeqCst);
        Ok(Instance {
            name: name.to_string(),
            relay: None,
            b: Box::new(Fmi3Binding {
                api: api3,
                declared: self.declared(true),
                types: Arc::new(self.md.fmi3_types.clone()),
                elements: Arc::new(self.md.fmi3_elements.clone()),
                me: Some(me3),
            }),
            _dir: self.dir.clone(),
            c,
            ctx,
            _callbacks: Box::new(no_callbacks()),
            strings: Vec::new(),
            saved: std::ptr::null_mut(),
            experiment: Experiment::default(),
        })
    }

    /// FMI 3's resource path: the resources folder with a trailing separator, not a URI.
    fn resources3(&self) -> String {
        let mut resources = self.dir.path.join("resources").display().to_string();
        resources.push(std::path::MAIN_SEPARATOR);
        resources
    }

    /// An FMI 3.0 Co-Simulation instance that leaves its events to the master
    /// (eventModeUsed, and earlyReturnAllowed where it might return early and `early_return`
    /// allows it): see [`Instance::do_step_events`].
    pub fn instantiate_event_mode(
        &self,
        name: &str,
        early_return: bool,
    ) -> Result<Instance, ImportError> {
        let cs = self.md.co_simulation()?;
        if self.isolation.is_some() && cs.event_mode {
            return self.instantiate_remote(
                Mode::Events {
                    early: early_return,
                },
                name,
                false,
            );
        }
        match &self.api3 {
            Some(api3) if cs.event_mode => {
                let early = if early_return {
                    EarlyReturn::Allowed
                } else {
                    EarlyReturn::Not
                };
                self.instantiate3(api3.clone(), name, false, false, false, Some(early))
            }
            _ => Err(ImportError::Usage(format!(
                "{} has no event mode in Co-Simulation (it is FMI 3's hasEventMode, which {} does not declare)",
                self.md.model_name, self.md.model_name
            ))),
        }
    }

    fn instantiate3(
        &self,
        api3: Arc<Api3>,
        name: &str,
        logging_on: bool,
        echo: bool,
        relaying: bool,
        event_mode: Option<EarlyReturn>,
    ) -> Result<Instance, ImportError> {
        let cs = self.md.co_simulation()?;
        let early_return = event_mode == Some(EarlyReturn::Allowed) && cs.early_return;
        let event_mode = event_mode.is_some();
        let ctx = LogContext::new(echo);
        let relay = relaying.then(|| {
            Box::new(Relay {
                api: api3.clone(),
                instance: std::sync::atomic::AtomicPtr::new(std::ptr::null_mut()),
                outputs: Mutex::new(Vec::new()),
                inputs: Mutex::new(Vec::new()),
                out_of_step: std::sync::atomic::AtomicBool::new(false),
                log: 0,
            })
        });
        let mut relay = relay;
        if let Some(r) = relay.as_mut() {
            r.log = &*ctx as *const LogContext as usize;
        }
        let (callback, relay_env) = match &relay {
            Some(r) => (
                relay_update as *const c_void,
                &**r as *const Relay as *mut c_void,
            ),
            None => (std::ptr::null(), std::ptr::null_mut()),
        };
        let cname = CString::new(name)
            .map_err(|_| ImportError::Usage("instance name contains NUL".into()))?;
        let token = CString::new(self.md.guid.clone()).unwrap_or_default();
        let resources = CString::new(self.resources3()).unwrap_or_default();
        // SAFETY: all pointers are live for the call; the log context is kept by the Instance.
        let c = unsafe {
            (api3.instantiate_co_simulation)(
                cname.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                logging_on,
                event_mode,
                early_return,
                std::ptr::null(),
                0,
                // One environment for both callbacks: a relaying instance's is its Relay, whose
                // logger finds the log context there.
                if relaying {
                    relay_env
                } else {
                    &*ctx as *const LogContext as *mut c_void
                },
                Some(if relaying { relay_logger } else { logger3 }),
                callback,
            )
        };
        if c.is_null() {
            return Err(refused(name, "fmi3InstantiateCoSimulation", &ctx));
        }
        LIVE_INSTANCES.fetch_add(1, Ordering::SeqCst);
        let callbacks = Box::new(no_callbacks());
        if let Some(r) = &relay {
            r.instance.store(c, Ordering::Release);
        }
        Ok(Instance {
            name: name.to_string(),
            relay,
            b: Box::new(Fmi3Binding {
                api: api3,
                declared: self.declared(false),
                types: Arc::new(self.md.fmi3_types.clone()),
                elements: Arc::new(self.md.fmi3_elements.clone()),
                me: None,
            }),
            _dir: self.dir.clone(),
            c,
            ctx,
            _callbacks: callbacks,
            strings: Vec::new(),
            saved: std::ptr::null_mut(),
            experiment: Experiment::default(),
        })
    }
}

/// FMI 3 takes no fmi2CallbackFunctions: an empty set, kept by the instance like FMI 2's.
fn no_callbacks() -> Callbacks {
    Callbacks {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// An FMU without this host's binary: an error naming the .fmu, the file expected and the
/// platforms it has.
fn missing_binary(fmu: &Path, dir: &Path, lib: &Path) -> Result<(), ImportError> {
    if lib.exists() {
        return Ok(());
    }
    let mut has: Vec<String> = std::fs::read_dir(dir.join("binaries"))
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    has.sort();
    let rel = lib.strip_prefix(dir).unwrap_or(lib).display().to_string();
    Err(ImportError::Archive {
        path: fmu.to_path_buf(),
        message: format!(
            "the FMU has no binary for this platform: expected {}; {}",
            rel.replace('\\', "/"),
            if has.is_empty() {
                "it has no binaries at all (a source-only FMU is not compiled by invsim)"
                    .to_string()
            } else {
                format!("it has binaries for {}", has.join(", "))
            }
        ),
    })
}

/// An instantiation that returned NULL, with what the FMU logged.
fn refused(name: &str, function: &'static str, ctx: &LogContext) -> ImportError {
    let log = ctx.messages.lock().map(|v| v.clone()).unwrap_or_default();
    ImportError::Call {
        instance: name.to_string(),
        function,
        status: "NULL",
        log: log.iter().map(|m| format!("; {}", m.message)).collect(),
    }
}

/// A file URI for a local folder: `file:///tmp/x`, and on Windows `file:///C:/x` (forward
/// slashes; spaces and other reserved bytes percent-encoded).
pub fn file_uri(path: &Path) -> String {
    let text = path.display().to_string().replace('\\', "/");
    let mut out = String::from("file://");
    if !text.starts_with('/') {
        out.push('/');
    }
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~:".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Values passed from one FMI 3 instance's intermediate updates to another's, in order: (time,
/// the values).
pub type RelayQueue = Arc<Mutex<std::collections::VecDeque<(f64, Vec<f64>)>>>;

/// The intermediate-update callback's environment.
struct Relay {
    api: Arc<Api3>,
    instance: std::sync::atomic::AtomicPtr<c_void>,
    /// Read these at every intermediate point into the queue.
    outputs: Mutex<Vec<(Vec<u32>, RelayQueue)>>,
    /// Set these from the queue's front whenever the FMU asks for inputs.
    inputs: Mutex<Vec<(Vec<u32>, RelayQueue)>>,
    /// A value came at another time than asked, or a call failed.
    out_of_step: std::sync::atomic::AtomicBool,
    /// The instance's log context (the logger shares this environment).
    log: usize,
}

/// The logMessage of a relaying instance: its environment is the Relay.
unsafe extern "C" fn relay_logger(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the instance's Relay, whose log context lives as long as the instance.
    let r = unsafe { &*(env as *const Relay) };
    unsafe { logger3(r.log as *mut c_void, status, category, message) }
}

/// fmi3IntermediateUpdateCallback of a relaying instance (no panic leaves it).
unsafe extern "C" fn relay_update(
    env: *mut c_void,
    t: f64,
    set_requested: bool,
    get_allowed: bool,
    _step_finished: bool,
    _can_return_early: bool,
    _early_return_requested: *mut bool,
    _early_return_time: *mut f64,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the instance's Relay, boxed, alive as long as the instance.
    let r = unsafe { &*(env as *const Relay) };
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let c = r.instance.load(Ordering::Acquire);
        if c.is_null() {
            return;
        }
        let fail = || r.out_of_step.store(true, Ordering::Release);
        if get_allowed && let Ok(outs) = r.outputs.lock() {
            for (vrs, q) in outs.iter() {
                let mut v = vec![0.0; vrs.len()];
                let n = vrs.len();
                // SAFETY: the FMU's own instance, inside its callback (intermediate outputs).
                let s = unsafe { (r.api.get_float64)(c, vrs.as_ptr(), n, v.as_mut_ptr(), n) };
                match q.lock() {
                    Ok(mut q) if s <= WARNING => q.push_back((t, v)),
                    _ => fail(),
                }
            }
        }
        if set_requested && let Ok(ins) = r.inputs.lock() {
            for (vrs, q) in ins.iter() {
                let next = q.lock().ok().and_then(|mut q| q.pop_front());
                match next {
                    Some((tq, v)) if (tq - t).abs() <= 1e-9 * t.abs().max(1.0) => {
                        let n = vrs.len();
                        // SAFETY: as above (intermediate inputs, when the FMU asks).
                        let s = unsafe { (r.api.set_float64)(c, vrs.as_ptr(), n, v.as_ptr(), n) };
                        if s > WARNING {
                            fail();
                        }
                    }
                    _ => fail(),
                }
            }
        }
    }));
}

/// One instance. Not Sync; Send because the FMU must allow stepping from another thread.
pub struct Instance {
    pub name: String,
    /// FMI 3 intermediate update: what the callback relays (its environment; None: no callback).
    relay: Option<Box<Relay>>,
    /// The functions of the FMU's FMI version.
    b: Box<dyn Binding>,
    _dir: Arc<TempDir>,
    c: *mut c_void,
    ctx: Box<LogContext>,
    _callbacks: Box<Callbacks>,
    strings: Vec<CString>,
    /// The FMU state kept by [`Instance::save_state`] (NULL: none).
    saved: *mut c_void,
    /// Start, stop and tolerance (FMI 3 passes them at initialisation).
    experiment: Experiment,
}

// SAFETY: the instance is used by one thread at a time (no Sync); FMI 2.0 allows an instance to
// be called from another thread than the one that created it, provided calls do not overlap.
unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        self.b.free(self.c, &mut self.saved);
        LIVE_INSTANCES.fetch_sub(1, Ordering::SeqCst);
    }
}

/// `$self.b.$method(&call, args...)`: a binding call on this live instance.
macro_rules! call {
    ($self:ident.$method:ident($($arg:expr),*)) => {{
        let check = |f: &'static str, s: c_int| $self.check(f, s);
        let k = Call {
            c: $self.c,
            name: &$self.name,
            check: &check,
        };
        $self.b.$method(&k, $($arg),*)
    }};
}

impl Instance {
    /// Keep the FMU's state (fmi2GetFMUstate into the one slot this instance keeps, reused from
    /// call to call), for [`Instance::restore_state`].
    pub fn save_state(&mut self) -> Result<(), ImportError> {
        let mut saved = self.saved;
        // `saved` is NULL or a state of this instance, which the FMU then overwrites.
        let r = call!(self.save_state(&mut saved));
        self.saved = saved;
        r
    }

    /// Put back the state kept by the last [`Instance::save_state`].
    pub fn restore_state(&mut self) -> Result<(), ImportError> {
        if self.saved.is_null() {
            return Err(ImportError::Usage(format!(
                "{}: no FMU state was saved",
                self.name
            )));
        }
        let saved = self.saved;
        call!(self.restore_state(saved))
    }

    /// The FMI API this instance is called through (whose names its messages use).
    pub fn api(&self) -> crate::fmi_schema::api::Api {
        self.b.api()
    }

    fn check(&self, function: &'static str, s: c_int) -> Result<c_int, ImportError> {
        if s <= WARNING {
            return Ok(s);
        }
        let log: String = self
            .ctx
            .messages
            .lock()
            .map(|v| {
                v.iter()
                    .rev()
                    .take(3)
                    .rev()
                    .map(|m| format!("; {}", m.message))
                    .collect()
            })
            .unwrap_or_default();
        Err(ImportError::Call {
            instance: self.name.clone(),
            function,
            status: self.b.api().status(s),
            log,
        })
    }

    /// Relay intermediate outputs `vrs` into `queue` at every intermediate point (a relaying
    /// instance only).
    pub fn relay_outputs(&mut self, vrs: Vec<u32>, queue: RelayQueue) -> Result<(), ImportError> {
        let r = self.relay.as_ref().ok_or_else(|| {
            ImportError::Usage(format!("{}: not instantiated for relaying", self.name))
        })?;
        r.outputs
            .lock()
            .map_err(|_| ImportError::Usage("relay lock".into()))?
            .push((vrs, queue));
        Ok(())
    }

    /// Set intermediate inputs `vrs` from `queue`'s front whenever the FMU asks (a relaying
    /// instance only).
    pub fn relay_inputs(&mut self, vrs: Vec<u32>, queue: RelayQueue) -> Result<(), ImportError> {
        let r = self.relay.as_ref().ok_or_else(|| {
            ImportError::Usage(format!("{}: not instantiated for relaying", self.name))
        })?;
        r.inputs
            .lock()
            .map_err(|_| ImportError::Usage("relay lock".into()))?
            .push((vrs, queue));
        Ok(())
    }

    /// Whether a relayed value came at another time than the FMU asked for it, or a relay call
    /// failed, since the last question.
    pub fn relay_out_of_step(&self) -> bool {
        self.relay
            .as_ref()
            .is_some_and(|r| r.out_of_step.swap(false, Ordering::AcqRel))
    }

    /// The log messages so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.ctx
            .messages
            .lock()
            .map(|v| v.clone())
            .unwrap_or_default()
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), ImportError> {
        self.setup_experiment_with(start, stop, None)
    }

    /// fmi2SetupExperiment with a relative tolerance for the FMU's own solver, where one is given.
    pub fn setup_experiment_with(
        &mut self,
        start: f64,
        stop: Option<f64>,
        tolerance: Option<f64>,
    ) -> Result<(), ImportError> {
        self.experiment = Experiment {
            start,
            stop,
            tolerance,
        };
        let e = self.experiment;
        call!(self.setup_experiment(&e))
    }
    pub fn enter_initialization_mode(&mut self) -> Result<(), ImportError> {
        let e = self.experiment;
        call!(self.enter_initialization(&e))
    }
    pub fn exit_initialization_mode(&mut self) -> Result<(), ImportError> {
        call!(self.exit_initialization())
    }
    pub fn terminate(&mut self) -> Result<(), ImportError> {
        call!(self.terminate())
    }
    pub fn reset(&mut self) -> Result<(), ImportError> {
        call!(self.reset())
    }
    /// One communication step, which must complete: an FMU that ends the simulation in it is an
    /// error here ([`Instance::do_step_or_end`] takes that as an end).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, ImportError> {
        match self.do_step_or_end(t, h)? {
            None => Ok(crate::fmi_schema::fmi2_types::status::OK),
            Some(last) => Err(ImportError::Usage(format!(
                "{}: the step from t = {t} s ended the simulation (the FMU asks to terminate; \
                 last successful time {last} s)",
                self.name
            ))),
        }
    }

    /// One communication step that the FMU may end the simulation in: `Ok(None)` when the step
    /// completed, `Ok(Some(t))` when the FMU ended the simulation (FMI 2: fmi2Discard with the
    /// fmi2Terminated status; FMI 3: terminateSimulation), `t` being its last successful time.
    pub fn do_step_or_end(&mut self, t: f64, h: f64) -> Result<Option<f64>, ImportError> {
        call!(self.do_step(t, h))
    }

    /// One step of an instance made with event mode ([`Fmu::instantiate_event_mode`]): where
    /// it ended, whether it needs event mode, and where it returned early.
    pub fn do_step_events(&mut self, t: f64, h: f64) -> Result<StepEnd, ImportError> {
        call!(self.do_step_events(t, h))
    }

    /// FMI 3 Co-Simulation: from event mode back to step mode.
    pub fn enter_step_mode(&mut self) -> Result<(), ImportError> {
        call!(self.enter_step_mode())
    }

    /// Model Exchange, in event mode: the discrete-state update until the FMU needs no new
    /// round or asks to terminate (at most `rounds` rounds; more is an error that says the
    /// events do not settle), returning the last event info (next time event, states changed,
    /// ...).
    pub fn event_iteration(&mut self, rounds: usize) -> Result<EventInfo, ImportError> {
        let mut changed = EventInfo::default();
        for _ in 0..rounds {
            let mut info = EventInfo::default();
            call!(self.new_discrete_states(&mut info))?;
            // Whether states or nominals changed in any round.
            changed.values_of_continuous_states_changed |= info.values_of_continuous_states_changed;
            changed.nominals_of_continuous_states_changed |=
                info.nominals_of_continuous_states_changed;
            if info.terminate_simulation != 0 || info.new_discrete_states_needed == 0 {
                info.values_of_continuous_states_changed =
                    changed.values_of_continuous_states_changed;
                info.nominals_of_continuous_states_changed =
                    changed.nominals_of_continuous_states_changed;
                return Ok(info);
            }
        }
        Err(ImportError::Usage(format!(
            "{}: the events do not settle: {} still asks for another round \
             (newDiscreteStatesNeeded) after {rounds} rounds",
            self.name,
            self.b.api().name(Func::UpdateDiscreteStates)
        )))
    }

    /// One round of fmi2NewDiscreteStates (fmi3UpdateDiscreteStates): what the FMU says of it.
    pub(crate) fn new_discrete_states(&mut self) -> Result<EventInfo, ImportError> {
        let mut info = EventInfo::default();
        call!(self.new_discrete_states(&mut info)).map(|_| info)
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), ImportError> {
        call!(self.get_event_indicators(z))
    }
    pub fn enter_event_mode(&mut self) -> Result<(), ImportError> {
        call!(self.enter_event_mode())
    }
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), ImportError> {
        call!(self.enter_continuous_time_mode())
    }
    /// (enter event mode, terminate simulation) after an integrator step.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), ImportError> {
        call!(self.completed_integrator_step())
    }
    pub fn set_time(&mut self, t: f64) -> Result<(), ImportError> {
        call!(self.set_time(t))
    }
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ImportError> {
        call!(self.set_continuous_states(x))
    }
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), ImportError> {
        call!(self.get_continuous_states(x))
    }
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), ImportError> {
        call!(self.get_derivatives(dx))
    }

    /// `out[k]` = the sum over j of `d(unknowns[k])/d(knowns[j]) * seed[j]`.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        call!(self.get_directional_derivative(unknowns, knowns, seed, out))
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> Result<Vec<f64>, ImportError> {
        let mut out = vec![0.0; vrs.len()];
        call!(self.get_real(vrs, &mut out)).map(|_| out)
    }
    pub fn get_integer(&mut self, vrs: &[u32]) -> Result<Vec<i64>, ImportError> {
        let mut out = vec![0; vrs.len()];
        call!(self.get_integer(vrs, &mut out)).map(|_| out)
    }
    pub fn get_boolean(&mut self, vrs: &[u32]) -> Result<Vec<bool>, ImportError> {
        let mut out = vec![false; vrs.len()];
        call!(self.get_boolean(vrs, &mut out)).map(|_| out)
    }
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, ImportError> {
        let mut out = vec![std::ptr::null::<c_char>(); vrs.len()];
        call!(self.get_string(vrs, &mut out))?;
        Ok(out
            .into_iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: a NUL-terminated string of the FMU's, valid until its next call.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }
    pub fn set_real(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), ImportError> {
        call!(self.set_real(vrs, v))
    }
    pub fn set_integer(&mut self, vrs: &[u32], v: &[i64]) -> Result<(), ImportError> {
        call!(self.set_integer(vrs, v))
    }
    pub fn set_boolean(&mut self, vrs: &[u32], v: &[bool]) -> Result<(), ImportError> {
        call!(self.set_boolean(vrs, v))
    }
    pub fn get_binary(&mut self, vrs: &[u32]) -> Result<Vec<Vec<u8>>, ImportError> {
        let mut out = vec![Vec::new(); vrs.len()];
        call!(self.get_binary(vrs, &mut out)).map(|_| out)
    }
    pub fn set_binary(&mut self, vrs: &[u32], v: &[Vec<u8>]) -> Result<(), ImportError> {
        call!(self.set_binary(vrs, v))
    }
    pub fn set_string(&mut self, vrs: &[u32], v: &[String]) -> Result<(), ImportError> {
        // Kept until the next call: an FMU may (wrongly) keep the pointers for a while.
        self.strings = v
            .iter()
            .map(|t| CString::new(t.replace('\0', " ")).unwrap_or_default())
            .collect();
        let ptrs: Vec<*const c_char> = self.strings.iter().map(|c| c.as_ptr()).collect();
        call!(self.set_string(vrs, &ptrs))
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        v: &[f64],
    ) -> Result<(), ImportError> {
        call!(self.set_real_input_derivatives(vrs, v))
    }
    pub fn get_real_output_derivatives(&mut self, vrs: &[u32]) -> Result<Vec<f64>, ImportError> {
        let mut out = vec![0.0; vrs.len()];
        call!(self.get_real_output_derivatives(vrs, &mut out)).map(|_| out)
    }
}
