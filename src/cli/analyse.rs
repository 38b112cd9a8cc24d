//! `invsim analyse` (closed-loop eigenvalues, step and gain advice) and `invsim pairing` (RGA).

use clap::Args;
use invsim::analysis::linear::stepper_at;
use invsim::analysis::pairing::pairing;
use invsim::analysis::stability::{Analysis, analyse_for};
use invsim::case::{Case, input_index, state_index};
use invsim::model::AuvConfig;
use invsim::model::auv::{INPUT_NAMES, STATE_NAMES};

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct AnalyseArgs {
    /// A built-in case or a case file.
    #[arg(value_name = "CASE")]
    case: String,
    /// Linearise at this time of the run [s] (default: the start, the closed-loop trim).
    #[arg(long, value_name = "T", default_value_t = 0.0)]
    at: f64,
    /// Internal step to judge stability for [s] (default: the case's).
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// Override anything in the case, as for `invsim inverse`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// The damping to suggest output-rate gains for (angle and position loops).
    #[arg(long, value_name = "ZETA", default_value_t = invsim::analysis::stability::DEFAULT_DAMPING)]
    damping: f64,
    /// Print JSON: {"eigenvalues": [[re, im], ...], "max_stable_step": s, "max_stable_gain": {...},
    /// "rate": {"loopK": {"suggested": .., "max_stable": .., ...}}}.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct PairingArgs {
    /// Straight-run speed of the trim [m/s].
    #[arg(long, value_name = "V", default_value_t = 3.0)]
    speed: f64,
    /// Frequency [rad/s] (default 0: steady state; rates have no useful steady-state gain).
    #[arg(long, value_name = "W", default_value_t = 0.0)]
    frequency: f64,
    /// Outputs to pair (default: u,theta,r at steady state, u,theta,psi at a frequency).
    #[arg(long, value_delimiter = ',')]
    outputs: Option<Vec<String>>,
    /// Actuators to pair.
    #[arg(long, value_delimiter = ',', default_value = "n,delta_s,delta_r")]
    inputs: Vec<String>,
    /// Model parameters (as for `invsim forward`).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
}

/// Load a case with `--set` overrides.
pub fn load_case(
    name: &str,
    sets: &[String],
    step: Option<f64>,
) -> Result<Case, Box<dyn std::error::Error>> {
    let mut case = Case::load(name)?;
    super::apply_sets(&mut case, sets)?;
    if let Some(h) = step {
        case.file.step = h;
    }
    Ok(case)
}

/// Analyse a case at time `at`.
pub fn analyse_case(case: &Case, at: f64) -> Result<Analysis, Box<dyn std::error::Error>> {
    analyse_case_for(case, at, invsim::analysis::stability::DEFAULT_DAMPING)
}

/// [`analyse_case`], suggesting rate gains for `damping`.
pub fn analyse_case_for(
    case: &Case,
    at: f64,
    damping: f64,
) -> Result<Analysis, Box<dyn std::error::Error>> {
    if case.file.plant.is_some() {
        // A plant FMU: the same analysis, its Jacobians by central differences.
        let (inv, _) = invsim::import::plant::plant_inverter(case)?;
        let s = stepper_at(&inv, at)?;
        return Ok(analyse_for(&inv, &s, at, case.file.step, damping)?);
    }
    let inv = case.inverter()?;
    let s = stepper_at(&inv, at)?;
    Ok(analyse_for(&inv, &s, at, case.file.step, damping)?)
}

