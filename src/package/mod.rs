//! Packaging: the .fmu archives (modelDescription.xml, the shared library renamed to the model
//! identifier, documentation generated from the variable table, the licence) and the committed
//! model descriptions.

use crate::export::{ForwardFmu, InverseFmu, Remus100Fmu, Remus100InverseFmu, TrivialFmu};
use crate::fmi::variables::{Causality, ModelInfo, Value, VarType};
use crate::fmi::{Component, Described};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The descriptions of the FMUs `invsim export` writes: NpsAuv, NpsAuvInverse (its default
/// case), Remus100 and Remus100Inverse (its default case).
pub fn all() -> [&'static Described; 4] {
    [
        ForwardFmu::described(),
        InverseFmu::described(),
        Remus100Fmu::described(),
        Remus100InverseFmu::described(),
    ]
}

/// The benchmark reference FMU's description.
pub fn trivial() -> &'static Described {
    TrivialFmu::described()
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A variable's type as the documentation shows it: an enumeration with its items' values.
fn type_text(info: &ModelInfo, v: &crate::fmi::variables::VarDef) -> String {
    match &v.ty {
        VarType::Enumeration(t) => {
            let items = info
                .enums
                .iter()
                .find(|e| e.name == *t)
                .map(|e| {
                    e.items
                        .iter()
                        .enumerate()
                        .map(|(k, (n, _))| format!("{}={n}", k + 1))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .unwrap_or_default();
            format!("{t} ({items})")
        }
        t => format!("{t:?}"),
    }
}

/// documentation/index.html: what the FMU does, every variable, a usage example.
pub fn documentation(info: &ModelInfo) -> String {
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{0}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n",
        esc(info.model_name),
        esc(&info.description)
    ));
    h.push_str("<p>FMI 2.0 or 3.0 (modelDescription.xml says which; the binary serves both), built by invsim. Units are SI; display units (deg, deg/s, rpm) are declared. \
                Internal fixed-step RK4 (parameter <code>step</code>, default 0.01 s) within each communication step.</p>\n");
    h.push_str("<h2>Usage (Python, fmpy)</h2>\n<pre>\nfrom fmpy import simulate_fmu\n");
    if info.model_name.ends_with("Inverse") {
        h.push_str(&format!("res = simulate_fmu('{}.fmu', output_interval=0.1)   # the case it was exported for\nprint(res['delta_s'].max())   # stern plane [rad]\n", info.model_identifier));
    } else if info.model_name == "Remus100" {
        h.push_str("import numpy as np\nsig = np.array([(0.0, 104.7), (60.0, 104.7)], dtype=[('time', float), ('n', float)])\nres = simulate_fmu('Remus100.fmu', stop_time=60, input=sig, start_values={'u': 1.5, 'n_actual': 104.7})\n");
    } else {
        h.push_str("import numpy as np\nsig = np.array([(0.0, 140.3), (60.0, 140.3)], dtype=[('time', float), ('n', float)])\nres = simulate_fmu('NpsAuv.fmu', stop_time=60, input=sig, start_values={'u': 5.0})\n");
    }
    h.push_str("</pre>\n");
    for (title, c) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
    ] {
        h.push_str(&format!("<h2>{title}</h2>\n<table><tr><th>name</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n"));
        for v in info.variables.iter().filter(|v| v.causality == c) {
            let ty = type_text(info, v);
            let start = if v.has_start() {
                match &v.start {
                    Value::Real(x) => x.to_string(),
                    Value::Integer(k) => k.to_string(),
                    Value::Boolean(b) => b.to_string(),
                    Value::String(s) => s.clone(),
                }
            } else {
                "calculated".into()
            };
            h.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(&v.name),
                esc(&ty),
                v.unit.as_deref().unwrap_or(""),
                esc(&start),
                esc(&v.description)
            ));
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body></html>\n");
    h
}

