//! The watch for numerical divergence of the closed loops: the symptoms by which a loop that is
//! too stiff for the step (or simply unstable) shows itself long before its states overflow:
//! an actuator chattering between opposite limits, swinging within each step, oscillating at
//! the step frequency, stuck on a spurious fixed point of the integrator, or a state running
//! away. Plain numbers per loop, so it is part of the stepper (and of an FMU's state).

use super::loops::Loop;
use crate::error::Symptom;
use crate::model::{Actuators, Limit};
use nalgebra::SVector;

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
/// A state (or a plant's output) beyond this magnitude is a runaway.
pub const RUNAWAY: f64 = 1e9;

/// The running evidence, per loop (indexed by loop; loops beyond the case's stay at rest).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DivergenceWatch<const NU: usize> {
    /// (side, step, count) of amplitude-limit flips.
    pub chatter: [(f64, u64, u64); NU],
    /// Steps in a row with a wide spread of the stage values.
    pub spread_run: [u64; NU],
    /// Steps in a row stuck (wide spread, no movement).
    pub stuck_run: [u64; NU],
    /// (last change, run) of step-to-step alternation.
    pub alternation: [(f64, u64); NU],
}

/// What the watch saw, on which actuator (its index; [`Sign::named`] names it).
#[derive(Clone, Debug, PartialEq)]
pub enum Sign {
    /// Its step-to-step change flips sign every step.
    StepFrequency { actuator: usize },
    /// It flips between its amplitude limits +-`limit`.
    Chatter { actuator: usize, limit: f64 },
    /// Its stage values spread over `fraction` of its range within each step.
    Spread { actuator: usize, fraction: f64 },
    /// It does not move while its stage values spread over `fraction` of its range.
    Stuck { actuator: usize, fraction: f64 },
}

impl Sign {
    /// The symptom, the actuator named by the model's input names.
    pub fn named(&self, inputs: &[&str]) -> Symptom {
        let name = |a: usize| {
            inputs
                .get(a)
                .map_or_else(|| format!("input {a}"), |n| n.to_string())
        };
        match *self {
            Sign::StepFrequency { actuator } => Symptom::StepFrequency {
                actuator: name(actuator),
            },
            Sign::Chatter { actuator, limit } => Symptom::Chatter {
                actuator: name(actuator),
                limit,
            },
            Sign::Spread { actuator, fraction } => Symptom::Spread {
                actuator: name(actuator),
                fraction,
            },
            Sign::Stuck { actuator, fraction } => Symptom::Stuck {
                actuator: name(actuator),
                fraction,
            },
        }
    }
}

impl<const NU: usize> Default for DivergenceWatch<NU> {
    fn default() -> Self {
        DivergenceWatch {
            chatter: [(0.0, 0, 0); NU],
            spread_run: [0; NU],
            stuck_run: [0; NU],
            alternation: [(0.0, 0); NU],
        }
    }
}

impl<const NU: usize> DivergenceWatch<NU> {
    /// Forget loop `k`'s step-to-step alternation (its reference was just set from outside: a
    /// staircase reference makes the actuator's change flip sign by itself).
    pub fn restart_alternation(&mut self, k: usize) {
        if let Some(a) = self.alternation.get_mut(k) {
            *a = (0.0, 0);
        }
    }

    /// Before internal step number `step`: the input `u` it applies (after `prev`, the last
    /// step's) and the limits acting. Returns the loop and symptom of a divergence.
    pub fn before_step(
        &mut self,
        loops: &[Loop],
        act: &Actuators<NU>,
        step: u64,
        u: &SVector<f64, NU>,
        prev: Option<&SVector<f64, NU>>,
        limits: &[Limit; NU],
    ) -> Option<(usize, Sign)> {
        if let Some(p) = prev {
            for (j, l) in loops.iter().enumerate() {
                let a = l.actuator;
                let d = u[a] - p[a];
                let (last, run) = self.alternation[j];
                let big = d.abs() > ALTERNATION_FRACTION * 2.0 * act.max[a].min(1e300);
                let run = if big && d * last < 0.0 {
                    run.saturating_add(1)
                } else {
                    0
                };
                self.alternation[j] = (if big { d } else { 0.0 }, run);
                if run >= ALTERNATION_STEPS {
                    return Some((j, Sign::StepFrequency { actuator: a }));
                }
            }
        }
        for (j, l) in loops.iter().enumerate() {
            let a = l.actuator;
            if limits[a] != Limit::Amplitude {
                continue;
            }
            let side = u[a].signum();
            let (last_side, last_k, count) = self.chatter[j];
            if side == last_side {
                self.chatter[j].1 = step;
                continue;
            }
            let n = if last_side != 0.0 && step.saturating_sub(last_k) <= CHATTER_STEPS {
                count.saturating_add(1)
            } else {
                0
            };
            self.chatter[j] = (side, step, n);
            if n >= CHATTER_COUNT {
                return Some((
                    j,
                    Sign::Chatter {
                        actuator: a,
                        limit: act.max[a],
                    },
                ));
            }
        }
        None
    }

