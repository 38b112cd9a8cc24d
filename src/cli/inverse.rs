//! `invsim inverse`: run an inverse simulation case, write its histories (CSV), summary (JSON)
//! and plot (PNG), and verify it by replay.

use clap::Args;
use invsim::analysis::sensitivity::{Sensitivity, sensitivity};
use invsim::analysis::stability::max_stable_step_at;
use invsim::case::{Case, builtin};
use invsim::inverse::{InverseRun, replay};
use invsim::io::csv::write_table;
use invsim::model::auv::{INPUT_NAMES, INPUT_UNITS, OUTPUT_NAMES, STATE_NAMES, STATE_UNITS};
use invsim::model::{AuvModel, Model};
use invsim::report::plot::{Line, Panel, render};
use invsim::report::summary::{Names, Summary, summarize};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct InverseArgs {
    /// A built-in case (paper-4.1, paper-4.2, paper-4.3, paper-5.1a, paper-5.1b, paper-5.1b-rate,
    /// paper-5.1-sweep, paper-5.2a, paper-5.2a-guided, paper-5.2b, paper-5.2b-rate, paper-5.3;
    /// --list describes them) or a case file (JSON, see examples/cases).
    #[arg(value_name = "CASE", required_unless_present = "list")]
    case: Option<String>,
    /// Histories: time, the 12 states, the 6 inputs (the inverse solution), shaft outputs, and
    /// each loop's reference and error. For a sweep: one row per swept value.
    #[arg(long, value_name = "OUT.csv")]
    out: Option<PathBuf>,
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

const RPM: f64 = 60.0 / (2.0 * PI);

/// Factor and unit to show a state or input in (deg, deg/s, rpm: the model's catalogue,
/// [`invsim::model::vectors::units_of`]); any other name in SI with no unit.
pub fn display(name: &str) -> (f64, &'static str) {
    let Some((si, shown)) = invsim::model::vectors::units_of(name) else {
        return (1.0, "");
    };
    let factor = invsim::units::display_units(si)
        .iter()
        .find(|(n, _)| *n == shown)
        .map_or(1.0, |(_, f)| *f);
    (factor, shown)
}

/// The display factor and unit of a setting as `--set` names it (`loop3_peak` of a pitch loop:
/// deg; `loop1_start`: s; `delta_s_max`: deg; `n`: rpm), for sweep columns, tables and axes; a
/// setting without one (gains, coefficients) is shown in SI with no unit.
pub fn setting_display(case: &Case, name: &str) -> (f64, String) {
    let plain = |n: &str| {
        let (f, u) = display(n);
        (f, u.to_string())
    };
    let per_second = |(f, u): (f64, String)| {
        let u = if u.is_empty() { u } else { format!("{u}/s") };
        (f, u)
    };
    let name = name.strip_prefix("initial_").unwrap_or(name);
    if STATE_NAMES.contains(&name) || INPUT_NAMES.contains(&name) {
        return plain(name);
    }
    if ["start_time", "stop_time", "step", "interval"].contains(&name) {
        return (1.0, "s".into());
    }
    if let Some((lp, field)) = name.split_once('_')
        && let Some(k) = lp
            .strip_prefix("loop")
            .and_then(|k| k.parse::<usize>().ok())
        && let Some(l) = case.file.loops.get(k.wrapping_sub(1))
    {
        return match field {
            "value" | "size" | "peak" => plain(&l.output),
            "rate" => per_second(plain(&l.output)),
            "start" | "duration" => (1.0, "s".into()),
            _ => (1.0, String::new()),
        };
    }
    for act in INPUT_NAMES {
        match name.strip_prefix(act) {
            Some("_max") | Some("_dead_zone") => return plain(act),
            Some("_rate_max") => return per_second(plain(act)),
            _ => {}
        }
    }
    (1.0, String::new())
}

/// A column name with its unit: `loop3_peak_deg`, `u_m_per_s`; no unit, no suffix.
pub fn column_name(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name}_{}", unit.replace('/', "_per_"))
    }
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
    // The start's stability check on the second core while the run goes; the warnings, the
    // start's then the run's, before the results (or the error).
    let mut warnings = Vec::new();
    let (result, early) = std::thread::scope(|sc| {
        let early = sc.spawn(|| unstable_warnings(&case, &analyse));
        let result = run_case_with(&case, a.method == "newton", Some((&analyse, &mut warnings)));
        (result, early.join().unwrap_or_default())
    });
    for w in early.iter().chain(&warnings) {
        eprintln!("{w}");
    }
    let (run, summary) = result?;
    if !a.quiet {
        print_summary(&case, &summary);
    }
    let sens: Vec<Sensitivity> = a
        .sensitivity
        .iter()
        .map(|p| sensitivity(&case, p.trim()))
        .collect::<Result<_, _>>()?;
    if let Some(p) = &a.out {
        write_histories(p, &case, &run, &sens)?;
    }
    if let Some(p) = &a.sensitivity_plot {
        plot_sensitivity(p, &case, &sens)?;
    }
    if let Some(p) = &a.summary {
        write_json(p, &summary)?;
    }
    if let Some(p) = &a.plot {
        plot_run(p, &case, &run)?;
    }
    Ok(())
}

