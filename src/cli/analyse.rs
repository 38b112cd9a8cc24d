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

/// The analysis of a case at time `at`, suggesting rate gains for `damping` (a plant FMU's
/// case too).
pub fn analyse_case_for(
    case: &Case,
    at: f64,
    damping: f64,
) -> Result<Analysis, Box<dyn std::error::Error>> {
    if case.file.plant.is_some() {
        // A plant FMU: the same analysis, its Jacobians by central differences.
        let (inv, _) = invsim::plant::model::plant_inverter(case)?;
        let s = stepper_at(&inv, at)?;
        return Ok(analyse_for(&inv, &s, at, case.file.step, damping)?);
    }
    invsim::case::run::analyse_vehicle_case(case, at, damping)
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
    for line in invsim::case::advice::advice_lines(&case, &an) {
        println!("{line}");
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
