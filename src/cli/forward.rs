//! `invsim forward`: drive a vehicle's forward model with an input table and write its
//! response.

use clap::Args;
use invsim::case::Vehicle;
use invsim::io::csv::{read_table, write_table};
use invsim::io::inputs::input_signal;
use invsim::model::auv::{INPUT_NAMES, OUTPUT_NAMES, STATE_NAMES, State};
use invsim::model::remus100::config::RemusConfig;
use invsim::model::remus100::{
    REMUS_INPUT_NAMES, REMUS_INPUTS, REMUS_OUTPUT_NAMES, REMUS_STATE_NAMES, REMUS_STATES,
};
use invsim::model::{AuvConfig, Limit, Model};
use invsim::simulation::forward::Trajectory;
use invsim::simulation::forward::{DEFAULT_INTERVAL, DEFAULT_STEP};
use invsim::simulation::{Forward, InputSignal, RunSettings, ZohTable};
use nalgebra::SVector;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct ForwardArgs {
    /// The vehicle: nps-auv-ii (NPS AUV II, the default) or remus100 (REMUS 100).
    #[arg(long, default_value = "nps-auv-ii", value_name = "VEHICLE")]
    vehicle: String,
    /// Input history (SI units): a `time` column [s] and, for NPS AUV II, any of delta_r,
    /// delta_s, delta_bp, delta_bs [rad], n [rad/s], B [N]; for REMUS 100 the commands delta_r,
    /// delta_s [rad] and n [rad/s]. Each value holds until the next row.
    #[arg(long, value_name = "IN.csv")]
    input: PathBuf,
    /// Where to write the response (SI units, one row per output interval): time, the states
    /// (for REMUS 100 its actuators' own positions delta_r_actual, delta_s_actual, n_actual
    /// after the 12 of the vehicle), the inputs, shaft torque, power and thrust.
    #[arg(long, value_name = "OUT.csv")]
    out: PathBuf,
    /// The units of OUT.csv: si (the default) or display (angles in deg, their rates in deg/s,
    /// n in rpm, each such column named with its unit: `psi [deg]`).
    #[arg(long, value_name = "UNITS", default_value = "si", value_parser = ["si", "display"])]
    units: String,
    /// Start time [s] (default: the first time in the input).
    #[arg(long, value_name = "T")]
    start_time: Option<f64>,
    /// Stop time [s] (default: the last time in the input).
    #[arg(long, value_name = "T")]
    stop_time: Option<f64>,
    /// Internal RK4 step [s].
    #[arg(long, value_name = "H", default_value_t = DEFAULT_STEP)]
    step: f64,
    /// Output interval [s], a whole multiple of the step.
    #[arg(long, value_name = "DT", default_value_t = DEFAULT_INTERVAL)]
    interval: f64,
    /// Set an initial state (u=3.88) or a parameter (m=5500, propulsion=original,
    /// mass_matrix=mss, delta_s_max=15deg, current_speed=0.5). Repeatable. See `invsim params
    /// --vehicle VEHICLE`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Print nothing but errors.
    #[arg(long, short)]
    quiet: bool,
}

/// Apply `--set` items to the configuration and the initial state.
pub fn apply_sets(
    sets: &[String],
    cfg: &mut AuvConfig,
    x0: &mut State<f64>,
) -> Result<(), Box<dyn std::error::Error>> {
    for (name, value) in super::set_pairs(sets)? {
        let (name, value) = (name.as_str(), value.as_str());
        if let Some(i) = STATE_NAMES.iter().position(|s| *s == name) {
            x0[i] = invsim::units::parse_value(name, value)?;
        } else if AuvConfig::has_setting(name) {
            cfg.set(name, value)?;
        } else if RemusConfig::has_setting(name) {
            return Err(format!(
                "--set: '{name}' is a setting of REMUS 100 (--vehicle remus100), not of NPS AUV II; \
                 `invsim params` lists NPS AUV II's"
            )
            .into());
        } else {
            return Err(format!(
                "--set: unknown name '{name}'; valid names are the states {} and the settings {}",
                STATE_NAMES.join(", "),
                AuvConfig::setting_names().join(", ")
            )
            .into());
        }
    }
    Ok(())
}