/// A Markdown reference of an FMU's variables (docs/fmus.md is generated from it), headed
/// `title`: name, causality, type, unit, start, bounds, direct feedthrough, description.
pub fn markdown_reference(title: &str, info: &ModelInfo) -> String {
    let mut m = format!(
        "## {} ({} variables)\n\n{}\n\nDefault experiment: {} s to {} s, communication step {} s.\n\n",
        title,
        info.variables.len(),
        info.description,
        info.default_start_time,
        info.default_stop_time,
        info.default_step
    );
    m.push_str("| vr | name | causality | type | unit (display) | start | min..max | depends on | description |\n|---|---|---|---|---|---|---|---|---|\n");
    for (i, v) in info.variables.iter().enumerate() {
        let ty = type_text(info, v);
        let unit = match (&v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.clone(),
            _ => String::new(),
        };
        let start = if v.has_start() {
            match &v.start {
                Value::Real(x) => format!("{x:?}"),
                Value::Integer(k) => k.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::String(s) => format!("\"{s}\""),
            }
        } else {
            "calculated".into()
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (a, b) => format!(
                "{}..{}",
                a.map_or(String::new(), |x| x.to_string()),
                b.map_or(String::new(), |x| x.to_string())
            ),
        };
        let deps = if v.causality == Causality::Output {
            if v.depends.is_empty() {
                "none".to_string()
            } else {
                v.depends
                    .iter()
                    .map(|&k| info.variables[k].name.clone())
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        } else {
            String::new()
        };
        let causality = format!("{:?}", v.causality).to_lowercase();
        m.push_str(&format!(
            "| {i} | `{}` | {causality} | {ty} | {unit} | {start} | {range} | {deps} | {} |\n",
            v.name,
            v.description.replace('|', "/")
        ));
    }
    m.push('\n');
    // What the FMI 3.0 description adds (`invsim export --fmi 3`).
    let mut extra: Vec<String> = info
        .arrays
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let names: Vec<&str> = a
                .elements
                .iter()
                .map(|&i| info.variables[i].name.as_str())
                .collect();
            format!(
                "| {} | `{}` | Float64[{}] of {} |\n",
                crate::fmi::description3::array_vr(info, k),
                a.name,
                a.elements.len(),
                names.join(", ")
            )
        })
        .collect();
    extra.push(format!(
        "| {} | `time` | the independent variable |\n",
        crate::fmi::description3::time_vr(info)
    ));
    m.push_str(&format!(
        "FMI 3.0 only:\n\n| vr | name | what |\n|---|---|---|\n{}\n",
        extra.concat()
    ));
    if !info.intermediate.is_empty() {
        let names: Vec<&str> = info
            .intermediate
            .iter()
            .map(|&i| info.variables[i].name.as_str())
            .collect();
        m.push_str(&format!(
            "Intermediate update (FMI 3.0): at every RK4 stage a master may read or set {}.\n\n",
            names.join(", ")
        ));
    }
    m
}

/// docs/fmus.md: the variables of both forward FMUs, the default inverse ones and the guided one.
pub fn reference_page() -> Result<String, String> {
    let guided = crate::case::Case::load("paper-5.2a-guided").map_err(|e| e.to_string())?;
    let g = crate::export::inverse_table::described_for_case(&guided)?;
    let mut page = String::from(
        "# The FMUs' variables\n\nGenerated from the variable tables (`INVSIM_BLESS=1 cargo test --test fmi_export` \
         rewrites it; a test fails when it is stale). Value references are the `vr` column. Units are SI \
         with the display unit in brackets; `depends on` lists the inputs an output follows within the \
         same communication point (ModelStructure dependencies). An inverse FMU exported for another case \
         (`invsim export --case CASE`) has that case's loops, units and start values.\n\n",
    );
    for (title, info) in [
        ("NpsAuv.fmu", &ForwardFmu::described().info),
        ("Remus100.fmu", &Remus100Fmu::described().info),
        (
            "NpsAuvInverse.fmu (case paper-5.1a)",
            &InverseFmu::described().info,
        ),
        (
            "NpsAuvInverse-paper-5.2a-guided.fmu (case paper-5.2a-guided)",
            &g.info,
        ),
        (
            "Remus100Inverse.fmu (case remus100-turn)",
            &Remus100InverseFmu::described().info,
        ),
    ] {
        page.push_str(&markdown_reference(title, info));
    }
    Ok(page)
}

