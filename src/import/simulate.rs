//! Running one FMU the way fmpy's simulate_fmu does (same calling sequence, same communication
//! points start + k h, inputs interpolated linearly with repeated times as discontinuities), so
//! the two give the same numbers. A Co-Simulation FMU that ends the simulation early ends the run
//! with its result; a Model Exchange FMU is integrated with its events (me_run.rs), its inputs
//! held over each communication step. A failure after the start keeps the rows recorded so far.

use super::description::{Kind, ModelDescription, Variable};
use super::instance::{Fmu, Instance, Interface};
use super::me_run::Solver;
use super::record::{Inputs, isclose, record_row};
pub use super::record::{Outcome, Results};
use crate::error::ImportError;
use crate::io::csv::Table;

/// What to run.
#[derive(Clone, Debug, Default)]
pub struct Options {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    /// Communication step and output interval \[s\].
    pub step: Option<f64>,
    /// NAME=VALUE start values (display units accepted for Reals).
    pub start_values: Vec<(String, String)>,
    pub input: Option<Table>,
    /// Variables to record (default: every output).
    pub outputs: Option<Vec<String>>,
    /// Print a progress bar to stderr.
    pub progress: bool,
    /// The interface to run (default: Co-Simulation where the FMU offers it, else Model
    /// Exchange).
    pub interface: Option<Interface>,
    /// Model Exchange: the RK4 step \[s\] (default: the largest step of at most 1 ms that
    /// divides the communication step); for Dormand-Prince, the largest step (default: the
    /// communication step).
    pub solver_step: Option<f64>,
    /// Model Exchange: the solver (default RK4).
    pub solver: SolverKind,
    /// Relative tolerance: Dormand-Prince's (default 1e-6), and passed to a Co-Simulation FMU's
    /// fmi2SetupExperiment where given.
    pub tolerance: Option<f64>,
    /// Model Exchange: the width in time to which a state event is located \[s\] (default
    /// 1e-10 s).
    pub event_tolerance: Option<f64>,
}

/// The Model Exchange solver to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SolverKind {
    /// Fixed-step classical Runge-Kutta (4th order): exact for the polynomial motions of most
    /// test models, and the same steps as the crate's own simulation.
    #[default]
    Rk4,
    /// Dormand-Prince 5(4), error-controlled: for models whose accuracy should follow a
    /// tolerance rather than a chosen step.
    Dopri45,
}

/// A typed start value: a [`Value`](super::coupling::Value) of the variable's type.
pub use super::coupling::Value as Start;

/// Parse a start value for `v`.
pub fn parse_start(md: &ModelDescription, v: &Variable, text: &str) -> Result<Start, ImportError> {
    let err = |m: String| ImportError::Usage(m);
    Ok(match &v.kind {
        Kind::Real => Start::Real(md.parse_real(v, text).map_err(err)?),
        Kind::Integer => Start::Integer(
            text.trim()
                .parse()
                .map_err(|_| err(format!("{} = '{text}': expected an integer", v.name)))?,
        ),
        Kind::Enumeration(t) => {
            let e = md.enums.iter().find(|e| &e.name == t);
            match text.trim().parse() {
                Ok(k) => Start::Integer(k),
                Err(_) => {
                    let items = e.map(|e| e.items.clone()).unwrap_or_default();
                    let k = items
                        .iter()
                        .find(|(n, _)| n == text.trim())
                        .map(|i| i.1)
                        .ok_or_else(|| {
                            err(format!(
                                "{} = '{text}': expected one of {}",
                                v.name,
                                items
                                    .iter()
                                    .map(|i| format!("{} ({})", i.0, i.1))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ))
                        })?;
                    Start::Integer(k)
                }
            }
        }
        Kind::Boolean => Start::Boolean(match text.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => {
                return Err(err(format!(
                    "{} = '{text}': expected true or false",
                    v.name
                )));
            }
        }),
        Kind::String => Start::String(text.to_string()),
    })
}

/// Set one start value on an instance (as a connection sets an input).
pub use super::coupling::set as apply_start;

/// Whether fmpy would set `v` before fmi2EnterInitializationMode.
pub fn settable_in_instantiated(v: &Variable) -> bool {
    v.variability != "constant"
        && (v.causality == "input"
            || matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
            || (v.initial.is_none() && v.causality == "parameter"))
}

