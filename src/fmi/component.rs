//! What an FMU's model must provide to the generic co-simulation instance: its description and
//! variable table, set-up from parameters, a communication step, derivatives, and its dynamic
//! state in bytes.

use super::state_bytes::{Reader, Writer};
use super::variables::{ModelInfo, Store};
use std::sync::atomic::{AtomicPtr, Ordering};

/// The model description of an FMU, rendered once, and what the component needs besides to
/// build its model (the inverse FMU: the case it was exported for and its variables' layout).
pub struct Described {
    pub info: ModelInfo,
    pub xml: String,
    pub guid: String,
    pub spec: Option<Box<dyn std::any::Any + Send + Sync>>,
    /// The number of continuous states (Model Exchange; counted once, checked at every call).
    pub state_count: usize,
    /// By value reference: `[min, max]` of a Real input (infinite where unbounded), NaN for
    /// every other variable. fmi2SetReal's fast path checks an input against it alone.
    pub input_range: Vec<[f64; 2]>,
}

impl Described {
    /// The description of `info`, with its FMI 2 modelDescription.xml and GUID as rendered by
    /// the exporter (`rendered`: (xml, guid)).
    pub fn new(info: ModelInfo, rendered: (String, String)) -> Self {
        let (xml, guid) = rendered;
        let input_range = info
            .variables
            .iter()
            .map(|v| match (v.causality, &v.ty) {
                (super::variables::Causality::Input, super::variables::VarType::Real) => [
                    v.min.unwrap_or(f64::NEG_INFINITY),
                    v.max.unwrap_or(f64::INFINITY),
                ],
                _ => [f64::NAN; 2],
            })
            .collect();
        Described {
            state_count: info.states().len(),
            input_range,
            info,
            xml,
            guid,
            spec: None,
        }
    }
}

/// The FMI 3 intermediate update as a component sees it.
pub trait Intermediate {
    /// Whether a master listens (else the component skips the intermediate values' upkeep).
    fn active(&self) -> bool;
    /// At internal time `t`, with the store holding the intermediate variables' values at `t`:
    /// the master reads them and may set the intermediate inputs, which the component reads
    /// from the store again for what follows. `finished`: `t` starts an internal step (the
    /// values are on the solution); else `t` is a later RK4 stage inside one (the inputs the
    /// stage applies, the stage's states).
    fn at(&mut self, t: f64, store: &mut Store, finished: bool);
}

/// No master listening (FMI 2, or an FMI 3 master that passed no callback).
pub struct NoIntermediate;

impl Intermediate for NoIntermediate {
    fn active(&self) -> bool {
        false
    }
    fn at(&mut self, _t: f64, _store: &mut Store, _finished: bool) {}
}

pub use crate::error::ComponentError;

/// A log message: category and text.
pub type Log<'a> = &'a mut dyn FnMut(&'static str, String);

/// The model behind an FMU.
pub trait Component: Clone + Send + 'static {
    /// The default description (a `static DescribedCell` in each implementation).
    fn described() -> &'static Described;
    /// The description of the FMU unpacked at `resources` (its resources folder): the default
    /// one unless the FMU's resources say otherwise (an inverse FMU exported for a case).
    fn described_for(
        _resources: Option<&std::path::Path>,
    ) -> Result<&'static Described, ComponentError> {
        Ok(Self::described())
    }
    /// A fresh component of the FMU `desc` describes (before set-up).
    fn new(desc: &'static Described) -> Self;
    /// A parameter was set (the component may check it against the others at set-up).
    fn parameter_set(&mut self, _index: usize) {}
    /// Build the model from the store's parameters and start values at time `t0` and fill the
    /// outputs. May run several times in initialisation mode.
    fn setup(&mut self, store: &mut Store, t0: f64, log: Log) -> Result<(), ComponentError>;
    /// The internal integration step \[s\] (a communication step takes about h / this many).
    fn internal_step(&self) -> f64;
    /// Advance from `t` by `h` and update the outputs. On failure the component's dynamic state
    /// and the store are left as they were before the call.
    fn step(&mut self, store: &mut Store, t: f64, h: f64, log: Log) -> Result<(), ComponentError>;
    /// [`Component::step`] with an FMI 3 intermediate update at the start of each internal step
    /// (components that declare intermediate variables in [`ModelInfo::intermediate`] override
    /// it; `step` is then this with [`NoIntermediate`]).
    fn step_with(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: Log,
        _intermediate: &mut dyn Intermediate,
    ) -> Result<(), ComponentError> {
        self.step(store, t, h, log)
    }
    /// After a failed step: the start of the internal step that failed (the end of the last one
    /// that succeeded), where an FMI 3 early return can stop instead.
    fn failed_at(&self) -> Option<f64> {
        None
    }
    /// The first time derivative of output `index` (the instance refuses orders beyond the
    /// description's maxOutputDerivativeOrder, so a component that declares 0 never gets here).
    fn output_derivative(&self, _store: &Store, _index: usize) -> Result<f64, ComponentError> {
        Err("no output derivatives".into())
    }
    /// The first time derivative of input `index`, for the next steps (the instance refuses
    /// other orders).
    fn set_input_derivative(&mut self, index: usize, value: f64) -> Result<(), ComponentError>;
    /// Input `index` was set: forget a derivative given for its previous value.
    fn input_set(&mut self, index: usize);
    /// d(output `unknown`)/d(input `known`) now (direct feedthrough).
    fn directional_derivative(
        &self,
        _store: &Store,
        _unknown: usize,
        _known: usize,
    ) -> Result<f64, ComponentError> {
        Err("this FMU provides no directional derivatives".into())
    }
    /// Bring the outputs up to date with inputs set since the last step (before a Get).
    fn refresh(&mut self, _store: &mut Store) -> Result<(), ComponentError> {
        Ok(())
    }
    /// Model Exchange: the continuous states now (as many as the description's derivative
    /// variables).
    fn me_states(&self, _out: &mut [f64]) -> Result<(), ComponentError> {
        Err("this FMU offers no Model Exchange".into())
    }
    /// Model Exchange: set the continuous states (the outputs follow at the next Get).
    fn me_set_states(&mut self, _store: &mut Store, _x: &[f64]) -> Result<(), ComponentError> {
        Err("this FMU offers no Model Exchange".into())
    }
    /// Model Exchange: the states' time derivatives at the current states and inputs.
    fn me_derivatives(
        &mut self,
        _store: &mut Store,
        _out: &mut [f64],
    ) -> Result<(), ComponentError> {
        Err("this FMU offers no Model Exchange".into())
    }
    /// Model Exchange: `out[k]` = the sum over j of `d(unknowns[k])/d(knowns[j]) * seed[j]` at the current
    /// states and inputs; unknowns are state derivatives, knowns states or inputs (variable
    /// indices, checked by the instance).
    fn me_directional(
        &mut self,
        _store: &mut Store,
        _unknowns: &[usize],
        _knowns: &[usize],
        _seed: &[f64],
        _out: &mut [f64],
    ) -> Result<(), ComponentError> {
        Err("this FMU provides no directional derivatives in Model Exchange".into())
    }
    /// The dynamic state (the store is written separately).
    fn encode(&self, w: &mut Writer);
    /// Restore the dynamic state into a component set up from the same store.
    fn decode(&mut self, r: &mut Reader) -> Result<(), ComponentError>;
}

