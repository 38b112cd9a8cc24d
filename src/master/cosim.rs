//! A fixed-step co-simulation master for a system of connected FMUs.
//!
//! At each communication point the master exchanges values, then steps every FMU over the same
//! interval. By default the exchange follows the direct-feedthrough graph (see [`super::graph`]):
//! outputs are read and passed on in topological order, so an output that depends directly on an
//! input (an inverse model's actuator on its reference input) is read after that input has
//! received this communication point's value. A cycle of such dependencies (an algebraic loop) is
//! refused before the run, naming it. With `jacobi`, or on a connection declared `delay`, the
//! input takes the value its source had before any input of this point was set (the classic
//! Jacobi scheme: a delay of one step on every connection). Where the source provides output
//! derivatives and the target interpolates inputs, derivatives are passed on (first-order hold),
//! cut so that they do not carry an input past the declared bounds within the step.
//! Unconnected inputs keep their start values; errors name the component and variable. A
//! component whose FMU offers only Model Exchange, or that the system runs as Model Exchange,
//! is integrated by the master between the communication points (RK4 at the default step of
//! `invsim simulate`, at most 1 ms, its state and time events located and iterated as there).

use super::coupling::{Convert, End, Link, Value, get, set};
use super::graph::Graph;
use super::me_run::{Integrator, MeSettings, Reached, start_integration};
use super::progress::Progress;
use super::simulate::{
    Results, apply_start, handle_event, settable_in_instantiated, settle_events, starts_named,
};
use super::system::System;
use crate::error::ImportError;
use crate::fmi_schema::Causality;
use crate::import::description::Kind;
use crate::import::instance::{Fmu, Instance, Interface};
use std::collections::BTreeMap;

/// Settings of a co-simulation run (unset: the system's, then 0 / the first FMU's stop / 0.1).
#[derive(Clone, Debug, Default)]
pub struct CosimOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    /// Hold every input over each step (no output derivatives passed on).
    pub hold_only: bool,
    /// Exchange all values at once (each input gets its source's value from before the
    /// exchange): the Jacobi scheme, which also runs systems with algebraic loops.
    pub jacobi: bool,
    /// Where a source gives no output derivatives but the target interpolates inputs, pass on
    /// the slope between the last two communication points.
    pub extrapolate: bool,
    /// component.variable names to record (default: every Real output of every component).
    pub outputs: Option<Vec<String>>,
    /// Draw a progress bar on stderr.
    pub progress: bool,
    /// Between FMI 3 FMUs that provide intermediate update, relay connected intermediate
    /// outputs into intermediate inputs at every intermediate point inside each step (the
    /// source must come first in the system's component order).
    pub intermediate: bool,
    /// FMI 3: run the components that have an event mode (hasEventMode) with eventModeUsed,
    /// their events handled by the master in event mode at the communication point where a
    /// step ends (no early return: every component reaches each point).
    pub event_mode: bool,
    /// Run every component in a process of its own (`--isolate`).
    pub isolation: Option<crate::import::Isolation>,
}

/// One action of an exchange.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    /// Read output node `k` (value and, if needed, derivative) before any input is set: the
    /// value delayed connections pass on.
    Snapshot(usize),
    /// Read output node `k` now.
    Read(usize),
    /// Set the input of link `l`.
    Write(usize),
}

/// The exchange plan: connected outputs, links and the order of reads and writes.
struct Plan {
    /// (component, variable index) of each connected output.
    outputs: Vec<(usize, usize)>,
    /// Whether any link from output `k` passes its derivative on.
    wants_derivative: Vec<bool>,
    links: Vec<Link>,
    /// Output node of each link.
    source: Vec<usize>,
    delayed: Vec<bool>,
    ops: Vec<Op>,
}

/// How the master runs a component.
#[derive(Clone, Copy, PartialEq)]
enum Mode {
    /// Co-Simulation, stepped.
    Stepped,
    /// Co-Simulation relaying its intermediate values (`--intermediate`).
    Relaying,
    /// Co-Simulation with its events left to the master's event mode (`--event-mode`).
    Evented,
    /// Model Exchange, integrated by the master.
    Integrated,
}

