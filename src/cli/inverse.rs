//! `invsim inverse`: run an inverse simulation case, write its histories (CSV), summary (JSON)
//! and plot (PNG), and verify it by replay.

use clap::Args;
use invsim::analysis::sensitivity::Sensitivity;
pub use invsim::case::display::display;
use invsim::case::history::history_table;
use invsim::case::panels::run_panels;
pub use invsim::case::run::{run_vehicle_case, unstable_warnings};
use invsim::case::sensitivity::sensitivity_of;
use invsim::case::{Case, CaseVehicle, Vehicle, builtin};
use invsim::inverse::InverseRun;
use invsim::io::csv::write_table;
use invsim::model::AuvModel;
use invsim::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
use invsim::report::plot::{Line, Panel, render};
use invsim::report::summary::Summary;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct InverseArgs {
    /// A built-in case (paper-4.1, paper-4.2, paper-4.3, paper-5.1a, paper-5.1b, paper-5.1b-rate,
    /// paper-5.1-sweep, paper-5.2a, paper-5.2a-guided, paper-5.2b, paper-5.2b-rate, paper-5.3 of
    /// NPS AUV II; remus100-turn, remus100-turn-current, remus100-popup of REMUS 100; --list
    /// describes them) or a case file (JSON, see examples/cases).
    #[arg(value_name = "CASE", required_unless_present = "list")]
    case: Option<String>,
    /// Histories (SI units: rad, rad/s for n): time, the vehicle's states (NPS AUV II 12; REMUS
    /// 100 15, its actuators' own positions last), its inputs (the inverse solution: for REMUS
    /// 100 the commands), shaft outputs, and each loop's reference and error. For a sweep: one
    /// row per swept value.
    #[arg(long, value_name = "OUT.csv")]
    out: Option<PathBuf>,
    /// The units of OUT.csv: si (the default: rad, rad/s, m/s, rad/s for n, as the names say
    /// nothing) or display (angles in deg, their rates in deg/s, n in rpm, as the console
    /// prints them, each such column named with its unit: `psi [deg]`).
    #[arg(long, value_name = "UNITS", default_value = "si", value_parser = ["si", "display"])]
    units: String,
    /// A plot of required against achieved outputs and the actuators with their limits.
    #[arg(long, value_name = "OUT.png")]
    plot: Option<PathBuf>,
    /// The summary: actuator ranges and time at limits, loop errors, replay errors, wall time.
    #[arg(long, value_name = "OUT.json")]
    summary: Option<PathBuf>,
    /// Internal RK4 step [s] (default: the case's, 0.01).
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// Output interval [s] (default: the case's, 0.1).
    #[arg(long, value_name = "DT")]
    interval: Option<f64>,
    /// Stop time [s] (default: the case's).
    #[arg(long, value_name = "T")]
    stop_time: Option<f64>,
    /// Override anything in the case: loopK_gain, loopK_sign, loopK_integral_gain,
    /// loopK_rate_gain, loopK_value, loopK_start, loopK_rate, loopK_size, loopK_peak,
    /// loopK_duration, start_time, stop_time, step, interval, an initial state (u=3.88 or
    /// initial_u=3.88), an input's fixed command (B=53000), or a model parameter (Mds=-0.045,
    /// propulsion=original; `invsim params` lists them). Values are SI or carry deg or rpm.
    /// Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Model parameters whose sensitivity models run alongside (d(history)/d(parameter) by dual
    /// numbers): OUT.csv gains columns d_<variable>_d_<parameter>.
    #[arg(long, value_name = "P1,P2", value_delimiter = ',')]
    sensitivity: Vec<String>,
    /// A plot of the sensitivities of the looped actuators.
    #[arg(long, value_name = "OUT.png")]
    sensitivity_plot: Option<PathBuf>,
    /// The inverse method: feedback (the paper's, default) or newton (the classical
    /// integration-based method: Newton iteration on inputs held over each output interval).
    #[arg(long, default_value = "feedback", value_parser = ["feedback", "newton"])]
    method: String,
    /// List the built-in cases and exit.
    #[arg(long)]
    list: bool,
    /// Print nothing but errors.
    #[arg(long, short)]
    quiet: bool,
}

