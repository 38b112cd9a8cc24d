//! The internal time grid t0 + k h that every run steps on: the CLI's runs and the FMUs'
//! communication steps alike, so both take bit-identical steps. A communication step from any
//! time to any later time is cut into substeps that end on grid points wherever they can; times
//! within a round-off tolerance of a grid point are that grid point, so no substep is ever zero
//! long or made of round-off (a master's accumulated time, 0.1 - 1e-13, is the grid point 0.1).

/// The most internal steps one run, or one communication step, may take. A run keeps every
/// internal step's input (56 bytes a step), so this also caps its memory near 1 GB.
pub const MAX_STEPS: f64 = 2e7;

/// Times within this fraction of a step of a grid point are that grid point.
pub const SNAP: f64 = 1e-9;

/// The last grid index: beyond 2^52 steps from t0, f64 no longer holds every index exactly
/// (nor, far beyond, a u64). A time past it is off the grid, and a step there one substep.
const MAX_INDEX: u64 = 1 << 52;

/// The grid t0 + k h.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub t0: f64,
    pub h: f64,
}

/// One internal step: start, length, and the grid index it ends on (None: it ends off the grid,
/// at the end of a communication step that is not on it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Substep {
    pub start: f64,
    /// `end - start`.
    pub len: f64,
    /// Where it ends (the grid point itself when it ends on the grid).
    pub end: f64,
    pub end_index: Option<u64>,
}

impl Grid {
    pub fn new(t0: f64, h: f64) -> Self {
        Grid { t0, h }
    }

    /// Grid point k.
    #[inline]
    pub fn point(&self, k: u64) -> f64 {
        self.t0 + k as f64 * self.h
    }

    /// The grid index `x` lies on (within [`SNAP`] of a step), if any.
    pub fn snap(&self, x: f64) -> Option<u64> {
        let k = ((x - self.t0) / self.h).round();
        (k >= 0.0 && k <= MAX_INDEX as f64 && (x - self.point(k as u64)).abs() <= SNAP * self.h)
            .then_some(k as u64)
    }

    /// The time `x` stands for: its grid point if it is on the grid, else itself.
    pub fn snapped(&self, x: f64) -> f64 {
        self.snap(x).map_or(x, |k| self.point(k))
    }

    /// The internal steps from `t` to `end` (`end` > `t`; none if both stand for the same
    /// grid point).
    pub fn substeps(&self, t: f64, end: f64) -> Substeps {
        Substeps {
            grid: *self,
            cur: self.snapped(t),
            cur_index: self.snap(t),
            end: self.snapped(end),
            end_index: self.snap(end),
        }
    }
}

/// Iterator over the internal steps of one interval (see [`Grid::substeps`]).
#[derive(Clone, Debug)]
pub struct Substeps {
    grid: Grid,
    cur: f64,
    cur_index: Option<u64>,
    end: f64,
    end_index: Option<u64>,
}

impl Substeps {
    /// Where the last step ends (the interval's end as the grid sees it).
    pub fn end(&self) -> f64 {
        self.end
    }
}

impl Iterator for Substeps {
    type Item = Substep;