fn mode(f: &Fmu, o: &CosimOptions) -> Mode {
    match &f.md.cs {
        None => Mode::Integrated,
        Some(_) if o.intermediate && !f.md.fmi3_intermediate.is_empty() => Mode::Relaying,
        Some(c) if o.event_mode && c.event_mode => Mode::Evented,
        Some(_) => Mode::Stepped,
    }
}

/// Run `system`; returns the recorded results and the master's log lines.
pub fn cosim(system: &System, o: &CosimOptions) -> Result<(Results, Vec<String>), ImportError> {
    let run = cosim_run(system, o)?;
    match run.failure {
        None => Ok((run.results, run.log)),
        Some(e) => Err(e),
    }
}

/// A system's run: what was recorded, the master's log, and the error that stopped it early
/// (with the rows up to the last communication point every component completed).
pub struct CosimRun {
    pub results: Results,
    pub log: Vec<String>,
    pub failure: Option<ImportError>,
}

/// Run `system`: an error before the first step is an `Err`; one during the stepping ends the
/// run with its rows so far (`failure`).
pub fn cosim_run(system: &System, o: &CosimOptions) -> Result<CosimRun, ImportError> {
    let mut log = Vec::new();
    let fmus = open_components(system, o)?;
    let plan = plan(system, &fmus, o, &mut log)?;
    let (start, stop, h) = time_span(system, &fmus, o)?;
    let recorded = recorded(system, &fmus, o)?;
    let mut insts = instantiate_components(system, &fmus, o, start, stop)?;
    let relays = if o.intermediate {
        relay_routes(system, &fmus, &plan, &mut insts, &mut log)?
    } else {
        Vec::new()
    };
    // The initial exchange in initialisation mode (no derivatives), then leave it.
    let mut memory = vec![None; plan.links.len()];
    exchange(&mut insts, &fmus, &plan, &mut memory, start, None)?;
    for i in insts.iter_mut() {
        i.exit_initialization_mode()?;
    }
    let mut integrations = start_components(system, &fmus, o, &mut insts, start, stop, h)?;
    let mut names = vec!["time".to_string()];
    names.extend(recorded.iter().map(|r| r.2.clone()));
    let sample = |insts: &mut Vec<Instance>, t: f64| sample(insts, &fmus, &recorded, t);
    let mut rows = vec![sample(&mut insts, start)?];
    let mut stepping = || -> Result<(), ImportError> {
        let mut progress = Progress::new(o.progress, start, stop);
        let mut k: u64 = 0;
        let mut t = start;
        while t < stop && (stop - t) > 1e-9 * stop.abs().max(1.0) {
            let next = (start + (k + 1) as f64 * h).min(stop);
            if k > 0 {
                exchange(&mut insts, &fmus, &plan, &mut memory, t, Some(next - t))?;
                // The outputs at t after this point's inputs: the row of t.
                let last = rows.len() - 1;
                rows[last] = sample(&mut insts, t)?;
            } else if plan.links.iter().any(|l| l.derivative) {
                // The initial exchange set values only; now the derivatives for the first step.
                exchange(&mut insts, &fmus, &plan, &mut memory, t, Some(next - t))?;
            }
            for (_, _, q) in &relays {
                if let Ok(mut q) = q.lock() {
                    q.clear();
                }
            }
            let ended = step_components(system, &fmus, o, &mut insts, &mut integrations, t, next)?;
            if let Some((who, reached)) = ended {
                // A component that ended takes no more inputs: stop here. Where it completed the
                // step, every component reached its end, and the row there is kept.
                let whole = (next - reached).abs() <= 1e-9 * next.abs().max(1.0);
                if whole {
                    rows.push(sample(&mut insts, next)?);
                }
                let note = format!(
                    "{who} ended the simulation at t = {reached} s (in the step from {t} s): the \
                     system's result ends at t = {} s, the last point every component reached",
                    if whole { next } else { t }
                );
                progress.done();
                log.push(note);
                return Ok(());
            }
            for (from, to, q) in &relays {
                let left = q.lock().map(|q| q.len()).unwrap_or(0);
                if left > 0 || insts[*to].relay_out_of_step() {
                    return Err(ImportError::Usage(format!(
                        "--intermediate: the relay {} -> {} went out of step in the step from t = \
                         {t} s ({left} values left over): their intermediate points differ (other \
                         internal steps); run without --intermediate",
                        system.components[*from].name, system.components[*to].name
                    )));
                }
            }
            k += 1;
            t = next;
            rows.push(sample(&mut insts, t)?);
            progress.at(t);
        }
        progress.done();
        // The last point's inputs, so that its row shows the outputs they give.
        if k > 0 {
            exchange(&mut insts, &fmus, &plan, &mut memory, t, None)?;
            let last = rows.len() - 1;
            rows[last] = sample(&mut insts, t)?;
        }
        Ok(())
    };
    let outcome = stepping();
    let results = Results {
        names,
        rows,
        ..Results::default()
    };
    match outcome {
        Ok(()) => {
            for i in insts.iter_mut() {
                i.terminate()?;
            }
            Ok(CosimRun {
                results,
                log,
                failure: None,
            })
        }
        Err(e) => {
            for i in insts.iter_mut() {
                let _ = i.terminate();
            }
            Ok(CosimRun {
                results,
                log,
                failure: Some(e),
            })
        }
    }
}

