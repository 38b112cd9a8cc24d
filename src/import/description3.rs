//! An FMI 3.0 modelDescription.xml, read into the FMI 2.0 raw form that description.rs
//! validates (one set of checks for both versions): the typed variable elements as Real,
//! Integer, Boolean, String, Binary and Enumeration; value references in ModelStructure and
//! `derivative` turned into FMI 2 indices; each variable's FMI 3 type kept for the typed
//! fmi3Get/Set calls. Real arrays become one scalar per element (`y[1]`, `A[2,3]`, given value
//! references of their own, [`ELEMENT_VR`] up), sized by their fixed dimensions or by the start
//! values of the structural parameters they name; structural parameters are read as
//! parameters (and listed, with the arrays they size). Arrays of other types are left out;
//! clocks are refused.

use super::raw_description::{
    Array3, RawCs, RawDefault, RawEnum, RawItem, RawMd, RawMe, RawRealType, RawSimpleType,
    RawStructure, RawType, RawTypes, RawUnits, RawUnknown, RawUnknowns, RawVar, RawVars,
};
use crate::error::ImportError;
use crate::fmi_schema::xs_flag;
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
    #[serde(rename = "ScheduledExecution")]
    scheduled_execution: Option<serde::de::IgnoredAny>,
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
    #[serde(rename = "@hasEventMode")]
    event_mode: Option<String>,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    early_return: Option<String>,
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

/// A Float32Type or Float64Type: its unit and display unit, which the variables declaring it
/// as their type take.
#[derive(Deserialize, Debug)]
struct FloatType3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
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
    Float32Type(FloatType3),
    Float64Type(FloatType3),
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
struct Dimension {
    #[serde(rename = "@start")]
    start: Option<u64>,
    #[serde(rename = "@valueReference")]
    vr: Option<u32>,
}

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
struct Clock3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@intervalVariability")]
    interval_variability: Option<String>,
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
    Binary(V3),
    Clock(Clock3),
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

/// The element names of FMI 3.0's variable types.
const VARIABLE_TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Clock",
    "Enumeration",
];

/// The first child of ModelVariables that is not a variable type: its tag and name attribute.
fn unknown_variable_element(xml: &str) -> Option<(String, String)> {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut depth_in_vars: Option<usize> = None;
    let mut depth = 0usize;
    loop {
        let (e, empty) = match r.read_event().ok()? {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                if depth_in_vars.is_some_and(|d| depth < d) {
                    return None;
                }
                continue;
            }
            Event::Eof => return None,
            _ => continue,
        };
        let tag = e.name().as_ref().to_string();
        if depth_in_vars == Some(depth) && !VARIABLE_TYPES.contains(&tag.as_str()) {
            let name = e
                .attributes()
                .flatten()
                .find(|a| a.key.as_ref() == "name")
                .map(|a| a.value.to_string())
                .unwrap_or_else(|| "(no name)".into());
            return Some((tag, name));
        }
        if !empty {
            depth += 1;
            if tag == "ModelVariables" {
                depth_in_vars = Some(depth);
            }
        }
    }
}

/// The size of one of `name`'s dimensions: its start, or the start of the structural parameter
/// its valueReference names.
fn dimension(
    ty: &str,
    name: &str,
    d: &Dimension,
    sizes: &BTreeMap<u32, (String, Option<u64>)>,
) -> Result<usize, ImportError> {
    let n = match (d.start, d.vr) {
        (Some(n), _) => n,
        (None, Some(vr)) => match sizes.get(&vr) {
            Some((_, Some(n))) => *n,
            Some((c, None)) => {
                return Err(bad(format!(
                    "{ty} '{name}': its Dimension's size, the {c} of valueReference {vr}, has no start value"
                )));
            }
            None => {
                return Err(bad(format!(
                    "{ty} '{name}': its Dimension refers to valueReference {vr}, which is no integer variable of the description"
                )));
            }
        },
        (None, None) => {
            return Err(bad(format!(
                "{ty} '{name}': a Dimension with neither start nor valueReference"
            )));
        }
    };
    usize::try_from(n)
        .ok()
        .filter(|&n| n <= 1 << 20)
        .ok_or_else(|| {
            bad(format!(
                "{ty} '{name}': dimension {n} is too large to import"
            ))
        })
}

/// Element `k` of an array of `shape` (row-major) as 1-based indices: "2" or "1,3".
fn element_label(shape: &[usize], k: usize) -> String {
    let mut rest = k;
    let mut idx = vec![0; shape.len()];
    for (i, &n) in shape.iter().enumerate().rev() {
        idx[i] = rest % n.max(1) + 1;
        rest /= n.max(1);
    }
    idx.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(",")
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
    /// The array elements imported as scalars: their value reference (one of their own, from
    /// [`ELEMENT_VR`] up) -> (the array's value reference, the element's index, the array's
    /// length).
    pub elements: BTreeMap<u32, (u32, usize, usize)>,
    /// The arrays imported, by name.
    pub arrays: BTreeMap<String, Array3>,
    /// The structural parameters by value reference, with the arrays they size.
    pub structural: BTreeMap<u32, Vec<String>>,
}

