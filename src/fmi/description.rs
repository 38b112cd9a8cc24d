//! What the FMI 2.0 and FMI 3.0 model descriptions write alike: the document and its root, the
//! head of a variable's element, enumeration items, bounds, unit definitions, log categories
//! and the default experiment. Each version's writer (description2.rs,
//! description3.rs) adds only what is its own.

use crate::fmi::variables::{ModelInfo, VarDef, VarType};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io::Cursor;

/// An XML document (declaration, then what `body` emits), indented by two, ending in a newline.
pub(crate) fn document(body: impl FnOnce(&mut dyn FnMut(Event))) -> String {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    let mut emit = |e: Event| {
        // Writing into a Vec cannot fail.
        let _ = w.write_event(e);
    };
    emit(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    body(&mut emit);
    let mut s = String::from_utf8(w.into_inner().into_inner()).unwrap_or_default();
    s.push('\n');
    s
}

/// The `fmiModelDescription` element of `info` for FMI version `fmi_version`, with the token
/// attribute (`guid` or `instantiationToken`) `token`.
pub(crate) fn root(
    info: &ModelInfo,
    fmi_version: &str,
    token: (&str, &str),
) -> BytesStart<'static> {
    let mut root = BytesStart::new("fmiModelDescription");
    let version = format!("invsim {}", env!("CARGO_PKG_VERSION"));
    root.push_attribute(("fmiVersion", fmi_version));
    root.push_attribute(("modelName", info.model_name));
    root.push_attribute(token);
    root.push_attribute(("description", info.description.as_str()));
    root.push_attribute(("author", "the invsim authors"));
    root.push_attribute(("version", env!("CARGO_PKG_VERSION")));
    root.push_attribute(("copyright", "Copyright (c) 2026 the invsim authors"));
    root.push_attribute(("license", "MIT (documentation/LICENSE.txt)"));
    root.push_attribute(("generationTool", version.as_str()));
    root.push_attribute(("variableNamingConvention", "flat"));
    root
}

/// A variable's element `tag` up to its initial attribute: name, value reference, description,
/// causality, variability, initial.
pub(crate) fn variable_start(tag: &'static str, v: &VarDef, vr: usize) -> BytesStart<'static> {
    let mut e = BytesStart::new(tag);
    let vrs = vr.to_string();
    e.push_attribute(("name", v.name.as_str()));
    e.push_attribute(("valueReference", vrs.as_str()));
    e.push_attribute(("description", v.description.as_str()));
    e.push_attribute(("causality", v.causality.as_str()));
    e.push_attribute(("variability", v.variability.as_str()));
    if let Some(i) = v.initial {
        e.push_attribute(("initial", i.as_str()));
    }
    e
}

/// An enumeration's `Item` elements, valued from 1.
pub(crate) fn enum_items(emit: &mut dyn FnMut(Event), items: &[(String, String)]) {
    for (i, (name, desc)) in items.iter().enumerate() {
        let mut it = BytesStart::new("Item");
        let v = (i + 1).to_string();
        it.push_attribute(("name", name.as_str()));
        it.push_attribute(("value", v.as_str()));
        it.push_attribute(("description", desc.as_str()));
        emit(Event::Empty(it));
    }
}

/// A variable's `min` and `max` attributes (as FMI 2 and FMI 3 both write them: a Real's in
/// full precision, an integer's as an integer).
pub(crate) fn push_bounds(e: &mut BytesStart, v: &VarDef) {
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