/// The recorded variables' values at `t`, after the time.
fn sample(
    insts: &mut [Instance],
    fmus: &[Fmu],
    recorded: &[(usize, usize, String)],
    t: f64,
) -> Result<Vec<f64>, ImportError> {
    let mut row = vec![t];
    for (ci, vi, _) in recorded {
        row.push(match get(&mut insts[*ci], &fmus[*ci].md.variables[*vi])? {
            Value::Real(x) => x,
            Value::Integer(k) => k as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
            Value::String(_) | Value::Binary(_) => f64::NAN,
        });
    }
    Ok(row)
}

/// Each component's FMU opened (in a process of its own with `--isolate`), in the interface the
/// system asks of it (one run as Model
/// Exchange has its Co-Simulation capabilities set aside).
fn open_components(system: &System, o: &CosimOptions) -> Result<Vec<Fmu>, ImportError> {
    let mut fmus: Vec<Fmu> = system
        .components
        .iter()
        .map(|c| {
            match &o.isolation {
                Some(iso) => Fmu::open_isolated(&c.source, iso.clone()),
                None => Fmu::open(&c.source),
            }
            .map_err(|e| ImportError::Usage(format!("component '{}': {e}", c.name)))
        })
        .collect::<Result<_, _>>()?;
    for (c, f) in system.components.iter().zip(fmus.iter_mut()) {
        let offered = |i: Interface| match i {
            Interface::CoSimulation => f.md.cs.is_some(),
            Interface::ModelExchange => f.md.me.is_some(),
        };
        match c.interface {
            Some(i) if !offered(i) => {
                return Err(ImportError::Usage(format!(
                    "component '{}': its FMU {} does not offer {}",
                    c.name,
                    f.md.model_name,
                    match i {
                        Interface::CoSimulation => "Co-Simulation",
                        Interface::ModelExchange => "Model Exchange",
                    }
                )));
            }
            Some(Interface::ModelExchange) => f.md.cs = None,
            _ => {}
        }
    }
    Ok(fmus)
}

