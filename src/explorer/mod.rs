//! The browser explorer's engine: one JSON request in, one JSON response out, no I/O. A request
//! names a built-in case or carries a case file's text, with `--set` settings in the CLI's
//! syntax; the response holds what the page shows: the run's summary (the CLI's `--summary`
//! JSON), its panels, the stability advice of `invsim analyse`, the controls for the case's
//! settings, the case file with the settings applied and the `invsim inverse` command that
//! gives the same run. Errors come back as the CLI's message. The same code runs natively (its
//! tests) and in the page (wasm.rs, compiled to wasm32-unknown-unknown by `scripts/web`).

#[cfg(target_arch = "wasm32")]
mod wasm;

use crate::analysis::stability::{DEFAULT_DAMPING, RateAdvice};
use crate::case::advice::advice_lines;
use crate::case::display::setting_display;
use crate::case::figure::run_panels;
use crate::case::history::history_table;
use crate::case::run::{analyse_vehicle_case, run_case_with, unstable_warnings_from};
use crate::case::{Case, builtin};
use crate::io::csv::table_text;
use crate::model::auv::INPUT_NAMES;
use crate::report::panel::Panel;
use crate::report::summary::Summary;
use serde::{Deserialize, Serialize};

type BoxError = Box<dyn std::error::Error>;

/// What the page asks for.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// `run` (the default), `csv` (the histories table of the run) or `cases` (the built-in
    /// cases the explorer can run).
    #[serde(default)]
    pub op: Option<String>,
    /// A built-in case's name.
    #[serde(default)]
    pub case: Option<String>,
    /// A case file's text (in place of `case`).
    #[serde(default)]
    pub case_text: Option<String>,
    /// `--set` settings, `NAME=VALUE` each, applied in order.
    #[serde(default)]
    pub set: Vec<String>,
}

/// One slider of the page: a setting as `--set` names it, in its display unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Control {
    pub name: String,
    pub label: String,
    /// The unit the value is shown in (deg, rpm, m/s, s, or empty).
    pub unit: String,
    /// What follows the number in a `--set` value: a display unit the CLI converts (deg, rpm,
    /// deg/s, rpm/s), or nothing for SI.
    pub suffix: String,
    pub value: f64,
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

/// The answer to a `run` request.
#[derive(Debug, Serialize)]
pub struct RunResponse {
    pub ok: bool,
    pub name: String,
    pub description: String,
    /// The CLI command for the same run.
    pub command: String,
    /// The warnings the CLI prints before its results (stability at the start and along the run).
    pub warnings: Vec<String>,
    /// `invsim analyse`'s advice at the start time for the chosen step and gains.
    pub advice: Vec<String>,
    /// The CLI's `--summary` JSON.
    pub summary: Summary,
    pub title: String,
    /// The output times [s], the panels' abscissa.
    pub time: Vec<f64>,
    pub panels: Vec<Panel>,
    pub controls: Vec<Control>,
    /// The case file with the settings applied, and a name to save it under.
    pub case_file: String,
    pub case_file_name: String,
}

/// The answer to a request that failed: the CLI's message (`error: ...`), with the warnings
/// it would print before it.
#[derive(Debug, Serialize)]
struct ErrorResponse {
    ok: bool,
    error: String,
    warnings: Vec<String>,
}

/// A built-in case the explorer runs (sweeps and plant cases need the CLI).
#[derive(Debug, Serialize)]
struct CaseEntry {
    name: &'static str,
    description: String,
}

