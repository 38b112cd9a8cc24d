//! The FMI 3.0 binding of an imported instance: the common and Co-Simulation functions, the
//! Model Exchange ones for an instance made for it, each variable's FMI 3 type (every numeric
//! type is read and written by it), and refusals in FMI 3's words for what this importer does
//! not call on an FMI 3 FMU (input derivatives, which FMI 3 does not have).

use super::binding::{Binding, Call, Experiment, StepEnd};
use super::library::{Api3, EventInfo, Me3Api};
use crate::error::ImportError;
use crate::fmi_schema::api;
use crate::fmi_schema::fmi2_types::status::DISCARD;
use std::collections::BTreeMap;
use std::ffi::{c_char, c_void};
use std::sync::Arc;

/// One value of variable `vr` through the FMI 3 getter `$f` (named `$name`) into `$out`.
macro_rules! get_one {
    ($self:ident, $k:ident, $f:ident, $name:literal, $vr:expr, $out:expr) => {
        $k.ok($name, unsafe { ($self.api.$f)($k.c, $vr, 1, $out, 1) })?
    };
}

/// One value `$v` of variable `vr` through the FMI 3 setter `$f` (named `$name`).
macro_rules! set_one {
    ($self:ident, $k:ident, $f:ident, $name:literal, $vr:expr, $v:expr) => {
        $k.ok($name, unsafe { ($self.api.$f)($k.c, $vr, 1, $v, 1) })?
    };
}

/// Each variable's FMI 3 type by value reference.
pub(super) type Fmi3Types = BTreeMap<u32, String>;

/// Array elements imported as scalars: element value reference -> (array value reference,
/// index, length).
pub(super) type Fmi3Elements = BTreeMap<u32, (u32, usize, usize)>;

pub(super) struct Fmi3Binding {
    pub api: Arc<Api3>,
    pub declared: super::binding::Declared,
    pub types: Arc<Fmi3Types>,
    pub elements: Arc<Fmi3Elements>,
    /// The Model Exchange functions (an instance made for Model Exchange; else None).
    pub me: Option<Arc<Me3Api>>,
}

impl Fmi3Binding {
    /// The FMI 3 type of the variable `vr` (as the description declares it).
    fn type_of(&self, vr: u32) -> &str {
        self.types.get(&vr).map_or("", |t| t.as_str())
    }
    /// A variable read or written as a type it does not have (`expected` being the FMI 3
    /// types that call serves).
    fn untyped(&self, k: &Call, vr: u32, expected: &str) -> ImportError {
        let t = self.type_of(vr);
        k.refuse(format!(
            "value reference {vr} is {}: expected one of the {expected}",
            if t.is_empty() {
                "no scalar variable of the description".to_string()
            } else {
                format!("an FMI 3 {t}")
            }
        ))
    }
    /// The whole Real array `vr` of `len` elements.
    fn get_array(&self, k: &Call, vr: u32, len: usize) -> Result<Vec<f64>, ImportError> {
        let mut a = vec![0.0; len];
        match self.type_of(vr) {
            "Float32" => {
                let mut b = vec![0f32; len];
                k.ok("fmi3GetFloat32", unsafe {
                    (self.api.get_float32)(k.c, &vr, 1, b.as_mut_ptr(), len)
                })?;
                a.iter_mut().zip(b).for_each(|(x, y)| *x = f64::from(y));
            }
            _ => k.ok("fmi3GetFloat64", unsafe {
                (self.api.get_float64)(k.c, &vr, 1, a.as_mut_ptr(), len)
            })?,
        }
        Ok(a)
    }
    fn set_array(&self, k: &Call, vr: u32, a: &[f64]) -> Result<(), ImportError> {
        match self.type_of(vr) {
            "Float32" => {
                let b: Vec<f32> = a.iter().map(|x| *x as f32).collect();
                k.ok("fmi3SetFloat32", unsafe {
                    (self.api.set_float32)(k.c, &vr, 1, b.as_ptr(), b.len())
                })
            }
            _ => k.ok("fmi3SetFloat64", unsafe {
                (self.api.set_float64)(k.c, &vr, 1, a.as_ptr(), a.len())
            }),
        }
    }
    /// Reals some of which are array elements: each array read once, in full.
    fn get_real_elements(&self, k: &Call, vrs: &[u32], out: &mut [f64]) -> Result<(), ImportError> {
        let mut arrays: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
        for (o, vr) in out.iter_mut().zip(vrs) {
            match self.elements.get(vr) {
                Some(&(avr, i, len)) => {
                    let a = match arrays.entry(avr) {
                        std::collections::btree_map::Entry::Occupied(e) => e.into_mut(),
                        std::collections::btree_map::Entry::Vacant(e) => {
                            e.insert(self.get_array(k, avr, len)?)
                        }
                    };
                    *o = a[i];
                }
                None => self.get_real(k, std::slice::from_ref(vr), std::slice::from_mut(o))?,
            }
        }
        Ok(())
    }
    /// Reals some of which are array elements: each array read, changed where given, and
    /// written back once.
    fn set_real_elements(&self, k: &Call, vrs: &[u32], v: &[f64]) -> Result<(), ImportError> {
        let mut arrays: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
        for (x, vr) in v.iter().zip(vrs) {
            match self.elements.get(vr) {
                Some(&(avr, i, len)) => {
                    let a = match arrays.entry(avr) {
                        std::collections::btree_map::Entry::Occupied(e) => e.into_mut(),
                        std::collections::btree_map::Entry::Vacant(e) => {
                            e.insert(self.get_array(k, avr, len)?)
                        }
                    };
                    a[i] = *x;
                }
                None => self.set_real(k, std::slice::from_ref(vr), std::slice::from_ref(x))?,
            }
        }
        for (avr, a) in arrays {
            self.set_array(k, avr, &a)?;
        }
        Ok(())
    }