pub fn run(a: InverseArgs) -> Result<(), Box<dyn std::error::Error>> {
    if a.list {
        // The descriptions in one column, after the longest name.
        let width = builtin::NAMES.iter().map(|n| n.len()).max().unwrap_or(0);
        for name in builtin::NAMES {
            let c = Case::load(name)?;
            println!("{name:<width$}  {}", c.file.description);
        }
        return Ok(());
    }
    let Some(name) = a.case.as_deref() else {
        return Err("a CASE is needed (invsim inverse --list names the built-in ones)".into());
    };
    let mut case = Case::load(name)?;
    super::apply_sets(&mut case, &a.set)?;
    if let Some(h) = a.step {
        case.file.step = h;
    }
    if let Some(dt) = a.interval {
        case.file.interval = dt;
    }
    if let Some(t) = a.stop_time {
        case.file.stop_time = t;
    }
    if case.file.plant.is_some() {
        let o = super::plant::Outputs {
            out: a.out.as_deref(),
            summary: a.summary.as_deref(),
            plot: a.plot.as_deref(),
            quiet: a.quiet,
        };
        return super::plant::run_plant(&case, &o);
    }
    // `invsim analyse` as this run's case and settings: what a stability warning suggests.
    let analyse = analyse_command(name, &a);
    if let Some(sweep) = case.file.sweep.clone() {
        for w in unstable_warnings(&case, &analyse) {
            eprintln!("{w}");
        }
        return run_sweep(&a, &case, &sweep.set, &sweep.values);
    }
    match case.file.vehicle {
        Vehicle::NpsAuv2 => run_vehicle::<AuvModel<f64>, 12, 6>(&a, &case, &analyse),
        Vehicle::Remus100 => {
            run_vehicle::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>(&a, &case, &analyse)
        }
    }
}

/// The inverse run of a case of vehicle `V`, its summary printed and its files written.
fn run_vehicle<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    a: &InverseArgs,
    case: &Case,
    analyse: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    // The start's stability check on the second core while the run goes; the warnings, the
    // start's then the run's, before the results (or the error).
    let mut warnings = Vec::new();
    let (result, early) = std::thread::scope(|sc| {
        let early = sc.spawn(|| unstable_warnings(case, analyse));
        let result = run_vehicle_case::<V, NX, NU>(
            case,
            a.method == "newton",
            Some((analyse, &mut warnings)),
        );
        (result, early.join().unwrap_or_default())
    });
    for w in early.iter().chain(&warnings) {
        eprintln!("{w}");
    }
    let (run, summary) = result?;
    if !a.quiet {
        print_summary(case, &summary);
    }
    let sens: Vec<Sensitivity<NX, NU>> = a
        .sensitivity
        .iter()
        .map(|p| sensitivity_of::<V, NX, NU>(case, p.trim()))
        .collect::<Result<_, _>>()?;
    if let Some(p) = &a.out {
        write_histories(p, case, &run, &sens, a.units == "display")?;
    }
    if let Some(p) = &a.sensitivity_plot {
        plot_sensitivity::<V, NX, NU>(p, case, &sens)?;
    }
    if let Some(p) = &a.summary {
        write_json(p, &summary)?;
    }
    if let Some(p) = &a.plot {
        plot_run(p, case, &run)?;
    }
    Ok(())
}

/// The `invsim analyse` command for the case as the user named it, with the run's settings:
/// `invsim analyse my-case.json --set loop3_peak=70deg --step 0.02` (the time is added by the
/// warning).
fn analyse_command(case_arg: &str, a: &InverseArgs) -> String {
    let quote = invsim::case::display::shell_word;
    let mut cmd = format!("invsim analyse {}", quote(case_arg));
    for s in &a.set {
        cmd.push_str(&format!(" --set {}", quote(s)));
    }
    if let Some(h) = a.step {
        cmd.push_str(&format!(" --step {h}"));
    }
    cmd
}

