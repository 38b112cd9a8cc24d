//! Verification of an inverse solution by replay: its input histories applied to the plain
//! forward model, held over each internal step and over each output interval (as an FMI master
//! would), compared with the requirements and with the inverse run's own outputs.

use super::feed::{FedSignal, Feed, Hold};
use super::loops::Loop;
use super::run::InverseRun;
use crate::error::SimError;
use crate::model::Model;
use crate::simulation::signal::check_rows;
use crate::simulation::{Forward, RunSettings, Trajectory, ZohTable};

/// Per required output: how far a replay strays.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayError {
    /// Max and RMS of (replayed output - requirement).
    pub max_vs_reference: f64,
    pub rms_vs_reference: f64,
    /// Max |replayed output - inverse run's output|.
    pub max_vs_inverse: f64,
}

/// A replay and its errors per loop.
#[derive(Clone, Debug)]
pub struct Replay<const NX: usize, const NU: usize> {
    pub trajectory: Trajectory<NX, NU>,
    pub errors: Vec<ReplayError>,
}

/// Replay `run` on `model`; `hold_interval` holds the inputs over each output interval instead of
/// each internal step.
pub fn replay<M: Model<f64, NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    loops: &[Loop],
    run: &InverseRun<NX, NU>,
    settings: RunSettings,
    hold_interval: bool,
) -> Result<Replay<NX, NU>, SimError> {
    let (times, values) = if hold_interval {
        (
            run.samples.iter().map(|s| s.t).collect(),
            run.samples.iter().map(|s| s.u).collect(),
        )
    } else {
        (run.step_times.clone(), run.step_inputs.clone())
    };
    let table = ZohTable::new(times, values)?;
    let trajectory = Forward {
        model,
        signal: &table,
        settings,
    }
    .run_applied(run.x0)?;
    Ok(compare(loops, run, trajectory))
}

/// The replay of `run` as it is made, beside it ([`Feed`]): `model` driven by the run's inputs
/// held as `hold` says. The same trajectory as [`replay`]'s once the run is complete and its
/// tables valid (the caller checks both: [`check_fed`]).
pub fn replay_fed<M: Model<f64, NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    feed: &Feed<NX, NU>,
    settings: RunSettings,
    hold: Hold,
) -> Result<Trajectory<NX, NU>, SimError> {
    let x0 = feed.x0().ok_or_else(|| {
        SimError::Config("the inverse run ended before its first step: nothing to replay".into())
    })?;
    Forward {
        model,
        signal: &FedSignal::new(feed, hold),
        settings,
    }
    .run_applied(x0)
}

/// What [`replay`] checks of `run`'s tables before it runs, for a replay made beside the run.
pub fn check_fed<const NX: usize, const NU: usize>(
    run: &InverseRun<NX, NU>,
    hold: Hold,
) -> Result<(), SimError> {
    match hold {
        Hold::Step => check_rows(&run.step_times, run.step_inputs.len()),
        Hold::Interval => {
            let times: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
            check_rows(&times, run.samples.len())
        }
    }
}

/// A replay's trajectory against the run it replays: its errors per loop.
pub fn compare<const NX: usize, const NU: usize>(
    loops: &[Loop],
    run: &InverseRun<NX, NU>,
    trajectory: Trajectory<NX, NU>,
) -> Replay<NX, NU> {
    let errors = loops
        .iter()
        .map(|l| {
            let (mut max_r, mut sum2, mut max_i) = (0.0f64, 0.0, 0.0f64);
            for (s, inv) in trajectory.samples.iter().zip(&run.samples) {
                let y = s.x[l.output];
                let d = y - l.reference.value(s.t);
                max_r = max_r.max(d.abs());
                sum2 += d * d;
                max_i = max_i.max((y - inv.x[l.output]).abs());
            }
            ReplayError {
                max_vs_reference: max_r,
                rms_vs_reference: (sum2 / trajectory.samples.len().max(1) as f64).sqrt(),
                max_vs_inverse: max_i,
            }
        })
        .collect();
    Replay { trajectory, errors }
}
