//! The FMI 3.0 modelDescription.xml of an FMU, from the same variable table as the FMI 2.0 one:
//! the same value references, the FMI 2 GUID as the instantiation token (one content hash for
//! both), Float64 arrays beside the scalars, the intermediate-update variables marked.

use crate::fmi::Described;
use crate::fmi::description::{
    document, enum_items, fmt_real, log_categories_and_experiment, push_bounds, root,
    unit_definitions, variable_start,
};
use crate::fmi::variables::{ArrayDef, Causality, Initial, ModelInfo, VarDef, VarType};
use quick_xml::events::{BytesEnd, BytesStart, Event};

/// The value reference of array `k` of `info` (after the scalars').
pub fn array_vr(info: &ModelInfo, k: usize) -> u32 {
    (info.variables.len() + k) as u32
}

/// The value reference of the independent variable `time` (FMI 3 requires one; after the
/// arrays).
pub fn time_vr(info: &ModelInfo) -> u32 {
    (info.variables.len() + info.arrays.len()) as u32
}

use crate::fmi_schema::xs_text as flag;

/// FMI 3 type element name of a scalar.
fn tag(ty: &VarType) -> &'static str {
    ty.name(crate::fmi_schema::api::Api::Fmi3)
}

/// The physical quantity a unit measures, where it has a common name (the Float64Type's
/// quantity, and its name when the quantity alone names it).
fn quantity(unit: &str) -> Option<&'static str> {
    Some(match unit {
        "1" => "Dimensionless",
        "m" => "Length",
        "m2" => "Area",
        "s" => "Time",
        "m/s" => "Velocity",
        "m/s2" => "Acceleration",
        "rad" => "Angle",
        "rad/s" => "AngularVelocity",
        "rad/s2" => "AngularAcceleration",
        "kg" => "Mass",
        "kg.m2" => "MomentOfInertia",
        "kg/m3" => "Density",
        "N" => "Force",
        "N/s" => "ForceRate",
        "N.m" => "Torque",
        "W" => "Power",
        "J" => "Energy",
        "1/s" => "Frequency",
        _ => return None,
    })
}

/// The Float64Type of a unit and display unit: one per pair, named by its quantity (or by the
/// unit where it has no common name), with the display unit after a dot ("Angle.deg").
/// Variables declare units through these types, as the Reference FMUs do: FMI 3 allows a unit
/// on the variable too, but some importers (rust-fmi's) read only the type's.
fn float_type_name(unit: &str, display: Option<&str>) -> String {
    let base = quantity(unit).map_or_else(|| unit.to_string(), str::to_string);
    match display {
        Some(d) => format!("{base}.{d}"),
        None => base,
    }
}

/// Every (unit, display unit) pair of the Float64 variables, arrays and time, in first use order.
fn float_types(info: &ModelInfo) -> Vec<(String, Option<&'static str>)> {
    let mut out: Vec<(String, Option<&'static str>)> = Vec::new();
    let mut add = |u: &str, d: Option<&'static str>| {
        if !out.iter().any(|(ou, od)| ou == u && *od == d) {
            out.push((u.to_string(), d));
        }
    };
    for v in &info.variables {
        if let (VarType::Real, Some(u)) = (&v.ty, &v.unit) {
            add(u, v.display_unit);
        }
    }
    if info.units.iter().any(|u| u.name == "s") {
        add("s", None);
    }
    out
}

fn start_text(v: &VarDef) -> String {
    match (&v.ty, &v.start) {
        (VarType::Real, val) => fmt_real(val.real()),
        (VarType::Boolean, val) => val.boolean().to_string(),
        (VarType::String, val) => val.text().to_string(),
        (_, val) => val.integer().to_string(),
    }
}

/// The FMI 3 model description of `d`.
pub fn model_description(d: &Described) -> String {
    document(|emit| body(emit, d, true))
}

/// The description without the array variables (every value still has its scalar; time keeps
/// its value reference), for masters that read an array as one value (rust-fmi's fmi-sim 0.7
/// asks fmi3GetFloat64 for one value per array).
pub fn model_description_scalars(d: &Described) -> String {
    document(|emit| body(emit, d, false))
}

