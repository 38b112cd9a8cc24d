//! Typed errors of every layer. Each names the offending item and the value it had, and says what
//! was expected.

use std::path::PathBuf;
use thiserror::Error;

/// A parameter, setting or initial value that was refused.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParamError {
    #[error("unknown name '{name}'; valid names: {valid}")]
    Unknown { name: String, valid: String },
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

/// Where the model's equations are undefined for the given state and input (model.md section 9).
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
}

/// A failed or refused simulation run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    #[error("at t = {} s: {source}", crate::units::time_text(.time))]
    Model {
        time: f64,
        #[source]
        source: ModelError,
    },
    #[error("at t = {} s the state {variable} became non-finite ({value}); reduce the step", crate::units::time_text(.time))]
    NonFinite {
        time: f64,
        variable: &'static str,
        value: f64,
    },
    #[error("at t = {} s: {message}", crate::units::time_text(.time))]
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
    #[error(
        "the closed loop became unstable at t = {} s ({symptom}); the likely cause is {loop_name} \
         with gain {gain}: reduce that gain or the internal step (now {step} s)",
        crate::units::time_text(.time)
    )]
    Diverged {
        time: f64,
        symptom: String,
        loop_name: String,
        gain: f64,
        step: f64,
    },
    #[error("the manoeuvre left the model's valid domain at t = {} s: {message}", crate::units::time_text(.time))]
    OutOfDomain { time: f64, message: String },
    #[error(transparent)]
    Sim(#[from] SimError),
}

impl From<ModelError> for InverseError {
    fn from(e: ModelError) -> Self {
        InverseError::Trim(e.to_string())
    }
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
    #[error(transparent)]
    Csv(#[from] CsvError),
}
