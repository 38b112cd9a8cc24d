//! The inverse problem and its internal step: the closed loops integrated by RK4 from the
//! closed-loop trim, with the actuators' limits in the loop and the divergence watch
//! (divergence.rs) told of every step. A [`Stepper`] holds the closed loops' dynamic state
//! between steps; drive.rs takes the steps one after another, run.rs makes the CLI's run of
//! them.

use super::divergence::{DivergenceWatch, runaway};
#[cfg(doc)]
use super::loops::closed_loop_rhs;
use super::loops::{Loop, Refs, commands, output_rates, reference_values};
use super::trim::{Trim, closed_loop_trim};
use crate::error::{InverseError, Symptom};
use crate::model::{GenericModel, Limit};
use crate::simulation::RunSettings;
use crate::simulation::rk4::Augmented;
use nalgebra::SVector;

/// The input an internal step applies, the limit acting on each actuator, each loop's error.
pub type Applied<const NU: usize> = (SVector<f64, NU>, [Limit; NU], SVector<f64, NU>);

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

/// The dynamic state of the closed loops between internal steps: the model and integrator
/// states, the last applied input, the divergence watch. Plain numbers (Copy), so it can be
/// copied, stored and restored (FMU state) without allocating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stepper<const NX: usize, const NU: usize> {
    pub z: Augmented<f64, NX, NU>,
    /// The input applied on the previous internal step (None before the first).
    pub prev_u: Option<SVector<f64, NU>>,
    pub prev_h: f64,
    /// Internal steps taken.
    pub steps: u64,
    /// How many loops there are (the per-loop arrays' used length; at most one per actuator).
    pub n_loops: usize,
    /// Loop signs and stiffness (gain times effectiveness), per loop.
    pub signs: [f64; NU],
    pub stiffness: [f64; NU],
    /// Time each actuator spent at a limit \[s\].
    pub time_at_limit: [f64; NU],
    pub watch: DivergenceWatch<NU>,
}

