//! `invsim sweep`: a full-factorial sweep of a case over one or more settings on all cores
//! (rayon), one row of summary figures per manoeuvre, and an envelope plot.

use super::inverse::{display, run_case};
use clap::Args;
use invsim::case::Case;
use invsim::io::csv::write_table;
use invsim::report::plot::{Line, Panel, render};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// A built-in case or a case file.
    #[arg(value_name = "CASE")]
    case: String,
    /// A setting to vary, as `--set` names it: NAME=START:STOP:COUNT (values in SI or with a
    /// unit: loop3_peak=10deg:60deg:6). Repeatable: the grid is full factorial.
    #[arg(long, value_name = "NAME=START:STOP:COUNT", required = true)]
    vary: Vec<String>,
    /// Fixed overrides, as for `invsim inverse`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Results, one row per grid point.
    #[arg(long, value_name = "OUT.csv")]
    out: Option<PathBuf>,
    /// Envelope plot of --figure against the first varied setting (one line per value of the
    /// second), saturated points marked.
    #[arg(long, value_name = "OUT.png")]
    plot: Option<PathBuf>,
    /// The figure to plot (a column of OUT.csv).
    #[arg(long, default_value = "rise_m")]
    figure: String,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

struct Axis {
    name: String,
    values: Vec<f64>,
}

fn parse_axis(spec: &str) -> Result<Axis, String> {
    let (name, range) = spec
        .split_once('=')
        .ok_or_else(|| format!("--vary '{spec}': expected NAME=START:STOP:COUNT"))?;
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(format!("--vary '{spec}': expected START:STOP:COUNT"));
    }
    let v = |t: &str| invsim::units::parse_value(name, t).map_err(|e| e.to_string());
    let (a, b) = (v(parts[0])?, v(parts[1])?);
    let n: usize = parts[2].trim().parse().map_err(|_| {
        format!(
            "--vary '{spec}': COUNT '{}' is not a whole number",
            parts[2]
        )
    })?;
    if n == 0 || n > 10_000 {
        return Err(format!("--vary '{spec}': COUNT {n} must be 1..10000"));
    }
    let values = (0..n)
        .map(|i| {
            if n == 1 {
                a
            } else {
                a + (b - a) * i as f64 / (n - 1) as f64
            }
        })
        .collect();
    Ok(Axis {
        name: name.trim().to_string(),
        values,
    })
}

