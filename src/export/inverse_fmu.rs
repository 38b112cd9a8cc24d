//! The inverse FMUs: the feedback inverter around a vehicle (NpsAuvInverse: NPS AUV II;
//! Remus100Inverse: REMUS 100, through its actuator lags), for the case it was exported for
//! (inverse_table.rs). Set-up builds the run exactly as `invsim inverse` does: the case, with
//! every parameter applied through [`Case::set_number`] (the path of `--set`), then
//! [`Case::inverter_for`]. Outputs: the actuator histories (the inverse solution: REMUS 100's
//! commands) with their first derivatives from the loop law, the states, each loop's reference
//! and error, at-limit flags, the shaft load and energy, running figures and the sensitivity
//! models.

use super::inverse_table::{self, CaseSpec, Layout, MAX_LOOPS};
use super::inverse_vehicle::InverseVehicle;
use super::tables::{self, option_text};
use crate::analysis::sensitivity::DualRun;
use crate::case::Case;
use crate::error::InverseError;
use crate::fmi::component::{
    Component, ComponentError, Described, Intermediate, Log, NoIntermediate,
};
use crate::fmi::state_bytes::{Reader, Writer};
use crate::fmi::variables::{Store, Value};
use crate::inverse::Inverter;
use crate::inverse::drive::{Applied, Point, StepObserver};
use crate::inverse::inverter::Stepper;
use crate::inverse::loops::Refs;
use crate::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
use crate::model::vectors::state;
use crate::model::{AuvModel, Limit};
use crate::simulation::profile::{Reference, Term};
use crate::simulation::{Grid, Substep};
use nalgebra::SVector;

/// Running figures over the samples t0 + k interval (as the CLI's summary computes them from
/// its output rows).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Figures {
    pub z0: f64,
    pub min_z: f64,
    pub max_abs_y: f64,
    pub max_error: [f64; MAX_LOOPS],
}

impl Figures {
    fn sample<const NX: usize>(&mut self, x: &SVector<f64, NX>, errors: impl Iterator<Item = f64>) {
        self.min_z = self.min_z.min(x[state::Z]);
        self.max_abs_y = self.max_abs_y.max(x[state::Y].abs());
        for (m, e) in self.max_error.iter_mut().zip(errors) {
            *m = m.max(e.abs());
        }
    }
}

/// The NpsAuvInverse FMU.
pub type InverseFmu = VehicleInverseFmu<AuvModel<f64>, 12, 6>;
/// The Remus100Inverse FMU.
pub type Remus100InverseFmu = VehicleInverseFmu<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>;

/// The inverter's dynamic state in the FMU of vehicle `V`.
#[derive(Clone)]
pub struct VehicleInverseFmu<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> {
    desc: &'static Described,
    spec: &'static CaseSpec,
    pub(super) inv: Option<Inverter<V, NX, NU>>,
    pub(super) stepper: Option<Stepper<NX, NU>>,
    pub(super) ref_derivative: [f64; MAX_LOOPS],
    /// Whether the master gave the derivative of each external reference since it last set it
    /// (else the FMU extrapolates from the last two samples).
    pub(super) ref_given: [bool; MAX_LOOPS],
    /// Each external reference's sample at the last step's start: (time, value), if any.
    pub(super) ref_sample: [Option<(f64, f64)>; MAX_LOOPS],
    h_int: f64,
    /// Start time: the internal grid is t0 + k h_int.
    t0: f64,
    /// The running figures sample every `per` internal steps.
    per: u64,
    pub(super) figures: Figures,
    pub(super) energy: f64,
    pub(super) limits: [bool; NU],
    pub(super) u: SVector<f64, NU>,
    pub(super) time: f64,
    /// The sensitivity run, when a parameter is chosen.
    pub(super) dual: Option<DualRun<V::Dual, NX, NU>>,
    /// An external reference input was set since the outputs were computed.
    inputs_changed: bool,
    /// Loops whose external reference input was set since the last step: the reference may
    /// jump at the step's start, and the actuator with it.
    reference_set: [bool; MAX_LOOPS],
    /// The limit-to-limit swing watch of each loop (warnings only: not part of the FMU state,
    /// it starts afresh after fmi2SetFMUstate).
    swing_watches: Vec<(usize, crate::inverse::swing::SwingWatch)>,
    /// The stepper before the step in progress (put back if it fails; reused, not allocated).
    backup: Option<Stepper<NX, NU>>,
    /// What the outputs computed at the last communication point: its time, the references and
    /// the applied input of an internal step from there (the next step's first, when it starts
    /// there with a whole step and no input changed).
    pub(super) at_point: Option<Point<NU>>,
    /// The start of the internal step the last failed step failed in.
    failed_at: Option<f64>,
}

