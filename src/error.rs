//! Typed errors of every layer. Each names the offending item and the value it had, and says what
//! was expected.

use std::path::PathBuf;
use thiserror::Error;

/// A parameter, setting or initial value that was refused.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParamError {
    #[error("unknown name '{name}'{}; valid names: {valid}", did_you_mean(.name, .valid))]
    Unknown { name: String, valid: String },
    /// A setting of another built-in vehicle than the case's.
    #[error(
        "'{name}' is a setting of {owner} (\"vehicle\": \"{owner_key}\"), not of {vehicle}, \
         which this case flies; `invsim params --vehicle {vehicle_key}` lists {vehicle}'s settings"
    )]
    OtherVehicle {
        name: String,
        owner: &'static str,
        owner_key: &'static str,
        vehicle: &'static str,
        vehicle_key: &'static str,
    },
    /// A case file that is not valid JSON or not a valid case: where (the line, and the JSON path
    /// such as `loops[1].gain`) and what is wrong.
    #[error("{origin}{}: {message}", case_location(.line, .path))]
    CaseFile {
        origin: String,
        line: Option<usize>,
        path: String,
        message: String,
    },
    #[error("bad value {value} for '{name}': expected {expected}")]
    BadValue {
        name: String,
        value: f64,
        expected: String,
    },
    #[error("bad value '{text}' for '{name}': expected {expected}")]
    BadText {
        name: String,
        text: String,
        expected: String,
    },
    #[error("the mass matrix M = M_RB + M_A is singular or ill-conditioned for these parameters")]
    SingularMassMatrix,
}

/// ":7: loops[1].gain (loop 2)" for a case-file error's location.
fn case_location(line: &Option<usize>, path: &str) -> String {
    let mut s = line.map(|l| format!(":{l}")).unwrap_or_default();
    if !path.is_empty() {
        s.push_str(": ");
        s.push_str(path);
        if let Some(rest) = path.strip_prefix("loops[")
            && let Some((i, _)) = rest.split_once(']')
            && let Ok(i) = i.parse::<usize>()
        {
            s.push_str(&format!(" (loop {})", i + 1));
        }
    }
    s
}

/// " (did you mean 'loop1_size'?)" when one valid name is within two edits of `name`.
fn did_you_mean(name: &str, valid: &str) -> String {
    let best = valid
        .split(", ")
        .map(|v| (edit_distance(&name.to_lowercase(), &v.to_lowercase()), v))
        .min_by_key(|(d, _)| *d);
    match best {
        Some((d, v)) if d > 0 && d <= 2 && d < name.len() => format!(" (did you mean '{v}'?)"),
        _ => String::new(),
    }
}

/// Levenshtein distance (insertions, deletions, substitutions) between two short names.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// Where the model's equations are undefined for the given state and input (docs/model.md section 8).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    #[error("{what} is undefined for {variable} = {value}")]
    Undefined {
        what: &'static str,
        variable: &'static str,
        value: f64,
    },
    #[error("non-finite {variable} = {value} given to the model")]
    NonFiniteInput { variable: &'static str, value: f64 },
    /// A plant FMU's call failed (its own message, and the FMU's log).
    #[error("the plant FMU: {0}")]
    Plant(String),
}

/// What was seen of a closed loop that diverged, the actuator or state named.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Symptom {
    /// The actuator's step-to-step change flips sign every step.
    #[error("{actuator} oscillates at the step frequency (its change flips sign every step)")]
    StepFrequency { actuator: String },
    /// It flips between its amplitude limits +-`limit`.
    #[error("{actuator} chatters between its limits +-{limit}")]
    Chatter { actuator: String, limit: f64 },
    /// Its stage values spread over `fraction` of its range within each step.
    #[error(
        "{actuator} swings over {:.0} % of its range within each internal step (a numerical limit cycle)",
        100.0 * .fraction
    )]
    Spread { actuator: String, fraction: f64 },
    /// It does not move while its stage values spread over `fraction` of its range.
    #[error(
        "{actuator} sits on a spurious fixed point of the integrator (its value within each step spreads over {:.2} % of its range while it does not move)",
        100.0 * .fraction
    )]
    Stuck { actuator: String, fraction: f64 },
    /// A state left every bound (or is not finite).
    #[error("{state} ran away to {value}")]
    RanAway { state: String, value: f64 },
    /// A state ran away under the Newton inverse.
    #[error("{state} ran away under the Newton inverse")]
    NewtonRanAway { state: String },
    /// A plant's output (1-based) is not finite after a step.
    #[error("output {output} of the plant is {value} after the step")]
    PlantOutput { output: usize, value: f64 },
    /// The model failed inside the step.
    #[error("the model failed: {0}")]
    ModelFailed(ModelError),
}

/// A failed or refused simulation run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    #[error("at t = {} s: {source}", time_text(.time))]
    Model {
        time: f64,
        #[source]
        source: ModelError,
    },
    #[error("at t = {} s the state {variable} became non-finite ({value}); reduce the step", time_text(.time))]
    NonFinite {
        time: f64,
        variable: &'static str,
        value: f64,
    },
    #[error("at t = {} s: {message}", time_text(.time))]
    OutOfDomain { time: f64, message: String },
    #[error("bad run setting: {0}")]
    Config(String),
}

