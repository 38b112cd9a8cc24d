//! Limit-to-limit swings: an actuator that leaves one amplitude limit and reaches the opposite
//! one faster than its loop could move it smoothly. A loop of natural frequency w moves an
//! actuator across its range in about half a period, pi / w; a swing quicker than that is the
//! high-gain loop snapping after a saturation, not a manoeuvre a designer would fly (no stern
//! plane moves like that). The run goes on; the swing is a warning with a remedy.

use serde::Serialize;

/// One swing of one loop's actuator.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Swing {
    /// Index of the loop.
    pub loop_index: usize,
    /// Index of the actuator.
    pub actuator: usize,
    /// The limit left (+1 upper, -1 lower) and when the actuator was last there \[s\].
    pub from: i8,
    pub left_at: f64,
    /// When it reached the opposite limit \[s\].
    pub reached_at: f64,
    /// The window it counts within: pi / natural frequency \[s\].
    pub window: f64,
}

/// The swing window of a loop: pi / w with w = (|c| K)^(1/order), c and order its control
/// effectiveness at the trim (order 1: a velocity, 2: an angle or a position's rate).
pub fn window(effectiveness: f64, order: usize, gain: f64) -> f64 {
    let w = (effectiveness.abs() * gain).powf(1.0 / order.max(1) as f64);
    if w.is_finite() && w > 0.0 {
        std::f64::consts::PI / w
    } else {
        0.0
    }
}

/// Watches one loop's actuator, step by step.
#[derive(Clone, Debug, PartialEq)]
pub struct SwingWatch {
    loop_index: usize,
    actuator: usize,
    limit: f64,
    window: f64,
    /// The last limit the actuator sat at and the last time it was there.
    last: Option<(i8, f64)>,
}

impl SwingWatch {
    /// A watch for loop `loop_index` driving `actuator` with amplitude limit `limit`.
    pub fn new(loop_index: usize, actuator: usize, limit: f64, window: f64) -> Self {
        SwingWatch {
            loop_index,
            actuator,
            limit,
            window,
            last: None,
        }
    }

    /// The applied value `u` at time `t`; a swing when it has just reached the limit opposite
    /// to the one it left within the window.
    pub fn observe(&mut self, t: f64, u: f64) -> Option<Swing> {
        if !(self.limit.is_finite() && self.window > 0.0) {
            return None;
        }
        let at = self.limit * (1.0 - 1e-9);
        let side: i8 = if u >= at {
            1
        } else if u <= -at {
            -1
        } else {
            return None;
        };
        let swing = match self.last {
            Some((s, when)) if s == -side && t - when <= self.window => Some(Swing {
                loop_index: self.loop_index,
                actuator: self.actuator,
                from: s,
                left_at: when,
                reached_at: t,
                window: self.window,
            }),
            _ => None,
        };
        self.last = Some((side, t));
        swing
    }
}

/// The advice printed with a swing.
pub const REMEDY: &str = "an output-rate term damps the loop (loopK_rate_gain; `invsim analyse` \
     suggests one), an actuator rate limit (<actuator>_rate_max) bounds the move, a smaller gain \
     slows it";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quick_move_between_opposite_limits_is_a_swing() {
        let mut w = SwingWatch::new(2, 1, 0.35, 0.5);
        let mut swings = Vec::new();
        // At -limit until 1.0 s, +limit at 1.3 s (a swing), back at -limit at 2.5 s (too slow).
        for (t, u) in [
            (0.9, -0.35),
            (1.0, -0.35),
            (1.1, 0.0),
            (1.3, 0.35),
            (1.4, 0.35),
            (2.5, -0.35),
        ] {
            swings.extend(w.observe(t, u));
        }
        assert_eq!(swings.len(), 1, "{swings:?}");
        assert_eq!(
            (swings[0].from, swings[0].left_at, swings[0].reached_at),
            (-1, 1.0, 1.3)
        );
    }

    #[test]
    fn staying_at_one_limit_or_unlimited_is_not() {
        let mut w = SwingWatch::new(0, 0, 0.35, 0.5);
        for k in 0..100 {
            assert!(w.observe(k as f64 * 0.01, 0.35 * (k % 2) as f64).is_none());
        }
        let mut free = SwingWatch::new(0, 0, f64::INFINITY, 0.5);
        assert!(free.observe(0.0, 1e9).is_none());
    }

    #[test]
    fn the_window_is_half_a_period() {
        // |c| K = 4: w = 2 rad/s (order 2), pi/2 s.
        assert!((window(-0.04, 2, 100.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((window(0.5, 1, 2.0) - std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(window(0.0, 2, 100.0), 0.0);
    }
}