impl<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> std::fmt::Debug
    for VehicleInverseFmu<V, NX, NU>
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct(V::FMU_NAME)
            .field("case", &self.spec.case.file.name)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}

/// The rate at which each external reference is ramped over the step from `t`: the derivative
/// the master gave since it set the input, else the slope from the last step's sample to this
/// one (a reference sampled from a smooth signal then follows it to second order; held, it would
/// be a staircase whose steps the loops would chase at every point), else 0.
fn reference_rates(
    lay: &Layout,
    given: &[bool; MAX_LOOPS],
    derivative: &[f64; MAX_LOOPS],
    sample: &[Option<(f64, f64)>; MAX_LOOPS],
    store: &Store,
    t: f64,
) -> [f64; MAX_LOOPS] {
    let mut rate = [0.0; MAX_LOOPS];
    for (k, lv) in lay.loops.iter().enumerate() {
        if let Some(i) = lv.input {
            rate[k] = if given[k] {
                derivative[k]
            } else {
                match sample[k] {
                    Some((tp, vp)) if t > tp => {
                        let r = (store.real(i) - vp) / (t - tp);
                        if r.is_finite() { r } else { 0.0 }
                    }
                    _ => 0.0,
                }
            };
        }
    }
    rate
}

/// The external references from the inputs: their value, ramped from `t` at `derivative`.
fn set_external_references<V, const NX: usize, const NU: usize>(
    lay: &Layout,
    derivative: &[f64; MAX_LOOPS],
    inv: &mut Inverter<V, NX, NU>,
    store: &Store,
    t: f64,
) {
    for (k, lv) in lay.loops.iter().enumerate() {
        if let Some(i) = lv.input {
            inv.loops[k].reference = Reference {
                terms: vec![
                    Term::Constant {
                        value: store.real(i),
                    },
                    Term::Ramp {
                        start: t,
                        rate: derivative[k],
                    },
                ],
            };
        }
    }
}

/// The second derivative of kinematic state `i` (a position or an angle) along the state
/// derivative `f`: its rate from the kinematics, differentiated in dual numbers. (Both
/// vehicles' first 12 states are the rigid body's: velocities, then positions and angles.)
fn output_acceleration<const NX: usize>(
    x: &SVector<f64, NX>,
    f: &SVector<f64, NX>,
    i: usize,
) -> f64 {
    use crate::model::kinematics::{Trig, euler_rates};
    use num_dual::Dual64;
    if !(6..12).contains(&i) || NX < 12 {
        return 0.0;
    }
    let d: [Dual64; 12] = std::array::from_fn(|j| Dual64::new(x[j], f[j]));
    let tr = Trig::of(d[9], d[10], d[11]);
    euler_rates([d[0], d[1], d[2], d[3], d[4], d[5]], &tr, x[10]).map_or(0.0, |k| k[i - 6].eps)
}

const NOT_SET_UP: &str = "the model is not set up (set-up failed or has not run)";

/// The description and case spec of an inverse FMU (vehicle `V`'s default one if `desc` has
/// none).
fn spec_of<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    desc: &'static Described,
) -> (&'static Described, &'static CaseSpec) {
    match desc
        .spec
        .as_ref()
        .and_then(|s| s.downcast_ref::<CaseSpec>())
    {
        Some(s) => (desc, s),
        None => {
            let d = inverse_table::default_described_for::<V, NX, NU>();
            match d.spec.as_ref().and_then(|s| s.downcast_ref::<CaseSpec>()) {
                Some(s) => (d, s),
                None => unreachable!("the default inverse description carries its case"),
            }
        }
    }
}

