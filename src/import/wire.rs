//! What an isolated FMU's process (host.rs) and the importer (remote.rs) say to each other over
//! the child's stdin and stdout: one request per call into the instance, one reply per request,
//! each a line of JSON. Reals travel as their 64 bits (u64), so that NaN, infinities and every
//! last bit arrive as they left.

use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};

/// How the child instantiates its FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) enum Mode {
    CoSimulation,
    ModelExchange,
    /// FMI 3 Co-Simulation in event mode (`early`: earlyReturnAllowed).
    Events {
        early: bool,
    },
}

/// One call into the instance (FMI 2 and FMI 3 alike: the child's instance speaks its API).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) enum Request {
    SaveState,
    RestoreState,
    SetupExperiment {
        start: u64,
        stop: Option<u64>,
        tolerance: Option<u64>,
    },
    EnterInitialization,
    ExitInitialization,
    Terminate,
    Reset,
    DoStep {
        t: u64,
        h: u64,
    },
    DoStepEvents {
        t: u64,
        h: u64,
    },
    EnterStepMode,
    GetReal(Vec<u32>),
    GetInteger(Vec<u32>),
    GetBoolean(Vec<u32>),
    GetString(Vec<u32>),
    GetBinary(Vec<u32>),
    SetReal(Vec<u32>, Vec<u64>),
    SetInteger(Vec<u32>, Vec<i64>),
    SetBoolean(Vec<u32>, Vec<bool>),
    SetString(Vec<u32>, Vec<String>),
    SetBinary(Vec<u32>, Vec<Vec<u8>>),
    SetRealInputDerivatives(Vec<u32>, Vec<u64>),
    GetRealOutputDerivatives(Vec<u32>),
    GetDirectionalDerivative {
        unknowns: Vec<u32>,
        knowns: Vec<u32>,
        seed: Vec<u64>,
    },
    NewDiscreteStates,
    GetEventIndicators(usize),
    EnterEventMode,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(u64),
    SetContinuousStates(Vec<u64>),
    GetContinuousStates(usize),
    GetDerivatives(usize),
}

impl Request {
    /// The FMI function this request calls, in FMI 2's words (`fmi2` is replaced by `fmi3` for
    /// an FMI 3 FMU by the caller).
    pub(crate) fn function(&self) -> &'static str {
        match self {
            Request::SaveState => "fmi2GetFMUstate",
            Request::RestoreState => "fmi2SetFMUstate",
            Request::SetupExperiment { .. } => "fmi2SetupExperiment",
            Request::EnterInitialization => "fmi2EnterInitializationMode",
            Request::ExitInitialization => "fmi2ExitInitializationMode",
            Request::Terminate => "fmi2Terminate",
            Request::Reset => "fmi2Reset",
            Request::DoStep { .. } | Request::DoStepEvents { .. } => "fmi2DoStep",
            Request::EnterStepMode => "fmi2EnterStepMode",
            Request::GetReal(_) => "fmi2GetReal",
            Request::GetInteger(_) => "fmi2GetInteger",
            Request::GetBoolean(_) => "fmi2GetBoolean",
            Request::GetString(_) => "fmi2GetString",
            Request::GetBinary(_) => "fmi2GetBinary",
            Request::SetReal(..) => "fmi2SetReal",
            Request::SetInteger(..) => "fmi2SetInteger",
            Request::SetBoolean(..) => "fmi2SetBoolean",
            Request::SetString(..) => "fmi2SetString",
            Request::SetBinary(..) => "fmi2SetBinary",
            Request::SetRealInputDerivatives(..) => "fmi2SetRealInputDerivatives",
            Request::GetRealOutputDerivatives(_) => "fmi2GetRealOutputDerivatives",
            Request::GetDirectionalDerivative { .. } => "fmi2GetDirectionalDerivative",
            Request::NewDiscreteStates => "fmi2NewDiscreteStates",
            Request::GetEventIndicators(_) => "fmi2GetEventIndicators",
            Request::EnterEventMode => "fmi2EnterEventMode",
            Request::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Request::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Request::SetTime(_) => "fmi2SetTime",
            Request::SetContinuousStates(_) => "fmi2SetContinuousStates",
            Request::GetContinuousStates(_) => "fmi2GetContinuousStates",
            Request::GetDerivatives(_) => "fmi2GetDerivatives",
        }
    }

    /// The simulation time the request names, if it names one.
    pub(crate) fn time(&self) -> Option<f64> {
        match self {
            Request::SetupExperiment { start, .. } => Some(f64::from_bits(*start)),
            Request::DoStep { t, .. } | Request::DoStepEvents { t, .. } | Request::SetTime(t) => {
                Some(f64::from_bits(*t))
            }
            _ => None,
        }
    }
}

/// What a call returned.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) enum Answer {
    Done,
    Reals(Vec<u64>),
    Integers(Vec<i64>),
    Booleans(Vec<bool>),
    Strings(Vec<String>),
    Binaries(Vec<Vec<u8>>),
    /// A step: where the FMU ended the simulation in it (None: it completed).
    Ended(Option<u64>),
    /// A step in event mode.
    StepEnd {
        ended: Option<u64>,
        event: bool,
        early: Option<u64>,
    },
    /// fmi2NewDiscreteStates' event info: (new discrete states needed, terminate, nominals
    /// changed, values changed, next event time defined), the next event time.
    EventInfo([bool; 5], u64),
    /// (enter event mode, terminate simulation).
    Pair(bool, bool),
}

/// One reply: the answer, or the error's text (which carries the FMU's last log messages, as
/// an error of an instance in this process does).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Reply {
    pub answer: Result<Answer, String>,
}

/// The first line the child writes: its instance is ready, or why it is not.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Ready {
    pub result: Result<(), String>,
}

/// Reals as their bits, and back.
pub(crate) fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

pub(crate) fn reals(v: &[u64]) -> Vec<f64> {
    v.iter().map(|b| f64::from_bits(*b)).collect()
}

/// Write `value` as one line of JSON and flush.
pub(crate) fn send<T: Serialize>(w: &mut dyn Write, value: &T) -> std::io::Result<()> {
    let mut line = serde_json::to_vec(value).map_err(std::io::Error::other)?;
    line.push(b'\n');
    w.write_all(&line)?;
    w.flush()
}

/// Read one line of JSON (None at the end of the stream).
pub(crate) fn receive<T: for<'de> Deserialize<'de>>(
    r: &mut dyn BufRead,
) -> std::io::Result<Option<T>> {
    let mut line = String::new();
    if r.read_line(&mut line)? == 0 {
        return Ok(None);
    }
    serde_json::from_str(&line)
        .map(Some)
        .map_err(std::io::Error::other)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_cross_bit_for_bit_nan_and_infinities_too() {
        let v = [0.1, -0.0, f64::NAN, f64::INFINITY, f64::MIN_POSITIVE / 3.0];
        let r = Request::SetReal(vec![1, 2, 3, 4, 5], bits(&v));
        let mut buf = Vec::new();
        send(&mut buf, &r).unwrap();
        let back: Request = receive(&mut &buf[..]).unwrap().unwrap();
        let Request::SetReal(_, b) = back else {
            panic!("{back:?}")
        };
        let w = reals(&b);
        assert!(v.iter().zip(&w).all(|(a, b)| a.to_bits() == b.to_bits()));
        assert_eq!(receive::<Request>(&mut &b""[..]).unwrap(), None);
    }
}
