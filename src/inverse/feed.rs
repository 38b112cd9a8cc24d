//! The inverse run's inputs as the run makes them, for replays running beside it on other
//! threads: a case's whole process then takes about the inverse run's time, not the run's time
//! and then a replay's. A replay reads them through [`FedSignal`], which gives exactly what the
//! finished run's zero-order-hold table gives (the same rows, looked up the same way), and
//! waits where the run has not got that far yet.

use crate::simulation::InputSignal;
use crate::simulation::signal::zoh_index;
use nalgebra::SVector;
use std::cell::RefCell;
use std::sync::{Condvar, Mutex, MutexGuard};

/// The run publishes its rows every this many internal steps (one lock per batch).
pub const BATCH: usize = 16;
/// A replay that caught up with the run is woken again this many batches later (or at the
/// end): a replay is faster than the run it follows, and each wake costs a context switch.
const WAKE_EVERY: usize = 8;

/// Which rows a replay holds its inputs over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hold {
    /// Every internal step's applied input.
    Step,
    /// The output rows' inputs, each held over its output interval.
    Interval,
}

/// Times and values of a zero-order-hold table, as far as published.
#[derive(Clone, Debug, Default)]
struct Table<const NU: usize> {
    times: Vec<f64>,
    values: Vec<SVector<f64, NU>>,
}

impl<const NU: usize> Table<NU> {
    fn extend_from(&mut self, other: &Table<NU>) {
        self.times
            .extend_from_slice(&other.times[self.times.len()..]);
        self.values
            .extend_from_slice(&other.values[self.values.len()..]);
    }
}

struct State<const NX: usize, const NU: usize> {
    x0: Option<SVector<f64, NX>>,
    steps: Table<NU>,
    intervals: Table<NU>,
    /// The run has ended: `Some(true)` complete, `Some(false)` failed (or never started).
    ended: Option<bool>,
    /// Replays waiting for rows, and batches published since they were last woken.
    waiting: usize,
    batches: usize,
}

/// What an inverse run has made so far, shared between the run and its replays.
pub struct Feed<const NX: usize, const NU: usize> {
    state: Mutex<State<NX, NU>>,
    more: Condvar,
}

impl<const NX: usize, const NU: usize> Default for Feed<NX, NU> {
    fn default() -> Self {
        Feed {
            state: Mutex::new(State {
                x0: None,
                steps: Table::default(),
                intervals: Table::default(),
                ended: None,
                waiting: 0,
                batches: 0,
            }),
            more: Condvar::new(),
        }
    }
}

impl<const NX: usize, const NU: usize> Feed<NX, NU> {
    fn lock(&self) -> MutexGuard<'_, State<NX, NU>> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The run's initial state (before its first step).
    pub fn start(&self, x0: SVector<f64, NX>) {
        self.lock().x0 = Some(x0);
        self.more.notify_all();
    }

    /// Rows made since the last call: internal steps `(time, applied input)` and output rows.
    pub fn publish(
        &self,
        steps: (&[f64], &[SVector<f64, NU>]),
        rows: impl Iterator<Item = (f64, SVector<f64, NU>)>,
    ) {
        let mut s = self.lock();
        s.steps.times.extend_from_slice(steps.0);
        s.steps.values.extend_from_slice(steps.1);
        for (t, u) in rows {
            s.intervals.times.push(t);
            s.intervals.values.push(u);
        }
        s.batches += 1;
        let wake = s.waiting > 0 && s.batches >= WAKE_EVERY;
        if wake {
            s.batches = 0;
        }
        drop(s);
        if wake {
            self.more.notify_all();
        }
    }

    /// The run ended, `complete` or not (only the first call counts): replays waiting for
    /// more are woken and take what there is.
    pub fn end(&self, complete: bool) {
        let mut s = self.lock();
        if s.ended.is_none() {
            s.ended = Some(complete);
        }
        drop(s);
        self.more.notify_all();
    }

    /// Whether the run ended complete.
    #[cfg(test)]
    fn complete(&self) -> bool {
        self.lock().ended == Some(true)
    }