impl<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> VehicleInverseFmu<V, NX, NU> {
    fn layout(&self) -> &'static Layout {
        &self.spec.layout
    }

    /// The inverter and its stepper, once set up.
    fn parts(&self) -> Result<(&Inverter<V, NX, NU>, &Stepper<NX, NU>), String> {
        match (&self.inv, &self.stepper) {
            (Some(inv), Some(s)) => Ok((inv, s)),
            _ => Err(NOT_SET_UP.into()),
        }
    }

    /// The run the parameters describe, built as the CLI builds it: the exported case, each
    /// parameter applied by name, the initial states, then [`Case::inverter`].
    fn case_from(&self, store: &Store, t0: f64) -> Result<Case, ComponentError> {
        let info = &self.spec_described().info;
        let lay = self.layout();
        let states = self.spec.case.file.vehicle.state_names();
        let mut case = tables::case_at_start(
            &self.spec.case,
            info,
            store,
            &lay.settings,
            lay.start_at_trim,
            lay.initial0,
            states,
            t0,
        )?;
        for &i in &lay.options {
            let name = &info.variables[i].name;
            let text = option_text(name, store.integer(i))?;
            case.set(name, text)?;
        }
        Ok(case)
    }

    fn spec_described(&self) -> &'static Described {
        self.desc
    }

    /// Write every output at time `t` (`refs`: the loops' references there, when known);
    /// `sample` also samples the running figures there.
    fn write_outputs(
        &mut self,
        store: &mut Store,
        t: f64,
        at: Option<&Point<NU>>,
        sample: bool,
        log: Log,
    ) -> Result<(), String> {
        let lay = self.layout();
        // Field borrows (not `parts`): the limits are updated below.
        let (Some(inv), Some(s)) = (&self.inv, &self.stepper) else {
            return Err(NOT_SET_UP.into());
        };
        let (refs, applied) = inv.applied_at(s, at, t, self.h_int);
        self.at_point = Some(Point {
            t,
            refs,
            next: Some((self.h_int, applied)),
        });
        let (u, limits, err) = applied;
        if sample {
            self.figures
                .sample(&s.z.x, (0..inv.loops.len()).map(|k| err[k]));
        }
        for i in 0..NU {
            store.set_real(lay.act0 + i, u[i]);
        }
        for i in 0..NX {
            store.set_real(lay.state0 + i, s.z.x[i]);
        }
        for (k, lv) in lay.loops.iter().enumerate() {
            store.set_real(lv.reference, refs.value[k]);
            store.set_real(lv.error, err[k]);
            store.set_real(lv.max_error, self.figures.max_error[k]);
        }
        for (i, l) in limits.iter().enumerate() {
            let at = l.at_limit();
            if at != self.limits[i] {
                log(
                    "logSaturation",
                    format!(
                        "{} {} its limit at t = {} s",
                        inv.model.input_names()[i],
                        if at { "reached" } else { "left" },
                        crate::units::time_text(&t)
                    ),
                );
            }
            self.limits[i] = at;
            store.set(lay.limit0 + i, Value::Boolean(at));
        }
        let (torque, power) = inv
            .model
            .shaft_load(&s.z.x, &u, s.prev_u.as_ref(), s.prev_h)
            .map_err(|e| e.to_string())?;
        store.set_real(lay.shaft0, torque);
        store.set_real(lay.shaft0 + 1, power);
        store.set_real(lay.shaft0 + 2, self.energy);
        let f = &self.figures;
        store.set_real(lay.rise, f.z0 - f.min_z);
        store.set_real(lay.max_abs_y, f.max_abs_y);
        if let Some(d) = &self.dual {
            let du = d.applied(inv, &s.signs, t, self.h_int);
            for i in 0..NU {
                store.set_real(lay.sens0 + i, du[i].eps);
            }
            for i in 0..NX {
                store.set_real(lay.sens0 + NU + i, d.z.x[i].eps);
            }
        }
        self.u = u;
        self.time = t;
        Ok(())
    }
}

