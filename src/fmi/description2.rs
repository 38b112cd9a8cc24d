//! modelDescription.xml from the variable table, and the GUID derived from its content (so a
//! changed interface can never be loaded with a stale binary).

pub(crate) use crate::fmi::description::fmt_real;
use crate::fmi::description::{
    document, enum_items, log_categories_and_experiment, push_bounds, root, unit_definitions,
    variable_start,
};
use crate::fmi::variables::{Causality, Initial, ModelInfo, Value, VarDef, VarType};
use crate::fmi_schema::xs_text as flag;
use quick_xml::events::{BytesEnd, BytesStart, Event};

/// A 128-bit FNV-1a hash of `text`, formatted as a GUID.
pub fn guid_of(text: &str) -> String {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for b in text.as_bytes() {
        h ^= u128::from(*b);
        h = h.wrapping_mul(0x0000000001000000000000000000013B);
    }
    let x = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

/// The model description with its content-derived GUID, and the GUID.
pub fn model_description(info: &ModelInfo) -> (String, String) {
    let body = render(info, "");
    let guid = guid_of(&body);
    (render(info, &guid), guid)
}

fn render(info: &ModelInfo, guid: &str) -> String {
    document(|emit| body(emit, info, guid))
}

fn body(emit: &mut dyn FnMut(Event), info: &ModelInfo, guid: &str) {
    let mut root = root(info, "2.0", ("guid", guid));
    root.push_attribute(("numberOfEventIndicators", "0"));
    emit(Event::Start(root));
    interfaces(emit, info);
    unit_definitions(emit, info);
    type_definitions(emit, info);
    log_categories_and_experiment(emit, info);
    emit(Event::Start(BytesStart::new("ModelVariables")));
    for (vr, v) in info.variables.iter().enumerate() {
        scalar_variable(emit, v, vr);
    }
    emit(Event::End(BytesEnd::new("ModelVariables")));
    emit(Event::Start(BytesStart::new("ModelStructure")));
    model_structure(emit, info);
    emit(Event::End(BytesEnd::new("ModelStructure")));
    emit(Event::End(BytesEnd::new("fmiModelDescription")));
}

/// The ModelExchange (where the model offers it) and CoSimulation elements.
fn interfaces(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    if info.model_exchange {
        let mut me = BytesStart::new("ModelExchange");
        me.push_attribute(("modelIdentifier", info.model_identifier));
        me.push_attribute(("needsExecutionTool", "false"));
        me.push_attribute(("completedIntegratorStepNotNeeded", "true"));
        me.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
        me.push_attribute(("canNotUseMemoryManagementFunctions", "true"));
        me.push_attribute(("canGetAndSetFMUstate", "true"));
        me.push_attribute(("canSerializeFMUstate", "true"));
        me.push_attribute(("providesDirectionalDerivative", "true"));
        emit(Event::Empty(me));
    }

    let mut cs = BytesStart::new("CoSimulation");
    let order = info.max_output_derivative_order.to_string();
    cs.push_attribute(("modelIdentifier", info.model_identifier));
    cs.push_attribute(("needsExecutionTool", "false"));
    cs.push_attribute(("canHandleVariableCommunicationStepSize", "true"));
    cs.push_attribute(("canInterpolateInputs", flag(info.can_interpolate_inputs)));
    cs.push_attribute(("maxOutputDerivativeOrder", order.as_str()));
    cs.push_attribute(("canRunAsynchronuously", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canNotUseMemoryManagementFunctions", "true"));
    cs.push_attribute(("canGetAndSetFMUstate", "true"));
    cs.push_attribute(("canSerializeFMUstate", "true"));
    cs.push_attribute((
        "providesDirectionalDerivative",
        flag(info.provides_directional_derivative),
    ));
    emit(Event::Empty(cs));
}

/// The TypeDefinitions: the enumerations.
fn type_definitions(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    if !info.enums.is_empty() {
        emit(Event::Start(BytesStart::new("TypeDefinitions")));
        for t in &info.enums {
            let mut st = BytesStart::new("SimpleType");
            st.push_attribute(("name", t.name));
            emit(Event::Start(st));
            emit(Event::Start(BytesStart::new("Enumeration")));
            enum_items(emit, &t.items);
            emit(Event::End(BytesEnd::new("Enumeration")));
            emit(Event::End(BytesEnd::new("SimpleType")));
        }
        emit(Event::End(BytesEnd::new("TypeDefinitions")));
    }
}

/// One ScalarVariable (value reference `vr`) and its type element.
fn scalar_variable(emit: &mut dyn FnMut(Event), v: &VarDef, vr: usize) {
    emit(Event::Start(variable_start("ScalarVariable", v, vr)));
    let (tag, start) = match (&v.ty, &v.start) {
        (VarType::Real, Value::Real(x)) => ("Real", fmt_real(*x)),
        (VarType::Integer, val) | (VarType::Enumeration(_), val) => (
            if v.ty == VarType::Integer {
                "Integer"
            } else {
                "Enumeration"
            },
            val.integer().to_string(),
        ),
        (VarType::Boolean, val) => ("Boolean", val.boolean().to_string()),
        (VarType::String, val) => ("String", val.text().to_string()),
        (VarType::Real, val) => ("Real", fmt_real(val.real())),
    };
    let mut te = BytesStart::new(tag);
    if let VarType::Enumeration(t) = v.ty {
        te.push_attribute(("declaredType", t));
    }
    if let Some(u) = &v.unit {
        te.push_attribute(("unit", u.as_str()));
    }
    let state = v.derivative_of.map(|s| (s + 1).to_string());
    if let Some(s) = &state {
        te.push_attribute(("derivative", s.as_str()));
    }
    if let Some(d) = v.display_unit {
        te.push_attribute(("displayUnit", d));
    }
    push_bounds(&mut te, v);
    if v.has_start() {
        te.push_attribute(("start", start.as_str()));
    }
    emit(Event::Empty(te));
    emit(Event::End(BytesEnd::new("ScalarVariable")));
}

/// The outputs with their dependencies, the derivatives and the initial unknowns.
fn model_structure(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    let outputs: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i)
        .collect();
    let derivatives: Vec<usize> = info.states().iter().map(|&(_, d)| d).collect();
    let mut initial: Vec<usize> = outputs
        .iter()
        .copied()
        .filter(|&i| info.variables[i].initial != Some(Initial::Exact))
        .chain(derivatives.iter().copied())
        .collect();
    initial.sort_unstable();
    // Outputs: the inputs each depends on directly. Derivatives and InitialUnknowns: no list,
    // so each may depend on every known (a derivative on every state and input; the trim at
    // initialisation uses every parameter and input).
    for (tag, list, deps) in [
        ("Outputs", &outputs, true),
        ("Derivatives", &derivatives, false),
        ("InitialUnknowns", &initial, false),
    ] {
        if list.is_empty() {
            continue;
        }
        emit(Event::Start(BytesStart::new(tag)));
        for &i in list {
            let mut u = BytesStart::new("Unknown");
            let s = (i + 1).to_string();
            u.push_attribute(("index", s.as_str()));
            if deps {
                let d = &info.variables[i].depends;
                let one_based: Vec<usize> = d.iter().map(|k| k + 1).collect();
                let kinds = vec!["dependent"; d.len()].join(" ");
                let list = crate::fmi_schema::dependencies_text(&one_based);
                u.push_attribute(("dependencies", list.as_str()));
                if !d.is_empty() {
                    u.push_attribute(("dependenciesKind", kinds.as_str()));
                }
            }
            emit(Event::Empty(u));
        }
        emit(Event::End(BytesEnd::new(tag)));
    }
}