pub fn run(a: ForwardArgs) -> Result<(), Box<dyn std::error::Error>> {
    match a.vehicle.parse::<Vehicle>()? {
        Vehicle::NpsAuv2 => run_nps(a),
        Vehicle::Remus100 => run_remus(a),
    }
}

/// Apply `--set` items to the REMUS 100's configuration and initial state.
fn apply_remus_sets(
    sets: &[String],
    cfg: &mut RemusConfig,
    x0: &mut SVector<f64, REMUS_STATES>,
) -> Result<(), Box<dyn std::error::Error>> {
    for (name, value) in super::set_pairs(sets)? {
        let (name, value) = (name.as_str(), value.as_str());
        if let Some(i) = REMUS_STATE_NAMES.iter().position(|s| *s == name) {
            x0[i] = invsim::units::parse_value(name, value)?;
        } else if RemusConfig::has_setting(name) {
            cfg.set(name, value)?;
        } else if AuvConfig::has_setting(name) {
            return Err(format!(
                "--set: '{name}' is a setting of NPS AUV II (--vehicle nps-auv-ii), not of REMUS 100; \
                 `invsim params --vehicle remus100` lists REMUS 100's"
            )
            .into());
        } else {
            return Err(format!(
                "--set: unknown name '{name}'; valid names are the states {} and the settings {}",
                REMUS_STATE_NAMES.join(", "),
                RemusConfig::setting_names().join(", ")
            )
            .into());
        }
    }
    Ok(())
}

/// The REMUS 100 on its commanded inputs (each 0 where the table has no column).
/// The forward run of `model` from `x0` under the input table of `a` (columns `names`,
/// `defaults` for a column the table lacks), over the table's span unless --start-time or
/// --stop-time say otherwise; with its wall time, settings and signal.
#[allow(clippy::type_complexity)]
fn run_table<M: Model<f64, NX, NU>, const NX: usize, const NU: usize>(
    a: &ForwardArgs,
    model: &M,
    names: &[&str; NU],
    defaults: &SVector<f64, NU>,
    x0: SVector<f64, NX>,
) -> Result<
    (
        Trajectory<NX, NU>,
        std::time::Duration,
        RunSettings,
        ZohTable<NU>,
    ),
    Box<dyn std::error::Error>,
> {
    let table = read_table(&a.input)?;
    let signal = input_signal(&table, names, defaults)?;
    let (t_first, t_last) = signal.span();
    let settings = RunSettings {
        start: a.start_time.unwrap_or(t_first),
        stop: a.stop_time.unwrap_or(t_last),
        step: a.step,
        interval: a.interval,
    };
    let clock = Instant::now();
    let traj = Forward {
        model,
        signal: &signal,
        settings,
    }
    .run(x0)?;
    Ok((traj, clock.elapsed(), settings, signal))
}

fn run_remus(a: ForwardArgs) -> Result<(), Box<dyn std::error::Error>> {
    let mut cfg = RemusConfig::default();
    let mut x0 = SVector::<f64, REMUS_STATES>::zeros();
    apply_remus_sets(&a.set, &mut cfg, &mut x0)?;
    let model = cfg.build()?;
    let defaults = SVector::<f64, REMUS_INPUTS>::zeros();
    let (traj, wall, settings, signal) = run_table(&a, &model, &REMUS_INPUT_NAMES, &defaults, x0)?;
    write_response(
        &a,
        &REMUS_STATE_NAMES,
        &REMUS_INPUT_NAMES,
        &REMUS_OUTPUT_NAMES,
        &traj,
    )?;
    if !a.quiet {
        let last = traj.samples.last().ok_or("no samples")?;
        print_run(&a, settings, last.t, traj.samples.len(), wall);
        println!(
            "  model: REMUS 100, L {} m, diam {} m, current {} m/s towards {:.1} deg; command n(0) = {:.1} rpm",
            cfg.coeffs.L,
            cfg.coeffs.diam,
            cfg.coeffs.current_speed,
            cfg.coeffs.current_direction.to_degrees(),
            signal.at(settings.start)[2] * 60.0 / (2.0 * std::f64::consts::PI)
        );
        print_final(&last.x);
        // The actuators sit at their limits where their states do (one output row each).
        let mut any = false;
        for (j, name) in REMUS_INPUT_NAMES.iter().enumerate() {
            let Some((i, lim)) = model.actuator_state(j) else {
                continue;
            };
            let rows = traj.samples.iter().filter(|s| s.x[i].abs() >= lim).count();
            if rows > 0 {
                any = true;
                println!(
                    "  {name} at its limit in {rows} of {} output rows (about {:.1} s)",
                    traj.samples.len(),
                    rows as f64 * settings.interval
                );
            }
        }
        if !any {
            println!("  no actuator reached a limit");
        }
    }
    Ok(())
}