    fn next(&mut self) -> Option<Substep> {
        let g = self.grid;
        let done = match (self.cur_index, self.end_index) {
            (Some(k), Some(m)) => k >= m,
            _ => self.cur >= self.end,
        };
        if done {
            return None;
        }
        let next_k = match self.cur_index {
            // (At most MAX_INDEX: no overflow.)
            Some(k) => k + 1,
            // Off the grid by more than SNAP: the next point is strictly later (past the last
            // index: none, and the step goes to the end in one).
            None => (((self.cur - g.t0) / g.h).floor().max(-1.0) + 1.0).min(MAX_INDEX as f64 + 1.0)
                as u64,
        };
        let on_grid_end = next_k <= MAX_INDEX
            && match self.end_index {
                Some(m) => next_k <= m,
                None => g.point(next_k) < self.end,
            };
        let (te, idx) = if on_grid_end {
            (g.point(next_k), Some(next_k))
        } else {
            (self.end, None)
        };
        let s = Substep {
            start: self.cur,
            len: te - self.cur,
            end: te,
            end_index: idx,
        };
        self.cur = te;
        self.cur_index = idx;
        if idx.is_none() {
            // Ended off the grid: that is the interval's end.
            self.cur_index = None;
        }
        Some(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lens(g: &Grid, t: f64, end: f64) -> Vec<f64> {
        g.substeps(t, end).map(|s| s.len).collect()
    }

    #[test]
    fn a_ragged_step_never_gives_an_empty_or_round_off_substep() {
        let g = Grid::new(0.0, 0.01);
        // fmuCheck's smallest failing case: 0 -> 0.1 - 1e-13 -> 0.1 + 1e-13.
        let a = lens(&g, 0.0, 0.1 - 1e-13);
        assert_eq!(a.len(), 10);
        assert!(a.iter().all(|h| (h - 0.01).abs() < 1e-15));
        assert!(lens(&g, 0.1 - 1e-13, 0.1 + 1e-13).is_empty());
        // Accumulated 0.12 s steps stay on the grid.
        let mut t = 0.0;
        for _ in 0..600 {
            let next = t + 0.12;
            for s in g.substeps(t, next) {
                assert!(s.len > 0.005, "substep {s:?} from {t}");
                assert!(s.end_index.is_some());
            }
            t = next;
        }
    }

    #[test]
    fn off_grid_steps_return_to_the_grid() {
        let g = Grid::new(0.0, 0.01);
        let s: Vec<Substep> = g.substeps(0.0, 0.015).collect();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].end_index, None);
        assert!((s[1].len - 0.005).abs() < 1e-15);
        let s: Vec<Substep> = g.substeps(0.015, 0.03).collect();
        assert_eq!(s.len(), 2);
        assert!((s[0].len - 0.005).abs() < 1e-15);
        assert_eq!(s[0].end_index, Some(2));
        assert_eq!(s[1].end_index, Some(3));
        // Every substep of 0.07 s steps is positive and the pieces add up.
        let mut t = 0.0;
        for _ in 0..100 {
            let total: f64 = g.substeps(t, t + 0.07).map(|s| s.len).sum();
            assert!((total - 0.07).abs() < 1e-12);
            assert!(g.substeps(t, t + 0.07).all(|s| s.len > 0.0));
            t += 0.07;
        }
    }

    #[test]
    fn the_points_are_the_cli_grid() {
        let g = Grid::new(2.0, 0.01);
        let ends: Vec<f64> = g.substeps(2.0, 2.05).map(|s| s.end).collect();
        let want: Vec<f64> = (1..=5).map(|k| 2.0 + k as f64 * 0.01).collect();
        assert_eq!(ends, want);
        assert_eq!(g.substeps(2.0, 2.055).count(), 6);
    }

    #[test]
    fn a_time_beyond_the_grid_s_indices_gives_steps_that_end() {
        // A restored FMU state may put the time anywhere: beyond 2^52 steps grid indices are
        // no longer exact in f64 (and beyond 2^64 do not fit a u64). One substep to the end,
        // or none where the end is the same number; never an overflow or an endless loop.
        let g = Grid::new(0.0, 0.01);
        for t in [
            1.8446744073709552e17,
            1.8446744073709552e17 * 4.0,
            1e300,
            4.5e13,
            4.6e13,
        ] {
            for h in [0.05, 1e3] {
                let steps: Vec<Substep> = g.substeps(t, t + h).take(1_000_001).collect();
                assert!(steps.len() <= 1_000_000, "t = {t}, h = {h}");
                assert!(
                    steps.iter().all(|s| s.len > 0.0),
                    "t = {t}, h = {h}: {steps:?}"
                );
            }
        }
    }
}
