//! The inverse run: the closed loops integrated by RK4 from the closed-loop trim, with the
//! actuators' limits in the loop, a record of when each actuator sits at a limit, and a watch for
//! divergence (non-finite or runaway states, actuators chattering between opposite limits,
//! swinging within a step, oscillating at the step frequency or stuck on a spurious fixed point).
//!
//! The run is built from a [`Stepper`] (the dynamic state of the closed loops) advanced one
//! internal step at a time, so a co-simulation component can drive the same code step by step.

#[cfg(doc)]
use super::loops::closed_loop_rhs;
use super::loops::{Loop, Refs, commands, output_rates, reference_values};
use super::trim::{Trim, closed_loop_trim};
use crate::error::InverseError;
use crate::model::{GenericModel, Limit};
use crate::simulation::rk4::Augmented;
use crate::simulation::{RunSettings, Sample};
use nalgebra::SVector;

/// An inverse simulation problem on `model`.
#[derive(Clone, Debug)]
pub struct Inverter<M, const NX: usize, const NU: usize> {
    pub model: M,
    pub loops: Vec<Loop>,
    /// Commands of the inputs no loop drives.
    pub fixed: SVector<f64, NU>,
    /// Initial positions and other states the trim does not determine.
    pub base: SVector<f64, NX>,
    /// States set explicitly: they override the trim.
    pub initial: Vec<(usize, f64)>,
    pub settings: RunSettings,
}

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

/// The dynamic state of the closed loops between internal steps: the model and integrator
/// states, the last applied input, the divergence watch. Plain numbers, so it can be copied,
/// stored and restored (FMU state).
#[derive(Clone, Debug, PartialEq)]
pub struct Stepper<const NX: usize, const NU: usize> {
    pub z: Augmented<f64, NX, NU>,
    /// The input applied on the previous internal step (None before the first).
    pub prev_u: Option<SVector<f64, NU>>,
    pub prev_h: f64,
    /// Internal steps taken.
    pub steps: u64,
    /// Loop signs and stiffness (gain times effectiveness), per loop.
    pub signs: Vec<f64>,
    pub stiffness: Vec<f64>,
    /// Time each actuator spent at a limit \[s\].
    pub time_at_limit: [f64; NU],
    /// Divergence watch, per loop: (side, step, count) of limit flips; runs of wide stage spread,
    /// of a stuck actuator; (last change, run) of step-to-step alternation.
    pub chatter: Vec<(f64, u64, u64)>,
    pub spread_run: Vec<u64>,
    pub stuck_run: Vec<u64>,
    pub alternation: Vec<(f64, u64)>,
}

/// Internal steps within which an actuator going from one amplitude limit to the opposite one
/// counts as a chatter, and how many chatters in a row mean a limit cycle.
const CHATTER_STEPS: u64 = 10;
const CHATTER_COUNT: u64 = 6;
/// An actuator whose RK4 stage values within one step spread over more than this fraction of
/// its full range, for `SPREAD_STEPS` steps in a row, is in a numerical limit cycle: the loop is
/// too stiff for the step (a healthy loop's command changes little within a step).
const SPREAD_FRACTION: f64 = 0.1;
const SPREAD_STEPS: u64 = 20;
/// An actuator whose step-to-step change flips sign on this many steps in a row, each change
/// above `ALTERNATION_FRACTION` of its range, oscillates at the step frequency: a numerical
/// instability (no physical response of the model is resolved at that frequency).
const ALTERNATION_STEPS: u64 = 50;
const ALTERNATION_FRACTION: f64 = 1e-4;
/// An unstable loop may also settle on a spurious fixed point of the RK4 map: the actuator then
/// hardly moves from step to step while its stage values within each step keep spreading. Seen
/// for `STUCK_STEPS` steps in a row (a stable transient decays well within that), it is a
/// numerical instability.
const STUCK_RATIO: f64 = 10.0;
const STUCK_FRACTION: f64 = 1e-3;
const STUCK_STEPS: u64 = 100;
/// A state beyond this magnitude is a runaway.
const RUNAWAY: f64 = 1e9;