    /// The run's initial state, once it has one; `None` if it ended without.
    pub fn x0(&self) -> Option<SVector<f64, NX>> {
        let mut s = self.lock();
        loop {
            if let Some(x0) = s.x0 {
                return Some(x0);
            }
            if s.ended.is_some() {
                return None;
            }
            s = self.more.wait(s).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// Copy into `local` the rows of `hold` it lacks, waiting for more where it has them all
    /// and the run goes on; returns how the run ended, if it has.
    fn catch_up(&self, hold: Hold, local: &mut Table<NU>) -> Option<bool> {
        let mut s = self.lock();
        loop {
            let rows = match hold {
                Hold::Step => &s.steps,
                Hold::Interval => &s.intervals,
            };
            if rows.times.len() > local.times.len() || s.ended.is_some() {
                local.extend_from(rows);
                return s.ended;
            }
            s.waiting += 1;
            s = self.more.wait(s).unwrap_or_else(|e| e.into_inner());
            s.waiting -= 1;
        }
    }
}

/// The inputs of a [`Feed`] as a replay's input signal.
pub struct FedSignal<'a, const NX: usize, const NU: usize> {
    feed: &'a Feed<NX, NU>,
    hold: Hold,
    local: RefCell<(Table<NU>, Option<bool>)>,
}

impl<'a, const NX: usize, const NU: usize> FedSignal<'a, NX, NU> {
    pub fn new(feed: &'a Feed<NX, NU>, hold: Hold) -> Self {
        FedSignal {
            feed,
            hold,
            local: RefCell::new((Table::default(), None)),
        }
    }
}

impl<const NX: usize, const NU: usize> InputSignal<NU> for FedSignal<'_, NX, NU> {
    fn at(&self, t: f64) -> SVector<f64, NU> {
        let mut local = self.local.borrow_mut();
        loop {
            let (rows, ended) = &mut *local;
            // A run that failed: its replays are discarded, so they stop at once (a non-finite
            // input is refused at the next step) instead of running on to the stop time.
            if *ended == Some(false) {
                return SVector::from_element(f64::NAN);
            }
            let idx = zoh_index(&rows.times, t);
            // A row after `t` is known (so no row still to come changes the answer), or none
            // will come: the whole table's answer.
            if idx < rows.times.len() || *ended == Some(true) {
                // (A complete run has at least its last row; NaN if not, as for a failure.)
                return rows
                    .values
                    .get(idx.saturating_sub(1))
                    .copied()
                    .unwrap_or_else(|| SVector::from_element(f64::NAN));
            }
            *ended = self.feed.catch_up(self.hold, rows);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::ZohTable;
    use nalgebra::Vector2;

    #[test]
    fn a_fed_signal_answers_as_the_whole_table_while_the_rows_arrive() {
        // Rows every 0.1 s (a time as a grid makes it, one ulp off at places), published in
        // uneven batches from another thread; queries between rows, at them, before the first
        // and after the last.
        let times: Vec<f64> = (0..200).map(|k| 0.5 + k as f64 * 0.1).collect();
        let values: Vec<Vector2<f64>> = (0..200)
            .map(|k| Vector2::new(k as f64, -(k as f64).sqrt()))
            .collect();
        let table = ZohTable::new(times.clone(), values.clone()).unwrap();
        let queries: Vec<f64> = (0..=2200).map(|k| k as f64 * 0.01).collect();
        for hold in [Hold::Step, Hold::Interval] {
            let feed = Feed::<1, 2>::default();
            let fed: Vec<Vector2<f64>> = std::thread::scope(|sc| {
                sc.spawn(|| {
                    feed.start(nalgebra::Vector1::new(1.0));
                    let mut k = 0;
                    for n in [1usize, 7, 16, 30, 3, 50, 93].iter().cycle() {
                        let end = (k + n).min(times.len());
                        let rows = (k..end).map(|i| (times[i], values[i]));
                        feed.publish((&times[k..end], &values[k..end]), rows);
                        k = end;
                        if k == times.len() {
                            break;
                        }
                        std::thread::sleep(std::time::Duration::from_micros(200));
                    }
                    feed.end(true);
                });
                assert_eq!(feed.x0(), Some(nalgebra::Vector1::new(1.0)));
                let signal = FedSignal::new(&feed, hold);
                queries.iter().map(|&t| signal.at(t)).collect()
            });
            let whole: Vec<Vector2<f64>> = queries.iter().map(|&t| table.at(t)).collect();
            assert_eq!(fed, whole, "{hold:?}");
            assert!(feed.complete());
        }
    }

    #[test]
    fn a_run_that_ends_early_leaves_no_replay_waiting() {
        // No first step: no initial state to replay from.
        let feed = Feed::<1, 1>::default();
        std::thread::scope(|sc| {
            let waiting = sc.spawn(|| feed.x0());
            std::thread::sleep(std::time::Duration::from_millis(5));
            feed.end(false);
            assert_eq!(waiting.join().unwrap(), None);
        });
        assert!(!feed.complete());
        // Some rows, then the run fails: a replay waiting past them gets NaN, as does any query
        // past them after (the replay stops at its next step and is discarded).
        let feed = Feed::<1, 1>::default();
        let one = nalgebra::Vector1::new(3.0);
        feed.start(nalgebra::Vector1::new(0.0));
        feed.publish((&[0.0, 0.1], &[one, one * 2.0]), std::iter::empty());
        let signal = FedSignal::new(&feed, Hold::Step);
        assert_eq!(signal.at(0.05), one);
        std::thread::scope(|sc| {
            let late = sc.spawn(|| FedSignal::new(&feed, Hold::Step).at(5.0));
            std::thread::sleep(std::time::Duration::from_millis(5));
            feed.end(false);
            assert!(late.join().unwrap()[0].is_nan());
        });
        // What it knew it still answers; past that, NaN.
        assert_eq!(signal.at(0.05), one);
        assert!(signal.at(0.3)[0].is_nan());
        assert!(FedSignal::new(&feed, Hold::Interval).at(1.0)[0].is_nan());
    }
}