/// The run's start, stop and communication step: the options', else the system's, else the
/// first FMU's stop (else 1 s on) and 0.1 s.
fn time_span(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
) -> Result<(f64, f64, f64), ImportError> {
    let start = o.start.or(system.start).unwrap_or(0.0);
    let stop = o
        .stop
        .or(system.stop)
        .or(fmus.first().and_then(|f| f.md.default.stop))
        .unwrap_or(start + 1.0);
    let h = o.step.or(system.step).unwrap_or(0.1);
    if !(h.is_finite() && h > 0.0 && start.is_finite() && stop.is_finite() && stop >= start) {
        return Err(ImportError::Usage(format!(
            "step {h}, start {start}, stop {stop}: expected a step > 0 and stop >= start"
        )));
    }
    Ok((start, stop, h))
}

/// Each component instantiated in its mode, its experiment set up and its parameters applied
/// (each where it may be set: before or in initialisation mode), left in initialisation mode.
fn instantiate_components(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
    start: f64,
    stop: f64,
) -> Result<Vec<Instance>, ImportError> {
    let mut insts = Vec::new();
    for (c, f) in system.components.iter().zip(fmus) {
        let mut i = match mode(f, o) {
            Mode::Relaying => f.instantiate_relaying(&c.name)?,
            Mode::Evented => f.instantiate_event_mode(&c.name, false)?,
            Mode::Integrated => {
                f.instantiate_for(Interface::ModelExchange, &c.name, false, false)?
            }
            Mode::Stepped => f.instantiate(&c.name, false, false)?,
        };
        i.setup_experiment(start, Some(stop))?;
        let mut late = Vec::new();
        for (p, text) in &c.parameters {
            let values = starts_named(&f.md, p, text)
                .map_err(|e| ImportError::Usage(format!("component '{}': {e}", c.name)))?
                .ok_or_else(|| {
                    ImportError::Usage(format!("component '{}' has no parameter '{p}'", c.name))
                })?;
            for (v, value) in values {
                if settable_in_instantiated(v) {
                    apply_start(&mut i, v, &value)?;
                } else {
                    late.push((v, value));
                }
            }
        }
        i.enter_initialization_mode()?;
        for (v, value) in &late {
            apply_start(&mut i, v, value)?;
        }
        insts.push(i);
    }
    Ok(insts)
}

/// After initialisation: components in event mode settle their events and enter step mode;
/// Model Exchange components start their integrations (None for the others).
fn start_components(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
    insts: &mut [Instance],
    start: f64,
    stop: f64,
    h: f64,
) -> Result<Vec<Option<Integrator>>, ImportError> {
    let named = |c: &super::system::ComponentSpec, note: String| {
        ImportError::Usage(format!("component '{}': {note}", c.name))
    };
    let mut integrations = Vec::new();
    for ((c, f), i) in system.components.iter().zip(fmus).zip(insts.iter_mut()) {
        if mode(f, o) == Mode::Evented
            && let Some(note) = settle_events(i, start)?
        {
            return Err(named(c, note));
        }
        integrations.push(if mode(f, o) == Mode::Integrated {
            let s = MeSettings::for_component(&f.md, start, stop, h);
            Some(start_integration(i, &s)?.map_err(|note| named(c, note))?)
        } else {
            None
        });
    }
    Ok(integrations)
}

/// Every component over one communication step from `t` to `next`: which one ended the
/// simulation first, and where (the earliest end), if any did.
fn step_components(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
    insts: &mut [Instance],
    integrations: &mut [Option<Integrator>],
    t: f64,
    next: f64,
) -> Result<Option<(String, f64)>, ImportError> {
    let mut ended: Option<(String, f64)> = None;
    for (ci, i) in insts.iter_mut().enumerate() {
        let end = match &mut integrations[ci] {
            None if mode(&fmus[ci], o) == Mode::Evented => {
                let s = i.do_step_events(t, next - t)?;
                match s.ended {
                    Some(last) => Some(last),
                    // Its events at the point the step reached, in event mode.
                    None if s.event => handle_event(i, next)?.map(|_| next),
                    None => None,
                }
            }
            None => i.do_step_or_end(t, next - t)?,
            Some(integ) => match integ.advance(i, next, &mut |_, _| Ok(()))? {
                Reached::Terminated(_) => Some(integ.t),
                Reached::End { .. } => None,
            },
        };
        if let Some(last) = end {
            let reached = ended.as_ref().map_or(next, |e| e.1).min(last);
            ended = Some((system.components[ci].name.clone(), reached));
        }
    }
    Ok(ended)
}

