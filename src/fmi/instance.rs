//! One generic FMU instance, for both APIs: the state machine (every call checked against the
//! standard's table of legal calls; FMI 3 maps its states onto FMI 2's), logging in the words of
//! the API that made the instance (crate::fmi_schema::api), value access through the variable table,
//! stepping on the instance's own clock (Co-Simulation) or states and derivatives for the master's
//! integrator (Model Exchange), and FMU states. Safe code: the C ABI layers (fmi2/abi.rs,
//! fmi3/abi.rs) wrap it.

use super::component::{Component, ComponentError, Intermediate, NoIntermediate};
use super::state_bytes::{Reader, Writer};
use super::variables::{Causality, Initial, ModelInfo, Store, Value, VarType, Variability};
use crate::error::StateError;
use crate::fmi_schema::api::{Api, Func, Word};
use crate::fmi_schema::fmi2_types::status;
use std::any::Any;

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = status::OK,
    Warning = status::WARNING,
    Discard = status::DISCARD,
    Error = status::ERROR,
    Fatal = status::FATAL,
    Pending = status::PENDING,
}

/// The instance's state in the FMI 2.0 calling sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange: event mode (after initialisation, and at events).
    EventMode,
    /// Model Exchange: the master integrates.
    ContinuousTimeMode,
}

impl Phase {
    fn bit(self) -> u16 {
        match self {
            Phase::Instantiated => legal::INSTANTIATED,
            Phase::Initialization => legal::INITIALIZATION,
            Phase::StepComplete => legal::STEP_COMPLETE,
            Phase::StepFailed => legal::STEP_FAILED,
            Phase::Terminated => legal::TERMINATED,
            Phase::Error => legal::ERROR,
            Phase::Fatal => legal::FATAL,
            Phase::EventMode => legal::EVENT,
            Phase::ContinuousTimeMode => legal::CONTINUOUS,
        }
    }
}

/// Legal phases per function, as bit masks (FMI 2.0, section 4.2.4 and docs/fmi2.md).
/// The Model Exchange phases (EVENT, CONTINUOUS) appear only in an instance made for Model
/// Exchange, the step phases (STEP_COMPLETE, STEP_FAILED) only in one for Co-Simulation.
pub mod legal {
    /// One bit per [`super::Phase`].
    pub(super) const INSTANTIATED: u16 = 1;
    pub(super) const INITIALIZATION: u16 = 2;
    pub(super) const STEP_COMPLETE: u16 = 4;
    pub(super) const STEP_FAILED: u16 = 8;
    pub(super) const TERMINATED: u16 = 16;
    pub(super) const ERROR: u16 = 32;
    pub(super) const FATAL: u16 = 64;
    pub(super) const EVENT: u16 = 128;
    pub(super) const CONTINUOUS: u16 = 256;
    const STEPPING: u16 = STEP_COMPLETE | STEP_FAILED;
    const MODES: u16 = EVENT | CONTINUOUS;

    /// Every phase but Fatal.
    pub const ALWAYS: u16 = INSTANTIATED | INITIALIZATION | STEPPING | TERMINATED | ERROR | MODES;
    /// No phase (fmi2CancelStep: steps never run asynchronously).
    pub const NEVER: u16 = 0;
    pub const SETUP: u16 = INSTANTIATED;
    pub const EXIT_INIT: u16 = INITIALIZATION;
    pub const TERMINATE: u16 = STEPPING | MODES;
    pub const GET: u16 = INITIALIZATION | STEPPING | TERMINATED | ERROR | MODES;
    pub const SET: u16 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE | MODES;
    pub const DO_STEP: u16 = STEP_COMPLETE;
    pub const STATUS: u16 = STEPPING | TERMINATED;
    pub const INPUT_DERIVATIVES: u16 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE;
    pub const OUTPUT_DERIVATIVES: u16 = STEPPING | TERMINATED | ERROR;
    pub const RESET: u16 = ALWAYS;
    /// fmi2EnterEventMode (from continuous-time mode; at an event again: harmless).
    pub const ENTER_EVENT: u16 = EVENT | CONTINUOUS;
    pub const EVENT_MODE: u16 = EVENT;
    pub const CONTINUOUS_MODE: u16 = CONTINUOUS;
    pub const SET_TIME: u16 = EVENT | CONTINUOUS;
    /// fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates.
    pub const GET_STATES: u16 = INITIALIZATION | TERMINATED | ERROR | MODES;
    pub const GET_NOMINALS: u16 = INSTANTIATED | INITIALIZATION | TERMINATED | ERROR | MODES;
}

/// What fmi2NewDiscreteStates reports (this FMU has no events: nothing ever changes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// What a communication step ended with (FMI 3 reports all of it from fmi3DoStep).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    pub status: Status,
    pub early_return: bool,
    pub terminate: bool,
    pub last_successful_time: f64,
}

