//! Model Exchange with events, as the FMI 2.0 standard's simulation algorithm describes it: the
//! FMU's derivatives integrated by fixed-step RK4, by an error-controlled Dormand-Prince 5(4)
//! pair or by the stiff Rosenbrock method of rosenbrock.rs; after every solver step the event indicators are compared with the step's start and a
//! sign change (a state event) is located by regula falsi (Illinois) on the indicators, to a time
//! tolerance; time events (nextEventTime), step events (fmi2CompletedIntegratorStep) and event
//! iteration (newDiscreteStatesNeeded, bounded) are handled; terminateSimulation ends the run
//! with its result kept.

use super::record::{Inputs, Outcome, Results, isclose};
use crate::error::ImportError;
use crate::import::description::{ModelDescription, Variable};
use crate::import::instance::Instance;

/// How a Model Exchange FMU's states are integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Solver {
    /// Classical RK4 with a fixed step \[s\] (inputs held over each communication step).
    Rk4 { step: f64 },
    /// Dormand-Prince 5(4) with step-size control: relative and absolute tolerance, and the
    /// largest step \[s\].
    Dopri45 { rtol: f64, atol: f64, max_step: f64 },
    /// Rodas3 (rosenbrock.rs), L-stable, for stiff models, with step-size control: relative and
    /// absolute tolerance, and the largest step \[s\].
    Rosenbrock { rtol: f64, atol: f64, max_step: f64 },
}

/// Event iteration stops with an error after this many rounds of fmi2NewDiscreteStates.
pub const MAX_EVENT_ROUNDS: usize = 1000;

/// What a run needs besides the instance.
pub(crate) struct MeSettings<'a> {
    pub start: f64,
    pub stop: f64,
    /// Communication (output) step \[s\].
    pub h: f64,
    pub solver: Solver,
    /// State events are located to this width in time \[s\].
    pub event_tolerance: f64,
    pub recorded: &'a [&'a Variable],
    pub inputs: Option<&'a Inputs>,
    pub nx: usize,
    pub nz: usize,
    /// Names of the states, for messages.
    pub state_names: Vec<String>,
    pub progress: bool,
}

/// The FMU seen as an ODE with event indicators.
struct Ode<'a> {
    inst: &'a mut Instance,
    nx: usize,
    nz: usize,
}

