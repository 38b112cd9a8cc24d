//! An imported Model Exchange FMU as a [`Model`]: the plant the feedback inverter closes its
//! loops around when a case names one (`"plant": {"fmu": "Plant.fmu"}`), in place of the
//! built-in vehicle. The same RK4, loop law, trim and replay then run on the FMU's derivatives.
//!
//! The inverter's models have sizes fixed at compile time; a plant's are known only when it is
//! opened, so a plant is padded to [`MAX_STATES`] states and [`MAX_INPUTS`] inputs (padding
//! states have zero derivative and are held, padding inputs drive nothing). Jacobians (the trim,
//! the loop signs, `invsim analyse`) come from central differences of the FMU's derivatives
//! where the inverter evaluates the model in dual numbers. The plant must be autonomous (its
//! derivatives depend on states and inputs, not on time) and have no event indicators: a plant
//! with events, or whose loops follow outputs that are not states, is stepped across its events
//! instead (cs_plant.rs, with me_run.rs's integrator).

use crate::case::Case;
use crate::error::{ImportError, ModelError};
use crate::fmi_schema::Causality;
use crate::import::description::{Kind, ModelDescription};
use crate::import::instance::{Fmu, Instance, Interface};
use crate::inverse::{Inverter, Loop};
use crate::master::simulate::{Start, enter_initialization, parse_start};
use crate::model::{Actuators, GenericModel, Model};
use crate::scalar::Scalar;
use nalgebra::SVector;
use num_dual::Dual64;
use std::any::Any;
use std::marker::PhantomData;
use std::sync::{Arc, Mutex};

/// The most continuous states a plant may have.
pub const MAX_STATES: usize = 24;
/// The most Real inputs a plant may have.
pub const MAX_INPUTS: usize = 6;

/// The instance behind every copy of a plant model (the inverter lifts the model into dual
/// numbers and back; all copies drive the one instance, which is why it sits behind a mutex:
/// an inverse FMU of the plant is stepped from whichever thread its master uses).
struct Shared {
    inner: Mutex<Inner>,
    nx: usize,
    nu: usize,
    input_vrs: Vec<u32>,
    /// Where the FMU provides directional derivatives: the value references of the state
    /// derivatives (unknowns) and of the states then the inputs (knowns).
    directional: Option<(Vec<u32>, Vec<u32>)>,
}

struct Inner {
    inst: Instance,
    /// The inputs' bits the FMU holds (after the last SetReal that succeeded; `None` before the
    /// first and after a failed one): an FMU keeps a value until it is set again, so an input
    /// that did not change is not set again.
    held: Option<[u64; MAX_INPUTS]>,
    /// Derivative evaluations so far (each: one SetContinuousStates and one GetDerivatives,
    /// and a SetReal of the inputs that changed since the last), and the SetReal calls among
    /// them. Counted under the lock: no atomic operation of their own at every RK4 stage.
    calls: u64,
    input_sets: u64,
}

impl<T> FmuPlant<T> {
    /// The derivative along (dx, du) at (x, u) from the FMU's directional derivatives.
    fn directional(
        &self,
        x: &SVector<f64, MAX_STATES>,
        u: &SVector<f64, MAX_INPUTS>,
        dx: &SVector<f64, MAX_STATES>,
        du: &SVector<f64, MAX_INPUTS>,
        (unknowns, knowns): &(Vec<u32>, Vec<u32>),
    ) -> Result<(SVector<f64, MAX_STATES>, SVector<f64, MAX_STATES>), ModelError> {
        let f0 = self.eval(x, u)?;
        let s = &self.shared;
        let seed: Vec<f64> = dx.as_slice()[..s.nx]
            .iter()
            .chain(&du.as_slice()[..s.nu])
            .copied()
            .collect();
        let mut out = vec![0.0; s.nx];
        let mut guard = self.lock();
        guard
            .inst
            .get_directional_derivative(unknowns, knowns, &seed, &mut out)
            .map_err(plant_err)?;
        let mut d = SVector::<f64, MAX_STATES>::zeros();
        d.as_mut_slice()[..s.nx].copy_from_slice(&out);
        Ok((f0, d))
    }

    /// Whether Jacobians come from the FMU's directional derivatives (else from differences).
    pub fn exact_jacobians(&self) -> bool {
        self.shared.directional.is_some()
    }