/// Into initialisation mode with the start values as fmpy sets them: those settable in the
/// instantiated state first, then fmi2EnterInitializationMode, then the others and the inputs at
/// `start`. The instance is left in initialisation mode.
pub(crate) fn enter_initialization(
    inst: &mut Instance,
    starts: &[(&Variable, Start)],
    inputs: Option<&Inputs>,
    start: f64,
) -> Result<(), ImportError> {
    let (early, late): (Vec<_>, Vec<_>) = starts
        .iter()
        .partition(|(v, _)| settable_in_instantiated(v));
    for (v, s) in &early {
        apply_start(inst, v, s)?;
    }
    inst.enter_initialization_mode()?;
    for (v, s) in &late {
        apply_start(inst, v, s)?;
    }
    if let Some(i) = inputs {
        i.apply(inst, start)?;
    }
    Ok(())
}

/// Run `fmu` as fmpy's simulate_fmu would: the results, or the first error (a run that the FMU
/// ends early is a result).
pub fn simulate(fmu: &Fmu, o: &Options) -> Result<Results, ImportError> {
    let (r, outcome) = simulate_run(fmu, o)?;
    match outcome {
        Outcome::Failed(e) => Err(e),
        _ => Ok(r),
    }
}

/// Run `fmu`: `Err` when it could not start; otherwise the rows recorded and how the run ended
/// (a failure after the start keeps the rows before it).
pub fn simulate_run(fmu: &Fmu, o: &Options) -> Result<(Results, Outcome), ImportError> {
    let md = &fmu.md;
    let start = o.start.or(md.default.start).unwrap_or(0.0);
    let stop = o.stop.or(md.default.stop).unwrap_or(start + 1.0);
    if !(start.is_finite() && stop.is_finite() && stop >= start) {
        return Err(ImportError::Usage(format!(
            "start time {start} and stop time {stop}: expected finite times, stop >= start"
        )));
    }
    let h = o.step.or(md.default.step).unwrap_or((stop - start) / 500.0);
    if !(h.is_finite() && h > 0.0) {
        return Err(ImportError::Usage(format!(
            "step {h}: expected a finite step > 0"
        )));
    }
    if let Some(t) = o.tolerance
        && !(t.is_finite() && t > 0.0)
    {
        return Err(ImportError::Usage(format!(
            "tolerance {t}: expected a finite relative tolerance > 0"
        )));
    }
    let recorded: Vec<&Variable> = match &o.outputs {
        Some(names) => names
            .iter()
            .map(|n| {
                md.variable(n).ok_or_else(|| {
                    ImportError::Usage(format!(
                        "--outputs: {} has no variable '{n}'",
                        md.model_name
                    ))
                })
            })
            .collect::<Result<_, _>>()?,
        None => md
            .variables
            .iter()
            .filter(|v| v.causality == "output")
            .collect(),
    };
    let mut starts = Vec::new();
    for (name, text) in &o.start_values {
        let v = md.variable(name).ok_or_else(|| {
            ImportError::Usage(format!("--set: {} has no variable '{name}'", md.model_name))
        })?;
        starts.push((v, parse_start(md, v, text)?));
    }
    let inputs = o.input.as_ref().map(|t| Inputs::new(md, t)).transpose()?;

    let interface = match o.interface {
        Some(i) => i,
        None if md.cs.is_some() => Interface::CoSimulation,
        None => Interface::ModelExchange,
    };
    if interface == Interface::ModelExchange {
        let run = MeRun {
            start,
            stop,
            h,
            recorded: &recorded,
            starts: &starts,
            inputs: inputs.as_ref(),
        };
        return simulate_me(fmu, o, &run);
    }
    let variable_step = md.co_simulation()?.variable_step;
    let mut inst = fmu.instantiate(&md.model_name, false, false)?;
    inst.setup_experiment_with(start, Some(stop), o.tolerance)?;
    enter_initialization(&mut inst, &starts, inputs.as_ref(), start)?;
    inst.exit_initialization_mode()?;

    let mut names = vec!["time".to_string()];
    names.extend(recorded.iter().map(|v| v.name.clone()));
    let mut results = Results {
        names,
        rows: vec![record_row(&mut inst, &recorded, start)?],
    };
    let outcome = match cs_steps(
        &mut inst,
        o,
        &recorded,
        inputs.as_ref(),
        (start, stop, h),
        variable_step,
        &mut results.rows,
    ) {
        Ok(o) => o,
        Err(e) => Outcome::Failed(e),
    };
    Ok((results, outcome))
}