pub fn run(a: SweepArgs) -> Result<(), Box<dyn std::error::Error>> {
    let mut base = Case::load(&a.case)?;
    for item in &a.set {
        let (n, v) = item
            .split_once('=')
            .ok_or_else(|| format!("--set '{item}': expected NAME=VALUE"))?;
        base.set(n.trim(), v.trim())?;
    }
    base.file.sweep = None;
    let axes: Vec<Axis> = a
        .vary
        .iter()
        .map(|s| parse_axis(s))
        .collect::<Result<_, _>>()?;
    // Check every name once before spending any time.
    for ax in &axes {
        base.clone().set(&ax.name, &ax.values[0].to_string())?;
    }
    let mut grid: Vec<Vec<f64>> = vec![vec![]];
    for ax in &axes {
        grid = grid
            .into_iter()
            .flat_map(|p| {
                ax.values
                    .iter()
                    .map(move |v| [p.clone(), vec![*v]].concat())
            })
            .collect();
    }
    let total = grid.len();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()?;
    let done = AtomicUsize::new(0);
    let tty = std::io::stderr().is_terminal();
    let clock = Instant::now();
    let results: Vec<Result<Vec<(String, f64)>, String>> = pool.install(|| {
        grid.par_iter()
            .map(|point| {
                let mut c = base.clone();
                for (ax, v) in axes.iter().zip(point) {
                    c.set(&ax.name, &v.to_string()).map_err(|e| e.to_string())?;
                }
                let row = match run_case(&c) {
                    Ok((_, s)) => {
                        let mut r = vec![("diverged".to_string(), 0.0)];
                        for (name, act) in &s.actuators {
                            r.push((format!("{name}_max_abs"), act.min.abs().max(act.max.abs())));
                            r.push((format!("{name}_at_limit_s"), act.seconds_at_limit));
                            r.push((
                                format!("{name}_first_at_limit_s"),
                                act.first_at_limit.unwrap_or(-1.0),
                            ));
                        }
                        for (name, l) in &s.loops {
                            r.push((format!("{name}_max_error"), l.max_error));
                        }
                        for f in ["rise_m", "max_abs_y_m", "shaft_energy_J"] {
                            r.push((f.to_string(), s.figures[f]));
                        }
                        r
                    }
                    // A diverging grid point is a result too (its figures are absent).
                    Err(e) if e.to_string().contains("unstable") => {
                        vec![("diverged".to_string(), 1.0)]
                    }
                    Err(e) => return Err(e.to_string()),
                };
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                if tty {
                    eprint!(
                        "\r{n}/{total} manoeuvres ({:.0} %)",
                        100.0 * n as f64 / total as f64
                    );
                }
                Ok(row)
            })
            .collect()
    });
    if tty {
        eprintln!();
    }
    let wall = clock.elapsed().as_secs_f64();
    let rows: Vec<Vec<(String, f64)>> = results.into_iter().collect::<Result<_, _>>()?;
    let mut names: Vec<String> = axes.iter().map(|a| a.name.clone()).collect();
    let figure_names: Vec<String> = rows
        .iter()
        .max_by_key(|r| r.len())
        .map(|r| r.iter().map(|c| c.0.clone()).collect())
        .unwrap_or_default();
    names.extend(figure_names.iter().cloned());
    let table: Vec<Vec<f64>> = grid
        .iter()
        .zip(&rows)
        .map(|(p, r)| {
            let mut v = p.clone();
            for f in &figure_names {
                v.push(r.iter().find(|c| &c.0 == f).map_or(f64::NAN, |c| c.1));
            }
            v
        })
        .collect();
    println!(
        "{}: {total} manoeuvres in {wall:.2} s ({:.1} per second on {} threads)",
        base.file.name,
        total as f64 / wall,
        pool.current_num_threads()
    );
    if let Some(p) = &a.out {
        let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        write_table(p, &refs, table.iter().map(|r| r.as_slice()))?;
    }
    if let Some(p) = &a.plot {
        let fi = names.iter().position(|n| n == &a.figure).ok_or_else(|| {
            format!(
                "--figure {}: not a column; columns: {}",
                a.figure,
                names.join(", ")
            )
        })?;
        let na = axes.len();
        let sat: Vec<bool> = table
            .iter()
            .map(|r| {
                names
                    .iter()
                    .zip(r)
                    .any(|(n, v)| n.ends_with("_at_limit_s") && *v > 0.0)
            })
            .collect();
        let x = &axes[0];
        let out_name = x.name.rsplit_once('_').map_or(String::new(), |(lp, _)| {
            let k: usize = lp.trim_start_matches("loop").parse().unwrap_or(0);
            base.file
                .loops
                .get(k.wrapping_sub(1))
                .map(|l| l.output.clone())
                .unwrap_or_default()
        });
        let (fx, ux) = display(&out_name);
        let xs: Vec<f64> = x.values.iter().map(|v| v * fx).collect();
        let groups = if na > 1 { axes[1].values.len() } else { 1 };
        let mut lines = Vec::new();
        for g in 0..groups {
            let pick = |i: usize| if na > 1 { i * groups + g } else { i };
            let label = if na > 1 {
                format!("{} = {:.3}", axes[1].name, axes[1].values[g])
            } else {
                a.figure.clone()
            };
            let ys: Vec<f64> = (0..x.values.len()).map(|i| table[pick(i)][fi]).collect();
            let marks: Vec<f64> = (0..x.values.len())
                .map(|i| {
                    if sat[pick(i)] {
                        table[pick(i)][fi]
                    } else {
                        f64::NAN
                    }
                })
                .collect();
            lines.push(Line {
                label,
                values: ys,
                secondary: false,
            });
            if marks.iter().any(|v| v.is_finite()) {
                let first = !lines.iter().any(|l: &Line| l.is_markers());
                let label = if first {
                    "o an actuator at its limit".into()
                } else {
                    "o".into()
                };
                lines.push(Line {
                    label,
                    values: marks,
                    secondary: true,
                });
            }
        }
        let panels = vec![Panel {
            title: format!("{} against {}", a.figure, x.name),
            y_label: a.figure.clone(),
            lines,
            ..Panel::default()
        }];
        render(
            p,
            &format!("{}: envelope", base.file.name),
            &format!("{} [{ux}]", x.name),
            &xs,
            &panels,
            1,
        )?;
    }
    Ok(())
}
