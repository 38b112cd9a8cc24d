//! Forward runs: a model driven by an input signal, integrated by fixed-step RK4 on the grid
//! t0 + k h (never accumulated), sampled every output interval.

use super::rk4::rk4_step;
use super::signal::InputSignal;
use crate::error::SimError;
use crate::model::{Limit, Model};
use nalgebra::SVector;

/// Default internal step \[s\].
pub const DEFAULT_STEP: f64 = 0.01;
/// Default output interval \[s\].
pub const DEFAULT_INTERVAL: f64 = 0.1;

/// Start, stop, internal step and output interval of a run \[s\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub interval: f64,
}

pub use super::grid::MAX_STEPS;

impl RunSettings {
    /// The grid: number of internal steps per output interval, and number of internal steps
    /// (the last one may be shorter, to land exactly on the stop time).
    pub fn grid(&self) -> Result<(usize, usize), SimError> {
        let bad = |what: &str, v: f64, exp: &str| {
            Err(SimError::Config(format!("{what} = {v}: expected {exp}")))
        };
        if !(self.start.is_finite()) {
            return bad("start time", self.start, "a finite number of seconds");
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return bad("step", self.step, "a finite number of seconds > 0");
        }
        if !(self.interval.is_finite() && self.interval > 0.0) {
            return bad("interval", self.interval, "a finite number of seconds > 0");
        }
        if !(self.stop.is_finite() && self.stop >= self.start) {
            return bad(
                "stop time",
                self.stop,
                &format!("a finite time >= start time {}", self.start),
            );
        }
        let ratio = self.interval / self.step;
        let per = ratio.round();
        if per < 1.0 || (ratio - per).abs() > 1e-9 * ratio {
            // The nearest whole multiples either side, as the fix to offer.
            let lo = (ratio.floor().max(1.0) * self.step * 1e9).round() / 1e9;
            let hi = (ratio.ceil().max(1.0) * self.step * 1e9).round() / 1e9;
            let fix = if lo == hi {
                format!("interval={lo}")
            } else {
                format!("interval={lo} or interval={hi}")
            };
            return bad(
                "interval",
                self.interval,
                &format!(
                    "a whole multiple of the step {} (set {fix}, or a step that divides {})",
                    self.step, self.interval
                ),
            );
        }
        let nsteps = ((self.stop - self.start) / self.step * (1.0 - 1e-12))
            .ceil()
            .max(0.0);
        // A run keeps every internal step's input (56 bytes a step): cap it near 1 GB.
        if nsteps > MAX_STEPS {
            return bad(
                "stop time",
                self.stop,
                &format!(
                    "at most {MAX_STEPS:.0e} internal steps of {} s (this needs {nsteps:.3e})",
                    self.step
                ),
            );
        }
        Ok((per as usize, nsteps as usize))
    }
    /// Time of grid point k.
    pub fn time(&self, k: usize) -> f64 {
        super::grid::Grid::new(self.start, self.step)
            .point(k as u64)
            .min(self.stop)
    }
}

/// One output row: time, state, the input applied on the step that starts here (after the
/// actuators), which limit acts on each actuator, and the model's further outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample<const NX: usize, const NU: usize> {
    pub t: f64,
    pub x: SVector<f64, NX>,
    pub u: SVector<f64, NU>,
    pub limits: [Limit; NU],
    pub y: Vec<f64>,
}

/// The result of a forward run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory<const NX: usize, const NU: usize> {
    pub samples: Vec<Sample<NX, NU>>,
    /// Time each actuator spent at a limit (amplitude or rate) \[s\], counted per internal step.
    pub time_at_limit: [f64; NU],
}

/// A forward run of `model` from `x0` with commands from `signal`.
pub struct Forward<'a, M, S> {
    pub model: &'a M,
    pub signal: &'a S,
    pub settings: RunSettings,
}

impl<M, S> Forward<'_, M, S> {
    /// Integrate and sample. Stops with an error naming the time and variable if the model is
    /// undefined or the state becomes non-finite; never returns a NaN.
    pub fn run<const NX: usize, const NU: usize>(
        &self,
        x0: SVector<f64, NX>,
    ) -> Result<Trajectory<NX, NU>, SimError>
    where
        M: Model<f64, NX, NU>,
        S: InputSignal<NU>,
    {
        self.run_impl(x0, true)
    }

    /// Like [`Forward::run`], for a signal of already-applied inputs (a replay of an inverse
    /// solution): the actuators' dead zone and rate limit are not applied again, only the
    /// amplitude limits are checked.
    pub fn run_applied<const NX: usize, const NU: usize>(
        &self,
        x0: SVector<f64, NX>,
    ) -> Result<Trajectory<NX, NU>, SimError>
    where
        M: Model<f64, NX, NU>,
        S: InputSignal<NU>,
    {
        self.run_impl(x0, false)
    }

    fn run_impl<const NX: usize, const NU: usize>(
        &self,
        x0: SVector<f64, NX>,
        shape: bool,
    ) -> Result<Trajectory<NX, NU>, SimError>
    where
        M: Model<f64, NX, NU>,
        S: InputSignal<NU>,
    {
        let st = self.settings;
        let (per, nsteps) = st.grid()?;
        let model = self.model;
        let act = if shape {
            *model.actuators()
        } else {
            let mut a = *model.actuators();
            a.rate_max = [0.0; NU];
            a.dead_zone = [0.0; NU];
            a
        };
        let ny = model.output_names().len();
        let mut samples = Vec::with_capacity(nsteps / per + 2);
        let mut time_at_limit = [0.0; NU];
        let mut x = x0;
        let mut prev_u: Option<SVector<f64, NU>> = None;
        let mut prev_h = st.step;
        for k in 0..=nsteps {
            let t = st.time(k);
            let h = st.time(k + 1) - t;
            let h_rate = if k == nsteps { st.step } else { h };
            let (u, limits) = act.shape(&self.signal.at(t), prev_u.as_ref(), h_rate);
            if k % per == 0 || k == nsteps {
                let dudt = match prev_u {
                    Some(p) => (u - p) / prev_h,
                    None => SVector::zeros(),
                };
                let mut y = vec![0.0; ny];
                model
                    .outputs(&x, &u, &dudt, &mut y)
                    .map_err(|source| SimError::Model { time: t, source })?;
                samples.push(Sample { t, x, u, limits, y });
            }
            if k == nsteps {
                break;
            }
            for (i, l) in limits.iter().enumerate() {
                if l.at_limit() {
                    time_at_limit[i] += h;
                }
            }
            x = rk4_step(|_, xs| model.derivative(xs, &u), t, &x, h)
                .map_err(|source| SimError::Model { time: t, source })?;
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Err(SimError::NonFinite {
                    time: st.time(k + 1),
                    variable: model.state_names()[i],
                    value: x[i],
                });
            }
            model
                .check_state(&x)
                .map_err(|message| SimError::OutOfDomain {
                    time: st.time(k + 1),
                    message,
                })?;
            prev_u = Some(u);
            prev_h = h;
        }
        Ok(Trajectory {
            samples,
            time_at_limit,
        })
    }
}
