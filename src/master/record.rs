//! What one FMU's run records and reads: how it ended, the rows of its recorded variables, and
//! the input signals it is given (fmpy's interpolation, repeated times as discontinuities). The
//! Co-Simulation run (simulate.rs) and the Model Exchange run (me_run.rs) share them.

use crate::error::ImportError;
use crate::fmi_schema::Causality;
use crate::import::description::{Kind, ModelDescription, Variable};
use crate::import::instance::Instance;
use crate::io::csv::Table;

/// How a run ended.
#[derive(Debug)]
pub enum Outcome {
    /// At the stop time.
    Completed,
    /// Earlier, because the FMU ended the simulation (the note says when and how).
    Ended(String),
    /// With an error after the start: the rows so far are kept.
    Failed(ImportError),
}

/// Recorded results: a time column and one column per recorded variable.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Results {
    pub names: Vec<String>,
    /// The numbers, a String's or Binary's cell NaN.
    pub rows: Vec<Vec<f64>>,
    /// The String and Binary columns by column index: each row's text (a String as it is, a
    /// Binary in hexadecimal, as fmusim writes them).
    pub texts: std::collections::BTreeMap<usize, Vec<String>>,
    /// Each column's description and unit (empty where unknown), for the MAT file.
    pub descriptions: Vec<String>,
    pub units: Vec<String>,
}

impl Results {
    /// Empty results with a time column and one column per recorded variable.
    pub fn new(recorded: &[&Variable]) -> Self {
        let mut names = vec!["time".to_string()];
        names.extend(recorded.iter().map(|v| v.name.clone()));
        let mut descriptions = vec!["Simulation time".to_string()];
        descriptions.extend(recorded.iter().map(|v| v.description.clone()));
        let mut units = vec!["s".to_string()];
        units.extend(recorded.iter().map(|v| v.unit.clone().unwrap_or_default()));
        Results {
            names,
            descriptions,
            units,
            ..Results::default()
        }
    }

    /// Record the row at time `t`.
    pub(crate) fn record(
        &mut self,
        inst: &mut Instance,
        recorded: &[&Variable],
        t: f64,
    ) -> Result<(), ImportError> {
        let row = record_row(inst, recorded, t)?;
        for (j, v) in recorded.iter().enumerate() {
            let text = match v.kind {
                Kind::String => inst.get_string(&[v.vr])?.remove(0),
                Kind::Binary => hex(&inst.get_binary(&[v.vr])?[0]),
                _ => continue,
            };
            self.texts.entry(j + 1).or_default().push(text);
        }
        self.rows.push(row);
        Ok(())
    }
}

/// Bytes as hexadecimal text (two lower-case digits each).
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

pub(crate) fn isclose(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// Input signals: times (repeated for a discontinuity) and one column per input variable.
pub(crate) struct Inputs {
    t: Vec<f64>,
    cols: Vec<(u32, Vec<f64>)>,
    events: Vec<f64>,
}

impl Inputs {
    pub(crate) fn new(md: &ModelDescription, table: &Table) -> Result<Self, ImportError> {
        let ti = table
            .names
            .iter()
            .position(|n| n == "time")
            .ok_or_else(|| {
                ImportError::Usage(format!("{}: no 'time' column", table.path.display()))
            })?;
        let t: Vec<f64> = table.rows.iter().map(|r| r[ti]).collect();
        if let Some(w) = t.windows(2).find(|w| w[1] < w[0]) {
            return Err(ImportError::Usage(format!(
                "{}: time {} after {} decreases",
                table.path.display(),
                w[1],
                w[0]
            )));
        }
        let mut cols = Vec::new();
        for (j, n) in table.names.iter().enumerate() {
            if j == ti {
                continue;
            }
            let v = md
                .variable(n)
                .filter(|v| v.causality == Causality::Input && v.kind == Kind::Real)
                .ok_or_else(|| {
                    ImportError::Usage(format!(
                        "{}: column '{n}' is not a Real input of {}; its inputs: {}",
                        table.path.display(),
                        md.model_name,
                        md.variables
                            .iter()
                            .filter(|v| v.causality == Causality::Input)
                            .map(|v| v.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                })?;
            cols.push((v.vr, table.rows.iter().map(|r| r[j]).collect()));
        }
        let events = t
            .windows(2)
            .filter(|w| w[0] == w[1])
            .map(|w| w[0])
            .collect();
        Ok(Inputs { t, cols, events })
    }

    /// The value at `time` (fmpy's Input.interpolate, after an event).
    pub(crate) fn value(&self, col: &[f64], time: f64) -> f64 {
        let t = &self.t;
        if t.len() < 2 {
            return col[0];
        }
        let mut i0 = t.partition_point(|&x| x < time);
        if i0 == 0 {
            return col[0];
        }
        if i0 == t.len() {
            return col[col.len() - 1];
        }
        if isclose(time, t[i0]) && i0 < t.len() - 1 && isclose(t[i0], t[i0 + 1]) {
            while i0 < t.len() - 1 && isclose(t[i0], t[i0 + 1]) {
                i0 += 1;
            }
            return col[i0];
        }
        let (a, b) = (i0 - 1, i0);
        let w0 = (t[b] - time) / (t[b] - t[a]);
        let w1 = 1.0 - w0;
        w0 * col[a] + w1 * col[b]
    }

    pub(crate) fn next_event(&self, time: f64) -> f64 {
        self.events
            .iter()
            .copied()
            .find(|&e| e > time && !isclose(e, time))
            .unwrap_or(f64::INFINITY)
    }

    pub(crate) fn apply(&self, inst: &mut Instance, time: f64) -> Result<(), ImportError> {
        let vrs: Vec<u32> = self.cols.iter().map(|c| c.0).collect();
        let vals: Vec<f64> = self.cols.iter().map(|c| self.value(&c.1, time)).collect();
        inst.set_real(&vrs, &vals)
    }
}

/// The row at time `t`: `t`, then each recorded variable's value (a String's or Binary's as NaN).
pub(crate) fn record_row(
    inst: &mut Instance,
    recorded: &[&Variable],
    t: f64,
) -> Result<Vec<f64>, ImportError> {
    let mut row = vec![t];
    for v in recorded {
        row.push(match v.kind {
            Kind::Real => inst.get_real(&[v.vr])?[0],
            Kind::Integer | Kind::Enumeration(_) => inst.get_integer(&[v.vr])?[0] as f64,
            Kind::Boolean => f64::from(u8::from(inst.get_boolean(&[v.vr])?[0])),
            Kind::String | Kind::Binary => f64::NAN,
        });
    }
    Ok(row)
}
