//! The raw serde form of an FMI 2.0 modelDescription.xml, as quick-xml reads it: what both
//! readers produce (description.rs from FMI 2.0 XML, description3.rs from FMI 3.0 XML) and
//! description.rs validates into its typed structures.

use serde::Deserialize;

#[derive(Deserialize, Debug)]
pub(super) struct RawMd {
    #[serde(rename = "@fmiVersion")]
    pub(super) fmi_version: String,
    #[serde(rename = "@modelName")]
    pub(super) model_name: String,
    #[serde(rename = "@guid")]
    pub(super) guid: String,
    #[serde(rename = "@description", default)]
    pub(super) description: String,
    #[serde(rename = "@numberOfEventIndicators")]
    pub(super) event_indicators: Option<usize>,
    #[serde(rename = "ModelExchange")]
    pub(super) model_exchange: Option<RawMe>,
    #[serde(rename = "CoSimulation")]
    pub(super) co_simulation: Option<RawCs>,
    #[serde(rename = "UnitDefinitions")]
    pub(super) units: Option<RawUnits>,
    #[serde(rename = "TypeDefinitions")]
    pub(super) types: Option<RawTypes>,
    #[serde(rename = "DefaultExperiment")]
    pub(super) default_experiment: Option<RawDefault>,
    #[serde(rename = "ModelVariables")]
    pub(super) variables: Option<RawVars>,
    #[serde(rename = "ModelStructure")]
    pub(super) structure: Option<RawStructure>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawCs {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub(super) variable_step: Option<String>,
    #[serde(rename = "@canInterpolateInputs")]
    pub(super) interpolate_inputs: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub(super) max_output_derivative_order: Option<u32>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub(super) get_set_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate")]
    pub(super) serialize_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub(super) directional: Option<String>,
    /// FMI 3's hasEventMode and mightReturnEarlyFromDoStep (filled in by the FMI 3 reader).
    #[serde(skip)]
    pub(super) event_mode: Option<String>,
    #[serde(skip)]
    pub(super) early_return: Option<String>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawMe {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub(super) get_set_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub(super) directional: Option<String>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawUnits {
    #[serde(rename = "Unit", default)]
    pub(super) units: Vec<RawUnit>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawUnit {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "BaseUnit")]
    pub(super) base: Option<RawBase>,
    #[serde(rename = "DisplayUnit", default)]
    pub(super) display: Vec<RawDisplay>,
}
#[derive(Deserialize, Debug, Default)]
pub(super) struct RawBase {
    #[serde(rename = "@kg", default)]
    pub(super) kg: i32,
    #[serde(rename = "@m", default)]
    pub(super) m: i32,
    #[serde(rename = "@s", default)]
    pub(super) s: i32,
    #[serde(rename = "@A", default)]
    pub(super) a: i32,
    #[serde(rename = "@K", default)]
    pub(super) k: i32,
    #[serde(rename = "@mol", default)]
    pub(super) mol: i32,
    #[serde(rename = "@cd", default)]
    pub(super) cd: i32,
    #[serde(rename = "@rad", default)]
    pub(super) rad: i32,
    #[serde(rename = "@factor")]
    pub(super) factor: Option<f64>,
    #[serde(rename = "@offset")]
    pub(super) offset: Option<f64>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawDisplay {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@factor")]
    pub(super) factor: Option<f64>,
    #[serde(rename = "@offset")]
    pub(super) offset: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawTypes {
    #[serde(rename = "SimpleType", default)]
    pub(super) types: Vec<RawSimpleType>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawSimpleType {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<RawEnum>,
    /// A Real type's unit and display unit (FMI 2 `<Real unit=.../>`; FMI 3's Float64Type
    /// and Float32Type are read into the same place).
    #[serde(rename = "Real")]
    pub(super) real: Option<RawRealType>,
}
#[derive(Deserialize, Debug, Default)]
pub(super) struct RawRealType {
    #[serde(rename = "@unit")]
    pub(super) unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub(super) display_unit: Option<String>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawEnum {
    #[serde(rename = "Item", default)]
    pub(super) items: Vec<RawItem>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawItem {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@value")]
    pub(super) value: i32,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawDefault {
    #[serde(rename = "@startTime")]
    pub(super) start: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub(super) stop: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub(super) step: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawVars {
    #[serde(rename = "ScalarVariable", default)]
    pub(super) vars: Vec<RawVar>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawVar {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@valueReference")]
    pub(super) vr: u32,
    #[serde(rename = "@description", default)]
    pub(super) description: String,
    #[serde(rename = "@causality")]
    pub(super) causality: Option<String>,
    #[serde(rename = "@variability")]
    pub(super) variability: Option<String>,
    #[serde(rename = "@initial")]
    pub(super) initial: Option<String>,
    #[serde(rename = "Real")]
    pub(super) real: Option<RawType>,
    #[serde(rename = "Integer")]
    pub(super) integer: Option<RawType>,
    #[serde(rename = "Boolean")]
    pub(super) boolean: Option<RawType>,
    #[serde(rename = "String")]
    pub(super) string: Option<RawType>,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<RawType>,
    /// FMI 3's Binary (FMI 2 has none; filled in only by the FMI 3 reader).
    #[serde(skip)]
    pub(super) binary: Option<RawType>,
}
#[derive(Deserialize, Debug, Clone)]
pub(super) struct RawType {
    #[serde(rename = "@start")]
    pub(super) start: Option<String>,
    #[serde(rename = "@unit")]
    pub(super) unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub(super) display_unit: Option<String>,
    #[serde(rename = "@declaredType")]
    pub(super) declared_type: Option<String>,
    #[serde(rename = "@min")]
    pub(super) min: Option<String>,
    #[serde(rename = "@max")]
    pub(super) max: Option<String>,
    #[serde(rename = "@derivative")]
    pub(super) derivative: Option<usize>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawStructure {
    #[serde(rename = "Outputs")]
    pub(super) outputs: Option<RawUnknowns>,
    #[serde(rename = "InitialUnknowns")]
    pub(super) initial_unknowns: Option<RawUnknowns>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    pub(super) unknowns: Vec<RawUnknown>,
}
#[derive(Deserialize, Debug)]
pub(super) struct RawUnknown {
    #[serde(rename = "@index")]
    pub(super) index: usize,
    #[serde(rename = "@dependencies")]
    pub(super) dependencies: Option<String>,
}

/// An FMI 3 array imported as its elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Array3 {
    /// Its FMI 3 type (Float64, Float32).
    pub ty: String,
    pub shape: Vec<usize>,
    /// Its elements' names in row-major order (`A[1,1]`, `A[1,2]`, ...).
    pub elements: Vec<String>,
}