impl<M, const NX: usize, const NU: usize> Inverter<M, NX, NU>
where
    M: GenericModel<NX, NU>,
{
    /// "loop 1 (u -> n)".
    pub fn loop_name(&self, k: usize) -> String {
        let l = &self.loops[k];
        format!(
            "loop {} ({} -> {})",
            k + 1,
            self.model.state_names()[l.output],
            self.model.input_names()[l.actuator]
        )
    }

    /// Check the loop set: indices in range, positive finite gains, valid references, one loop
    /// per actuator and per output.
    pub fn validate(&self) -> Result<(), InverseError> {
        let bad = |m: String| Err(InverseError::Setup(m));
        if self.loops.is_empty() {
            return bad("no loops: an inverse simulation needs at least one".into());
        }
        for (k, l) in self.loops.iter().enumerate() {
            let n = k + 1;
            if l.output >= NX {
                return bad(format!("loop {n}: output index {} out of range", l.output));
            }
            if l.actuator >= NU {
                return bad(format!(
                    "loop {n}: actuator index {} out of range",
                    l.actuator
                ));
            }
            if !(l.gain.is_finite() && l.gain > 0.0) {
                return bad(format!(
                    "{}: gain {} must be a finite magnitude > 0 (the sign is derived)",
                    self.loop_name(k),
                    l.gain
                ));
            }
            if !(l.integral_gain.is_finite() && l.integral_gain >= 0.0) {
                return bad(format!(
                    "{}: integral gain {} must be finite and >= 0",
                    self.loop_name(k),
                    l.integral_gain
                ));
            }
            if !(l.rate_gain.is_finite() && l.rate_gain >= 0.0) {
                return bad(format!(
                    "{}: rate gain {} must be finite and >= 0",
                    self.loop_name(k),
                    l.rate_gain
                ));
            }
            if l.rate_gain > 0.0 && self.model.state_rate(&SVector::zeros(), l.output).is_none() {
                return bad(format!(
                    "{}: a rate gain needs an output whose rate follows from the state alone (a \
                     position or an angle: x y z phi theta psi); {}'s rate depends on the \
                     actuators directly, so a rate term would make the loop law implicit",
                    self.loop_name(k),
                    self.model.state_names()[l.output]
                ));
            }
            if let Some(s) = l.sign
                && s != 1.0
                && s != -1.0
            {
                return bad(format!("{}: sign {s} must be +1 or -1", self.loop_name(k)));
            }
            if let Err(e) = l.reference.validate() {
                return bad(format!("{} reference: {e}", self.loop_name(k)));
            }
            if l.reference.terms.is_empty() {
                return bad(format!("{}: the reference has no terms", self.loop_name(k)));
            }
            for (j, o) in self.loops[..k].iter().enumerate() {
                if o.actuator == l.actuator {
                    return bad(format!(
                        "{} and {} drive the same actuator",
                        self.loop_name(j),
                        self.loop_name(k)
                    ));
                }
                if o.output == l.output {
                    return bad(format!(
                        "{} and {} control the same output",
                        self.loop_name(j),
                        self.loop_name(k)
                    ));
                }
            }
        }
        for &(i, v) in &self.initial {
            if i >= NX || !v.is_finite() {
                return bad(format!("initial state {i} = {v}: expected a finite value"));
            }
        }
        self.settings.grid()?;
        Ok(())
    }

    /// The closed-loop trim of the initial references.
    pub fn trim(&self) -> Result<Trim<NX, NU>, InverseError> {
        self.validate()?;
        closed_loop_trim(
            &self.model,
            &self.loops,
            &self.fixed,
            &self.base,
            self.settings.start,
        )
    }

    /// Trim, then run.
    pub fn run(&self) -> Result<InverseRun<NX, NU>, InverseError> {
        let trim = self.trim()?;
        self.run_from(trim)
    }

    /// The stepper at the start: the trim with the explicit initial states applied.
    pub fn start(&self, trim: &Trim<NX, NU>) -> Stepper<NX, NU> {
        let mut x0 = trim.x;
        for &(i, v) in &self.initial {
            x0[i] = v;
        }
        let nl = self.loops.len();
        Stepper {
            z: Augmented { x: x0, xi: trim.xi },
            prev_u: None,
            prev_h: self.settings.step,
            steps: 0,
            signs: trim.signs.clone(),
            stiffness: (0..nl)
                .map(|k| self.loops[k].gain * trim.effectiveness[k].0.abs())
                .collect(),
            time_at_limit: [0.0; NU],
            chatter: vec![(0.0, 0, 0); nl],
            spread_run: vec![0; nl],
            stuck_run: vec![0; nl],
            alternation: vec![(0.0, 0); nl],
        }
    }

    /// The input applied on the internal step of length `h` that starts at `t`, which limit acts
    /// on each actuator, and each loop's error (indexed by loop).
    pub fn applied(
        &self,
        s: &Stepper<NX, NU>,
        t: f64,
        h: f64,
    ) -> (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>) {
        let refs = reference_values(&self.loops, t);
        self.applied_for(s, &refs, h)
    }

    /// [`Inverter::applied`] for the loops' reference values at the step's start.
    pub fn applied_for(
        &self,
        s: &Stepper<NX, NU>,
        refs: &Refs<NU>,
        h: f64,
    ) -> (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>) {
        // The kinematics fail only at pitch +-90 deg, which the step's own derivative then
        // reports; the rate term is 0 there meanwhile.
        let ydot =
            output_rates(&self.model, &self.loops, &s.z.x).unwrap_or_else(|_| SVector::zeros());
        let (cmd, err) = commands(
            &self.loops,
            &s.signs,
            &self.fixed,
            refs,
            &s.z.x,
            &s.z.xi,
            &ydot,
        );
        let (u, limits) = self.model.actuators().shape(&cmd, s.prev_u.as_ref(), h);
        (u, limits, err)
    }

    /// Advance the closed loops by one internal step of length `h` from time `t`, watching for
    /// divergence.
    pub fn advance(&self, s: &mut Stepper<NX, NU>, t: f64, h: f64) -> Result<(), InverseError> {
        let applied = self.applied(s, t, h);
        self.advance_from(s, t, h, applied)
    }

    /// [`Inverter::advance`] for a caller that already has [`Inverter::applied`] at (`t`, `h`).
    ///
    /// The RK4 step of [`closed_loop_rhs`] written out for f64 (bit-identical to `rk4` over it;
    /// a test checks): the first stage reuses the applied input, the references are evaluated
    /// once per stage time, and only the loops' actuators are shaped again at the later stages
    /// (the others keep their command, hence their applied value, over the step).
    pub fn advance_from(
        &self,
        s: &mut Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>),
    ) -> Result<(), InverseError> {
        self.step(s, t, h, applied).map(|_| ())
    }

    /// [`Inverter::advance_from`], returning the loops' references at `t + h`: the next step's
    /// [`Inverter::applied_for`] takes them when it starts exactly there (as the CLI's run does).
    pub fn advance_carrying(
        &self,
        s: &mut Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>),
    ) -> Result<Refs<NU>, InverseError> {
        self.step(s, t, h, applied)
    }

    /// [`Inverter::advance_from`], returning the loops' references at `t + h` (the next step's
    /// start, when the grid puts it exactly there).
    fn step(
        &self,
        s: &mut Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>),
    ) -> Result<Refs<NU>, InverseError> {
        let model = &self.model;
        let act = model.actuators();
        let loops = &self.loops;
        let k = s.steps;
        let (u, limits, err) = applied;
        for (i, l) in limits.iter().enumerate() {
            if matches!(l, Limit::Amplitude | Limit::Rate) {
                s.time_at_limit[i] += h;
            }
        }
        if let Some(p) = s.prev_u {
            for (j, l) in loops.iter().enumerate() {
                let a = l.actuator;
                let d = u[a] - p[a];
                let (last, run) = s.alternation[j];
                let big = d.abs() > ALTERNATION_FRACTION * 2.0 * act.max[a].min(1e300);
                let run = if big && d * last < 0.0 {
                    run.saturating_add(1)
                } else {
                    0
                };
                s.alternation[j] = (if big { d } else { 0.0 }, run);
                if run >= ALTERNATION_STEPS {
                    return Err(self.diverged(
                        j,
                        t,
                        format!(
                            "{} oscillates at the step frequency (its change flips sign every step)",
                            model.input_names()[a]
                        ),
                    ));
                }
            }
        }
        // Chatter: an actuator flipping between opposite amplitude limits, again and again.
        for (j, l) in loops.iter().enumerate() {
            let a = l.actuator;
            if limits[a] == Limit::Amplitude {
                let side = u[a].signum();
                let (last_side, last_k, count) = s.chatter[j];
                if side != last_side {
                    let n = if last_side != 0.0 && k.saturating_sub(last_k) <= CHATTER_STEPS {
                        count.saturating_add(1)
                    } else {
                        0
                    };
                    s.chatter[j] = (side, k, n);
                    if n >= CHATTER_COUNT {
                        return Err(self.diverged(
                            j,
                            t,
                            format!(
                                "{} chatters between its limits +-{}",
                                model.input_names()[a],
                                act.max[a]
                            ),
                        ));
                    }
                } else {
                    s.chatter[j].1 = k;
                }
            }
        }

        // Each loop actuator's lowest and highest value over the RK4 stages.
        let mut lo = [f64::INFINITY; NU];
        let mut hi = [f64::NEG_INFINITY; NU];
        for l in loops {
            lo[l.actuator] = u[l.actuator];
            hi[l.actuator] = u[l.actuator];
        }
        // Filled in place (a returned array would be copied right after its scalar stores, which
        // stalls the store-to-load forwarding).
        let (r_mid, r_end) = if super::loops::any_rate(loops) {
            (
                reference_values(loops, t + 0.5 * h),
                reference_values(loops, t + h),
            )
        } else {
            let mut mid = Refs {
                value: [0.0; NU],
                rate: [0.0; NU],
            };
            let mut end = mid;
            for (k, l) in loops.iter().enumerate() {
                mid.value[k] = l.reference.value(t + 0.5 * h);
                end.value[k] = l.reference.value(t + h);
            }
            (mid, end)
        };
        let z0 = s.z;
        let step = (|| {
            let half = 0.5 * h;
            let k1 = self.stage_rhs(s, &z0, &u, &limits, &err)?;
            let k2 = self.stage(s, &r_mid, &(z0 + k1 * half), &u, h, &mut lo, &mut hi)?;
            let k3 = self.stage(s, &r_mid, &(z0 + k2 * half), &u, h, &mut lo, &mut hi)?;
            let k4 = self.stage(s, &r_end, &(z0 + k3 * h), &u, h, &mut lo, &mut hi)?;
            Ok::<_, crate::error::ModelError>(z0 + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
        })();
        let z = match step {
            Ok(zn) => zn,
            Err(e) => {
                return Err(self.diverged(self.stiffest(s), t, format!("the model failed: {e}")));
            }
        };
        for (j, l) in loops.iter().enumerate() {
            let a = l.actuator;
            let range = 2.0 * act.max[a];
            if !range.is_finite() {
                continue;
            }
            let spread = hi[a] - lo[a];
            if spread > SPREAD_FRACTION * range {
                s.spread_run[j] = s.spread_run[j].saturating_add(1);
                if s.spread_run[j] >= SPREAD_STEPS {
                    return Err(self.diverged(
                        j,
                        t,
                        format!(
                            "{} swings over {:.0} % of its range within each internal step (a numerical limit cycle)",
                            model.input_names()[a],
                            100.0 * spread / range
                        ),
                    ));
                }
            } else {
                s.spread_run[j] = 0;
            }
            let moved = s.prev_u.map_or(f64::INFINITY, |p| (u[a] - p[a]).abs());
            if spread > STUCK_FRACTION * range && spread > STUCK_RATIO * moved {
                s.stuck_run[j] = s.stuck_run[j].saturating_add(1);
                if s.stuck_run[j] >= STUCK_STEPS {
                    return Err(self.diverged(
                        j,
                        t,
                        format!(
                            "{} sits on a spurious fixed point of the integrator (its value within each step spreads over {:.2} % of its range while it does not move)",
                            model.input_names()[a],
                            100.0 * spread / range
                        ),
                    ));
                }
            } else {
                s.stuck_run[j] = 0;
            }
        }
        // One sum of magnitudes first (finite and small in a healthy run), the search after.
        let size: f64 = z.x.iter().map(|v| v.abs()).sum();
        if (!size.is_finite() || size > RUNAWAY)
            && let Some(i) = z.x.iter().position(|v| !v.is_finite() || v.abs() > RUNAWAY)
        {
            return Err(self.diverged(
                self.stiffest(s),
                t + h,
                format!("{} ran away to {}", model.state_names()[i], z.x[i]),
            ));
        }
        model
            .check_state(&z.x)
            .map_err(|message| InverseError::OutOfDomain {
                time: t + h,
                message,
            })?;
        s.z = z;
        s.prev_u = Some(u);
        s.prev_h = h;
        s.steps = s.steps.saturating_add(1);
        Ok(r_end)
    }

    /// One later RK4 stage at state `z`, for the loops' references `refs` at its time: the loop
    /// law and the shaping of the loops' actuators (against the step's start input), the other
    /// inputs as applied at the step's start (`u0`). Widens `lo`/`hi` by the stage's values.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn stage(
        &self,
        s: &Stepper<NX, NU>,
        refs: &Refs<NU>,
        z: &Augmented<f64, NX, NU>,
        u0: &SVector<f64, NU>,
        h: f64,
        lo: &mut [f64; NU],
        hi: &mut [f64; NU],
    ) -> Result<Augmented<f64, NX, NU>, crate::error::ModelError> {
        let (u, limits, err) = self.stage_applied(s, refs, z, u0, h, lo, hi)?;
        self.stage_rhs(s, z, &u, &limits, &err)
    }

    /// The input a later RK4 stage applies at state `z` (the loops' actuators shaped again,
    /// the others as `u0`), with the limits and loop errors.
    #[allow(clippy::type_complexity, clippy::too_many_arguments)]
    #[inline(always)]
    fn stage_applied(
        &self,
        s: &Stepper<NX, NU>,
        refs: &Refs<NU>,
        z: &Augmented<f64, NX, NU>,
        u0: &SVector<f64, NU>,
        h: f64,
        lo: &mut [f64; NU],
        hi: &mut [f64; NU],
    ) -> Result<(SVector<f64, NU>, [Limit; NU], SVector<f64, NU>), crate::error::ModelError> {
        let act = self.model.actuators();
        let mut u = *u0;
        let mut limits = [Limit::Free; NU];
        let mut err = SVector::<f64, NU>::zeros();
        let ydot = if super::loops::any_rate(&self.loops) {
            output_rates(&self.model, &self.loops, &z.x)?
        } else {
            SVector::zeros()
        };
        for (k, l) in self.loops.iter().enumerate() {
            // As `commands`, then `Actuators::shape`, for this loop's actuator.
            let e = refs.value[k] - z.x[l.output];
            let mut c = e * l.gain;
            if l.rate_gain > 0.0 {
                c += (refs.rate[k] - ydot[k]) * l.rate_gain;
            }
            if l.integral_gain > 0.0 {
                c += z.xi[k] * l.integral_gain;
            }
            let a = l.actuator;
            let (ua, limit) = act.shape_one(a, c * s.signs[k], s.prev_u.map(|p| p[a]), h);
            u[a] = ua;
            limits[a] = limit;
            // (Plain comparisons: `ua` is finite, and f64::min/max spend instructions on NaN.)
            if ua < lo[a] {
                lo[a] = ua;
            }
            if ua > hi[a] {
                hi[a] = ua;
            }
            err[k] = e;
        }
        Ok((u, limits, err))
    }

    /// The inputs the four RK4 stages of the internal step from (`t`, `h`) apply, given its
    /// [`Inverter::applied`] (the first): what a forward model integrating with the same RK4
    /// must be given at each stage to follow the inverse to rounding. Changes nothing.
    pub fn stage_inputs(
        &self,
        s: &Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: &(SVector<f64, NU>, [Limit; NU], SVector<f64, NU>),
    ) -> Result<[SVector<f64, NU>; 4], crate::error::ModelError> {
        let (u, limits, err) = applied;
        let (r_mid, r_end) = (
            reference_values(&self.loops, t + 0.5 * h),
            reference_values(&self.loops, t + h),
        );
        let (mut lo, mut hi) = ([0.0; NU], [0.0; NU]);
        let z0 = s.z;
        let half = 0.5 * h;
        let k1 = self.stage_rhs(s, &z0, u, limits, err)?;
        let z2 = z0 + k1 * half;
        let a2 = self.stage_applied(s, &r_mid, &z2, u, h, &mut lo, &mut hi)?;
        let k2 = self.stage_rhs(s, &z2, &a2.0, &a2.1, &a2.2)?;
        let z3 = z0 + k2 * half;
        let a3 = self.stage_applied(s, &r_mid, &z3, u, h, &mut lo, &mut hi)?;
        let k3 = self.stage_rhs(s, &z3, &a3.0, &a3.1, &a3.2)?;
        let z4 = z0 + k3 * h;
        let a4 = self.stage_applied(s, &r_end, &z4, u, h, &mut lo, &mut hi)?;
        Ok([*u, a2.0, a3.0, a4.0])
    }

    /// The closed loops' right-hand side at state `z` under the applied input `u` (limits and
    /// loop errors alongside), as [`closed_loop_rhs`].
    #[inline(always)]
    fn stage_rhs(
        &self,
        s: &Stepper<NX, NU>,
        z: &Augmented<f64, NX, NU>,
        u: &SVector<f64, NU>,
        limits: &[Limit; NU],
        err: &SVector<f64, NU>,
    ) -> Result<Augmented<f64, NX, NU>, crate::error::ModelError> {
        let dx = self.model.derivative(&z.x, u)?;
        let mut dxi = SVector::<f64, NU>::zeros();
        for (j, l) in self.loops.iter().enumerate() {
            if l.integral_gain > 0.0 {
                let pushes = (err[j] * s.signs[j]).signum() == u[l.actuator].signum();
                if !(limits[l.actuator] == Limit::Amplitude && pushes) {
                    dxi[j] = err[j];
                }
            }
        }
        Ok(Augmented { x: dx, xi: dxi })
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
        self.validate()?;
        let st = self.settings;
        let (per, nsteps) = st.grid()?;
        let model = &self.model;
        let ny = model.output_names().len();
        let nl = self.loops.len();
        let mut s = self.start(&trim);
        let x0 = s.z.x;
        let rows = nsteps / per + 2;
        let mut samples = Vec::with_capacity(rows);
        let mut references = Vec::with_capacity(rows);
        let mut errors = Vec::with_capacity(rows);
        let mut step_times = Vec::with_capacity(nsteps + 1);
        let mut step_inputs = Vec::with_capacity(nsteps + 1);
        let mut at_limit: Vec<Vec<(f64, f64)>> = vec![Vec::new(); NU];
        let mut limit_since: [Option<f64>; NU] = [None; NU];
        let mut carried: Option<(f64, Refs<NU>)> = None;
        let mut watches = self.swing_watches(&trim);
        let mut swings = Vec::new();
        for k in 0..=nsteps {
            let t = st.time(k);
            let h = st.time(k + 1) - t;
            let h_rate = if k == nsteps { st.step } else { h };
            // The references at t: the last step's end values when it ended exactly at t.
            let refs = match carried {
                Some((te, r)) if te == t => r,
                _ => reference_values(&self.loops, t),
            };
            let (u, limits, err) = self.applied_for(&s, &refs, h_rate);
            if k % per == 0 || k == nsteps {
                let dudt = match s.prev_u {
                    Some(p) => (u - p) / s.prev_h,
                    None => SVector::zeros(),
                };
                let mut y = vec![0.0; ny];
                model
                    .outputs(&s.z.x, &u, &dudt, &mut y)
                    .map_err(|source| crate::error::SimError::Model { time: t, source })?;
                references.push(refs.value[..nl].to_vec());
                errors.push((0..nl).map(|j| err[j]).collect());
                samples.push(Sample {
                    t,
                    x: s.z.x,
                    u,
                    limits,
                    y,
                });
            }
            step_times.push(t);
            step_inputs.push(u);
            for w in watches.iter_mut() {
                swings.extend(w.1.observe(t, u[w.0]));
            }
            for i in 0..NU {
                let at = matches!(limits[i], Limit::Amplitude | Limit::Rate);
                match (at, limit_since[i]) {
                    (true, None) => limit_since[i] = Some(t),
                    (false, Some(since)) => {
                        at_limit[i].push((since, t));
                        limit_since[i] = None;
                    }
                    _ => {}
                }
            }
            if k == nsteps {
                break;
            }
            watch(t, &s);
            carried = Some((t + h, self.step(&mut s, t, h, (u, limits, err))?));
        }
        for i in 0..NU {
            if let Some(since) = limit_since[i] {
                at_limit[i].push((since, st.stop));
            }
        }
        Ok(InverseRun {
            trim,
            x0,
            samples,
            references,
            errors,
            step_times,
            step_inputs,
            at_limit,
            time_at_limit: s.time_at_limit,
            swings,
        })
    }

    /// One swing watch per loop (actuator index, watch), windows from the trim's control
    /// effectiveness.
    pub fn swing_watches(&self, trim: &Trim<NX, NU>) -> Vec<(usize, super::swing::SwingWatch)> {
        let act = self.model.actuators();
        self.loops
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let (c, order) = trim.effectiveness[k];
                let window = super::swing::window(c, order, l.gain);
                (
                    l.actuator,
                    super::swing::SwingWatch::new(k, l.actuator, act.max[l.actuator], window),
                )
            })
            .collect()
    }

    /// The loop with the largest gain times effectiveness: the fastest closed-loop pole.
    fn stiffest(&self, s: &Stepper<NX, NU>) -> usize {
        (0..self.loops.len())
            .max_by(|&a, &b| s.stiffness[a].total_cmp(&s.stiffness[b]))
            .unwrap_or(0)
    }

    fn diverged(&self, k: usize, time: f64, symptom: String) -> InverseError {
        InverseError::Diverged {
            time,
            symptom,
            loop_name: self.loop_name(k),
            gain: self.loops[k].gain,
            step: self.settings.step,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::loops::closed_loop_rhs;
    use super::*;
    use crate::simulation::rk4::rk4;

    /// One step of the generic definition: `rk4` over `closed_loop_rhs`.
    fn generic_step<M: GenericModel<NX, NU>, const NX: usize, const NU: usize>(
        inv: &Inverter<M, NX, NU>,
        s: &Stepper<NX, NU>,
        t: f64,
        h: f64,
    ) -> Augmented<f64, NX, NU> {
        let act = *inv.model.actuators();
        rk4::<f64, _, crate::error::ModelError>(
            |ts, zs| {
                let refs = reference_values(&inv.loops, ts);
                closed_loop_rhs(
                    &inv.model,
                    &act,
                    &inv.loops,
                    &s.signs,
                    &inv.fixed,
                    s.prev_u.as_ref(),
                    h,
                    &refs,
                    zs,
                )
                .map(|r| r.0)
            },
            t,
            &s.z,
            h,
        )
        .unwrap()
    }

    #[test]
    fn the_written_out_step_is_bit_identical_to_rk4_over_the_closed_loop_rhs() {
        // (case, add integral action, rate limit and dead zone, a limit acts in the first 30 s)
        for (name, tweak, limited) in [
            ("paper-5.1b", false, true),
            ("paper-5.3", false, false),
            ("paper-4.1", true, true),
        ] {
            let mut inv = crate::case::Case::load(name).unwrap().inverter().unwrap();
            if tweak {
                // Integral action, a rate limit and a dead zone, so every branch is taken.
                inv.loops[0].integral_gain = 2e4;
                inv.model.actuators.rate_max[1] = 0.02;
                inv.model.actuators.dead_zone[0] = 1e-4;
            }
            let trim = inv.trim().unwrap();
            let mut s = inv.start(&trim);
            let h = inv.settings.step;
            let mut saturated = 0;
            for k in 0..3000 {
                let t = inv.settings.time(k);
                let expected = generic_step(&inv, &s, t, h);
                let (_, limits, _) = inv.applied(&s, t, h);
                saturated += limits.iter().filter(|l| **l != Limit::Free).count();
                inv.advance(&mut s, t, h).unwrap();
                assert_eq!(s.z, expected, "{name}: step {k}");
            }
            assert_eq!(saturated > 0, limited, "{name}: limits acting");
        }
    }
}
