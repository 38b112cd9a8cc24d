//! What an imported instance calls, one binding per FMI version behind one trait: `binding2.rs`
//! (FMI 2.0: its common, Co-Simulation and Model Exchange functions) and `binding3.rs` (FMI 3.0).
//! [`super::instance::Instance`] follows the state machine and reports errors; it never asks
//! which version it runs. Each binding names the functions in its own API's words.

use super::library::EventInfo;
use crate::error::ImportError;
use std::ffi::{c_char, c_int, c_void};

/// One call into a live instance: its component pointer, its name (for refusals), and the check
/// that turns a function's status into an error carrying the FMU's last messages.
pub(super) struct Call<'a> {
    pub c: *mut c_void,
    pub name: &'a str,
    pub check: &'a dyn Fn(&'static str, c_int) -> Result<c_int, ImportError>,
}

impl Call<'_> {
    /// A refusal before any call: the instance's name, then `message`.
    pub fn refuse(&self, message: String) -> ImportError {
        ImportError::Usage(format!("{}: {message}", self.name))
    }
    /// The status `s` of `function`, as `Ok(())` or the error (OK and Warning, the statuses of
    /// nearly every call, without calling out).
    #[inline]
    pub fn ok(&self, function: &'static str, s: c_int) -> Result<(), ImportError> {
        if s <= crate::fmi_schema::fmi2_types::status::WARNING {
            return Ok(());
        }
        (self.check)(function, s).map(|_| ())
    }
}

/// What the model description declares of the capabilities whose functions are looked up
/// optionally (the interface the instance was made for).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Declared {
    /// canGetAndSetFMUstate.
    pub state: bool,
    /// providesDirectionalDerivative(s).
    pub directional: bool,
    /// canInterpolateInputs.
    pub input_derivatives: bool,
    /// maxOutputDerivativeOrder > 0.
    pub output_derivatives: bool,
}

impl Call<'_> {
    /// The function `function` that the binary does not export, which this call needs: named
    /// with the capability flag `flag` the description sets to `declared`.
    pub fn lacking(&self, function: &str, flag: &str, declared: bool) -> ImportError {
        if declared {
            self.refuse(format!(
                "the model description declares {flag}, but the binary does not export \
                 {function}: the description and the binary disagree"
            ))
        } else {
            self.refuse(format!(
                "this run calls {function}, which the binary does not export (the model \
                 description does not declare {flag}: the FMU does not offer it)"
            ))
        }
    }
}

/// Start, stop and relative tolerance of the experiment (FMI 2 gives them in
/// fmi2SetupExperiment, FMI 3 in fmi3EnterInitializationMode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Experiment {
    pub start: f64,
    pub stop: Option<f64>,
    pub tolerance: Option<f64>,
}

/// How a communication step ended (FMI 3 with event mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepEnd {
    /// The FMU ended the simulation in the step, at this time.
    pub ended: Option<f64>,
    /// The FMU needs event mode before the next step.
    pub event: bool,
    /// The FMU returned early, at this time.
    pub early: Option<f64>,
}

