//! When each actuator sits at a limit over a run: the intervals [start, end) from the limits
//! seen at the start of each step, closed at the run's stop time. One log for every inverse run
//! (around a model with derivatives and around a plant that integrates itself).

/// The intervals so far, and since when each actuator has been at its limit.
#[derive(Clone, Debug, PartialEq)]
pub struct AtLimitLog<const NU: usize> {
    intervals: Vec<Vec<(f64, f64)>>,
    since: [Option<f64>; NU],
}

impl<const NU: usize> Default for AtLimitLog<NU> {
    fn default() -> Self {
        AtLimitLog {
            intervals: vec![Vec::new(); NU],
            since: [None; NU],
        }
    }
}

impl<const NU: usize> AtLimitLog<NU> {
    /// At time `t`, which actuators are at a limit (`at[i]`): opens and closes the intervals.
    pub fn observe(&mut self, t: f64, at: [bool; NU]) {
        for (i, at) in at.into_iter().enumerate() {
            match (at, self.since[i]) {
                (true, None) => self.since[i] = Some(t),
                (false, Some(since)) => {
                    self.intervals[i].push((since, t));
                    self.since[i] = None;
                }
                _ => {}
            }
        }
    }

    /// The intervals per actuator, those still open closed at `stop`.
    pub fn finish(mut self, stop: f64) -> Vec<Vec<(f64, f64)>> {
        for (i, since) in self.since.iter().enumerate() {
            if let Some(since) = since {
                self.intervals[i].push((*since, stop));
            }
        }
        self.intervals
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_open_at_the_first_limited_time_and_close_at_the_first_free_one_or_the_stop() {
        let mut log = AtLimitLog::<2>::default();
        log.observe(0.0, [false, true]);
        log.observe(1.0, [true, true]);
        log.observe(2.0, [false, true]);
        log.observe(3.0, [true, false]);
        assert_eq!(
            log.finish(5.0),
            vec![vec![(1.0, 2.0), (3.0, 5.0)], vec![(0.0, 3.0)]]
        );
    }
}
