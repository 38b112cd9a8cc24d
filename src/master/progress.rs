//! A one-line progress bar on stderr for long runs (only when stderr is a terminal).

/// Progress over simulated time.
pub struct Progress {
    on: bool,
    start: f64,
    span: f64,
    shown: i64,
}

impl Progress {
    /// A bar for `start .. stop`, drawn only if `on`.
    pub fn new(on: bool, start: f64, stop: f64) -> Self {
        Progress {
            on,
            start,
            span: (stop - start).max(f64::MIN_POSITIVE),
            shown: -1,
        }
    }

    /// Simulated time has reached `t`.
    pub fn at(&mut self, t: f64) {
        if !self.on {
            return;
        }
        let pct = (((t - self.start) / self.span) * 100.0).clamp(0.0, 100.0) as i64;
        if pct != self.shown {
            self.shown = pct;
            eprint!(
                "\r{:>3}% [{:<40}] t = {t:.2} s",
                pct,
                "#".repeat((pct as usize * 40) / 100)
            );
        }
    }

    /// End the line.
    pub fn done(&self) {
        if self.on && self.shown >= 0 {
            eprintln!();
        }
    }
}