    /// After the RK4 stages: each loop actuator's lowest and highest stage value (`lo`, `hi`),
    /// the step's input `u` and the last step's `prev`.
    #[allow(clippy::too_many_arguments)]
    pub fn after_stages(
        &mut self,
        loops: &[Loop],
        act: &Actuators<NU>,
        lo: &[f64; NU],
        hi: &[f64; NU],
        u: &SVector<f64, NU>,
        prev: Option<&SVector<f64, NU>>,
    ) -> Option<(usize, Sign)> {
        for (j, l) in loops.iter().enumerate() {
            let a = l.actuator;
            let range = 2.0 * act.max[a];
            if !range.is_finite() {
                continue;
            }
            let spread = hi[a] - lo[a];
            let fraction = spread / range;
            if spread > SPREAD_FRACTION * range {
                self.spread_run[j] = self.spread_run[j].saturating_add(1);
                if self.spread_run[j] >= SPREAD_STEPS {
                    return Some((
                        j,
                        Sign::Spread {
                            actuator: a,
                            fraction,
                        },
                    ));
                }
            } else {
                self.spread_run[j] = 0;
            }
            let moved = prev.map_or(f64::INFINITY, |p| (u[a] - p[a]).abs());
            if spread > STUCK_FRACTION * range && spread > STUCK_RATIO * moved {
                self.stuck_run[j] = self.stuck_run[j].saturating_add(1);
                if self.stuck_run[j] >= STUCK_STEPS {
                    return Some((
                        j,
                        Sign::Stuck {
                            actuator: a,
                            fraction,
                        },
                    ));
                }
            } else {
                self.stuck_run[j] = 0;
            }
        }
        None
    }
}

/// The first value of `v` that is non-finite or beyond [`RUNAWAY`], if any (one sum of
/// magnitudes first: finite and small in a healthy run; the search only after).
#[inline]
pub fn runaway(v: &[f64]) -> Option<usize> {
    let size: f64 = v.iter().map(|x| x.abs()).sum();
    if size.is_finite() && size <= RUNAWAY {
        return None;
    }
    v.iter().position(|x| !x.is_finite() || x.abs() > RUNAWAY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::profile::Reference;

    fn one_loop() -> (Vec<Loop>, Actuators<1>) {
        let l = Loop {
            output: 0,
            actuator: 0,
            gain: 1.0,
            sign: None,
            integral_gain: 0.0,
            rate_gain: 0.0,
            reference: Reference::constant(0.0),
        };
        let act = Actuators {
            max: [1.0],
            rate_max: [0.0],
            dead_zone: [0.0],
        };
        (vec![l], act)
    }

    #[test]
    fn an_actuator_flipping_between_its_limits_every_step_is_called_chatter() {
        let (loops, act) = one_loop();
        let mut w = DivergenceWatch::<1>::default();
        let mut seen = None;
        for k in 0..20u64 {
            let u = SVector::from([if k % 2 == 0 { 1.0 } else { -1.0 }]);
            // No previous input: the step-frequency watch is left out of this test.
            if let Some(s) = w.before_step(&loops, &act, k, &u, None, &[Limit::Amplitude]) {
                seen = Some((k, s));
                break;
            }
        }
        let (k, s) = seen.expect("chatter is reported");
        assert_eq!(
            k, CHATTER_COUNT,
            "after CHATTER_COUNT flips following the first side"
        );
        assert_eq!(
            s.1.named(&["delta_s"]).to_string(),
            "delta_s chatters between its limits +-1"
        );
    }

    #[test]
    fn a_quiet_actuator_raises_nothing_and_a_runaway_is_found_where_it_is() {
        let (loops, act) = one_loop();
        let mut w = DivergenceWatch::<1>::default();
        let u = SVector::from([0.1]);
        for k in 0..500u64 {
            assert_eq!(
                w.before_step(&loops, &act, k, &u, Some(&u), &[Limit::Free]),
                None
            );
            assert_eq!(
                w.after_stages(&loops, &act, &[0.1], &[0.1001], &u, Some(&u)),
                None
            );
        }
        assert_eq!(runaway(&[1.0, -2.0, 3.0]), None);
        assert_eq!(runaway(&[1.0, f64::NAN, 3.0]), Some(1));
        assert_eq!(runaway(&[1.0, 2.0, -2e9]), Some(2));
    }

    #[test]
    fn stage_values_spreading_over_the_range_step_after_step_are_a_limit_cycle() {
        let (loops, act) = one_loop();
        let mut w = DivergenceWatch::<1>::default();
        let u = SVector::from([0.0]);
        let mut at = None;
        for k in 0..100u64 {
            // Moving a lot from step to step: not stuck, only spreading.
            let prev = SVector::from([if k % 2 == 0 { 0.5 } else { -0.5 }]);
            if let Some(s) = w.after_stages(&loops, &act, &[-0.3], &[0.3], &u, Some(&prev)) {
                at = Some((k, s));
                break;
            }
        }
        let (k, s) = at.expect("a numerical limit cycle is reported");
        assert_eq!(k + 1, SPREAD_STEPS);
        assert_eq!(
            s,
            (
                0,
                Sign::Spread {
                    actuator: 0,
                    fraction: 0.3
                }
            )
        );
    }
}
