//! Model Exchange with events, as the FMI 2.0 standard's simulation algorithm describes it: the
//! FMU's derivatives integrated by fixed-step RK4 or by an error-controlled Dormand-Prince 5(4)
//! pair; after every solver step the event indicators are compared with the step's start and a
//! sign change (a state event) is located by regula falsi (Illinois) on the indicators, to a time
//! tolerance; time events (nextEventTime), step events (fmi2CompletedIntegratorStep) and event
//! iteration (newDiscreteStatesNeeded, bounded) are handled; terminateSimulation ends the run
//! with its result kept.

use super::instance::Instance;
use super::simulate::{Inputs, Outcome, Results, isclose, record_row};
use crate::error::ImportError;
use crate::import::description::Variable;

/// How a Model Exchange FMU's states are integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Solver {
    /// Classical RK4 with a fixed step \[s\] (inputs held over each communication step).
    Rk4 { step: f64 },
    /// Dormand-Prince 5(4) with step-size control: relative and absolute tolerance, and the
    /// largest step \[s\].
    Dopri45 { rtol: f64, atol: f64, max_step: f64 },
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
    /// Derivative evaluations (for the summary).
    evaluations: u64,
}

impl Ode<'_> {
    fn f(&mut self, t: f64, x: &[f64]) -> Result<Vec<f64>, ImportError> {
        self.evaluations += 1;
        self.inst.set_time(t)?;
        if self.nx > 0 {
            self.inst.set_continuous_states(x)?;
        }
        let mut dx = vec![0.0; self.nx];
        if self.nx > 0 {
            self.inst.get_derivatives(&mut dx)?;
        }
        Ok(dx)
    }

    /// The event indicators at (t, x) (the FMU is left at that point).
    fn z(&mut self, t: f64, x: &[f64]) -> Result<Vec<f64>, ImportError> {
        self.inst.set_time(t)?;
        if self.nx > 0 {
            self.inst.set_continuous_states(x)?;
        }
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
        }
    }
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

/// Run an instance that has just left initialisation mode (so is in event mode) to the stop
/// time: the recorded rows (one per communication point, and a row before and after each event)
/// and how the run ended.
pub(crate) fn run(inst: &mut Instance, s: &MeSettings) -> (Results, Outcome) {
    let mut names = vec!["time".to_string()];
    names.extend(s.recorded.iter().map(|v| v.name.clone()));
    let mut results = Results {
        names,
        rows: Vec::new(),
    };
    let outcome = match run_inner(inst, s, &mut results) {
        Ok(o) => o,
        Err(e) => Outcome::Failed(e),
    };
    (results, outcome)
}

