//! `invsim sweep`: a full-factorial sweep of a case over one or more settings on all cores
//! (rayon), one row of summary figures per manoeuvre, and an envelope plot.

use clap::Args;
use invsim::case::Case;
use invsim::case::display::{display, setting_display};
use invsim::case::run::case_summary;
use invsim::error::InverseError;
use invsim::io::csv::write_table;
use invsim::report::plot::{Line, Panel, render};
use invsim::report::summary::Summary;
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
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
    /// The figure to plot, a column of OUT.csv: rise_m, max_abs_y_m, shaft_energy_J, and for
    /// each loop's actuator <actuator>_max_abs_<unit> (delta_s_max_abs_deg, n_max_abs_rpm),
    /// <actuator>_at_limit_s, <actuator>_first_at_limit_s, and loopK_max_error_<unit>.
    #[arg(long, default_value = "rise_m")]
    figure: String,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// A column name with its unit: `loop3_peak_deg`, `u_m_per_s`; no unit, no suffix.
pub fn column_name(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name}_{}", unit.replace('/', "_per_"))
    }
}

/// One varied setting and its values (SI).
pub(crate) struct Axis {
    pub name: String,
    pub values: Vec<f64>,
}

/// What a grid run writes and how it runs.
pub(crate) struct GridRun<'a> {
    pub out: Option<&'a std::path::Path>,
    pub plot: Option<&'a std::path::Path>,
    /// The figure the envelope plot shows (a result column's name).
    pub figure: &'a str,
    pub threads: Option<usize>,
    /// Keep each manoeuvre's summary (None for a diverged or plant one).
    pub summaries: bool,
}