/// The Co-Simulation steps from the start to the stop time (or to where the FMU ends them).
fn cs_steps(
    inst: &mut Instance,
    o: &Options,
    recorded: &[&Variable],
    inputs: Option<&Inputs>,
    (start, stop, h): (f64, f64, f64),
    variable_step: bool,
    rows: &mut Vec<Vec<f64>>,
) -> Result<Outcome, ImportError> {
    let mut time = start;
    let mut n: u64 = 0;
    let mut progress = super::progress::Progress::new(o.progress, start, stop);
    while !(time > stop || isclose(time, stop)) {
        let regular = start + (n + 1) as f64 * h;
        let mut next = regular;
        if let Some(i) = inputs {
            let ev = i.next_event(time);
            if variable_step && next > ev && !isclose(next, ev) {
                next = ev;
            }
        }
        if next > stop && !isclose(next, stop) {
            if variable_step {
                next = stop;
            } else {
                break;
            }
        }
        if let Some(i) = inputs {
            i.apply(inst, time)?;
        }
        if let Some(last) = inst.do_step_or_end(time, next - time)? {
            progress.done();
            // The FMU's values where it stopped, if that is past the last row.
            if last > time && !isclose(last, time) {
                rows.push(record_row(inst, recorded, last.min(next))?);
            }
            // FMI 2 allows only fmi2Terminate after this (and reading values, done above).
            inst.terminate()?;
            return Ok(Outcome::Ended(format!(
                "{} ended the simulation at t = {} s (in the step from {time} s): its result \
                 ends there",
                inst.name,
                last.min(next)
            )));
        }
        time = next;
        rows.push(record_row(inst, recorded, time)?);
        if isclose(time, regular) {
            n += 1;
        }
        progress.at(time);
    }
    progress.done();
    inst.terminate()?;
    Ok(Outcome::Completed)
}

/// What a Model Exchange run shares with the Co-Simulation one: the times, the recorded
/// variables, the start values and the inputs.
struct MeRun<'a> {
    start: f64,
    stop: f64,
    h: f64,
    recorded: &'a [&'a Variable],
    starts: &'a [(&'a Variable, Start)],
    inputs: Option<&'a Inputs>,
}

/// A Model Exchange run: instantiate and initialise, then the event-aware integration of
/// me_run.rs.
fn simulate_me(fmu: &Fmu, o: &Options, run: &MeRun) -> Result<(Results, Outcome), ImportError> {
    let md = &fmu.md;
    if md.me.is_none() {
        return Err(ImportError::Usage(format!(
            "{} does not offer Model Exchange (no ModelExchange element)",
            md.model_name
        )));
    }
    let (start, stop, h) = (run.start, run.stop, run.h);
    let positive = |what: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(ImportError::Usage(format!(
                "{what} {v}: expected a finite value > 0"
            )))
        }
    };
    let solver = match o.solver {
        SolverKind::Rk4 => {
            let per = match o.solver_step {
                Some(s) => (h / positive("--solver-step", s)?).round().max(1.0),
                None => (h / 1e-3).ceil().max(1.0),
            };
            Solver::Rk4 { step: h / per }
        }
        SolverKind::Dopri45 => {
            let rtol = positive("--tolerance", o.tolerance.unwrap_or(1e-6))?;
            Solver::Dopri45 {
                rtol,
                atol: rtol * 1e-3,
                max_step: positive("--solver-step", o.solver_step.unwrap_or(h))?,
            }
        }
    };
    let event_tolerance = positive("--event-tolerance", o.event_tolerance.unwrap_or(1e-10))?;
    let states = md.states();
    let state_names = states
        .iter()
        .map(|(i, _)| md.variables[*i].name.clone())
        .collect();
    let mut inst = fmu.instantiate_for(Interface::ModelExchange, &md.model_name, false, false)?;
    inst.setup_experiment_with(start, Some(stop), o.tolerance)?;
    enter_initialization(&mut inst, run.starts, run.inputs, start)?;
    inst.exit_initialization_mode()?;
    let settings = super::me_run::MeSettings {
        start,
        stop,
        h,
        solver,
        event_tolerance,
        recorded: run.recorded,
        inputs: run.inputs,
        nx: states.len(),
        nz: md.event_indicators,
        state_names,
        progress: o.progress,
    };
    Ok(super::me_run::run(&mut inst, &settings))
}

/// Write results in the cross-check convention: first column time, quoted variable names.
pub fn write_results(path: &std::path::Path, r: &Results) -> Result<(), ImportError> {
    let quoted: Vec<String> = r.names.iter().map(|n| format!("\"{n}\"")).collect();
    let names: Vec<&str> = quoted.iter().map(|s| s.as_str()).collect();
    crate::io::csv::write_table(path, &names, r.rows.iter().map(|v| v.as_slice()))?;
    Ok(())
}