    /// Where the Jacobians come from, in words: the FMU's directional-derivative function (by
    /// its API's name) or central differences.
    pub fn jacobian_source(&self) -> &'static str {
        if !self.exact_jacobians() {
            return "central differences";
        }
        let api = self.lock().inst.api();
        api.name(crate::fmi_schema::api::Func::GetDirectionalDerivative)
    }
}

/// A plant FMU as a model in scalar `T` (f64, or [`Dual64`] for Jacobians).
#[derive(Clone)]
pub struct FmuPlant<T> {
    shared: Arc<Shared>,
    state_names: &'static [&'static str; MAX_STATES],
    input_names: &'static [&'static str; MAX_INPUTS],
    actuators: Actuators<MAX_INPUTS>,
    default_u: SVector<f64, MAX_INPUTS>,
    drift: [bool; MAX_STATES],
    _scalar: PhantomData<T>,
}

/// The plant model the inverter runs.
pub type Plant = FmuPlant<f64>;

/// What a plant case's run needs besides the inverter: the plant's own sizes and names.
pub struct PlantInfo {
    pub model_name: String,
    /// `model-exchange` or `co-simulation`.
    pub interface: &'static str,
    pub nx: usize,
    pub nu: usize,
    pub state_names: Vec<String>,
    pub input_names: Vec<String>,
    pub state_units: Vec<String>,
    pub input_units: Vec<String>,
}

fn plant_err(e: impl std::fmt::Display) -> ModelError {
    ModelError::Plant(e.to_string())
}

pub fn leak_names<const N: usize>(names: &[String]) -> &'static [&'static str; N] {
    let mut out = [""; N];
    for (k, slot) in out.iter_mut().enumerate() {
        let name = names.get(k).cloned().unwrap_or_else(|| format!("_pad{k}"));
        *slot = Box::leak(name.into_boxed_str());
    }
    Box::leak(Box::new(out))
}

/// A value of one type as another that is the same type (checked at run time).
fn same<A: 'static, B: 'static>(a: A) -> Result<B, ModelError> {
    (Box::new(a) as Box<dyn Any>)
        .downcast::<B>()
        .map(|b| *b)
        .map_err(|_| plant_err("internal: a scalar type the plant does not support"))
}

impl<T> FmuPlant<T> {
    /// The derivatives at (x, u): inputs and states set, derivatives read; padding gives 0.
    fn eval(
        &self,
        x: &SVector<f64, MAX_STATES>,
        u: &SVector<f64, MAX_INPUTS>,
    ) -> Result<SVector<f64, MAX_STATES>, ModelError> {
        let s = &self.shared;
        let mut guard = self.lock();
        let Inner {
            inst,
            held,
            calls,
            input_sets,
        } = &mut *guard;
        *calls += 1;
        // Only the inputs that changed (a plant's loops drive some of its inputs; the others
        // keep their values from the trim on).
        let (mut vrs, mut vals, mut k) = ([0u32; MAX_INPUTS], [0.0; MAX_INPUTS], 0);
        for i in 0..s.nu {
            if held.is_none_or(|h| h[i] != u[i].to_bits()) {
                (vrs[k], vals[k]) = (s.input_vrs[i], u[i]);
                k += 1;
            }
        }
        if k > 0 {
            *held = None;
            *input_sets += 1;
            inst.set_real(&vrs[..k], &vals[..k]).map_err(plant_err)?;
            *held = Some(std::array::from_fn(|i| u[i].to_bits()));
        }
        inst.set_continuous_states(&x.as_slice()[..s.nx])
            .map_err(plant_err)?;
        let mut out = SVector::<f64, MAX_STATES>::zeros();
        let dx = &mut out.as_mut_slice()[..s.nx];
        inst.get_derivatives(dx).map_err(plant_err)?;
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            return Err(plant_err(format!(
                "the derivative of {} is {}",
                self.state_names[i], dx[i]
            )));
        }
        Ok(out)
    }

    /// The instance and its counts, for one use.
    fn lock(&self) -> std::sync::MutexGuard<'_, Inner> {
        self.shared.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Derivative evaluations so far.
    pub fn calls(&self) -> u64 {
        self.lock().calls
    }

    /// SetReal calls of the inputs so far (at most one per evaluation, of the inputs that
    /// changed since the evaluation before, none where none did).
    pub fn input_sets(&self) -> u64 {
        self.lock().input_sets
    }
}