/// The functions of one FMI version, for one instance. Every method is given a [`Call`] on a
/// live instance of this binding (the instance guarantees it).
pub(super) trait Binding: Send {
    /// The API this binding calls (whose words its messages use).
    fn api(&self) -> crate::fmi_schema::api::Api;
    /// Free the instance (and the FMU state `saved`, if not NULL). Called once, at drop.
    fn free(&self, c: *mut c_void, saved: &mut *mut c_void);
    /// Keep the FMU state in `saved` (NULL: a new one; else overwritten).
    fn save_state(&self, k: &Call, saved: &mut *mut c_void) -> Result<(), ImportError>;
    fn restore_state(&self, k: &Call, saved: *mut c_void) -> Result<(), ImportError>;
    /// The experiment is known (FMI 2 passes it on now; FMI 3 at initialisation).
    fn setup_experiment(&self, k: &Call, e: &Experiment) -> Result<(), ImportError>;
    fn enter_initialization(&self, k: &Call, e: &Experiment) -> Result<(), ImportError>;
    fn exit_initialization(&self, k: &Call) -> Result<(), ImportError>;
    fn terminate(&self, k: &Call) -> Result<(), ImportError>;
    fn reset(&self, k: &Call) -> Result<(), ImportError>;
    /// One communication step: `Ok(None)` when it completed, `Ok(Some(t))` when the FMU ended
    /// the simulation in it, `t` its last successful time.
    fn do_step(&self, k: &Call, t: f64, h: f64) -> Result<Option<f64>, ImportError>;
    /// One communication step of an instance made with event mode (FMI 3): where it ended,
    /// whether it needs event handling, and where it returned early.
    fn do_step_events(&self, k: &Call, t: f64, h: f64) -> Result<StepEnd, ImportError> {
        self.do_step(k, t, h).map(|ended| StepEnd {
            ended,
            ..StepEnd::default()
        })
    }
    /// FMI 3 Co-Simulation: back to step mode after event mode.
    fn enter_step_mode(&self, k: &Call) -> Result<(), ImportError> {
        Err(k.refuse("step mode is FMI 3's; this FMU is not".into()))
    }

    fn get_real(&self, k: &Call, vrs: &[u32], out: &mut [f64]) -> Result<(), ImportError>;
    fn get_integer(&self, k: &Call, vrs: &[u32], out: &mut [i64]) -> Result<(), ImportError>;
    fn get_boolean(&self, k: &Call, vrs: &[u32], out: &mut [bool]) -> Result<(), ImportError>;
    /// The strings' pointers (valid until the next call into the instance).
    fn get_string(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [*const c_char],
    ) -> Result<(), ImportError>;
    fn set_real(&self, k: &Call, vrs: &[u32], v: &[f64]) -> Result<(), ImportError>;
    fn set_integer(&self, k: &Call, vrs: &[u32], v: &[i64]) -> Result<(), ImportError>;
    fn set_boolean(&self, k: &Call, vrs: &[u32], v: &[bool]) -> Result<(), ImportError>;
    fn set_string(&self, k: &Call, vrs: &[u32], v: &[*const c_char]) -> Result<(), ImportError>;
    /// FMI 3's Binary values (FMI 2 has none).
    fn get_binary(&self, k: &Call, _vrs: &[u32], _out: &mut [Vec<u8>]) -> Result<(), ImportError> {
        Err(k.refuse("Binary variables are FMI 3's; this FMU is not".into()))
    }
    fn set_binary(&self, k: &Call, _vrs: &[u32], _v: &[Vec<u8>]) -> Result<(), ImportError> {
        Err(k.refuse("Binary variables are FMI 3's; this FMU is not".into()))
    }
    /// First derivatives of Real inputs for the next steps.
    fn set_real_input_derivatives(
        &self,
        k: &Call,
        vrs: &[u32],
        v: &[f64],
    ) -> Result<(), ImportError>;
    /// First derivatives of Real outputs.
    fn get_real_output_derivatives(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), ImportError>;
    /// `out[k]` = the sum over j of d(unknowns[k])/d(knowns[j]) seed[j].
    fn get_directional_derivative(
        &self,
        k: &Call,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ImportError>;

    // Model Exchange.
    fn new_discrete_states(&self, k: &Call, info: &mut EventInfo) -> Result<(), ImportError>;
    fn get_event_indicators(&self, k: &Call, z: &mut [f64]) -> Result<(), ImportError>;
    fn enter_event_mode(&self, k: &Call) -> Result<(), ImportError>;
    fn enter_continuous_time_mode(&self, k: &Call) -> Result<(), ImportError>;
    /// (enter event mode, terminate simulation).
    fn completed_integrator_step(&self, k: &Call) -> Result<(bool, bool), ImportError>;
    fn set_time(&self, k: &Call, t: f64) -> Result<(), ImportError>;
    fn set_continuous_states(&self, k: &Call, x: &[f64]) -> Result<(), ImportError>;
    fn get_continuous_states(&self, k: &Call, x: &mut [f64]) -> Result<(), ImportError>;
    fn get_derivatives(&self, k: &Call, dx: &mut [f64]) -> Result<(), ImportError>;
}
