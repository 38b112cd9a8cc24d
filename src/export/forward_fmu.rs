//! The forward FMUs of the built-in vehicles: NpsAuv (here) and Remus100 (remus_fmu.rs), one
//! component over either vehicle. Inputs are the actuator commands (ramped linearly within a
//! communication step when the master passes input derivatives); outputs the states, whose
//! start values are the initial state, and the shaft load and thrust. The same model is offered
//! for Model Exchange: the states, their derivatives `der(u)`... from the same derivative.

use super::tables::{self, real_input, real_output};
use crate::fmi::component::{
    Component, ComponentError, Described, DescribedCell, Intermediate, Log, NoIntermediate,
};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Initial, ModelInfo, Store, Value};
use crate::model::auv::{
    INPUT_NAMES, INPUT_UNITS, OUTPUT_NAMES, OUTPUT_UNITS, STATE_NAMES, STATE_UNITS,
};
use crate::model::config::B_DEFAULT;
use crate::model::{AuvConfig, AuvModel, GenericModel, Model};
use crate::simulation::Grid;
use crate::simulation::rk4_step;
use nalgebra::SVector;

/// Variable indices: states 0..NX, then the 3 shaft outputs, the NU inputs, the parameters.
const STATE0: usize = 0;
const OUTPUTS: usize = 3;

/// A built-in vehicle as a forward FMU: its variable table (states 0..NX, the 3 further
/// outputs, the NU inputs, then its parameters and the state derivatives last) and the model
/// its parameters describe.
pub trait FmuVehicle<const NX: usize, const NU: usize>:
    GenericModel<NX, NU> + Clone + Send + Sync + 'static
{
    /// The FMU's model identifier (NpsAuv, Remus100).
    const NAME: &'static str;
    /// The variable table.
    fn info() -> ModelInfo;
    /// Where the built description is kept.
    fn cell() -> &'static DescribedCell;
    /// The model the parameters of `store` describe (`index` finds a variable by name).
    fn from_store(store: &Store) -> Result<Self, String>;
}

/// Index of the first further output.
const fn out0(nx: usize) -> usize {
    nx
}
/// Index of the first input.
const fn in0(nx: usize) -> usize {
    nx + OUTPUTS
}

fn info() -> ModelInfo {
    let mut v = Vec::new();
    let descr = crate::model::vectors::STATE_DESCRIPTIONS;
    for (i, n) in STATE_NAMES.iter().enumerate() {
        v.push(real_output(
            n,
            STATE_UNITS[i],
            Initial::Exact,
            0.0,
            &format!("State: {}; its start value is the initial state", descr[i]),
        ));
    }
    let odesc = [
        "Shaft torque the motor must supply: I_o dn/dt + 0.5 rho C_D n^2 R_disc^3",
        "Shaft power: torque times n",
        "Propeller thrust",
    ];
    // Each depends directly on the propeller speed command n (the states on no input).
    for (i, n) in OUTPUT_NAMES.iter().enumerate() {
        v.push(
            real_output(n, OUTPUT_UNITS[i], Initial::Calculated, 0.0, odesc[i])
                .depends_on(vec![in0(12) + 4]),
        );
    }
    let idesc = [
        "Rudder angle command (positive: turn to port)",
        "Stern plane angle command (negative: nose up)",
        "Port bow plane angle command",
        "Starboard bow plane angle command",
        "Propeller speed command",
        "Buoyancy force (not clipped)",
    ];
    for (i, n) in INPUT_NAMES.iter().enumerate() {
        let start = if i == 5 { B_DEFAULT } else { 0.0 };
        v.push(real_input(n, INPUT_UNITS[i], start, idesc[i]));
    }
    debug_assert_eq!(v.len(), in0(12) + 6);
    tables::model_parameters(
        &mut v,
        &AuvConfig::default(),
        crate::simulation::forward::DEFAULT_STEP,
    );
    // The state derivatives last, so that the value references before them stay as they were.
    for (i, n) in STATE_NAMES.iter().enumerate() {
        let unit = format!("{}/s", STATE_UNITS[i])
            .replace("m/s/s", "m/s2")
            .replace("rad/s/s", "rad/s2");
        v.push(tables::state_derivative(
            STATE0 + i,
            n,
            &unit,
            &format!("Time derivative of {} ({n})", descr[i]),
        ));
    }
    tables::model_info(
        "NpsAuv",
        "NpsAuv",
        "NPS AUV II underwater vehicle: nonlinear 6-DOF forward model (Healey & Lienard 1993, MSS npsauv.m, bilinear propulsion), fixed-step RK4".into(),
        v,
        |i| {
            i.enums = tables::enums();
            i.can_interpolate_inputs = true;
            // The states to read and the actuator commands to set at each internal step.
            i.intermediate = (STATE0..STATE0 + 12).chain(in0(12)..in0(12) + 6).collect();
            i.model_exchange = true;
        },
    )
}