/// The response table: time, states, inputs, further outputs (SI).
fn write_response<const NX: usize, const NU: usize>(
    a: &ForwardArgs,
    states: &[&str],
    inputs: &[&str],
    outputs: &[&str],
    traj: &invsim::simulation::Trajectory<NX, NU>,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut names: Vec<String> = vec!["time".into()];
    names.extend(states.iter().map(|s| s.to_string()));
    names.extend(inputs.iter().map(|s| s.to_string()));
    names.extend(outputs.iter().map(|s| s.to_string()));
    let mut rows: Vec<Vec<f64>> = traj
        .samples
        .iter()
        .map(|s| {
            let mut r = Vec::with_capacity(names.len());
            r.push(s.t);
            r.extend(s.x.iter());
            r.extend(s.u.iter());
            r.extend(s.y.iter());
            r
        })
        .collect();
    if a.units == "display" {
        names = invsim::case::display::to_display_units(&names, &mut rows, &[]);
    }
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    write_table(&a.out, &refs, rows.iter().map(|r| r.as_slice()))?;
    Ok(())
}

fn print_run(
    a: &ForwardArgs,
    settings: RunSettings,
    last: f64,
    rows: usize,
    wall: std::time::Duration,
) {
    println!(
        "forward run {} .. {last} s, step {} s, {rows} rows -> {} ({:.1} ms)",
        settings.start,
        settings.step,
        a.out.display(),
        wall.as_secs_f64() * 1e3
    );
}

/// The last row's velocities, position and attitude (the first 12 states of both vehicles).
fn print_final<const NX: usize>(x: &SVector<f64, NX>) {
    println!(
        "  final: u {:.4} m/s, v {:.4} m/s, w {:.4} m/s, x {:.2} m, y {:.2} m, z {:.2} m",
        x[0], x[1], x[2], x[6], x[7], x[8]
    );
    println!(
        "         phi {:.4} deg, theta {:.4} deg, psi {:.4} deg",
        x[9].to_degrees(),
        x[10].to_degrees(),
        x[11].to_degrees()
    );
}

/// NPS AUV II on its input table.
fn run_nps(a: ForwardArgs) -> Result<(), Box<dyn std::error::Error>> {
    let mut cfg = AuvConfig::default();
    let mut x0 = State::<f64>::zeros();
    apply_sets(&a.set, &mut cfg, &mut x0)?;
    let model = cfg.build()?;
    let mut defaults = SVector::<f64, 6>::zeros();
    defaults[5] = cfg.coeffs.W; // neutral buoyancy
    let (traj, wall, settings, signal) = run_table(&a, &model, &INPUT_NAMES, &defaults, x0)?;
    write_response(&a, &STATE_NAMES, &INPUT_NAMES, &OUTPUT_NAMES, &traj)?;

    if !a.quiet {
        let last = traj.samples.last().ok_or("no samples")?;
        print_run(&a, settings, last.t, traj.samples.len(), wall);
        println!(
            "  model: propulsion={}, mass_matrix={}; command n(0) = {:.1} rpm",
            cfg.propulsion,
            cfg.mass_matrix,
            signal.at(settings.start)[4] * 60.0 / (2.0 * std::f64::consts::PI)
        );
        print_final(&last.x);
        for (i, name) in INPUT_NAMES.iter().enumerate() {
            let t = traj.time_at_limit[i];
            if t > 0.0 {
                println!("  {name} at its limit for {t:.2} s");
            }
        }
        let any = traj
            .samples
            .iter()
            .any(|s| s.limits.iter().any(|l| *l != Limit::Free));
        if !any {
            println!("  no actuator reached a limit");
        }
    }
    Ok(())
}
