//! Loops without authority: an actuator that moves its loop's output far less than the gain
//! assumes. The gain was chosen for the control effectiveness at the trim (the loop's closed-loop
//! rate is (|c| K)^(1/r), c the effectiveness and r the relative degree); a loop whose rate is
//! slower than the run itself cannot follow anything from the start, and a loop whose actuator
//! loses its effect along the run (a plant that saturates its input inside, a fin stalled) leaves
//! its error unchecked while the command runs away. Both are found from the model's own
//! linearisation, so they hold for the built-in vehicles and Model Exchange plants alike.

use super::loops::{Loop, effectiveness};
use super::run::InverseRun;
use super::trim::Trim;
use crate::model::jacobian::linearise;
use crate::model::{GenericModel, Limit};

/// Below this fraction of the trim's effectiveness (same relative degree), a loop has lost its
/// authority: its closed-loop rate is a hundredth (relative degree 1) or a tenth (degree 2) of
/// the one the gain was chosen for.
pub const LOST: f64 = 1e-2;

/// One sample the check looked at: its time, each loop's (effectiveness, relative degree), and
/// the actuators' limits there.
type Looked<'a, const NU: usize> = (f64, Vec<(f64, usize)>, &'a [Limit; NU]);

/// How many samples of the run the check looks at (evenly spread).
const SAMPLES: usize = 50;

/// A loop without authority, at the start or over part of the run.
#[derive(Clone, Debug, PartialEq)]
pub enum NoAuthority {
    /// At the trim the loop responds slower than the run lasts: its time constant
    /// 1 / (|c| K)^(1/r), in s, is longer than the run's `duration` (s).
    Slow {
        loop_index: usize,
        time_constant: f64,
        duration: f64,
    },
    /// From `from` to `to` (s) (samples of the run where the actuator is off its limits) the
    /// actuator's effect on the output was at most `ratio` of the trim's (0: none; also where
    /// it reaches the output only through more integrations than at the trim).
    Lost {
        loop_index: usize,
        from: f64,
        to: f64,
        ratio: f64,
    },
}

/// The loops that respond slower than a run of `duration` seconds at the trim.
pub fn at_start<const NX: usize, const NU: usize>(
    trim: &Trim<NX, NU>,
    loops: &[Loop],
    duration: f64,
) -> Vec<NoAuthority> {
    let mut out = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let Some(&(c, r)) = trim.effectiveness.get(k) else {
            continue;
        };
        if r == 0 {
            continue; // no effect at all: the trim refuses such a loop unless its sign is given
        }
        let rate = (c.abs() * l.gain).powf(1.0 / r as f64);
        let time_constant = 1.0 / rate;
        if time_constant > duration {
            out.push(NoAuthority::Slow {
                loop_index: k,
                time_constant,
                duration,
            });
        }
    }
    out
}

/// The stretches of the run where a loop's actuator, off its limits, has lost its effect on the
/// output (see [`LOST`]); one entry per stretch. A linearisation that fails is skipped.
pub fn along_run<M: GenericModel<NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    loops: &[Loop],
    run: &InverseRun<NX, NU>,
) -> Vec<NoAuthority> {
    let n = run.samples.len();
    if n == 0 {
        return Vec::new();
    }
    let every = n.div_ceil(SAMPLES).max(1);
    let picked: Vec<usize> = (0..n).step_by(every).chain([n - 1]).collect();
    // (time, effectiveness and degree of each loop, limits) at each sample.
    let at: Vec<Looked<'_, NU>> = picked
        .iter()
        .filter_map(|&i| {
            let s = &run.samples[i];
            let (a, b) = linearise(model, &s.x, &s.u).ok()?;
            let e = loops
                .iter()
                .map(|l| effectiveness(&a, &b, l.output, l.actuator))
                .collect();
            Some((s.t, e, &s.limits))
        })
        .collect();
    let mut out = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let Some(&(c0, r0)) = run.trim.effectiveness.get(k) else {
            continue;
        };
        if r0 == 0 || c0 == 0.0 {
            continue;
        }
        let mut open: Option<(f64, f64, f64)> = None;
        for (t, e, limits) in &at {
            let lost = match (limits[l.actuator], e[k]) {
                (Limit::Free, (_, r)) if r == 0 || r > r0 => Some(0.0),
                (Limit::Free, (c, r)) if r == r0 && c.abs() < LOST * c0.abs() => {
                    Some(c.abs() / c0.abs())
                }
                _ => None,
            };
            match (lost, open.as_mut()) {
                (Some(ratio), Some(o)) => {
                    o.1 = *t;
                    o.2 = o.2.max(ratio);
                }
                (Some(ratio), None) => open = Some((*t, *t, ratio)),
                (None, Some(_)) => {
                    let (from, to, ratio) = open.take().unwrap();
                    out.push(NoAuthority::Lost {
                        loop_index: k,
                        from,
                        to,
                        ratio,
                    });
                }
                (None, None) => {}
            }
        }
        if let Some((from, to, ratio)) = open {
            out.push(NoAuthority::Lost {
                loop_index: k,
                from,
                to,
                ratio,
            });
        }
    }
    out
}
