//! The live instances and FMU states of this library, shared by both C APIs: what an
//! fmi2Component / fmi3Instance points to (a [`Handle`] around any model's instance), the
//! registries every pointer is checked against before it is dereferenced, the panic guard
//! around every call, and the release of the model descriptions when the library is unloaded.

use crate::fmi::instance::{Phase, Status};
use crate::fmi::live::LiveInstance;
use std::any::Any;
use std::collections::BTreeSet;
use std::ffi::{CString, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The C status codes both APIs share (fmi2OK = fmi3OK = 0, fmi2Error = fmi3Error = 3).
pub(crate) const ERROR: c_int = Status::Error as c_int;
pub(crate) const OK: c_int = Status::Ok as c_int;

/// What fmi2Component points to.
pub(crate) struct Handle {
    pub(crate) model: Box<dyn LiveInstance>,
    /// Strings returned by fmi2GetString stay valid until the next call.
    pub(crate) strings: Vec<CString>,
    /// What the API layer keeps with the instance (FMI 3: the master's callbacks; FMI 2: none).
    pub(crate) api_data: Option<Box<dyn Any + Send>>,
}

/// `with!(handle, i => body)`: `body` with `i` the handle's instance.
macro_rules! with_instance {
    ($h:expr, $i:ident => $body:expr) => {{
        let $i: &mut dyn $crate::fmi::live::LiveInstance = &mut *$h.model;
        $body
    }};
}

pub(crate) use with_instance as with;

/// Addresses of the live instances and FMU states this library made: a pointer not in its set
/// (NULL, freed, or never ours) is refused before it is dereferenced. The count beside the set
/// lets the check of an empty registry (BUSY, nearly always) skip the lock: every FMI call
/// checks BUSY, and a Model Exchange plant makes three calls per RK4 stage.
pub(crate) struct Registry(Mutex<BTreeSet<usize>>, AtomicUsize);

/// Removals from any registry so far: a thread's remembered check (below) holds while this
/// has not moved.
static REMOVALS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// The last pointer this thread found in INSTANCES, and REMOVALS then: the same instance
    /// called again (three calls per RK4 stage of a Model Exchange plant) is not looked up again.
    static LAST_FOUND: std::cell::Cell<(usize, usize)> = const { std::cell::Cell::new((0, usize::MAX)) };
}

impl Registry {
    const fn new() -> Self {
        Registry(Mutex::new(BTreeSet::new()), AtomicUsize::new(0))
    }
    fn set(&self) -> std::sync::MutexGuard<'_, BTreeSet<usize>> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
    pub(crate) fn add(&self, p: *mut c_void) {
        let mut set = self.set();
        set.insert(p as usize);
        self.1.store(set.len(), Ordering::Release);
    }
    pub(crate) fn remove(&self, p: *mut c_void) -> bool {
        let mut set = self.set();
        let removed = set.remove(&(p as usize));
        REMOVALS.fetch_add(1, Ordering::AcqRel);
        self.1.store(set.len(), Ordering::Release);
        removed
    }
    pub(crate) fn contains(&self, p: *mut c_void) -> bool {
        // (An instance is used by one thread at a time: its own adds and removes are seen.)
        self.1.load(Ordering::Acquire) > 0 && self.set().contains(&(p as usize))
    }
    /// [`Registry::contains`] for INSTANCES, remembering the last instance found by this thread
    /// until anything is removed from any registry.
    pub(crate) fn contains_instance(&self, p: *mut c_void) -> bool {
        let removals = REMOVALS.load(Ordering::Acquire);
        if p.is_null() {
            return false;
        }
        if LAST_FOUND.with(|l| l.get()) == (p as usize, removals) {
            return true;
        }
        let found = self.contains(p);
        if found {
            LAST_FOUND.with(|l| l.set((p as usize, removals)));
        }
        found
    }
}

pub(crate) static INSTANCES: Registry = Registry::new();
pub(crate) static STATES: Registry = Registry::new();
/// Instances inside an FMI 3 intermediate-update callback: only the intermediate Get and Set
/// reach them (served without touching the instance, which its fmi3DoStep holds).
pub(crate) static BUSY: Registry = Registry::new();

/// What frees the exported models' descriptions (given by the library's top at the first
/// instantiation: the runtime names no model).
static RELEASE: std::sync::OnceLock<unsafe fn()> = std::sync::OnceLock::new();

/// Have `release` run when the library is unloaded with no instance or state alive (the first
/// call's function is kept).
pub(crate) fn on_unload(release: unsafe fn()) {
    let _ = RELEASE.set(release);
}

