//! The FMI 2.0 reader: modelDescription.xml as quick-xml reads it (the serde forms below), then
//! the typed [`ModelDescription`] built from it and checked.

use super::description::{
    Capabilities, Enumeration, Kind, MeCapabilities, ModelDescription, Output, RealTypes, Variable,
    bad, bound, enumeration, words,
};
use super::xml_shared;
use crate::error::ImportError;
use crate::fmi_schema::{Causality, dependencies, xs_flag};
use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet};

#[derive(Deserialize, Debug)]
struct RawMd {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "@generationTool", default)]
    generation_tool: String,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: Option<usize>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<RawMe>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<RawCs>,
    #[serde(rename = "UnitDefinitions")]
    units: Option<xml_shared::RawUnits>,
    #[serde(rename = "TypeDefinitions")]
    types: Option<RawTypes>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<xml_shared::RawDefault>,
    #[serde(rename = "ModelVariables")]
    variables: Option<RawVars>,
    #[serde(rename = "ModelStructure")]
    structure: Option<RawStructure>,
}

#[derive(Deserialize, Debug)]
struct RawCs {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: Option<String>,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: Option<u32>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional: Option<String>,
}

#[derive(Deserialize, Debug)]
struct RawMe {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional: Option<String>,
}

#[derive(Deserialize, Debug)]
struct RawTypes {
    #[serde(rename = "SimpleType", default)]
    types: Vec<RawSimpleType>,
}

#[derive(Deserialize, Debug)]
struct RawSimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Enumeration")]
    enumeration: Option<RawEnum>,
    /// A Real type's unit and display unit.
    #[serde(rename = "Real")]
    real: Option<RawRealType>,
}

#[derive(Deserialize, Debug, Default)]
struct RawRealType {
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
}

#[derive(Deserialize, Debug)]
struct RawEnum {
    #[serde(rename = "Item", default)]
    items: Vec<xml_shared::RawItem>,
}

#[derive(Deserialize, Debug)]
struct RawVars {
    #[serde(rename = "ScalarVariable", default)]
    vars: Vec<RawVar>,
}

#[derive(Deserialize, Debug)]
struct RawVar {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "Real")]
    real: Option<RawType>,
    #[serde(rename = "Integer")]
    integer: Option<RawType>,
    #[serde(rename = "Boolean")]
    boolean: Option<RawType>,
    #[serde(rename = "String")]
    string: Option<RawType>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<RawType>,
}

#[derive(Deserialize, Debug, Clone)]
struct RawType {
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    #[serde(rename = "@derivative")]
    derivative: Option<usize>,
}

#[derive(Deserialize, Debug)]
struct RawStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<RawUnknowns>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Option<RawUnknowns>,
}

#[derive(Deserialize, Debug)]
struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<RawUnknown>,
}

#[derive(Deserialize, Debug)]
struct RawUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

fn flag(v: &Option<String>) -> bool {
    xs_flag(v.as_deref())
}

/// The FMI 2.0 description `xml`, typed and checked.
pub(super) fn read(xml: &str) -> Result<ModelDescription, ImportError> {
    let raw: RawMd = quick_xml::de::from_str(xml)
        .map_err(|e| bad(format!("not a valid FMI 2.0 model description: {e}")))?;
    if raw.fmi_version != "2.0" {
        return Err(bad(format!(
            "fmiModelDescription fmiVersion=\"{}\": this importer reads FMI 2.0 and 3.0",
            raw.fmi_version
        )));
    }
    let types = raw.types.map(|t| t.types).unwrap_or_default();
    let real_types: RealTypes = types
        .iter()
        .filter_map(|t| {
            let r = t.real.as_ref()?;
            Some((t.name.clone(), (r.unit.clone(), r.display_unit.clone())))
        })
        .collect();
    let enums: Vec<Enumeration> = types
        .into_iter()
        .filter_map(|t| {
            t.enumeration.map(|e| Enumeration {
                name: t.name,
                items: e.items.into_iter().map(|i| (i.name, i.value)).collect(),
            })
        })
        .collect();
    let variables = raw
        .variables
        .map(|v| v.vars)
        .unwrap_or_default()
        .into_iter()
        .map(variable)
        .collect::<Result<Vec<_>, _>>()?;
    let (outputs, initial_unknowns) = structure(raw.structure, variables.len())?;
    let md = ModelDescription {
        fmi_version: raw.fmi_version,
        model_name: raw.model_name,
        guid: raw.guid,
        description: raw.description,
        generation_tool: raw.generation_tool,
        cs: raw.co_simulation.map(|cs| Capabilities {
            model_identifier: cs.model_identifier,
            variable_step: flag(&cs.variable_step),
            interpolate_inputs: flag(&cs.interpolate_inputs),
            max_output_derivative_order: cs.max_output_derivative_order.unwrap_or(0),
            get_set_state: flag(&cs.get_set_state),
            serialize_state: flag(&cs.serialize_state),
            directional_derivative: flag(&cs.directional),
            event_mode: false,
            early_return: false,
        }),
        me: raw.model_exchange.map(|me| MeCapabilities {
            model_identifier: me.model_identifier,
            get_set_state: flag(&me.get_set_state),
            directional_derivative: flag(&me.directional),
        }),
        event_indicators: raw.event_indicators.unwrap_or(0),
        units: xml_shared::units(raw.units),
        enums,
        default: xml_shared::default_experiment(raw.default_experiment),
        variables,
        outputs,
        initial_unknowns,
        fmi3_types: BTreeMap::new(),
        fmi3_intermediate: BTreeSet::new(),
        fmi3_elements: BTreeMap::new(),
        fmi3_arrays: BTreeMap::new(),
        fmi3_structural: BTreeMap::new(),
    };
    md.checked(&real_types, |v| format!("ScalarVariable '{}'", v.name))
}

