//! `invsim simulate` and `invsim cosim`: run any FMI 2.0 or 3.0 FMU (Co-Simulation, or Model
//! Exchange by RK4 or Dormand-Prince), or a system of Co-Simulation FMUs (either version).

use super::cross_check::CrossCheck;
use clap::Args;
use invsim::import::instance::Interface;
use invsim::import::{Fmu, Isolation};
use invsim::io::csv::read_table;
use invsim::master::cosim::{CosimOptions, cosim_run};
use invsim::master::simulate::{Options, Outcome, SolverKind, simulate_run, write_results};
use invsim::master::system::System;
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct SimulateArgs {
    /// The FMU (FMI 2.0 or 3.0, Co-Simulation or Model Exchange; this host's binary). An FMU that ends the simulation early ends the run with its result and a note;
    /// after a failure the rows so far are still written to --out.
    #[arg(value_name = "FMU")]
    fmu: PathBuf,
    /// The interface to run: co-simulation (the FMU steps itself) or model-exchange (invsim
    /// integrates its derivatives with --solver, handling its events). Default: co-simulation
    /// where the FMU offers it.
    #[arg(long, value_name = "KIND", value_parser = ["co-simulation", "model-exchange"])]
    interface: Option<String>,
    /// Model Exchange solver. auto (the default): rk4 for the FMUs invsim exported (on the grid
    /// their Co-Simulation steps on: both interfaces give the same numbers), rosenbrock for
    /// every other FMU. rosenbrock: Rodas3, stiff (L-stable), order 3, error-controlled by
    /// --tolerance. rk4: fixed step (--solver-step). dopri45: Dormand-Prince 5(4),
    /// error-controlled, for smooth non-stiff models. Each locates state events and handles
    /// time and step events.
    #[arg(long, value_name = "SOLVER", value_parser = ["auto", "rosenbrock", "rk4", "dopri45"], default_value = "auto")]
    solver: String,
    /// Model Exchange: the RK4 step [s] (default: the largest of at most 1 ms that divides the
    /// communication step); with rosenbrock or dopri45 the largest step (default: the
    /// communication step).
    #[arg(long, value_name = "H")]
    solver_step: Option<f64>,
    /// Relative tolerance of rosenbrock and dopri45 (default: the FMU's DefaultExperiment
    /// tolerance, else 1e-6; with --cross-check, the _ref.opt's), and given to the FMU's
    /// fmi2SetupExperiment (both interfaces) when set.
    #[arg(long, value_name = "TOL")]
    tolerance: Option<f64>,
    /// Model Exchange: locate each state event to this width in time [s] (default 1e-10).
    #[arg(long, value_name = "DT")]
    event_tolerance: Option<f64>,
    /// FMI 3 Co-Simulation: let the FMU return early at its events (eventModeUsed, and
    /// earlyReturnAllowed where it might return early) and handle them in event mode, with a row
    /// before and after each, as fmusim --event-mode-used --early-return-allowed does. Needs the
    /// FMU's hasEventMode
    #[arg(long)]
    event_mode: bool,
    /// Run as the FMI Cross-Check rules do, from the files beside the FMU: start, stop, step and
    /// tolerance from <Model>_ref.opt, inputs from <Model>_in.csv (if there), the outputs named in
    /// <Model>_ref.csv's header (if there). Options given here override the file's.
    #[arg(long)]
    cross_check: bool,
    /// Start time [s] (default: the FMU's DefaultExperiment, or 0).
    #[arg(long, value_name = "T")]
    start_time: Option<f64>,
    /// Stop time [s] (default: the FMU's DefaultExperiment).
    #[arg(long, value_name = "T")]
    stop_time: Option<f64>,
    /// Communication step and output interval [s] (default: the FMU's DefaultExperiment stepSize).
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// A start value; Reals accept the variable's display units (n=1340rpm, delta_s=5deg).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Input signals: a time column and Real input columns, linear in between, a repeated time
    /// for a step (as fmpy).
    #[arg(long, value_name = "IN.csv")]
    input: Option<PathBuf>,
    /// Results: CSV (first column time, quoted variable names), or with a .mat name a MATLAB
    /// MAT file (v4, the layout Modelica tools write and DyMat, OpenModelica and
    /// scipy.io.loadmat read: names, descriptions with units, data; String and Binary columns
    /// are CSV only).
    #[arg(long, value_name = "OUT.csv|OUT.mat")]
    out: Option<PathBuf>,
    /// Run the FMU in a process of its own: a crash, an abort or a hang (past --fmu-timeout)
    /// of the FMU ends the run with an error naming the FMU, the FMI function and the time,
    /// and the rows up to then are still written to --out; invsim is not taken down. Each call
    /// then crosses a pipe (docs/guide/performance.md has the cost).
    #[arg(long)]
    isolate: bool,
    /// With --isolate: the longest one call into the FMU may take [s] before its process is
    /// stopped.
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    fmu_timeout: f64,
    /// The variables to record (default: every output); `--record` says the same.
    #[arg(
        long,
        visible_alias = "record",
        value_name = "a,b,c",
        value_delimiter = ','
    )]
    outputs: Option<Vec<String>>,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CosimArgs {
    /// The system: an .ssp, a SystemStructure.ssd, an OspSystemStructure.xml, or a JSON system
    /// file ({"components": [{"name": .., "fmu": ..}], "connections": ["a.y -> b.u"]}).
    #[arg(value_name = "SYSTEM")]
    system: PathBuf,
    /// Start time [s] (default: the system's, or 0).
    #[arg(long, value_name = "T")]
    start_time: Option<f64>,
    /// Stop time [s] (default: the system's, or the first FMU's DefaultExperiment).
    #[arg(long, value_name = "T")]
    stop_time: Option<f64>,
    /// Communication step [s] (default: the system's, or 0.1).
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// Hold inputs over each step even where output derivatives could be passed on.
    #[arg(long)]
    hold: bool,
    /// Exchange every value at once (Jacobi): each input takes its source's value from before
    /// the exchange, ignoring direct feedthrough; runs systems with algebraic loops.
    #[arg(long)]
    jacobi: bool,
    /// Where a source gives no output derivatives (maxOutputDerivativeOrder 0) but the target
    /// interpolates inputs, do not pass on the slope over the last communication step (the
    /// default passes it: it cuts the guidance chain's coupling error threefold at 0.1 s).
    #[arg(long)]
    no_extrapolate: bool,
    /// Result CSV.
    #[arg(long, value_name = "OUT.csv")]
    out: Option<PathBuf>,
    /// component.variable names to record (default: every Real output).
    #[arg(long, value_name = "c.a,c.b", value_delimiter = ',')]
    outputs: Option<Vec<String>>,
    /// FMI 3: relay connected intermediate variables between FMUs that provide intermediate
    /// update at every intermediate point inside each step (NpsAuvInverse -> NpsAuv: every RK4
    /// stage's actuators; the forward model then follows the inverse to the bit). The source
    /// must come before the target in the system's component order.
    #[arg(long)]
    intermediate: bool,
    /// FMI 3: run the components with an event mode (hasEventMode) with eventModeUsed, their
    /// events handled by the master in event mode at the end of the step they occur in
    #[arg(long)]
    event_mode: bool,
    /// Run each component's FMU in a process of its own: a crash, an abort or a hang (past
    /// --fmu-timeout) of one ends the run with an error naming the component's FMU, the FMI
    /// function and the time, and the rows up to the last communication point are still
    /// written to --out.
    #[arg(long)]
    isolate: bool,
    /// With --isolate: the longest one call into an FMU may take [s] before its process is
    /// stopped.
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    fmu_timeout: f64,
}

