//! The function bodies both C APIs share, each taking the calling API's function name for its
//! messages: FMU states (get, set, free, serialize),
//! directional derivatives and the Model Exchange state calls.

use super::ffi::{null_error, slice, slice_mut};
use super::registry::{OK, STATES, guarded, with};
use crate::fmi::instance::legal;
use std::any::Any;
use std::ffi::{c_int, c_void};

use crate::error::StateError;

pub(crate) type StateBox = Box<dyn Any + Send>;

/// Store a new snapshot in `*state`, or overwrite the registered one it points to.
pub(crate) unsafe fn put_state(state: *mut *mut c_void, snap: StateBox) -> Result<(), StateError> {
    // SAFETY: `state` is non-NULL (checked by the callers) and points to the master's variable.
    let old = unsafe { *state };
    if old.is_null() {
        let p = Box::into_raw(Box::new(snap)) as *mut c_void;
        STATES.add(p);
        unsafe { *state = p };
        Ok(())
    } else if STATES.contains(old) {
        // SAFETY: registered, so made by this library and not freed.
        unsafe { *(old as *mut StateBox) = snap };
        Ok(())
    } else {
        Err(StateError::Pointer(format!(
            "FMUstate {old:p} was not made by this FMU or has been freed"
        )))
    }
}

/// The snapshot behind a registered state pointer.
pub(crate) unsafe fn get_state<'a>(state: *mut c_void) -> Result<&'a StateBox, StateError> {
    if state.is_null() {
        Err(StateError::Pointer("FMUstate is NULL".into()))
    } else if STATES.contains(state) {
        // SAFETY: registered, so made by this library and not freed.
        Ok(unsafe { &*(state as *const StateBox) })
    } else {
        Err(StateError::Pointer(format!(
            "FMUstate {state:p} was not made by this FMU or has been freed"
        )))
    }
}

// The FMU state functions, shared by the FMI 2 and FMI 3 APIs (`f`: the calling function's name).

pub(crate) unsafe fn get_fmu_state_as(c: *mut c_void, state: *mut *mut c_void, f: &str) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, f, "FMUstate"); }
                match put_state(state, i.snapshot()) {
                    Ok(()) => OK,
                    Err(e) => i.error(&format!("{f}: {e}")) as c_int,
                }
            })
        })
    }
}

pub(crate) unsafe fn set_fmu_state_as(c: *mut c_void, state: *mut c_void, f: &str) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                match get_state(state) {
                    Ok(snap) => i.restore(snap.as_ref()) as c_int,
                    Err(e) => i.error(&format!("{f}: {e}")) as c_int,
                }
            })
        })
    }
}

pub(crate) unsafe fn free_fmu_state_as(c: *mut c_void, state: *mut *mut c_void, f: &str) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, f, "FMUstate"); }
                let p = *state;
                if p.is_null() {
                    return OK;
                }
                if !STATES.remove(p) {
                    return i.error(&format!("{f}: FMUstate {p:p} was not made by this FMU or has been freed")) as c_int;
                }
                // SAFETY: was registered, so made by this library; unregistered now, freed once.
                drop(Box::from_raw(p as *mut StateBox));
                *state = std::ptr::null_mut();
                OK
            })
        })
    }
}