const LICENCE: &str = "invsim FMUs: MIT licence. Copyright (c) 2026 the invsim authors.\n\
Permission is hereby granted, free of charge, to any person obtaining a copy of this software, to deal in it without \
restriction, subject to including this notice. THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND.\n\
The model follows Healey & Lienard (1993) and the classic MSS npsauv.m (Fossen); the inverse method follows Murray-Smith.\n";

/// Write `<out>/<modelIdentifier>.fmu` holding `library` as `binaries/linux64/<id>.so`.
pub fn build_fmu(d: &Described, library: &Path, out: &Path) -> Result<PathBuf, String> {
    build_fmu_as(d, library, out, d.info.model_identifier)
}

/// Write `<out>/<file>.fmu` holding `library` as `binaries/linux64/<id>.so` (an inverse FMU
/// exported for a case carries it in resources/case.json).
pub fn build_fmu_as(
    d: &Described,
    library: &Path,
    out: &Path,
    file: &str,
) -> Result<PathBuf, String> {
    build_fmu_for(d, &[("linux64".into(), library.to_path_buf())], out, file)
}

/// The file name of model `id`'s binary in FMI platform folder `platform`.
pub fn binary_name(platform: &str, id: &str) -> String {
    match platform {
        "win64" => format!("{id}.dll"),
        "darwin64" => format!("{id}.dylib"),
        _ => format!("{id}.so"),
    }
}

/// The FMI version of an export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
    /// FMI 3.0 without the array variables (`invsim export --fmi 3 --no-arrays`).
    V3Scalars,
}

/// The FMI 3 platform tuples of an FMI 2 platform folder (the universal macOS library serves
/// both macOS tuples).
pub fn fmi3_platforms(platform: &str) -> &'static [&'static str] {
    match platform {
        "linux64" => &["x86_64-linux"],
        "win64" => &["x86_64-windows"],
        "darwin64" => &["x86_64-darwin", "aarch64-darwin"],
        "aarch64-linux" => &["aarch64-linux"],
        _ => &[],
    }
}

/// Write `<out>/<file>.fmu` with one binary per (FMI 2 platform folder, library).
pub fn build_fmu_for(
    d: &Described,
    libraries: &[(String, PathBuf)],
    out: &Path,
    file: &str,
) -> Result<PathBuf, String> {
    build_fmu_version(d, Fmi::V2, libraries, out, file)
}