/// A diverged manoeuvre: when, which loop (1-based), and the whole message.
struct Divergence {
    time: f64,
    loop_number: f64,
    message: String,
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

/// One result column: its name in OUT.csv (with its display unit), its heading in the terminal
/// table (None: CSV only), and the factor from SI.
struct Column {
    name: String,
    heading: Option<String>,
    factor: f64,
}

/// The result columns a case's sweep writes, in order: `diverged` (1 or 0), `diverged_at_s` and
/// `diverged_loop` (when, and the loop the divergence watch names; empty otherwise); per loop actuator its
/// largest magnitude, seconds at a limit and first time there; per loop its largest error; the
/// case figures. Known before any run, so a wrong --figure is refused at once.
fn result_columns(case: &Case) -> Vec<Column> {
    let col = |name: String, heading: Option<String>, factor: f64| Column {
        name,
        heading,
        factor,
    };
    let mut v = vec![
        col("diverged".into(), None, 1.0),
        col("diverged_at_s".into(), None, 1.0),
        col("diverged_loop".into(), None, 1.0),
    ];
    for l in &case.file.loops {
        let (f, u) = display(&l.actuator);
        let a = &l.actuator;
        v.push(col(
            column_name(&format!("{a}_max_abs"), u),
            Some(format!("max |{a}| [{u}]")),
            f,
        ));
        v.push(col(
            format!("{a}_at_limit_s"),
            Some(format!("{a} at limit [s]")),
            1.0,
        ));
        v.push(col(format!("{a}_first_at_limit_s"), None, 1.0));
    }
    for (k, l) in case.file.loops.iter().enumerate() {
        let (f, u) = display(&l.output);
        v.push(col(
            column_name(&format!("loop{}_max_error", k + 1), u),
            None,
            f,
        ));
    }
    // The verification each manoeuvre gets: its inputs replayed on the forward model, held
    // over each output interval (as an FMI master holds them), against the requirement.
    for (k, l) in case.file.loops.iter().enumerate() {
        let (f, u) = display(&l.output);
        v.push(col(
            column_name(&format!("loop{}_replay_max_error", k + 1), u),
            None,
            f,
        ));
    }
    v.push(col("rise_m".into(), Some("rise [m]".into()), 1.0));
    v.push(col("max_abs_y_m".into(), Some("max |y| [m]".into()), 1.0));
    v.push(col("shaft_energy_J".into(), None, 1.0));
    v
}

/// The result columns of a plant case's sweep: as [`result_columns`] without the vehicle's
/// figures, every value in the plant's own units.
fn plant_columns(case: &Case) -> Vec<Column> {
    let col = |name: String, heading: Option<String>| Column {
        name,
        heading,
        factor: 1.0,
    };
    let mut v = vec![
        col("diverged".into(), None),
        col("diverged_at_s".into(), None),
        col("diverged_loop".into(), None),
    ];
    for l in &case.file.loops {
        let a = &l.actuator;
        v.push(col(format!("{a}_max_abs"), Some(format!("max |{a}|"))));
        v.push(col(
            format!("{a}_at_limit_s"),
            Some(format!("{a} at limit [s]")),
        ));
        v.push(col(format!("{a}_first_at_limit_s"), None));
    }
    for k in 1..=case.file.loops.len() {
        let name = format!("loop{k}_max_error");
        v.push(col(name.clone(), Some(name)));
    }
    for k in 1..=case.file.loops.len() {
        v.push(col(format!("loop{k}_replay_max_error"), None));
    }
    v
}

/// Whether a run failed by diverging ([`InverseError::Diverged`] anywhere in its error's chain):
/// a result of the sweep (a point outside the envelope), not a failure of it.
fn divergence(e: &(dyn std::error::Error + 'static)) -> Option<Divergence> {
    let mut cur = Some(e);
    while let Some(x) = cur {
        if let Some(InverseError::Diverged {
            time,
            loop_index,
            loop_name,
            symptom,
            gain,
            ..
        }) = x.downcast_ref::<InverseError>()
        {
            // The loop's number; NaN for a divergence of no one loop.
            let loop_number = loop_index.map_or(f64::NAN, |k| (k + 1) as f64);
            // The run's own message in short: when, which loop, what was seen (the remedy,
            // the same for every point, is said once after the table).
            return Some(Divergence {
                time: *time,
                loop_number,
                message: format!(
                    "unstable at t = {} s, {loop_name} with gain {gain}: {symptom}",
                    invsim::units::time_text(time)
                ),
            });
        }
        cur = x.source();
    }
    None
}

/// A run's row from its summary, in SI, in the order of the columns: `diverged` (0), per loop
/// its actuator's largest magnitude, time at its limit and first time there, each loop's largest
/// error, each loop's largest error in the replay held over the output interval, then the named
/// `figures`.
fn summary_row(c: &Case, s: &Summary, figures: &[&str]) -> Vec<f64> {
    let mut r = vec![0.0, f64::NAN, f64::NAN];
    for l in &c.file.loops {
        // Where the actuator lags its command (REMUS 100), its applied position's figures.
        let applied = format!("{}_actual", l.actuator);
        let act = s
            .actuators
            .get(applied.as_str())
            .unwrap_or(&s.actuators[l.actuator.as_str()]);
        r.push(act.min.abs().max(act.max.abs()));
        r.push(act.seconds_at_limit);
        r.push(act.first_at_limit.unwrap_or(f64::NAN));
    }
    for k in 1..=c.file.loops.len() {
        r.push(s.loops[&format!("loop{k}")].max_error);
    }
    for k in 1..=c.file.loops.len() {
        let replay = s.replay_interval.get(&format!("loop{k}"));
        r.push(replay.map_or(f64::NAN, |p| p.max_vs_reference));
    }
    r.extend(figures.iter().map(|f| s.figures[*f]));
    r
}

/// A diverging grid point's row: a result too, with `diverged` = 1, when and in which loop,
/// and no figures (NaN).
fn diverged_row(n: usize, d: &Divergence) -> Vec<f64> {
    let mut r = vec![f64::NAN; n];
    r[0] = 1.0;
    r[1] = d.time;
    r[2] = d.loop_number;
    r
}

/// One manoeuvre's outcome: its row, its summary where kept, and why it diverged if it did.
type Outcome = (Vec<f64>, Option<Summary>, Option<String>);

/// One plant case's outcome, its row in the order of [`plant_columns`].
fn plant_row(c: &Case, n: usize) -> Result<Outcome, String> {
    match super::plant::plant_run(c) {
        Ok(res) => Ok((summary_row(c, &res.summary, &[]), None, None)),
        Err(e) => match divergence(e.as_ref()) {
            Some(d) => Ok((diverged_row(n, &d), None, Some(d.message))),
            None => Err(e.to_string()),
        },
    }
}

/// Rows the terminal table shows before it says how many more OUT.csv holds.
const TABLE_ROWS: usize = 40;

pub fn run(a: SweepArgs) -> Result<(), Box<dyn std::error::Error>> {
    let mut base = Case::load(&a.case)?;
    super::apply_sets(&mut base, &a.set)?;
    let axes: Vec<Axis> = a
        .vary
        .iter()
        .map(|s| parse_axis(s))
        .collect::<Result<_, _>>()?;
    let o = GridRun {
        out: a.out.as_deref(),
        plot: a.plot.as_deref(),
        figure: &a.figure,
        threads: a.threads,
        summaries: false,
    };
    sweep_grid(base, &axes, &o).map(|_| ())
}

/// Run `base` at every point of the full-factorial grid of `axes` (in parallel), print the
/// table and the reasons of the points that diverged, write OUT.csv and the envelope plot;
/// returns each point's summary where `o.summaries` asks for them (the grid in row order).
pub(crate) fn sweep_grid(
    mut base: Case,
    axes: &[Axis],
    o: &GridRun,
) -> Result<Vec<Option<Summary>>, Box<dyn std::error::Error>> {
    base.file.sweep = None;
    // Check every name once before spending any time.
    for ax in axes {
        base.clone().set(&ax.name, &ax.values[0].to_string())?;
    }
    let plant = base.file.plant.is_some();
    let axis_display = axis_units(&base, axes, plant);
    let mut names: Vec<String> = axes
        .iter()
        .zip(&axis_display)
        .map(|(ax, (_, u))| column_name(&ax.name, u))
        .collect();
    let columns = if plant {
        plant_columns(&base)
    } else {
        result_columns(&base)
    };
    names.extend(columns.iter().map(|c| c.name.clone()));
    let figure = if o.plot.is_some() {
        Some(names.iter().position(|n| n == o.figure).ok_or_else(|| {
            format!(
                "--figure {}: not a column of this sweep; expected one of {}",
                o.figure,
                names.join(", ")
            )
        })?)
    } else {
        None
    };
    let grid = full_factorial(axes);
    let total = grid.len();
    let (outcomes, wall, threads) = run_points(&base, axes, &grid, columns.len(), plant, o)?;
    let mut rows = Vec::with_capacity(total);
    let mut summaries = Vec::with_capacity(total);
    let mut reasons = Vec::with_capacity(total);
    for (r, s, why) in outcomes {
        rows.push(r);
        summaries.push(s);
        reasons.push(why);
    }
    // Display units throughout: the varied settings as given (deg, rpm), the results likewise.
    let table: Vec<Vec<f64>> = grid
        .iter()
        .zip(&rows)
        .map(|(p, r)| {
            let mut v: Vec<f64> = p
                .iter()
                .zip(&axis_display)
                .map(|(x, (f, _))| as_typed(x * f))
                .collect();
            v.extend(r.iter().zip(&columns).map(|(x, c)| x * c.factor));
            v
        })
        .collect();
    println!(
        "{}: {total} manoeuvres in {wall:.2} s ({:.1} per second on {threads} thread{})",
        base.file.name,
        total as f64 / wall,
        if threads == 1 { "" } else { "s" }
    );
    print_table(axes, &axis_display, &columns, &table);
    let labels: Vec<String> = axes
        .iter()
        .map(|ax| setting_label(&base, &ax.name))
        .collect();
    print_reasons(&grid, &reasons, &labels, &axis_display);
    if let Some(p) = o.out {
        let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        write_table(p, &refs, table.iter().map(|r| r.as_slice()))?;
        println!("wrote {}", p.display());
    }
    if let (Some(p), Some(fi)) = (o.plot, figure) {
        let env = Envelope {
            axes,
            axis_display: &axis_display,
            labels: &labels,
            names: &names,
            table: &table,
            figure: fi,
        };
        let y_label = columns
            .iter()
            .find(|c| c.name == o.figure)
            .and_then(|c| c.heading.clone())
            .unwrap_or_else(|| o.figure.to_string());
        env.plot(p, &base.file.name, o.figure, y_label)?;
        println!("wrote {}", p.display());
    }
    Ok(summaries)
}

/// Each axis's display factor and unit. A plant's values are in its own units, shown as they
/// are (the vehicle's deg and rpm conversions go by the vehicle's variable names).
fn axis_units(base: &Case, axes: &[Axis], plant: bool) -> Vec<(f64, String)> {
    axes.iter()
        .map(|ax| {
            if !plant {
                setting_display(base, &ax.name)
            } else if invsim::case::TIME_SETTINGS.contains(&ax.name.as_str())
                || ax.name.ends_with("_start")
                || ax.name.ends_with("_duration")
            {
                (1.0, "s".into())
            } else {
                (1.0, String::new())
            }
        })
        .collect()
}

/// Every combination of the axes' values, the last axis varying fastest.
fn full_factorial(axes: &[Axis]) -> Vec<Vec<f64>> {
    let mut grid: Vec<Vec<f64>> = vec![vec![]];
    for ax in axes {
        grid = grid
            .into_iter()
            .flat_map(|p| {
                ax.values
                    .iter()
                    .map(move |v| [p.clone(), vec![*v]].concat())
            })
            .collect();
    }
    grid
}

/// Every point of `grid` run on the pool, with progress on a terminal: the outcomes in grid
/// order, the wall time (s) and the number of threads.
fn run_points(
    base: &Case,
    axes: &[Axis],
    grid: &[Vec<f64>],
    n_columns: usize,
    plant: bool,
    o: &GridRun,
) -> Result<(Vec<Outcome>, f64, usize), Box<dyn std::error::Error>> {
    let total = grid.len();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(o.threads.unwrap_or(0))
        .build()?;
    let done = AtomicUsize::new(0);
    let tty = std::io::stderr().is_terminal();
    let clock = Instant::now();
    let results: Vec<Result<Outcome, String>> = pool.install(|| {
        grid.par_iter()
            .map(|point| {
                let mut c = base.clone();
                for (ax, v) in axes.iter().zip(point) {
                    c.set(&ax.name, &v.to_string()).map_err(|e| e.to_string())?;
                }
                let outcome = point_outcome(&c, n_columns, plant, o.summaries)?;
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                if tty {
                    eprint!(
                        "\r{n}/{total} manoeuvres ({:.0} %)",
                        100.0 * n as f64 / total as f64
                    );
                }
                Ok(outcome)
            })
            .collect()
    });
    if tty {
        eprintln!();
    }
    let wall = clock.elapsed().as_secs_f64();
    let outcomes = results.into_iter().collect::<Result<_, _>>()?;
    Ok((outcomes, wall, pool.current_num_threads()))
}

/// One point's row, in SI and in the order of the result columns (NaN where there is no
/// value), its summary where kept, and why it diverged where it did.
fn point_outcome(c: &Case, n_columns: usize, plant: bool, keep: bool) -> Result<Outcome, String> {
    if plant {
        return plant_row(c, n_columns);
    }
    match case_summary(c) {
        Ok(s) => Ok((
            summary_row(c, &s, &["rise_m", "max_abs_y_m", "shaft_energy_J"]),
            keep.then_some(s),
            None,
        )),
        Err(e) => match divergence(e.as_ref()) {
            Some(d) => Ok((diverged_row(n_columns, &d), None, Some(d.message))),
            None => Err(e.to_string()),
        },
    }
}

/// Why each diverged point diverged (the table says only that it did), the first
/// [`TABLE_ROWS`] of them.
fn print_reasons(
    grid: &[Vec<f64>],
    reasons: &[Option<String>],
    labels: &[String],
    axis_display: &[(f64, String)],
) {
    let diverged = reasons.iter().filter(|r| r.is_some()).count();
    for ((point, why), _) in grid
        .iter()
        .zip(reasons)
        .filter(|(_, r)| r.is_some())
        .zip(0..TABLE_ROWS)
    {
        if let Some(why) = why {
            let at: Vec<String> = point
                .iter()
                .zip(labels)
                .zip(axis_display)
                .map(|((v, l), (f, u))| {
                    format!("{l} = {} {u}", tick_free(v * f))
                        .trim_end()
                        .to_string()
                })
                .collect();
            println!("diverged at {}: {why}", at.join(", "));
        }
    }
    if diverged > TABLE_ROWS {
        println!(
            "... and {} more diverged points (--out marks them all)",
            diverged - TABLE_ROWS
        );
    }
    if diverged > 0 {
        println!(
            "(a diverged point is beyond what the loops fly at this gain and internal step: a \
             smaller gain or step, or `invsim analyse` of the case at that point, says more)"
        );
    }
}

/// The envelope plot of one figure of a sweep's table against the first axis, one line per
/// value of the second.
struct Envelope<'a> {
    axes: &'a [Axis],
    axis_display: &'a [(f64, String)],
    labels: &'a [String],
    names: &'a [String],
    /// The table in display units, a row per point.
    table: &'a [Vec<f64>],
    /// The figure's column.
    figure: usize,
}

impl Envelope<'_> {
    /// Draw it into `p`: the figure's lines, a circle where an actuator sat at its limit, a
    /// cross on the floor where the point diverged.
    fn plot(
        &self,
        p: &std::path::Path,
        case_name: &str,
        figure_name: &str,
        y_label: String,
    ) -> Result<(), Box<dyn std::error::Error>> {
        let (axes, table) = (self.axes, self.table);
        let total = table.len();
        let x = &axes[0];
        let ux = &self.axis_display[0].1;
        let xs: Vec<f64> = table
            .iter()
            .step_by(total / x.values.len())
            .map(|r| r[0])
            .collect();
        let groups = if axes.len() > 1 {
            axes[1].values.len()
        } else {
            1
        };
        let mut lines = Vec::new();
        for g in 0..groups {
            let label = if axes.len() > 1 {
                let (f, u) = &self.axis_display[1];
                format!(
                    "{} = {} {u}",
                    self.labels[1],
                    tick_free(axes[1].values[g] * f)
                )
                .trim_end()
                .to_string()
            } else {
                figure_name.to_string()
            };
            self.group_lines(g, label, &mut lines);
        }
        let panels = vec![Panel {
            title: format!("{y_label} against {}", self.labels[0]),
            y_label,
            lines,
            ..Panel::default()
        }];
        let x_label = if ux.is_empty() {
            self.labels[0].clone()
        } else {
            format!("{} [{ux}]", self.labels[0])
        };
        render(
            p,
            &format!("{case_name}: envelope"),
            &x_label,
            &xs,
            &panels,
            1,
        )?;
        Ok(())
    }

