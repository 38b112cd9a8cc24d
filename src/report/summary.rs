//! The summary of an inverse run: per actuator its range and time at a limit, per loop its
//! tracking error, and the replay errors (inputs held over the internal step and over the output
//! interval).

use crate::inverse::{InverseRun, Loop, Replay};
use serde::Serialize;
use std::collections::BTreeMap;

/// One actuator's history in brief.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ActuatorSummary {
    pub unit: &'static str,
    pub min: f64,
    pub max: f64,
    pub limit: f64,
    pub seconds_at_limit: f64,
    /// When it first reached a limit \[s\], if it did.
    pub first_at_limit: Option<f64>,
    /// The \[start, end) intervals at a limit \[s\].
    pub intervals_at_limit: Vec<(f64, f64)>,
    /// The largest rate of the applied value between internal steps \[unit/s\].
    pub max_rate: f64,
}

/// A limit-to-limit swing of a loop's actuator, by name.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct SwingSummary {
    pub actuator: &'static str,
    #[serde(rename = "loop")]
    pub loop_name: String,
    /// The limit left: "upper" or "lower".
    pub from: &'static str,
    pub left_at: f64,
    pub reached_at: f64,
    pub window: f64,
}

/// One loop's setup and tracking error.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct LoopSummary {
    pub output: &'static str,
    pub actuator: &'static str,
    /// The unit of the output, its errors and the replays' deviations (SI: rad for angles).
    pub unit: &'static str,
    pub gain: f64,
    pub sign: f64,
    pub integral_gain: f64,
    pub rate_gain: f64,
    pub max_error: f64,
    pub rms_error: f64,
}

/// A replay's error for one loop's output.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ReplaySummary {
    /// The output's unit (SI).
    pub unit: &'static str,
    pub max_vs_reference: f64,
    pub rms_vs_reference: f64,
    pub max_vs_inverse: f64,
}

/// The whole summary.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    pub case: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    pub interval: f64,
    pub internal_steps: usize,
    pub wall_time_s: f64,
    /// The initial state used (the closed-loop trim, with explicit states applied), by name.
    pub initial_state: BTreeMap<&'static str, f64>,
    /// The inputs the loops command at the trim, by name.
    pub trim_inputs: BTreeMap<&'static str, f64>,
    pub actuators: BTreeMap<&'static str, ActuatorSummary>,
    pub loops: BTreeMap<String, LoopSummary>,
    pub replay_step: BTreeMap<String, ReplaySummary>,
    pub replay_interval: BTreeMap<String, ReplaySummary>,
    /// Case-specific figures (rise, lateral displacement...), by name.
    pub figures: BTreeMap<String, f64>,
    /// Limit-to-limit swings of the loops' actuators, and the warnings they give.
    pub swings: Vec<SwingSummary>,
    pub warnings: Vec<String>,
}

/// Names and units of the model's states and inputs, and the actuator limits.
pub struct Names<'a, const NX: usize, const NU: usize> {
    pub states: &'a [&'static str; NX],
    /// The states' SI units (the units of each loop's error).
    pub state_units: &'a [&'static str; NX],
    pub inputs: &'a [&'static str; NU],
    pub input_units: &'a [&'static str; NU],
    pub limits: &'a [f64; NU],
}

/// Build the summary of `run`, its two replays, and the loops it ran.
#[allow(clippy::too_many_arguments)]
pub fn summarize<const NX: usize, const NU: usize>(
    case: &str,
    names: &Names<NX, NU>,
    loops: &[Loop],
    run: &InverseRun<NX, NU>,
    replay_step: &Replay<NX, NU>,
    replay_interval: &Replay<NX, NU>,
    settings: crate::simulation::RunSettings,
    wall_time_s: f64,
) -> Summary {
    let initial_state = (0..NX).map(|i| (names.states[i], run.x0[i])).collect();
    let trim_inputs = loops
        .iter()
        .map(|l| (names.inputs[l.actuator], run.trim.u[l.actuator]))
        .collect();
    let actuators = loops
        .iter()
        .map(|l| {
            let a = l.actuator;
            (names.inputs[a], actuator_summary(names, run, a))
        })
        .collect();
    let loop_summaries = loops
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let e: Vec<f64> = run.errors.iter().map(|row| row[k]).collect();
            let max = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let rms = (e.iter().map(|v| v * v).sum::<f64>() / e.len().max(1) as f64).sqrt();
            (
                format!("loop{}", k + 1),
                LoopSummary {
                    output: names.states[l.output],
                    actuator: names.inputs[l.actuator],
                    unit: names.state_units[l.output],
                    gain: l.gain,
                    sign: run.trim.signs[k],
                    integral_gain: l.integral_gain,
                    rate_gain: l.rate_gain,
                    max_error: max,
                    rms_error: rms,
                },
            )
        })
        .collect();
    let rep = |r: &Replay<NX, NU>| {
        r.errors
            .iter()
            .enumerate()
            .map(|(k, e)| {
                (
                    format!("loop{}", k + 1),
                    ReplaySummary {
                        unit: names.state_units[loops[k].output],
                        max_vs_reference: e.max_vs_reference,
                        rms_vs_reference: e.rms_vs_reference,
                        max_vs_inverse: e.max_vs_inverse,
                    },
                )
            })
            .collect()
    };
    Summary {
        case: case.to_string(),
        start_time: settings.start,
        stop_time: settings.stop,
        step: settings.step,
        interval: settings.interval,
        internal_steps: run.step_times.len().saturating_sub(1),
        wall_time_s,
        initial_state,
        trim_inputs,
        actuators,
        loops: loop_summaries,
        replay_step: rep(replay_step),
        replay_interval: rep(replay_interval),
        figures: BTreeMap::new(),
        swings: run
            .swings
            .iter()
            .map(|w| SwingSummary {
                actuator: names.inputs[w.actuator],
                loop_name: format!(
                    "loop{} ({} -> {})",
                    w.loop_index + 1,
                    names.states[loops[w.loop_index].output],
                    names.inputs[w.actuator]
                ),
                from: if w.from > 0 { "upper" } else { "lower" },
                left_at: tidy(w.left_at),
                reached_at: tidy(w.reached_at),
                window: w.window,
            })
            .collect(),
        warnings: swing_warnings(&run.swings, names, loops),
    }
}