/// Where log messages go (the master's logger, behind the ABI layer).
pub trait Sink: Send {
    fn log(&self, instance: &str, status: Status, category: &str, message: &str);
}

/// A snapshot for fmi2GetFMUstate / fmi2SetFMUstate.
#[derive(Clone)]
pub struct Snapshot<C> {
    phase: Phase,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    store: Store,
    comp: C,
    set_up: bool,
}

/// The generic instance.
pub struct Instance<C: Component> {
    pub name: String,
    desc: &'static super::component::Described,
    sink: Box<dyn Sink>,
    logging_on: bool,
    categories: Vec<&'static str>,
    pub phase: Phase,
    pub store: Store,
    comp: C,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// The component has been set up from the current parameters.
    set_up: bool,
    last_successful_time: f64,
    /// The Real outputs (all a step writes) and their values before the step in progress (put
    /// back after a failed step; a buffer reused from step to step).
    real_outputs: Vec<usize>,
    before: Vec<f64>,
    /// Instantiated for Model Exchange (else Co-Simulation).
    pub model_exchange: bool,
    /// The API the instance was instantiated through (its messages use that API's names).
    pub api: Api,
}

const TIME_TOL: f64 = 1e-9;
/// The most internal steps one fmi2DoStep may take (a 1e6 s step is refused, not run for hours).
pub use crate::simulation::grid::MAX_STEPS as MAX_INTERNAL_STEPS;

impl<C: Component> Instance<C> {
    /// A Co-Simulation instance.
    pub fn new(
        name: &str,
        sink: Box<dyn Sink>,
        logging_on: bool,
        desc: &'static super::component::Described,
    ) -> Self {
        Self::new_for(name, sink, logging_on, desc, false)
    }