    /// The lines of group `g` (one value of the second axis): the figure, its at-limit
    /// circles and its diverged crosses (the legend names each mark once).
    fn group_lines(&self, g: usize, label: String, lines: &mut Vec<Line>) {
        let (axes, table, fi) = (self.axes, self.table, self.figure);
        let (na, total, nx) = (axes.len(), table.len(), axes[0].values.len());
        let pick = |i: usize| if na > 1 { i * (total / nx) + g } else { i };
        let sat = |r: &[f64]| {
            self.names
                .iter()
                .zip(r)
                .any(|(n, v)| n.ends_with("_at_limit_s") && *v > 0.0)
        };
        // Diverged points have no figure: marked by a cross on the plot's floor.
        let floor = table
            .iter()
            .map(|r| r[fi])
            .filter(|v| v.is_finite())
            .fold(f64::INFINITY, f64::min);
        let floor = if floor.is_finite() { floor } else { 0.0 };
        let ys: Vec<f64> = (0..nx).map(|i| table[pick(i)][fi]).collect();
        let marks: Vec<f64> = (0..nx)
            .map(|i| {
                let r = &table[pick(i)];
                if sat(r) { r[fi] } else { f64::NAN }
            })
            .collect();
        let crosses: Vec<f64> = (0..nx)
            .map(|i| {
                if table[pick(i)][na] == 1.0 {
                    floor
                } else {
                    f64::NAN
                }
            })
            .collect();
        lines.push(Line {
            label,
            values: ys,
            secondary: false,
            limit: false,
        });
        if marks.iter().any(|v| v.is_finite()) {
            let first = !lines.iter().any(|l: &Line| l.is_markers());
            lines.push(Line {
                label: if first {
                    "o an actuator at its limit"
                } else {
                    "o"
                }
                .into(),
                values: marks,
                secondary: true,
                limit: false,
            });
        }
        if crosses.iter().any(|v| v.is_finite()) {
            let first = !lines.iter().any(|l: &Line| l.is_crosses());
            lines.push(Line {
                label: if first { "x diverged (no figure)" } else { "x" }.into(),
                values: crosses,
                secondary: true,
                limit: false,
            });
        }
    }
}

