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
use crate::case::history::history_table;
use crate::case::panels::run_panels;
use crate::case::run::{
    Solved, analyse_vehicle_case, solve_case, unstable_warnings_from, verify_case,
};
use crate::case::{Case, Vehicle, builtin};
use crate::io::csv::table_text;
use crate::model::AuvModel;
use crate::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
use crate::report::panel::Panel;
use crate::report::summary::Summary;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

type BoxError = Box<dyn std::error::Error>;

/// What the page asks for.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// `run` (the default: the run, verified and summarised), `plots` (the run's panels alone,
    /// sooner; a `run` of the same request then only verifies it), `csv` (the histories table
    /// of the run) or `cases` (the built-in cases the explorer can run).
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
    /// The only values that make sense, where they are few (the internal steps that divide the
    /// output interval): the slider then moves over these.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub choices: Vec<f64>,
}

/// The answer to a `run` request.
#[derive(Debug, Serialize)]
pub struct RunResponse {
    pub ok: bool,
    pub name: String,
    /// The vehicle the case flies, as case files name it.
    pub vehicle: String,
    pub description: String,
    /// The CLI command for the same run.
    pub command: String,
    /// The CLI command for the same run from the downloaded case file.
    pub file_command: String,
    /// The warnings the CLI prints before its results (stability at the start and along the run).
    pub warnings: Vec<String>,
    /// `invsim analyse`'s advice at the start time for the chosen step and gains.
    pub advice: Vec<String>,
    /// The CLI's `--summary` JSON.
    pub summary: Summary,
    pub title: String,
    /// The output times \[s\], the panels' abscissa.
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
    /// The vehicle it flies, as case files name it (`nps-auv-ii`, `remus100`), and its title.
    vehicle: &'static str,
    vehicle_title: &'static str,
}