pub(crate) static DESCRIBED: DescribedCell = DescribedCell::new();

impl FmuVehicle<12, 6> for AuvModel<f64> {
    const NAME: &'static str = "NpsAuv";
    fn info() -> ModelInfo {
        info()
    }
    fn cell() -> &'static DescribedCell {
        &DESCRIBED
    }
    fn from_store(store: &Store) -> Result<Self, String> {
        read_config(store)?.build().map_err(|e| e.to_string())
    }
}

/// The NpsAuv FMU.
pub type ForwardFmu = VehicleFmu<AuvModel<f64>, 12, 6>;

/// A forward model's dynamic state.
#[derive(Clone, Debug)]
pub struct VehicleFmu<V, const NX: usize, const NU: usize> {
    model: Option<V>,
    x: SVector<f64, NX>,
    prev_u: Option<SVector<f64, NU>>,
    prev_h: f64,
    du: SVector<f64, NU>,
    h_int: f64,
    /// Start time: the internal grid is t0 + k h_int.
    t0: f64,
    /// An input (or, in Model Exchange, the state) was set since the outputs were computed.
    inputs_changed: bool,
    /// Index of `der(u)`, the first state derivative.
    der0: usize,
}

fn read_config(store: &Store) -> Result<AuvConfig, String> {
    let info = &ForwardFmu::described().info;
    tables::config_from(&|name| info.index(name).map(|i| store.value(i)))
}

impl<V: FmuVehicle<NX, NU>, const NX: usize, const NU: usize> VehicleFmu<V, NX, NU> {
    const IN0: usize = in0(NX);

    fn inputs(&self, store: &Store) -> SVector<f64, NU> {
        // The inputs are Real variables: their values are the Real slots themselves.
        let r = &store.reals()[Self::IN0..Self::IN0 + NU];
        SVector::from_fn(|i, _| r[i])
    }

    /// The name of state `i`.
    fn state_name(i: usize) -> &'static str {
        V::cell().get(|| super::described(V::info())).info.variables[STATE0 + i]
            .name
            .as_str()
    }

    fn write_outputs(
        &self,
        store: &mut Store,
        u: &SVector<f64, NU>,
        dudt: &SVector<f64, NU>,
    ) -> Result<(), ComponentError> {
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        for i in 0..NX {
            store.set_real(STATE0 + i, self.x[i]);
        }
        let mut y = [0.0; OUTPUTS];
        model.outputs(&self.x, u, dudt, &mut y)?;
        for (i, v) in y.iter().enumerate() {
            store.set_real(out0(NX) + i, *v);
        }
        // The state derivatives at the applied input (no rate limit acts within an instant).
        let f = model.derivative(&self.x, u)?;
        for i in 0..NX {
            store.set_real(self.der0 + i, f[i]);
        }
        Ok(())
    }

    /// The input Model Exchange applies: the commands through the dead zone and the amplitude
    /// limits. A rate limit needs the start of an integrator step, which Model Exchange does not
    /// have: refused with a message, not ignored.
    fn me_input(&self, store: &Store) -> Result<SVector<f64, NU>, String> {
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        let act = model.actuators();
        if let Some(i) = act.rate_max.iter().position(|&r| r > 0.0) {
            return Err(format!(
                "{}_rate_max = {}: a rate limit needs the start of each integrator step, which \
                 Model Exchange does not have; set it to 0, or use the Co-Simulation interface",
                model.input_names()[i],
                act.rate_max[i]
            ));
        }
        Ok(act.shape(&self.inputs(store), None, self.h_int).0)
    }
}

