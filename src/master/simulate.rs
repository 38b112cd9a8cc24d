//! Running one FMU the way fmpy's simulate_fmu does (same calling sequence, same communication
//! points start + k h, inputs interpolated linearly with repeated times as discontinuities), so
//! the two give the same numbers. A Co-Simulation FMU that ends the simulation early ends the run
//! with its result; a Model Exchange FMU is integrated with its events (me_run.rs), its inputs
//! held over each communication step. A failure after the start keeps the rows recorded so far.

use super::me_run::Solver;
use super::record::{Inputs, isclose};
pub use super::record::{Outcome, Results};
use crate::error::ImportError;
use crate::fmi_schema::{Causality, Initial, Variability};
use crate::import::description::{Kind, ModelDescription, Variable};
use crate::import::instance::{Fmu, Instance, Interface, StepEnd};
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
    /// divides the communication step); for Rosenbrock and Dormand-Prince, the largest step
    /// (default: the communication step).
    pub solver_step: Option<f64>,
    /// Model Exchange: the solver (default Auto: RK4 for invsim's own FMUs, Rosenbrock for
    /// others).
    pub solver: SolverKind,
    /// Relative tolerance of Rosenbrock and Dormand-Prince (default: the FMU's DefaultExperiment
    /// tolerance, else 1e-6), and passed to the FMU's fmi2SetupExperiment where given.
    pub tolerance: Option<f64>,
    /// Model Exchange: the width in time to which a state event is located \[s\] (default
    /// 1e-10 s).
    pub event_tolerance: Option<f64>,
    /// FMI 3 Co-Simulation: instantiate with eventModeUsed (and earlyReturnAllowed where the FMU
    /// might return early), and handle the FMU's events in event mode.
    pub event_mode: bool,
}

/// The Model Exchange solver to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SolverKind {
    /// RK4 for the FMUs invsim exported (on the grid their Co-Simulation steps on, so that both
    /// interfaces give the same numbers), Rosenbrock for every other FMU.
    #[default]
    Auto,
    /// Fixed-step classical Runge-Kutta (4th order): exact for the polynomial motions of most
    /// test models, and the same steps as the crate's own simulation.
    Rk4,
    /// Dormand-Prince 5(4), error-controlled: for models whose accuracy should follow a
    /// tolerance rather than a chosen step.
    Dopri45,
    /// Rodas3, a stiff (L-stable) Rosenbrock method of order 3, error-controlled: stiff and
    /// switching models as well as smooth ones, at the tolerance asked.
    Rosenbrock,
}

impl SolverKind {
    /// The solver that runs `md` (Auto resolved).
    pub fn for_fmu(self, md: &ModelDescription) -> SolverKind {
        match self {
            SolverKind::Auto if md.is_invsim() => SolverKind::Rk4,
            SolverKind::Auto => SolverKind::Rosenbrock,
            k => k,
        }
    }
}

/// A typed start value: a [`Value`](super::coupling::Value) of the variable's type.
pub use super::coupling::Value as Start;