/// Run one case: trim, inverse run, both replays, summary.
pub fn run_case(case: &Case) -> Result<(InverseRun<12, 6>, Summary), Box<dyn std::error::Error>> {
    run_case_with(case, false, None)
}

/// The stability watch of a run: the `invsim analyse` command a warning suggests, and where
/// the warning goes.
pub type Watch<'a> = (&'a str, &'a mut Vec<String>);

/// The `invsim analyse` command for the case as the user named it, with the run's settings:
/// `invsim analyse my-case.json --set loop3_peak=70deg --step 0.02` (the time is added by the
/// warning).
fn analyse_command(case_arg: &str, a: &InverseArgs) -> String {
    let quote = |s: &str| {
        if s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=+:,".contains(c))
        {
            s.to_string()
        } else {
            format!("'{}'", s.replace('\'', "'\\''"))
        }
    };
    let mut cmd = format!("invsim analyse {}", quote(case_arg));
    for s in &a.set {
        cmd.push_str(&format!(" --set {}", quote(s)));
    }
    if let Some(h) = a.step {
        cmd.push_str(&format!(" --step {h}"));
    }
    cmd
}

/// [`run_case`] with the feedback method or the Newton method.
/// With `watch_stability` (the `invsim analyse` command to suggest, and where warnings go), the
/// closed loop linearised along the run is checked against RK4's stability region, and a
/// warning given where it leaves it (also when the run then fails). The two replays run on two
/// threads.
pub fn run_case_with(
    case: &Case,
    newton: bool,
    mut watch_stability: Option<Watch>,
) -> Result<(InverseRun<12, 6>, Summary), Box<dyn std::error::Error>> {
    let model = case.config.build()?;
    let inv = case.inverter()?;
    let clock = Instant::now();
    let mut failures = None;
    let settings = case.settings();
    // The states along the run where the stability watch looks (every second, or every
    // fiftieth of the run if longer), checked after the run: off its critical path, beside a
    // replay on the second core.
    let mut samples = Vec::new();
    let run = if newton {
        let trim = inv.trim()?;
        let nt = invsim::inverse::newton::newton_inverse(&inv, trim)?;
        failures = Some(nt.failures.len());
        nt.run
    } else if watch_stability.is_some() {
        let trim = inv.trim()?;
        let (_, n_steps) = inv.settings.grid()?;
        let every = ((1.0 / inv.settings.step).round() as usize)
            .max(n_steps / 50)
            .max(1);
        let mut k = 0usize;
        let run = inv.run_watched(trim, &mut |t, s| {
            if k > 0 && k.is_multiple_of(every) {
                samples.push((t, *s));
            }
            k += 1;
        });
        match run {
            Ok(run) => run,
            Err(e) => {
                // The warning is the hint to the divergence: given before the error.
                if let (Some((analyse, out)), Some((t, h))) =
                    (watch_stability, first_unstable(&inv, &samples))
                {
                    out.push(step_warning(case, analyse, t, h));
                }
                return Err(e.into());
            }
        }
    } else {
        inv.run()?
    };
    let wall = clock.elapsed().as_secs_f64();
    // The two replays on two threads, each with half the watch's checks.
    let (first, second) = samples.split_at(samples.len() / 2);
    let (rs, ri, unstable) = std::thread::scope(|sc| {
        let step = sc.spawn(|| {
            let rs = replay(&model, &inv.loops, &run, settings, false);
            (rs, first_unstable(&inv, first))
        });
        let ri = replay(&model, &inv.loops, &run, settings, true);
        let later = first_unstable(&inv, second);
        let (rs, earlier) = step.join().unwrap_or_else(|_| {
            (
                Err(invsim::error::SimError::Config(
                    "the replay's thread panicked".into(),
                )),
                None,
            )
        });
        (rs, ri, earlier.or(later))
    });
    if let (Some((analyse, out)), Some((t, h))) = (watch_stability.as_mut(), unstable) {
        out.push(step_warning(case, analyse, t, h));
    }
    let (rs, ri) = (rs?, ri?);
    let names = Names {
        states: &STATE_NAMES,
        state_units: &STATE_UNITS,
        inputs: &INPUT_NAMES,
        input_units: &INPUT_UNITS,
        limits: &model.actuators().max,
    };
    let mut summary = summarize(
        &case.file.name,
        &names,
        &inv.loops,
        &run,
        &rs,
        &ri,
        settings,
        wall,
    );
    add_figures(&mut summary, &run, &model);
    if let Some(f) = failures {
        summary
            .figures
            .insert("newton_failed_intervals".into(), f as f64);
    }
    Ok((run, summary))
}