/// Answer one request (JSON text) with JSON text. Never panics on any input.
pub fn handle(request: &str) -> String {
    let mut warnings = Vec::new();
    let answer = serde_json::from_str::<Request>(request)
        .map_err(|e| -> BoxError { format!("the explorer's request: {e}").into() })
        .and_then(|r| match r.op.as_deref().unwrap_or("run") {
            "run" => run(&r, &mut warnings).and_then(|v| Ok(serde_json::to_string(&v)?)),
            "plots" => plots(&r, &mut warnings).and_then(|v| Ok(serde_json::to_string(&v)?)),
            "csv" => csv(&r, &mut warnings),
            "cases" => Ok(serde_json::to_string(&cases())?),
            other => Err(format!("op '{other}': expected run, plots, csv or cases").into()),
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

/// The built-in cases of a single manoeuvre, of both vehicles (the page's vehicle picker
/// chooses among them).
fn cases() -> Vec<CaseEntry> {
    builtin::NAMES
        .iter()
        .filter_map(|name| {
            let c = Case::load(name).ok()?;
            let vehicle = c.file.vehicle;
            (c.file.sweep.is_none() && c.file.plant.is_none()).then_some(CaseEntry {
                name,
                description: c.file.description,
                vehicle: vehicle.name(),
                vehicle_title: vehicle.title(),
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
        let (name, value) = crate::case::set_pair(s)?;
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
fn command(arg: &str, sets: &[String], verb: &str) -> String {
    let quote = crate::case::display::shell_word;
    let mut cmd = format!("invsim {verb} {}", quote(arg));
    for s in sets {
        cmd.push_str(&format!(" --set {}", quote(s)));
    }
    cmd
}

/// A solved run of either vehicle (boxed: NPS AUV II's folded kernel makes its run the larger).
enum AnySolved {
    Nps(Box<Solved<AuvModel<f64>, 12, 6>>),
    Remus(Box<Solved<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>>),
}

/// `$body` with `$s` bound to the solved run, whichever vehicle's it is.
macro_rules! on_solved {
    ($solved:expr, $s:ident => $body:expr) => {
        match $solved {
            AnySolved::Nps($s) => $body,
            AnySolved::Remus($s) => $body,
        }
    };
}

impl AnySolved {
    /// The inverse run of the case's vehicle.
    fn of(case: &Case, watch: Option<crate::case::run::Watch>) -> Result<Self, BoxError> {
        Ok(match case.file.vehicle {
            Vehicle::NpsAuv2 => AnySolved::Nps(Box::new(solve_case(case, false, watch)?)),
            Vehicle::Remus100 => AnySolved::Remus(Box::new(solve_case(case, false, watch)?)),
        })
    }

    /// The output times \[s\].
    fn times(&self) -> Vec<f64> {
        on_solved!(self, s => s.run.samples.iter().map(|p| p.t).collect())
    }

    fn panels(&self, case: &Case) -> Result<(String, Vec<Panel>), BoxError> {
        Ok(on_solved!(self, s => run_panels(case, &s.run)?))
    }

    fn history(&self, case: &Case) -> (Vec<String>, Vec<Vec<f64>>) {
        on_solved!(self, s => history_table(case, &s.run, &[]))
    }

    fn verify(
        &self,
        case: &Case,
        watch: Option<crate::case::run::Watch>,
    ) -> Result<Summary, BoxError> {
        on_solved!(self, s => verify_case(case, &**s, watch))
    }
}

/// The last solved run, kept between the page's requests for one setting (`plots` first, then
/// `run`, and `csv` on demand), so that each is solved once.
struct Kept {
    key: String,
    case: Case,
    /// The case as the CLI names it, and the `invsim analyse` command of its warnings.
    arg: String,
    analyse: String,
    solved: AnySolved,
    /// The warnings along the run.
    warnings: Vec<String>,
}

thread_local! {
    static KEPT: RefCell<Option<Kept>> = const { RefCell::new(None) };
}

/// `f` of the request's solved run: the kept one if it answers the same request, else a new
/// one, kept afterwards. A run that fails is not kept; its error comes with the warnings the
/// CLI gives before it (the start's, then those along the run).
fn with_solved<R>(
    r: &Request,
    warnings: &mut Vec<String>,
    f: impl FnOnce(&Kept, &mut Vec<String>) -> Result<R, BoxError>,
) -> Result<R, BoxError> {
    let key = serde_json::json!([r.case, r.case_text, r.set]).to_string();
    let kept = match KEPT
        .with(|k| k.borrow_mut().take())
        .filter(|k| k.key == key)
    {
        Some(k) => k,
        None => {
            let (case, arg) = load(r)?;
            // A pasted case: the commands name the downloaded case file, which has the
            // settings in it.
            let sets: &[String] = if r.case_text.is_some() { &[] } else { &r.set };
            let analyse = command(&arg, sets, "analyse");
            let mut along = Vec::new();
            match AnySolved::of(&case, Some((&analyse, &mut along))) {
                Ok(solved) => Kept {
                    key,
                    case,
                    arg,
                    analyse,
                    solved,
                    warnings: along,
                },
                Err(e) => {
                    if let Ok(an) =
                        analyse_vehicle_case(&case, case.file.start_time, DEFAULT_DAMPING)
                    {
                        warnings.extend(unstable_warnings_from(&case, &analyse, &an));
                    }
                    warnings.append(&mut along);
                    return Err(e);
                }
            }
        }
    };
    let out = f(&kept, warnings);
    KEPT.with(|k| *k.borrow_mut() = Some(kept));
    out
}

/// The answer to a `plots` request: the run drawn before it is verified.
#[derive(Debug, Serialize)]
pub struct PlotsResponse {
    pub ok: bool,
    pub title: String,
    pub time: Vec<f64>,
    pub panels: Vec<Panel>,
}

fn plots(r: &Request, warnings: &mut Vec<String>) -> Result<PlotsResponse, BoxError> {
    with_solved(r, warnings, |k, _| {
        let (title, panels) = k.solved.panels(&k.case)?;
        Ok(PlotsResponse {
            ok: true,
            title,
            time: k.solved.times(),
            panels,
        })
    })
}

fn run(r: &Request, warnings: &mut Vec<String>) -> Result<RunResponse, BoxError> {
    with_solved(r, warnings, |k, warnings| {
        let case = &k.case;
        // As the CLI: the start's warnings, then the run's.
        let start = analyse_vehicle_case(case, case.file.start_time, DEFAULT_DAMPING);
        if let Ok(an) = &start {
            warnings.extend(unstable_warnings_from(case, &k.analyse, an));
        }
        warnings.extend(k.warnings.iter().cloned());
        let summary = k.solved.verify(case, Some((&k.analyse, warnings)))?;
        let advice = match &start {
            Ok(an) => advice_lines(case, an),
            Err(e) => vec![format!("no stability analysis at the start: {e}")],
        };
        let rate_advice = start.map(|an| an.rate).unwrap_or_default();
        let (title, panels) = k.solved.panels(case)?;
        let file_name = format!("{}.json", file_stem(&case.file.name));
        let sets: &[String] = if r.case_text.is_some() { &[] } else { &r.set };
        Ok(RunResponse {
            ok: true,
            name: case.file.name.clone(),
            vehicle: case.file.vehicle.name().to_string(),
            description: case.file.description.clone(),
            command: command(&k.arg, sets, "inverse"),
            file_command: command(&file_name, &[], "inverse"),
            warnings: std::mem::take(warnings),
            advice,
            summary,
            title,
            time: k.solved.times(),
            panels,
            controls: controls(case, &rate_advice),
            case_file: case_file_text(case, &r.set)?,
            case_file_name: file_name,
        })
    })
}

/// The CSV `invsim inverse CASE --out x.csv` writes.
fn csv(r: &Request, warnings: &mut Vec<String>) -> Result<String, BoxError> {
    with_solved(r, warnings, |k, _| {
        let (names, rows) = k.solved.history(&k.case);
        let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        let text = table_text(&refs, rows.iter().map(|r| r.as_slice()));
        Ok(serde_json::to_string(
            &serde_json::json!({ "ok": true, "csv": text }),
        )?)
    })
}

/// The case file with the settings applied: loops, times, initial states and commands in the
/// file's own fields, model settings among its `parameters`. Running it gives the same run.
fn case_file_text(case: &Case, sets: &[String]) -> Result<String, BoxError> {
    let mut file = case.file.clone();
    for s in sets {
        let Ok((name, value)) = crate::case::set_pair(s) else {
            continue;
        };
        if case.file.vehicle.has_setting(name) {
            let v = if crate::model::options::is_option(name) {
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
    // The applied positions' limits (REMUS 100's actuator states'); rate limits are NPS AUV II's.
    let inputs = case.file.vehicle.input_names();
    let limits = case.applied_limits().unwrap_or_default();
    let rate_limits = match case.file.vehicle {
        Vehicle::NpsAuv2 => case.config.actuators.rate_max.to_vec(),
        Vehicle::Remus100 => Vec::new(),
    };
    let mut looped: Vec<usize> = case
        .file
        .loops
        .iter()
        .filter_map(|l| inputs.iter().position(|n| *n == l.actuator))
        .collect();
    looped.sort_unstable();
    looped.dedup();
    for i in looped {
        let a = inputs[i];
        let at = |v: &[f64]| v.get(i).copied().unwrap_or(f64::NAN);
        for (suffix, v, what) in [
            ("_max", at(&limits), "limit"),
            ("_rate_max", at(&rate_limits), "rate limit"),
        ] {
            // (The buoyancy B has no limit.)
            if v.is_finite() && v > 0.0 && !(a == "B" && suffix == "_max") {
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
    // Internal steps that divide the output interval (any other is refused by the run).
    let dt = case.file.interval;
    let mut steps: Vec<f64> = [200, 100, 50, 40, 25, 20, 10, 8, 5, 4, 2, 1]
        .iter()
        .map(|k| dt / f64::from(*k))
        .filter(|h| (1e-4..=0.1).contains(h))
        .collect();
    let h = case.file.step;
    if !steps.contains(&h) {
        steps.push(h);
        steps.sort_by(f64::total_cmp);
    }
    let (lo, hi) = (steps[0], steps[steps.len() - 1]);
    let mut c = control(case, "step", "internal step".into(), h, lo, hi);
    c.choices = steps;
    out.push(c);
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
        choices: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::run::run_case_with;
    use serde_json::Value;

    fn ask(request: &str) -> Value {
        serde_json::from_str(&handle(request)).expect("every answer is JSON")
    }

    fn error_of(request: &str) -> String {
        let v = ask(request);
        assert_eq!(v["ok"], false, "{request}: {v}");
        v["error"].as_str().unwrap().to_string()
    }

    #[test]
    fn a_run_gives_the_summary_of_the_cli_run() {
        // (The first 20 s of the manoeuvre: these tests also run under qemu, 16 times slower.)
        let v = ask(r#"{"case": "paper-5.1a", "set": ["loop3_peak=45deg", "stop_time=20"]}"#);
        assert_eq!(v["ok"], true, "{v}");
        let mut case = Case::load("paper-5.1a").unwrap();
        case.set("loop3_peak", "45deg").unwrap();
        case.set("stop_time", "20").unwrap();
        let (run, summary) = run_case_with(&case, false, None).unwrap();
        // (Through JSON text both: serde_json's parser rounds some numbers by an ulp.)
        let mut expected: Value =
            serde_json::from_str(&serde_json::to_string(&summary).unwrap()).unwrap();
        let mut got = v["summary"].clone();
        for s in [&mut expected, &mut got] {
            assert!(s["wall_time_s"].as_f64().unwrap() > 0.0);
            s.as_object_mut().unwrap().remove("wall_time_s");
        }
        assert_eq!(got, expected);
        assert_eq!(
            v["command"],
            "invsim inverse paper-5.1a --set loop3_peak=45deg --set stop_time=20"
        );
        assert_eq!(v["file_command"], "invsim inverse paper-5.1a.json");
        assert_eq!(v["time"].as_array().unwrap().len(), run.samples.len());
        // Output, actuator for each of the three loops, and where the vehicle goes.
        assert_eq!(v["panels"].as_array().unwrap().len(), 7);
        let advice = v["advice"].as_array().unwrap();
        assert!(
            advice[0]
                .as_str()
                .unwrap()
                .starts_with("paper-5.1a: closed loop linearised")
        );
        // The CSV is the table `invsim inverse --out` writes.
        let csv = ask(
            r#"{"op": "csv", "case": "paper-5.1a", "set": ["loop3_peak=45deg", "stop_time=20"]}"#,
        );
        let (names, rows) = history_table(&case, &run, &[]);
        let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        assert_eq!(
            csv["csv"],
            table_text(&refs, rows.iter().map(|r| r.as_slice()))
        );
    }

    /// REMUS 100's cases run in the explorer as in the CLI: the same summary, its commands
    /// and applied positions in the CSV, its own settings as controls and in the case file.
    #[test]
    fn a_remus100_case_runs_as_the_cli_runs_it() {
        let sets = r#"["stop_time=8", "current_speed=0.3", "loop2_size=30deg"]"#;
        let v = ask(&format!(r#"{{"case": "remus100-turn", "set": {sets}}}"#));
        assert_eq!(v["ok"], true, "{v}");
        let mut case = Case::load("remus100-turn").unwrap();
        for (n, x) in [
            ("stop_time", "8"),
            ("current_speed", "0.3"),
            ("loop2_size", "30deg"),
        ] {
            case.set(n, x).unwrap();
        }
        let summary = crate::case::run::case_summary(&case).unwrap();
        let mut expected: Value =
            serde_json::from_str(&serde_json::to_string(&summary).unwrap()).unwrap();
        let mut got = v["summary"].clone();
        for s in [&mut expected, &mut got] {
            s.as_object_mut().unwrap().remove("wall_time_s");
        }
        assert_eq!(got, expected);
        assert!(
            got["actuators"]["delta_r_actual"]["max"].as_f64().unwrap() > 0.0,
            "{got}"
        );
        // Its limits (of the applied positions), in display units; REMUS 100 has no rate limits.
        let controls = v["controls"].as_array().unwrap();
        let names: Vec<&str> = controls
            .iter()
            .map(|c| c["name"].as_str().unwrap())
            .collect();
        let rudder = controls
            .iter()
            .find(|c| c["name"] == "delta_r_max")
            .unwrap();
        assert_eq!(rudder["unit"], "deg");
        assert!((rudder["value"].as_f64().unwrap() - 15.0).abs() < 1e-12);
        assert!(
            names.contains(&"n_max") && names.contains(&"delta_s_max"),
            "{names:?}"
        );
        assert!(!names.iter().any(|n| n.ends_with("_rate_max")), "{names:?}");
        // The saved case file is REMUS 100's, with the current among its parameters.
        let saved = Case::parse(v["case_file"].as_str().unwrap(), "saved.json").unwrap();
        assert_eq!(saved.file.vehicle, Vehicle::Remus100);
        assert_eq!(saved.remus, case.remus);
        assert_eq!(saved.file.loops, case.file.loops);
        let csv = ask(&format!(
            r#"{{"op": "csv", "case": "remus100-turn", "set": {sets}}}"#
        ));
        let header = csv["csv"]
            .as_str()
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string();
        assert!(
            header.contains("delta_r_actual") && header.contains("n_actual"),
            "{header}"
        );
        // The case list names each case's vehicle, REMUS 100's among them.
        let cases = ask(r#"{"op": "cases"}"#);
        let cases = cases.as_array().unwrap();
        let remus: Vec<&Value> = cases
            .iter()
            .filter(|c| c["vehicle"] == "remus100")
            .collect();
        assert!(remus.len() >= 3, "{cases:?}");
        assert!(remus.iter().all(|c| c["vehicle_title"] == "REMUS 100"
            && c["name"].as_str().unwrap().starts_with("remus100-")));
        assert!(
            cases
                .iter()
                .any(|c| c["name"] == "paper-5.1a" && c["vehicle"] == "nps-auv-ii")
        );
    }

    /// A slider that changes the manoeuvre says so in the title and the description.
    #[test]
    fn a_shaping_setting_shows_in_the_title() {
        let v = ask(r#"{"case": "paper-5.1a", "set": ["loop3_peak=45deg", "stop_time=5"]}"#);
        assert_eq!(v["ok"], true, "{v}");
        for key in ["title", "description"] {
            assert!(
                v[key]
                    .as_str()
                    .unwrap()
                    .contains("[as set: loop3_peak=45deg]"),
                "{key}: {v}"
            );
        }
    }

    /// The page's two steps for one setting: the plots, then the verified run of the same
    /// solution, are what one `run` gives; a different setting is solved anew.
    #[test]
    fn plots_first_then_the_run_give_what_the_run_alone_does() {
        let req =
            r#"{"case": "paper-4.3", "set": ["loop3_start=5", "stop_time=15", "loop3_size=0.02"]}"#;
        let alone = ask(req);
        let plots = ask(&req.replace("{", r#"{"op": "plots", "#));
        assert_eq!(plots["ok"], true, "{plots}");
        let then = ask(req);
        assert_eq!(plots["panels"], alone["panels"]);
        assert_eq!(then["panels"], alone["panels"]);
        let strip = |v: &Value| {
            let mut s = v["summary"].clone();
            s.as_object_mut().unwrap().remove("wall_time_s");
            s
        };
        assert_eq!(strip(&then), strip(&alone));
        let other = ask(&req.replace("0.02", "0.03"));
        assert_ne!(strip(&other), strip(&alone));
        assert_ne!(other["panels"], alone["panels"]);
    }

    #[test]
    fn the_controls_are_the_case_settings_in_display_units() {
        let v = ask(r#"{"case": "paper-5.1a", "set": ["stop_time=10"]}"#);
        let controls = v["controls"].as_array().unwrap();
        let find = |n: &str| controls.iter().find(|c| c["name"] == n).unwrap().clone();
        let peak = find("loop3_peak");
        assert_eq!(
            (peak["unit"].as_str(), peak["suffix"].as_str()),
            (Some("deg"), Some("deg"))
        );
        assert!((peak["value"].as_f64().unwrap() - 30.0).abs() < 1e-12);
        assert_eq!(find("loop3_duration")["unit"], "s");
        assert_eq!(find("loop3_duration")["suffix"], "");
        assert_eq!(find("n_max")["unit"], "rpm");
        assert_eq!(find("step")["value"], 0.01);
        let steps: Vec<f64> = serde_json::from_value(find("step")["choices"].clone()).unwrap();
        assert!(steps.contains(&0.01) && steps.contains(&0.02) && steps.contains(&0.005));
        for h in &steps {
            let k = 0.1 / h;
            assert!((k - k.round()).abs() < 1e-9, "{h} does not divide 0.1");
        }
        // Every control's value, written back as the page writes it, leaves the case as it was.
        let mut base = Case::load("paper-5.1a").unwrap();
        base.set("stop_time", "10").unwrap();
        for c in controls {
            let mut case = base.clone();
            let text = format!(
                "{}{}",
                c["value"].as_f64().unwrap(),
                c["suffix"].as_str().unwrap()
            );
            case.set(c["name"].as_str().unwrap(), &text).unwrap();
            let (a, b) = (case.settings(), base.settings());
            assert_eq!((a.step, a.stop), (b.step, b.stop), "{}", c["name"]);
            for (x, y) in case.file.loops.iter().zip(&base.file.loops) {
                for ((_, p), (_, q)) in x.reference.fields().iter().zip(y.reference.fields()) {
                    assert!(
                        (p - q).abs() <= 1e-12 * q.abs(),
                        "{}: {p} vs {q}",
                        c["name"]
                    );
                }
            }
        }
    }

    #[test]
    fn the_case_file_holds_the_settings() {
        let v = ask(
            r#"{"case": "paper-5.1a", "set": ["loop3_peak=45deg", "Mds=-0.045", "n_max=1400rpm", "stop_time=10"]}"#,
        );
        let text = v["case_file"].as_str().unwrap();
        let mut direct = Case::load("paper-5.1a").unwrap();
        for (n, x) in [
            ("loop3_peak", "45deg"),
            ("Mds", "-0.045"),
            ("n_max", "1400rpm"),
            ("stop_time", "10"),
        ] {
            direct.set(n, x).unwrap();
        }
        let saved = Case::parse(text, "saved.json").unwrap();
        assert_eq!(saved.config, direct.config);
        assert_eq!(saved.file.loops, direct.file.loops);
        // A pasted case: the commands name the saved file, with the settings in it.
        let pasted = serde_json::json!({"case_text": text, "set": ["loop3_gain=120"]});
        let p = ask(&pasted.to_string());
        assert_eq!(p["command"], "invsim inverse paper-5.1a.json");
        assert!(p["case_file"].as_str().unwrap().contains("\"gain\": 120.0"));
    }

    #[test]
    fn bad_input_gets_the_cli_message() {
        let e = error_of(r#"{"case": "paper-5.1a", "set": ["loop3_peek=45deg"]}"#);
        assert!(
            e.starts_with("error: unknown name 'loop3_peek' (did you mean 'loop3_peak'?)"),
            "{e}"
        );
        let e = error_of(r#"{"case": "paper-5.1a", "set": ["loop3_peak"]}"#);
        assert_eq!(e, "error: --set 'loop3_peak': expected NAME=VALUE");
        let e = error_of(r#"{"case": "paper-5.1a", "set": ["loop3_peak=lots"]}"#);
        assert!(
            e.contains("'lots'") && e.contains("a number in SI units"),
            "{e}"
        );
        let e = error_of(r#"{"case": "paper-9"}"#);
        assert!(
            e.contains("case 'paper-9': expected a built-in case (paper-4.1"),
            "{e}"
        );
        let e = error_of(r#"{"case_text": "{\"name\": 3"}"#);
        assert!(e.starts_with("error: the pasted case:1: "), "{e}");
        let e = error_of(r#"{"case": "paper-5.1-sweep"}"#);
        assert!(e.contains("a sweep over loop3_peak"), "{e}");
        let e = error_of(r#"{"op": "plot"}"#);
        assert_eq!(e, "error: op 'plot': expected run, plots, csv or cases");
        let e = error_of(r#"{"case": "paper-5.1a", "colour": "red"}"#);
        assert!(e.contains("unknown field `colour`"), "{e}");
        assert!(error_of("{}").contains("no case"));
        // A gain that makes the pitch loop diverge: the warnings come with the error.
        let v = ask(r#"{"case": "paper-5.1a", "set": ["loop3_gain=1e6"]}"#);
        assert_eq!(v["ok"], false);
        assert!(
            v["error"]
                .as_str()
                .unwrap()
                .contains("the closed loop became unstable"),
            "{v}"
        );
        let w = v["warnings"].as_array().unwrap();
        assert!(
            w[0].as_str()
                .unwrap()
                .contains("loop 3 (theta -> delta_s) gain 1000000"),
            "{v}"
        );
    }

    /// Cut requests and random bytes: every answer is JSON, and nothing panics.
    #[test]
    fn no_request_makes_the_engine_panic() {
        let good = r#"{"op": "run", "case": "paper-4.3", "set": ["stop_time=2", "step=0.02"]}"#;
        for end in 0..good.len() {
            let _ = ask(&good[..end]);
        }
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..200 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let alphabet = b"{}[]\":,0 -e1.5runcaset=";
            let bytes: Vec<u8> = (0..(x % 40))
                .map(|k| alphabet[((x >> k) % alphabet.len() as u64) as usize])
                .collect();
            let _ = ask(&String::from_utf8_lossy(&bytes));
        }
        for set in [
            "step=0",
            "step=-1",
            "stop_time=-5",
            "interval=1e-9",
            "loop3_duration=0",
            "u=-3",
            "n_max=-1",
        ] {
            let v = ask(&format!(
                r#"{{"case": "paper-4.3", "set": ["{set}", "stop_time=2"]}}"#
            ));
            assert!(v["ok"] == false || v["summary"].is_object(), "{set}: {v}");
        }
    }
}