pub(crate) unsafe fn serialized_size_as(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if size.is_null() { return null_error(i, f, "size"); }
                let snap = match get_state(state) { Ok(s) => s, Err(e) => return i.error(&format!("{f}: {e}")) as c_int };
                match i.serialize(snap.as_ref()) {
                    Ok(b) => { *size = b.len(); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

pub(crate) unsafe fn serialize_as(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if bytes.is_null() { return null_error(i, f, "serializedState"); }
                let snap = match get_state(state) { Ok(s) => s, Err(e) => return i.error(&format!("{f}: {e}")) as c_int };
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

pub(crate) unsafe fn deserialize_as(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::ALWAYS) { return s as c_int; }
                if state.is_null() { return null_error(i, f, "FMUstate"); }
                let Some(b) = slice(bytes, size) else { return null_error(i, f, "serializedState"); };
                match i.deserialize(b) {
                    Ok(snap) => match put_state(state, snap) {
                        Ok(()) => OK,
                        Err(e) => i.error(&format!("{f}: {e}")) as c_int,
                    },
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

/// fmi2GetRealOutputDerivatives / fmi3GetOutputDerivatives: `n_values` values (FMI 3 passes
/// the count; FMI 2's is `n`) of scalar outputs `vr`, of the orders `order`, into `value`;
/// `arrays` names the three arrays as the API does.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn output_derivatives_as(
    c: *mut c_void,
    vr: *const u32,
    n: usize,
    order: *const c_int,
    value: *mut f64,
    n_values: usize,
    arrays: &str,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::OUTPUT_DERIVATIVES) { return s as c_int; }
                if n_values != n {
                    return i.error(&format!("{f}: nValues {n_values} must equal nValueReferences {n} (scalar outputs only)")) as c_int;
                }
                let (Some(vrs), Some(ord), Some(out)) = (slice(vr, n), slice(order, n), slice_mut(value, n)) else {
                    return null_error(i, f, arrays);
                };
                match i.output_derivatives(vrs, ord) {
                    Ok(v) => { out.copy_from_slice(&v); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

/// Directional (`adjoint` false: `out[k]` = sum over j of d(unknown k)/d(known j) seed[j]) or
/// adjoint (`out[j]` = sum over k of seed[k] d(unknown k)/d(known j)) derivatives, for the FMI 2
/// and FMI 3 functions; `seed` and `out` hold as many values as the knowns and unknowns say.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn derivatives_as(
    c: *mut c_void,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    out: *mut f64,
    adjoint: bool,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check(f, legal::GET) { return s as c_int; }
                let (n_seed, n_out) = if adjoint { (nu, nk) } else { (nk, nu) };
                let (Some(u), Some(k), Some(sd), Some(out)) =
                    (slice(unknowns, nu), slice(knowns, nk), slice(seed, n_seed), slice_mut(out, n_out))
                else {
                    return null_error(i, f, "an array");
                };
                let r = if adjoint { i.adjoint(u, k, sd) } else { i.directional(u, k, sd) };
                match r {
                    Ok(v) => { out.copy_from_slice(&v); OK }
                    Err(s) => s as c_int,
                }
            })
        })
    }
}

pub(crate) unsafe fn set_time_as(c: *mut c_void, time: f64, f: &str) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check_me(f, legal::SET_TIME) { return s as c_int; }
                i.set_time(time) as c_int
            })
        })
    }
}

pub(crate) unsafe fn set_continuous_states_as(
    c: *mut c_void,
    x: *const f64,
    nx: usize,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check_me(f, legal::CONTINUOUS_MODE) { return s as c_int; }
                let Some(x) = slice(x, nx) else { return null_error(i, f, "x"); };
                i.set_continuous_states(x) as c_int
            })
        })
    }
}

/// The state-sized arrays a Model Exchange master reads.
#[derive(Clone, Copy)]
pub(crate) enum MeArray {
    Derivatives,
    States,
    Nominals,
}

pub(crate) unsafe fn me_array_as(
    c: *mut c_void,
    out: *mut f64,
    n: usize,
    which: MeArray,
    f: &str,
) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                let mask = match which {
                    MeArray::Nominals => legal::GET_NOMINALS,
                    _ => legal::GET_STATES,
                };
                if let Err(s) = i.check_me(f, mask) { return s as c_int; }
                let Some(out) = slice_mut(out, n) else { return null_error(i, f, "the array"); };
                (match which {
                    MeArray::Derivatives => i.derivatives(out),
                    MeArray::States => i.continuous_states(out),
                    MeArray::Nominals => i.nominals(out),
                }) as c_int
            })
        })
    }
}

pub(crate) unsafe fn event_indicators_as(c: *mut c_void, n: usize, f: &str) -> c_int {
    unsafe {
        guarded(c, |h| {
            with!(h, i => {
                if let Err(s) = i.check_me(f, legal::GET_STATES) { return s as c_int; }
                i.event_indicators(n) as c_int
            })
        })
    }
}

