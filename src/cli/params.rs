//! `invsim params`: the parameter table of a vehicle (name, default, unit, description); with
//! `--case`, the settings of that case by the names `--set`, the case file and its inverse FMU
//! share.

use clap::Args;
use invsim::case::Vehicle;
use invsim::model::auv::{INPUT_NAMES, INPUT_UNITS, STATE_NAMES, STATE_UNITS};
use invsim::model::params::COEFF_INFO;
use invsim::model::remus100::config::RemusConfig;
use invsim::model::remus100::{REMUS_INFO, REMUS_STATE_NAMES, REMUS_STATE_UNITS};
use invsim::model::{AuvConfig, MassMatrixKind, Propulsion};

#[derive(Args, Debug)]
pub struct ParamsArgs {
    /// The vehicle whose parameters to list: nps-auv-ii (NPS AUV II, the default) or remus100
    /// (REMUS 100: every dimension and coefficient of Fossen's model, so any torpedo-shaped AUV
    /// is a set of these).
    #[arg(long, value_name = "VEHICLE")]
    vehicle: Option<String>,
    /// List the settings of this case (a built-in case or a case file) with the case's values
    /// and units: the parameters of its inverse FMU (`invsim export --case CASE`), which
    /// `invsim inverse CASE --set NAME=VALUE` takes by the same names.
    #[arg(long, value_name = "CASE")]
    case: Option<String>,
}

/// The case's settings: every parameter of its inverse FMU.
fn case_settings(name: &str) -> Result<(), Box<dyn std::error::Error>> {
    use invsim::fmi::variables::{Causality, Value};
    let case = invsim::case::Case::load(name)?;
    if case.file.vehicle == Vehicle::Remus100 {
        return remus_case_settings(&case);
    }
    // A plant case's inverse FMU has its own table (the plant's variables, opened from its FMU).
    let d = if case.file.plant.is_some() {
        let text = invsim::export::inverse_table::case_text(&case);
        invsim::export::plant_table::described_for(&text, &case.dir)?
    } else {
        invsim::export::inverse_table::described_for_case(&case)?
    };
    println!(
        "# {} ({}): settings by name (--set NAME=VALUE, the FMU parameter of the same name)",
        case.file.name, case.file.description
    );
    for v in d
        .info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let start = match &v.start {
            Value::Real(x) => format!("{x:?}"),
            Value::Integer(k) => k.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(t) => format!("\"{t}\""),
        };
        println!(
            "{:<24} {:>22} {:<10} {}",
            v.name,
            start,
            v.unit.as_deref().unwrap_or(""),
            v.description
        );
    }
    let inputs: Vec<&str> = d
        .info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    if !inputs.is_empty() {
        println!(
            "\n# FMU inputs (external references): {}",
            inputs.join(", ")
        );
    }
    Ok(())
}

/// A REMUS 100 case's settings: its loops' and run's, then the model's with the case's values
/// (REMUS 100 has no inverse FMU yet).
fn remus_case_settings(case: &invsim::case::Case) -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "# {} ({}): settings by name (--set NAME=VALUE)",
        case.file.name, case.file.description
    );
    for name in case.case_setting_names() {
        println!("{name}");
    }
    print_remus_table(
        &case.remus,
        "# REMUS 100 model parameters, with this case's values",
    );
    Ok(())
}

/// The REMUS 100's states and parameters (values from `cfg`).
fn print_remus_table(cfg: &RemusConfig, title: &str) {
    let w = REMUS_INFO
        .iter()
        .map(|p| p.name.len())
        .chain(REMUS_STATE_NAMES.iter().map(|n| n.len()))
        .max()
        .unwrap_or(16);
    println!("# Initial states (--set NAME=VALUE; default 0: at rest, the actuators too)");
    for (n, u) in REMUS_STATE_NAMES.iter().zip(REMUS_STATE_UNITS) {
        println!("{n:<w$} {:>12} {u}", 0.0);
    }
    println!("\n{title}; SI, the mass, inertia and added mass follow from L and diam");
    for p in REMUS_INFO {
        let v = cfg.coeffs.get(p.name).unwrap_or(p.default);
        let shown = match p.unit {
            "rad" => format!(" ({} deg)", super::sweep::tick_free(v.to_degrees())),
            "rad/s" => format!(
                " ({} rpm)",
                super::sweep::tick_free(v * 30.0 / std::f64::consts::PI)
            ),
            _ => String::new(),
        };
        println!(
            "{:<w$} {:>12} {:<6} {}{shown}",
            p.name,
            format!("{v:.6}")
                .trim_end_matches('0')
                .trim_end_matches('.'),
            p.unit,
            p.description
        );
    }
}

pub fn run(a: ParamsArgs) -> Result<(), Box<dyn std::error::Error>> {
    if let Some(name) = &a.case {
        return case_settings(name);
    }
    let vehicle = match &a.vehicle {
        Some(v) => v.parse::<Vehicle>()?,
        None => Vehicle::NpsAuv2,
    };
    if vehicle == Vehicle::Remus100 {
        print_remus_table(
            &RemusConfig::default(),
            "# REMUS 100 model parameters (docs/remus100.md)",
        );
        return Ok(());
    }
    // One column width for every section: the longest name.
    let w = STATE_NAMES
        .iter()
        .map(|n| n.len())
        .chain(AuvConfig::limit_names().iter().map(|n| n.len()))
        .chain(COEFF_INFO.iter().map(|p| p.name.len()))
        .max()
        .unwrap_or(16)
        .max("mass_matrix".len());
    println!("# Initial states (--set NAME=VALUE; default 0)");
    for (n, u) in STATE_NAMES.iter().zip(STATE_UNITS) {
        println!("{n:<w$} {:>12} {u}", 0.0);
    }
    println!("\n# Options");
    println!(
        "{:<w$} {:>12} one of {}",
        "propulsion",
        Propulsion::default(),
        Propulsion::NAMES.join(", ")
    );
    println!(
        "{:<w$} {:>12} one of {}",
        "mass_matrix",
        MassMatrixKind::default(),
        MassMatrixKind::NAMES.join(", ")
    );
    println!(
        "\n# Actuator limits (SI, and in the unit they are usually given in; rate_max and dead_zone: 0 = off)"
    );
    let cfg = AuvConfig::default();
    for name in AuvConfig::limit_names() {
        let i = INPUT_NAMES
            .iter()
            .position(|n| name.starts_with(&format!("{n}_")))
            .unwrap_or(0);
        let a = &cfg.actuators;
        let (v, unit) = if name.ends_with("_rate_max") {
            (
                a.rate_max[i],
                format!("{}/s", INPUT_UNITS[i]).replace("rad/s/s", "rad/s2"),
            )
        } else if name.ends_with("_dead_zone") {
            (a.dead_zone[i], INPUT_UNITS[i].to_string())
        } else {
            (a.max[i], INPUT_UNITS[i].to_string())
        };
        // The same display unit as the FMUs declare (deg, rpm, rpm/s).
        let shown = invsim::export::tables::display_unit(&name, &unit).and_then(|d| {
            invsim::units::display_units(&unit)
                .iter()
                .find(|(n, _)| *n == d)
                .map(|(n, f)| format!(" ({} {n})", super::sweep::tick_free(v * f)))
        });
        println!("{name:<w$} {v:>12.6} {unit}{}", shown.unwrap_or_default());
    }
    println!("\n# Model parameters (docs/model.md)");
    for p in COEFF_INFO {
        println!(
            "{:<w$} {:>12} {:<6} {}",
            p.name, p.default, p.unit, p.description
        );
    }
    Ok(())
}