/// The first value reference given to an array element imported as a scalar (above any an FMU
/// is likely to use; a description that uses one this high is refused).
pub const ELEMENT_VR: u32 = 0xC000_0000;

/// The FMI 3 description `xml` in FMI 2 raw form, and what FMI 3 adds.
pub(super) fn read(xml: &str) -> Result<(RawMd, Extra3), ImportError> {
    let md: Md3 = quick_xml::de::from_str(xml).map_err(|e| {
        bad(match unknown_variable_element(xml) {
            Some((tag, name)) => format!(
                "variable '{name}' is a <{tag}>, which is no FMI 3.0 variable type (expected one of {})",
                VARIABLE_TYPES.join(", ")
            ),
            None => format!("not a valid FMI 3.0 model description: {e}"),
        })
    })?;
    let mut types = BTreeMap::new();
    let mut intermediate = std::collections::BTreeSet::new();
    let provides = md
        .co_simulation
        .as_ref()
        .is_some_and(|c| xs_flag(c.intermediate_update.as_deref()));
    // vr -> 1-based indices among the kept variables (an array's: one per element)
    let mut index: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
    let mut kept = Vec::new();
    let mut elements = BTreeMap::new();
    let mut arrays = BTreeMap::new();
    let mut structural: BTreeMap<u32, Vec<String>> = BTreeMap::new();
    let all = md.variables.map(|v| v.vars).unwrap_or_default();
    let clocks: Vec<&Clock3> = all
        .iter()
        .filter_map(|v| match v {
            Var3::Clock(c) => Some(c),
            _ => None,
        })
        .collect();
    if let Some(c) = clocks.first() {
        let kind = c.interval_variability.as_deref().unwrap_or("(none given)");
        let only_scheduled = md.scheduled_execution.is_some()
            && md.co_simulation.is_none()
            && md.model_exchange.is_none();
        return Err(bad(format!(
            "Clock '{}' (valueReference {}, intervalVariability=\"{kind}\"){}: this importer \
             does not activate clocks, of any kind ({} clocks in all){}",
            c.name,
            c.vr,
            match kind {
                "constant" | "fixed" | "calculated" | "tunable" | "changing" | "countdown" => {
                    ", a time-based clock"
                }
                "triggered" => ", a triggered clock",
                _ => "",
            },
            clocks.len(),
            if only_scheduled {
                "; the FMU offers only Scheduled Execution, which it does not run either"
            } else {
                ""
            }
        )));
    }
    // The integer start values by value reference: what a Dimension's valueReference names.
    let sizes: BTreeMap<u32, (String, Option<u64>)> = all
        .iter()
        .filter_map(|v| match v {
            Var3::Int8(v)
            | Var3::UInt8(v)
            | Var3::Int16(v)
            | Var3::UInt16(v)
            | Var3::Int32(v)
            | Var3::UInt32(v)
            | Var3::Int64(v)
            | Var3::UInt64(v) => Some((
                v.vr,
                (
                    v.causality.clone().unwrap_or_default(),
                    v.start.as_deref().and_then(|s| s.trim().parse().ok()),
                ),
            )),
            _ => None,
        })
        .collect();
    for v in all {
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
            Var3::Binary(v) => ("Binary", v),
            Var3::Clock(_) => continue,
        };
        if v.vr >= ELEMENT_VR {
            return Err(bad(format!(
                "{ty} '{}': valueReference {} is in the range this importer gives array elements",
                v.name, v.vr
            )));
        }
        if index.contains_key(&v.vr) {
            return Err(bad(format!(
                "{ty} '{}': valueReference {} is used twice",
                v.name, v.vr
            )));
        }
        if provides && xs_flag(v.intermediate_update.as_deref()) {
            intermediate.insert(v.vr);
        }
        if v.dimensions.is_empty() {
            index.insert(v.vr, vec![kept.len() + 1]);
            types.insert(v.vr, ty.to_string());
            kept.push((ty, v, None));
            continue;
        }
        if !matches!(ty, "Float32" | "Float64") {
            // Arrays of other types: not imported (this importer records Real arrays).
            continue;
        }
        let shape = v
            .dimensions
            .iter()
            .map(|d| dimension(ty, &v.name, d, &sizes))
            .collect::<Result<Vec<usize>, _>>()?;
        let len = shape
            .iter()
            .try_fold(1usize, |a, &n| a.checked_mul(n))
            .filter(|&n| n <= 1 << 20)
            .ok_or_else(|| {
                bad(format!(
                    "{ty} '{}': an array of {shape:?} elements is too large to import (at most {})",
                    v.name,
                    1 << 20
                ))
            })?;
        let starts: Vec<String> = v
            .start
            .as_deref()
            .map(|s| s.split_whitespace().map(str::to_string).collect())
            .unwrap_or_default();
        if !starts.is_empty() && starts.len() != len {
            return Err(bad(format!(
                "{ty} '{}': {} start values for an array of {len} elements (dimensions {:?})",
                v.name,
                starts.len(),
                shape
            )));
        }
        if elements.len() + len > 1 << 24 {
            return Err(bad(format!(
                "{ty} '{}': more than {} array elements in all, too many to import",
                v.name,
                1 << 24
            )));
        }
        for d in &v.dimensions {
            if let (None, Some(vr)) = (d.start, d.vr) {
                let sized = structural.entry(vr).or_default();
                if !sized.contains(&v.name) {
                    sized.push(v.name.clone());
                }
            }
        }
        let mut names = Vec::with_capacity(len);
        let mut idx = Vec::with_capacity(len);
        for k in 0..len {
            let evr = ELEMENT_VR + elements.len() as u32;
            elements.insert(evr, (v.vr, k, len));
            types.insert(evr, ty.to_string());
            idx.push(kept.len() + 1);
            let element = V3 {
                name: {
                    names.push(format!("{}[{}]", v.name, element_label(&shape, k)));
                    names[k].clone()
                },
                vr: evr,
                description: v.description.clone(),
                causality: v.causality.clone(),
                variability: v.variability.clone(),
                initial: v.initial.clone(),
                start: starts.get(k).cloned(),
                unit: v.unit.clone(),
                display_unit: v.display_unit.clone(),
                declared_type: v.declared_type.clone(),
                min: v.min.clone(),
                max: v.max.clone(),
                derivative: None,
                intermediate_update: None,
                dimensions: Vec::new(),
                starts: Vec::new(),
            };
            kept.push((ty, element, v.derivative.map(|d| (d, k))));
        }
        index.insert(v.vr, idx);
        // The array's own type: what its whole-array Get and Set call.
        types.insert(v.vr, ty.to_string());
        arrays.insert(
            v.name.clone(),
            Array3 {
                ty: ty.to_string(),
                shape,
                elements: names,
            },
        );
    }
    let mut vars = Vec::with_capacity(kept.len());
    for (ty, v, of_array) in kept {
        // A scalar's state, or an array element's: the same element of the state array.
        let (target, k) = match (v.derivative, of_array) {
            (Some(d), _) => (Some(d), 0),
            (None, Some((d, k))) => (Some(d), k),
            (None, None) => (None, 0),
        };
        let derivative = match target {
            None => None,
            Some(s) => Some(*index.get(&s).and_then(|i| i.get(k)).ok_or_else(|| {
                bad(format!(
                    "{ty} '{}': derivative=\"{s}\" is not the value reference of a variable of its shape",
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
        // A structural parameter (an array's size) is read as a parameter (this importer keeps
        // the sizes the description starts with).
        let causality = v.causality.map(|c| {
            if c == "structuralParameter" {
                structural.entry(v.vr).or_default();
                "parameter".to_string()
            } else {
                c
            }
        });
        vars.push(RawVar {
            name: v.name,
            vr: v.vr,
            description: v.description,
            causality,
            variability: v.variability,
            initial: v.initial,
            real: real.then(|| t.clone()),
            integer: integer.then(|| t.clone()),
            boolean: slot("Boolean").map(|_| t.clone()),
            string: slot("String").map(|_| t.clone()),
            enumeration: slot("Enumeration").map(|_| t.clone()),
            binary: slot("Binary").map(|_| t),
        });
    }
    let unknown = |u: &U3, list: &str| -> Result<Vec<RawUnknown>, ImportError> {
        let Some(is) = index.get(&u.vr) else {
            // A Binary or Clock output, or an array not imported: not imported.
            return Ok(Vec::new());
        };
        let dependencies = match &u.dependencies {
            None => None,
            Some(text) => {
                let mut out = Vec::new();
                for d in text.split_whitespace() {
                    let ks = d
                        .parse::<u32>()
                        .ok()
                        .and_then(|vr| index.get(&vr))
                        .ok_or_else(|| {
                            bad(format!(
                                "ModelStructure/{list} valueReference {}: dependency '{d}' is not the value reference of a variable",
                                u.vr
                            ))
                        })?;
                    out.extend(ks.iter().map(|k| k.to_string()));
                }
                Some(out.join(" "))
            }
        };
        Ok(is
            .iter()
            .map(|&i| RawUnknown {
                index: i,
                dependencies: dependencies.clone(),
            })
            .collect::<Vec<_>>())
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
                real: None,
            }),
            TypeDef3::Float32Type(f) | TypeDef3::Float64Type(f) => Some(RawSimpleType {
                name: f.name,
                enumeration: None,
                real: Some(RawRealType {
                    unit: f.unit,
                    display_unit: f.display_unit,
                }),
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
            event_mode: c.event_mode,
            early_return: c.early_return,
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
            elements,
            arrays,
            structural,
        },
    ))
}