/// The relays of `--intermediate`: per (source, target) pair of relaying components, the Real
/// connections whose ends are both intermediate variables, in the same unit, source first.
#[allow(clippy::type_complexity)]
fn relay_routes(
    system: &System,
    fmus: &[Fmu],
    plan: &Plan,
    insts: &mut [Instance],
    log: &mut Vec<String>,
) -> Result<Vec<(usize, usize, crate::import::instance::RelayQueue)>, ImportError> {
    let mut pairs: BTreeMap<(usize, usize), (Vec<u32>, Vec<u32>)> = BTreeMap::new();
    for l in &plan.links {
        let ((ci, vi), (cj, vj)) = (l.from, l.to);
        let (a, b) = (&fmus[ci].md, &fmus[cj].md);
        let (va, vb) = (&a.variables[vi], &b.variables[vj]);
        let eligible = ci < cj
            && va.kind == Kind::Real
            && vb.kind == Kind::Real
            && matches!(l.convert, super::coupling::Convert::None)
            && a.fmi3_intermediate.contains(&va.vr)
            && b.fmi3_intermediate.contains(&vb.vr);
        if eligible {
            let e = pairs.entry((ci, cj)).or_default();
            e.0.push(va.vr);
            e.1.push(vb.vr);
        }
    }
    let mut out = Vec::new();
    for ((ci, cj), (from, to)) in pairs {
        let q: crate::import::instance::RelayQueue = Default::default();
        log.push(format!(
            "intermediate update: {} -> {}: {} values relayed at every intermediate point",
            system.components[ci].name,
            system.components[cj].name,
            from.len()
        ));
        insts[ci].relay_outputs(from, q.clone())?;
        insts[cj].relay_inputs(to, q.clone())?;
        out.push((ci, cj, q));
    }
    if out.is_empty() {
        log.push(
            "intermediate update: no connection between intermediate variables of FMI 3 FMUs \
             that provide it (source before target): nothing relayed"
                .into(),
        );
    }
    Ok(out)
}