/// The isolation `--isolate` and `--fmu-timeout` ask for (None without --isolate).
fn isolation(isolate: bool, timeout: f64) -> Result<Option<Isolation>, Box<dyn std::error::Error>> {
    if !isolate {
        return Ok(None);
    }
    if !(timeout.is_finite() && timeout > 0.0) {
        return Err(format!("--fmu-timeout {timeout}: expected a number of seconds > 0").into());
    }
    Ok(Some(Isolation::this_executable(
        std::time::Duration::from_secs_f64(timeout),
    )?))
}

pub fn run_simulate(mut a: SimulateArgs) -> Result<(), Box<dyn std::error::Error>> {
    let fmu = match isolation(a.isolate, a.fmu_timeout)? {
        Some(iso) => Fmu::open_isolated(&a.fmu, iso)?,
        None => Fmu::open(&a.fmu)?,
    };
    if a.cross_check {
        let c = CrossCheck::beside(&a.fmu)?;
        a.start_time = a.start_time.or(c.start);
        a.stop_time = a.stop_time.or(c.stop);
        a.step = a.step.or(c.step);
        a.tolerance = a.tolerance.or(c.tolerance);
        a.input = a.input.or(c.input);
        a.outputs = a.outputs.or(c.outputs);
    }
    let input = a.input.as_deref().map(read_table).transpose()?;
    let o = Options {
        start: a.start_time,
        stop: a.stop_time,
        step: a.step,
        start_values: super::set_pairs(&a.set)?,
        input,
        outputs: a.outputs,
        progress: std::io::stderr().is_terminal(),
        interface: a.interface.as_deref().map(|k| match k {
            "model-exchange" => Interface::ModelExchange,
            _ => Interface::CoSimulation,
        }),
        solver_step: a.solver_step,
        solver: match a.solver.as_str() {
            "dopri45" => SolverKind::Dopri45,
            "rosenbrock" => SolverKind::Rosenbrock,
            "rk4" => SolverKind::Rk4,
            _ => SolverKind::Auto,
        },
        tolerance: a.tolerance,
        event_tolerance: a.event_tolerance,
        event_mode: a.event_mode,
    };
    let (r, outcome) = simulate_run(&fmu, &o)?;
    let failure = match outcome {
        Outcome::Completed => None,
        Outcome::Ended(note) => {
            eprintln!("note: {note}");
            None
        }
        Outcome::Failed(e) => Some(e),
    };
    if let Some(e) = failure {
        if let Some(p) = &a.out {
            write_results(p, &r)?;
            let last = invsim::error::time_text(&r.rows.last().map_or(0.0, |x| x[0]));
            return Err(format!(
                "{e}\n(the {} rows up to t = {last} s are in {})",
                r.rows.len(),
                p.display()
            )
            .into());
        }
        return Err(e.into());
    }
    match &a.out {
        Some(p) => {
            write_results(p, &r)?;
            println!(
                "{}: {} rows of {} variables, t = {} .. {} s -> {}",
                fmu.md.model_name,
                r.rows.len(),
                r.names.len() - 1,
                r.rows.first().map_or(0.0, |x| x[0]),
                r.rows.last().map_or(0.0, |x| x[0]),
                p.display()
            );
        }
        None => {
            println!("{}", r.names.join(","));
            if let Some(last) = r.rows.last() {
                println!(
                    "{}",
                    last.iter()
                        .map(|v| format!("{v}"))
                        .collect::<Vec<_>>()
                        .join(",")
                );
            }
        }
    }
    Ok(())
}