    fn me(&self, k: &Call, function: &str) -> Result<&Me3Api, ImportError> {
        self.me
            .as_deref()
            .ok_or_else(|| k.refuse(format!("{function} on a Co-Simulation instance")))
    }
}

// SAFETY (every call below): `k.c` is a live instance of this binding's FMU (the Call's
// guarantee); the pointers passed point into slices at least as long as the count passed with
// them, alive for the call.
impl Binding for Fmi3Binding {
    fn api(&self) -> api::Api {
        api::Api::Fmi3
    }

    fn free(&self, c: *mut c_void, saved: &mut *mut c_void) {
        if !saved.is_null()
            && let Some(free) = self.api.free_fmu_state
        {
            // SAFETY: the state was returned by fmi3GetFMUState for this instance.
            unsafe { free(c, saved) };
        }
        // SAFETY: c was returned by fmi3InstantiateCoSimulation and is freed once, here.
        unsafe { (self.api.free_instance)(c) };
    }

    fn save_state(&self, k: &Call, saved: &mut *mut c_void) -> Result<(), ImportError> {
        let f = self.api.get_fmu_state.ok_or_else(|| {
            k.lacking(
                "fmi3GetFMUState",
                "canGetAndSetFMUState",
                self.declared.state,
            )
        })?;
        k.ok("fmi3GetFMUState", unsafe { f(k.c, saved) })
    }
    fn restore_state(&self, k: &Call, saved: *mut c_void) -> Result<(), ImportError> {
        let f = self.api.set_fmu_state.ok_or_else(|| {
            k.lacking(
                "fmi3SetFMUState",
                "canGetAndSetFMUState",
                self.declared.state,
            )
        })?;
        k.ok("fmi3SetFMUState", unsafe { f(k.c, saved) })
    }