impl Ode<'_> {
    /// Put the FMU at (t, x).
    fn at(&mut self, t: f64, x: &[f64]) -> Result<(), ImportError> {
        self.inst.set_time(t)?;
        if self.nx > 0 {
            self.inst.set_continuous_states(x)?;
        }
        Ok(())
    }

    fn f(&mut self, t: f64, x: &[f64]) -> Result<Vec<f64>, ImportError> {
        self.at(t, x)?;
        let mut dx = vec![0.0; self.nx];
        if self.nx > 0 {
            self.inst.get_derivatives(&mut dx)?;
        }
        Ok(dx)
    }

    /// The event indicators at (t, x) (the FMU is left at that point).
    fn z(&mut self, t: f64, x: &[f64]) -> Result<Vec<f64>, ImportError> {
        self.at(t, x)?;
        let mut z = vec![0.0; self.nz];
        if self.nz > 0 {
            self.inst.get_event_indicators(&mut z)?;
        }
        Ok(z)
    }

    fn rk4(&mut self, t: f64, x: &[f64], h: f64) -> Result<Vec<f64>, ImportError> {
        crate::simulation::rk4::rk4_dyn(|tau, xs: &[f64]| self.f(tau, xs), t, x, h)
    }

    /// One Dormand-Prince step: the 5th-order solution and the error estimate's components.
    fn dopri(
        &mut self,
        t: f64,
        x: &[f64],
        h: f64,
        k1: &[f64],
    ) -> Result<(Vec<f64>, Vec<f64>), ImportError> {
        const C: [f64; 6] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
        const A: [&[f64]; 6] = [
            &[1.0 / 5.0],
            &[3.0 / 40.0, 9.0 / 40.0],
            &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
            &[
                19372.0 / 6561.0,
                -25360.0 / 2187.0,
                64448.0 / 6561.0,
                -212.0 / 729.0,
            ],
            &[
                9017.0 / 3168.0,
                -355.0 / 33.0,
                46732.0 / 5247.0,
                49.0 / 176.0,
                -5103.0 / 18656.0,
            ],
            &[
                35.0 / 384.0,
                0.0,
                500.0 / 1113.0,
                125.0 / 192.0,
                -2187.0 / 6784.0,
                11.0 / 84.0,
            ],
        ];
        // The 5th-order weights minus the 4th-order ones.
        const E: [f64; 7] = [
            71.0 / 57600.0,
            0.0,
            -71.0 / 16695.0,
            71.0 / 1920.0,
            -17253.0 / 339200.0,
            22.0 / 525.0,
            -1.0 / 40.0,
        ];
        let n = x.len();
        let mut k: Vec<Vec<f64>> = vec![k1.to_vec()];
        let mut y = vec![0.0; n];
        for (s, row) in A.iter().enumerate() {
            for i in 0..n {
                y[i] = x[i] + h * row.iter().zip(&k).map(|(a, kj)| a * kj[i]).sum::<f64>();
            }
            let ks = self.f(t + C[s] * h, &y)?;
            k.push(ks);
        }
        // y is the 5th-order solution (the last stage is evaluated at it: FSAL).
        let err = (0..n)
            .map(|i| h * E.iter().zip(&k).map(|(e, kj)| e * kj[i]).sum::<f64>())
            .collect();
        Ok((y, err))
    }

    /// The state reached from (t0, x0) after `dt` by one step of the solver (used to locate an
    /// event inside an accepted step).
    fn step_from(
        &mut self,
        solver: Solver,
        t0: f64,
        x0: &[f64],
        dt: f64,
    ) -> Result<Vec<f64>, ImportError> {
        match solver {
            Solver::Rk4 { .. } => self.rk4(t0, x0, dt),
            Solver::Dopri45 { .. } => {
                let k1 = self.f(t0, x0)?;
                Ok(self.dopri(t0, x0, dt, &k1)?.0)
            }
            Solver::Rosenbrock { .. } => {
                let lin = self.linearise(t0, x0)?;
                self.rosenbrock(t0, x0, dt, &lin)?
                    .map(|(y, _)| y)
                    .ok_or_else(|| singular(&self.inst.name, t0, dt))
            }
        }
    }

    /// The right-hand side linearised at (t, x), for the Rosenbrock solver.
    fn linearise(
        &mut self,
        t: f64,
        x: &[f64],
    ) -> Result<super::rosenbrock::Linearised, ImportError> {
        let f0 = self.f(t, x)?;
        super::rosenbrock::linearise(&mut |tau, xs: &[f64]| self.f(tau, xs), t, x, f0)
    }

    /// One Rosenbrock step (None where its matrix is singular).
    fn rosenbrock(
        &mut self,
        t: f64,
        x: &[f64],
        h: f64,
        lin: &super::rosenbrock::Linearised,
    ) -> Result<Option<super::rosenbrock::Stepped>, ImportError> {
        super::rosenbrock::step(&mut |tau, xs: &[f64]| self.f(tau, xs), t, x, h, lin)
    }
}

/// The Rosenbrock step whose matrix stays singular however short the step.
fn singular(name: &str, t: f64, h: f64) -> ImportError {
    ImportError::Usage(format!(
        "{name}: at t = {t} s the Rosenbrock step's matrix I/(h gamma) - J is singular (h = \
         {h:e} s): the Jacobian of the derivatives is not finite there"
    ))
}

/// The weighted RMS norm of an error estimate `e` of a step from `x` to `y`.
fn error_norm(e: &[f64], x: &[f64], y: &[f64], rtol: f64, atol: f64) -> f64 {
    (e.iter()
        .zip(x)
        .zip(y)
        .map(|((e, a), b)| (e / (atol + rtol * a.abs().max(b.abs()))).powi(2))
        .sum::<f64>()
        / (x.len().max(1) as f64))
        .sqrt()
}

/// The step-size control of an error-controlled method.
struct Control {
    rtol: f64,
    atol: f64,
    max_step: f64,
    /// 1 / (the error estimate's order + 1).
    exponent: f64,
    /// The most a step may grow after an accepted one.
    grow: f64,
    /// Its name, and what a step that cannot meet the tolerance says of the model.
    method: &'static str,
    hint: &'static str,
}