    /// An instance for Co-Simulation or (`model_exchange`, where the description offers it)
    /// Model Exchange.
    pub fn new_for(
        name: &str,
        sink: Box<dyn Sink>,
        logging_on: bool,
        desc: &'static super::component::Described,
        model_exchange: bool,
    ) -> Self {
        let info = &desc.info;
        Instance {
            name: name.to_string(),
            desc,
            sink,
            logging_on,
            // Every category but the per-call trace until fmi2SetDebugLogging says otherwise.
            categories: info
                .log_categories
                .iter()
                .map(|c| c.0)
                .filter(|c| *c != "logAll")
                .collect(),
            phase: Phase::Instantiated,
            store: Store::new(info),
            comp: C::new(desc),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            set_up: false,
            last_successful_time: 0.0,
            real_outputs: info
                .variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Output && v.ty == VarType::Real)
                .map(|(i, _)| i)
                .collect(),
            before: Vec::new(),
            model_exchange,
            api: Api::Fmi2,
        }
    }

    /// Log in `category` if logging is on and the category enabled; discards and errors always go
    /// out.
    /// A function's name in the instance's API.
    pub fn name(&self, f: Func) -> &'static str {
        self.api.name(f)
    }

    /// A field's or constant's name in the instance's API.
    pub fn word(&self, w: Word) -> &'static str {
        self.api.word(w)
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        if status >= Status::Discard || (self.logging_on && self.categories.contains(&category)) {
            self.sink.log(&self.name, status, category, message);
        }
    }

    /// The description this instance was made from.
    pub fn described(&self) -> &'static super::component::Described {
        self.desc
    }

    /// An error: logged, returned.
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, "logStatusError", message);
        Status::Error
    }

    /// Check the phase for `function` against its legal mask.
    #[inline]
    pub fn check(&self, function: &str, mask: u16) -> Result<(), Status> {
        if self.phase.bit() & mask == 0 {
            return Err(self.illegal(function));
        }
        if self.logging_on {
            self.log(Status::Ok, "logAll", function);
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn illegal(&self, function: &str) -> Status {
        self.error(&format!(
            "illegal call sequence: {function} in state {:?}",
            self.phase
        ))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        let known: Vec<&'static str> = self.desc.info.log_categories.iter().map(|c| c.0).collect();
        let f = self.name(Func::SetDebugLogging);
        for c in categories {
            if !known.contains(&c.as_str()) {
                return self.error(&format!(
                    "{f}: unknown log category '{c}'; declared: {}",
                    known.join(", ")
                ));
            }
        }
        self.logging_on = on;
        self.categories = if categories.is_empty() {
            known
        } else {
            known
                .into_iter()
                .filter(|k| categories.iter().any(|c| c == k))
                .collect()
        };
        Status::Ok
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        let f = self.name(Func::SetupExperiment);
        if !start.is_finite() {
            return self.error(&format!("{f}: startTime {start} is not finite"));
        }
        if let Some(s) = stop
            && !(s.is_finite() && s >= start)
        {
            return self.error(&format!(
                "{f}: stopTime {s} must be finite and >= startTime {start}"
            ));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        Status::Ok
    }

    pub fn enter_initialization(&mut self) -> Status {
        self.phase = Phase::Initialization;
        self.set_up = false;
        Status::Ok
    }

    fn ensure_set_up(&mut self) -> Result<(), Status> {
        if self.set_up {
            return Ok(());
        }
        let mut msgs = Vec::new();
        let r = self
            .comp
            .setup(&mut self.store, self.start_time, &mut |c, m| {
                msgs.push((c, m))
            });
        for (c, m) in msgs {
            self.log(Status::Ok, c, &m);
        }
        match r {
            Ok(()) => {
                self.set_up = true;
                Ok(())
            }
            Err(e) => Err(self.error(&e.to_string())),
        }
    }

    pub fn exit_initialization(&mut self) -> Status {
        match self.ensure_set_up() {
            Ok(()) => {
                self.phase = if self.model_exchange {
                    Phase::EventMode
                } else {
                    Phase::StepComplete
                };
                Status::Ok
            }
            Err(s) => {
                self.phase = Phase::Error;
                s
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        self.phase = Phase::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        let info = &self.desc.info;
        self.phase = Phase::Instantiated;
        self.store = Store::new(info);
        self.comp = C::new(self.desc);
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.set_up = false;
        self.last_successful_time = 0.0;
        Status::Ok
    }

    fn lookup(&self, vr: u32, want: &[VarType], function: &str) -> Result<usize, Status> {
        let info = &self.desc.info;
        let i = vr as usize;
        match info.variables.get(i) {
            Some(v)
                if want
                    .iter()
                    .any(|w| std::mem::discriminant(w) == std::mem::discriminant(&v.ty)) =>
            {
                Ok(i)
            }
            Some(v) => Err(self.error(&format!(
                "{function}: value reference {vr} is {} of type {}",
                v.name,
                v.ty.name(self.api)
            ))),
            None => Err(self.error(&format!(
                "{function}: unknown value reference {vr} (this FMU has 0..{})",
                info.variables.len().saturating_sub(1)
            ))),
        }
    }

    /// Get values of the given type; set-up runs first in initialisation mode.
    pub fn get(
        &mut self,
        function: &str,
        ty: &[VarType],
        vrs: &[u32],
    ) -> Result<Vec<Value>, Status> {
        if self.phase == Phase::Initialization {
            self.ensure_set_up()?;
        }
        if matches!(
            self.phase,
            Phase::StepComplete | Phase::EventMode | Phase::ContinuousTimeMode
        ) && let Err(e) = self.comp.refresh(&mut self.store)
        {
            return Err(self.error(&format!("{function}: {e}")));
        }
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let i = self.lookup(vr, ty, function)?;
            out.push(self.store.value(i));
        }
        Ok(out)
    }

    /// Set values, checking each against what the standard allows in the current phase.
    pub fn set(
        &mut self,
        function: &str,
        ty: &[VarType],
        vrs: &[u32],
        value: &dyn Fn(usize) -> Value,
    ) -> Status {
        let info = &self.desc.info;
        // Every value is checked before any is set (a refused call changes nothing); no
        // allocation on the way (a plant's inverter sets inputs at every RK4 stage).
        for (k, &vr) in vrs.iter().enumerate() {
            let val = &value(k);
            let i = match self.lookup(vr, ty, function) {
                Ok(i) => i,
                Err(s) => return s,
            };
            let v = &info.variables[i];
            let allowed = match self.phase {
                Phase::Instantiated => {
                    v.causality == Causality::Input || v.initial == Some(Initial::Exact)
                }
                Phase::Initialization => {
                    v.causality == Causality::Input
                        || (v.initial == Some(Initial::Exact)
                            && v.causality != Causality::Independent)
                }
                _ => {
                    v.causality == Causality::Input
                        || (v.causality == Causality::Parameter
                            && v.variability == Variability::Tunable)
                }
            };
            if !allowed {
                return self.error(&format!(
                    "{function}: {} ({:?} {:?}) cannot be set in state {:?}",
                    v.name, v.causality, v.variability, self.phase
                ));
            }
            if let Value::Real(x) = val
                && !x.is_finite()
            {
                return self.error(&format!(
                    "{function}: {} = {x} refused: expected a finite number",
                    v.name
                ));
            }
            let number = match val {
                Value::Real(x) => Some(*x),
                Value::Integer(k) => Some(f64::from(*k)),
                _ => None,
            };
            if let Some(x) = number
                && (v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m))
            {
                return self.error(&format!(
                    "{function}: {} = {x} refused: expected a value in [{}, {}]",
                    v.name,
                    v.min.map_or("-inf".to_string(), |m| m.to_string()),
                    v.max.map_or("inf".to_string(), |m| m.to_string())
                ));
            }
            if let (VarType::Enumeration(t), Value::Integer(k)) = (&v.ty, val) {
                let n = info
                    .enums
                    .iter()
                    .find(|e| e.name == *t)
                    .map_or(0, |e| e.items.len());
                if *k < 1 || *k as usize > n {
                    return self.error(&format!(
                        "{function}: {} = {k} refused: expected an item 1..{n} of {t}",
                        v.name
                    ));
                }
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let i = vr as usize;
            self.store.set(i, value(k));
            if info.variables[i].causality == Causality::Input {
                self.comp.input_set(i);
                // Before the first step an input is part of the initial problem (the inverse
                // FMU trims at its external references): set up again.
                if matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
                    self.set_up = false;
                }
            } else {
                self.comp.parameter_set(i);
                self.set_up = false;
            }
        }
        Status::Ok
    }

    /// fmi2SetReal / fmi3SetFloat64 of scalars. Inputs that are finite and within their bounds go
    /// straight to the store (a plant's inverter sets them at every RK4 stage, so no value is
    /// wrapped, looked up or called for through a closure); anything else goes through
    /// [`Instance::set`], its checks and its messages.
    pub fn set_reals(&mut self, function: &str, vrs: &[u32], vals: &[f64]) -> Status {
        let range = &self.desc.input_range;
        // A NaN bound (not a Real input) and a NaN value fail both comparisons.
        let fits = |vr: u32, x: f64| {
            range
                .get(vr as usize)
                .is_some_and(|&[lo, hi]| x.is_finite() && x >= lo && x <= hi)
        };
        if vrs.len() != vals.len() || !vrs.iter().zip(vals).all(|(&vr, &x)| fits(vr, x)) {
            return self.set(function, &[VarType::Real], vrs, &|k| Value::Real(vals[k]));
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.store.set_real(vr as usize, x);
            self.comp.input_set(vr as usize);
        }
        if matches!(self.phase, Phase::Instantiated | Phase::Initialization) {
            self.set_up = false;
        }
        Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        self.do_step_with(t, h, &mut NoIntermediate, false).status
    }

    /// A communication step with an FMI 3 intermediate update at each internal step and, where
    /// `early_return` is allowed, a step that fails stopping at the start of the internal step
    /// that failed (the instance then stands there, asking to terminate) instead of being
    /// discarded whole.
    pub fn do_step_with(
        &mut self,
        t: f64,
        h: f64,
        intermediate: &mut dyn Intermediate,
        early_return: bool,
    ) -> StepOutcome {
        let status = self.step_checked(t, h, intermediate);
        let mut out = StepOutcome {
            status,
            early_return: false,
            terminate: self.phase == Phase::StepFailed,
            last_successful_time: self.last_successful_time,
        };
        if status != Status::Discard || !early_return {
            return out;
        }
        let Some(stop) = self.comp.failed_at().filter(|&ts| ts > t) else {
            return out;
        };
        // The step again, to where it last succeeded: the same internal steps, so the same
        // numbers (no intermediate update: the master has seen these points).
        self.phase = Phase::StepComplete;
        if self.step_checked(t, stop - t, &mut NoIntermediate) == Status::Ok {
            self.log(
                Status::Warning,
                "logStatusWarning",
                &format!(
                    "fmi3DoStep returns early at t = {stop} s, where the step can go no further; \
                     the FMU asks to terminate (terminateSimulation = true)"
                ),
            );
            out = StepOutcome {
                status: Status::Ok,
                early_return: true,
                terminate: true,
                last_successful_time: stop,
            };
        } else {
            self.phase = Phase::StepFailed;
        }
        out
    }

    fn step_checked(&mut self, t: f64, h: f64, intermediate: &mut dyn Intermediate) -> Status {
        let f = self.name(Func::DoStep);
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "{f}: communicationStepSize {h} must be finite and > 0"
            ));
        }
        if !t.is_finite() || (t - self.time).abs() > TIME_TOL * self.time.abs().max(1.0) {
            return self.error(&format!(
                "{f}: currentCommunicationPoint {t} is not the FMU's time {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time
            && self.time + h > stop + TIME_TOL * stop.abs().max(1.0)
        {
            return self.error(&format!(
                "{f}: step to {} goes past the stop time {stop}",
                self.time + h
            ));
        }
        let steps = (h / self.comp.internal_step()).ceil();
        if steps > MAX_INTERNAL_STEPS {
            return self.error(&format!(
                "{f}: communicationStepSize {h} s needs {steps:.3e} internal steps of {} s; \
                 at most {MAX_INTERNAL_STEPS:.0e} per call (some seconds of computing): use shorter \
                 communication steps",
                self.comp.internal_step()
            ));
        }
        // The Real values before the step: a step that fails or produces a non-finite output
        // leaves them as they were (a master never reads NaN).
        self.before.clear();
        self.before.extend_from_slice(self.store.reals());
        let mut msgs = Vec::new();
        let r = if intermediate.active() {
            self.comp.step_with(
                &mut self.store,
                self.time,
                h,
                &mut |c, m| msgs.push((c, m)),
                intermediate,
            )
        } else {
            self.comp
                .step(&mut self.store, self.time, h, &mut |c, m| msgs.push((c, m)))
        };
        for (c, m) in msgs {
            let status = if c == "logStatusWarning" {
                Status::Warning
            } else {
                Status::Ok
            };
            self.log(status, c, &m);
        }
        let r = r.and_then(|()| match self.non_finite() {
            Some(name) => Err(format!("output {name} became non-finite").into()),
            None => Ok(()),
        });
        match r {
            Ok(()) => {
                // The master's time: t + h (a master compares with its own sum).
                self.time = t + h;
                self.last_successful_time = self.time;
                Status::Ok
            }
            Err(e) => {
                self.store.reals_mut().copy_from_slice(&self.before);
                self.phase = Phase::StepFailed;
                self.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!(
                        "{f} from t = {t} s by {h} s discarded: {e}. Outputs keep their values \
                         at {} = {} s; the instance asks to terminate ({}); {} or {} can restart it",
                        self.word(Word::LastSuccessfulTime),
                        self.last_successful_time,
                        self.word(Word::Terminate),
                        self.name(Func::SetState),
                        self.name(Func::Reset)
                    ),
                );
                Status::Discard
            }
        }
    }

    /// The name of the first Real output with a non-finite value, if any (inputs and
    /// parameters are checked when they are set).
    fn non_finite(&self) -> Option<&'static str> {
        let info = &self.desc.info;
        let reals = self.store.reals();
        self.real_outputs
            .iter()
            .find(|&&i| !reals[i].is_finite())
            .map(|&i| info.variables[i].name.as_str())
    }

    /// The instance's time (the last communication point; Model Exchange: the master's).
    pub fn current_time(&self) -> f64 {
        self.time
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    /// The table indices of the Real variables `vrs`, each passing `fits` (else an error: "`f`:
    /// `role` <name> is `refused`", role "known" or "unknown").
    fn lookup_all(
        &mut self,
        vrs: &[u32],
        f: &str,
        role: &str,
        refused: &str,
        fits: impl Fn(&ModelInfo, usize) -> bool,
    ) -> Result<Vec<usize>, Status> {
        let mut out = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let i = self.lookup(vr, &[VarType::Real], f)?;
            if !fits(&self.desc.info, i) {
                let name = &self.desc.info.variables[i].name;
                return Err(self.error(&format!("{f}: {role} {name} is {refused}")));
            }
            out.push(i);
        }
        Ok(out)
    }

    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32]) -> Result<Vec<f64>, Status> {
        let f = self.name(Func::GetOutputDerivatives);
        let mut out = Vec::with_capacity(vrs.len());
        let max = self.desc.info.max_output_derivative_order;
        for (&vr, &o) in vrs.iter().zip(orders) {
            let i = self.lookup(vr, &[VarType::Real], f)?;
            if !(1..=i64::from(max)).contains(&i64::from(o)) {
                let info = &self.desc.info;
                let name = &info.variables[i].name;
                let m = if max == 0 {
                    format!(
                        "{f}: {} provides no output derivatives (maxOutputDerivativeOrder=0); asked for {name}",
                        info.model_name
                    )
                } else {
                    format!(
                        "{f}: {name}: only derivatives of order 1 to {max} are provided (order {o})"
                    )
                };
                return Err(self.error(&m));
            }
            match self.comp.output_derivative(&self.store, i) {
                Ok(v) => out.push(v),
                Err(e) => return Err(self.error(&format!("{f}: {e}"))),
            }
        }
        Ok(out)
    }

    /// fmi2GetDirectionalDerivative: sum over the knowns of d(unknown)/d(known) times the seed.
    pub fn directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status> {
        let f = self.name(Func::GetDirectionalDerivative);
        if self.model_exchange {
            return self.me_directional(unknowns, knowns, seed);
        }
        if !self.desc.info.provides_directional_derivative {
            return Err(self.error(&format!(
                "{f}: not provided by this FMU (providesDirectionalDerivative=\"false\")"
            )));
        }
        if self.phase == Phase::Initialization {
            self.ensure_set_up()?;
        }
        let causal = |c| move |info: &ModelInfo, i: usize| info.variables[i].causality == c;
        let ki = self.lookup_all(knowns, f, "known", "not an input", causal(Causality::Input))?;
        let ui = self.lookup_all(
            unknowns,
            f,
            "unknown",
            "not an output",
            causal(Causality::Output),
        )?;
        let mut out = Vec::with_capacity(unknowns.len());
        for i in ui {
            let mut sum = 0.0;
            for (&k, &sd) in ki.iter().zip(seed) {
                match self.comp.directional_derivative(&self.store, i, k) {
                    Ok(d) => sum += d * sd,
                    Err(e) => return Err(self.error(&format!("{f}: {e}"))),
                }
            }
            out.push(sum);
        }
        Ok(out)
    }

    /// FMI 3 adjoint derivatives: `out[j]` = the sum over k of `seed[k] d(unknowns[k])/d(knowns[j])`,
    /// one directional derivative per known with its unit vector as the seed.
    pub fn adjoint(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status> {
        let mut unit = vec![0.0; knowns.len()];
        let mut out = Vec::with_capacity(knowns.len());
        for j in 0..knowns.len() {
            unit.iter_mut().for_each(|x| *x = 0.0);
            unit[j] = 1.0;
            let column = self.directional(unknowns, knowns, &unit)?;
            out.push(column.iter().zip(seed).map(|(a, b)| a * b).sum());
        }
        Ok(out)
    }

    /// fmi2GetDirectionalDerivative in Model Exchange: of state derivatives with respect to
    /// states and inputs, at the current states and inputs.
    fn me_directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>, Status> {
        let f = self.name(Func::GetDirectionalDerivative);
        if !matches!(self.phase, Phase::EventMode | Phase::ContinuousTimeMode) {
            return Err(self.error(&format!(
                "{f}: in Model Exchange only in event or continuous-time mode (now {:?})",
                self.phase
            )));
        }
        let ki = self.lookup_all(
            knowns,
            f,
            "known",
            "neither a continuous state nor an input",
            |info, i| {
                info.variables[i].causality == Causality::Input
                    || info.variables.iter().any(|d| d.derivative_of == Some(i))
            },
        )?;
        let ui = self.lookup_all(
            unknowns,
            f,
            "unknown",
            "not a state derivative (Model Exchange gives those)",
            |info, i| info.variables[i].derivative_of.is_some(),
        )?;
        let mut out = vec![0.0; ui.len()];
        match self
            .comp
            .me_directional(&mut self.store, &ui, &ki, seed, &mut out)
        {
            Ok(()) => Ok(out),
            Err(e) => Err(self.error(&format!("{f}: {e}"))),
        }
    }

    pub fn input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        let info = &self.desc.info;
        let f = self.name(Func::SetInputDerivatives);
        for ((&vr, &o), &v) in vrs.iter().zip(orders).zip(values) {
            let i = match self.lookup(vr, &[VarType::Real], f) {
                Ok(i) => i,
                Err(s) => return s,
            };
            if info.variables[i].causality != Causality::Input {
                return self.error(&format!("{f}: {} is not an input", info.variables[i].name));
            }
            if !v.is_finite() {
                return self.error(&format!(
                    "{f}: derivative {v} of {} is not finite",
                    info.variables[i].name
                ));
            }
            if o != 1 {
                return self.error(&format!(
                    "{f}: derivative order {o}: only first-order input derivatives are used"
                ));
            }
            if let Err(e) = self.comp.set_input_derivative(i, v) {
                return self.error(&format!("{f}: {e}"));
            }
        }
        Status::Ok
    }

    /// A Model Exchange function on an instance made for Co-Simulation: an error saying so.
    #[inline]
    fn require_model_exchange(&self, function: &str) -> Result<(), Status> {
        if self.model_exchange {
            Ok(())
        } else {
            Err(self.not_model_exchange(function))
        }
    }

    #[cold]
    #[inline(never)]
    fn not_model_exchange(&self, function: &str) -> Status {
        self.error(&match self.api {
            Api::Fmi2 => format!(
                "{function}: this instance was instantiated for Co-Simulation (fmuType \
                 fmi2CoSimulation); Model Exchange functions need fmi2ModelExchange"
            ),
            Api::Fmi3 => format!(
                "{function}: this instance was made by fmi3InstantiateCoSimulation; Model \
                 Exchange functions need one made by fmi3InstantiateModelExchange"
            ),
        })
    }

    /// [`Instance::check`] for a Model Exchange function: first that the instance is one.
    #[inline]
    pub fn check_me(&self, function: &str, mask: u16) -> Result<(), Status> {
        self.require_model_exchange(function)?;
        self.check(function, mask)
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> Status {
        if let Err(s) = self.require_model_exchange(self.name(Func::EnterEventMode)) {
            return s;
        }
        self.phase = Phase::EventMode;
        Status::Ok
    }

    /// fmi2NewDiscreteStates: no events, nothing changes.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        self.require_model_exchange(self.name(Func::UpdateDiscreteStates))?;
        Ok(EventInfo::default())
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if let Err(s) = self.require_model_exchange(self.name(Func::EnterContinuousTimeMode)) {
            return s;
        }
        self.phase = Phase::ContinuousTimeMode;
        Status::Ok
    }

    /// fmi2CompletedIntegratorStep: (enter event mode, terminate simulation), never needed.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        self.require_model_exchange(self.name(Func::CompletedIntegratorStep))?;
        Ok((false, false))
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> Status {
        if let Err(s) = self.require_model_exchange(self.name(Func::SetTime)) {
            return s;
        }
        if !t.is_finite() {
            let f = self.name(Func::SetTime);
            return self.error(&format!("{f}: time {t} is not finite"));
        }
        self.time = t;
        self.last_successful_time = t;
        Status::Ok
    }

    /// The number of continuous states (Model Exchange).
    pub fn state_count(&self) -> usize {
        self.desc.state_count
    }

    #[inline]
    fn check_count(&self, function: &str, n: usize, what: &str) -> Result<(), Status> {
        let want = self.state_count();
        if n != want {
            return Err(self.wrong_count(function, n, what));
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn wrong_count(&self, function: &str, n: usize, what: &str) -> Status {
        self.error(&format!(
            "{function}: {what} = {n}, expected {} (the model's continuous states)",
            self.state_count()
        ))
    }

    /// The checks every state-vector function makes: a Model Exchange instance, `n` the number
    /// of states, and (`set_up`, for those that read the model) in initialisation mode the
    /// set-up done.
    #[inline]
    fn state_call(&mut self, function: &str, n: usize, set_up: bool) -> Result<(), Status> {
        self.require_model_exchange(function)?;
        self.check_count(function, n, "nx")?;
        if set_up && self.phase == Phase::Initialization {
            self.ensure_set_up()?;
        }
        Ok(())
    }

    /// A component's answer as a status; its error logged after `what`.
    #[inline]
    fn answer(&self, what: &str, r: Result<(), ComponentError>) -> Status {
        match r {
            Ok(()) => Status::Ok,
            Err(e) => self.refused(what, e),
        }
    }

    #[cold]
    #[inline(never)]
    fn refused(&self, what: &str, e: ComponentError) -> Status {
        self.error(&format!("{what}: {e}"))
    }

    /// fmi2SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let f = self.name(Func::SetContinuousStates);
        if let Err(s) = self.state_call(f, x.len(), false) {
            return s;
        }
        let r = self.comp.me_set_states(&mut self.store, x);
        self.answer(f, r)
    }

    /// fmi2GetContinuousStates.
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Status {
        let f = self.name(Func::GetContinuousStates);
        if let Err(s) = self.state_call(f, out.len(), true) {
            return s;
        }
        let r = self.comp.me_states(out);
        self.answer(f, r)
    }

    /// fmi2GetDerivatives: an undefined model state is an error naming the variable.
    pub fn derivatives(&mut self, out: &mut [f64]) -> Status {
        let f = self.name(Func::GetDerivatives);
        if let Err(s) = self.state_call(f, out.len(), true) {
            return s;
        }
        match self.comp.me_derivatives(&mut self.store, out) {
            Ok(()) => Status::Ok,
            Err(e) => {
                let at = format!("{f} at t = {} s", crate::units::time_text(&self.time));
                self.answer(&at, Err(e))
            }
        }
    }

    /// fmi2GetNominalsOfContinuousStates: 1 for every state.
    pub fn nominals(&mut self, out: &mut [f64]) -> Status {
        if let Err(s) = self.state_call(self.name(Func::GetNominals), out.len(), false) {
            return s;
        }
        out.fill(1.0);
        Status::Ok
    }

    /// fmi2GetEventIndicators: this FMU has none.
    pub fn event_indicators(&mut self, n: usize) -> Status {
        let f = self.name(Func::GetEventIndicators);
        if let Err(s) = self.require_model_exchange(f) {
            return s;
        }
        if n != 0 {
            return self.error(&format!(
                "{f}: ni = {n}, expected 0 (numberOfEventIndicators is 0)"
            ));
        }
        Status::Ok
    }

    /// A snapshot of everything (fmi2GetFMUstate).
    pub fn snapshot(&self) -> Box<dyn Any + Send> {
        Box::new(Snapshot {
            phase: self.phase,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            store: self.store.clone(),
            comp: self.comp.clone(),
            set_up: self.set_up,
        })
    }

    /// Restore a snapshot (fmi2SetFMUstate); one of another FMU is refused.
    pub fn restore(&mut self, state: &(dyn Any + Send)) -> Status {
        match state.downcast_ref::<Snapshot<C>>() {
            Some(s) => {
                self.phase = s.phase;
                self.time = s.time;
                self.last_successful_time = s.time;
                self.start_time = s.start_time;
                self.stop_time = s.stop_time;
                self.store = s.store.clone();
                self.comp = s.comp.clone();
                self.set_up = s.set_up;
                Status::Ok
            }
            None => self.error(&format!(
                "{}: the state belongs to another FMU",
                self.name(Func::SetState)
            )),
        }
    }

    /// Serialize a snapshot (self-contained bytes).
    pub fn serialize(&self, state: &(dyn Any + Send)) -> Result<Vec<u8>, Status> {
        let s = state.downcast_ref::<Snapshot<C>>().ok_or_else(|| {
            self.error(&format!(
                "{}: the state belongs to another FMU",
                self.name(Func::SerializeState)
            ))
        })?;
        let mut w = Writer::header(&self.desc.guid);
        w.u32(match s.phase {
            Phase::Instantiated => 0,
            Phase::Initialization => 1,
            Phase::StepComplete => 2,
            Phase::StepFailed => 3,
            Phase::Terminated => 4,
            Phase::Error => 5,
            Phase::Fatal => 6,
            Phase::EventMode => 7,
            Phase::ContinuousTimeMode => 8,
        });
        w.f64(s.time);
        w.f64(s.start_time);
        w.bool(s.stop_time.is_some());
        w.f64(s.stop_time.unwrap_or(0.0));
        w.bool(s.set_up);
        w.u64(s.store.len() as u64);
        for i in 0..s.store.len() {
            match &s.store.value(i) {
                Value::Real(x) => {
                    w.u32(0);
                    w.f64(*x)
                }
                Value::Integer(k) => {
                    w.u32(1);
                    w.u64(*k as i64 as u64)
                }
                Value::Boolean(b) => {
                    w.u32(2);
                    w.bool(*b)
                }
                Value::String(t) => {
                    w.u32(3);
                    w.str(t)
                }
            }
        }
        s.comp.encode(&mut w);
        Ok(w.finish())
    }

    /// Rebuild a snapshot from bytes; anything wrong is an error, never a crash.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Status> {
        let f = self.name(Func::DeserializeState);
        let fail = |e: StateError| self.error(&format!("{f}: {e}"));
        let info = &self.desc.info;
        let mut r = Reader::open(bytes, &self.desc.guid).map_err(fail)?;
        let inner = (|| -> Result<Snapshot<C>, StateError> {
            let phase = match r.u32()? {
                0 => Phase::Instantiated,
                1 => Phase::Initialization,
                2 => Phase::StepComplete,
                3 => Phase::StepFailed,
                4 => Phase::Terminated,
                5 => Phase::Error,
                6 => Phase::Fatal,
                7 => Phase::EventMode,
                8 => Phase::ContinuousTimeMode,
                k => return Err(StateError::Content(format!("unknown phase {k}"))),
            };
            let time = r.f64()?;
            let start_time = r.f64()?;
            if !(time.is_finite() && start_time.is_finite()) {
                return Err(StateError::Corrupt(format!(
                    "time {time}, start time {start_time}"
                )));
            }
            let has_stop = r.bool()?;
            let stop = r.f64()?;
            if has_stop && !stop.is_finite() {
                return Err(StateError::Corrupt(format!("stop time {stop}")));
            }
            let set_up = r.bool()?;
            let n = r.u64()?;
            if n != info.variables.len() as u64 {
                return Err(StateError::Content(format!(
                    "{n} variables, this FMU has {}",
                    info.variables.len()
                )));
            }
            let mut store = Store::new(info);
            for i in 0..info.variables.len() {
                let v = match r.u32()? {
                    0 => {
                        let x = r.f64()?;
                        if !x.is_finite() {
                            return Err(StateError::Corrupt(format!(
                                "{} = {x}",
                                info.variables[i].name
                            )));
                        }
                        Value::Real(x)
                    }
                    1 => Value::Integer(r.u64()? as i64 as i32),
                    2 => Value::Boolean(r.bool()?),
                    3 => Value::String(r.str()?),
                    k => return Err(StateError::Content(format!("unknown value tag {k}"))),
                };
                if std::mem::discriminant(&v) != std::mem::discriminant(&store.value(i)) {
                    return Err(StateError::Content(format!(
                        "variable {} has the wrong type",
                        info.variables[i].name
                    )));
                }
                store.set(i, v);
            }
            let mut comp = C::new(self.desc);
            if set_up {
                // Rebuild the model from the parameters, then restore the stored values and
                // the dynamic state on top.
                let mut scratch = store.clone();
                comp.setup(&mut scratch, start_time, &mut |_, _| {})
                    .map_err(|e| StateError::Content(e.to_string()))?;
            }
            comp.decode(&mut r).map_err(|e| match e {
                ComponentError::State(s) => s,
                other => StateError::Content(other.to_string()),
            })?;
            r.finish()?;
            Ok(Snapshot {
                phase,
                time,
                start_time,
                stop_time: has_stop.then_some(stop),
                store,
                comp,
                set_up,
            })
        })();
        inner
            .map(|s| Box::new(s) as Box<dyn Any + Send>)
            .map_err(fail)
    }
}
