//! The FMI 3.0 reader: modelDescription.xml as quick-xml reads it (the serde forms below), then
//! the typed [`ModelDescription`] built from it and checked: the typed variable elements as
//! Real, Integer, Boolean, String, Binary and Enumeration; value references in ModelStructure
//! and `derivative` turned into variable indices; each variable's FMI 3 type kept for the typed
//! fmi3Get/Set calls. Real arrays become one scalar per element (`y[1]`, `A[2,3]`, given value
//! references of their own, [`ELEMENT_VR`] up), sized by their fixed dimensions or by the start
//! values of the structural parameters they name; structural parameters are read as
//! parameters (and listed, with the arrays they size). Arrays of other types are left out;
//! clocks are refused.

use super::description::{
    Array3, Capabilities, Enumeration, Kind, MeCapabilities, ModelDescription, Output, RealTypes,
    Variable, bad, bound, enumeration, words,
};
use super::xml_shared::{self, RawDefault, RawItem, RawUnits};
use crate::error::ImportError;
use crate::fmi_schema::{Causality, dependencies, xs_flag};
use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet};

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
    #[serde(rename = "@generationTool", default)]
    generation_tool: String,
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

/// The first value reference given to an array element imported as a scalar (above any an FMU
/// is likely to use; a description that uses one this high is refused).
pub const ELEMENT_VR: u32 = 0xC000_0000;

/// The FMI 3.0 description `xml`, typed and checked.
pub(super) fn read(xml: &str) -> Result<ModelDescription, ImportError> {
    let md: Md3 = quick_xml::de::from_str(xml).map_err(|e| {
        bad(match unknown_variable_element(xml) {
            Some((tag, name)) => format!(
                "variable '{name}' is a <{tag}>, which is no FMI 3.0 variable type (expected one of {})",
                VARIABLE_TYPES.join(", ")
            ),
            None => format!("not a valid FMI 3.0 model description: {e}"),
        })
    })?;
    let all = md.variables.map(|v| v.vars).unwrap_or_default();
    refuse_clocks(
        &all,
        md.scheduled_execution.is_some()
            && md.co_simulation.is_none()
            && md.model_exchange.is_none(),
    )?;
    if !md.fmi_version.starts_with("3.") {
        return Err(bad(format!("fmiVersion=\"{}\" is not 3.x", md.fmi_version)));
    }
    let provides = md
        .co_simulation
        .as_ref()
        .is_some_and(|c| xs_flag(c.intermediate_update.as_deref()));
    let sizes = integer_starts(&all);
    let mut found = Found::default();
    for v in all {
        found.add(v, provides, &sizes)?;
    }
    let variables = found.variables()?;
    let (outputs, initial_unknowns, indicators) = structure(md.structure, &found.index)?;
    let (enums, real_types) = type_definitions(md.types);
    let flag = |v: &Option<String>| xs_flag(v.as_deref());
    let types = found.types;
    let description = ModelDescription {
        fmi_version: md.fmi_version,
        model_name: md.model_name,
        guid: md.token,
        description: md.description,
        generation_tool: md.generation_tool,
        cs: md.co_simulation.map(|c| Capabilities {
            model_identifier: c.model_identifier,
            variable_step: flag(&c.variable_step),
            interpolate_inputs: false,
            max_output_derivative_order: c.max_output_derivative_order.unwrap_or(0),
            get_set_state: flag(&c.get_set_state),
            serialize_state: flag(&c.serialize_state),
            directional_derivative: flag(&c.directional),
            event_mode: flag(&c.event_mode),
            early_return: flag(&c.early_return),
        }),
        me: md.model_exchange.map(|m| MeCapabilities {
            model_identifier: m.model_identifier,
            get_set_state: flag(&m.get_set_state),
            directional_derivative: flag(&m.directional),
        }),
        event_indicators: indicators,
        units: xml_shared::units(md.units),
        enums,
        default: xml_shared::default_experiment(md.default_experiment),
        variables,
        outputs,
        initial_unknowns,
        fmi3_intermediate: found.intermediate,
        fmi3_elements: found.elements,
        fmi3_arrays: found.arrays,
        fmi3_structural: found.structural,
        fmi3_types: BTreeMap::new(),
    };
    let element = |v: &Variable| {
        let ty = types.get(&v.vr).map_or("variable", String::as_str);
        format!("{ty} '{}'", v.name)
    };
    let mut checked = description.checked(&real_types, element)?;
    checked.fmi3_types = types;
    Ok(checked)
}