/// Whether any indicator is on another side of zero than in `z0` (FMI: z > 0 against z <= 0).
fn crossed(z0: &[f64], z: &[f64]) -> Option<usize> {
    z0.iter().zip(z).position(|(a, b)| (*a > 0.0) != (*b > 0.0))
}

/// Locate the first indicator sign change in (t0, t1], where (t0, x0, z0) has none and (t1, x1,
/// z1) has one: the returned point is at most `tol` after the crossing and on its far side.
#[allow(clippy::too_many_arguments)]
fn locate(
    ode: &mut Ode,
    solver: Solver,
    t0: f64,
    x0: &[f64],
    z0: &[f64],
    t1: f64,
    x1: Vec<f64>,
    z1: Vec<f64>,
    tol: f64,
) -> Result<(f64, Vec<f64>), ImportError> {
    let (mut a, mut za) = (t0, z0.to_vec());
    let (mut b, mut xb, mut zb) = (t1, x1, z1);
    // The indicator followed: the crossed one whose straight-line crossing comes first.
    let first = |za: &[f64], zb: &[f64], a: f64, b: f64| {
        (0..za.len())
            .filter(|&j| (za[j] > 0.0) != (zb[j] > 0.0))
            .map(|j| {
                let w = za[j] / (za[j] - zb[j]);
                (j, a + w.clamp(0.0, 1.0) * (b - a))
            })
            .min_by(|p, q| p.1.total_cmp(&q.1))
    };
    // Illinois: the end kept twice in a row has its value halved in the secant.
    let (mut fa_scale, mut fb_scale) = (1.0, 1.0);
    let mut last_side = 0i8;
    for _ in 0..200 {
        let tol_here = tol.max(4.0 * f64::EPSILON * b.abs().max(a.abs()));
        if b - a <= tol_here {
            break;
        }
        let Some((j, _)) = first(&za, &zb, a, b) else {
            break;
        };
        let (ga, gb) = (za[j] * fa_scale, zb[j] * fb_scale);
        let mut tau = if ga != gb {
            a + ga / (ga - gb) * (b - a)
        } else {
            0.5 * (a + b)
        };
        // Inside the bracket, not on its ends; bisection where the secant fails.
        let margin = 0.25 * tol_here;
        if !(tau > a + margin && tau < b - margin && tau.is_finite()) {
            tau = 0.5 * (a + b);
        }
        let x = ode.step_from(solver, t0, x0, tau - t0)?;
        let z = ode.z(tau, &x)?;
        if crossed(z0, &z).is_some() {
            (b, xb, zb) = (tau, x, z);
            fb_scale = 1.0;
            if last_side == 1 {
                fa_scale *= 0.5;
            }
            last_side = 1;
        } else {
            (a, za) = (tau, z);
            fa_scale = 1.0;
            if last_side == -1 {
                fb_scale *= 0.5;
            }
            last_side = -1;
        }
    }
    Ok((b, xb))
}

/// How an [`Integrator::advance`] ended.
#[derive(Debug, PartialEq)]
pub(crate) enum Reached {
    /// At the end time; `event_there`: an event was handled at the end time itself (its rows,
    /// before and after, are recorded already).
    End { event_there: bool },
    /// The FMU asked to terminate the simulation (a note saying when and how).
    Terminated(String),
}

/// The integration of a Model Exchange instance in continuous-time mode, across its events: the
/// time, the states and the indicators where it stands, the next time event, the solver and its
/// step. Cloned with the FMU's state, it can be put back.
#[derive(Clone, Debug)]
pub(crate) struct Integrator {
    pub t: f64,
    pub x: Vec<f64>,
    z: Vec<f64>,
    next_event: Option<f64>,
    solver: Solver,
    event_tolerance: f64,
    /// Where RK4's grid starts (its points are start + k step).
    grid_start: f64,
    /// Dormand-Prince: the step to try next.
    h_try: f64,
    /// Events handled so far.
    pub events: u64,
    state_names: Vec<String>,
    name: String,
}