/// A C symbol that runs a body (in scope where the symbol is defined) with its arguments and,
/// last, its own name: `symbol!(fmi2SetTime(c: *mut c_void, time: f64) => set_time_as(c, time))`.
macro_rules! symbol {
    ($name:ident($($arg:ident: $ty:ty),*) => $body:ident($($pass:expr),*)) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> std::ffi::c_int {
            unsafe { $body($($pass,)* stringify!($name)) }
        }
    };
}

pub(crate) use symbol;

/// The six FMU-state functions of one API as C symbols, each named as the API names it and
/// running the shared body above (`get_fmu_state_as` ...) under that name.
macro_rules! fmu_state_symbols {
    ($get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident, $deserialize:ident) => {
        use std::ffi::c_void as State;
        use $crate::fmi::shared::{
            deserialize_as, free_fmu_state_as, get_fmu_state_as, serialize_as, serialized_size_as,
            set_fmu_state_as,
        };
        $crate::fmi::shared::symbol!($get(c: *mut State, s: *mut *mut State) => get_fmu_state_as(c, s));
        $crate::fmi::shared::symbol!($set(c: *mut State, s: *mut State) => set_fmu_state_as(c, s));
        $crate::fmi::shared::symbol!($free(c: *mut State, s: *mut *mut State) => free_fmu_state_as(c, s));
        $crate::fmi::shared::symbol!($size(c: *mut State, s: *mut State, n: *mut usize) => serialized_size_as(c, s, n));
        $crate::fmi::shared::symbol!($serialize(c: *mut State, s: *mut State, b: *mut u8, n: usize) => serialize_as(c, s, b, n));
        $crate::fmi::shared::symbol!($deserialize(c: *mut State, b: *const u8, n: usize, s: *mut *mut State) => deserialize_as(c, b, n, s));
    };
}

pub(crate) use fmu_state_symbols;

/// The Model Exchange functions both APIs share a body for, as C symbols under their names.
macro_rules! me_symbols {
    ($set_time:ident, $set_states:ident, $derivatives:ident, $states:ident, $nominals:ident, $indicators:ident) => {
        use $crate::fmi::shared::{
            MeArray, event_indicators_as, me_array_as, set_continuous_states_as, set_time_as,
        };
        $crate::fmi::shared::symbol!($set_time(c: *mut c_void, time: f64) => set_time_as(c, time));
        $crate::fmi::shared::symbol!($set_states(c: *mut c_void, x: *const f64, nx: usize) => set_continuous_states_as(c, x, nx));
        $crate::fmi::shared::symbol!($derivatives(c: *mut c_void, out: *mut f64, n: usize) => me_array_as(c, out, n, MeArray::Derivatives));
        $crate::fmi::shared::symbol!($states(c: *mut c_void, out: *mut f64, n: usize) => me_array_as(c, out, n, MeArray::States));
        $crate::fmi::shared::symbol!($nominals(c: *mut c_void, out: *mut f64, n: usize) => me_array_as(c, out, n, MeArray::Nominals));
        $crate::fmi::shared::symbol!($indicators(c: *mut c_void, _out: *mut f64, n: usize) => event_indicators_as(c, n));
    };
}

pub(crate) use me_symbols;

/// A C symbol of one instance argument: the state check for `$mask` under the symbol's own
/// name, then `$method` of the instance (fmi2Terminate, fmi3Reset ...).
macro_rules! transition_symbol {
    ($fname:ident, $mask:expr, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: *mut std::ffi::c_void) -> std::ffi::c_int {
            unsafe {
                $crate::fmi::registry::guarded(c, |h| {
                    $crate::fmi::registry::with!(h, i => {
                        if let Err(s) = i.check(stringify!($fname), $mask) {
                            return s as std::ffi::c_int;
                        }
                        i.$method() as std::ffi::c_int
                    })
                })
            }
        }
    };
}

pub(crate) use transition_symbol;
