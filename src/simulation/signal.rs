//! Input signals for forward runs: a zero-order-hold table (each value holds from its row's time
//! until the next row), with defaults for inputs the table does not give.

use crate::error::SimError;
use nalgebra::SVector;

/// A source of actuator commands over time.
pub trait InputSignal<const NU: usize> {
    /// The command at time `t`.
    fn at(&self, t: f64) -> SVector<f64, NU>;
}

/// Relative tolerance when deciding whether a grid time has reached a table time (grid times are
/// t0 + k h and may sit one ulp below a row time such as 0.3).
const TIME_TOL: f64 = 1e-9;

/// A zero-order-hold table. Before its first row the first row's values hold.
#[derive(Clone, Debug, PartialEq)]
pub struct ZohTable<const NU: usize> {
    times: Vec<f64>,
    values: Vec<SVector<f64, NU>>,
}

impl<const NU: usize> ZohTable<NU> {
    /// From strictly increasing finite times and one command per time.
    pub fn new(times: Vec<f64>, values: Vec<SVector<f64, NU>>) -> Result<Self, SimError> {
        check_rows(&times, values.len())?;
        Ok(ZohTable { times, values })
    }
    /// A constant command.
    pub fn constant(value: SVector<f64, NU>) -> Self {
        ZohTable {
            times: vec![0.0],
            values: vec![value],
        }
    }
    /// First and last time of the table.
    pub fn span(&self) -> (f64, f64) {
        (self.times[0], self.times[self.times.len() - 1])
    }
}

/// What [`ZohTable::new`] asks of a table's rows: at least one, one command per time, and
/// strictly increasing finite times.
pub fn check_rows(times: &[f64], n_values: usize) -> Result<(), SimError> {
    if times.is_empty() || times.len() != n_values {
        return Err(SimError::Config(format!(
            "an input table needs at least one row and one command per time (got {} times, {} commands)",
            times.len(),
            n_values
        )));
    }
    if let Some(w) = times
        .windows(2)
        .find(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(SimError::Config(format!(
            "input table times must increase strictly, got {} after {}",
            w[1], w[0]
        )));
    }
    if let Some(t) = times.iter().find(|t| !t.is_finite()) {
        return Err(SimError::Config(format!(
            "input table time {t} is not finite"
        )));
    }
    Ok(())
}

/// The number of rows of `times` at or before `t` (a grid time one ulp short of a row time
/// counts as at it): the row a zero-order hold gives at `t` is the one before that index.
pub fn zoh_index(times: &[f64], t: f64) -> usize {
    let tt = t + TIME_TOL * t.abs().max(1.0);
    times.partition_point(|&ti| ti <= tt)
}

impl<const NU: usize> InputSignal<NU> for ZohTable<NU> {
    fn at(&self, t: f64) -> SVector<f64, NU> {
        self.values[zoh_index(&self.times, t).saturating_sub(1)]
    }
}