/// Parse a start value for `v`.
pub fn parse_start(md: &ModelDescription, v: &Variable, text: &str) -> Result<Start, ImportError> {
    let err = |m: String| ImportError::Usage(m);
    Ok(match &v.kind {
        Kind::Real => Start::Real(md.parse_real(v, text).map_err(err)?),
        Kind::Integer => Start::Integer(integer_in_range(md, v, text)?),
        Kind::Binary => Start::Binary(parse_hex(text).ok_or_else(|| {
            err(format!(
                "{} = '{text}': expected bytes in hexadecimal (two digits each, e.g. 0a1bff)",
                v.name
            ))
        })?),
        Kind::Enumeration(t) => {
            let items = md
                .enums
                .iter()
                .find(|e| &e.name == t)
                .map(|e| e.items.clone())
                .unwrap_or_default();
            let listed = || {
                items
                    .iter()
                    .map(|i| format!("{} ({})", i.0, i.1))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            // An item's name, or its value.
            let k = items
                .iter()
                .find(|(n, _)| n == text.trim())
                .map(|i| i64::from(i.1))
                .or_else(|| text.trim().parse::<i64>().ok())
                .ok_or_else(|| {
                    err(format!(
                        "{} = '{text}': expected one of {}",
                        v.name,
                        listed()
                    ))
                })?;
            if !items.is_empty() && !items.iter().any(|i| i64::from(i.1) == k) {
                return Err(err(format!(
                    "{} = '{text}': no item of {t} has the value {k}; its items: {}",
                    v.name,
                    listed()
                )));
            }
            Start::Integer(k)
        }
        Kind::Boolean => Start::Boolean(match crate::fmi_schema::xs_boolean(text) {
            Some(b) => b,
            None => {
                return Err(err(format!(
                    "{} = '{text}': expected true or false",
                    v.name
                )));
            }
        }),
        Kind::String => Start::String(text.to_string()),
    })
}

/// An integer for `v` within the range of its type (FMI 2's Integer: 32 bits; FMI 3's by its
/// type element, an Enumeration's Int64).
fn integer_in_range(md: &ModelDescription, v: &Variable, text: &str) -> Result<i64, ImportError> {
    let t = text.trim();
    let (ty, lo, hi): (&str, i128, i128) = match md.fmi3_types.get(&v.vr).map(String::as_str) {
        None => ("an FMI 2 Integer", i32::MIN.into(), i32::MAX.into()),
        Some("Int8") => ("its FMI 3 type Int8", i8::MIN.into(), i8::MAX.into()),
        Some("UInt8") => ("its FMI 3 type UInt8", 0, u8::MAX.into()),
        Some("Int16") => ("its FMI 3 type Int16", i16::MIN.into(), i16::MAX.into()),
        Some("UInt16") => ("its FMI 3 type UInt16", 0, u16::MAX.into()),
        Some("Int32") => ("its FMI 3 type Int32", i32::MIN.into(), i32::MAX.into()),
        Some("UInt32") => ("its FMI 3 type UInt32", 0, u32::MAX.into()),
        Some("UInt64") => ("its FMI 3 type UInt64", 0, u64::MAX.into()),
        Some(_) => ("its FMI 3 type Int64", i64::MIN.into(), i64::MAX.into()),
    };
    let k: i128 = t
        .parse()
        .map_err(|_| ImportError::Usage(format!("{} = '{text}': expected an integer", v.name)))?;
    if k < lo || k > hi {
        return Err(ImportError::Usage(format!(
            "{} = '{text}': out of the range of {ty} ({lo} to {hi})",
            v.name
        )));
    }
    i64::try_from(k).map_err(|_| {
        ImportError::Usage(format!(
            "{} = '{text}': beyond the range this importer sets ({} to {})",
            v.name,
            i64::MIN,
            i64::MAX
        ))
    })
}

/// Refuse a start value for a variable the FMU calculates (no start value) or for the
/// independent variable.
fn settable(v: &Variable, text: &str) -> Result<(), ImportError> {
    let calculated = v.start.is_none()
        && matches!(
            v.causality,
            Causality::Output | Causality::Local | Causality::CalculatedParameter
        );
    if calculated || v.causality == Causality::Independent {
        let what = match v.causality {
            Causality::Independent => "the independent variable, which the master advances",
            Causality::Output => "an output with no start value, which the FMU calculates",
            Causality::Local => "a local variable with no start value, which the FMU calculates",
            _ => "a calculated parameter, which the FMU calculates",
        };
        return Err(ImportError::Usage(format!(
            "{} = '{text}': {what}; --set gives parameters, inputs and variables with a start value",
            v.name
        )));
    }
    Ok(())
}

/// The start values `NAME=text` gives: one variable's, or each element's of an FMI 3 array
/// (`text` its values in row-major order, separated by spaces or commas); `None` when the
/// description has nothing of that name. A structural parameter (an FMI 3 array size) may only
/// be given its start value, and is then not written: this importer keeps the sizes the
/// description starts with.
pub fn starts_named<'a>(
    md: &'a ModelDescription,
    name: &str,
    text: &str,
) -> Result<Option<Vec<(&'a Variable, Start)>>, ImportError> {
    if let Some(v) = md.variable(name) {
        settable(v, text)?;
        let value = parse_start(md, v, text)?;
        if let Some(arrays) = md.fmi3_structural.get(&v.vr) {
            let start = v
                .start
                .as_deref()
                .map(|s| parse_start(md, v, s))
                .transpose()?;
            if start.as_ref() != Some(&value) {
                return Err(ImportError::Usage(format!(
                    "{} = '{text}': a structural parameter{}; this importer keeps the sizes its description starts with ({} = {})",
                    v.name,
                    if arrays.is_empty() {
                        String::new()
                    } else {
                        format!(" (the size of {})", arrays.join(", "))
                    },
                    v.name,
                    v.start.as_deref().unwrap_or("no start value")
                )));
            }
            return Ok(Some(Vec::new()));
        }
        return Ok(Some(vec![(v, value)]));
    }
    let Some(a) = md.fmi3_arrays.get(name) else {
        return Ok(None);
    };
    let values: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .collect();
    if values.len() != a.elements.len() {
        return Err(ImportError::Usage(format!(
            "{} '{name}' {:?} = '{text}': {} values, expected {} (one per element in row-major order, separated by spaces or commas)",
            a.ty,
            a.shape,
            values.len(),
            a.elements.len()
        )));
    }
    a.elements
        .iter()
        .zip(values)
        .map(|(e, t)| {
            let v = md.variable(e).ok_or_else(|| {
                ImportError::Description(format!("{} '{name}': element {e} missing", a.ty))
            })?;
            settable(v, t)?;
            Ok((v, parse_start(md, v, t)?))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// Bytes from hexadecimal text (an optional 0x, two digits per byte, as FMI 3's start values
/// of Binary variables are written).
pub fn parse_hex(text: &str) -> Option<Vec<u8>> {
    let t = text.trim();
    let t = t.strip_prefix("0x").unwrap_or(t);
    if !t.len().is_multiple_of(2) || !t.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    (0..t.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&t[i..i + 2], 16).ok())
        .collect()
}

/// Set one start value on an instance (as a connection sets an input).
pub use super::coupling::set as apply_start;

/// Whether fmpy would set `v` before fmi2EnterInitializationMode.
pub fn settable_in_instantiated(v: &Variable) -> bool {
    v.variability != Variability::Constant
        && (v.causality == Causality::Input
            || matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx))
            || (v.initial.is_none() && v.causality == Causality::Parameter))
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
            .filter(|v| v.causality == Causality::Output)
            .collect(),
    };
    let mut starts = Vec::new();
    for (name, text) in &o.start_values {
        starts.extend(starts_named(md, name, text)?.ok_or_else(|| {
            ImportError::Usage(format!("--set: {} has no variable '{name}'", md.model_name))
        })?);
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
    let mut inst = if o.event_mode {
        fmu.instantiate_event_mode(&md.model_name, true)?
    } else {
        fmu.instantiate(&md.model_name, false, false)?
    };
    inst.setup_experiment_with(start, Some(stop), o.tolerance)?;
    enter_initialization(&mut inst, &starts, inputs.as_ref(), start)?;
    inst.exit_initialization_mode()?;
    // With event mode, the FMU leaves initialisation in event mode.
    if o.event_mode
        && let Some(note) = settle_events(&mut inst, start)?
    {
        let mut results = Results::new(&recorded);
        results.record(&mut inst, &recorded, start)?;
        inst.terminate()?;
        return Ok((results, Outcome::Ended(note)));
    }

    let mut results = Results::new(&recorded);
    results.record(&mut inst, &recorded, start)?;
    let outcome = match cs_steps(
        &mut inst,
        o,
        &recorded,
        inputs.as_ref(),
        (start, stop, h),
        variable_step,
        &mut results,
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
    results: &mut Results,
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
        let step = if o.event_mode {
            inst.do_step_events(time, next - time)?
        } else {
            StepEnd {
                ended: inst.do_step_or_end(time, next - time)?,
                ..StepEnd::default()
            }
        };
        if let Some(last) = step.ended {
            progress.done();
            // The FMU's values where it stopped, if that is past the last row.
            if last > time && !isclose(last, time) {
                results.record(inst, recorded, last.min(next))?;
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
        // Where the FMU returned early (at an event), the next step starts there.
        time = step
            .early
            .filter(|&t| t > time && t < next && !isclose(t, next))
            .unwrap_or(next);
        results.record(inst, recorded, time)?;
        if step.event {
            // The event in event mode, with a row after it at the same time (as fmusim
            // --event-mode-used records it).
            let ended = handle_event(inst, time)?;
            results.record(inst, recorded, time)?;
            if let Some(note) = ended {
                progress.done();
                inst.terminate()?;
                return Ok(Outcome::Ended(note));
            }
        }
        if isclose(time, regular) {
            n += 1;
        }
        progress.at(time);
    }
    progress.done();
    inst.terminate()?;
    Ok(Outcome::Completed)
}

/// An event of a Co-Simulation instance in event mode: enter it, settle the discrete states,
/// back to step mode; `Some(note)` when the FMU asked to terminate the simulation.
pub(crate) fn handle_event(inst: &mut Instance, time: f64) -> Result<Option<String>, ImportError> {
    inst.enter_event_mode()?;
    settle_events(inst, time)
}

/// In event mode: the discrete-state update until it settles, then step mode.
pub(crate) fn settle_events(inst: &mut Instance, time: f64) -> Result<Option<String>, ImportError> {
    let info = inst.event_iteration(super::me_run::MAX_EVENT_ROUNDS)?;
    if info.terminate_simulation != 0 {
        return Ok(Some(format!(
            "{} asked to terminate the simulation at t = {time} s (an event)",
            inst.name
        )));
    }
    inst.enter_step_mode()?;
    Ok(None)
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
    // The tolerance asked, else the FMU's DefaultExperiment's, else 1e-6.
    let rtol = o.tolerance.or(md.default.tolerance).unwrap_or(1e-6);
    let solver = match o.solver.for_fmu(md) {
        SolverKind::Auto | SolverKind::Rk4 => {
            let step = match o.solver_step {
                Some(s) => h / (h / positive("--solver-step", s)?).round().max(1.0),
                None => super::me_run::default_rk4_step(h),
            };
            Solver::Rk4 { step }
        }
        kind @ (SolverKind::Dopri45 | SolverKind::Rosenbrock) => {
            let rtol = positive("--tolerance", rtol)?;
            let (atol, max_step) = (
                rtol * 1e-3,
                positive("--solver-step", o.solver_step.unwrap_or(h))?,
            );
            if kind == SolverKind::Dopri45 {
                Solver::Dopri45 {
                    rtol,
                    atol,
                    max_step,
                }
            } else {
                Solver::Rosenbrock {
                    rtol,
                    atol,
                    max_step,
                }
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

/// [`write_results`] as a MAT v4 file (Modelica tools' layout: names, descriptions with units,
/// data): every numeric column; String and Binary columns have no place in it and are left out.
fn write_results_mat(path: &std::path::Path, r: &Results) -> Result<(), ImportError> {
    use crate::io::mat::{Column, write_mat};
    let columns: Vec<Column> = r
        .names
        .iter()
        .enumerate()
        .filter(|(j, _)| !r.texts.contains_key(j))
        .map(|(j, name)| Column {
            name,
            description: r.descriptions.get(j).map_or("", |s| s.as_str()),
            unit: r.units.get(j).map_or("", |s| s.as_str()),
            values: r.rows.iter().map(|row| row[j]).collect(),
        })
        .collect();
    write_mat(path, &columns).map_err(|e| ImportError::Usage(format!("{}: {e}", path.display())))
}

/// Write results in the cross-check convention: first column time, quoted variable names.
pub fn write_results(path: &std::path::Path, r: &Results) -> Result<(), ImportError> {
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("mat"))
    {
        return write_results_mat(path, r);
    }
    let quoted: Vec<String> = r.names.iter().map(|n| format!("\"{n}\"")).collect();
    let names: Vec<&str> = quoted.iter().map(|s| s.as_str()).collect();
    // String and Binary cells quoted (a quote in a string doubled), so that a CSV reader keeps
    // a Binary's hexadecimal as text.
    let texts: std::collections::BTreeMap<usize, Vec<String>> = r
        .texts
        .iter()
        .map(|(&j, cells)| {
            let quoted = cells
                .iter()
                .map(|c| format!("\"{}\"", c.replace('"', "\"\"")))
                .collect();
            (j, quoted)
        })
        .collect();
    crate::io::csv::write_table_text(path, &names, r.rows.iter().map(|v| v.as_slice()), &texts)?;
    Ok(())
}
