//! The NpsAuv FMU: the forward model. Inputs are the actuator commands (ramped linearly within
//! a communication step when the master passes input derivatives); outputs the 12 states, whose
//! start values are the initial state, and the shaft load and thrust. The same model is offered
//! for Model Exchange: the 12 states, their derivatives `der(u)`... from the same kernel.

use super::tables::{self, real_input, real_output};
use crate::fmi::component::{
    Component, ComponentError, Described, DescribedCell, Intermediate, Log, NoIntermediate,
};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Initial, ModelInfo, Store, Value};
use crate::model::auv::{
    INPUT_NAMES, INPUT_UNITS, Input, N_INPUTS, OUTPUT_NAMES, OUTPUT_UNITS, STATE_NAMES,
    STATE_UNITS, State,
};
use crate::model::config::B_DEFAULT;
use crate::model::{AuvConfig, AuvModel, Model};
use crate::simulation::Grid;
use crate::simulation::rk4_step;

/// Variable indices: states 0..12, then the shaft outputs, the inputs, the parameters.
const STATE0: usize = 0;
const OUT0: usize = 12;
const IN0: usize = 15;
const PARAM0: usize = 21;

fn info() -> ModelInfo {
    let mut v = Vec::new();
    let descr = [
        "surge velocity",
        "sway velocity",
        "heave velocity",
        "roll rate",
        "pitch rate",
        "yaw rate",
        "North position",
        "East position",
        "Down position (positive down)",
        "roll angle",
        "pitch angle",
        "yaw angle",
    ];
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
                .depends_on(vec![IN0 + 4]),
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
    debug_assert_eq!(v.len(), PARAM0);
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
            i.intermediate = (STATE0..STATE0 + 12).chain(IN0..IN0 + 6).collect();
            i.model_exchange = true;
        },
    )
}

pub(crate) static DESCRIBED: DescribedCell = DescribedCell::new();

/// The forward model's dynamic state.
#[derive(Clone, Debug)]
pub struct ForwardFmu {
    model: Option<AuvModel<f64>>,
    x: State<f64>,
    prev_u: Option<Input<f64>>,
    prev_h: f64,
    du: Input<f64>,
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

impl ForwardFmu {
    fn inputs(&self, store: &Store) -> Input<f64> {
        // The inputs are Real variables: their values are the Real slots themselves.
        let r = &store.reals()[IN0..IN0 + N_INPUTS];
        Input::from_fn(|i, _| r[i])
    }

    fn write_outputs(
        &self,
        store: &mut Store,
        u: &Input<f64>,
        dudt: &Input<f64>,
    ) -> Result<(), ComponentError> {
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        for i in 0..12 {
            store.set_real(STATE0 + i, self.x[i]);
        }
        let mut y = [0.0; 3];
        model.outputs(&self.x, u, dudt, &mut y)?;
        for (i, v) in y.iter().enumerate() {
            store.set_real(OUT0 + i, *v);
        }
        // The state derivatives at the applied input (no rate limit acts within an instant).
        let f = model.derivative(&self.x, u)?;
        for i in 0..12 {
            store.set_real(self.der0 + i, f[i]);
        }
        Ok(())
    }

    /// The input Model Exchange applies: the commands through the dead zone and the amplitude
    /// limits. A rate limit needs the start of an integrator step, which Model Exchange does not
    /// have: refused with a message, not ignored.
    fn me_input(&self, store: &Store) -> Result<Input<f64>, String> {
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        if let Some(i) = model.actuators.rate_max.iter().position(|&r| r > 0.0) {
            return Err(format!(
                "{}_rate_max = {}: a rate limit needs the start of each integrator step, which \
                 Model Exchange does not have; set it to 0, or use the Co-Simulation interface",
                INPUT_NAMES[i], model.actuators.rate_max[i]
            ));
        }
        Ok(model
            .actuators
            .shape(&self.inputs(store), None, self.h_int)
            .0)
    }
}

impl Component for ForwardFmu {
    fn described() -> &'static Described {
        DESCRIBED.get(info)
    }

    fn new(_desc: &'static Described) -> Self {
        ForwardFmu {
            model: None,
            x: State::zeros(),
            prev_u: None,
            prev_h: 0.01,
            du: Input::zeros(),
            h_int: 0.01,
            t0: 0.0,
            inputs_changed: false,
            der0: Self::described().info.index("der(u)").unwrap_or(0),
        }
    }