impl<T: Scalar> Model<T, MAX_STATES, MAX_INPUTS> for FmuPlant<T> {
    fn state_names(&self) -> &'static [&'static str; MAX_STATES] {
        self.state_names
    }
    fn input_names(&self) -> &'static [&'static str; MAX_INPUTS] {
        self.input_names
    }
    fn actuators(&self) -> &Actuators<MAX_INPUTS> {
        &self.actuators
    }
    fn derivative(
        &self,
        x: &SVector<T, MAX_STATES>,
        u: &SVector<T, MAX_INPUTS>,
    ) -> Result<SVector<T, MAX_STATES>, ModelError> {
        let (xa, ua) = (x as &dyn Any, u as &dyn Any);
        if let (Some(x), Some(u)) = (
            xa.downcast_ref::<SVector<f64, MAX_STATES>>(),
            ua.downcast_ref::<SVector<f64, MAX_INPUTS>>(),
        ) {
            return same(self.eval(x, u)?);
        }
        if let (Some(x), Some(u)) = (
            xa.downcast_ref::<SVector<Dual64, MAX_STATES>>(),
            ua.downcast_ref::<SVector<Dual64, MAX_INPUTS>>(),
        ) {
            let (x0, dx) = (x.map(|d| d.re), x.map(|d| d.eps));
            let (u0, du) = (u.map(|d| d.re), u.map(|d| d.eps));
            if let Some(vrs) = &self.shared.directional {
                let (f0, slope) = self.directional(&x0, &u0, &dx, &du, vrs)?;
                let out =
                    SVector::<Dual64, MAX_STATES>::from_fn(|i, _| Dual64::new(f0[i], slope[i]));
                return same(out);
            }
            let f0 = self.eval(&x0, &u0)?;
            let norm = dx.amax().max(du.amax());
            let slope = if norm == 0.0 {
                SVector::zeros()
            } else {
                // Central differences along the direction, the step relative to the size of
                // the variables it moves (an input of 53 400 N beside a speed of 2 m/s).
                let size = x0
                    .iter()
                    .zip(&dx)
                    .chain(u0.iter().zip(&du))
                    .filter(|(_, d)| **d != 0.0)
                    .map(|(v, _)| v.abs().max(1.0))
                    .fold(1.0, f64::max);
                let h = 6e-6 * size / norm;
                let fp = self.eval(&(x0 + dx * h), &(u0 + du * h))?;
                let fm = self.eval(&(x0 - dx * h), &(u0 - du * h))?;
                (fp - fm) / (2.0 * h)
            };
            let out = SVector::<Dual64, MAX_STATES>::from_fn(|i, _| Dual64::new(f0[i], slope[i]));
            return same(out);
        }
        Err(plant_err(
            "a plant FMU is evaluated in f64 and first-order dual numbers only",
        ))
    }
    fn drifts(&self, i: usize) -> bool {
        self.drift[i]
    }
    fn default_input(&self) -> SVector<f64, MAX_INPUTS> {
        self.default_u
    }
}

impl GenericModel<MAX_STATES, MAX_INPUTS> for FmuPlant<f64> {
    type In<T: Scalar> = FmuPlant<T>;
    fn lift<T: Scalar>(&self) -> FmuPlant<T> {
        FmuPlant {
            shared: self.shared.clone(),
            state_names: self.state_names,
            input_names: self.input_names,
            actuators: self.actuators,
            default_u: self.default_u,
            drift: self.drift,
            _scalar: PhantomData,
        }
    }
}

fn usage(m: String) -> ImportError {
    ImportError::Usage(m)
}

/// The Real variables of `causality` a plant case uses: the scalars; the elements of an FMI 3
/// array only where there is no scalar (an array may alias scalars, as invsim's own FMI 3
/// `states` and `actuators` do; an FMU of arrays only, such as StateSpace, is used through
/// their elements).
fn reals_of(md: &ModelDescription, causality: Causality) -> Vec<usize> {
    let all: Vec<usize> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == causality && v.kind == Kind::Real)
        .map(|(i, _)| i)
        .collect();
    let scalars: Vec<usize> = all
        .iter()
        .copied()
        .filter(|&i| !md.fmi3_elements.contains_key(&md.variables[i].vr))
        .collect();
    if scalars.is_empty() { all } else { scalars }
}

