//! The CLI's inverse run: the internal steps from the trim to the stop time through
//! [`Inverter::drive`], recording a row every output interval, every step's input (for a replay
//! at the internal step), the limit-to-limit swings and when each actuator sits at a limit.

use super::at_limit::AtLimitLog;
use super::drive::StepObserver;
use super::feed::{BATCH, Feed};
use super::inverter::{Applied, Inverter, Stepper};
use super::loops::Refs;
use super::trim::Trim;
use crate::error::InverseError;
use crate::model::GenericModel;
use crate::simulation::{Sample, Substep};
use nalgebra::SVector;

/// The result of an inverse run.
#[derive(Clone, Debug)]
pub struct InverseRun<const NX: usize, const NU: usize> {
    pub trim: Trim<NX, NU>,
    /// The initial state used: the trim with the explicit states applied.
    pub x0: SVector<f64, NX>,
    /// One row per output interval: state, applied inputs (the inverse solution), outputs.
    pub samples: Vec<Sample<NX, NU>>,
    /// Per row, each loop's reference and error.
    pub references: Vec<Vec<f64>>,
    pub errors: Vec<Vec<f64>>,
    /// The applied inputs of every internal step (for a replay at the internal step).
    pub step_times: Vec<f64>,
    pub step_inputs: Vec<SVector<f64, NU>>,
    /// Per actuator, the intervals [start, end) during which it sat at a limit.
    pub at_limit: Vec<Vec<(f64, f64)>>,
    pub time_at_limit: [f64; NU],
    /// Limit-to-limit swings of the loops' actuators (warnings; see [`super::swing`]).
    pub swings: Vec<super::swing::Swing>,
}

impl<M, const NX: usize, const NU: usize> Inverter<M, NX, NU>
where
    M: GenericModel<NX, NU>,
{
    /// Trim, then run.
    pub fn run(&self) -> Result<InverseRun<NX, NU>, InverseError> {
        let trim = self.trim()?;
        self.run_from(trim)
    }

    /// Run from a given trim (the explicit initial states still override it).
    pub fn run_from(&self, trim: Trim<NX, NU>) -> Result<InverseRun<NX, NU>, InverseError> {
        self.run_watched(trim, &mut |_, _| {})
    }

    /// [`Inverter::run_from`], showing `watch` the time and the stepper at the start of every
    /// internal step (the CLI checks the linearised closed loop's stability along the run).
    pub fn run_watched(
        &self,
        trim: Trim<NX, NU>,
        watch: &mut dyn FnMut(f64, &Stepper<NX, NU>),
    ) -> Result<InverseRun<NX, NU>, InverseError> {
        self.run_fed(trim, watch, None)
    }

    /// [`Inverter::run_watched`], publishing its inputs to `feed` as it makes them (for
    /// replays beside it, [`super::replay::replay_fed`]); the feed is ended, complete or not,
    /// whichever way the run ends.
    pub fn run_fed(
        &self,
        trim: Trim<NX, NU>,
        watch: &mut dyn FnMut(f64, &Stepper<NX, NU>),
        feed: Option<&Feed<NX, NU>>,
    ) -> Result<InverseRun<NX, NU>, InverseError> {
        let run = self.run_feeding(trim, watch, feed);
        if let Some(f) = feed {
            f.end(run.is_ok());
        }
        run
    }

    fn run_feeding(
        &self,
        trim: Trim<NX, NU>,
        watch: &mut dyn FnMut(f64, &Stepper<NX, NU>),
        feed: Option<&Feed<NX, NU>>,
    ) -> Result<InverseRun<NX, NU>, InverseError> {
        self.validate()?;
        let st = self.settings;
        let (per, nsteps) = st.grid()?;
        let mut s = self.start(&trim);
        let x0 = s.z.x;
        if let Some(f) = feed {
            f.start(x0);
        }
        let mut rows = Rows::new(self, &trim, per, nsteps, watch);
        rows.feed = feed.map(|f| (f, 0, 0));
        let steps = (0..nsteps).map(|k| {
            let (t, end) = (st.time(k), st.time(k + 1));
            Substep {
                start: t,
                len: end - t,
                end,
                end_index: Some(k as u64 + 1),
            }
        });
        let mut at = None;
        self.drive(&mut s, steps, &mut at, &mut rows)?;
        // The last row: what a step from the stop time would apply.
        let t = st.time(nsteps);
        let (refs, applied) = self.applied_at(&s, at.as_ref(), t, st.step);
        rows.record(t, &s, &refs, &applied, true)?;
        Ok(InverseRun {
            trim,
            x0,
            samples: rows.samples,
            references: rows.references,
            errors: rows.errors,
            step_times: rows.step_times,
            step_inputs: rows.step_inputs,
            at_limit: rows.at_limit.finish(st.stop),
            time_at_limit: s.time_at_limit,
            swings: rows.swings,
        })
    }
}

