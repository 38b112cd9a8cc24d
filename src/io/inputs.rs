//! The forward run's input table: a `time` column and any of the model's input columns, turned
//! into a zero-order-hold signal; missing columns take their defaults.

use super::csv::Table;
use crate::error::CsvError;
use crate::simulation::ZohTable;
use nalgebra::SVector;

/// Build a zero-order-hold signal from `table`; `names` are the model's inputs and `defaults`
/// their values when a column is absent.
pub fn input_signal<const NU: usize>(
    table: &Table,
    names: &[&str; NU],
    defaults: &SVector<f64, NU>,
) -> Result<ZohTable<NU>, CsvError> {
    let h = table.header_line;
    let time_col = table
        .names
        .iter()
        .position(|n| n == "time")
        .ok_or_else(|| {
            table.error(
                h,
                1,
                format!("no 'time' column; columns are: {}", table.names.join(", ")),
            )
        })?;
    let mut map = Vec::new();
    for (j, n) in table.names.iter().enumerate() {
        if j == time_col {
            continue;
        }
        let i = names.iter().position(|m| m == n).ok_or_else(|| {
            table.error(
                h,
                j + 1,
                format!(
                    "unknown column '{n}'; expected time and any of: {}",
                    names.join(", ")
                ),
            )
        })?;
        map.push((j, i));
    }
    if table.rows.is_empty() {
        return Err(table.error(h + 1, 1, "no data rows after the header"));
    }
    let mut times = Vec::with_capacity(table.rows.len());
    let mut values = Vec::with_capacity(table.rows.len());
    for (r, row) in table.rows.iter().enumerate() {
        let t = row[time_col];
        if let Some(&prev) = times.last()
            && t <= prev
        {
            return Err(table.error(
                table.lines[r],
                time_col + 1,
                format!("time {t} does not increase (previous row has {prev}): times must increase strictly"),
            ));
        }
        let mut v = *defaults;
        for &(j, i) in &map {
            v[i] = row[j];
        }
        times.push(t);
        values.push(v);
    }
    ZohTable::new(times, values).map_err(|e| table.error(h, 1, e.to_string()))
}