/// What both kinds of plant share: the opened FMU, the interface the case runs it through, its
/// Real inputs (names, start values with the case's `inputs` applied, limits) and the start
/// values the case sets (`parameters`, `initial`).
pub struct Setup {
    pub fmu: Fmu,
    pub md: ModelDescription,
    pub interface: Interface,
    /// Indices into `md.variables` of the Real inputs.
    pub inputs: Vec<usize>,
    pub input_names: Vec<String>,
    pub input_units: Vec<String>,
    pub default_u: SVector<f64, MAX_INPUTS>,
    pub actuators: Actuators<MAX_INPUTS>,
    /// (index into `md.variables`, value) set before initialisation.
    starts: Vec<(usize, Start)>,
    start_time: f64,
}

/// `name`'s position in `list`, or an error listing what there is.
pub fn find(model: &str, list: &[String], name: &str, what: &str) -> Result<usize, ImportError> {
    list.iter().position(|n| n == name).ok_or_else(|| {
        usage(format!(
            "plant {model}: no {what} '{name}'; its {what}s: {}",
            list.join(", ")
        ))
    })
}

impl Setup {
    /// Open the plant a case names (path relative to the case file), choose its interface
    /// (the case's `kind`, else Model Exchange where the FMU offers it) and read the case's
    /// start values, inputs and limits against its variables.
    pub fn open(case: &Case) -> Result<Setup, ImportError> {
        let spec = case
            .file
            .plant
            .as_ref()
            .ok_or_else(|| usage("the case names no plant".into()))?;
        let path = case.dir.join(&spec.fmu);
        let fmu = Fmu::open(&path)?;
        let md = fmu.md.clone();
        let interface = match spec.kind.as_deref() {
            Some("model-exchange") => Interface::ModelExchange,
            Some("co-simulation") => Interface::CoSimulation,
            None if md.me.is_some() => Interface::ModelExchange,
            None => Interface::CoSimulation,
            Some(other) => {
                return Err(usage(format!(
                    "plant kind '{other}': expected model-exchange or co-simulation"
                )));
            }
        };
        let offered = match interface {
            Interface::ModelExchange => md.me.is_some(),
            Interface::CoSimulation => md.cs.is_some(),
        };
        if !offered {
            return Err(usage(format!(
                "plant {}: {} offers no {}",
                path.display(),
                md.model_name,
                match interface {
                    Interface::ModelExchange => "Model Exchange",
                    Interface::CoSimulation => "Co-Simulation",
                }
            )));
        }
        let inputs = reals_of(&md, Causality::Input);
        if inputs.len() > MAX_INPUTS {
            return Err(usage(format!(
                "plant {}: {} Real inputs; expected at most {MAX_INPUTS}",
                md.model_name,
                inputs.len()
            )));
        }
        let input_names: Vec<String> = inputs
            .iter()
            .map(|&i| md.variables[i].name.clone())
            .collect();
        let input_units = inputs
            .iter()
            .map(|&i| md.variables[i].unit.clone().unwrap_or_default())
            .collect();
        let mut starts = Vec::new();
        for (name, value) in &case.file.parameters {
            let i = md
                .index_of(name)
                .ok_or_else(|| usage(format!("plant {}: no parameter '{name}'", md.model_name)))?;
            let text = match value {
                serde_json::Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            starts.push((i, parse_start(&md, &md.variables[i], &text)?));
        }
        for (name, value) in &case.file.initial {
            let i = md.index_of(name).ok_or_else(|| {
                usage(format!(
                    "plant {}: no variable '{name}' to start",
                    md.model_name
                ))
            })?;
            starts.push((i, Start::Real(*value)));
        }
        let mut default_u = SVector::<f64, MAX_INPUTS>::zeros();
        for (k, &i) in inputs.iter().enumerate() {
            let v = &md.variables[i];
            default_u[k] = v
                .start
                .as_deref()
                .map(|t| md.parse_real(v, t))
                .transpose()
                .map_err(usage)?
                .unwrap_or(0.0);
        }
        for (k, v) in &case.file.inputs {
            default_u[find(&md.model_name, &input_names, k, "input")?] = *v;
        }
        let mut actuators = Actuators::<MAX_INPUTS>::unlimited();
        for (k, &i) in inputs.iter().enumerate() {
            let v = &md.variables[i];
            if let (Some(lo), Some(hi)) = (v.min, v.max) {
                actuators.max[k] = lo.abs().min(hi.abs());
            }
        }
        for (name, limit) in &spec.limits {
            let k = find(&md.model_name, &input_names, name, "input")?;
            if !(limit.is_finite() && *limit > 0.0) {
                return Err(usage(format!(
                    "plant limit {name} = {limit}: expected a finite limit > 0"
                )));
            }
            actuators.max[k] = *limit;
        }
        Ok(Setup {
            fmu,
            md,
            interface,
            inputs,
            input_names,
            input_units,
            default_u,
            actuators,
            starts,
            start_time: case.file.start_time,
        })
    }

    /// A new instance of the plant, initialised with the case's start values and inputs:
    /// a Model Exchange one in continuous-time mode, a Co-Simulation one ready to step.
    pub fn instantiate(&self, name: &str) -> Result<Instance, ImportError> {
        self.instantiate_with_events(name).map(|(inst, _)| inst)
    }

    /// [`Setup::instantiate`], with what the initial event iteration of a Model Exchange plant
    /// said (its next time event).
    pub fn instantiate_with_events(
        &self,
        name: &str,
    ) -> Result<(Instance, crate::import::library::EventInfo), ImportError> {
        let mut inst = self
            .fmu
            .instantiate_for(self.interface, name, false, false)?;
        inst.setup_experiment(self.start_time, None)?;
        let starts: Vec<(&crate::import::description::Variable, Start)> = self
            .starts
            .iter()
            .map(|(i, v)| (&self.md.variables[*i], v.clone()))
            .collect();
        enter_initialization(&mut inst, &starts, None, self.start_time)?;
        let vrs: Vec<u32> = self
            .inputs
            .iter()
            .map(|&i| self.md.variables[i].vr)
            .collect();
        if !vrs.is_empty() {
            inst.set_real(&vrs, &self.default_u.as_slice()[..vrs.len()])?;
        }
        inst.exit_initialization_mode()?;
        let mut info = crate::import::library::EventInfo::default();
        if self.interface == Interface::ModelExchange {
            info = inst.event_iteration(crate::master::me_run::MAX_EVENT_ROUNDS)?;
            if info.terminate_simulation != 0 {
                return Err(usage(format!(
                    "plant {}: asked to terminate the simulation during initialisation",
                    self.md.model_name
                )));
            }
            inst.enter_continuous_time_mode()?;
        }
        Ok((inst, info))
    }

    /// The continuous states' names (Model Exchange).
    pub fn state_names(&self) -> Vec<String> {
        self.md
            .states()
            .iter()
            .map(|&(s, _)| self.md.variables[s].name.clone())
            .collect()
    }

    /// The Real outputs (indices into `md.variables`): what a Co-Simulation plant's loops see;
    /// a Model Exchange plant's continuous states follow them.
    pub fn outputs(&self) -> Vec<usize> {
        let mut v = reals_of(&self.md, Causality::Output);
        if self.interface == Interface::ModelExchange {
            for (s, _) in self.md.states() {
                if !v.contains(&s) {
                    v.push(s);
                }
            }
        }
        v
    }
}

/// The loops of a case by the plant's names: `outputs` are what the loops may follow.
pub fn plant_loops(
    case: &Case,
    model: &str,
    outputs: &[String],
    output_what: &str,
    input_names: &[String],
) -> Result<Vec<Loop>, ImportError> {
    case.file
        .loops
        .iter()
        .map(|l| {
            Ok(l.to_loop(
                find(model, outputs, &l.output, output_what)?,
                find(model, input_names, &l.actuator, "input")?,
            ))
        })
        .collect()
}

/// Open the plant a case names as a Model Exchange model and build its inverse problem: the
/// loops by the plant's state and input names, `parameters` and `initial` set on the plant,
/// `inputs` fixed, limits from the case or the inputs' min/max.
pub fn plant_inverter(
    case: &Case,
) -> Result<(Inverter<Plant, MAX_STATES, MAX_INPUTS>, PlantInfo), ImportError> {
    let setup = Setup::open(case)?;
    if setup.interface != Interface::ModelExchange {
        return Err(usage(format!(
            "plant {} runs as co-simulation here; this needs Model Exchange",
            setup.md.model_name
        )));
    }
    me_inverter(case, setup)
}

/// The plant's instance shared by every copy of the model, with the value references its
/// inputs and (where the FMU provides directional derivatives) its Jacobian use.
fn shared_instance(setup: &Setup, inst: Instance, states: &[(usize, usize)]) -> Shared {
    let md = &setup.md;
    Shared {
        inner: Mutex::new(Inner {
            inst,
            held: None,
            calls: 0,
            input_sets: 0,
        }),
        nx: states.len(),
        nu: setup.inputs.len(),
        input_vrs: setup.inputs.iter().map(|&i| md.variables[i].vr).collect(),
        directional: md
            .me
            .as_ref()
            .is_some_and(|m| m.directional_derivative)
            .then(|| {
                let unknowns = states.iter().map(|&(_, d)| md.variables[d].vr).collect();
                let knowns = states
                    .iter()
                    .map(|&(s, _)| md.variables[s].vr)
                    .chain(setup.inputs.iter().map(|&i| md.variables[i].vr))
                    .collect();
                (unknowns, knowns)
            }),
    }
}

/// Which states are positions: nothing depends on them (no derivative moves when one does), so
/// they need not be steady at the trim and the trim holds them. Padding states are such states.
fn drifting_states(
    plant: &FmuPlant<f64>,
    base: &SVector<f64, MAX_STATES>,
    nx: usize,
) -> Result<[bool; MAX_STATES], ImportError> {
    let default_u = plant.default_u;
    let mut drift = [true; MAX_STATES];
    let f0 = plant
        .eval(base, &default_u)
        .map_err(|e| usage(e.to_string()))?;
    for i in 0..nx {
        let mut moved = *base;
        moved[i] += 1e-3 * base[i].abs().max(1.0);
        let f = plant
            .eval(&moved, &default_u)
            .map_err(|e| usage(e.to_string()))?;
        drift[i] = f == f0;
    }
    Ok(drift)
}

/// The Model Exchange inverse problem of an opened plant.
pub fn me_inverter(
    case: &Case,
    setup: Setup,
) -> Result<(Inverter<Plant, MAX_STATES, MAX_INPUTS>, PlantInfo), ImportError> {
    let md = &setup.md;
    if md.event_indicators > 0 {
        return Err(usage(format!(
            "plant {}: {} event indicators: a plant with events is inverted by `invsim inverse` \
             (which steps the plant through its events), not inside an exported inverse FMU",
            md.model_name, md.event_indicators
        )));
    }
    let states = md.states();
    let nx = states.len();
    if nx == 0 || nx > MAX_STATES {
        return Err(usage(format!(
            "plant {}: {nx} continuous states; expected 1..{MAX_STATES}",
            md.model_name
        )));
    }
    let nu = setup.inputs.len();
    let state_names: Vec<String> = states
        .iter()
        .map(|&(s, _)| md.variables[s].name.clone())
        .collect();
    for name in case.file.initial.keys() {
        find(&md.model_name, &state_names, name, "state")?;
    }
    let mut inst = setup.instantiate("plant")?;
    let mut x0 = vec![0.0; nx];
    inst.get_continuous_states(&mut x0)?;
    let state_units = states
        .iter()
        .map(|&(s, _)| md.variables[s].unit.clone().unwrap_or_default())
        .collect();
    let shared = Arc::new(shared_instance(&setup, inst, &states));
    let default_u = setup.default_u;
    let mut plant = FmuPlant {
        shared,
        state_names: leak_names(&state_names),
        input_names: leak_names(&setup.input_names),
        actuators: setup.actuators,
        default_u,
        drift: [true; MAX_STATES],
        _scalar: PhantomData,
    };
    let mut base = SVector::<f64, MAX_STATES>::zeros();
    base.as_mut_slice()[..nx].copy_from_slice(&x0);
    plant.drift = drifting_states(&plant, &base, nx)?;
    let loops = plant_loops(
        case,
        &md.model_name,
        &state_names,
        "state",
        &setup.input_names,
    )?;
    if let Some(l) = loops.iter().find(|l| l.rate_gain != 0.0) {
        return Err(usage(format!(
            "loop on {}: a rate term needs the output's rate from the state, which a plant FMU \
             does not declare; use rate_gain 0",
            state_names[l.output]
        )));
    }
    let initial = case
        .file
        .initial
        .iter()
        .map(|(k, v)| Ok((find(&md.model_name, &state_names, k, "state")?, *v)))
        .collect::<Result<Vec<_>, ImportError>>()?;
    let info = PlantInfo {
        model_name: md.model_name.clone(),
        interface: "model-exchange",
        nx,
        nu,
        state_names,
        input_names: setup.input_names.clone(),
        state_units,
        input_units: setup.input_units.clone(),
    };
    Ok((
        Inverter {
            model: plant,
            loops,
            fixed: default_u,
            base,
            initial,
            settings: case.settings(),
        },
        info,
    ))
}
