//! Feedback against Newton inverse simulation on every paper case:
//! `cargo run --release --example compare_methods`. Prints wall time, the largest error of each
//! required output at the output times, the replay error with the inputs held over each 0.1 s
//! interval (as an FMI master would), and the Newton intervals that could not meet their
//! requirement (an actuator at its limit).

use invsim::case::{Case, builtin};
use invsim::inverse::newton::newton_inverse;
use invsim::inverse::replay;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "{:<12} {:>9} {:>9} {:>12} {:>12} {:>12} {:>12} {:>8} {:>6}",
        "case",
        "fb ms",
        "newton ms",
        "fb err",
        "newton err",
        "fb replay",
        "nt replay",
        "failed",
        "iter"
    );
    for name in builtin::NAMES.iter().filter(|n| !n.contains("sweep")) {
        let case = Case::load(name)?;
        let inv = case.inverter()?;
        let trim = inv.trim()?;
        let c = Instant::now();
        let fb = inv.run_from(trim.clone())?;
        let t_fb = c.elapsed().as_secs_f64() * 1e3;
        let c = Instant::now();
        let nt = newton_inverse(&inv, trim)?;
        let t_nt = c.elapsed().as_secs_f64() * 1e3;
        // The largest error relative to each output's requirement range, over all loops.
        let worst = |errs: &Vec<Vec<f64>>, refs: &Vec<Vec<f64>>| {
            (0..inv.loops.len())
                .map(|k| {
                    let e = errs.iter().map(|r| r[k].abs()).fold(0.0, f64::max);
                    let span = refs
                        .iter()
                        .map(|r| r[k].abs())
                        .fold(0.0, f64::max)
                        .max(1e-3);
                    e / span
                })
                .fold(0.0, f64::max)
        };
        let rep =
            |r: &invsim::inverse::InverseRun<12, 6>| -> Result<f64, Box<dyn std::error::Error>> {
                let rp = replay(&inv.model, &inv.loops, r, inv.settings, true)?;
                Ok(rp
                    .errors
                    .iter()
                    .map(|e| e.max_vs_reference)
                    .fold(0.0, f64::max))
            };
        let iters =
            nt.iterations.iter().map(|&i| i as f64).sum::<f64>() / nt.iterations.len() as f64;
        println!(
            "{:<12} {:>9.1} {:>9.1} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e} {:>8} {:>6.2}",
            name,
            t_fb,
            t_nt,
            worst(&fb.errors, &fb.references),
            worst(&nt.run.errors, &nt.run.references),
            rep(&fb)?,
            rep(&nt.run)?,
            nt.failures.len(),
            iters
        );
    }
    Ok(())
}