/// What the CLI's run records of each internal step: a row every `per` steps, every step's
/// input, the swing warnings and the at-limit log.
struct Rows<'a, M, const NX: usize, const NU: usize> {
    inv: &'a Inverter<M, NX, NU>,
    per: usize,
    k: usize,
    samples: Vec<Sample<NX, NU>>,
    references: Vec<Vec<f64>>,
    errors: Vec<Vec<f64>>,
    step_times: Vec<f64>,
    step_inputs: Vec<SVector<f64, NU>>,
    watches: Vec<(usize, super::swing::SwingWatch)>,
    swings: Vec<super::swing::Swing>,
    at_limit: AtLimitLog<NU>,
    watch: &'a mut dyn FnMut(f64, &Stepper<NX, NU>),
    /// Where the rows go as they are made, and how many steps and output rows went so far.
    feed: Option<(&'a Feed<NX, NU>, usize, usize)>,
}

impl<'a, M: GenericModel<NX, NU>, const NX: usize, const NU: usize> Rows<'a, M, NX, NU> {
    fn new(
        inv: &'a Inverter<M, NX, NU>,
        trim: &Trim<NX, NU>,
        per: usize,
        nsteps: usize,
        watch: &'a mut dyn FnMut(f64, &Stepper<NX, NU>),
    ) -> Self {
        let rows = nsteps / per + 2;
        Rows {
            inv,
            per,
            k: 0,
            samples: Vec::with_capacity(rows),
            references: Vec::with_capacity(rows),
            errors: Vec::with_capacity(rows),
            step_times: Vec::with_capacity(nsteps + 1),
            step_inputs: Vec::with_capacity(nsteps + 1),
            watches: inv.swing_watches(trim),
            swings: Vec::new(),
            at_limit: AtLimitLog::default(),
            watch,
            feed: None,
        }
    }

    /// The point `t` at the start of step `self.k` (or the stop time, `last`).
    fn record(
        &mut self,
        t: f64,
        s: &Stepper<NX, NU>,
        refs: &Refs<NU>,
        applied: &Applied<NU>,
        last: bool,
    ) -> Result<(), InverseError> {
        let (u, limits, err) = applied;
        let nl = self.inv.loops.len();
        if self.k.is_multiple_of(self.per) || last {
            let dudt = match s.prev_u {
                Some(p) => (u - p) / s.prev_h,
                None => SVector::zeros(),
            };
            let model = &self.inv.model;
            let mut y = vec![0.0; model.output_names().len()];
            model
                .outputs(&s.z.x, u, &dudt, &mut y)
                .map_err(|source| crate::error::SimError::Model { time: t, source })?;
            self.references.push(refs.value[..nl].to_vec());
            self.errors.push((0..nl).map(|j| err[j]).collect());
            self.samples.push(Sample {
                t,
                x: s.z.x,
                u: *u,
                limits: *limits,
                y,
            });
        }
        self.step_times.push(t);
        self.step_inputs.push(*u);
        for w in self.watches.iter_mut() {
            self.swings.extend(w.1.observe(t, u[w.0]));
        }
        self.at_limit.observe(t, limits.map(|l| l.at_limit()));
        self.k += 1;
        if let Some((feed, steps, rows)) = &mut self.feed
            && (self.step_times.len() - *steps >= BATCH || last)
        {
            feed.publish(
                (&self.step_times[*steps..], &self.step_inputs[*steps..]),
                self.samples[*rows..].iter().map(|p| (p.t, p.u)),
            );
            (*steps, *rows) = (self.step_times.len(), self.samples.len());
        }
        Ok(())
    }
}

impl<M: GenericModel<NX, NU>, const NX: usize, const NU: usize> StepObserver<NX, NU>
    for Rows<'_, M, NX, NU>
{
    fn before(
        &mut self,
        sub: &Substep,
        s: &Stepper<NX, NU>,
        refs: &Refs<NU>,
        applied: &Applied<NU>,
    ) -> Result<(), InverseError> {
        self.record(sub.start, s, refs, applied, false)?;
        (self.watch)(sub.start, s);
        Ok(())
    }
}