    fn setup_experiment(&self, _k: &Call, _e: &Experiment) -> Result<(), ImportError> {
        // FMI 3 passes the experiment to fmi3EnterInitializationMode.
        Ok(())
    }
    fn enter_initialization(&self, k: &Call, e: &Experiment) -> Result<(), ImportError> {
        let s = unsafe {
            (self.api.enter_initialization_mode)(
                k.c,
                false,
                0.0,
                e.start,
                e.stop.is_some(),
                e.stop.unwrap_or(0.0),
            )
        };
        k.ok("fmi3EnterInitializationMode", s)
    }
    fn exit_initialization(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi3ExitInitializationMode", unsafe {
            (self.api.exit_initialization_mode)(k.c)
        })
    }
    fn terminate(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi3Terminate", unsafe { (self.api.terminate)(k.c) })
    }
    fn reset(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi3Reset", unsafe { (self.api.reset)(k.c) })
    }

    fn do_step(&self, k: &Call, t: f64, h: f64) -> Result<Option<f64>, ImportError> {
        self.do_step_events(k, t, h).map(|s| s.ended)
    }
    fn do_step_events(&self, k: &Call, t: f64, h: f64) -> Result<StepEnd, ImportError> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
        let s = unsafe {
            (self.api.do_step)(
                k.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if terminate && s <= DISCARD {
            return Ok(StepEnd {
                ended: Some(last),
                ..StepEnd::default()
            });
        }
        k.ok("fmi3DoStep", s)?;
        Ok(StepEnd {
            ended: None,
            event,
            early: early.then_some(last),
        })
    }

    fn get_real(&self, k: &Call, vrs: &[u32], out: &mut [f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(out.len());
        if vrs.iter().any(|vr| self.elements.contains_key(vr)) {
            return self.get_real_elements(k, vrs, out);
        }
        if vrs.iter().all(|vr| self.type_of(*vr) == "Float64") {
            return k.ok("fmi3GetFloat64", unsafe {
                (self.api.get_float64)(k.c, vrs.as_ptr(), n, out.as_mut_ptr(), n)
            });
        }
        // One call per variable, by its FMI 3 type.
        for (o, vr) in out.iter_mut().zip(vrs) {
            match self.type_of(*vr) {
                "Float64" => get_one!(self, k, get_float64, "fmi3GetFloat64", vr, o),
                "Float32" => {
                    let mut x = 0f32;
                    get_one!(self, k, get_float32, "fmi3GetFloat32", vr, &mut x);
                    *o = f64::from(x);
                }
                _ => return Err(self.untyped(k, *vr, "Float32 and Float64 reals")),
            }
        }
        Ok(())
    }
    fn get_integer(&self, k: &Call, vrs: &[u32], out: &mut [i64]) -> Result<(), ImportError> {
        // One call per variable, by its FMI 3 type (Enumerations are Int64); a value an
        // Integer cannot hold is an error naming it.
        for (o, vr) in out.iter_mut().zip(vrs) {
            macro_rules! get_as {
                ($t:ty, $f:ident, $name:literal) => {{
                    let mut x: $t = Default::default();
                    get_one!(self, k, $f, $name, vr, &mut x);
                    *o = i64::try_from(x).map_err(|_| {
                        k.refuse(format!(
                            "value reference {vr} = {x}: beyond the 64-bit signed range this importer reads"
                        ))
                    })?;
                }};
            }
            match self.type_of(*vr) {
                "Int8" => get_as!(i8, get_int8, "fmi3GetInt8"),
                "UInt8" => get_as!(u8, get_uint8, "fmi3GetUInt8"),
                "Int16" => get_as!(i16, get_int16, "fmi3GetInt16"),
                "UInt16" => get_as!(u16, get_uint16, "fmi3GetUInt16"),
                "Int32" => get_as!(i32, get_int32, "fmi3GetInt32"),
                "UInt32" => get_as!(u32, get_uint32, "fmi3GetUInt32"),
                "Int64" | "Enumeration" => get_as!(i64, get_int64, "fmi3GetInt64"),
                "UInt64" => get_as!(u64, get_uint64, "fmi3GetUInt64"),
                _ => return Err(self.untyped(k, *vr, "integers and enumerations")),
            }
        }
        Ok(())
    }
    fn get_boolean(&self, k: &Call, vrs: &[u32], out: &mut [bool]) -> Result<(), ImportError> {
        let n = vrs.len().min(out.len());
        k.ok("fmi3GetBoolean", unsafe {
            (self.api.get_boolean)(k.c, vrs.as_ptr(), n, out.as_mut_ptr(), n)
        })
    }
    fn get_string(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [*const c_char],
    ) -> Result<(), ImportError> {
        let n = vrs.len().min(out.len());
        k.ok("fmi3GetString", unsafe {
            (self.api.get_string)(k.c, vrs.as_ptr(), n, out.as_mut_ptr(), n)
        })
    }
    fn set_real(&self, k: &Call, vrs: &[u32], v: &[f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(v.len());
        if vrs.iter().any(|vr| self.elements.contains_key(vr)) {
            return self.set_real_elements(k, vrs, v);
        }
        if vrs.iter().all(|vr| self.type_of(*vr) == "Float64") {
            return k.ok("fmi3SetFloat64", unsafe {
                (self.api.set_float64)(k.c, vrs.as_ptr(), n, v.as_ptr(), n)
            });
        }
        for (vr, x) in vrs.iter().zip(v) {
            match self.type_of(*vr) {
                "Float64" => set_one!(self, k, set_float64, "fmi3SetFloat64", vr, x),
                // (Rounded to the nearest Float32, as a Float32 variable holds it.)
                "Float32" => set_one!(self, k, set_float32, "fmi3SetFloat32", vr, &(*x as f32)),
                _ => return Err(self.untyped(k, *vr, "Float32 and Float64 reals")),
            }
        }
        Ok(())
    }
    fn set_integer(&self, k: &Call, vrs: &[u32], v: &[i64]) -> Result<(), ImportError> {
        for (vr, x) in vrs.iter().zip(v) {
            macro_rules! set_as {
                ($t:ty, $f:ident, $name:literal) => {{
                    let y = <$t>::try_from(*x).map_err(|_| {
                        k.refuse(format!(
                            "{x} for value reference {vr}: out of the range of its FMI 3 type {} ({} to {})",
                            self.type_of(*vr),
                            <$t>::MIN,
                            <$t>::MAX
                        ))
                    })?;
                    set_one!(self, k, $f, $name, vr, &y);
                }};
            }
            match self.type_of(*vr) {
                "Int8" => set_as!(i8, set_int8, "fmi3SetInt8"),
                "UInt8" => set_as!(u8, set_uint8, "fmi3SetUInt8"),
                "Int16" => set_as!(i16, set_int16, "fmi3SetInt16"),
                "UInt16" => set_as!(u16, set_uint16, "fmi3SetUInt16"),
                "Int32" => set_as!(i32, set_int32, "fmi3SetInt32"),
                "UInt32" => set_as!(u32, set_uint32, "fmi3SetUInt32"),
                "Int64" | "Enumeration" => set_as!(i64, set_int64, "fmi3SetInt64"),
                "UInt64" => set_as!(u64, set_uint64, "fmi3SetUInt64"),
                _ => return Err(self.untyped(k, *vr, "integers and enumerations")),
            }
        }
        Ok(())
    }
    fn set_boolean(&self, k: &Call, vrs: &[u32], v: &[bool]) -> Result<(), ImportError> {
        let n = vrs.len().min(v.len());
        k.ok("fmi3SetBoolean", unsafe {
            (self.api.set_boolean)(k.c, vrs.as_ptr(), n, v.as_ptr(), n)
        })
    }
    fn set_string(&self, k: &Call, vrs: &[u32], v: &[*const c_char]) -> Result<(), ImportError> {
        let n = vrs.len().min(v.len());
        k.ok("fmi3SetString", unsafe {
            (self.api.set_string)(k.c, vrs.as_ptr(), n, v.as_ptr(), n)
        })
    }

    fn get_binary(&self, k: &Call, vrs: &[u32], out: &mut [Vec<u8>]) -> Result<(), ImportError> {
        let n = vrs.len().min(out.len());
        let mut sizes = vec![0usize; n];
        let mut ptrs = vec![std::ptr::null::<u8>(); n];
        k.ok("fmi3GetBinary", unsafe {
            (self.api.get_binary)(
                k.c,
                vrs.as_ptr(),
                n,
                sizes.as_mut_ptr(),
                ptrs.as_mut_ptr(),
                n,
            )
        })?;
        for ((o, p), s) in out.iter_mut().zip(ptrs).zip(sizes) {
            *o = if p.is_null() || s == 0 {
                Vec::new()
            } else {
                // SAFETY: `s` bytes of the FMU's, valid until its next call.
                unsafe { std::slice::from_raw_parts(p, s) }.to_vec()
            };
        }
        Ok(())
    }
    fn set_binary(&self, k: &Call, vrs: &[u32], v: &[Vec<u8>]) -> Result<(), ImportError> {
        let n = vrs.len().min(v.len());
        let sizes: Vec<usize> = v.iter().map(Vec::len).collect();
        let ptrs: Vec<*const u8> = v.iter().map(|b| b.as_ptr()).collect();
        k.ok("fmi3SetBinary", unsafe {
            (self.api.set_binary)(k.c, vrs.as_ptr(), n, sizes.as_ptr(), ptrs.as_ptr(), n)
        })
    }
    fn set_real_input_derivatives(
        &self,
        k: &Call,
        _vrs: &[u32],
        _v: &[f64],
    ) -> Result<(), ImportError> {
        Err(k.refuse(
            "FMI 3 has no fmi2SetRealInputDerivatives (its inputs are set at intermediate \
             points instead); run without input derivatives"
                .into(),
        ))
    }
    fn get_real_output_derivatives(
        &self,
        k: &Call,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        let get = self.api.get_output_derivatives.ok_or_else(|| {
            k.lacking(
                "fmi3GetOutputDerivatives",
                "maxOutputDerivativeOrder > 0",
                self.declared.output_derivatives,
            )
        })?;
        let n = vrs.len().min(out.len());
        let order = vec![1; n];
        k.ok("fmi3GetOutputDerivatives", unsafe {
            get(k.c, vrs.as_ptr(), n, order.as_ptr(), out.as_mut_ptr(), n)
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
        // Scalar knowns and unknowns: one seed value per known, one result per unknown.
        let (nu, nk) = (unknowns.len().min(out.len()), knowns.len().min(seed.len()));
        let get = self.api.get_directional_derivative.ok_or_else(|| {
            k.lacking(
                "fmi3GetDirectionalDerivative",
                "providesDirectionalDerivatives",
                self.declared.directional,
            )
        })?;
        let s = unsafe {
            get(
                k.c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nk,
                out.as_mut_ptr(),
                nu,
            )
        };
        k.ok("fmi3GetDirectionalDerivative", s)
    }

    fn new_discrete_states(&self, k: &Call, info: &mut EventInfo) -> Result<(), ImportError> {
        let f = "fmi3UpdateDiscreteStates";
        let (mut update, mut terminate, mut nominals, mut values, mut defined, mut next) =
            (false, false, false, false, false, 0.0);
        k.ok(f, unsafe {
            (self.api.update_discrete_states)(
                k.c,
                &mut update,
                &mut terminate,
                &mut nominals,
                &mut values,
                &mut defined,
                &mut next,
            )
        })?;
        *info = EventInfo {
            new_discrete_states_needed: update.into(),
            terminate_simulation: terminate.into(),
            nominals_of_continuous_states_changed: nominals.into(),
            values_of_continuous_states_changed: values.into(),
            next_event_time_defined: defined.into(),
            next_event_time: next,
        };
        Ok(())
    }
    fn get_event_indicators(&self, k: &Call, z: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi3GetEventIndicators";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_event_indicators)(k.c, z.as_mut_ptr(), z.len())
        })
    }
    fn enter_event_mode(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi3EnterEventMode", unsafe {
            (self.api.enter_event_mode)(k.c)
        })
    }
    fn enter_step_mode(&self, k: &Call) -> Result<(), ImportError> {
        k.ok("fmi3EnterStepMode", unsafe {
            (self.api.enter_step_mode)(k.c)
        })
    }
    fn enter_continuous_time_mode(&self, k: &Call) -> Result<(), ImportError> {
        let f = "fmi3EnterContinuousTimeMode";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.enter_continuous_time_mode)(k.c) })
    }
    fn completed_integrator_step(&self, k: &Call) -> Result<(bool, bool), ImportError> {
        let f = "fmi3CompletedIntegratorStep";
        let me = self.me(k, f)?;
        let (mut e, mut t) = (false, false);
        k.ok(f, unsafe {
            (me.completed_integrator_step)(k.c, true, &mut e, &mut t)
        })?;
        Ok((e, t))
    }
    fn set_time(&self, k: &Call, t: f64) -> Result<(), ImportError> {
        let f = "fmi3SetTime";
        let me = self.me(k, f)?;
        k.ok(f, unsafe { (me.set_time)(k.c, t) })
    }
    fn set_continuous_states(&self, k: &Call, x: &[f64]) -> Result<(), ImportError> {
        let f = "fmi3SetContinuousStates";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.set_continuous_states)(k.c, x.as_ptr(), x.len())
        })
    }
    fn get_continuous_states(&self, k: &Call, x: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi3GetContinuousStates";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_continuous_states)(k.c, x.as_mut_ptr(), x.len())
        })
    }
    fn get_derivatives(&self, k: &Call, dx: &mut [f64]) -> Result<(), ImportError> {
        let f = "fmi3GetContinuousStateDerivatives";
        let me = self.me(k, f)?;
        k.ok(f, unsafe {
            (me.get_derivatives)(k.c, dx.as_mut_ptr(), dx.len())
        })
    }
}
