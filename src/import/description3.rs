//! An FMI 3.0 modelDescription.xml, read into the FMI 2.0 raw form that description.rs
//! validates (one set of checks for both versions): the typed variable elements as Real,
//! Integer, Boolean, String and Enumeration; value references in ModelStructure and
//! `derivative` turned into FMI 2 indices; each variable's FMI 3 type kept for the typed
//! fmi3Get/Set calls. Arrays, Binary and Clock variables are left out (this importer connects
//! and records scalars).

use super::raw_description::{
    RawCs, RawDefault, RawEnum, RawItem, RawMd, RawMe, RawSimpleType, RawStructure, RawType,
    RawTypes, RawUnits, RawUnknown, RawUnknowns, RawVar, RawVars,
};
use crate::error::ImportError;
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize, Debug)]
struct Md3 {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    token: String,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<Interface3>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<Interface3>,
    #[serde(rename = "UnitDefinitions")]
    units: Option<RawUnits>,
    #[serde(rename = "TypeDefinitions")]
    types: Option<Types3>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<RawDefault>,
    #[serde(rename = "ModelVariables")]
    variables: Option<Vars3>,
    #[serde(rename = "ModelStructure")]
    structure: Option<Structure3>,
}

#[derive(Deserialize, Debug)]
struct Interface3 {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: Option<u32>,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: Option<String>,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional: Option<String>,
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: Option<String>,
}

#[derive(Deserialize, Debug)]
struct Types3 {
    #[serde(rename = "$value", default)]
    types: Vec<TypeDef3>,
}

#[derive(Deserialize, Debug)]
struct Named {
    #[serde(rename = "@name")]
    _name: String,
}

#[derive(Deserialize, Debug)]
struct EnumType3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Item", default)]
    items: Vec<RawItem>,
}

/// Every FMI 3 type definition element (only the enumerations are used; the others are named
/// so that a description holding them parses).
#[allow(dead_code, clippy::enum_variant_names)]
#[derive(Deserialize, Debug)]
enum TypeDef3 {
    Float32Type(Named),
    Float64Type(Named),
    Int8Type(Named),
    UInt8Type(Named),
    Int16Type(Named),
    UInt16Type(Named),
    Int32Type(Named),
    UInt32Type(Named),
    Int64Type(Named),
    UInt64Type(Named),
    BooleanType(Named),
    StringType(Named),
    BinaryType(Named),
    EnumerationType(EnumType3),
    ClockType(Named),
}

#[derive(Deserialize, Debug)]
struct Vars3 {
    #[serde(rename = "$value", default)]
    vars: Vec<Var3>,
}

#[derive(Deserialize, Debug)]
struct Dimension {}

#[derive(Deserialize, Debug)]
struct StartValue {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Deserialize, Debug)]
struct V3 {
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
    derivative: Option<u32>,
    #[serde(rename = "@intermediateUpdate")]
    intermediate_update: Option<String>,
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<Dimension>,
    #[serde(rename = "Start", default)]
    starts: Vec<StartValue>,
}

#[derive(Deserialize, Debug)]
enum Var3 {
    Float32(V3),
    Float64(V3),
    Int8(V3),
    UInt8(V3),
    Int16(V3),
    UInt16(V3),
    Int32(V3),
    UInt32(V3),
    Int64(V3),
    UInt64(V3),
    Boolean(V3),
    String(V3),
    Binary(serde::de::IgnoredAny),
    Clock(serde::de::IgnoredAny),
    Enumeration(V3),
}

#[derive(Deserialize, Debug)]
struct Structure3 {
    #[serde(rename = "$value", default)]
    items: Vec<Unknown3>,
}