fn print_summary(case: &Case, s: &Summary) {
    println!(
        "{}: {} ({} internal steps of {} s, {:.1} ms)",
        case.file.name,
        case.file.description,
        s.internal_steps,
        s.step,
        s.wall_time_s * 1e3
    );
    for (name, l) in &s.loops {
        let (fo, uo) = display(l.output);
        println!(
            "  {name}: {} -> {}, gain {} (sign {:+}), max error {:.4} {uo}, rms {:.4} {uo}",
            l.output,
            l.actuator,
            l.gain,
            l.sign,
            l.max_error * fo,
            l.rms_error * fo
        );
    }
    for (name, act) in &s.actuators {
        let (f, u) = display(name);
        print!(
            "  {name}: {:.2} .. {:.2} {u} (limit {:.1} {u})",
            act.min * f,
            act.max * f,
            act.limit * f
        );
        match act.first_at_limit {
            Some(t0) => println!(
                ", at its limit {:.2} s in all, first at {t0:.2} s",
                act.seconds_at_limit
            ),
            None => println!(", never at its limit"),
        }
    }
    for (label, rep) in [
        ("internal step", &s.replay_step),
        ("output interval", &s.replay_interval),
    ] {
        let parts: Vec<String> = rep
            .iter()
            .map(|(k, r)| {
                let (f, u) = display(s.loops[k].output);
                format!("{} {:.3e} {u}", s.loops[k].output, r.max_vs_inverse * f)
            })
            .collect();
        println!(
            "  replay, inputs held over the {label}: max deviation {}",
            parts.join(", ")
        );
    }
    for w in &s.warnings {
        println!("  warning: {w}");
    }
    let fig = &s.figures;
    println!(
        "  rise {:.2} m, max |y| {:.2} m, n(0) {:.1} rpm, max n {:.1} rpm, max |delta_s| {:.2} deg, max |delta_r| {:.2} deg",
        fig["rise_m"],
        fig["max_abs_y_m"],
        fig["n0_rpm"],
        fig["max_n_rpm"],
        fig["max_abs_delta_s_deg"],
        fig["max_abs_delta_r_deg"]
    );
    if let Some(f) = fig.get("newton_failed_intervals") {
        println!(
            "  Newton method: {f} output intervals could not meet their requirement (an actuator at its limit)"
        );
    }
    if let Some(p) = &case.file.paper {
        println!("  the paper reports: {p}");
    }
}

fn write_histories<const NX: usize, const NU: usize>(
    path: &Path,
    case: &Case,
    run: &InverseRun<NX, NU>,
    sens: &[Sensitivity<NX, NU>],
    display_units: bool,
) -> Result<(), Box<dyn std::error::Error>> {
    let (mut names, mut rows) = history_table(case, run, sens);
    if display_units {
        let outputs: Vec<String> = case.file.loops.iter().map(|l| l.output.clone()).collect();
        names = invsim::case::display::to_display_units(&names, &mut rows, &outputs);
    }
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    write_table(path, &refs, rows.iter().map(|r| r.as_slice()))?;
    Ok(())
}

fn write_json(
    path: &Path,
    value: &impl serde::Serialize,
) -> Result<(), Box<dyn std::error::Error>> {
    let text = serde_json::to_string_pretty(value)?;
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, text + "\n").map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

fn plot_run<const NX: usize, const NU: usize>(
    path: &Path,
    case: &Case,
    run: &InverseRun<NX, NU>,
) -> Result<(), Box<dyn std::error::Error>> {
    let t: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
    let (title, panels) = run_panels(case, run)?;
    render(path, &title, "time [s]", &t, &panels, 2)?;
    Ok(())
}

fn run_sweep(
    a: &InverseArgs,
    case: &Case,
    name: &str,
    values: &[f64],
) -> Result<(), Box<dyn std::error::Error>> {
    // The same grid run, table, CSV and envelope plot as `invsim sweep CASE --vary NAME=...`.
    if !a.quiet {
        println!("{}: {}", case.file.name, case.file.description);
    }
    let axes = [super::sweep::Axis {
        name: name.to_string(),
        values: values.to_vec(),
    }];
    let o = super::sweep::GridRun {
        out: a.out.as_deref(),
        plot: a.plot.as_deref(),
        figure: "rise_m",
        threads: None,
        summaries: a.summary.is_some(),
    };
    let summaries = super::sweep::sweep_grid(case.clone(), &axes, &o)?;
    if let Some(p) = &a.summary {
        write_json(p, &summaries)?;
    }
    Ok(())
}

fn plot_sensitivity<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    path: &Path,
    case: &Case,
    sens: &[Sensitivity<NX, NU>],
) -> Result<(), Box<dyn std::error::Error>> {
    let Some(first) = sens.first() else {
        return Err("--sensitivity-plot needs --sensitivity".into());
    };
    let t = first.times.clone();
    let mut panels = Vec::new();
    for sv in sens {
        let unit = V::parameter_info()
            .iter()
            .find(|p| p.name == sv.parameter)
            .map_or("1", |p| p.unit);
        for l in case.loops()? {
            let a = case.file.vehicle.input_names()[l.actuator];
            let (f, u) = display(a);
            panels.push(Panel {
                title: format!("d {a} / d {}", sv.parameter),
                y_label: format!("[{u} per {unit}]"),
                lines: vec![Line {
                    label: format!("d {a}/d {}", sv.parameter),
                    values: sv.d_inputs.iter().map(|d| d[l.actuator] * f).collect(),
                    secondary: false,
                    limit: false,
                }],
                ..Panel::default()
            });
        }
    }
    let title = format!("{}: sensitivity of the inverse solution", case.file.name);
    render(path, &title, "time [s]", &t, &panels, 3)?;
    Ok(())
}