fn run_inner(
    inst: &mut Instance,
    s: &MeSettings,
    results: &mut Results,
) -> Result<Outcome, ImportError> {
    let name = inst.name.clone();
    let info = inst.event_iteration(MAX_EVENT_ROUNDS)?;
    if info.terminate_simulation != 0 {
        results.rows.push(record_row(inst, s.recorded, s.start)?);
        inst.terminate()?;
        return Ok(Outcome::Ended(format!(
            "{name} asked to terminate the simulation during initialisation (t = {} s)",
            s.start
        )));
    }
    let mut next_event = (info.next_event_time_defined != 0).then_some(info.next_event_time);
    inst.enter_continuous_time_mode()?;
    let mut x = vec![0.0; s.nx];
    if s.nx > 0 {
        inst.get_continuous_states(&mut x)?;
    }
    let mut ode = Ode {
        inst,
        nx: s.nx,
        nz: s.nz,
        evaluations: 0,
    };
    let mut z = ode.z(s.start, &x)?;
    results
        .rows
        .push(record_row(ode.inst, s.recorded, s.start)?);
    let grid = match s.solver {
        Solver::Rk4 { step } => Some(crate::simulation::Grid::new(s.start, step)),
        Solver::Dopri45 { .. } => None,
    };
    // Dormand-Prince: the step to try next, and the derivative at the step's start (FSAL).
    let mut h_try = match s.solver {
        Solver::Dopri45 { max_step, .. } => max_step.min(1e-3 * (s.stop - s.start).max(1e-6)),
        Solver::Rk4 { step } => step,
    };
    let mut progress = super::progress::Progress::new(s.progress, s.start, s.stop);
    let mut t = s.start;
    let mut k: u64 = 0;
    let mut events: u64 = 0;
    while !(t > s.stop || isclose(t, s.stop)) {
        let mut t_out = s.start + (k + 1) as f64 * s.h;
        if t_out > s.stop && !isclose(t_out, s.stop) {
            t_out = s.stop;
        }
        if let Some(i) = s.inputs {
            i.apply(ode.inst, t)?;
        }
        // Integrate to the output point, stopping at each event on the way.
        while !isclose(t, t_out) && t < t_out {
            let mut target = t_out;
            if let Some(te) = next_event
                && te > t
                && !isclose(te, t)
                && te < target
            {
                target = te;
            }
            // One accepted solver step from t towards target.
            let (t1, x1) = match s.solver {
                Solver::Rk4 { .. } => {
                    let g = grid.as_ref().expect("RK4 has a grid");
                    // The grid's substeps (their start and length exactly as the crate's own
                    // runs take them), cut at an event time off the grid.
                    let (t0, len) = match g.substeps(t, target).next() {
                        Some(sub) => (sub.start, sub.len),
                        None => (t, target - t),
                    };
                    let t1 = if isclose(t0 + len, target) {
                        target
                    } else {
                        t0 + len
                    };
                    (t1, ode.rk4(t0, &x, len)?)
                }
                Solver::Dopri45 {
                    rtol,
                    atol,
                    max_step,
                } => {
                    let k1 = ode.f(t, &x)?;
                    let mut tries = 0;
                    loop {
                        tries += 1;
                        let mut hh = h_try.min(max_step).min(target - t);
                        if target - t - hh <= 1e-12 * target.abs().max(1.0) {
                            hh = target - t;
                        }
                        let (y, e) = ode.dopri(t, &x, hh, &k1)?;
                        let err = (e
                            .iter()
                            .zip(&x)
                            .zip(&y)
                            .map(|((e, a), b)| {
                                let sc = atol + rtol * a.abs().max(b.abs());
                                (e / sc).powi(2)
                            })
                            .sum::<f64>()
                            / (s.nx.max(1) as f64))
                            .sqrt();
                        let factor = if err == 0.0 {
                            5.0
                        } else {
                            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                        };
                        if err <= 1.0 && y.iter().all(|v| v.is_finite()) {
                            // Do not grow the step from a shortened last step before a target.
                            h_try = (hh * factor).max(h_try.min(hh));
                            let t1 = if hh == target - t { target } else { t + hh };
                            break (t1, y);
                        }
                        h_try = hh
                            * if err.is_finite() {
                                factor.min(0.9)
                            } else {
                                0.25
                            };
                        if h_try < 1e-14 * t.abs().max(1.0) || tries > 100 {
                            return Err(ImportError::Usage(format!(
                                "{name}: at t = {t} s the Dormand-Prince step fell to {h_try:e} s \
                                 without meeting the tolerance (relative {rtol}, absolute \
                                 {atol}): the model is too stiff for this solver"
                            )));
                        }
                    }
                }
            };
            if let Some(j) = x1.iter().position(|v| !v.is_finite()) {
                return Err(ImportError::Usage(format!(
                    "{name}: at t = {t1} s the state {} became {}: the step is too large or the \
                     model diverges",
                    s.state_names.get(j).map_or("?", |n| n.as_str()),
                    x1[j]
                )));
            }
            let z1 = ode.z(t1, &x1)?;
            let (t1, x1) = if crossed(&z, &z1).is_some() {
                let (te, xe) =
                    locate(&mut ode, s.solver, t, &x, &z, t1, x1, z1, s.event_tolerance)?;
                (te, xe)
            } else {
                (t1, x1)
            };
            // Leave the FMU at the accepted point.
            let z1 = ode.z(t1, &x1)?;
            let state_event = crossed(&z, &z1).is_some();
            let (step_event, terminate) = ode.inst.completed_integrator_step()?;
            t = t1;
            x = x1;
            z = z1;
            if terminate {
                results.rows.push(record_row(ode.inst, s.recorded, t)?);
                ode.inst.terminate()?;
                return Ok(Outcome::Ended(format!(
                    "{name} asked to terminate the simulation at t = {t} s \
                     (fmi2CompletedIntegratorStep)"
                )));
            }
            let time_event = next_event.is_some_and(|te| t >= te || isclose(t, te));
            if state_event || step_event || time_event {
                events += 1;
                results.rows.push(record_row(ode.inst, s.recorded, t)?);
                ode.inst.enter_event_mode()?;
                let info = ode.inst.event_iteration(MAX_EVENT_ROUNDS).map_err(|e| {
                    ImportError::Usage(format!("{e} (at t = {t} s, event {events})"))
                })?;
                if info.terminate_simulation != 0 {
                    results.rows.push(record_row(ode.inst, s.recorded, t)?);
                    ode.inst.terminate()?;
                    return Ok(Outcome::Ended(format!(
                        "{name} asked to terminate the simulation at t = {t} s (an event)"
                    )));
                }
                next_event = (info.next_event_time_defined != 0).then_some(info.next_event_time);
                ode.inst.enter_continuous_time_mode()?;
                if s.nx > 0 {
                    ode.inst.get_continuous_states(&mut x)?;
                }
                z = ode.z(t, &x)?;
                results.rows.push(record_row(ode.inst, s.recorded, t)?);
                if isclose(t, t_out) {
                    // The row before the event was this output point's.
                    t = t_out;
                    break;
                }
            } else if isclose(t, t_out) {
                t = t_out;
                results.rows.push(record_row(ode.inst, s.recorded, t)?);
            }
        }
        k += 1;
        progress.at(t);
    }
    progress.done();
    ode.inst.terminate()?;
    let _ = ode.evaluations;
    Ok(Outcome::Completed)
}