/// [`build_fmu_for`] as FMI 2.0 or FMI 3.0 (its model description and platform tuples; the
/// same binaries, which serve both).
pub fn build_fmu_version(
    d: &Described,
    fmi: Fmi,
    libraries: &[(String, PathBuf)],
    out: &Path,
    file: &str,
) -> Result<PathBuf, String> {
    let id = d.info.model_identifier;
    let mut libs = Vec::new();
    for (platform, library) in libraries {
        let bytes = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
        let folders: Vec<String> = match fmi {
            Fmi::V2 => vec![platform.clone()],
            Fmi::V3 | Fmi::V3Scalars => fmi3_platforms(platform)
                .iter()
                .map(|s| s.to_string())
                .collect(),
        };
        for folder in folders {
            libs.push((
                format!("binaries/{folder}/{}", binary_name(platform, id)),
                bytes.clone(),
            ));
        }
    }
    let xml = match fmi {
        Fmi::V2 => d.xml.clone(),
        Fmi::V3 => crate::fmi::description3::model_description(d),
        Fmi::V3Scalars => crate::fmi::description3::model_description_scalars(d),
    };
    fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join(format!("{file}.fmu"));
    // The process id in the name: two exports of the same FMU at once (parallel tests, two users)
    // each write their own file, and the last rename wins whole.
    let tmp = out.join(format!(".{file}.fmu.{}.tmp", std::process::id()));
    let write = || -> Result<(), Box<dyn std::error::Error>> {
        let f = fs::File::create(&tmp)?;
        let mut z = zip::ZipWriter::new(f);
        let opt = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        z.start_file("modelDescription.xml", opt)?;
        z.write_all(xml.as_bytes())?;
        for (name, bytes) in &libs {
            z.start_file(name.as_str(), opt.unix_permissions(0o755))?;
            z.write_all(bytes)?;
        }
        z.start_file("documentation/index.html", opt)?;
        z.write_all(documentation(&d.info).as_bytes())?;
        z.start_file("documentation/LICENSE.txt", opt)?;
        z.write_all(LICENCE.as_bytes())?;
        match d
            .spec
            .as_ref()
            .and_then(|s| s.downcast_ref::<crate::export::inverse_table::CaseSpec>())
        {
            Some(spec) => {
                z.start_file("resources/case.json", opt)?;
                z.write_all(spec.text.as_bytes())?;
            }
            None => match d
                .spec
                .as_ref()
                .and_then(|s| s.downcast_ref::<crate::export::plant_table::PlantCaseSpec>())
            {
                Some(spec) => {
                    z.start_file("resources/case.json", opt)?;
                    z.write_all(spec.text.as_bytes())?;
                    let plant = spec.dir.join(crate::export::plant_table::PLANT_FILE);
                    z.start_file(
                        format!("resources/{}", crate::export::plant_table::PLANT_FILE),
                        opt,
                    )?;
                    z.write_all(
                        &fs::read(&plant).map_err(|e| format!("{}: {e}", plant.display()))?,
                    )?;
                }
                None => {
                    z.start_file("resources/README.txt", opt)?;
                    z.write_all(b"No resources are needed.\n")?;
                }
            },
        }
        z.finish()?;
        Ok(())
    };
    write().map_err(|e| {
        let _ = fs::remove_file(&tmp);
        format!("{}: {e}", path.display())
    })?;
    fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Write the model descriptions as `<dir>/<modelName>.xml` (FMI 2.0) and
/// `<dir>/fmi3/<modelName>.xml` (FMI 3.0).
pub fn write_descriptions(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let v3 = dir.join("fmi3");
    fs::create_dir_all(&v3).map_err(|e| format!("{}: {e}", v3.display()))?;
    let mut out = Vec::new();
    for d in all() {
        for (folder, xml) in [
            (dir, d.xml.clone()),
            (v3.as_path(), crate::fmi::description3::model_description(d)),
        ] {
            let p = folder.join(format!("{}.xml", d.info.model_name));
            fs::write(&p, xml).map_err(|e| format!("{}: {e}", p.display()))?;
            out.push(p);
        }
    }
    Ok(out)
}

/// The case of the verification system's inverse FMU.
pub const VERIFICATION_CASE: &str = "paper-5.2a";
/// Its file beside the other FMUs.
pub const VERIFICATION_INVERSE: &str = "NpsAuvInverse-paper-5.2a.fmu";

/// The file name (without .fmu) of the inverse FMU `model` (NpsAuvInverse, Remus100Inverse,
/// ...) exported for the case named `name`.
pub fn inverse_file_name(model: &str, name: &str) -> String {
    let safe: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '.' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{model}-{safe}")
}

/// `<out>/verification.ssp`: the SystemStructure.ssd with the FMUs of `out` as resources.
pub fn build_ssp(ssd: &Path, out: &Path) -> Result<PathBuf, String> {
    let path = out.join("verification.ssp");
    let write = || -> Result<(), Box<dyn std::error::Error>> {
        let f = fs::File::create(&path)?;
        let mut z = zip::ZipWriter::new(f);
        let opt = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        z.start_file("SystemStructure.ssd", opt)?;
        z.write_all(&fs::read(ssd)?)?;
        for (name, file) in [
            ("NpsAuvInverse.fmu", VERIFICATION_INVERSE),
            ("NpsAuv.fmu", "NpsAuv.fmu"),
        ] {
            z.start_file(format!("resources/{name}"), opt)?;
            z.write_all(&fs::read(out.join(file))?)?;
        }
        z.finish()?;
        Ok(())
    };
    write().map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