impl<V: FmuVehicle<NX, NU>, const NX: usize, const NU: usize> Component for VehicleFmu<V, NX, NU> {
    fn described() -> &'static Described {
        V::cell().get(|| super::described(V::info()))
    }

    fn new(_desc: &'static Described) -> Self {
        VehicleFmu {
            model: None,
            x: SVector::zeros(),
            prev_u: None,
            prev_h: 0.01,
            du: SVector::zeros(),
            h_int: 0.01,
            t0: 0.0,
            inputs_changed: false,
            der0: Self::described().info.index("der(u)").unwrap_or(0),
        }
    }

    fn setup(&mut self, store: &mut Store, t0: f64, _log: Log) -> Result<(), ComponentError> {
        self.t0 = t0;
        let step = Self::described()
            .info
            .index("step")
            .ok_or("the FMU has no step parameter")?;
        let h = store.real(step);
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("step = {h}: expected a finite step > 0").into());
        }
        self.h_int = h;
        self.prev_h = h;
        self.model = Some(V::from_store(store)?);
        self.x = SVector::from_fn(|i, _| store.real(STATE0 + i));
        self.prev_u = None;
        let model = self.model.as_ref().ok_or("no model")?;
        let (u, _) = model.actuators().shape(&self.inputs(store), None, h);
        self.write_outputs(store, &u, &SVector::zeros())
    }

    fn internal_step(&self) -> f64 {
        self.h_int
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64, log: Log) -> Result<(), ComponentError> {
        self.step_with(store, t, h, log, &mut NoIntermediate)
    }

    fn step_with(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        _log: Log,
        intermediate: &mut dyn Intermediate,
    ) -> Result<(), ComponentError> {
        let model = self.model.clone().ok_or("the model is not set up")?;
        let mut u0 = self.inputs(store);
        let du = self.du;
        let grid = Grid::new(self.t0, self.h_int).substeps(t, t + h);
        let act = *model.actuators();
        let ramped = du != SVector::<f64, NU>::zeros();
        // The input ramps linearly within the communication step when derivatives are given.
        let cmd = |u0: SVector<f64, NU>, tau: f64| u0 + du * (tau - t);
        // Work on copies: a failed step leaves the instance where it was.
        let (mut x, mut prev_u, mut prev_h) = (self.x, self.prev_u, self.prev_h);
        let listening = intermediate.active();
        for sub in grid {
            let (ts, hs) = (sub.start, sub.len);
            if listening {
                // FMI 3 intermediate update: the states at ts out, the commands for the
                // internal step's first RK4 stage in.
                for i in 0..NX {
                    store.set_real(STATE0 + i, x[i]);
                }
                intermediate.at(ts, store, true);
                u0 = self.inputs(store);
            }
            let start = prev_u;
            let (ua, _) = act.shape(&cmd(u0, ts), start.as_ref(), hs);
            let mut stage = 0;
            x = rk4_step(
                |tau, xs| {
                    stage += 1;
                    let u = if listening && stage > 1 {
                        // The later stages ask again (their states out, inside the step).
                        for i in 0..NX {
                            store.set_real(STATE0 + i, xs[i]);
                        }
                        intermediate.at(tau, store, false);
                        act.shape(&self.inputs(store), start.as_ref(), hs).0
                    } else if ramped {
                        act.shape(&cmd(u0, tau), start.as_ref(), hs).0
                    } else {
                        ua
                    };
                    model.derivative(xs, &u)
                },
                ts,
                &x,
                hs,
            )
            .map_err(|e| format!("at t = {ts}: {e}"))?;
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "state {} became non-finite at t = {}",
                    Self::state_name(i),
                    ts + hs
                )
                .into());
            }
            model
                .check_state(&x)
                .map_err(|e| format!("at t = {} s: {e}", ts + hs))?;
            prev_u = Some(ua);
            prev_h = hs;
        }
        (self.x, self.prev_u, self.prev_h) = (x, prev_u, prev_h);
        // Outputs at t + h, with the input applied on the step that starts there and its rate
        // over the last internal step.
        let (u_end, _) = act.shape(&cmd(u0, t + h), self.prev_u.as_ref(), self.h_int);
        let dudt = (u_end - self.prev_u.unwrap_or(u_end)) / self.prev_h;
        self.inputs_changed = false;
        self.write_outputs(store, &u_end, &dudt)
    }

    fn refresh(&mut self, store: &mut Store) -> Result<(), ComponentError> {
        // The shaft outputs follow an input set after a step (direct feedthrough from n).
        if !self.inputs_changed {
            return Ok(());
        }
        self.inputs_changed = false;
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        let (u, _) = model
            .actuators()
            .shape(&self.inputs(store), self.prev_u.as_ref(), self.h_int);
        let dudt = match self.prev_u {
            Some(p) => (u - p) / self.prev_h,
            None => SVector::zeros(),
        };
        self.write_outputs(store, &u, &dudt)
    }

    fn set_input_derivative(&mut self, index: usize, value: f64) -> Result<(), ComponentError> {
        let i = index
            .checked_sub(Self::IN0)
            .filter(|&i| i < NU)
            .ok_or("not an input")?;
        self.du[i] = value;
        Ok(())
    }

    fn input_set(&mut self, index: usize) {
        if let Some(i) = index.checked_sub(Self::IN0).filter(|&i| i < NU) {
            self.du[i] = 0.0;
            self.inputs_changed = true;
        }
    }

    fn me_states(&self, out: &mut [f64]) -> Result<(), ComponentError> {
        if out.len() != NX {
            return Err(format!(
                "{} has {NX} continuous states, asked for {}",
                V::NAME,
                out.len()
            )
            .into());
        }
        out.copy_from_slice(self.x.as_slice());
        Ok(())
    }

    fn me_set_states(&mut self, _store: &mut Store, x: &[f64]) -> Result<(), ComponentError> {
        if x.len() != NX {
            return Err(
                format!("{} has {NX} continuous states, given {}", V::NAME, x.len()).into(),
            );
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "state {} = {} refused: expected a finite number",
                Self::state_name(i),
                x[i]
            )
            .into());
        }
        self.x = SVector::from_column_slice(x);
        self.inputs_changed = true;
        Ok(())
    }

    fn me_derivatives(&mut self, store: &mut Store, out: &mut [f64]) -> Result<(), ComponentError> {
        if out.len() != NX {
            return Err(format!(
                "{} has {NX} state derivatives, asked for {}",
                V::NAME,
                out.len()
            )
            .into());
        }
        let u = self.me_input(store)?;
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        let f = model.derivative(&self.x, &u)?;
        if let Some(i) = f.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "the derivative of {} is {} at this state",
                Self::state_name(i),
                f[i]
            )
            .into());
        }
        out.copy_from_slice(f.as_slice());
        Ok(())
    }

    fn me_directional(
        &mut self,
        store: &mut Store,
        unknowns: &[usize],
        knowns: &[usize],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ComponentError> {
        use num_dual::Dual64;
        let u = self.inputs(store);
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        self.me_input(store)?;
        // Seeds: a state's on its state, an input's on the command before the actuators (the
        // limits then pass the seed on or stop it, as they do the value).
        let mut xd = self.x.map(Dual64::from);
        let mut ud = u.map(Dual64::from);
        for (&k, &s) in knowns.iter().zip(seed) {
            if let Some(i) = k.checked_sub(STATE0).filter(|&i| i < NX) {
                xd[i].eps += s;
            } else if let Some(i) = k.checked_sub(Self::IN0).filter(|&i| i < NU) {
                ud[i].eps += s;
            } else {
                return Err(format!(
                    "known {}: expected a state or an input",
                    Self::described().info.variables[k].name
                )
                .into());
            }
        }
        let dual = model.lift::<Dual64>();
        let (us, _) = model.actuators().shape(&ud, None, self.h_int);
        let f = dual.derivative(&xd, &us)?;
        for (o, &k) in out.iter_mut().zip(unknowns) {
            let i = k
                .checked_sub(self.der0)
                .filter(|&i| i < NX)
                .ok_or_else(|| {
                    format!(
                        "unknown {}: expected a state derivative",
                        Self::described().info.variables[k].name
                    )
                })?;
            *o = f[i].eps;
        }
        Ok(())
    }

    fn encode(&self, w: &mut Writer) {
        w.f64s(self.x.as_slice());
        w.bool(self.prev_u.is_some());
        w.f64s(self.prev_u.unwrap_or_else(SVector::zeros).as_slice());
        w.f64(self.prev_h);
        w.f64s(self.du.as_slice());
    }

    fn decode(&mut self, r: &mut Reader) -> Result<(), ComponentError> {
        let x = r.f64s()?;
        let has_prev = r.bool()?;
        let p = r.f64s()?;
        let prev_h = r.f64()?;
        let du = r.f64s()?;
        if x.len() != NX || p.len() != NU || du.len() != NU {
            return Err("FMU state corrupt: wrong vector sizes".into());
        }
        if x.iter().chain(&p).chain(&du).any(|v| !v.is_finite())
            || !(prev_h.is_finite() && prev_h > 0.0)
        {
            return Err("FMU state corrupt: a non-finite state, input or step".into());
        }
        self.x = SVector::from_column_slice(&x);
        self.prev_u = has_prev.then(|| SVector::from_column_slice(&p));
        self.prev_h = prev_h;
        self.du = SVector::from_column_slice(&du);
        Ok(())
    }
}

/// Value of the input `name` in a store of this FMU (for tests and tools).
pub fn value(store: &Store, name: &str) -> Option<Value> {
    ForwardFmu::described()
        .info
        .index(name)
        .map(|i| store.value(i))
}
