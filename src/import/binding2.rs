//! The FMI 2.0 binding of an imported instance: the functions every FMU exports, and those of
//! the interface the instance was made for (Co-Simulation or Model Exchange; the other is None,
//! and a call into it is refused with the function's name).

use super::binding::{Binding, Call, Declared, Experiment};
use super::library::{Api, CsApi, EventInfo, MeApi};
use crate::error::ImportError;
use crate::fmi_schema::api;
use crate::fmi_schema::fmi2_types::status::{DISCARD, WARNING};
use std::ffi::{c_char, c_int, c_void};
use std::sync::Arc;

pub(super) struct Fmi2Binding {
    pub api: Arc<Api>,
    pub cs: Option<Arc<CsApi>>,
    pub me: Option<Arc<MeApi>>,
    pub declared: Declared,
}

impl Fmi2Binding {
    fn cs(&self, k: &Call, function: &str) -> Result<&CsApi, ImportError> {
        self.cs
            .as_deref()
            .ok_or_else(|| k.refuse(format!("{function} on a Model Exchange instance")))
    }
    fn me(&self, k: &Call, function: &str) -> Result<&MeApi, ImportError> {
        self.me
            .as_deref()
            .ok_or_else(|| k.refuse(format!("{function} on a Co-Simulation instance")))
    }
}

/// `n` values: the shorter of the references and the values given.
fn count<T>(vrs: &[u32], v: &[T]) -> usize {
    vrs.len().min(v.len())
}

// SAFETY (every call below): `k.c` is a live instance of this binding's FMU (the Call's
// guarantee); the pointers passed point into slices at least as long as the count passed with
// them, alive for the call.
impl Binding for Fmi2Binding {
    fn api(&self) -> api::Api {
        api::Api::Fmi2
    }

    fn free(&self, c: *mut c_void, saved: &mut *mut c_void) {
        if !saved.is_null()
            && let Some(free) = self.api.free_fmu_state
        {
            // SAFETY: the state was returned by fmi2GetFMUstate for this instance.
            unsafe { free(c, saved) };
        }
        // SAFETY: c was returned by fmi2Instantiate and is freed once, here.
        unsafe { (self.api.free_instance)(c) };
    }

    fn save_state(&self, k: &Call, saved: &mut *mut c_void) -> Result<(), ImportError> {
        let f = self.api.get_fmu_state.ok_or_else(|| {
            k.lacking(
                "fmi2GetFMUstate",
                "canGetAndSetFMUstate",
                self.declared.state,
            )
        })?;
        k.ok("fmi2GetFMUstate", unsafe { f(k.c, saved) })
    }
    fn restore_state(&self, k: &Call, saved: *mut c_void) -> Result<(), ImportError> {
        let f = self.api.set_fmu_state.ok_or_else(|| {
            k.lacking(
                "fmi2SetFMUstate",
                "canGetAndSetFMUstate",
                self.declared.state,
            )
        })?;
        k.ok("fmi2SetFMUstate", unsafe { f(k.c, saved) })
    }