/// The lazily built description of one FMU, freed again when the library is unloaded (see
/// `abi::release_statics`): a master that loads and unloads the FMU for every run must not lose
/// the description's memory each time.
pub struct DescribedCell(AtomicPtr<Described>);

impl DescribedCell {
    pub const fn new() -> Self {
        DescribedCell(AtomicPtr::new(std::ptr::null_mut()))
    }

    /// The description, built by `make` on first use.
    pub fn get(&'static self, make: fn() -> Described) -> &'static Described {
        let p = self.0.load(Ordering::Acquire);
        if !p.is_null() {
            // SAFETY: a non-NULL pointer is a leaked Box, freed only at unload.
            return unsafe { &*p };
        }
        let b = Box::into_raw(Box::new(make()));
        match self
            .0
            .compare_exchange(std::ptr::null_mut(), b, Ordering::AcqRel, Ordering::Acquire)
        {
            // SAFETY: as above; `b` is now the cell's.
            Ok(_) => unsafe { &*b },
            Err(other) => {
                // Another thread won: drop ours (never shared).
                drop(unsafe { Box::from_raw(b) });
                unsafe { &*other }
            }
        }
    }

    /// Free the description.
    ///
    /// # Safety
    /// No reference returned by [`DescribedCell::get`] may be used afterwards.
    pub unsafe fn release(&self) {
        let p = self.0.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

impl Default for DescribedCell {
    fn default() -> Self {
        Self::new()
    }
}

/// The descriptions built so far of an FMU kind with many (one per case), each kept until the
/// library is unloaded: a lookup by the description's spec of type `S`, or a new one.
pub struct DescribedCache(std::sync::Mutex<Vec<usize>>);

impl DescribedCache {
    pub const fn new() -> Self {
        DescribedCache(std::sync::Mutex::new(Vec::new()))
    }

    /// The description whose spec (an `S`) `matches`, else the one `make` builds, kept.
    pub fn get_or_make<S: 'static>(
        &'static self,
        matches: impl Fn(&S) -> bool,
        make: impl FnOnce() -> Result<Described, String>,
    ) -> Result<&'static Described, String> {
        let mut kept = self.0.lock().unwrap_or_else(|e| e.into_inner());
        for &p in kept.iter() {
            // SAFETY: every entry is a leaked Box<Described>, freed only by `release`.
            let d = unsafe { &*(p as *const Described) };
            if d.spec
                .as_ref()
                .and_then(|s| s.downcast_ref::<S>())
                .is_some_and(&matches)
            {
                return Ok(d);
            }
        }
        let p = Box::into_raw(Box::new(make()?));
        kept.push(p as usize);
        // SAFETY: just leaked; freed only by `release`.
        Ok(unsafe { &*p })
    }

    /// Free every description.
    ///
    /// # Safety
    /// No reference returned by [`DescribedCache::get_or_make`] may be used afterwards.
    pub unsafe fn release(&self) {
        let mut kept = self.0.lock().unwrap_or_else(|e| e.into_inner());
        for p in kept.drain(..) {
            drop(unsafe { Box::from_raw(p as *mut Described) });
        }
        *kept = Vec::new();
    }
}

impl Default for DescribedCache {
    fn default() -> Self {
        Self::new()
    }
}
