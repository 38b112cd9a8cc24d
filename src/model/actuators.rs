//! Actuator shaping: dead zone, rate limit, amplitude limit, in that order (docs/model.md section 1).
//! Generic over the scalar, so that a saturated actuator carries a zero derivative.

use crate::scalar::{Scalar, clamp};
use nalgebra::SVector;

/// Which limit is acting on an actuator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    Free,
    /// The command lies inside the dead zone: the applied value is 0.
    DeadZone,
    /// The applied value moved by the full rate limit over the step.
    Rate,
    /// The applied value sits at its amplitude limit.
    Amplitude,
}

impl Limit {
    /// At an amplitude or rate limit (what "time at limit" counts; a dead zone is not).
    #[inline]
    pub fn at_limit(self) -> bool {
        matches!(self, Limit::Amplitude | Limit::Rate)
    }
}

/// Limits of `N` actuators. A rate limit of 0 means none; an amplitude limit of infinity means none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuators<const N: usize> {
    /// Symmetric amplitude limit |a| <= max, in the input's unit.
    pub max: [f64; N],
    /// Rate limit |da/dt| <= rate_max (unit per second); 0 = off.
    pub rate_max: [f64; N],
    /// Dead-zone half-width on the command; 0 = off.
    pub dead_zone: [f64; N],
}

impl<const N: usize> Actuators<N> {
    /// No limits at all.
    pub fn unlimited() -> Self {
        Actuators {
            max: [f64::INFINITY; N],
            rate_max: [0.0; N],
            dead_zone: [0.0; N],
        }
    }

    /// The applied input for command `cmd`, given the applied input `start` at the start of the
    /// internal step of length `h` (None on the first step: no rate limit can act), and which limit
    /// acts on each actuator.
    pub fn shape<T: Scalar>(
        &self,
        cmd: &SVector<T, N>,
        start: Option<&SVector<T, N>>,
        h: f64,
    ) -> (SVector<T, N>, [Limit; N]) {
        let mut out = *cmd;
        let mut limits = [Limit::Free; N];
        for i in 0..N {
            (out[i], limits[i]) = self.shape_one(i, cmd[i], start.map(|s| s[i]), h);
        }
        (out, limits)
    }

    /// [`Actuators::shape`] for actuator `i` alone.
    #[inline]
    pub fn shape_one<T: Scalar>(&self, i: usize, cmd: T, start: Option<T>, h: f64) -> (T, Limit) {
        let mut a = cmd;
        let mut limit = Limit::Free;
        let d = self.dead_zone[i];
        if d > 0.0 {
            let c = a.val();
            if c.abs() <= d {
                a = T::cst(0.0);
                limit = Limit::DeadZone;
            } else {
                a -= d * c.signum();
            }
        }
        if let Some(s) = start {
            let rate = self.rate_max[i];
            if rate > 0.0 {
                let s0 = s.val();
                let step = rate * h;
                let lo = s0 - step;
                let hi = s0 + step;
                if a.val() > hi {
                    a = s + step;
                    limit = Limit::Rate;
                } else if a.val() < lo {
                    a = s - step;
                    limit = Limit::Rate;
                }
            }
        }
        let m = self.max[i];
        if a.val().abs() >= m {
            a = clamp(a, -m, m);
            limit = Limit::Amplitude;
        }
        (a, limit)
    }
}