impl Integrator {
    /// Start from an instance that has settled its initial events (`info`, the last event
    /// iteration's) and entered continuous-time mode.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        inst: &mut Instance,
        info: &crate::import::library::EventInfo,
        start: f64,
        stop: f64,
        solver: Solver,
        event_tolerance: f64,
        (nx, nz): (usize, usize),
        state_names: Vec<String>,
    ) -> Result<Integrator, ImportError> {
        let mut x = vec![0.0; nx];
        if nx > 0 {
            inst.get_continuous_states(&mut x)?;
        }
        let z = Ode { inst, nx, nz }.z(start, &x)?;
        Ok(Integrator {
            t: start,
            x,
            z,
            next_event: (info.next_event_time_defined != 0).then_some(info.next_event_time),
            solver,
            event_tolerance,
            grid_start: start,
            h_try: match solver {
                Solver::Dopri45 { max_step, .. } | Solver::Rosenbrock { max_step, .. } => {
                    max_step.min(1e-3 * (stop - start).max(1e-6))
                }
                Solver::Rk4 { step } => step,
            },
            events: 0,
            state_names,
            name: inst.name.clone(),
        })
    }

    /// Integrate to `t_end` (a time after `self.t`), stopping at each event on the way to handle
    /// it; `row` is called with the instance before and after each event.
    pub fn advance(
        &mut self,
        inst: &mut Instance,
        t_end: f64,
        row: &mut dyn FnMut(&mut Instance, f64) -> Result<(), ImportError>,
    ) -> Result<Reached, ImportError> {
        let (nx, nz) = (self.x.len(), self.z.len());
        let mut ode = Ode { inst, nx, nz };
        let name = self.name.clone();
        // The indicators where the step starts, with the inputs as they are now.
        self.z = ode.z(self.t, &self.x)?;
        while !isclose(self.t, t_end) && self.t < t_end {
            let t = self.t;
            let mut target = t_end;
            if let Some(te) = self.next_event
                && te > t
                && !isclose(te, t)
                && te < target
            {
                target = te;
            }
            let (t1, x1) = self.solver_step(&mut ode, target)?;
            if let Some(j) = x1.iter().position(|v| !v.is_finite()) {
                return Err(ImportError::Usage(format!(
                    "{name}: at t = {t1} s the state {} became {}: the step is too large or the \
                     model diverges",
                    self.state_names.get(j).map_or("?", |n| n.as_str()),
                    x1[j]
                )));
            }
            let z1 = ode.z(t1, &x1)?;
            let (t1, x1) = if crossed(&self.z, &z1).is_some() {
                locate(
                    &mut ode,
                    self.solver,
                    t,
                    &self.x,
                    &self.z,
                    t1,
                    x1,
                    z1,
                    self.event_tolerance,
                )?
            } else {
                (t1, x1)
            };
            // Leave the FMU at the accepted point.
            let z1 = ode.z(t1, &x1)?;
            let state_event = crossed(&self.z, &z1).is_some();
            let (step_event, terminate) = ode.inst.completed_integrator_step()?;
            self.t = t1;
            self.x = x1;
            self.z = z1;
            let t = self.t;
            if terminate {
                row(ode.inst, t)?;
                return Ok(Reached::Terminated(format!(
                    "{name} asked to terminate the simulation at t = {t} s \
                     (fmi2CompletedIntegratorStep)"
                )));
            }
            let time_event = self.next_event.is_some_and(|te| t >= te || isclose(t, te));
            if state_event || step_event || time_event {
                self.events += 1;
                row(ode.inst, t)?;
                ode.inst.enter_event_mode()?;
                let info = ode.inst.event_iteration(MAX_EVENT_ROUNDS).map_err(|e| {
                    ImportError::Usage(format!("{e} (at t = {t} s, event {})", self.events))
                })?;
                if info.terminate_simulation != 0 {
                    row(ode.inst, t)?;
                    return Ok(Reached::Terminated(format!(
                        "{name} asked to terminate the simulation at t = {t} s (an event)"
                    )));
                }
                self.next_event =
                    (info.next_event_time_defined != 0).then_some(info.next_event_time);
                ode.inst.enter_continuous_time_mode()?;
                if nx > 0 {
                    ode.inst.get_continuous_states(&mut self.x)?;
                }
                self.z = ode.z(t, &self.x)?;
                row(ode.inst, t)?;
                if isclose(t, t_end) {
                    self.t = t_end;
                    return Ok(Reached::End { event_there: true });
                }
            }
        }
        self.t = t_end;
        Ok(Reached::End { event_there: false })
    }

    /// One accepted step of the solver from `self.t` towards `target` (not past it).
    fn solver_step(&mut self, ode: &mut Ode, target: f64) -> Result<(f64, Vec<f64>), ImportError> {
        let (t, x) = (self.t, &self.x);
        match self.solver {
            Solver::Rk4 { step } => {
                let g = crate::simulation::Grid::new(self.grid_start, step);
                // The grid's substeps (their start and length exactly as the crate's own runs
                // take them), cut at an event time off the grid.
                let (t0, len) = match g.substeps(t, target).next() {
                    Some(sub) => (sub.start, sub.len),
                    None => (t, target - t),
                };
                let t1 = if isclose(t0 + len, target) {
                    target
                } else {
                    t0 + len
                };
                Ok((t1, ode.rk4(t0, x, len)?))
            }
            Solver::Dopri45 {
                rtol,
                atol,
                max_step,
            } => {
                let (t, x) = (self.t, self.x.clone());
                let k1 = ode.f(t, &x)?;
                let control = Control {
                    rtol,
                    atol,
                    max_step,
                    exponent: 0.2,
                    grow: 5.0,
                    method: "Dormand-Prince",
                    hint: "the model is too stiff for this solver (try --solver rosenbrock)",
                };
                self.controlled(target, &control, &mut |h| {
                    ode.dopri(t, &x, h, &k1).map(Some)
                })
            }
            Solver::Rosenbrock {
                rtol,
                atol,
                max_step,
            } => self.rosenbrock_step(ode, target, rtol, atol, max_step),
        }
    }

    /// One accepted Rosenbrock step towards `target`: the Jacobian once at the step's start,
    /// then the step shortened until its error estimate meets the tolerance.
    fn rosenbrock_step(
        &mut self,
        ode: &mut Ode,
        target: f64,
        rtol: f64,
        atol: f64,
        max_step: f64,
    ) -> Result<(f64, Vec<f64>), ImportError> {
        let (t, x) = (self.t, self.x.clone());
        let lin = ode.linearise(t, &x)?;
        let control = Control {
            rtol,
            atol,
            max_step,
            exponent: 1.0 / super::rosenbrock::ERROR_ORDER,
            grow: 6.0,
            method: "Rosenbrock",
            hint: "the derivatives are not smooth there",
        };
        self.controlled(target, &control, &mut |h| ode.rosenbrock(t, &x, h, &lin))
    }

    /// One accepted step of an error-controlled method towards `target` (not past it):
    /// `attempt(h)` gives the step of length h from `self.t` and its error estimate (None
    /// where it cannot be taken); h shrinks until the estimate meets the tolerance, and the
    /// next step starts from what the last one's error allows.
    fn controlled(
        &mut self,
        target: f64,
        c: &Control,
        attempt: &mut dyn FnMut(f64) -> Result<Option<super::rosenbrock::Stepped>, ImportError>,
    ) -> Result<(f64, Vec<f64>), ImportError> {
        let (t, x) = (self.t, self.x.clone());
        for _ in 0..100 {
            let mut hh = self.h_try.min(c.max_step).min(target - t);
            if target - t - hh <= 1e-12 * target.abs().max(1.0) {
                hh = target - t;
            }
            let Some((y, e)) = attempt(hh)? else {
                self.h_try = hh * 0.25;
                continue;
            };
            let err = error_norm(&e, &x, &y, c.rtol, c.atol);
            let factor = if err == 0.0 {
                c.grow
            } else {
                (0.9 * err.powf(-c.exponent)).clamp(0.2, c.grow)
            };
            if err <= 1.0 && y.iter().all(|v| v.is_finite()) {
                // Do not grow the step from a shortened last step before a target.
                self.h_try = (hh * factor).max(self.h_try.min(hh));
                let t1 = if hh == target - t { target } else { t + hh };
                return Ok((t1, y));
            }
            self.h_try = hh
                * if err.is_finite() {
                    factor.min(0.9)
                } else {
                    0.25
                };
            if self.h_try < 1e-14 * t.abs().max(1.0) {
                break;
            }
        }
        Err(ImportError::Usage(format!(
            "{}: at t = {t} s the {} step fell to {:e} s without meeting the tolerance \
             (relative {}, absolute {}): {}",
            self.name, c.method, self.h_try, c.rtol, c.atol, c.hint
        )))
    }
}

