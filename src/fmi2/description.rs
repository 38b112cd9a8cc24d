//! modelDescription.xml from the variable table, and the GUID derived from its content (so a
//! changed interface can never be loaded with a stale binary).

use super::variables::{Causality, Initial, ModelInfo, Value, VarType, Variability};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io::Cursor;

/// A variable's `min` and `max` attributes (as FMI 2 and FMI 3 both write them: a Real's in
/// full precision, an integer's as an integer).
pub(crate) fn push_bounds(e: &mut BytesStart, v: &super::variables::VarDef) {
    let bound = |x: f64| {
        if v.ty == VarType::Real {
            fmt_real(x)
        } else {
            (x as i64).to_string()
        }
    };
    if let Some(m) = v.min {
        e.push_attribute(("min", bound(m).as_str()));
    }
    if let Some(m) = v.max {
        e.push_attribute(("max", bound(m).as_str()));
    }
}

pub(crate) fn fmt_real(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{v:.1}")
    } else {
        format!("{v:?}")
    }
}

pub(crate) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Independent => "independent",
        Causality::Local => "local",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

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
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    let mut emit = |e: Event| {
        // Writing into a Vec cannot fail.
        let _ = w.write_event(e);
    };
    emit(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let mut root = BytesStart::new("fmiModelDescription");
    let version = format!("invsim {}", env!("CARGO_PKG_VERSION"));
    root.push_attribute(("fmiVersion", "2.0"));
    root.push_attribute(("modelName", info.model_name));
    root.push_attribute(("guid", guid));
    root.push_attribute(("description", info.description.as_str()));
    root.push_attribute(("author", "the invsim authors"));
    root.push_attribute(("version", env!("CARGO_PKG_VERSION")));
    root.push_attribute(("copyright", "Copyright (c) 2026 the invsim authors"));
    root.push_attribute(("license", "MIT (documentation/LICENSE.txt)"));
    root.push_attribute(("generationTool", version.as_str()));
    root.push_attribute(("variableNamingConvention", "flat"));
    root.push_attribute(("numberOfEventIndicators", "0"));
    emit(Event::Start(root));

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
    cs.push_attribute((
        "canInterpolateInputs",
        if info.can_interpolate_inputs {
            "true"
        } else {
            "false"
        },
    ));
    cs.push_attribute(("maxOutputDerivativeOrder", order.as_str()));
    cs.push_attribute(("canRunAsynchronuously", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canNotUseMemoryManagementFunctions", "true"));
    cs.push_attribute(("canGetAndSetFMUstate", "true"));
    cs.push_attribute(("canSerializeFMUstate", "true"));
    cs.push_attribute((
        "providesDirectionalDerivative",
        if info.provides_directional_derivative {
            "true"
        } else {
            "false"
        },
    ));
    emit(Event::Empty(cs));

    unit_definitions(&mut emit, info);

    if !info.enums.is_empty() {
        emit(Event::Start(BytesStart::new("TypeDefinitions")));
        for t in &info.enums {
            let mut st = BytesStart::new("SimpleType");
            st.push_attribute(("name", t.name));
            emit(Event::Start(st));
            emit(Event::Start(BytesStart::new("Enumeration")));
            for (i, (name, desc)) in t.items.iter().enumerate() {
                let mut it = BytesStart::new("Item");
                let v = (i + 1).to_string();
                it.push_attribute(("name", name.as_str()));
                it.push_attribute(("value", v.as_str()));
                it.push_attribute(("description", desc.as_str()));
                emit(Event::Empty(it));
            }
            emit(Event::End(BytesEnd::new("Enumeration")));
            emit(Event::End(BytesEnd::new("SimpleType")));
        }
        emit(Event::End(BytesEnd::new("TypeDefinitions")));
    }

    log_categories_and_experiment(&mut emit, info);

    emit(Event::Start(BytesStart::new("ModelVariables")));
    for (vr, v) in info.variables.iter().enumerate() {
        let mut sv = BytesStart::new("ScalarVariable");
        let vrs = vr.to_string();
        sv.push_attribute(("name", v.name.as_str()));
        sv.push_attribute(("valueReference", vrs.as_str()));
        sv.push_attribute(("description", v.description.as_str()));
        sv.push_attribute(("causality", causality(v.causality)));
        sv.push_attribute(("variability", variability(v.variability)));
        if let Some(i) = v.initial {
            sv.push_attribute(("initial", initial(i)));
        }
        emit(Event::Start(sv));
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
    emit(Event::End(BytesEnd::new("ModelVariables")));

    emit(Event::Start(BytesStart::new("ModelStructure")));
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
                let list: Vec<String> = d.iter().map(|k| (k + 1).to_string()).collect();
                let kinds = vec!["dependent"; d.len()].join(" ");
                u.push_attribute(("dependencies", list.join(" ").as_str()));
                if !d.is_empty() {
                    u.push_attribute(("dependenciesKind", kinds.as_str()));
                }
            }
            emit(Event::Empty(u));
        }
        emit(Event::End(BytesEnd::new(tag)));
    }
    emit(Event::End(BytesEnd::new("ModelStructure")));
    emit(Event::End(BytesEnd::new("fmiModelDescription")));
    let mut s = String::from_utf8(w.into_inner().into_inner()).unwrap_or_default();
    s.push('\n');
    s
}

/// UnitDefinitions: each unit with its BaseUnit exponents and display units (the same in FMI 2
/// and FMI 3).
pub(crate) fn unit_definitions(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    emit(Event::Start(BytesStart::new("UnitDefinitions")));
    for u in &info.units {
        let mut e = BytesStart::new("Unit");
        e.push_attribute(("name", u.name.as_str()));
        emit(Event::Start(e));
        let mut b = BytesStart::new("BaseUnit");
        let exps: Vec<(String, &str)> = u
            .dims
            .iter()
            .zip(["kg", "m", "s", "rad"])
            .filter(|(e, _)| **e != 0)
            .map(|(e, n)| (e.to_string(), n))
            .collect();
        for (e, n) in &exps {
            b.push_attribute((*n, e.as_str()));
        }
        emit(Event::Empty(b));
        for (d, f) in &u.display {
            let mut du = BytesStart::new("DisplayUnit");
            let fs = fmt_real(*f);
            du.push_attribute(("name", *d));
            du.push_attribute(("factor", fs.as_str()));
            emit(Event::Empty(du));
        }
        emit(Event::End(BytesEnd::new("Unit")));
    }
    emit(Event::End(BytesEnd::new("UnitDefinitions")));
}

/// LogCategories and DefaultExperiment (the same in FMI 2 and FMI 3).
pub(crate) fn log_categories_and_experiment(emit: &mut dyn FnMut(Event), info: &ModelInfo) {
    emit(Event::Start(BytesStart::new("LogCategories")));
    for (name, desc) in &info.log_categories {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", *name));
        c.push_attribute(("description", *desc));
        emit(Event::Empty(c));
    }
    emit(Event::End(BytesEnd::new("LogCategories")));

    let mut de = BytesStart::new("DefaultExperiment");
    let stop = fmt_real(info.default_stop_time);
    let step = fmt_real(info.default_step);
    let start = fmt_real(info.default_start_time);
    de.push_attribute(("startTime", start.as_str()));
    de.push_attribute(("stopTime", stop.as_str()));
    let tol = fmt_real(info.default_tolerance);
    de.push_attribute(("tolerance", tol.as_str()));
    de.push_attribute(("stepSize", step.as_str()));
    emit(Event::Empty(de));
}
