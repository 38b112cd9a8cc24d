//! The cost of the plant path: the inverse simulation of case 5.2a on the built-in model and on
//! NpsAuv.fmu as a Model Exchange plant (the same RK4, loop law and kernel, here behind the FMI
//! calls), alternated, best of twenty each:
//! `cargo run --release --example plant_overhead -- fmu/NpsAuv.fmu` (export the FMUs first with
//! a release build: `invsim export --out fmu`). Prints each run's time, the derivative
//! evaluations the plant served (and the SetReal calls among them), and the overhead per evaluation (an RK4 stage).

use invsim::case::Case;
use invsim::plant::model::plant_inverter;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let fmu = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "fmu/NpsAuv.fmu".into());
    let fmu = std::path::Path::new(&fmu).canonicalize()?;
    let built_in = Case::load("paper-5.2a")?;
    let mut text: serde_json::Value =
        serde_json::from_str(invsim::case::builtin::text("paper-5.2a").ok_or("no case")?)?;
    text["name"] = "npsauv-plant-5.2a".into();
    text["plant"] = serde_json::json!({
        "fmu": fmu.display().to_string(),
        "limits": {"n": "1500rpm", "delta_r": "20deg", "delta_s": "20deg"},
    });
    let plant_case = Case::parse(&text.to_string(), "plant.json")?;
    let inv = built_in.inverter()?;
    let (pinv, info) = plant_inverter(&plant_case)?;
    let (mut best_b, mut best_p) = (f64::INFINITY, f64::INFINITY);
    let (mut calls, mut sets) = (0, 0);
    for _ in 0..20 {
        let c = Instant::now();
        inv.run()?;
        best_b = best_b.min(c.elapsed().as_secs_f64());
        let (before, sets_before) = (pinv.model.calls(), pinv.model.input_sets());
        let c = Instant::now();
        pinv.run()?;
        best_p = best_p.min(c.elapsed().as_secs_f64());
        calls = pinv.model.calls() - before;
        sets = pinv.model.input_sets() - sets_before;
    }
    println!("paper-5.2a, 6000 RK4 steps, best of 20 (trim and run)");
    println!("  built-in model:              {:8.2} ms", best_b * 1e3);
    println!(
        "  plant {} ({} states):    {:8.2} ms, {calls} derivative evaluations, {sets} SetReal",
        info.model_name,
        info.nx,
        best_p * 1e3
    );
    println!(
        "  overhead per evaluation (an RK4 stage): {:.2} us (ratio {:.2})",
        (best_p - best_b) / calls as f64 * 1e6,
        best_p / best_b
    );
    Ok(())
}
