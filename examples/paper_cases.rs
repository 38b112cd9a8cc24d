//! Run every built-in paper case and print its key figures: `cargo run --release --example paper_cases`.

use invsim::case::{Case, builtin};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for name in builtin::NAMES {
        let case = Case::load(name)?;
        let inv = case.inverter()?;
        let t0 = std::time::Instant::now();
        let run = inv.run()?;
        let wall = t0.elapsed().as_secs_f64() * 1e3;
        let s0 = &run.samples[0];
        let rpm = 60.0 / (2.0 * std::f64::consts::PI);
        let max_n = run.samples.iter().map(|s| s.u[4]).fold(f64::MIN, f64::max);
        let max_ds = run.samples.iter().map(|s| s.u[1].abs()).fold(0.0, f64::max);
        let max_dr = run.samples.iter().map(|s| s.u[0].abs()).fold(0.0, f64::max);
        let min_z = run.samples.iter().map(|s| s.x[8]).fold(f64::MAX, f64::min);
        let max_y = run.samples.iter().map(|s| s.x[7].abs()).fold(0.0, f64::max);
        println!(
            "{name:<16} n0 {:7.1} rpm  max n {:7.1} rpm  max|ds| {:5.2} deg  max|dr| {:5.2} deg  rise {:6.2} m  max|y| {:6.2} m  ({wall:.1} ms)",
            s0.u[4] * rpm,
            max_n * rpm,
            max_ds.to_degrees(),
            max_dr.to_degrees(),
            s0.x[8] - min_z,
            max_y
        );
        for (i, iv) in run.at_limit.iter().enumerate() {
            if !iv.is_empty() {
                let total: f64 = iv.iter().map(|(a, b)| b - a).sum();
                println!(
                    "    {} at a limit {:.2} s in all, first from {:.2} s ({} intervals)",
                    invsim::model::INPUT_NAMES[i],
                    total,
                    iv[0].0,
                    iv.len()
                );
            }
        }
    }
    Ok(())
}