/// Run an instance that has just left initialisation mode (so is in event mode) to the stop
/// time: the recorded rows (one per communication point, and a row before and after each event)
/// and how the run ended.
pub(crate) fn run(inst: &mut Instance, s: &MeSettings) -> (Results, Outcome) {
    let mut results = Results::new(s.recorded);
    let outcome = match run_inner(inst, s, &mut results) {
        Ok(o) => o,
        Err(e) => Outcome::Failed(e),
    };
    (results, outcome)
}

/// The RK4 step used unless one is given: the largest of at most 1 ms that divides the
/// communication step `h`.
pub(crate) fn default_rk4_step(h: f64) -> f64 {
    h / (h / 1e-3).ceil().max(1.0)
}

impl<'a> MeSettings<'a> {
    /// The settings of a Model Exchange component of a co-simulation system: invsim's own FMUs
    /// by RK4 at the default step for the communication step `h`, others by Rosenbrock at their
    /// DefaultExperiment's tolerance (else 1e-6); states located to 1e-10 s, nothing recorded.
    pub(crate) fn for_component(md: &ModelDescription, start: f64, stop: f64, h: f64) -> Self {
        let states = md.states();
        let rtol = md
            .default
            .tolerance
            .filter(|r| r.is_finite() && *r > 0.0)
            .unwrap_or(1e-6);
        MeSettings {
            start,
            stop,
            h,
            solver: if md.is_invsim() {
                Solver::Rk4 {
                    step: default_rk4_step(h),
                }
            } else {
                Solver::Rosenbrock {
                    rtol,
                    atol: rtol * 1e-3,
                    max_step: h,
                }
            },
            event_tolerance: 1e-10,
            recorded: &[],
            inputs: None,
            nx: states.len(),
            nz: md.event_indicators,
            state_names: states
                .iter()
                .map(|(i, _)| md.variables[*i].name.clone())
                .collect(),
            progress: false,
        }
    }
}