/// The figures the paper quotes: rise, lateral displacement, propeller change, surface maxima.
fn add_figures(s: &mut Summary, run: &InverseRun<12, 6>, _model: &AuvModel<f64>) {
    let f = &mut s.figures;
    let z0 = run.samples[0].x[8];
    let fold = |g: &dyn Fn(&invsim::simulation::Sample<12, 6>) -> f64| {
        run.samples.iter().map(g).fold(f64::NEG_INFINITY, f64::max)
    };
    f.insert(
        "rise_m".into(),
        z0 - run
            .samples
            .iter()
            .map(|p| p.x[8])
            .fold(f64::INFINITY, f64::min),
    );
    f.insert("max_abs_y_m".into(), fold(&|p| p.x[7].abs()));
    f.insert("max_abs_z_m".into(), fold(&|p| (p.x[8] - z0).abs()));
    f.insert("n0_rpm".into(), run.samples[0].u[4] * RPM);
    f.insert("max_n_rpm".into(), fold(&|p| p.u[4]) * RPM);
    f.insert("min_n_rpm".into(), -fold(&|p| -p.u[4]) * RPM);
    f.insert(
        "max_abs_delta_s_deg".into(),
        fold(&|p| p.u[1].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_delta_r_deg".into(),
        fold(&|p| p.u[0].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_phi_deg".into(),
        fold(&|p| p.x[9].abs()).to_degrees(),
    );
    f.insert(
        "max_abs_psi_deg".into(),
        fold(&|p| p.x[11].abs()).to_degrees(),
    );
    f.insert("max_abs_v_m_s".into(), fold(&|p| p.x[1].abs()));
    let energy: f64 = run
        .samples
        .windows(2)
        .map(|w| 0.5 * (w[0].y[1] + w[1].y[1]) * (w[1].t - w[0].t))
        .sum();
    f.insert("shaft_energy_J".into(), energy);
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

fn write_histories(
    path: &Path,
    case: &Case,
    run: &InverseRun<12, 6>,
    sens: &[Sensitivity],
) -> Result<(), Box<dyn std::error::Error>> {
    let mut names: Vec<String> = vec!["time".into()];
    names.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    names.extend(INPUT_NAMES.iter().map(|s| s.to_string()));
    names.extend(OUTPUT_NAMES.iter().map(|s| s.to_string()));
    for k in 1..=case.file.loops.len() {
        names.push(format!("loop{k}_reference"));
        names.push(format!("loop{k}_error"));
    }
    for sv in sens {
        for n in INPUT_NAMES.iter().chain(STATE_NAMES.iter()) {
            names.push(format!("d_{n}_d_{}", sv.parameter));
        }
    }
    let rows: Vec<Vec<f64>> = run
        .samples
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mut r = vec![s.t];
            r.extend(s.x.iter());
            r.extend(s.u.iter());
            r.extend(s.y.iter());
            for (rf, e) in run.references[i].iter().zip(&run.errors[i]) {
                r.push(*rf);
                r.push(*e);
            }
            for sv in sens {
                r.extend(sv.d_inputs[i].iter());
                r.extend(sv.d_states[i].iter());
            }
            r
        })
        .collect();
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

fn plot_run(
    path: &Path,
    case: &Case,
    run: &InverseRun<12, 6>,
) -> Result<(), Box<dyn std::error::Error>> {
    let t: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
    let model = case.config.build()?;
    let mut panels = Vec::new();
    for (k, l) in case.loops()?.iter().enumerate() {
        let oname = STATE_NAMES[l.output];
        let (f, unit) = display(oname);
        panels.push(Panel {
            title: format!("loop {}: {oname} required and achieved", k + 1),
            y_label: format!("{oname} [{unit}]"),
            lines: vec![
                Line {
                    label: "required".into(),
                    values: run.references.iter().map(|r| r[k] * f).collect(),
                    secondary: true,
                },
                Line {
                    label: "achieved".into(),
                    values: run.samples.iter().map(|s| s.x[l.output] * f).collect(),
                    secondary: false,
                },
            ],
            ..Panel::default()
        });
        let aname = INPUT_NAMES[l.actuator];
        let (fa, ua) = display(aname);
        let lim = model.actuators().max[l.actuator] * fa;
        let mut lines = vec![Line {
            label: aname.into(),
            values: run.samples.iter().map(|s| s.u[l.actuator] * fa).collect(),
            secondary: false,
        }];
        if lim.is_finite() {
            for sgn in [1.0, -1.0] {
                lines.push(Line {
                    label: if sgn > 0.0 {
                        "limit".into()
                    } else {
                        String::new()
                    },
                    values: vec![sgn * lim; t.len()],
                    secondary: true,
                });
            }
        }
        panels.push(Panel {
            title: format!("loop {}: actuator {aname}", k + 1),
            y_label: format!("{aname} [{ua}]"),
            lines,
            shaded: run.at_limit[l.actuator].clone(),
        });
    }
    // Depth and track, where the manoeuvre moves the vehicle off its line.
    let z0 = run.samples.first().map_or(0.0, |s| s.x[8]);
    let rise: Vec<f64> = run.samples.iter().map(|s| z0 - s.x[8]).collect();
    let track: Vec<f64> = run.samples.iter().map(|s| s.x[7]).collect();
    let moved = |v: &[f64]| v.iter().any(|x| x.abs() > 0.5);
    if moved(&rise) || moved(&track) {
        let mut lines = Vec::new();
        if moved(&rise) {
            lines.push(Line {
                label: "rise (z0 - z)".into(),
                values: rise,
                secondary: false,
            });
        }
        if moved(&track) {
            lines.push(Line {
                label: "track offset y".into(),
                values: track,
                secondary: false,
            });
        }
        panels.push(Panel {
            title: "where the vehicle goes".into(),
            y_label: "[m]".into(),
            lines,
            ..Panel::default()
        });
    }
    let title = if case.file.description.is_empty() {
        case.file.name.clone()
    } else {
        format!("{}: {}", case.file.name, case.file.description)
    };
    // A title longer than the figure is cut at a word.
    let width = 2 * 62;
    let title = if title.chars().count() > width {
        let cut: String = title.chars().take(width).collect();
        format!("{}...", cut.rsplit_once(' ').map_or(cut.as_str(), |c| c.0))
    } else {
        title
    };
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

/// The warnings to give before running when the linearised closed loop at the start predicts a numerical
/// instability (gains and step; `run_case_with` checks the step along the run too: a manoeuvre
/// can leave the stable region later, as paper-5.1a at a 0.02 s step does after 8 s).
fn unstable_warnings(case: &Case, analyse: &str) -> Vec<String> {
    let Ok(an) = super::analyse::analyse_case(case, case.file.start_time) else {
        return Vec::new();
    };
    let step = case.file.step;
    let mut out = Vec::new();
    for (k, g) in an.max_stable_gain.iter().enumerate() {
        let l = &case.file.loops[k];
        if let Some(g) = g
            && *g > 0.0
            && l.gain > *g
        {
            out.push(format!(
                "warning: loop {} ({} -> {}) gain {} is above the largest stable {g:.4e} at step {step} s: expect divergence",
                k + 1,
                l.output,
                l.actuator,
                l.gain,
            ));
        }
    }
    if let Some(h) = an.max_stable_step
        && h < step
    {
        out.push(step_warning(case, analyse, case.file.start_time, h));
    }
    out
}

/// The first sample of the run where the linearised closed loop is unstable for RK4 at the
/// run's step: its time and the largest stable step there.
fn first_unstable(
    inv: &invsim::inverse::Inverter<AuvModel<f64>, 12, 6>,
    samples: &[(f64, invsim::inverse::inverter::Stepper<12, 6>)],
) -> Option<(f64, f64)> {
    let step = inv.settings.step;
    samples
        .iter()
        .find_map(|(t, s)| match max_stable_step_at(inv, s, *t, step) {
            Ok(Some(h)) if h < step => Some((*t, h)),
            _ => None,
        })
}

/// The closed loop linearised at `t` is unstable for RK4 at the case's step: say when, and how
/// to see why (`analyse`: the command for this case and its settings).
fn step_warning(case: &Case, analyse: &str, t: f64, h: f64) -> String {
    let tt = invsim::units::time_text(&t);
    format!(
        "warning: at t = {tt} s the linearised closed loop is unstable for RK4 at step {} s \
         (largest stable step {h:.5} s): expect divergence from about then \
         (`{analyse} --at {tt}` shows the modes; a smaller --step or gain avoids it)",
        case.file.step,
    )
}

fn plot_sensitivity(
    path: &Path,
    case: &Case,
    sens: &[Sensitivity],
) -> Result<(), Box<dyn std::error::Error>> {
    let Some(first) = sens.first() else {
        return Err("--sensitivity-plot needs --sensitivity".into());
    };
    let t = first.times.clone();
    let mut panels = Vec::new();
    for sv in sens {
        let unit = invsim::model::params::coeff_info(&sv.parameter).map_or("1", |p| p.unit);
        for l in case.loops()? {
            let a = INPUT_NAMES[l.actuator];
            let (f, u) = display(a);
            panels.push(Panel {
                title: format!("d {a} / d {}", sv.parameter),
                y_label: format!("[{u} per {unit}]"),
                lines: vec![Line {
                    label: format!("d {a}/d {}", sv.parameter),
                    values: sv.d_inputs.iter().map(|d| d[l.actuator] * f).collect(),
                    secondary: false,
                }],
                ..Panel::default()
            });
        }
    }
    let title = format!("{}: sensitivity of the inverse solution", case.file.name);
    render(path, &title, "time [s]", &t, &panels, 3)?;
    Ok(())
}
