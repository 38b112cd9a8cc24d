//! Manoeuvre (reference) profiles (docs/method.md): constants, ramps, steps, the velocity-type
//! bell, the position-type smooth step and tabulated signals. A reference is a sum of
//! terms ("5 m/s, then a ramp from t = 20 s" is a constant plus a ramp).

use serde::{Deserialize, Serialize};

/// One term of a reference profile. Times in s, values in the output's SI unit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Term {
    /// `value` at all times.
    Constant { value: f64 },
    /// 0 before `start`, then `rate` (t - start).
    Ramp { start: f64, rate: f64 },
    /// 0 before `start`, then `size`.
    Step { start: f64, size: f64 },
    /// Velocity-type bell from `start` lasting `duration`, peaking at `peak` at its
    /// middle: (h/Tm)(30 s^4 - 60 s^3 + 30 s^2), s = (t - start)/Tm, with 1.875 h/Tm = peak.
    Bell {
        start: f64,
        peak: f64,
        duration: f64,
    },
    /// Position-type smooth step: size (6 s^5 - 15 s^4 + 10 s^3) over `duration`
    /// from `start`, then `size`.
    SmoothStep {
        start: f64,
        size: f64,
        duration: f64,
    },
    /// Linear interpolation in a table, holding the end values outside it.
    Table { times: Vec<f64>, values: Vec<f64> },
}

impl Term {
    /// The term's value at time `t`.
    #[inline]
    pub fn value(&self, t: f64) -> f64 {
        match *self {
            Term::Constant { value } => value,
            Term::Ramp { start, rate } => {
                if t > start {
                    rate * (t - start)
                } else {
                    0.0
                }
            }
            Term::Step { start, size } => {
                if t >= start {
                    size
                } else {
                    0.0
                }
            }
            Term::Bell {
                start,
                peak,
                duration,
            } => {
                let s = (t - start) / duration;
                if (0.0..=1.0).contains(&s) {
                    // h/Tm = peak / 1.875
                    peak / 1.875 * (30.0 * s.powi(4) - 60.0 * s.powi(3) + 30.0 * s * s)
                } else {
                    0.0
                }
            }
            Term::SmoothStep {
                start,
                size,
                duration,
            } => {
                let s = ((t - start) / duration).clamp(0.0, 1.0);
                size * (6.0 * s.powi(5) - 15.0 * s.powi(4) + 10.0 * s.powi(3))
            }
            Term::Table {
                ref times,
                ref values,
            } => table_value(times, values, t),
        }
    }

    /// The term's time derivative at `t` (0 at a step; the one-sided slope in a table).
    pub fn derivative(&self, t: f64) -> f64 {
        match *self {
            Term::Constant { .. } | Term::Step { .. } => 0.0,
            Term::Ramp { start, rate } => {
                if t >= start {
                    rate
                } else {
                    0.0
                }
            }
            Term::Bell {
                start,
                peak,
                duration,
            } => {
                let s = (t - start) / duration;
                if (0.0..=1.0).contains(&s) {
                    peak / 1.875 * (120.0 * s.powi(3) - 180.0 * s * s + 60.0 * s) / duration
                } else {
                    0.0
                }
            }
            Term::SmoothStep {
                start,
                size,
                duration,
            } => {
                let s = (t - start) / duration;
                if (0.0..=1.0).contains(&s) {
                    size * (30.0 * s.powi(4) - 60.0 * s.powi(3) + 30.0 * s * s) / duration
                } else {
                    0.0
                }
            }
            Term::Table {
                ref times,
                ref values,
            } => {
                let i = times.partition_point(|&ti| ti <= t);
                if i == 0 || i >= times.len() {
                    0.0
                } else {
                    (values[i] - values[i - 1]) / (times[i] - times[i - 1])
                }
            }
        }
    }