/// A setting as a label a reader takes in at a glance: a loop's reference fields by the output
/// they shape ("theta peak", "u" for a constant's value), its gains by the loop; other settings
/// by name.
fn setting_label(case: &Case, name: &str) -> String {
    let Some(rest) = name.strip_prefix("loop") else {
        return name.to_string();
    };
    let Some((k, field)) = rest.split_once('_') else {
        return name.to_string();
    };
    let Some(l) = k
        .parse::<usize>()
        .ok()
        .and_then(|k| case.file.loops.get(k.wrapping_sub(1)))
    else {
        return name.to_string();
    };
    let o = &l.output;
    match field {
        "value" => o.clone(),
        "peak" | "start" | "duration" | "rate" => format!("{o} {field}"),
        "size" => format!("{o} step size"),
        "gain" | "rate_gain" | "integral_gain" | "sign" => {
            format!("loop {k} ({o}) {}", field.replace('_', " "))
        }
        _ => name.to_string(),
    }
}

/// A grid value in display units as the user typed it: 40 deg, not 39.99999999999999 (rounded
/// to 12 significant digits, below any meaningful setting's precision).
fn as_typed(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// A value as a short label: 4 significant digits, no trailing zeros.
pub(crate) fn tick_free(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// The results as a table on the terminal, in display units (the first TABLE_ROWS rows).
fn print_table(
    axes: &[Axis],
    axis_display: &[(f64, String)],
    columns: &[Column],
    table: &[Vec<f64>],
) {
    let mut headings: Vec<(usize, String)> = axes
        .iter()
        .zip(axis_display)
        .enumerate()
        .map(|(i, (ax, (_, u)))| {
            let h = if u.is_empty() {
                ax.name.clone()
            } else {
                format!("{} [{u}]", ax.name)
            };
            (i, h)
        })
        .collect();
    for (j, c) in columns.iter().enumerate() {
        if let Some(h) = &c.heading {
            headings.push((axes.len() + j, h.clone()));
        }
    }
    let widths: Vec<usize> = headings.iter().map(|(_, h)| h.len().max(9)).collect();
    let line: Vec<String> = headings
        .iter()
        .zip(&widths)
        .map(|((_, h), w)| format!("{h:>w$}"))
        .collect();
    println!("{}", line.join("  "));
    for row in table.iter().take(TABLE_ROWS) {
        let diverged = row[axes.len()] == 1.0;
        let cells: Vec<String> = headings
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(k, ((i, _), w))| {
                let v = row[*i];
                if diverged && k >= axes.len() {
                    format!("{:>w$}", if k == axes.len() { "diverged" } else { "" })
                } else {
                    format!("{:>w$}", tick_free(v))
                }
            })
            .collect();
        println!("{}", cells.join("  "));
    }
    if table.len() > TABLE_ROWS {
        println!(
            "... {} more rows (--out writes them all)",
            table.len() - TABLE_ROWS
        );
    }
}