/// A CSV file that could not be read or written.
#[derive(Debug, Error)]
pub enum CsvError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
}

/// Any error of the crate, for front ends.
#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Csv(#[from] CsvError),
    #[error(transparent)]
    Inverse(#[from] InverseError),
}

/// A failed inverse simulation.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InverseError {
    #[error("bad loop setup: {0}")]
    Setup(String),
    #[error("no closed-loop trim for the initial references: {0}")]
    Trim(String),
    /// The model failed while the trim was being solved (its own error kept).
    #[error("no closed-loop trim for the initial references: {0}")]
    TrimModel(#[source] ModelError),
    /// The model failed elsewhere (linearisation for the analysis, ...).
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(
        "the closed loop became unstable at t = {} s ({symptom}); the likely cause is {loop_name} \
         with gain {gain}: reduce that gain or the internal step (now {step} s)",
        time_text(.time)
    )]
    Diverged {
        time: f64,
        symptom: Symptom,
        /// The loop blamed (0-based), if one is; `loop_name` says it in words.
        loop_index: Option<usize>,
        loop_name: String,
        gain: f64,
        step: f64,
    },
    #[error("the manoeuvre left the model's valid domain at t = {} s: {message}", time_text(.time))]
    OutOfDomain { time: f64, message: String },
    #[error(transparent)]
    Sim(#[from] SimError),
}

/// A refused or failed FMU import or co-simulation.
#[derive(Debug, Error)]
pub enum ImportError {
    #[error("{path}: {message}")]
    Archive { path: PathBuf, message: String },
    #[error("modelDescription.xml: {0}")]
    Description(String),
    #[error("{library}: {message}")]
    Library { library: PathBuf, message: String },
    #[error("{instance}: {function} returned {status}{log}")]
    Call {
        instance: String,
        function: &'static str,
        status: &'static str,
        log: String,
    },
    #[error("{0}")]
    Usage(String),
    /// What an FMU in its own process (`--isolate`) failed with: its error as that process
    /// worded it, or how the process ended (a crash, an abort, a call past the timeout).
    #[error("{0}")]
    Remote(String),
    /// The FMU ended the simulation (a terminate request, fmi2Terminated, an early end) where
    /// the run needs it to go on.
    #[error("{0}")]
    Ended(String),
    #[error(transparent)]
    Csv(#[from] CsvError),
}

/// Serialized FMU state bytes, or an FMUstate pointer, that were refused: what was wrong, where.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StateError {
    #[error("not an invsim FMU state (bad magic)")]
    BadMagic,
    #[error("FMU state truncated: {bytes} bytes")]
    TooShort { bytes: usize },
    #[error("FMU state format version {found}, this FMU reads version {expected}")]
    Version { found: u32, expected: u32 },
    #[error("FMU state corrupt or truncated: checksum mismatch over {bytes} bytes")]
    Checksum { bytes: usize },
    #[error("FMU state of another FMU (GUID {found}, this FMU has {expected})")]
    OtherFmu { found: String, expected: String },
    #[error("FMU state truncated: needs {need} more bytes at offset {at}, has {have}")]
    Truncated { need: usize, at: usize, have: usize },
    /// A field that holds no value of its type (a boolean byte of 7, a string that is not
    /// UTF-8, more numbers announced than bytes), or trailing bytes.
    #[error("FMU state corrupt: {0}")]
    Corrupt(String),
    /// Well-formed bytes whose content does not fit this FMU (a count or a size off, a value
    /// that is not finite), named by the field.
    #[error("{0}")]
    Content(String),
    /// An FMUstate pointer that is NULL or was not made by this FMU.
    #[error("{0}")]
    Pointer(String),
}

/// A failure inside the component behind an exported FMU (the model, the inverse simulation, a
/// wrapped plant FMU), kept as its own error; the FMI layer logs its text and returns the status.
#[derive(Debug, Error)]
pub enum ComponentError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Inverse(#[from] InverseError),
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Import(#[from] ImportError),
    #[error(transparent)]
    State(#[from] StateError),
    /// A value, call or state the component refuses, in its own words.
    #[error("{0}")]
    Refused(String),
}

impl From<String> for ComponentError {
    fn from(m: String) -> Self {
        ComponentError::Refused(m)
    }
}

impl From<&str> for ComponentError {
    fn from(m: &str) -> Self {
        ComponentError::Refused(m.to_string())
    }
}

/// A time for a message: rounded to the nanosecond, so a grid time start + k h prints as 2.43,
/// not 2.4299999999999997.
pub fn time_text(t: &f64) -> String {
    if t.is_finite() && t.abs() < 1e9 {
        let r = (t * 1e9).round() / 1e9;
        format!("{}", if r == 0.0 { 0.0 } else { r })
    } else {
        format!("{t}")
    }
}

#[cfg(test)]
mod time_text_tests {
    use super::time_text;

    #[test]
    fn grid_times_print_short() {
        assert_eq!(time_text(&(243.0 * 0.01)), "2.43");
        assert_eq!(time_text(&2.4299999999999997), "2.43");
        assert_eq!(time_text(&-0.0), "0");
        assert_eq!(time_text(&60.0), "60");
        assert_eq!(time_text(&1.5e-10), "0");
        assert_eq!(time_text(&f64::INFINITY), "inf");
    }
}