/// Check every connection, build the feedthrough graph and the exchange order.
fn plan(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
    log: &mut Vec<String>,
) -> Result<Plan, ImportError> {
    let mut graph = Graph::default();
    // Graph node -> what the exchange does there.
    let mut node_op: Vec<Op> = Vec::new();
    let mut output_of: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut outputs: Vec<(usize, usize)> = Vec::new();
    let mut output_node: Vec<usize> = Vec::new();
    let mut input_node: Vec<usize> = Vec::new();
    let mut links: Vec<Link> = Vec::new();
    let mut source = Vec::new();
    let mut delayed = Vec::new();
    let mut fed: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    for c in &system.connections {
        let (from, to) = (end_of(system, fmus, &c.from)?, end_of(system, fmus, &c.to)?);
        let end = |(ci, vi): (usize, usize)| End {
            component: &system.components[ci].name,
            md: &fmus[ci].md,
            var: &fmus[ci].md.variables[vi],
        };
        let link = Link::new(&end(from), &end(to), from, to, !o.hold_only, o.extrapolate)?;
        if let Some(&other) = fed.get(&to) {
            return Err(ImportError::Usage(format!(
                "{}.{} is connected twice: {} and {}",
                c.to.0, c.to.1, links[other].name, link.name
            )));
        }
        fed.insert(to, links.len());
        log.extend(link_notes(&link, end(from).var, end(to).var));
        let j = match output_of.get(&from) {
            Some(&j) => j,
            None => {
                let j = outputs.len();
                outputs.push(from);
                output_of.insert(from, j);
                output_node.push(graph.add_node(format!("{}.{}", c.from.0, c.from.1)));
                node_op.push(Op::Read(j));
                j
            }
        };
        let i = graph.add_node(format!("{}.{}", c.to.0, c.to.1));
        node_op.push(Op::Write(links.len()));
        input_node.push(i);
        let delay = o.jacobi || c.delay;
        if !delay {
            graph.add_edge(output_node[j], i);
        }
        source.push(j);
        delayed.push(delay);
        links.push(link);
    }
    // Inside each component: an input feeds the outputs that depend on it directly.
    let mut feeds_through = vec![false; outputs.len()];
    for (j, &(ci, vo)) in outputs.iter().enumerate() {
        for dep in fmus[ci].md.feedthrough(vo) {
            if let Some(&l) = fed.get(&(ci, dep)) {
                graph.add_edge(input_node[l], output_node[j]);
                feeds_through[j] = true;
            }
        }
    }
    let order = graph.order().map_err(|cycle| {
        ImportError::Usage(format!(
            "algebraic loop: {}: each output on it depends directly on the input before it \
             (ModelStructure), so no order of exchange gives every input this step's value. \
             Run with --jacobi (every input takes its source's value from the step before), or \
             declare one of its connections a delay (\"delay\": true in a JSON system)",
            graph.describe(&cycle)
        ))
    })?;
    let mut wants_derivative = vec![false; outputs.len()];
    let mut snapshot = vec![false; outputs.len()];
    for ((l, &j), &d) in links.iter().zip(&source).zip(&delayed) {
        wants_derivative[j] |= l.derivative;
        snapshot[j] |= d;
    }
    let mut ops: Vec<Op> = (0..outputs.len())
        .filter(|&j| snapshot[j])
        .map(Op::Snapshot)
        .collect();
    ops.extend(order.iter().map(|&n| node_op[n]));
    let direct = (0..links.len())
        .filter(|&l| !delayed[l] && feeds_through[source[l]])
        .count();
    log.push(if o.jacobi {
        "scheme: Jacobi (every input takes its source's value from before the exchange)".into()
    } else {
        format!(
            "scheme: exchange in direct-feedthrough order ({direct} of {} connections pass on \
             an output that depends directly on an input set before it in the same exchange)",
            links.len()
        )
    });
    Ok(Plan {
        outputs,
        wants_derivative,
        links,
        source,
        delayed,
        ops,
    })
}

