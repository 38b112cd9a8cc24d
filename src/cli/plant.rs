//! `invsim inverse CASE.json` for a case that names a plant FMU: the inverse run on the plant,
//! both replays on it, and the histories (CSV: time, the plant's states and inputs by their own
//! names, each loop's reference and error), the summary (JSON) and a plot.

use invsim::case::Case;
use invsim::inverse::authority;
use invsim::inverse::replay;
use invsim::inverse::sampled::replay_stepped;
use invsim::inverse::{InverseRun, Loop};
use invsim::io::csv::write_table;
use invsim::model::Actuators;
use invsim::model::Model;
use invsim::plant::model::{MAX_INPUTS, MAX_STATES, PlantInfo, leak_names};
use invsim::plant::plant_problem::{PlantProblem, plant_problem};
use invsim::report::plot::{Line, Panel, render};
use invsim::report::summary::Summary;
use invsim::report::summary::{Names, authority_warnings, summarize};
use std::path::Path;
use std::time::Instant;

/// Where the results go.
pub struct Outputs<'a> {
    pub out: Option<&'a Path>,
    pub summary: Option<&'a Path>,
    pub plot: Option<&'a Path>,
    pub quiet: bool,
}

/// A plant case's run: the plant's names, the loops, the run, both replays, the summary.
pub struct PlantResult {
    pub info: PlantInfo,
    pub loops: Vec<Loop>,
    pub actuators: Actuators<MAX_INPUTS>,
    pub run: InverseRun<MAX_STATES, MAX_INPUTS>,
    pub summary: Summary,
    pub wall: f64,
    /// What the plant did (derivative evaluations or steps).
    pub work: String,
}