    fn setup_experiment(&self, k: &Call, e: &Experiment) -> Result<(), ImportError> {
        let s = unsafe {
            (self.api.setup_experiment)(
                k.c,
                c_int::from(e.tolerance.is_some()),
                e.tolerance.unwrap_or(0.0),
                e.start,
                c_int::from(e.stop.is_some()),
                e.stop.unwrap_or(0.0),
            )
        };
        k.ok("fmi2SetupExperiment", s)
    }
    fn enter_initialization(&self, k: &Call, _e: &Experiment) -> Result<(), ImportError> {
        k.ok("fmi2EnterInitializationMode", unsafe {
            (self.api.enter_initialization_mode)(k.c)
        })
    }
    fn exit_initialization(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi2ExitInitializationMode", unsafe {
            (self.api.exit_initialization_mode)(k.c)
        })
    }
    fn terminate(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi2Terminate", unsafe { (self.api.terminate)(k.c) })
    }
    fn reset(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi2Reset", unsafe { (self.api.reset)(k.c) })
    }

    fn do_step(&self, k: &Call, t: f64, h: f64) -> Result<Option<f64>, ImportError> {
        let cs = self.cs(k, "fmi2DoStep")?;
        let s = unsafe { (cs.do_step)(k.c, t, h, 1) };
        if s == DISCARD
            && let (Some(boolean_status), Some(real_status)) =
                (cs.get_boolean_status, cs.get_real_status)
        {
            // fmi2StatusKind: fmi2LastSuccessfulTime = 2, fmi2Terminated = 3. (Without the
            // status functions the discarded step is reported as it is.)
            let mut terminated = 0;
            let q = unsafe { boolean_status(k.c, 3, &mut terminated) };
            if q <= WARNING && terminated != 0 {
                let mut last = t;
                let q = unsafe { real_status(k.c, 2, &mut last) };
                if q > WARNING || !last.is_finite() {
                    last = t;
                }
                return Ok(Some(last));
            }
        }
        k.ok("fmi2DoStep", s).map(|_| None)
    }

    fn get_real(&self, k: &Call, vrs: &[u32], out: &mut [f64]) -> Result<(), ImportError> {
        let n = count(vrs, out);
        k.ok("fmi2GetReal", unsafe {
            (self.api.get_real)(k.c, vrs.as_ptr(), n, out.as_mut_ptr())
        })
    }
    fn get_integer(&self, k: &Call, vrs: &[u32], out: &mut [i64]) -> Result<(), ImportError> {
        let mut b = vec![0 as c_int; count(vrs, out)];
        k.ok("fmi2GetInteger", unsafe {
            (self.api.get_integer)(k.c, vrs.as_ptr(), b.len(), b.as_mut_ptr())
        })?;
        for (o, v) in out.iter_mut().zip(b) {
            *o = i64::from(v);
        }
        Ok(())
    }
    fn get_boolean(&self, k: &Call, vrs: &[u32], out: &mut [bool]) -> Result<(), ImportError> {
        let mut b = vec![0 as c_int; count(vrs, out)];
        k.ok("fmi2GetBoolean", unsafe {
            (self.api.get_boolean)(k.c, vrs.as_ptr(), b.len(), b.as_mut_ptr())
        })?;
        for (o, v) in out.iter_mut().zip(b) {
            *o = v != 0;
        }
        Ok(())
    }
    fn get_string(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [*const c_char],
    ) -> Result<(), ImportError> {
        let n = count(vrs, out);
        k.ok("fmi2GetString", unsafe {
            (self.api.get_string)(k.c, vrs.as_ptr(), n, out.as_mut_ptr())
        })
    }
    fn set_real(&self, k: &Call, vrs: &[u32], v: &[f64]) -> Result<(), ImportError> {
        k.ok("fmi2SetReal", unsafe {
            (self.api.set_real)(k.c, vrs.as_ptr(), count(vrs, v), v.as_ptr())
        })
    }
    fn set_integer(&self, k: &Call, vrs: &[u32], v: &[i64]) -> Result<(), ImportError> {
        // An FMI 2 Integer is 32 bits: a wider value is refused, naming it.
        let b = vrs
            .iter()
            .zip(v)
            .map(|(vr, x)| {
                c_int::try_from(*x).map_err(|_| {
                    k.refuse(format!(
                        "{x} for value reference {vr}: out of the range of an FMI 2 Integer ({} to {})",
                        c_int::MIN,
                        c_int::MAX
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        k.ok("fmi2SetInteger", unsafe {
            (self.api.set_integer)(k.c, vrs.as_ptr(), count(vrs, &b), b.as_ptr())
        })
    }
    fn set_boolean(&self, k: &Call, vrs: &[u32], v: &[bool]) -> Result<(), ImportError> {
        let b: Vec<c_int> = v.iter().map(|x| c_int::from(*x)).collect();
        k.ok("fmi2SetBoolean", unsafe {
            (self.api.set_boolean)(k.c, vrs.as_ptr(), count(vrs, &b), b.as_ptr())
        })
    }
    fn set_string(&self, k: &Call, vrs: &[u32], v: &[*const c_char]) -> Result<(), ImportError> {
        k.ok("fmi2SetString", unsafe {
            (self.api.set_string)(k.c, vrs.as_ptr(), count(vrs, v), v.as_ptr())
        })
    }

    fn set_real_input_derivatives(
        &self,
        k: &Call,
        vrs: &[u32],
        v: &[f64],
    ) -> Result<(), ImportError> {
        let f = "fmi2SetRealInputDerivatives";
        let cs = self.cs(k, f)?;
        let set = cs
            .set_real_input_derivatives
            .ok_or_else(|| k.lacking(f, "canInterpolateInputs", self.declared.input_derivatives))?;
        let order = vec![1 as c_int; vrs.len()];
        k.ok(f, unsafe {
            set(k.c, vrs.as_ptr(), count(vrs, v), order.as_ptr(), v.as_ptr())
        })
    }
    fn get_real_output_derivatives(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        let f = "fmi2GetRealOutputDerivatives";
        let cs = self.cs(k, f)?;
        let get = cs.get_real_output_derivatives.ok_or_else(|| {
            k.lacking(
                f,
                "maxOutputDerivativeOrder > 0",
                self.declared.output_derivatives,
            )
        })?;
        let order = vec![1 as c_int; vrs.len()];
        k.ok(f, unsafe {
            get(
                k.c,
                vrs.as_ptr(),
                count(vrs, out),
                order.as_ptr(),
                out.as_mut_ptr(),
            )
        })
    }
    fn get_directional_derivative(
        &self,
        k: &Call,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        let f = "fmi2GetDirectionalDerivative";
        let get = self.api.get_directional_derivative.ok_or_else(|| {
            k.lacking(
                f,
                "providesDirectionalDerivative",
                self.declared.directional,
            )
        })?;
        let s = unsafe {
            get(
                k.c,
                unknowns.as_ptr(),
                count(unknowns, out),
                knowns.as_ptr(),
                count(knowns, seed),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        k.ok("fmi2GetDirectionalDerivative", s)
    }

    fn new_discrete_states(&self, k: &Call, info: &mut EventInfo) -> Result<(), ImportError> {
        let f = "fmi2NewDiscreteStates";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.new_discrete_states)(k.c, info) })
    }
    fn get_event_indicators(&self, k: &Call, z: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi2GetEventIndicators";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_event_indicators)(k.c, z.as_mut_ptr(), z.len())
        })
    }
    fn enter_event_mode(&self, k: &Call) -> Result<(), ImportError> {
        let f = "fmi2EnterEventMode";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.enter_event_mode)(k.c) })
    }
    fn enter_continuous_time_mode(&self, k: &Call) -> Result<(), ImportError> {
        let f = "fmi2EnterContinuousTimeMode";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.enter_continuous_time_mode)(k.c) })
    }
    fn completed_integrator_step(&self, k: &Call) -> Result<(bool, bool), ImportError> {
        let f = "fmi2CompletedIntegratorStep";
        let me = self.me(k, f)?;
        let (mut e, mut t) = (0, 0);
        k.ok(f, unsafe {
            (me.completed_integrator_step)(k.c, 1, &mut e, &mut t)
        })?;
        Ok((e != 0, t != 0))
    }
    fn set_time(&self, k: &Call, t: f64) -> Result<(), ImportError> {
        let f = "fmi2SetTime";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.set_time)(k.c, t) })
    }
    fn set_continuous_states(&self, k: &Call, x: &[f64]) -> Result<(), ImportError> {
        let f = "fmi2SetContinuousStates";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.set_continuous_states)(k.c, x.as_ptr(), x.len())
        })
    }
    fn get_continuous_states(&self, k: &Call, x: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi2GetContinuousStates";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_continuous_states)(k.c, x.as_mut_ptr(), x.len())
        })
    }
    fn get_derivatives(&self, k: &Call, dx: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi2GetDerivatives";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_derivatives)(k.c, dx.as_mut_ptr(), dx.len())
        })
    }
}