/// A connection's end `(component, variable)` as (component index, variable index).
fn end_of(
    system: &System,
    fmus: &[Fmu],
    (component, variable): &(String, String),
) -> Result<(usize, usize), ImportError> {
    let names = || {
        system
            .components
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let ci = system
        .components
        .iter()
        .position(|c| &c.name == component)
        .ok_or_else(|| {
            ImportError::Usage(format!(
                "a connection names an unknown component '{component}' (the system has {})",
                names()
            ))
        })?;
    let vi = fmus[ci].md.index_of(variable).ok_or_else(|| {
        ImportError::Usage(format!(
            "component '{}' has no variable '{variable}'",
            system.components[ci].name
        ))
    })?;
    Ok((ci, vi))
}

/// What the log says of a link: derivatives passed on or estimated, a unit converted.
fn link_notes(
    link: &Link,
    from: &crate::import::description::Variable,
    to: &crate::import::description::Variable,
) -> Vec<String> {
    let mut notes = Vec::new();
    if link.derivative {
        notes.push(format!(
            "{}: output derivatives passed on (first-order hold)",
            link.name
        ));
    }
    if link.estimate {
        notes.push(format!(
            "{}: the source gives no derivatives; the slope over the last step is passed on",
            link.name
        ));
    }
    if let Convert::Linear { factor, offset } = link.convert {
        notes.push(format!(
            "{}: converted from {} to {} (x {factor} + {offset})",
            link.name,
            from.unit.as_deref().unwrap_or("?"),
            to.unit.as_deref().unwrap_or("?")
        ));
    }
    notes
}

/// The variables to record: (component, variable index, column name).
fn recorded(
    system: &System,
    fmus: &[Fmu],
    o: &CosimOptions,
) -> Result<Vec<(usize, usize, String)>, ImportError> {
    let mut out = Vec::new();
    match &o.outputs {
        Some(names) => {
            for n in names {
                let (c, v) = n.split_once('.').ok_or_else(|| {
                    ImportError::Usage(format!("--outputs '{n}': expected component.variable"))
                })?;
                let ci = system
                    .components
                    .iter()
                    .position(|x| x.name == c)
                    .ok_or_else(|| {
                        ImportError::Usage(format!("--outputs '{n}': no component '{c}'"))
                    })?;
                let vi = fmus[ci].md.index_of(v).ok_or_else(|| {
                    ImportError::Usage(format!(
                        "--outputs '{n}': component '{c}' has no variable '{v}'"
                    ))
                })?;
                if matches!(fmus[ci].md.variables[vi].kind, Kind::String | Kind::Binary) {
                    return Err(ImportError::Usage(format!(
                        "--outputs '{n}': a String or Binary cannot be recorded in a numeric result"
                    )));
                }
                out.push((ci, vi, n.clone()));
            }
        }
        None => {
            for (ci, f) in fmus.iter().enumerate() {
                for (vi, v) in f.md.variables.iter().enumerate() {
                    if v.causality == Causality::Output && v.kind == Kind::Real {
                        out.push((ci, vi, format!("{}.{}", system.components[ci].name, v.name)));
                    }
                }
            }
        }
    }
    Ok(out)
}

/// One exchange: the plan's reads and writes; `step` is the coming step's length when
/// derivatives are to be passed on.
fn exchange(
    insts: &mut [Instance],
    fmus: &[Fmu],
    plan: &Plan,
    memory: &mut [Option<(f64, f64)>],
    t: f64,
    step: Option<f64>,
) -> Result<(), ImportError> {
    let n = plan.outputs.len();
    let mut now: Vec<Option<(Value, Option<f64>)>> = vec![None; n];
    let mut before: Vec<Option<(Value, Option<f64>)>> = vec![None; n];
    let read = |insts: &mut [Instance], k: usize| -> Result<(Value, Option<f64>), ImportError> {
        let (ci, vi) = plan.outputs[k];
        let v = &fmus[ci].md.variables[vi];
        let value = get(&mut insts[ci], v)?;
        let d = if step.is_some() && plan.wants_derivative[k] {
            Some(insts[ci].get_real_output_derivatives(&[v.vr])?[0])
        } else {
            None
        };
        Ok((value, d))
    };
    for op in &plan.ops {
        match *op {
            Op::Snapshot(k) => before[k] = Some(read(insts, k)?),
            Op::Read(k) => now[k] = Some(read(insts, k)?),
            Op::Write(l) => {
                let link = &plan.links[l];
                let s = plan.source[l];
                let got = if plan.delayed[l] { &before[s] } else { &now[s] };
                let Some((value, d)) = got else {
                    return Err(ImportError::Usage(format!(
                        "{}: internal error: the output was not read before the input",
                        link.name
                    )));
                };
                let raw = match value {
                    Value::Real(x) => Some(*x),
                    _ => None,
                };
                let value = link.apply(value)?;
                let (ti, tv) = link.to;
                let var = &fmus[ti].md.variables[tv];
                set(&mut insts[ti], var, &value)?;
                if let (Value::Real(x), Some(y)) = (&value, raw) {
                    // d in the source's unit (derivative_for converts it).
                    let d = match (link.derivative, link.estimate, d, memory[l]) {
                        (true, _, Some(d), _) => Some(*d),
                        (_, true, _, Some((t0, y0))) if t > t0 => Some((y - y0) / (t - t0)),
                        _ => None,
                    };
                    if link.estimate {
                        memory[l] = Some((t, y));
                    }
                    if let (Some(h), Some(d)) = (step, d) {
                        let d = link.derivative_for(*x, d, h);
                        insts[ti].set_real_input_derivatives(&[var.vr], &[d])?;
                    }
                }
            }
        }
    }
    Ok(())
}
