//! The plot of an inverse run of a case, as panels (report/panel.rs): what `invsim inverse
//! --plot` draws to PNG and the browser explorer draws in the page.

use super::Case;
use super::display::display;
use crate::error::ParamError;
use crate::inverse::InverseRun;
use crate::model::vectors::state;
use crate::report::panel::{Line, Panel, axis_floor};

/// The panels of `invsim inverse --plot` (and of the browser explorer) with the figure's
/// title: for each loop its output required and achieved, then its actuator with its limits and
/// the intervals at a limit shaded; last, depth and track where the vehicle moves off its line.
pub fn run_panels<const NX: usize, const NU: usize>(
    case: &Case,
    run: &InverseRun<NX, NU>,
) -> Result<(String, Vec<Panel>), ParamError> {
    let limits = case.applied_limits()?;
    let mut panels = Vec::new();
    for (k, l) in case.loops()?.iter().enumerate() {
        panels.push(output_panel(case, run, k, l.output));
        panels.push(actuator_panel(case, run, k, l.actuator, limits[l.actuator]));
    }
    panels.extend(track_panel(run));
    Ok((figure_title(case), panels))
}

/// Loop `k`'s output (state `output`) required and achieved.
fn output_panel<const NX: usize, const NU: usize>(
    case: &Case,
    run: &InverseRun<NX, NU>,
    k: usize,
    output: usize,
) -> Panel {
    let oname = case.file.vehicle.state_names()[output];
    let (f, unit) = display(oname);
    Panel {
        title: format!("loop {}: {oname} required and achieved", k + 1),
        y_label: format!("{oname} [{unit}]"),
        min_span: axis_floor(unit),
        lines: vec![
            Line {
                label: "required".into(),
                values: run.references.iter().map(|r| r[k] * f).collect(),
                secondary: true,
                limit: false,
            },
            Line {
                label: "achieved".into(),
                values: run.samples.iter().map(|s| s.x[output] * f).collect(),
                secondary: false,
                limit: false,
            },
        ],
        ..Panel::default()
    }
}

/// Loop `k`'s actuator (input `actuator`, amplitude limit `limit`): where it lags, its own
/// position beside the command; its limits and the stretches at them shaded.
fn actuator_panel<const NX: usize, const NU: usize>(
    case: &Case,
    run: &InverseRun<NX, NU>,
    k: usize,
    actuator: usize,
    limit: f64,
) -> Panel {
    let vehicle = case.file.vehicle;
    let n = run.samples.len();
    let aname = vehicle.input_names()[actuator];
    let (fa, ua) = display(aname);
    let lim = limit * fa;
    let mut lines = Vec::new();
    // Where the actuator lags its command, its own position beside the command.
    if let Some(i) = vehicle.actuator_state(actuator) {
        lines.push(Line {
            label: "actual".into(),
            values: run
                .samples
                .iter()
                .map(|s| s.x[i].clamp(-limit, limit) * fa)
                .collect(),
            secondary: false,
            limit: false,
        });
    }
    lines.push(Line {
        label: if lines.is_empty() {
            aname.into()
        } else {
            "command".into()
        },
        values: run.samples.iter().map(|s| s.u[actuator] * fa).collect(),
        secondary: !lines.is_empty(),
        limit: false,
    });
    if lim.is_finite() {
        for sgn in [1.0, -1.0] {
            lines.push(Line {
                label: if sgn > 0.0 {
                    "limit".into()
                } else {
                    String::new()
                },
                values: vec![sgn * lim; n],
                secondary: true,
                limit: true,
            });
        }
    }
    Panel {
        title: format!("loop {}: actuator {aname}", k + 1),
        y_label: format!("{aname} [{ua}]"),
        lines,
        shaded: run.at_limit[actuator].clone(),
        min_span: axis_floor(ua),
    }
}

/// Depth and track, where the manoeuvre moves the vehicle off its line.
fn track_panel<const NX: usize, const NU: usize>(run: &InverseRun<NX, NU>) -> Option<Panel> {
    let z0 = run.samples.first().map_or(0.0, |s| s.x[state::Z]);
    let rise: Vec<f64> = run.samples.iter().map(|s| z0 - s.x[state::Z]).collect();
    let track: Vec<f64> = run.samples.iter().map(|s| s.x[state::Y]).collect();
    let moved = |v: &[f64]| v.iter().any(|x| x.abs() > 0.5);
    if !moved(&rise) && !moved(&track) {
        return None;
    }
    let mut lines = Vec::new();
    if moved(&rise) {
        lines.push(Line {
            label: "rise (z0 - z)".into(),
            values: rise,
            secondary: false,
            limit: false,
        });
    }
    if moved(&track) {
        lines.push(Line {
            label: "track offset y".into(),
            values: track,
            secondary: false,
            limit: false,
        });
    }
    Some(Panel {
        title: "where the vehicle goes".into(),
        y_label: "[m]".into(),
        min_span: axis_floor("m"),
        lines,
        ..Panel::default()
    })
}

/// The figure's title: the case and its description, cut at a word where it is longer than the
/// figure.
fn figure_title(case: &Case) -> String {
    let title = if case.file.description.is_empty() {
        case.file.name.clone()
    } else {
        format!("{}: {}", case.file.name, case.file.description)
    };
    // A title longer than the figure is cut at a word.
    let width = 2 * 62;
    if title.chars().count() > width {
        let cut: String = title.chars().take(width).collect();
        format!("{}...", cut.rsplit_once(' ').map_or(cut.as_str(), |c| c.0))
    } else {
        title
    }
}