/// What the FMU does around each internal step of a communication step: the FMI 3
/// intermediate update, the shaft energy, the sensitivity run, the swing warnings and the
/// running figures.
struct StepWork<'a, 'l, V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> {
    lay: &'static Layout,
    inv: &'a Inverter<V, NX, NU>,
    store: &'a mut Store,
    intermediate: &'a mut dyn Intermediate,
    log: Log<'l>,
    energy: &'a mut f64,
    dual: &'a mut Option<DualRun<V::Dual, NX, NU>>,
    figures: &'a mut Figures,
    swing_watches: &'a mut Vec<(usize, crate::inverse::swing::SwingWatch)>,
    per: u64,
    h_int: f64,
    /// The communication step's end, where the outputs sample the figures themselves.
    end: f64,
    sample_at_end: bool,
    /// The start of the internal step in progress.
    current: f64,
}

impl<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> StepObserver<NX, NU>
    for StepWork<'_, '_, V, NX, NU>
{
    fn before(
        &mut self,
        sub: &Substep,
        s: &Stepper<NX, NU>,
        _refs: &Refs<NU>,
        applied: &Applied<NU>,
    ) -> Result<(), InverseError> {
        let (ts, hs) = (sub.start, sub.len);
        self.current = ts;
        let (inv, lay) = (self.inv, self.lay);
        if self.intermediate.active() {
            // FMI 3 intermediate update, at each RK4 stage of the internal step from ts: the
            // state the stage evaluates at and the actuators it applies (what a forward model
            // integrating with the same RK4 must be given to follow to rounding).
            let stages = inv.stages(s, ts, hs, applied)?;
            for (k, ((x, u), dt)) in stages.iter().zip([0.0, 0.5, 0.5, 1.0]).enumerate() {
                for i in 0..NX {
                    self.store.set_real(lay.state0 + i, x[i]);
                }
                for i in 0..NU {
                    self.store.set_real(lay.act0 + i, u[i]);
                }
                self.intermediate.at(ts + dt * hs, self.store, k == 0);
            }
        }
        // Shaft energy: the shaft power over the step.
        let (_, power) = inv
            .model
            .shaft_load(&s.z.x, &applied.0, s.prev_u.as_ref(), s.prev_h)?;
        *self.energy += power * hs;
        if let Some(d) = self.dual.as_mut() {
            d.advance(inv, &s.signs, ts, hs)?;
        }
        for (k, (a, w)) in self.swing_watches.iter_mut().enumerate() {
            if let Some(sw) = w.observe(ts, applied.0[*a]) {
                let l = &inv.loops[k];
                (self.log)(
                    "logStatusWarning",
                    format!(
                        "{} swings from its {} limit (t = {:.2} s) to the opposite one at t = {:.2} s, \
                         faster than loop {} ({} -> {}) moves it smoothly (within {:.2} s): {}",
                        inv.model.input_names()[*a],
                        if sw.from > 0 { "upper" } else { "lower" },
                        sw.left_at,
                        sw.reached_at,
                        k + 1,
                        inv.model.state_names()[l.output],
                        inv.model.input_names()[*a],
                        sw.window,
                        crate::inverse::swing::REMEDY
                    ),
                );
            }
        }
        Ok(())
    }

    fn after(
        &mut self,
        sub: &Substep,
        s: &Stepper<NX, NU>,
        end: &Point<NU>,
    ) -> Result<(), InverseError> {
        if sub.end_index.is_some_and(|k| k % self.per == 0) {
            if sub.end == self.end {
                // The outputs at the end compute the same errors: sample there.
                self.sample_at_end = true;
            } else {
                let (_, _, err) = self.inv.applied_for(s, &end.refs, self.h_int);
                self.figures
                    .sample(&s.z.x, (0..self.inv.loops.len()).map(|k| err[k]));
            }
        }
        Ok(())
    }
}

