//! `invsim forward`: drive the forward model with an input table and write its response.

use clap::Args;
use invsim::io::csv::{read_table, write_table};
use invsim::io::inputs::input_signal;
use invsim::model::auv::{INPUT_NAMES, OUTPUT_NAMES, STATE_NAMES, State};
use invsim::model::{AuvConfig, Limit};
use invsim::simulation::forward::{DEFAULT_INTERVAL, DEFAULT_STEP};
use invsim::simulation::{Forward, InputSignal, RunSettings};
use nalgebra::SVector;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct ForwardArgs {
    /// Input history: a `time` column [s] and any of delta_r, delta_s, delta_bp, delta_bs [rad],
    /// n [rad/s], B [N]; each value holds until the next row.
    #[arg(long, value_name = "IN.csv")]
    input: PathBuf,
    /// Where to write the response (one row per output interval).
    #[arg(long, value_name = "OUT.csv")]
    out: PathBuf,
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
    /// mass_matrix=mss, delta_s_max=15deg). Repeatable. See `invsim params`.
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
    let mut cfg = AuvConfig::default();
    let mut x0 = State::<f64>::zeros();
    apply_sets(&a.set, &mut cfg, &mut x0)?;
    let model = cfg.build()?;
    let mut defaults = SVector::<f64, 6>::zeros();
    defaults[5] = cfg.coeffs.W; // neutral buoyancy
    let table = read_table(&a.input)?;
    let signal = input_signal(&table, &INPUT_NAMES, &defaults)?;
    let (t_first, t_last) = signal.span();
    let settings = RunSettings {
        start: a.start_time.unwrap_or(t_first),
        stop: a.stop_time.unwrap_or(t_last),
        step: a.step,
        interval: a.interval,
    };
    let clock = Instant::now();
    let traj = Forward {
        model: &model,
        signal: &signal,
        settings,
    }
    .run(x0)?;
    let wall = clock.elapsed();

    let mut names: Vec<&str> = vec!["time"];
    names.extend(STATE_NAMES);
    names.extend(INPUT_NAMES);
    names.extend(OUTPUT_NAMES);
    let rows: Vec<Vec<f64>> = traj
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
    write_table(&a.out, &names, rows.iter().map(|r| r.as_slice()))?;

    if !a.quiet {
        let last = traj.samples.last().ok_or("no samples")?;
        println!(
            "forward run {} .. {} s, step {} s, {} rows -> {} ({:.1} ms)",
            settings.start,
            last.t,
            settings.step,
            traj.samples.len(),
            a.out.display(),
            wall.as_secs_f64() * 1e3
        );
        println!(
            "  model: propulsion={}, mass_matrix={}; command n(0) = {:.1} rpm",
            cfg.propulsion,
            cfg.mass_matrix,
            signal.at(settings.start)[4] * 60.0 / (2.0 * std::f64::consts::PI)
        );
        let x = &last.x;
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
