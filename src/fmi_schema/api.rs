//! The API an instance was made through, and the names its messages use for functions and
//! fields: an FMI 3 instance's messages are written in FMI 3 words from the start (no FMI 2 text
//! rewritten afterwards, so a plant's own messages and file paths pass through untouched).

/// The C API an instance was instantiated through.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Api {
    #[default]
    Fmi2,
    Fmi3,
}

/// A function the instance's messages name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    /// FMI 2's fmi2SetupExperiment; FMI 3 passes the same arguments to
    /// fmi3EnterInitializationMode.
    SetupExperiment,
    DoStep,
    GetOutputDerivatives,
    GetDirectionalDerivative,
    SetInputDerivatives,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStates,
    GetDerivatives,
    GetNominals,
    GetEventIndicators,
    SetState,
    SerializeState,
    DeserializeState,
    Reset,
}

/// A field or constant the instance's messages name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Word {
    /// The time a failed step reached (FMI 2: a status kind; FMI 3: a fmi3DoStep argument).
    LastSuccessfulTime,
    /// The instance asks the master to end the simulation.
    Terminate,
    CoSimulation,
    ModelExchange,
}

impl Api {
    /// The function's C name in this API.
    pub fn name(self, f: Func) -> &'static str {
        use Func::*;
        match self {
            Api::Fmi2 => match f {
                SetDebugLogging => "fmi2SetDebugLogging",
                SetupExperiment => "fmi2SetupExperiment",
                DoStep => "fmi2DoStep",
                GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
                GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
                SetInputDerivatives => "fmi2SetRealInputDerivatives",
                EnterEventMode => "fmi2EnterEventMode",
                UpdateDiscreteStates => "fmi2NewDiscreteStates",
                EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
                CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
                SetTime => "fmi2SetTime",
                SetContinuousStates => "fmi2SetContinuousStates",
                GetContinuousStates => "fmi2GetContinuousStates",
                GetDerivatives => "fmi2GetDerivatives",
                GetNominals => "fmi2GetNominalsOfContinuousStates",
                GetEventIndicators => "fmi2GetEventIndicators",
                SetState => "fmi2SetFMUstate",
                SerializeState => "fmi2SerializeFMUstate",
                DeserializeState => "fmi2DeSerializeFMUstate",
                Reset => "fmi2Reset",
            },
            Api::Fmi3 => match f {
                SetDebugLogging => "fmi3SetDebugLogging",
                SetupExperiment => "fmi3EnterInitializationMode",
                DoStep => "fmi3DoStep",
                GetOutputDerivatives => "fmi3GetOutputDerivatives",
                GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
                SetInputDerivatives => "fmi3SetInputDerivatives",
                EnterEventMode => "fmi3EnterEventMode",
                UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
                EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
                CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
                SetTime => "fmi3SetTime",
                SetContinuousStates => "fmi3SetContinuousStates",
                GetContinuousStates => "fmi3GetContinuousStates",
                GetDerivatives => "fmi3GetContinuousStateDerivatives",
                GetNominals => "fmi3GetNominalsOfContinuousStates",
                GetEventIndicators => "fmi3GetEventIndicators",
                SetState => "fmi3SetFMUState",
                SerializeState => "fmi3SerializeFMUState",
                DeserializeState => "fmi3DeserializeFMUState",
                Reset => "fmi3Reset",
            },
        }
    }

    /// The name of status `s` in this API (fmi2Error, fmi3Error ...), for messages.
    pub fn status(self, s: std::ffi::c_int) -> &'static str {
        const FMI2: [&str; 6] = [
            "fmi2OK",
            "fmi2Warning",
            "fmi2Discard",
            "fmi2Error",
            "fmi2Fatal",
            "fmi2Pending",
        ];
        const FMI3: [&str; 5] = [
            "fmi3OK",
            "fmi3Warning",
            "fmi3Discard",
            "fmi3Error",
            "fmi3Fatal",
        ];
        let names: &[&'static str] = match self {
            Api::Fmi2 => &FMI2,
            Api::Fmi3 => &FMI3,
        };
        usize::try_from(s)
            .ok()
            .and_then(|i| names.get(i).copied())
            .unwrap_or(match self {
                Api::Fmi2 => "an unknown fmi2Status",
                Api::Fmi3 => "an unknown fmi3Status",
            })
    }

    /// The field's or constant's name in this API.
    pub fn word(self, w: Word) -> &'static str {
        match (self, w) {
            (Api::Fmi2, Word::LastSuccessfulTime) => "fmi2LastSuccessfulTime",
            (Api::Fmi3, Word::LastSuccessfulTime) => "lastSuccessfulTime",
            (Api::Fmi2, Word::Terminate) => "fmi2Terminated = true",
            (Api::Fmi3, Word::Terminate) => "terminateSimulation = true",
            (Api::Fmi2, Word::CoSimulation) => "fmi2CoSimulation",
            (Api::Fmi3, Word::CoSimulation) => "fmi3InstantiateCoSimulation",
            (Api::Fmi2, Word::ModelExchange) => "fmi2ModelExchange",
            (Api::Fmi3, Word::ModelExchange) => "fmi3InstantiateModelExchange",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statuses_are_named_in_the_words_of_their_api() {
        assert_eq!(Api::Fmi2.status(3), "fmi2Error");
        assert_eq!(Api::Fmi3.status(3), "fmi3Error");
        assert_eq!(Api::Fmi2.status(5), "fmi2Pending");
        assert_eq!(Api::Fmi3.status(5), "an unknown fmi3Status");
        assert_eq!(Api::Fmi3.status(-1), "an unknown fmi3Status");
    }
}