pub fn run_analyse(a: AnalyseArgs) -> Result<(), Box<dyn std::error::Error>> {
    if !(a.damping.is_finite() && a.damping > 0.0) {
        return Err(format!(
            "--damping {}: expected a damping ratio > 0 (0.7 is usual)",
            a.damping
        )
        .into());
    }
    let case = load_case(&a.case, &a.set, a.step)?;
    let an = analyse_case_for(&case, a.at, a.damping)?;
    let loops = &case.file.loops;
    if a.json {
        let gains: serde_json::Map<String, serde_json::Value> = an
            .max_stable_gain
            .iter()
            .enumerate()
            .map(|(k, g)| {
                (
                    format!("loop{}", k + 1),
                    g.map_or(serde_json::Value::Null, serde_json::Value::from),
                )
            })
            .collect();
        let v = serde_json::json!({
            "case": case.file.name,
            "time": an.time,
            "step": an.step,
            "eigenvalues": an.eigenvalues.iter().map(|l| [l.re, l.im]).collect::<Vec<_>>(),
            "max_stable_step": an.max_stable_step,
            "max_stable_gain": gains,
            "unstable_modes": an.unstable_modes.iter().map(|l| [l.re, l.im]).collect::<Vec<_>>(),
            "saturated": an.saturated.iter().enumerate().map(|(k, b)| (format!("loop{}", k + 1), serde_json::Value::from(*b))).collect::<serde_json::Map<_, _>>(),
            "rate": an.rate.iter().enumerate().filter_map(|(k, r)| r.as_ref().map(|r| (
                format!("loop{}", k + 1),
                serde_json::json!({
                    "damping": r.damping,
                    "natural_frequency": r.natural_frequency,
                    "present_rate_gain": loops[k].rate_gain,
                    "present_damping": r.present_damping,
                    "suggested": r.suggested,
                    "suggested_stable": r.suggested_stable,
                    "max_stable": r.max_stable,
                }),
            ))).collect::<serde_json::Map<_, _>>(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "{}: closed loop linearised at t = {} s, internal step {} s",
        case.file.name, an.time, an.step
    );
    println!("  fastest eigenvalues [1/s] and the loop that moves each most:");
    for (l, k) in &an.fastest {
        let who = k.map_or("no loop (open-loop dynamics)".to_string(), |k| {
            format!(
                "loop {} ({} -> {}, gain {})",
                k + 1,
                loops[k].output,
                loops[k].actuator,
                loops[k].gain
            )
        });
        println!(
            "    {:>12.4} {:+.4}i   |lambda h| = {:.3}   {who}",
            l.re,
            l.im,
            l.norm() * an.step
        );
    }
    match an.max_stable_step {
        Some(h) => println!(
            "  largest stable RK4 step: {h:.5} s ({})",
            if h >= an.step {
                "the step is stable"
            } else {
                "THE STEP IS UNSTABLE"
            }
        ),
        None => println!("  no eigenvalue limits the RK4 step"),
    }
    for (k, g) in an.max_stable_gain.iter().enumerate() {
        let l = &loops[k];
        if an.saturated[k] {
            println!(
                "  loop {} ({} -> {}): {} sits at a limit at t = {} s: the loop is open there and \
                 feeds nothing back, so no gain bound applies (analyse another time with --at)",
                k + 1,
                l.output,
                l.actuator,
                l.actuator,
                an.time
            );
            continue;
        }
        match g {
            Some(g) if *g == 0.0 => println!(
                "  loop {} ({} -> {}): no gain is stable while the other loops stay as they are",
                k + 1,
                l.output,
                l.actuator
            ),
            Some(g) => println!(
                "  loop {} ({} -> {}): gain {} of a largest stable {:.4e} at h = {} s{}",
                k + 1,
                l.output,
                l.actuator,
                l.gain,
                g,
                an.step,
                if l.gain > *g {
                    "  <- UNSTABLE: reduce the gain or the step"
                } else {
                    ""
                }
            ),
            None => println!(
                "  loop {} ({} -> {}): gain {} stable up to at least 1e4 times",
                k + 1,
                l.output,
                l.actuator,
                l.gain
            ),
        }
    }
    for (k, r) in an.rate.iter().enumerate() {
        let Some(r) = r else { continue };
        if an.saturated[k] {
            continue;
        }
        let l = &loops[k];
        let max = match r.max_stable {
            Some(0.0) => "no rate gain is stable at this step".to_string(),
            Some(m) => format!("largest stable {m:.4}"),
            None => "stable up to at least 1e4 times that".to_string(),
        };
        println!(
            "  loop {} ({} -> {}): natural frequency {:.3} rad/s, damping {:.2} with rate gain {}; \
             rate gain {:.4} for damping {} ({} at h = {} s; {max}; --set loop{}_rate_gain={:.4})",
            k + 1,
            l.output,
            l.actuator,
            r.natural_frequency,
            r.present_damping,
            l.rate_gain,
            r.suggested,
            r.damping,
            if r.suggested_stable {
                "stable"
            } else {
                "UNSTABLE"
            },
            an.step,
            k + 1,
            r.suggested
        );
    }
    if !an.unstable_modes.is_empty() {
        println!(
            "  physically unstable modes: {:?}",
            an.unstable_modes
                .iter()
                .map(|l| (l.re, l.im))
                .collect::<Vec<_>>()
        );
    }
    Ok(())
}

pub fn run_pairing(a: PairingArgs) -> Result<(), Box<dyn std::error::Error>> {
    let mut cfg = AuvConfig::default();
    for (n, v) in super::set_pairs(&a.set)? {
        cfg.set(&n, &v)?;
    }
    let model = cfg.build()?;
    let outs: Vec<String> = a.outputs.clone().unwrap_or_else(|| {
        if a.frequency > 0.0 {
            vec!["u".into(), "theta".into(), "psi".into()]
        } else {
            vec!["u".into(), "theta".into(), "r".into()]
        }
    });
    let outputs: Vec<usize> = outs
        .iter()
        .map(|o| state_index(o))
        .collect::<Result<_, _>>()?;
    let inputs: Vec<usize> = a
        .inputs
        .iter()
        .map(|i| input_index(i))
        .collect::<Result<_, _>>()?;
    let p = pairing(&model, a.speed, a.frequency, &outputs, &inputs)?;
    let what = if a.frequency > 0.0 {
        format!("at {} rad/s", a.frequency)
    } else {
        "at steady state".into()
    };
    println!(
        "Pairing of the NPS AUV II on a straight run at {} m/s, {what}:",
        a.speed
    );
    let header: Vec<String> = inputs
        .iter()
        .map(|&j| format!("{:>22}", INPUT_NAMES[j]))
        .collect();
    println!("  gain |G|        {}", header.join(""));
    for (i, &o) in outputs.iter().enumerate() {
        let row: Vec<String> = (0..inputs.len())
            .map(|j| format!("{:>22.4e}", p.gain[(i, j)].norm()))
            .collect();
        println!("  {:<14}{}", STATE_NAMES[o], row.join(""));
    }
    println!("  RGA (re, im)    {}", header.join(""));
    for (i, &o) in outputs.iter().enumerate() {
        let row: Vec<String> = (0..inputs.len())
            .map(|j| {
                format!(
                    "{:>22}",
                    format!("{:.3} {:+.3}i", p.rga[(i, j)].re, p.rga[(i, j)].im)
                )
            })
            .collect();
        println!("  {:<14}{}", STATE_NAMES[o], row.join(""));
    }
    println!("  recommended pairs:");
    for e in &p.explanation {
        println!("    {e}");
    }
    Ok(())
}