/// Answer one request (JSON text) with JSON text. Never panics on any input.
pub fn handle(request: &str) -> String {
    let mut warnings = Vec::new();
    let answer = serde_json::from_str::<Request>(request)
        .map_err(|e| -> BoxError { format!("the explorer's request: {e}").into() })
        .and_then(|r| match r.op.as_deref().unwrap_or("run") {
            "run" => run(&r, &mut warnings).and_then(|v| Ok(serde_json::to_string(&v)?)),
            "csv" => csv(&r, &mut warnings),
            "cases" => Ok(serde_json::to_string(&cases())?),
            other => Err(format!("op '{other}': expected run, csv or cases").into()),
        });
    match answer {
        Ok(text) => text,
        Err(e) => serde_json::to_string(&ErrorResponse {
            ok: false,
            error: format!("error: {e}"),
            warnings,
        })
        .unwrap_or_else(|_| r#"{"ok":false,"error":"error: unprintable"}"#.to_string()),
    }
}

/// The built-in cases of a single manoeuvre on the built-in vehicle.
fn cases() -> Vec<CaseEntry> {
    builtin::NAMES
        .iter()
        .filter_map(|name| {
            let c = Case::load(name).ok()?;
            (c.file.sweep.is_none() && c.file.plant.is_none()).then_some(CaseEntry {
                name,
                description: c.file.description,
            })
        })
        .collect()
}

/// The request's case with its settings, and how the CLI names it.
fn load(r: &Request) -> Result<(Case, String), BoxError> {
    let (mut case, arg) = match (&r.case, &r.case_text) {
        (_, Some(text)) => {
            let case = Case::parse(text, "the pasted case")?;
            let arg = format!("{}.json", file_stem(&case.file.name));
            (case, arg)
        }
        (Some(name), None) => {
            if builtin::text(name).is_none() {
                return Err(format!(
                    "case '{name}': expected a built-in case ({}) or a pasted case file",
                    builtin::NAMES.join(", ")
                )
                .into());
            }
            (Case::load(name)?, name.clone())
        }
        (None, None) => return Err("no case: pick a built-in case or paste a case file".into()),
    };
    if case.file.plant.is_some() {
        return Err(format!(
            "{}: a plant FMU's case: the explorer runs the built-in vehicle only (`invsim inverse {arg}` runs it)",
            case.file.name
        )
        .into());
    }
    if let Some(s) = &case.file.sweep {
        return Err(format!(
            "{}: a sweep over {} ({} values): the explorer runs single manoeuvres (`invsim inverse {arg}` runs the sweep; drop \"sweep\" to explore its base case)",
            case.file.name,
            s.set,
            s.values.len()
        )
        .into());
    }
    for s in &r.set {
        let (name, value) = s
            .split_once('=')
            .map(|(a, b)| (a.trim(), b.trim()))
            .ok_or_else(|| format!("--set '{s}': expected NAME=VALUE"))?;
        case.set(name, value)?;
    }
    Ok((case, arg))
}

/// A case name as a file name: letters, digits, `-`, `_` and `.` kept, the rest `-`.
fn file_stem(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '-'
            }
        })
        .collect();
    if s.is_empty() { "case".into() } else { s }
}

/// `invsim inverse CASE --set ...` with shell quoting where a value needs it.
fn command(arg: &str, sets: &[String], extra: &str) -> String {
    let quote = |s: &str| {
        if s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=+:,".contains(c))
        {
            s.to_string()
        } else {
            format!("'{}'", s.replace('\'', "'\\''"))
        }
    };
    let mut cmd = format!("invsim {extra} {}", quote(arg));
    for s in sets {
        cmd.push_str(&format!(" --set {}", quote(s)));
    }
    cmd
}

fn run(r: &Request, warnings: &mut Vec<String>) -> Result<RunResponse, BoxError> {
    let (case, arg) = load(r)?;
    let analyse = command(&arg, &r.set, "analyse");
    // As the CLI: the start's warnings, then the run's (also when the run fails).
    let start = analyse_vehicle_case(&case, case.file.start_time, DEFAULT_DAMPING);
    if let Ok(an) = &start {
        warnings.extend(unstable_warnings_from(&case, &analyse, an));
    }
    let mut along = Vec::new();
    let result = run_case_with(&case, false, Some((&analyse, &mut along)));
    warnings.append(&mut along);
    let (run, summary) = result?;
    let advice = match &start {
        Ok(an) => advice_lines(&case, an),
        Err(e) => vec![format!("no stability analysis at the start: {e}")],
    };
    let rate_advice = start.map(|an| an.rate).unwrap_or_default();
    let (title, panels) = run_panels(&case, &run)?;
    Ok(RunResponse {
        ok: true,
        name: case.file.name.clone(),
        description: case.file.description.clone(),
        command: command(&arg, &r.set, "inverse"),
        warnings: std::mem::take(warnings),
        advice,
        summary,
        title,
        time: run.samples.iter().map(|s| s.t).collect(),
        panels,
        controls: controls(&case, &rate_advice),
        case_file: case_file_text(&case, &r.set)?,
        case_file_name: arg,
    })
}

/// The CSV `invsim inverse CASE --out x.csv` writes.
fn csv(r: &Request, warnings: &mut Vec<String>) -> Result<String, BoxError> {
    let (case, _) = load(r)?;
    let (run, _) = run_case_with(&case, false, Some(("invsim analyse", warnings)))?;
    let (names, rows) = history_table(&case, &run, &[]);
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let text = table_text(&refs, rows.iter().map(|r| r.as_slice()));
    Ok(serde_json::to_string(
        &serde_json::json!({ "ok": true, "csv": text }),
    )?)
}