/// A clock anywhere among the variables refused by name, with its kind (this importer
/// activates none).
fn refuse_clocks(all: &[Var3], only_scheduled: bool) -> Result<(), ImportError> {
    let clocks: Vec<&Clock3> = all
        .iter()
        .filter_map(|v| match v {
            Var3::Clock(c) => Some(c),
            _ => None,
        })
        .collect();
    let Some(c) = clocks.first() else {
        return Ok(());
    };
    let kind = c.interval_variability.as_deref().unwrap_or("(none given)");
    Err(bad(format!(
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
    )))
}

/// The integer variables' causality and start value by value reference: what a Dimension's
/// valueReference names.
fn integer_starts(all: &[Var3]) -> BTreeMap<u32, (String, Option<u64>)> {
    all.iter()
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
        .collect()
}

/// A variable element's FMI 3 type and its attributes (None for a clock).
fn typed(v: Var3) -> Option<(&'static str, V3)> {
    Some(match v {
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
        Var3::Clock(_) => return None,
    })
}

/// A scalar as it is imported: its FMI 3 type, its attributes and, for an array element, the
/// array's derivative target and the element's index.
type Kept = (&'static str, V3, Option<(u32, usize)>);

/// The variables as they are imported (an array as one scalar per element), and what FMI 3
/// says beyond FMI 2.
#[derive(Default)]
struct Found {
    kept: Vec<Kept>,
    /// Each value reference's 0-based indices among `kept` (an array's: one per element).
    index: BTreeMap<u32, Vec<usize>>,
    /// Each scalar's FMI 3 type by value reference.
    types: BTreeMap<u32, String>,
    /// The scalars marked intermediateUpdate="true", where the Co-Simulation interface provides
    /// intermediate update.
    intermediate: BTreeSet<u32>,
    /// The array elements imported as scalars: their value reference (one of their own, from
    /// [`ELEMENT_VR`] up) -> (the array's value reference, the element's index, the array's
    /// length).
    elements: BTreeMap<u32, (u32, usize, usize)>,
    /// The arrays imported, by name.
    arrays: BTreeMap<String, Array3>,
    /// The structural parameters by value reference, with the arrays they size.
    structural: BTreeMap<u32, Vec<String>>,
}

impl Found {
    /// One variable element: a scalar kept as it is, a Real array as its elements (arrays of
    /// other types are left out; clocks were refused before).
    fn add(
        &mut self,
        v: Var3,
        provides: bool,
        sizes: &BTreeMap<u32, (String, Option<u64>)>,
    ) -> Result<(), ImportError> {
        let Some((ty, v)) = typed(v) else {
            return Ok(());
        };
        if v.vr >= ELEMENT_VR {
            return Err(bad(format!(
                "{ty} '{}': valueReference {} is in the range this importer gives array elements",
                v.name, v.vr
            )));
        }
        if self.index.contains_key(&v.vr) {
            return Err(bad(format!(
                "{ty} '{}': valueReference {} is used twice",
                v.name, v.vr
            )));
        }
        if provides && xs_flag(v.intermediate_update.as_deref()) {
            self.intermediate.insert(v.vr);
        }
        if v.dimensions.is_empty() {
            self.index.insert(v.vr, vec![self.kept.len()]);
            self.types.insert(v.vr, ty.to_string());
            self.kept.push((ty, v, None));
            return Ok(());
        }
        if matches!(ty, "Float32" | "Float64") {
            self.add_array(ty, v, sizes)?;
        }
        Ok(())
    }

    /// A Real array as one scalar per element, `A[2,3]`, each with a value reference of its own.
    fn add_array(
        &mut self,
        ty: &'static str,
        v: V3,
        sizes: &BTreeMap<u32, (String, Option<u64>)>,
    ) -> Result<(), ImportError> {
        let shape = v
            .dimensions
            .iter()
            .map(|d| dimension(ty, &v.name, d, sizes))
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
        if self.elements.len() + len > 1 << 24 {
            return Err(bad(format!(
                "{ty} '{}': more than {} array elements in all, too many to import",
                v.name,
                1 << 24
            )));
        }
        for d in &v.dimensions {
            if let (None, Some(vr)) = (d.start, d.vr) {
                let sized = self.structural.entry(vr).or_default();
                if !sized.contains(&v.name) {
                    sized.push(v.name.clone());
                }
            }
        }
        let mut names = Vec::with_capacity(len);
        let mut idx = Vec::with_capacity(len);
        for k in 0..len {
            let evr = ELEMENT_VR + self.elements.len() as u32;
            self.elements.insert(evr, (v.vr, k, len));
            self.types.insert(evr, ty.to_string());
            idx.push(self.kept.len());
            names.push(format!("{}[{}]", v.name, element_label(&shape, k)));
            let element = V3 {
                name: names[k].clone(),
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
            self.kept.push((ty, element, v.derivative.map(|d| (d, k))));
        }
        self.index.insert(v.vr, idx);
        // The array's own type: what its whole-array Get and Set call.
        self.types.insert(v.vr, ty.to_string());
        self.arrays.insert(
            v.name.clone(),
            Array3 {
                ty: ty.to_string(),
                shape,
                elements: names,
            },
        );
        Ok(())
    }

    /// The kept scalars typed, their derivative value references turned into indices; a
    /// structural parameter becomes a parameter (this importer keeps the sizes the description
    /// starts with).
    fn variables(&mut self) -> Result<Vec<Variable>, ImportError> {
        let mut out = Vec::with_capacity(self.kept.len());
        for (ty, v, of_array) in std::mem::take(&mut self.kept) {
            let where_ = format!("{ty} '{}'", v.name);
            let kind = match ty {
                "Float32" | "Float64" => Kind::Real,
                "Boolean" => Kind::Boolean,
                "String" => Kind::String,
                "Binary" => Kind::Binary,
                "Enumeration" => enumeration(&where_, v.declared_type.as_ref())?,
                _ => Kind::Integer,
            };
            let (causality, variability, initial) = words(
                &where_,
                v.causality.as_deref(),
                v.variability.as_deref(),
                v.initial.as_deref(),
            )?;
            let causality = if causality == Causality::StructuralParameter {
                self.structural.entry(v.vr).or_default();
                Causality::Parameter
            } else {
                causality
            };
            // A scalar's state, or an array element's: the same element of the state array.
            let target = match (v.derivative, of_array) {
                (Some(d), _) => Some((d, 0)),
                (None, Some((d, k))) => Some((d, k)),
                (None, None) => None,
            };
            let derivative = match target {
                None => None,
                Some((s, k)) => Some(*self.index.get(&s).and_then(|i| i.get(k)).ok_or_else(|| {
                    bad(format!(
                        "{where_}: derivative=\"{s}\" is not the value reference of a variable of its shape"
                    ))
                })?),
            };
            out.push(Variable {
                min: bound(&where_, v.min.as_deref(), "min")?,
                max: bound(&where_, v.max.as_deref(), "max")?,
                name: v.name,
                vr: v.vr,
                kind,
                causality,
                variability,
                initial,
                start: v
                    .start
                    .or_else(|| v.starts.into_iter().next().map(|s| s.value)),
                unit: v.unit,
                display_unit: v.display_unit,
                declared_type: v.declared_type,
                description: v.description,
                derivative,
            });
        }
        Ok(out)
    }
}

/// ModelStructure: the outputs (an array's: each element) with their dependencies as indices,
/// the initial unknowns, and the number of event indicators. An unknown that was not imported
/// (a Binary or clock output, an array of integers) is left out.
fn structure(
    s: Option<Structure3>,
    index: &BTreeMap<u32, Vec<usize>>,
) -> Result<(Vec<Output>, Vec<usize>, usize), ImportError> {
    let dependencies_of = |u: &U3, list: &str| -> Result<Option<Vec<usize>>, ImportError> {
        let Some(text) = &u.dependencies else {
            return Ok(None);
        };
        let refused = |d: &str| {
            bad(format!(
                "ModelStructure/{list} valueReference {}: dependency '{d}' is not the value reference of a variable",
                u.vr
            ))
        };
        let mut out = Vec::new();
        for vr in dependencies(text).map_err(|d| refused(&d))? {
            let ks = u32::try_from(vr)
                .ok()
                .and_then(|vr| index.get(&vr))
                .ok_or_else(|| refused(&vr.to_string()))?;
            out.extend(ks);
        }
        Ok(Some(out))
    };
    let (mut outputs, mut initial, mut indicators) = (Vec::new(), Vec::new(), 0);
    for item in s.map(|s| s.items).unwrap_or_default() {
        match item {
            Unknown3::Output(u) => {
                let Some(is) = index.get(&u.vr) else { continue };
                let dependencies = dependencies_of(&u, "Output")?;
                outputs.extend(is.iter().map(|&index| Output {
                    index,
                    dependencies: dependencies.clone(),
                }));
            }
            Unknown3::InitialUnknown(u) => {
                let Some(is) = index.get(&u.vr) else { continue };
                dependencies_of(&u, "InitialUnknown")?;
                initial.extend(is);
            }
            Unknown3::EventIndicator(_) => indicators += 1,
            Unknown3::ContinuousStateDerivative(_) | Unknown3::ClockedState(_) => {}
        }
    }
    Ok((outputs, initial, indicators))
}

/// The enumerations and the Real types' units of TypeDefinitions.
fn type_definitions(types: Option<Types3>) -> (Vec<Enumeration>, RealTypes) {
    let (mut enums, mut reals) = (Vec::new(), RealTypes::new());
    for t in types.map(|t| t.types).unwrap_or_default() {
        match t {
            TypeDef3::EnumerationType(e) => enums.push(Enumeration {
                name: e.name,
                items: e.items.into_iter().map(|i| (i.name, i.value)).collect(),
            }),
            TypeDef3::Float32Type(f) | TypeDef3::Float64Type(f) => {
                reals.insert(f.name, (f.unit, f.display_unit));
            }
            _ => {}
        }
    }
    (enums, reals)
}

/// FMI 3 descriptions through [`ModelDescription::parse`].
#[cfg(test)]
mod tests {
    use crate::import::ModelDescription;

    /// A Co-Simulation FMI 3 description whose variables are `vars`.
    fn md(vars: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="T" instantiationToken="{{1}}">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    {vars}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
        )
    }

    #[test]
    fn arrays_become_one_scalar_per_element_sized_by_their_structural_parameters() {
        let d = ModelDescription::parse(&md(
            r#"<UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2"/>
               <Float64 name="A" valueReference="2" causality="parameter" variability="fixed" start="1 2 3 4 5 6">
                 <Dimension valueReference="1"/><Dimension start="3"/>
               </Float64>"#,
        ))
        .unwrap();
        let names: Vec<&str> = d.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "time", "n", "A[1,1]", "A[1,2]", "A[1,3]", "A[2,1]", "A[2,2]", "A[2,3]"
            ]
        );
        let a23 = &d.variables[7];
        assert_eq!(d.fmi3_elements[&a23.vr], (2, 5, 6));
        assert_eq!(
            a23.start.as_ref().map(|s| s.to_string()).as_deref(),
            Some("6")
        );
    }

    #[test]
    fn messages_name_a_variable_in_fmi3_words() {
        let e = ModelDescription::parse(&md(
            r#"<Float32 name="x" valueReference="3" causality="sideways"/>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float32 'x': unknown causality 'sideways'"),
            "{e}"
        );
        assert!(!e.contains("ScalarVariable"), "{e}");
    }

    #[test]
    fn a_variable_of_an_unknown_type_is_refused_by_its_name() {
        let e = ModelDescription::parse(&md(
            r#"<Float16 name="half" valueReference="3" causality="output"/>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("variable 'half' is a <Float16>") && e.contains("Float64"),
            "{e}"
        );
    }

    #[test]
    fn a_dimension_that_names_nothing_or_the_wrong_count_of_starts_is_refused_by_name() {
        let e = ModelDescription::parse(&md(
            r#"<Float64 name="y" valueReference="5" causality="output"><Dimension valueReference="99"/></Float64>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float64 'y'") && e.contains("valueReference 99"),
            "{e}"
        );
        let e = ModelDescription::parse(&md(
            r#"<Float64 name="u" valueReference="5" causality="input" start="1 2"><Dimension start="3"/></Float64>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("Float64 'u'") && e.contains("2 start values") && e.contains("3 elements"),
            "{e}"
        );
    }
}