impl<const NX: usize, const NU: usize> Stepper<NX, NU> {
    /// The loops' signs (one per loop).
    pub fn signs(&self) -> &[f64] {
        &self.signs[..self.n_loops]
    }
    /// The loops' stiffness (one per loop).
    pub fn stiffness(&self) -> &[f64] {
        &self.stiffness[..self.n_loops]
    }
}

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

    /// The stepper at the start: the trim with the explicit initial states applied.
    pub fn start(&self, trim: &Trim<NX, NU>) -> Stepper<NX, NU> {
        let mut x0 = trim.x;
        for &(i, v) in &self.initial {
            x0[i] = v;
        }
        let nl = self.loops.len();
        let mut signs = [0.0; NU];
        let mut stiffness = [0.0; NU];
        for k in 0..nl {
            signs[k] = trim.signs[k];
            stiffness[k] = self.loops[k].gain * trim.effectiveness[k].0.abs();
        }
        Stepper {
            z: Augmented { x: x0, xi: trim.xi },
            prev_u: None,
            prev_h: self.settings.step,
            steps: 0,
            n_loops: nl,
            signs,
            stiffness,
            time_at_limit: [0.0; NU],
            watch: DivergenceWatch::default(),
        }
    }

    /// The input applied on the internal step of length `h` that starts at `t`, which limit acts
    /// on each actuator, and each loop's error (indexed by loop).
    pub fn applied(&self, s: &Stepper<NX, NU>, t: f64, h: f64) -> Applied<NU> {
        let refs = reference_values(&self.loops, t);
        self.applied_for(s, &refs, h)
    }

    /// [`Inverter::applied`] for the loops' reference values at the step's start.
    pub fn applied_for(&self, s: &Stepper<NX, NU>, refs: &Refs<NU>, h: f64) -> Applied<NU> {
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
        let (u, mut limits) = self.model.actuators().shape(&cmd, s.prev_u.as_ref(), h);
        // An actuator with dynamics of its own is at its limit while its state is.
        for (j, l) in limits.iter_mut().enumerate() {
            if let Some((i, max)) = self.model.actuator_state(j) {
                *l = if s.z.x[i].abs() >= max {
                    Limit::Amplitude
                } else {
                    Limit::Free
                };
            }
        }
        (u, limits, err)
    }

    /// Advance the closed loops by one internal step of length `h` from time `t`, watching for
    /// divergence.
    pub fn advance(&self, s: &mut Stepper<NX, NU>, t: f64, h: f64) -> Result<(), InverseError> {
        let applied = self.applied(s, t, h);
        self.step(s, t, h, applied).map(|_| ())
    }

    /// One internal step of length `h` from `t` with its applied input ([`Inverter::applied`]
    /// at (`t`, `h`)), watching for divergence; returns the loops' references at `t + h` (the
    /// next step's [`Inverter::applied_for`] takes them when it starts exactly there, as
    /// [`Inverter::drive`] does).
    ///
    /// The RK4 step of [`closed_loop_rhs`] written out for f64 (bit-identical to `rk4` over it;
    /// a test checks): the first stage reuses the applied input, the references are evaluated
    /// once per stage time, and only the loops' actuators are shaped again at the later stages
    /// (the others keep their command, hence their applied value, over the step).
    pub fn step(
        &self,
        s: &mut Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: Applied<NU>,
    ) -> Result<Refs<NU>, InverseError> {
        let model = &self.model;
        let act = model.actuators();
        let loops = &self.loops;
        let k = s.steps;
        let (u, limits, err) = applied;
        for (i, l) in limits.iter().enumerate() {
            if l.at_limit() {
                s.time_at_limit[i] += h;
            }
        }
        if let Some((j, symptom)) =
            s.watch
                .before_step(loops, act, k, &u, s.prev_u.as_ref(), &limits)
        {
            return Err(self.diverged(j, t, symptom.named(model.input_names())));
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
            let (_, k2) = self.stage(s, &r_mid, &(z0 + k1 * half), &u, h, &mut lo, &mut hi)?;
            let (_, k3) = self.stage(s, &r_mid, &(z0 + k2 * half), &u, h, &mut lo, &mut hi)?;
            let (_, k4) = self.stage(s, &r_end, &(z0 + k3 * h), &u, h, &mut lo, &mut hi)?;
            Ok::<_, crate::error::ModelError>(z0 + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
        })();
        let z = match step {
            Ok(zn) => zn,
            Err(e) => {
                return Err(self.diverged(self.stiffest(s), t, Symptom::ModelFailed(e)));
            }
        };
        if let Some((j, symptom)) =
            s.watch
                .after_stages(loops, act, &lo, &hi, &u, s.prev_u.as_ref())
        {
            return Err(self.diverged(j, t, symptom.named(model.input_names())));
        }
        if let Some(i) = runaway(z.x.as_slice()) {
            return Err(self.diverged(
                self.stiffest(s),
                t + h,
                Symptom::RanAway {
                    state: model.state_names()[i].to_string(),
                    value: z.x[i],
                },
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

    /// One later RK4 stage at state `z`, for the loops' references `refs` at its time: the
    /// input it applies (the loop law and the shaping of the loops' actuators against the step's
    /// start input, the other inputs as applied at the step's start, `u0`) and the closed loops'
    /// derivative under it. Widens `lo`/`hi` by the stage's values.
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
    ) -> Result<(SVector<f64, NU>, Augmented<f64, NX, NU>), crate::error::ModelError> {
        let act = self.model.actuators();
        let mut u = *u0;
        let mut limits = [Limit::Free; NU];
        let mut err = SVector::<f64, NU>::zeros();
        // A model whose derivative splits (state part, input part) gives the output rates from
        // the state part, which the derivative then completes.
        let rates = super::loops::any_rate(&self.loops);
        let part = if rates {
            self.model.state_part(&z.x).transpose()?
        } else {
            None
        };
        let ydot = match &part {
            Some(p) => {
                let mut r = SVector::<f64, NU>::zeros();
                for (k, l) in self.loops.iter().enumerate() {
                    if l.rate_gain > 0.0 {
                        r[k] = p[l.output];
                    }
                }
                r
            }
            None if rates => output_rates(&self.model, &self.loops, &z.x)?,
            None => SVector::zeros(),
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
        let dz = self.stage_rhs_from(s, z, &u, &limits, &err, part)?;
        Ok((u, dz))
    }

    /// The states and inputs of the four RK4 stages of the internal step from (`t`, `h`), given
    /// its [`Inverter::applied`] (the first): the state each stage evaluates at, and the input
    /// a forward model integrating with the same RK4 must be given there to follow the inverse
    /// to rounding. Changes nothing.
    #[allow(clippy::type_complexity)]
    pub fn stages(
        &self,
        s: &Stepper<NX, NU>,
        t: f64,
        h: f64,
        applied: &Applied<NU>,
    ) -> Result<[(SVector<f64, NX>, SVector<f64, NU>); 4], crate::error::ModelError> {
        let (u, limits, err) = applied;
        let (r_mid, r_end) = (
            reference_values(&self.loops, t + 0.5 * h),
            reference_values(&self.loops, t + h),
        );
        let (mut lo, mut hi) = ([0.0; NU], [0.0; NU]);
        let z1 = s.z;
        let half = 0.5 * h;
        let k1 = self.stage_rhs(s, &z1, u, limits, err)?;
        let z2 = z1 + k1 * half;
        let (u2, k2) = self.stage(s, &r_mid, &z2, u, h, &mut lo, &mut hi)?;
        let z3 = z1 + k2 * half;
        let (u3, k3) = self.stage(s, &r_mid, &z3, u, h, &mut lo, &mut hi)?;
        let z4 = z1 + k3 * h;
        let (u4, _) = self.stage(s, &r_end, &z4, u, h, &mut lo, &mut hi)?;
        Ok([(z1.x, *u), (z2.x, u2), (z3.x, u3), (z4.x, u4)])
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
        self.stage_rhs_from(s, z, u, limits, err, None)
    }

    /// [`Inverter::stage_rhs`], the derivative completed from the model's state part at `z`
    /// where the stage has it.
    #[inline(always)]
    fn stage_rhs_from(
        &self,
        s: &Stepper<NX, NU>,
        z: &Augmented<f64, NX, NU>,
        u: &SVector<f64, NU>,
        limits: &[Limit; NU],
        err: &SVector<f64, NU>,
        part: Option<SVector<f64, NX>>,
    ) -> Result<Augmented<f64, NX, NU>, crate::error::ModelError> {
        let dx = match part {
            Some(p) => self.model.complete_derivative(&z.x, u, p)?,
            None => self.model.derivative(&z.x, u)?,
        };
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
        (0..s.n_loops)
            .max_by(|&a, &b| s.stiffness[a].total_cmp(&s.stiffness[b]))
            .unwrap_or(0)
    }

    fn diverged(&self, k: usize, time: f64, symptom: Symptom) -> InverseError {
        InverseError::Diverged {
            time,
            symptom,
            loop_index: Some(k),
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