/// Run a plant case: the inverse run and both replays on the plant, whichever interface it
/// runs through, and the summary.
pub fn plant_run(case: &Case) -> Result<PlantResult, Box<dyn std::error::Error + Send + Sync>> {
    let settings = case.settings();
    let clock = Instant::now();
    // The run and both replays on the plant, whichever interface it runs through.
    // Loops without authority: from the plant's linearisation (Model Exchange only; a
    // Co-Simulation plant offers no derivatives to linearise).
    let duration = case.file.stop_time - case.file.start_time;
    let mut lacking = Vec::new();
    let (info, loops, actuators, run, rs, ri, wall, work) = match plant_problem(case)? {
        PlantProblem::ModelExchange(inv, info) => {
            let run = inv.run()?;
            lacking = authority::at_start(&run.trim, &inv.loops, duration);
            lacking.extend(authority::along_run(&inv.model, &inv.loops, &run));
            let wall = clock.elapsed().as_secs_f64();
            let calls = inv.model.calls();
            let rs = replay(&inv.model, &inv.loops, &run, settings, false)?;
            let ri = replay(&inv.model, &inv.loops, &run, settings, true)?;
            let work = format!(
                "{calls} derivative evaluations, Jacobians by {}",
                inv.model.jacobian_source()
            );
            (
                info,
                inv.loops,
                *inv.model.actuators(),
                run,
                rs,
                ri,
                wall,
                work,
            )
        }
        PlantProblem::CoSimulation(p) => {
            let mut plant = p.instance()?;
            let run = p.inverter.run(&mut plant)?;
            let wall = clock.elapsed().as_secs_f64();
            let work = format!(
                "{} plant steps ({} scheme)",
                plant.steps,
                p.inverter.scheme.name()
            );
            let loops = &p.inverter.loops;
            let rs = replay_stepped(&mut p.instance()?, loops, &run, settings, false)?;
            let ri = replay_stepped(&mut p.instance()?, loops, &run, settings, true)?;
            let (l, a) = (p.inverter.loops.clone(), p.inverter.actuators);
            (p.info, l, a, run, rs, ri, wall, work)
        }
    };
    let units: Vec<String> = (0..MAX_INPUTS)
        .map(|k| info.input_units.get(k).cloned().unwrap_or_default())
        .collect();
    let units: [&'static str; MAX_INPUTS] =
        std::array::from_fn(|k| &*Box::leak(units[k].clone().into_boxed_str()));
    let state_units: Vec<String> = (0..MAX_STATES)
        .map(|k| info.state_units.get(k).cloned().unwrap_or_default())
        .collect();
    let state_units: [&'static str; MAX_STATES] =
        std::array::from_fn(|k| &*Box::leak(state_units[k].clone().into_boxed_str()));
    let names = Names::<MAX_STATES, MAX_INPUTS> {
        states: leak_names(&info.state_names),
        state_units: &state_units,
        inputs: leak_names(&info.input_names),
        input_units: &units,
        limits: &actuators.max,
    };
    let mut summary = summarize(
        &case.file.name,
        &names,
        &loops,
        &run,
        &rs,
        &ri,
        settings,
        wall,
    );
    summary.initial_state.retain(|k, _| !k.starts_with("_pad"));
    summary
        .warnings
        .extend(authority_warnings(&lacking, &names, &loops));
    Ok(PlantResult {
        info,
        loops,
        actuators,
        run,
        summary,
        wall,
        work,
    })
}

/// Run a plant case and print, write and plot what `o` asks.
pub fn run_plant(case: &Case, o: &Outputs) -> Result<(), Box<dyn std::error::Error>> {
    let r = plant_run(case).map_err(|e| e.to_string())?;
    if !o.quiet {
        print_plant_run(case, &r);
    }
    if let Some(p) = o.out {
        write_plant_csv(p, &r)?;
    }
    if let Some(p) = o.summary {
        let text = serde_json::to_string_pretty(&r.summary)?;
        std::fs::write(p, text + "\n").map_err(|e| format!("{}: {e}", p.display()))?;
    }
    if let Some(p) = o.plot {
        plot_plant_run(p, case, &r)?;
    }
    Ok(())
}

/// The run in words: the plant, each loop's error and actuator range, the warnings, the
/// replays.
fn print_plant_run(case: &Case, r: &PlantResult) {
    let (info, loops, run, summary) = (&r.info, &r.loops, &r.run, &r.summary);
    let (wall, work) = (r.wall, &r.work);
    println!(
        "{} on plant {} ({}, {} {}, {} inputs): {} steps in {:.1} ms, {work}",
        case.file.name,
        info.model_name,
        info.interface,
        info.nx,
        if info.interface != "model-exchange" {
            "outputs"
        } else {
            "states"
        },
        info.nu,
        run.step_times.len().saturating_sub(1),
        wall * 1e3
    );
    for (k, l) in loops.iter().enumerate() {
        let s = &summary.loops[&format!("loop{}", k + 1)];
        let a = &summary.actuators[info.input_names[l.actuator].as_str()];
        println!(
            "  loop{}: {} -> {}, gain {} (sign {:+}), max error {:.4e}; {} in [{:.6}, {:.6}], \
             {:.2} s at its limit",
            k + 1,
            info.state_names[l.output],
            info.input_names[l.actuator],
            l.gain,
            run.trim.signs[k],
            s.max_error,
            info.input_names[l.actuator],
            a.min,
            a.max,
            a.seconds_at_limit
        );
    }
    for w in &summary.warnings {
        println!("  warning: {w}");
    }
    for (k, _) in loops.iter().enumerate() {
        let r = &summary.replay_interval[&format!("loop{}", k + 1)];
        println!(
            "  replay held over {} s, loop{}: max deviation from the inverse run {:.3e}",
            case.file.interval,
            k + 1,
            r.max_vs_inverse
        );
    }
}

/// The run's rows (time, states, inputs, each loop's reference and error) as CSV at `p`.
fn write_plant_csv(p: &Path, r: &PlantResult) -> Result<(), Box<dyn std::error::Error>> {
    let (info, loops, run) = (&r.info, &r.loops, &r.run);
    let mut cols: Vec<String> = vec!["time".into()];
    cols.extend(info.state_names.iter().cloned());
    cols.extend(info.input_names.iter().cloned());
    for k in 1..=loops.len() {
        cols.push(format!("loop{k}_reference"));
        cols.push(format!("loop{k}_error"));
    }
    let rows: Vec<Vec<f64>> = run
        .samples
        .iter()
        .enumerate()
        .map(|(r, s)| {
            let mut row = vec![s.t];
            row.extend(&s.x.as_slice()[..info.nx]);
            row.extend(&s.u.as_slice()[..info.nu]);
            for k in 0..loops.len() {
                row.push(run.references[r][k]);
                row.push(run.errors[r][k]);
            }
            row
        })
        .collect();
    let refs: Vec<&str> = cols.iter().map(|s| s.as_str()).collect();
    write_table(p, &refs, rows.iter().map(|r| r.as_slice()))?;
    Ok(())
}

/// Each loop's output (required and achieved) and its actuator with the limits, as a PNG at
/// `p`.
fn plot_plant_run(
    p: &Path,
    case: &Case,
    r: &PlantResult,
) -> Result<(), Box<dyn std::error::Error>> {
    let (info, loops, actuators, run) = (&r.info, &r.loops, &r.actuators, &r.run);
    let t: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
    let mut panels = Vec::new();
    let label = |name: &str, unit: &str| {
        if unit.is_empty() {
            name.to_string()
        } else {
            format!("{name} [{unit}]")
        }
    };
    for (k, l) in loops.iter().enumerate() {
        let out = &info.state_names[l.output];
        let act = &info.input_names[l.actuator];
        panels.push(Panel {
            title: format!("loop{}: {out}", k + 1),
            y_label: label(out, &info.state_units[l.output]),
            lines: vec![
                Line {
                    label: "required".into(),
                    values: run.references.iter().map(|r| r[k]).collect(),
                    secondary: true,
                    limit: false,
                },
                Line {
                    label: "achieved".into(),
                    values: run.samples.iter().map(|s| s.x[l.output]).collect(),
                    secondary: false,
                    limit: false,
                },
            ],
            ..Panel::default()
        });
        let mut lines = vec![Line {
            label: act.clone(),
            values: run.samples.iter().map(|s| s.u[l.actuator]).collect(),
            secondary: false,
            limit: false,
        }];
        let m = actuators.max[l.actuator];
        if m.is_finite() {
            for v in [m, -m] {
                lines.push(Line {
                    label: format!("limit {v:+}"),
                    values: vec![v; t.len()],
                    secondary: true,
                    limit: true,
                });
            }
        }
        panels.push(Panel {
            title: format!("loop{}: {act} (the inverse solution)", k + 1),
            y_label: label(act, &info.input_units[l.actuator]),
            lines,
            ..Panel::default()
        });
    }
    render(
        p,
        &format!("{} on plant {}", case.file.name, info.model_name),
        "time [s]",
        &t,
        &panels,
        2,
    )?;
    Ok(())
}