    fn setup(&mut self, store: &mut Store, t0: f64, _log: Log) -> Result<(), ComponentError> {
        self.t0 = t0;
        let cfg = read_config(store)?;
        let h = store.real(Self::described().info.index("step").unwrap_or(PARAM0));
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("step = {h}: expected a finite step > 0").into());
        }
        self.h_int = h;
        self.prev_h = h;
        self.model = Some(cfg.build()?);
        self.x = State::from_fn(|i, _| store.real(STATE0 + i));
        self.prev_u = None;
        let model = self.model.as_ref().ok_or("no model")?;
        let (u, _) = model.actuators.shape(&self.inputs(store), None, h);
        self.write_outputs(store, &u, &Input::zeros())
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
        let act = model.actuators;
        let ramped = du != Input::zeros();
        // The input ramps linearly within the communication step when derivatives are given.
        let cmd = |u0: Input<f64>, tau: f64| u0 + du * (tau - t);
        // Work on copies: a failed step leaves the instance where it was.
        let (mut x, mut prev_u, mut prev_h) = (self.x, self.prev_u, self.prev_h);
        let listening = intermediate.active();
        for sub in grid {
            let (ts, hs) = (sub.start, sub.len);
            if listening {
                // FMI 3 intermediate update: the states at ts out, the commands for the
                // internal step's first RK4 stage in.
                for i in 0..12 {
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
                        for i in 0..12 {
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
                    STATE_NAMES[i],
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
            .actuators
            .shape(&self.inputs(store), self.prev_u.as_ref(), self.h_int);
        let dudt = match self.prev_u {
            Some(p) => (u - p) / self.prev_h,
            None => Input::zeros(),
        };
        self.write_outputs(store, &u, &dudt)
    }

    fn set_input_derivative(&mut self, index: usize, value: f64) -> Result<(), ComponentError> {
        let i = index
            .checked_sub(IN0)
            .filter(|&i| i < N_INPUTS)
            .ok_or("not an input")?;
        self.du[i] = value;
        Ok(())
    }

    fn input_set(&mut self, index: usize) {
        if let Some(i) = index.checked_sub(IN0).filter(|&i| i < N_INPUTS) {
            self.du[i] = 0.0;
            self.inputs_changed = true;
        }
    }

    fn me_states(&self, out: &mut [f64]) -> Result<(), ComponentError> {
        if out.len() != 12 {
            return Err(format!("NpsAuv has 12 continuous states, asked for {}", out.len()).into());
        }
        out.copy_from_slice(self.x.as_slice());
        Ok(())
    }

    fn me_set_states(&mut self, _store: &mut Store, x: &[f64]) -> Result<(), ComponentError> {
        if x.len() != 12 {
            return Err(format!("NpsAuv has 12 continuous states, given {}", x.len()).into());
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "state {} = {} refused: expected a finite number",
                STATE_NAMES[i], x[i]
            )
            .into());
        }
        self.x = State::from_column_slice(x);
        self.inputs_changed = true;
        Ok(())
    }

    fn me_derivatives(&mut self, store: &mut Store, out: &mut [f64]) -> Result<(), ComponentError> {
        if out.len() != 12 {
            return Err(format!("NpsAuv has 12 state derivatives, asked for {}", out.len()).into());
        }
        let u = self.me_input(store)?;
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        let f = model.derivative(&self.x, &u)?;
        if let Some(i) = f.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "the derivative of {} is {} at this state",
                STATE_NAMES[i], f[i]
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
        use crate::model::GenericModel;
        use num_dual::Dual64;
        let u = self.inputs(store);
        let model = self.model.as_ref().ok_or("the model is not set up")?;
        self.me_input(store)?;
        // Seeds: a state's on its state, an input's on the command before the actuators (the
        // limits then pass the seed on or stop it, as they do the value).
        let mut xd = self.x.map(Dual64::from);
        let mut ud = u.map(Dual64::from);
        for (&k, &s) in knowns.iter().zip(seed) {
            if let Some(i) = k
                .checked_sub(STATE0)
                .filter(|&i| i < crate::model::N_STATES)
            {
                xd[i].eps += s;
            } else if let Some(i) = k.checked_sub(IN0).filter(|&i| i < N_INPUTS) {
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
        let (us, _) = model.actuators.shape(&ud, None, self.h_int);
        let f = dual.derivative(&xd, &us)?;
        for (o, &k) in out.iter_mut().zip(unknowns) {
            let i = k
                .checked_sub(self.der0)
                .filter(|&i| i < crate::model::N_STATES)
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
        w.f64s(self.prev_u.unwrap_or_else(Input::zeros).as_slice());
        w.f64(self.prev_h);
        w.f64s(self.du.as_slice());
    }

    fn decode(&mut self, r: &mut Reader) -> Result<(), ComponentError> {
        let x = r.f64s()?;
        let has_prev = r.bool()?;
        let p = r.f64s()?;
        let prev_h = r.f64()?;
        let du = r.f64s()?;
        if x.len() != 12 || p.len() != 6 || du.len() != 6 {
            return Err("FMU state corrupt: wrong vector sizes".into());
        }
        if x.iter().chain(&p).chain(&du).any(|v| !v.is_finite())
            || !(prev_h.is_finite() && prev_h > 0.0)
        {
            return Err("FMU state corrupt: a non-finite state, input or step".into());
        }
        self.x = State::from_column_slice(&x);
        self.prev_u = has_prev.then(|| Input::from_column_slice(&p));
        self.prev_h = prev_h;
        self.du = Input::from_column_slice(&du);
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