fn body(emit: &mut dyn FnMut(Event), d: &Described, with_arrays: bool) {
    let info = &d.info;
    let arrays = if with_arrays { &info.arrays[..] } else { &[] };
    emit(Event::Start(root(
        info,
        "3.0",
        ("instantiationToken", d.guid.as_str()),
    )));
    interfaces(emit, info);
    if !info.units.is_empty() {
        unit_definitions(emit, info);
    }
    type_definitions(emit, info);
    log_categories_and_experiment(emit, info);
    emit(Event::Start(BytesStart::new("ModelVariables")));
    scalar_variables(emit, info);
    array_variables(emit, info, arrays);
    time_variable(emit, info);
    emit(Event::End(BytesEnd::new("ModelVariables")));
    emit(Event::Start(BytesStart::new("ModelStructure")));
    model_structure(emit, info, arrays);
    emit(Event::End(BytesEnd::new("ModelStructure")));
    emit(Event::End(BytesEnd::new("fmiModelDescription")));
}

/// The ModelExchange (where the model offers it) and CoSimulation elements.
fn interfaces(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    let common = |e: &mut BytesStart, directional: bool| {
        e.push_attribute(("modelIdentifier", info.model_identifier));
        e.push_attribute(("needsExecutionTool", "false"));
        e.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
        e.push_attribute(("canGetAndSetFMUState", "true"));
        e.push_attribute(("canSerializeFMUState", "true"));
        e.push_attribute(("providesDirectionalDerivatives", flag(directional)));
        e.push_attribute(("providesAdjointDerivatives", flag(directional)));
    };
    if info.model_exchange {
        let mut me = BytesStart::new("ModelExchange");
        common(&mut me, true);
        me.push_attribute(("needsCompletedIntegratorStep", "false"));
        emit(Event::Empty(me));
    }
    let mut cs = BytesStart::new("CoSimulation");
    common(&mut cs, info.provides_directional_derivative);
    let order = info.max_output_derivative_order.to_string();
    cs.push_attribute(("canHandleVariableCommunicationStepSize", "true"));
    cs.push_attribute(("maxOutputDerivativeOrder", order.as_str()));
    cs.push_attribute((
        "providesIntermediateUpdate",
        flag(!info.intermediate.is_empty()),
    ));
    cs.push_attribute(("mightReturnEarlyFromDoStep", flag(info.returns_early)));
    cs.push_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"));
    cs.push_attribute(("hasEventMode", "false"));
    emit(Event::Empty(cs));
}

/// The TypeDefinitions: a Float64Type per unit and display unit, the enumerations.
fn type_definitions(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    let floats = float_types(info);
    if !info.enums.is_empty() || !floats.is_empty() {
        emit(Event::Start(BytesStart::new("TypeDefinitions")));
        for (u, d) in &floats {
            let mut ft = BytesStart::new("Float64Type");
            let name = float_type_name(u, *d);
            ft.push_attribute(("name", name.as_str()));
            if let Some(q) = quantity(u) {
                ft.push_attribute(("quantity", q));
            }
            ft.push_attribute(("unit", u.as_str()));
            if let Some(d) = d {
                ft.push_attribute(("displayUnit", *d));
            }
            emit(Event::Empty(ft));
        }
        for t in &info.enums {
            let mut st = BytesStart::new("EnumerationType");
            st.push_attribute(("name", t.name));
            emit(Event::Start(st));
            enum_items(emit, &t.items);
            emit(Event::End(BytesEnd::new("EnumerationType")));
        }
        emit(Event::End(BytesEnd::new("TypeDefinitions")));
    }
}

/// Every scalar variable, by value reference.
fn scalar_variables(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    let intermediate = |i: usize| info.intermediate.contains(&i);
    for (vr, v) in info.variables.iter().enumerate() {
        let mut e = variable_start(tag(&v.ty), v, vr);
        if intermediate(vr) {
            e.push_attribute(("intermediateUpdate", "true"));
        }
        if let VarType::Enumeration(t) = v.ty {
            e.push_attribute(("declaredType", t));
        }
        let declared = match (&v.ty, &v.unit) {
            (VarType::Real, Some(u)) => Some(float_type_name(u, v.display_unit)),
            _ => None,
        };
        if let Some(t) = &declared {
            e.push_attribute(("declaredType", t.as_str()));
        }
        push_bounds(&mut e, v);
        let start = start_text(v);
        let string_start = v.ty == VarType::String && v.has_start();
        if v.has_start() && !string_start {
            e.push_attribute(("start", start.as_str()));
        }
        let state = v.derivative_of.map(|s| s.to_string());
        if let Some(s) = &state {
            e.push_attribute(("derivative", s.as_str()));
        }
        if string_start {
            emit(Event::Start(e));
            let mut st = BytesStart::new("Start");
            st.push_attribute(("value", start.as_str()));
            emit(Event::Empty(st));
            emit(Event::End(BytesEnd::new("String")));
        } else {
            emit(Event::Empty(e));
        }
    }
}

