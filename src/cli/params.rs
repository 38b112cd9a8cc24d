//! `invsim params`: the parameter table (name, default, unit, description).

use clap::Args;
use invsim::model::auv::{INPUT_NAMES, INPUT_UNITS, STATE_NAMES, STATE_UNITS};
use invsim::model::params::COEFF_INFO;
use invsim::model::{AuvConfig, MassMatrixKind, Propulsion};

#[derive(Args, Debug)]
pub struct ParamsArgs {}

pub fn run(_a: ParamsArgs) -> Result<(), Box<dyn std::error::Error>> {
    println!("# Initial states (--set NAME=VALUE; default 0)");
    for (n, u) in STATE_NAMES.iter().zip(STATE_UNITS) {
        println!("{n:<16} {:>12} {u}", 0.0);
    }
    println!("\n# Options");
    println!(
        "{:<16} {:>12} one of {}",
        "propulsion",
        Propulsion::default(),
        Propulsion::NAMES.join(", ")
    );
    println!(
        "{:<16} {:>12} one of {}",
        "mass_matrix",
        MassMatrixKind::default(),
        MassMatrixKind::NAMES.join(", ")
    );
    println!("\n# Actuator limits (rate_max and dead_zone: 0 = off)");
    let cfg = AuvConfig::default();
    for name in AuvConfig::limit_names() {
        let i = INPUT_NAMES
            .iter()
            .position(|n| name.starts_with(&format!("{n}_")))
            .unwrap_or(0);
        let a = &cfg.actuators;
        let (v, unit) = if name.ends_with("_rate_max") {
            (a.rate_max[i], format!("{}/s", INPUT_UNITS[i]))
        } else if name.ends_with("_dead_zone") {
            (a.dead_zone[i], INPUT_UNITS[i].to_string())
        } else {
            (a.max[i], INPUT_UNITS[i].to_string())
        };
        println!("{name:<16} {v:>12.6} {unit}");
    }
    println!("\n# Model parameters (model.md)");
    for p in COEFF_INFO {
        println!(
            "{:<16} {:>12} {:<6} {}",
            p.name, p.default, p.unit, p.description
        );
    }
    Ok(())
}