/// Actuator `a` over the run: its range, its time and stretches at its limit, its largest rate.
fn actuator_summary<const NX: usize, const NU: usize>(
    names: &Names<NX, NU>,
    run: &InverseRun<NX, NU>,
    a: usize,
) -> ActuatorSummary {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for u in &run.step_inputs {
        lo = lo.min(u[a]);
        hi = hi.max(u[a]);
    }
    let iv = run.at_limit[a].clone();
    let max_rate = run
        .step_times
        .windows(2)
        .zip(run.step_inputs.windows(2))
        .filter(|(t, _)| t[1] > t[0])
        .map(|(t, u)| (u[1][a] - u[0][a]).abs() / (t[1] - t[0]))
        .fold(0.0f64, f64::max);
    ActuatorSummary {
        unit: names.input_units[a],
        min: lo,
        max: hi,
        limit: names.limits[a],
        seconds_at_limit: tidy(run.time_at_limit[a]),
        first_at_limit: iv.first().map(|p| tidy(p.0)),
        intervals_at_limit: iv.iter().map(|&(a, b)| (tidy(a), tidy(b))).collect(),
        max_rate,
    }
}

/// A time or a duration summed from steps, as the nearest whole nanosecond: 15.43, not the
/// 15.429999999999994 that adding 1543 steps of 0.01 s gives.
fn tidy(t: f64) -> f64 {
    if t.is_finite() && t.abs() < 1e9 {
        (t * 1e9).round() / 1e9
    } else {
        t
    }
}

/// One warning per actuator that swings: its times and the remedy.
pub fn swing_warnings<const NX: usize, const NU: usize>(
    swings: &[crate::inverse::swing::Swing],
    names: &Names<NX, NU>,
    loops: &[Loop],
) -> Vec<String> {
    let mut out = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let mine: Vec<_> = swings.iter().filter(|w| w.loop_index == k).collect();
        let Some(first) = mine.first() else { continue };
        let times: Vec<String> = mine
            .iter()
            .map(|w| format!("{:.2}-{:.2} s", w.left_at, w.reached_at))
            .collect();
        out.push(format!(
            "{} swings from limit to limit faster than loop {} ({} -> {}) moves it smoothly \
             (within {:.2} s, half its natural period) at {}: {}",
            names.inputs[l.actuator],
            k + 1,
            names.states[l.output],
            names.inputs[l.actuator],
            first.window,
            times.join(", "),
            crate::inverse::swing::REMEDY
        ));
    }
    out
}

/// One warning per loop without authority (see [`crate::inverse::authority`]): where, how far
/// below the trim's effect, and what to do.
pub fn authority_warnings<const NX: usize, const NU: usize>(
    lacking: &[crate::inverse::authority::NoAuthority],
    names: &Names<NX, NU>,
    loops: &[Loop],
) -> Vec<String> {
    use crate::inverse::authority::NoAuthority;
    let name = |k: usize| {
        let l = &loops[k];
        format!(
            "loop {} ({} -> {})",
            k + 1,
            names.states[l.output],
            names.inputs[l.actuator]
        )
    };
    lacking
        .iter()
        .map(|w| match *w {
            NoAuthority::Slow {
                loop_index,
                time_constant,
                duration,
            } => format!(
                "{} has next to no authority at the start: at the trim its output answers the \
                 actuator with a time constant of {time_constant:.3e} s (1 / (|c| K)^(1/r) from \
                 the control effectiveness c, the gain K and the relative degree r), longer than \
                 the {duration} s run: the output cannot follow its reference; raise the gain or \
                 pair the output with an actuator that moves it",
                name(loop_index)
            ),
            NoAuthority::Lost {
                loop_index,
                from,
                to,
                ratio,
            } => {
                let l = &loops[loop_index];
                let (a, y) = (names.inputs[l.actuator], names.states[l.output]);
                let how = if ratio == 0.0 {
                    format!("did not move {y} at all")
                } else {
                    format!(
                        "moved {y} at most {ratio:.1e} times as much as at the trim the gain was \
                         chosen for"
                    )
                };
                format!(
                    "{} has no authority from {from:.2} s to {to:.2} s: {a}, off its limits, \
                     {how}, so the error goes unchecked while the command runs away (a plant \
                     that saturates its input inside, an actuator past its working range); \
                     declare the actuator's real limits or pair the output with another actuator",
                    name(loop_index),
                )
            }
        })
        .collect()
}