/// The arrays (each over scalars of its own, at a value reference after them).
fn array_variables(emit: &mut dyn FnMut(Event), info: &ModelInfo, arrays: &[ArrayDef]) {
    let intermediate = |i: usize| info.intermediate.contains(&i);
    for (k, a) in arrays.iter().enumerate() {
        let first = &info.variables[a.elements[0]];
        let mut e = BytesStart::new("Float64");
        let vrs = array_vr(info, k).to_string();
        e.push_attribute(("name", a.name));
        e.push_attribute(("valueReference", vrs.as_str()));
        e.push_attribute(("description", a.description));
        e.push_attribute(("causality", first.causality.as_str()));
        e.push_attribute(("variability", first.variability.as_str()));
        if let Some(i) = first.initial {
            e.push_attribute(("initial", i.as_str()));
        }
        let declared = first
            .unit
            .as_ref()
            .map(|u| float_type_name(u, first.display_unit));
        if let Some(t) = &declared {
            e.push_attribute(("declaredType", t.as_str()));
        }
        if a.elements.iter().all(|&i| intermediate(i)) {
            e.push_attribute(("intermediateUpdate", "true"));
        }
        let starts: Vec<String> = a
            .elements
            .iter()
            .map(|&i| fmt_real(info.variables[i].start.real()))
            .collect();
        let starts = starts.join(" ");
        if first.has_start() {
            e.push_attribute(("start", starts.as_str()));
        }
        emit(Event::Start(e));
        let mut dim = BytesStart::new("Dimension");
        let n = a.elements.len().to_string();
        dim.push_attribute(("start", n.as_str()));
        emit(Event::Empty(dim));
        emit(Event::End(BytesEnd::new("Float64")));
    }
}

/// The independent variable, time, at the value reference after the arrays.
fn time_variable(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    let mut time = BytesStart::new("Float64");
    let tvr = time_vr(info).to_string();
    time.push_attribute(("name", "time"));
    time.push_attribute(("valueReference", tvr.as_str()));
    time.push_attribute(("description", "Simulation time"));
    time.push_attribute(("causality", "independent"));
    time.push_attribute(("variability", "continuous"));
    if info.units.iter().any(|u| u.name == "s") {
        time.push_attribute(("declaredType", "Time"));
    }
    emit(Event::Empty(time));
}

/// The outputs with their dependencies, the state derivatives (Model Exchange) and the initial
/// unknowns.
fn model_structure(emit: &mut dyn FnMut(Event), info: &ModelInfo, arrays: &[ArrayDef]) {
    // (value reference, initial, its direct dependencies) of every output, scalars then arrays.
    let mut outputs: Vec<(u32, Option<Initial>, Vec<usize>)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i as u32, v.initial, v.depends.clone()))
        .collect();
    for (k, a) in arrays.iter().enumerate() {
        let first = &info.variables[a.elements[0]];
        if first.causality == Causality::Output {
            let mut deps: Vec<usize> = a
                .elements
                .iter()
                .flat_map(|&i| info.variables[i].depends.iter().copied())
                .collect();
            deps.sort_unstable();
            deps.dedup();
            outputs.push((array_vr(info, k), first.initial, deps));
        }
    }
    for (vr, _, deps) in &outputs {
        let mut u = BytesStart::new("Output");
        let s = vr.to_string();
        u.push_attribute(("valueReference", s.as_str()));
        let kinds = vec!["dependent"; deps.len()].join(" ");
        let list = crate::fmi_schema::dependencies_text(deps);
        u.push_attribute(("dependencies", list.as_str()));
        if !deps.is_empty() {
            u.push_attribute(("dependenciesKind", kinds.as_str()));
        }
        emit(Event::Empty(u));
    }
    let derivatives: Vec<usize> = if info.model_exchange {
        info.states().iter().map(|&(_, d)| d).collect()
    } else {
        Vec::new()
    };
    for &d in &derivatives {
        let mut u = BytesStart::new("ContinuousStateDerivative");
        let s = d.to_string();
        u.push_attribute(("valueReference", s.as_str()));
        emit(Event::Empty(u));
    }
    let mut initial: Vec<u32> = outputs
        .iter()
        .filter(|(_, init, _)| *init != Some(Initial::Exact))
        .map(|(vr, _, _)| *vr)
        .chain(derivatives.iter().map(|&d| d as u32))
        .collect();
    initial.sort_unstable();
    initial.dedup();
    for vr in initial {
        let mut u = BytesStart::new("InitialUnknown");
        let s = vr.to_string();
        u.push_attribute(("valueReference", s.as_str()));
        emit(Event::Empty(u));
    }
}