pub fn run_cosim(a: CosimArgs) -> Result<(), Box<dyn std::error::Error>> {
    let sys = System::load(&a.system)?;
    let o = CosimOptions {
        start: a.start_time,
        stop: a.stop_time,
        step: a.step,
        hold_only: a.hold,
        jacobi: a.jacobi,
        extrapolate: !a.no_extrapolate,
        outputs: a.outputs,
        progress: std::io::stderr().is_terminal(),
        intermediate: a.intermediate,
        event_mode: a.event_mode,
        isolation: isolation(a.isolate, a.fmu_timeout)?,
    };
    let run = cosim_run(&sys, &o)?;
    let r = run.results;
    for l in &run.log {
        eprintln!("cosim: {l}");
    }
    if let Some(p) = &a.out {
        write_results(p, &r)?;
    }
    if let Some(e) = run.failure {
        let last = invsim::error::time_text(&r.rows.last().map_or(0.0, |x| x[0]));
        return Err(match &a.out {
            Some(p) => format!(
                "{e}\n(the {} rows up to t = {last} s are in {})",
                r.rows.len(),
                p.display()
            ),
            None => e.to_string(),
        }
        .into());
    }
    println!(
        "{}: {} components, {} connections, {} rows{}",
        sys.name,
        sys.components.len(),
        sys.connections.len(),
        r.rows.len(),
        a.out
            .as_ref()
            .map_or(String::new(), |p| format!(" -> {}", p.display()))
    );
    Ok(())
}