#[derive(Deserialize, Debug)]
struct U3 {
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

#[allow(dead_code)]
#[derive(Deserialize, Debug)]
enum Unknown3 {
    Output(U3),
    ContinuousStateDerivative(U3),
    ClockedState(U3),
    InitialUnknown(U3),
    EventIndicator(U3),
}

fn bad(m: String) -> ImportError {
    ImportError::Description(m)
}

/// What FMI 3 says beyond the FMI 2 form.
pub(super) struct Extra3 {
    /// Each scalar's FMI 3 type by value reference.
    pub types: BTreeMap<u32, String>,
    /// The scalars marked intermediateUpdate="true", where the Co-Simulation interface provides
    /// intermediate update.
    pub intermediate: std::collections::BTreeSet<u32>,
}

/// The FMI 3 description `xml` in FMI 2 raw form, and what FMI 3 adds.
pub(super) fn read(xml: &str) -> Result<(RawMd, Extra3), ImportError> {
    let md: Md3 = quick_xml::de::from_str(xml)
        .map_err(|e| bad(format!("not a valid FMI 3.0 model description: {e}")))?;
    let mut types = BTreeMap::new();
    let mut intermediate = std::collections::BTreeSet::new();
    let provides = md
        .co_simulation
        .as_ref()
        .is_some_and(|c| matches!(c.intermediate_update.as_deref(), Some("true" | "1")));
    let mut index = BTreeMap::new(); // vr -> 1-based index among the kept variables
    let mut kept = Vec::new();
    for v in md.variables.map(|v| v.vars).unwrap_or_default() {
        let (ty, v) = match v {
            Var3::Float32(v) => ("Float32", v),
            Var3::Float64(v) => ("Float64", v),
            Var3::Int8(v) => ("Int8", v),
            Var3::UInt8(v) => ("UInt8", v),
            Var3::Int16(v) => ("Int16", v),
            Var3::UInt16(v) => ("UInt16", v),
            Var3::Int32(v) => ("Int32", v),
            Var3::UInt32(v) => ("UInt32", v),
            Var3::Int64(v) => ("Int64", v),
            Var3::UInt64(v) => ("UInt64", v),
            Var3::Boolean(v) => ("Boolean", v),
            Var3::String(v) => ("String", v),
            Var3::Enumeration(v) => ("Enumeration", v),
            Var3::Binary(_) | Var3::Clock(_) => continue,
        };
        if !v.dimensions.is_empty() {
            continue;
        }
        if index.insert(v.vr, kept.len() + 1).is_some() {
            return Err(bad(format!(
                "{ty} '{}': valueReference {} is used twice",
                v.name, v.vr
            )));
        }
        types.insert(v.vr, ty.to_string());
        if provides && matches!(v.intermediate_update.as_deref(), Some("true" | "1")) {
            intermediate.insert(v.vr);
        }
        kept.push((ty, v));
    }
    let mut vars = Vec::with_capacity(kept.len());
    for (ty, v) in kept {
        let derivative = match v.derivative {
            None => None,
            Some(s) => Some(*index.get(&s).ok_or_else(|| {
                bad(format!(
                    "{ty} '{}': derivative=\"{s}\" is not the value reference of a scalar",
                    v.name
                ))
            })?),
        };
        let start = v
            .start
            .or_else(|| v.starts.into_iter().next().map(|s| s.value));
        let t = RawType {
            start,
            unit: v.unit,
            display_unit: v.display_unit,
            declared_type: v.declared_type,
            min: v.min,
            max: v.max,
            derivative,
        };
        let slot = |k: &str| (k == ty).then_some(());
        let real = matches!(ty, "Float32" | "Float64");
        let integer = ty.contains("Int");
        vars.push(RawVar {
            name: v.name,
            vr: v.vr,
            description: v.description,
            causality: v.causality,
            variability: v.variability,
            initial: v.initial,
            real: real.then(|| t.clone()),
            integer: integer.then(|| t.clone()),
            boolean: slot("Boolean").map(|_| t.clone()),
            string: slot("String").map(|_| t.clone()),
            enumeration: slot("Enumeration").map(|_| t),
        });
    }
    let unknown = |u: &U3, list: &str| -> Result<Option<RawUnknown>, ImportError> {
        let Some(&i) = index.get(&u.vr) else {
            // An array, Binary or Clock output: not imported.
            return Ok(None);
        };
        let dependencies = match &u.dependencies {
            None => None,
            Some(text) => {
                let mut out = Vec::new();
                for d in text.split_whitespace() {
                    let k = d
                        .parse::<u32>()
                        .ok()
                        .and_then(|vr| index.get(&vr))
                        .ok_or_else(|| {
                            bad(format!(
                                "ModelStructure/{list} valueReference {}: dependency '{d}' is not the value reference of a scalar",
                                u.vr
                            ))
                        })?;
                    out.push(k.to_string());
                }
                Some(out.join(" "))
            }
        };
        Ok(Some(RawUnknown {
            index: i,
            dependencies,
        }))
    };
    let (mut outputs, mut initial, mut indicators) = (Vec::new(), Vec::new(), 0);
    for item in md.structure.map(|s| s.items).unwrap_or_default() {
        match item {
            Unknown3::Output(u) => outputs.extend(unknown(&u, "Output")?),
            Unknown3::InitialUnknown(u) => initial.extend(unknown(&u, "InitialUnknown")?),
            Unknown3::EventIndicator(_) => indicators += 1,
            Unknown3::ContinuousStateDerivative(_) | Unknown3::ClockedState(_) => {}
        }
    }
    let enums = md
        .types
        .map(|t| t.types)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|t| match t {
            TypeDef3::EnumerationType(e) => Some(RawSimpleType {
                name: e.name,
                enumeration: Some(RawEnum { items: e.items }),
            }),
            _ => None,
        })
        .collect();
    let raw = RawMd {
        // Validated as the FMI 2 form; the caller puts the real version back.
        fmi_version: "2.0".into(),
        model_name: md.model_name,
        guid: md.token,
        description: md.description,
        event_indicators: Some(indicators),
        model_exchange: md.model_exchange.map(|m| RawMe {
            model_identifier: m.model_identifier,
            get_set_state: None,
            directional: m.directional,
        }),
        co_simulation: md.co_simulation.map(|c| RawCs {
            model_identifier: c.model_identifier,
            variable_step: c.variable_step,
            interpolate_inputs: None,
            max_output_derivative_order: c.max_output_derivative_order,
            get_set_state: c.get_set_state,
            serialize_state: c.serialize_state,
            directional: c.directional,
        }),
        units: md.units,
        types: Some(RawTypes { types: enums }),
        default_experiment: md.default_experiment,
        variables: Some(RawVars { vars }),
        structure: Some(RawStructure {
            outputs: Some(RawUnknowns { unknowns: outputs }),
            initial_unknowns: Some(RawUnknowns { unknowns: initial }),
        }),
    };
    if !md.fmi_version.starts_with("3.") {
        return Err(bad(format!("fmiVersion=\"{}\" is not 3.x", md.fmi_version)));
    }
    Ok((
        raw,
        Extra3 {
            types,
            intermediate,
        },
    ))
}