    /// Check the term's numbers; returns what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        let fin = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} = {v}: expected a finite number"))
            }
        };
        match self {
            Term::Constant { value } => fin("value", *value),
            Term::Ramp { start, rate } => fin("start", *start).and(fin("rate", *rate)),
            Term::Step { start, size } => fin("start", *start).and(fin("size", *size)),
            Term::Bell {
                start,
                peak,
                duration,
            } => {
                fin("start", *start)?;
                fin("peak", *peak)?;
                positive("duration", *duration)
            }
            Term::SmoothStep {
                start,
                size,
                duration,
            } => {
                fin("start", *start)?;
                fin("size", *size)?;
                positive("duration", *duration)
            }
            Term::Table { times, values } => {
                if times.is_empty() || times.len() != values.len() {
                    return Err(format!(
                        "a table needs as many values as times, at least one (got {} times, {} values)",
                        times.len(),
                        values.len()
                    ));
                }
                if let Some(v) = times.iter().chain(values).find(|v| !v.is_finite()) {
                    return Err(format!("table entry {v}: expected a finite number"));
                }
                if let Some(w) = times.windows(2).find(|w| w[1] <= w[0]) {
                    return Err(format!(
                        "table times must increase: {} after {}",
                        w[1], w[0]
                    ));
                }
                Ok(())
            }
        }
    }

    /// The numeric fields of this term, by name.
    fn field_mut(&mut self, field: &str) -> Option<&mut f64> {
        match (self, field) {
            (Term::Constant { value }, "value") => Some(value),
            (Term::Ramp { start, .. }, "start")
            | (Term::Step { start, .. }, "start")
            | (Term::Bell { start, .. }, "start")
            | (Term::SmoothStep { start, .. }, "start") => Some(start),
            (Term::Ramp { rate, .. }, "rate") => Some(rate),
            (Term::Step { size, .. }, "size") | (Term::SmoothStep { size, .. }, "size") => {
                Some(size)
            }
            (Term::Bell { peak, .. }, "peak") => Some(peak),
            (Term::Bell { duration, .. }, "duration")
            | (Term::SmoothStep { duration, .. }, "duration") => Some(duration),
            _ => None,
        }
    }
}

/// Linear interpolation in a table (kept out of line so that [`Term::value`]'s other arms inline).
#[inline(never)]
fn table_value(times: &[f64], values: &[f64], t: f64) -> f64 {
    let i = times.partition_point(|&ti| ti <= t);
    if i == 0 {
        values[0]
    } else if i >= times.len() {
        values[values.len() - 1]
    } else {
        let (t0, t1) = (times[i - 1], times[i]);
        let a = (t - t0) / (t1 - t0);
        values[i - 1] + a * (values[i] - values[i - 1])
    }
}

fn positive(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {v}: expected a finite number > 0"))
    }
}

/// Names of the settable profile fields (`--set loop1_peak=60deg`).
pub const PROFILE_FIELDS: [&str; 6] = ["value", "start", "rate", "size", "peak", "duration"];

/// A reference: the sum of its terms.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Reference {
    pub terms: Vec<Term>,
}

impl Reference {
    /// A constant reference.
    pub fn constant(value: f64) -> Self {
        Reference {
            terms: vec![Term::Constant { value }],
        }
    }
    /// The reference at time `t`.
    #[inline]
    pub fn value(&self, t: f64) -> f64 {
        // -0.0: the additive identity (x + -0.0 = x for every x, +0.0 included).
        let mut v = -0.0;
        for term in &self.terms {
            v += term.value(t);
        }
        v
    }
    /// The reference's time derivative at `t`.
    pub fn derivative(&self, t: f64) -> f64 {
        self.terms.iter().map(|term| term.derivative(t)).sum()
    }
    /// Check every term.
    pub fn validate(&self) -> Result<(), String> {
        self.terms.iter().try_for_each(Term::validate)
    }
    /// The fields [`Reference::set`] changes, with their values now: `value` (0 when there is
    /// no constant term) and each other field of the first term that has it, in
    /// [`PROFILE_FIELDS`] order.
    pub fn fields(&self) -> Vec<(&'static str, f64)> {
        let mut copy = self.clone();
        PROFILE_FIELDS
            .iter()
            .filter_map(|f| {
                let v = copy
                    .terms
                    .iter_mut()
                    .find_map(|t| t.field_mut(f).map(|x| *x));
                match (f, v) {
                    (&"value", None) => Some((*f, 0.0)),
                    (_, v) => v.map(|v| (*f, v)),
                }
            })
            .collect()
    }

    /// Set a field on the first term that has it; `value` adds a constant term if there is none.
    pub fn set(&mut self, field: &str, v: f64) -> Result<(), String> {
        if !PROFILE_FIELDS.contains(&field) {
            return Err(format!(
                "unknown profile field '{field}'; expected one of {}",
                PROFILE_FIELDS.join(", ")
            ));
        }
        for term in &mut self.terms {
            if let Some(slot) = term.field_mut(field) {
                *slot = v;
                return Ok(());
            }
        }
        if field == "value" {
            self.terms.insert(0, Term::Constant { value: v });
            return Ok(());
        }
        Err(format!("this reference has no term with a '{field}' field"))
    }
}