/// The case file with the settings applied: loops, times, initial states and commands in the
/// file's own fields, model settings among its `parameters`. Running it gives the same run.
fn case_file_text(case: &Case, sets: &[String]) -> Result<String, BoxError> {
    let mut file = case.file.clone();
    for s in sets {
        let Some((name, value)) = s.split_once('=') else {
            continue;
        };
        let (name, value) = (name.trim(), value.trim());
        if crate::model::AuvConfig::has_setting(name) {
            let v = if name == "propulsion" || name == "mass_matrix" {
                serde_json::Value::from(value)
            } else {
                serde_json::Value::from(crate::units::parse_value(name, value)?)
            };
            file.parameters.insert(name.to_string(), v);
        }
    }
    Ok(serde_json::to_string_pretty(&file)? + "\n")
}

/// The sliders for a case: each loop's reference parameters, gain and (where `invsim analyse`
/// advises one) rate gain; the looped actuators' amplitude and rate limits; the initial speed
/// where the case sets one; the internal step.
/// `rate_advice`: the analysis's per loop.
pub fn controls(case: &Case, rate_advice: &[Option<RateAdvice>]) -> Vec<Control> {
    let mut out = Vec::new();
    let stop = case.file.stop_time;
    for (k, l) in case.file.loops.iter().enumerate() {
        let n = k + 1;
        for (field, v) in l.reference.fields() {
            let name = format!("loop{n}_{field}");
            let (lo, hi) = match field {
                "start" => (0.0, stop),
                "duration" => (0.5, (2.0 * v).max(stop)),
                _ => symmetric(v),
            };
            out.push(control(
                case,
                &name,
                format!("loop {n} {} {field}", l.output),
                v,
                lo,
                hi,
            ));
        }
        let name = format!("loop{n}_gain");
        let label = format!("loop {n} gain ({} -> {})", l.output, l.actuator);
        out.push(control(case, &name, label, l.gain, 0.0, 4.0 * l.gain));
        let advised = rate_advice
            .get(k)
            .and_then(|a| a.as_ref())
            .map(|a| a.suggested);
        if l.rate_gain > 0.0 || advised.is_some() {
            let top = 4.0 * l.rate_gain.max(advised.unwrap_or(0.0));
            let name = format!("loop{n}_rate_gain");
            let label = format!("loop {n} rate gain");
            out.push(control(case, &name, label, l.rate_gain, 0.0, top));
        }
    }
    let limits = &case.config.actuators;
    let mut looped: Vec<usize> = case
        .file
        .loops
        .iter()
        .filter_map(|l| INPUT_NAMES.iter().position(|n| *n == l.actuator))
        .collect();
    looped.sort_unstable();
    looped.dedup();
    for i in looped {
        let a = INPUT_NAMES[i];
        for (suffix, v, what) in [
            ("_max", limits.max[i], "limit"),
            ("_rate_max", limits.rate_max[i], "rate limit"),
        ] {
            if v.is_finite() && v > 0.0 && !(i == 5 && suffix == "_max") {
                let name = format!("{a}{suffix}");
                out.push(control(case, &name, format!("{a} {what}"), v, 0.0, 2.0 * v));
            }
        }
    }
    if let Some(&u) = case.file.initial.get("u") {
        out.push(control(
            case,
            "u",
            "initial speed u".into(),
            u,
            0.0,
            2.0 * u.max(0.5),
        ));
    }
    let h = case.file.step;
    out.push(control(
        case,
        "step",
        "internal step".into(),
        h,
        0.001,
        (4.0 * h).max(0.05),
    ));
    out
}

/// A range around a value of either sign: 0 to twice it, or +-1 about 0.
fn symmetric(v: f64) -> (f64, f64) {
    if v == 0.0 {
        (-1.0, 1.0)
    } else {
        (v.min(2.0 * v).min(0.0), v.max(2.0 * v).max(0.0))
    }
}

/// A control for `name` at SI value `v` over SI range `lo..hi`, shown in the setting's unit;
/// the step a nice number near a two-hundredth of the range.
fn control(case: &Case, name: &str, label: String, v: f64, lo: f64, hi: f64) -> Control {
    let (factor, unit) = setting_display(case, name);
    let suffix = if crate::units::DISPLAY_UNITS
        .iter()
        .any(|(u, _)| *u == unit.as_str())
    {
        unit.clone()
    } else {
        String::new()
    };
    let (min, max) = (lo * factor, hi * factor);
    let raw = ((max - min) / 200.0).abs();
    let step = if raw > 0.0 && raw.is_finite() {
        let p = 10f64.powf(raw.log10().floor());
        [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * p)
            .find(|s| *s >= raw)
            .unwrap_or(10.0 * p)
    } else {
        0.001
    };
    Control {
        name: name.to_string(),
        label,
        unit,
        suffix,
        value: v * factor,
        min,
        max,
        step,
    }
}
