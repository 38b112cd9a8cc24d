//! The paper's method against output-rate feedback (its suggested remedy) on the two manoeuvres
//! that saturate: `cargo run --release --example rate_feedback [OUT.png]`. Prints, per case, the
//! looped angle actuator's saturation intervals, its largest rate, the angle's largest tracking
//! error, the replay deviation with the inputs held over 0.1 s, limit-to-limit swings and the
//! cost of a run; draws both stern-plane and both rudder histories into one figure (default
//! examples/rate-feedback.png).

use invsim::case::Case;
use invsim::inverse::{InverseRun, replay};
use invsim::report::plot::{Line, Panel, render};
use std::time::Instant;

struct Row {
    run: InverseRun<12, 6>,
    ms: f64,
}

fn load(name: &str, set: &[(&str, &str)]) -> Result<Case, Box<dyn std::error::Error>> {
    let mut case = Case::load(name)?;
    for (k, v) in set {
        case.set(k, v)?;
    }
    Ok(case)
}

fn run(case: &Case) -> Result<Row, Box<dyn std::error::Error>> {
    let inv = case.inverter()?;
    // The cost of a run: the best of three.
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let c = Instant::now();
        let r = inv.run()?;
        best = best.min(c.elapsed().as_secs_f64() * 1e3);
        out = Some(r);
    }
    let run = out.ok_or("no run")?;
    Ok(Row { run, ms: best })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/rate-feedback.png".into());
    let deg = 180.0 / std::f64::consts::PI;
    println!(
        "| case | actuator | intervals at its limit [s] | largest rate [deg/s] | largest angle error [deg] | replay, 0.1 s hold [deg] | swings | run [ms] |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut histories = Vec::new();
    // The last two: with a stern-plane rate limit, as a real actuator has (not the paper's).
    let limited: &[(&str, &str)] = &[("delta_s_rate_max", "60deg")];
    for (name, set, actuator, lp) in [
        ("paper-5.1b", &[][..], 1usize, 2usize),
        ("paper-5.1b-rate", &[], 1, 2),
        ("paper-5.2b", &[], 0, 1),
        ("paper-5.2b-rate", &[], 0, 1),
        ("paper-5.1b", limited, 1, 2),
        ("paper-5.1b-rate", limited, 1, 2),
    ] {
        let case = load(name, set)?;
        let inv = case.inverter()?;
        let r = run(&case)?;
        let rate = r
            .run
            .step_times
            .windows(2)
            .zip(r.run.step_inputs.windows(2))
            .filter(|(t, _)| t[1] > t[0])
            .map(|(t, u)| (u[1][actuator] - u[0][actuator]).abs() / (t[1] - t[0]))
            .fold(0.0, f64::max);
        let err = r.run.errors.iter().map(|e| e[lp].abs()).fold(0.0, f64::max);
        let rep = replay(&inv.model, &inv.loops, &r.run, inv.settings, true)?;
        let iv: Vec<String> = r.run.at_limit[actuator]
            .iter()
            .map(|(a, b)| format!("{a:.2}-{b:.2}"))
            .collect();
        let label = if set.is_empty() {
            name.to_string()
        } else {
            format!("{name}, delta_s_rate_max 60 deg/s")
        };
        println!(
            "| {label} | {} | {} | {:.1} | {:.3} | {:.4} | {} | {:.1} |",
            ["delta_r", "delta_s"][actuator],
            if iv.is_empty() {
                "none".to_string()
            } else {
                iv.join(", ")
            },
            rate * deg,
            err * deg,
            rep.errors[lp].max_vs_inverse * deg,
            r.run.swings.len(),
            r.ms
        );
        histories.push((name, actuator, r.run));
    }
    let t: Vec<f64> = histories[0].2.samples.iter().map(|s| s.t).collect();
    let line = |i: usize, label: &str| Line {
        label: label.into(),
        values: histories[i]
            .2
            .samples
            .iter()
            .map(|s| s.u[histories[i].1] * deg)
            .collect(),
        secondary: false,
        limit: false,
    };
    let limit = |v: f64| Line {
        label: format!("limit {v:+.0} deg"),
        values: vec![v; t.len()],
        secondary: true,
        limit: true,
    };
    let panels = [
        Panel {
            title: "Pop-up at 60 deg peak pitch (5.1b): stern plane".into(),
            y_label: "delta_s [deg]".into(),
            lines: vec![
                line(0, "paper's method (P)"),
                line(1, "with output-rate feedback"),
                limit(20.0),
                limit(-20.0),
            ],
            ..Panel::default()
        },
        Panel {
            title: "Side-step at 1 m/s (5.2b): rudder".into(),
            y_label: "delta_r [deg]".into(),
            lines: vec![
                line(2, "paper's method (P)"),
                line(3, "with output-rate feedback"),
                limit(20.0),
                limit(-20.0),
            ],
            ..Panel::default()
        },
        Panel {
            title: "5.1b with a 60 deg/s stern-plane rate limit".into(),
            y_label: "delta_s [deg]".into(),
            lines: vec![
                line(4, "paper's method (P)"),
                line(5, "with output-rate feedback"),
                limit(20.0),
                limit(-20.0),
            ],
            ..Panel::default()
        },
    ];
    render(
        std::path::Path::new(&out),
        "Paper's P loops vs output-rate feedback",
        "time [s]",
        &t,
        &panels,
        1,
    )?;
    println!("{out}");
    Ok(())
}