/// Run when the library is unloaded (dlclose) or the process exits: free the model descriptions
/// if no instance is alive, so that loading and unloading the FMU for every run loses nothing.
extern "C" fn release_statics() {
    // try_lock: at process exit another thread may still be inside a call; then keep everything.
    let (Ok(mut instances), Ok(mut states)) = (INSTANCES.0.try_lock(), STATES.0.try_lock()) else {
        return;
    };
    if instances.is_empty() && states.is_empty() {
        // SAFETY: no instance or state is alive, and the library's code is being unloaded: no
        // reference to a description is used after this.
        if let Some(release) = RELEASE.get() {
            unsafe { release() };
        }
        // An emptied BTreeSet keeps its root node.
        drop(std::mem::take(&mut *instances));
        drop(std::mem::take(&mut *states));
        INSTANCES.1.store(0, Ordering::Release);
        STATES.1.store(0, Ordering::Release);
    }
}

// The cleanup runs when the library is unloaded, on every platform: an ELF destructor (Linux
// and the other ELF systems), a __cxa_atexit handler tied to this image (macOS: dlclose runs
// it), DllMain's process detach (Windows).
#[cfg(all(unix, not(target_vendor = "apple")))]
#[used]
#[unsafe(link_section = ".fini_array")]
static RELEASE_STATICS: extern "C" fn() = release_statics;

#[cfg(target_vendor = "apple")]
mod apple_cleanup {
    use std::ffi::{c_int, c_void};
    unsafe extern "C" {
        static __dso_handle: u8;
        fn __cxa_atexit(f: extern "C" fn(*mut c_void), arg: *mut c_void, dso: *const u8) -> c_int;
    }
    extern "C" fn run(_: *mut c_void) {
        super::release_statics();
    }
    extern "C" fn register() {
        // SAFETY: __dso_handle identifies this image; the handler runs at its unload.
        unsafe { __cxa_atexit(run, std::ptr::null_mut(), &raw const __dso_handle) };
    }
    #[used]
    #[unsafe(link_section = "__DATA,__mod_init_func")]
    static REGISTER: extern "C" fn() = register;
}

/// Windows: release the statics when the DLL is unloaded by FreeLibrary (not at process exit,
/// where `reserved` is non-NULL and other threads may have been stopped inside a call). A TLS
/// callback sees the same notifications as DllMain without being an export of the DLL.
#[cfg(windows)]
mod windows_cleanup {
    use std::ffi::c_void;
    extern "system" fn on_notify(_module: *mut c_void, reason: u32, reserved: *mut c_void) {
        const DLL_PROCESS_DETACH: u32 = 0;
        if reason == DLL_PROCESS_DETACH && reserved.is_null() {
            super::release_statics();
        }
    }
    #[used]
    #[unsafe(link_section = ".CRT$XLB")]
    static ON_NOTIFY: extern "system" fn(*mut c_void, u32, *mut c_void) = on_notify;
}

/// The number of live instances in this process (for leak tests).
pub fn live_instances() -> usize {
    INSTANCES.set().len()
}

/// The number of live FMU states in this process (for leak tests).
pub fn live_states() -> usize {
    STATES.set().len()
}

/// Free the instance behind `c` (fmi2FreeInstance, fmi3FreeInstance). NULL, an instance freed
/// before, or a pointer that is not ours: nothing to free. One inside a callback of its own step
/// is in use: not freed.
///
/// # Safety
/// `c` is NULL or a pointer the master got from this library's instantiate functions.
pub(crate) unsafe fn free_instance(c: *mut c_void) {
    if BUSY.contains(c) || !INSTANCES.remove(c) {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: created by Box::into_raw at instantiation and still registered, so not freed.
        drop(unsafe { Box::from_raw(c as *mut Handle) });
    }));
}

/// Run `f` on the instance behind `c`, catching panics.
pub(crate) unsafe fn guarded(c: *mut c_void, f: impl FnOnce(&mut Handle) -> c_int) -> c_int {
    if !INSTANCES.contains_instance(c) || BUSY.contains(c) {
        // NULL, freed or foreign: there is no instance to log through. Busy in a callback of
        // its own step: the instance is in use.
        return ERROR;
    }
    // SAFETY: a non-NULL fmi2Component is a Handle created by fmi2Instantiate and not yet freed
    // (the master's obligation); it is used by one thread at a time.
    let h = unsafe { &mut *(c as *mut Handle) };
    match catch_unwind(AssertUnwindSafe(|| f(h))) {
        Ok(s) => s,
        Err(_) => {
            with!(h, i => { let _ = i.error("internal error (panic caught); the instance is unusable"); i.set_phase(Phase::Error); });
            ERROR
        }
    }
}