/// One ScalarVariable, typed.
fn variable(v: RawVar) -> Result<Variable, ImportError> {
    let where_ = format!("ScalarVariable '{}'", v.name);
    let (kind, t) = match (v.real, v.integer, v.boolean, v.string, v.enumeration) {
        (Some(t), None, None, None, None) => (Kind::Real, t),
        (None, Some(t), None, None, None) => (Kind::Integer, t),
        (None, None, Some(t), None, None) => (Kind::Boolean, t),
        (None, None, None, Some(t), None) => (Kind::String, t),
        (None, None, None, None, Some(t)) => (enumeration(&where_, t.declared_type.as_ref())?, t),
        _ => {
            return Err(bad(format!(
                "{where_}: needs exactly one of Real, Integer, Boolean, String, Enumeration"
            )));
        }
    };
    let (causality, variability, initial) = words(
        &where_,
        v.causality.as_deref(),
        v.variability.as_deref(),
        v.initial.as_deref(),
    )?;
    if causality == Causality::StructuralParameter {
        return Err(bad(format!(
            "{where_}: unknown causality 'structuralParameter' (an FMI 3.0 word)"
        )));
    }
    Ok(Variable {
        name: v.name,
        vr: v.vr,
        kind,
        causality,
        variability,
        initial,
        min: bound(&where_, t.min.as_deref(), "min")?,
        max: bound(&where_, t.max.as_deref(), "max")?,
        start: t.start,
        unit: t.unit,
        display_unit: t.display_unit,
        declared_type: t.declared_type,
        description: v.description,
        derivative: t.derivative.map(|k| k.wrapping_sub(1)),
    })
}

/// ModelStructure's outputs (with their dependencies) and initial unknowns, as 0-based indices
/// into the `n` variables.
fn structure(s: Option<RawStructure>, n: usize) -> Result<(Vec<Output>, Vec<usize>), ImportError> {
    let Some(s) = s else {
        return Ok((Vec::new(), Vec::new()));
    };
    let index = |u: &RawUnknown, list: &str| {
        if u.index == 0 || u.index > n {
            Err(bad(format!(
                "ModelStructure/{list}: Unknown index {} out of range 1..{n}",
                u.index
            )))
        } else {
            Ok(u.index - 1)
        }
    };
    let mut outputs = Vec::new();
    for u in s.outputs.map(|o| o.unknowns).unwrap_or_default() {
        let index_ = index(&u, "Outputs")?;
        let refused = |d: &str| {
            bad(format!(
                "ModelStructure/Outputs: Unknown index {}: dependency '{d}' is not an index 1..{n}",
                u.index
            ))
        };
        let dependencies = match &u.dependencies {
            None => None,
            Some(text) => Some(
                dependencies(text)
                    .map_err(|d| refused(&d))?
                    .into_iter()
                    .map(|k| match usize::try_from(k) {
                        Ok(k) if k >= 1 && k <= n => Ok(k - 1),
                        _ => Err(refused(&k.to_string())),
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        outputs.push(Output {
            index: index_,
            dependencies,
        });
    }
    let initial = s
        .initial_unknowns
        .map(|o| o.unknowns)
        .unwrap_or_default()
        .iter()
        .map(|u| index(u, "InitialUnknowns"))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((outputs, initial))
}