/// Settle the events of an instance that has just left initialisation mode, enter
/// continuous-time mode and start its integration; `Ok(Err(note))` when the FMU asked to
/// terminate the simulation during initialisation.
pub(crate) fn start_integration(
    inst: &mut Instance,
    s: &MeSettings,
) -> Result<Result<Integrator, String>, ImportError> {
    let info = inst.event_iteration(MAX_EVENT_ROUNDS)?;
    if info.terminate_simulation != 0 {
        return Ok(Err(format!(
            "{} asked to terminate the simulation during initialisation (t = {} s)",
            inst.name, s.start
        )));
    }
    inst.enter_continuous_time_mode()?;
    Integrator::new(
        inst,
        &info,
        s.start,
        s.stop,
        s.solver,
        s.event_tolerance,
        (s.nx, s.nz),
        s.state_names.clone(),
    )
    .map(Ok)
}

fn run_inner(
    inst: &mut Instance,
    s: &MeSettings,
    results: &mut Results,
) -> Result<Outcome, ImportError> {
    let mut integ = match start_integration(inst, s)? {
        Ok(i) => i,
        Err(note) => {
            results.record(inst, s.recorded, s.start)?;
            inst.terminate()?;
            return Ok(Outcome::Ended(note));
        }
    };
    results.record(inst, s.recorded, s.start)?;
    let mut progress = super::progress::Progress::new(s.progress, s.start, s.stop);
    let mut k: u64 = 0;
    while !(integ.t > s.stop || isclose(integ.t, s.stop)) {
        let mut t_out = s.start + (k + 1) as f64 * s.h;
        if t_out > s.stop && !isclose(t_out, s.stop) {
            t_out = s.stop;
        }
        if let Some(i) = s.inputs {
            i.apply(inst, integ.t)?;
        }
        let reached = integ.advance(inst, t_out, &mut |inst, t| {
            results.record(inst, s.recorded, t)
        })?;
        match reached {
            Reached::Terminated(note) => {
                inst.terminate()?;
                return Ok(Outcome::Ended(note));
            }
            // The row before the event was this output point's.
            Reached::End { event_there: true } => {}
            Reached::End { event_there: false } => {
                results.record(inst, s.recorded, t_out)?;
            }
        }
        k += 1;
        progress.at(integ.t);
    }
    progress.done();
    inst.terminate()?;
    Ok(Outcome::Completed)
}