impl<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize> Component
    for VehicleInverseFmu<V, NX, NU>
{
    fn described() -> &'static Described {
        inverse_table::default_described_for::<V, NX, NU>()
    }

    fn described_for(
        resources: Option<&std::path::Path>,
    ) -> Result<&'static Described, ComponentError> {
        let Some(dir) = resources else {
            return Ok(Self::described());
        };
        let file = dir.join("case.json");
        match std::fs::read_to_string(&file) {
            Ok(text) => Ok(inverse_table::described_for_text(&text)
                .map_err(|e| format!("{}: {e}", file.display()))?),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Self::described()),
            Err(e) => Err(format!("{}: {e}", file.display()).into()),
        }
    }

    fn new(desc: &'static Described) -> Self {
        let (desc, spec) = spec_of::<V, NX, NU>(desc);
        VehicleInverseFmu {
            desc,
            spec,
            inv: None,
            stepper: None,
            ref_derivative: [0.0; MAX_LOOPS],
            ref_given: [false; MAX_LOOPS],
            ref_sample: [None; MAX_LOOPS],
            h_int: 0.01,
            t0: 0.0,
            per: 10,
            figures: Figures::default(),
            energy: 0.0,
            limits: [false; NU],
            u: SVector::zeros(),
            time: 0.0,
            dual: None,
            inputs_changed: false,
            reference_set: [false; MAX_LOOPS],
            swing_watches: Vec::new(),
            backup: None,
            at_point: None,
            failed_at: None,
        }
    }

    fn setup(&mut self, store: &mut Store, t0: f64, log: Log) -> Result<(), ComponentError> {
        let lay = self.layout();
        let case = self.case_from(store, t0)?;
        let mut inv = case.inverter_for::<V, NX, NU>()?;
        set_external_references(lay, &self.ref_derivative, &mut inv, store, t0);
        self.t0 = t0;
        let trim = inv.trim()?;
        self.h_int = inv.settings.step;
        let param = store
            .value(lay.sensitivity_parameter)
            .text()
            .trim()
            .to_string();
        self.dual = if param.is_empty() {
            None
        } else {
            let model =
                V::dual(&case, &param).map_err(|e| format!("sensitivity_parameter: {e}"))?;
            Some(
                DualRun::start(model, &inv, &trim, &param)
                    .map_err(|e| format!("sensitivity_parameter: {e}"))?,
            )
        };
        // The interval is a whole multiple of the step (checked by the inverter).
        self.per = (inv.settings.interval / self.h_int).round().max(1.0) as u64;
        let stepper = inv.start(&trim);
        let (_, _, err) = inv.applied(&stepper, t0, self.h_int);
        let x = stepper.z.x;
        self.figures = Figures {
            z0: x[state::Z],
            min_z: x[state::Z],
            ..Figures::default()
        };
        self.figures
            .sample(&x, (0..inv.loops.len()).map(|k| err[k]));
        self.stepper = Some(stepper);
        self.inputs_changed = false;
        self.swing_watches = inv.swing_watches(&trim);
        self.inv = Some(inv);
        self.energy = 0.0;
        self.limits = [false; NU];
        Ok(self.write_outputs(store, t0, None, false, log)?)
    }

    fn internal_step(&self) -> f64 {
        self.h_int
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64, log: Log) -> Result<(), ComponentError> {
        self.step_with(store, t, h, log, &mut NoIntermediate)
    }

    fn failed_at(&self) -> Option<f64> {
        self.failed_at
    }

    fn step_with(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: Log,
        intermediate: &mut dyn Intermediate,
    ) -> Result<(), ComponentError> {
        let lay = self.layout();
        self.failed_at = None;
        // Field borrows, not moves: the inverter holds the model's folded kernel (kilobytes).
        let (Some(inv), Some(s)) = (self.inv.as_mut(), self.stepper.as_mut()) else {
            return Err(NOT_SET_UP.into());
        };
        let rates = reference_rates(
            lay,
            &self.ref_given,
            &self.ref_derivative,
            &self.ref_sample,
            store,
            t,
        );
        set_external_references(lay, &rates, inv, store, t);
        for (k, lv) in lay.loops.iter().enumerate() {
            if let Some(i) = lv.input {
                self.ref_sample[k] = Some((t, store.real(i)));
            }
        }
        let inv = &*inv;
        self.backup = Some(*s);
        // A reference held over each communication step is a staircase: the actuator jumps up
        // at each point and eases back within the step, a sign flip of its change that is the
        // input's doing, not a numerical oscillation. The step-frequency watch starts afresh.
        for (k, set) in self.reference_set.iter_mut().enumerate() {
            if std::mem::take(set) {
                s.watch.restart_alternation(k);
            }
        }
        let saved = (self.energy, self.dual.clone(), self.figures);
        let grid = Grid::new(self.t0, self.h_int).substeps(t, t + h);
        let end = grid.end();
        // The outputs at the last point computed the first step's input, unless an input
        // changed since.
        let reuse = if self.inputs_changed {
            None
        } else {
            self.at_point.take()
        };
        let mut at = reuse;
        let mut work = StepWork {
            lay,
            inv,
            store,
            intermediate,
            log,
            energy: &mut self.energy,
            dual: &mut self.dual,
            figures: &mut self.figures,
            swing_watches: &mut self.swing_watches,
            per: self.per,
            h_int: self.h_int,
            end,
            sample_at_end: false,
            current: t,
        };
        let result = inv.drive(s, grid, &mut at, &mut work);
        let (current, sample_at_end) = (work.current, work.sample_at_end);
        let limits = self.limits;
        let result = match result {
            Ok(()) => self
                .write_outputs(store, end, at.as_ref(), sample_at_end, log)
                .map_err(ComponentError::from),
            Err(e) => {
                self.failed_at = Some(current);
                Err(e.into())
            }
        };
        if result.is_err() {
            // A failed step leaves the instance where it was (the store's Real values are put
            // back by the instance).
            std::mem::swap(&mut self.stepper, &mut self.backup);
            (self.energy, self.dual, self.figures) = saved;
            self.at_point = reuse;
            self.limits = limits;
        } else {
            self.inputs_changed = false;
        }
        result
    }

    fn output_derivative(&self, store: &Store, index: usize) -> Result<f64, ComponentError> {
        let lay = self.layout();
        let name = &self.spec_described().info.variables[index].name;
        let (inv, s) = self.parts()?;
        let t = self.time;
        let f = inv.model.derivative(&s.z.x, &self.u)?;
        let ref_rate = |k: usize| {
            if lay.loops[k].input.is_some() {
                self.ref_derivative[k]
            } else {
                inv.loops[k].reference.derivative(t)
            }
        };
        if (lay.act0..lay.act0 + NU).contains(&index) {
            let a = index - lay.act0;
            let Some(k) = inv.loops.iter().position(|l| l.actuator == a) else {
                return Ok(0.0);
            };
            if self.limits[a] || store.boolean(lay.limit0 + a) {
                return Ok(0.0);
            }
            let l = &inv.loops[k];
            let e = l.reference.value(t) - s.z.x[l.output];
            let edot = ref_rate(k) - f[l.output];
            let mut c = l.gain * edot + l.integral_gain * e;
            if l.rate_gain > 0.0 {
                // d/dt of rate_gain (r' - y'): r'' by a central difference of the profile's
                // exact rate (0 for an external reference, a ramp over the step), y'' exactly,
                // the kinematics in dual numbers along the state's derivative.
                let r2 = if lay.loops[k].input.is_some() {
                    0.0
                } else {
                    const DT: f64 = 1e-5;
                    (l.reference.derivative(t + DT) - l.reference.derivative(t - DT)) / (2.0 * DT)
                };
                c += l.rate_gain * (r2 - output_acceleration(&s.z.x, &f, l.output));
            }
            let d = s.signs[k] * c;
            // The actuator cannot move faster than its rate limit: a master extrapolating
            // with this derivative must not either.
            let rate = inv.model.actuators().rate_max[a];
            return Ok(if rate > 0.0 { d.clamp(-rate, rate) } else { d });
        }
        if (lay.state0..lay.state0 + NX).contains(&index) {
            return Ok(f[index - lay.state0]);
        }
        for (k, lv) in lay.loops.iter().enumerate() {
            if index == lv.reference {
                return Ok(ref_rate(k));
            }
            if index == lv.error {
                return Ok(ref_rate(k) - f[inv.loops[k].output]);
            }
        }
        Err(format!("{name}: no derivative is provided for this output").into())
    }

    fn set_input_derivative(&mut self, index: usize, value: f64) -> Result<(), ComponentError> {
        let k = self
            .layout()
            .loops
            .iter()
            .position(|l| l.input == Some(index))
            .ok_or("not an input")?;
        self.ref_derivative[k] = value;
        self.ref_given[k] = true;
        Ok(())
    }

    fn input_set(&mut self, index: usize) {
        if let Some(k) = self
            .layout()
            .loops
            .iter()
            .position(|l| l.input == Some(index))
        {
            self.ref_derivative[k] = 0.0;
            self.ref_given[k] = false;
            self.inputs_changed = true;
            self.reference_set[k] = true;
        }
    }

    fn refresh(&mut self, store: &mut Store) -> Result<(), ComponentError> {
        if !self.inputs_changed || self.inv.is_none() {
            return Ok(());
        }
        self.inputs_changed = false;
        let t = self.time;
        let rates = reference_rates(
            &self.spec.layout,
            &self.ref_given,
            &self.ref_derivative,
            &self.ref_sample,
            store,
            t,
        );
        if let Some(inv) = self.inv.as_mut() {
            set_external_references(&self.spec.layout, &rates, inv, store, t);
        }
        Ok(self.write_outputs(store, t, None, false, &mut |_, _| {})?)
    }

    fn directional_derivative(
        &self,
        _store: &Store,
        unknown: usize,
        known: usize,
    ) -> Result<f64, ComponentError> {
        let lay = self.layout();
        let (inv, s) = self.parts()?;
        // The only inputs are the external references; each feeds its loop's reference, error
        // and actuator (through the loop law, unless the actuator sits at a limit) directly.
        let Some(k) = lay.loops.iter().position(|l| l.input == Some(known)) else {
            return Ok(0.0);
        };
        let l = &inv.loops[k];
        let (_, limits, _) = inv.applied(s, self.time, self.h_int);
        // The loop law's gain on the reference, and on its rate where the rate is the slope
        // from the last sample to the input (no derivative given): d rate / d input = 1/dt.
        let mut gain = l.gain;
        if l.rate_gain > 0.0
            && !self.ref_given[k]
            && let Some((tp, _)) = self.ref_sample[k]
            && self.time > tp
        {
            gain += l.rate_gain / (self.time - tp);
        }
        let dw = if limits[l.actuator] == Limit::Free {
            s.signs[k] * gain
        } else {
            0.0
        };
        let shaft = if l.actuator == V::PROPELLER {
            inv.model
                .shaft_feedthrough(&self.u, s.prev_u.as_ref(), s.prev_h)
        } else {
            None
        };
        let lv = &lay.loops[k];
        Ok(match (unknown, shaft) {
            (i, _) if i == lay.act0 + l.actuator => dw,
            (i, _) if i == lv.reference || i == lv.error => 1.0,
            (i, Some((dtorque, _))) if i == lay.shaft0 => dtorque * dw,
            (i, Some((_, dpower))) if i == lay.shaft0 + 1 => dpower * dw,
            _ => 0.0,
        })
    }

    fn encode(&self, w: &mut Writer) {
        self.encode_state(w)
    }

    fn decode(&mut self, r: &mut Reader) -> Result<(), ComponentError> {
        Ok(self.decode_state(r)?)
    }
}
