//! Case files: a small declarative JSON format describing an inverse simulation of the AUV
//! (loops, reference profiles, initial states, parameters, step, interval, stop time), the
//! built-in paper cases (the files under examples/cases), and overrides by name (`--set`).
//!
//! Numbers may be written with a display unit as a string: `"peak": "30deg"`, `"n_max": "1400rpm"`.

pub mod advice;
pub mod builtin;
pub mod display;
pub mod history;
pub mod locate;
pub mod panels;
pub mod run;
pub mod sensitivity;
pub mod vehicle;

use crate::error::ParamError;
use crate::inverse::{Inverter, Loop};
use crate::model::auv::{INPUT_NAMES, STATE_NAMES};
use crate::model::remus100::config::RemusConfig;
use crate::model::{AuvConfig, AuvModel};
use crate::simulation::RunSettings;
use crate::simulation::forward::{DEFAULT_INTERVAL, DEFAULT_STEP};
use crate::simulation::profile::{PROFILE_FIELDS, Reference};
use locate::Step;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
pub use vehicle::{CaseVehicle, Vehicle};

/// The run-time settings every case has (times in s).
pub const TIME_SETTINGS: [&str; 4] = ["start_time", "stop_time", "step", "interval"];

/// A `--set NAME=VALUE` (CLI, explorer) split and trimmed, or an error naming it.
pub fn set_pair(s: &str) -> Result<(&str, &str), String> {
    s.split_once('=')
        .map(|(a, b)| (a.trim(), b.trim()))
        .ok_or_else(|| format!("--set '{s}': expected NAME=VALUE"))
}

/// One loop as a case file writes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoopSpec {
    /// A state name: u v w p q r x y z phi theta psi.
    pub output: String,
    /// An input name: delta_r delta_s delta_bp delta_bs n B.
    pub actuator: String,
    /// Gain magnitude, SI units (actuator unit per output unit).
    pub gain: f64,
    /// Explicit loop sign (+1 or -1); by default derived from the control effectiveness.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sign: Option<f64>,
    /// Integral gain magnitude; 0 (the default) is the paper's proportional loop.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub integral_gain: f64,
    /// Output-rate gain magnitude (actuator unit per output unit per second): the loop adds
    /// rate_gain (reference' - output'); 0 (the default) is the paper's method. For positions
    /// and angles (their rate follows from the body velocities).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rate_gain: f64,
    /// The required output: a list of profile terms that add.
    pub reference: Reference,
    /// In an FMU exported for this case, the reference comes from the input
    /// `loopK_reference_input` (a guidance component drives it; its start value is `reference` at
    /// the start time). `invsim inverse` follows `reference`.
    #[serde(default, skip_serializing_if = "is_false")]
    pub external: bool,
}

impl LoopSpec {
    /// The loop in index form, its output and actuator found by the caller (the vehicle's names
    /// or a plant's).
    pub fn to_loop(&self, output: usize, actuator: usize) -> Loop {
        Loop {
            output,
            actuator,
            gain: self.gain,
            sign: self.sign,
            integral_gain: self.integral_gain,
            rate_gain: self.rate_gain,
            reference: self.reference.clone(),
        }
    }
}

/// A loop's own settings (`loopK_<field>`), besides its profile's.
pub const LOOP_FIELDS: [&str; 4] = ["gain", "sign", "integral_gain", "rate_gain"];

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn is_false(v: &bool) -> bool {
    !*v
}

/// A plant FMU in place of the built-in vehicle: loops, `initial`, `inputs` and `parameters`
/// then name the plant's variables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSpec {
    /// The .fmu, relative to the case file.
    pub fmu: String,
    /// `model-exchange` or `co-simulation`; absent: Model Exchange where the FMU offers it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// Co-Simulation plants: `sampled` (the default) or `predictor-corrector`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scheme: Option<String>,
    /// Amplitude limits of the looped inputs, by name (SI, or with a display unit); an input
    /// without one takes its declared min/max (symmetric), else none.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub limits: BTreeMap<String, f64>,
}

/// A repeated run over one setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    /// The setting varied, as `--set` names it (e.g. `loop3_peak`).
    pub set: String,
    pub values: Vec<f64>,
}

/// A case file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// The built-in vehicle the case flies (`nps-auv-ii`, the default, or `remus100`);
    /// `initial`, `inputs`, `parameters` and the loops name its states, inputs and settings.
    #[serde(default, skip_serializing_if = "is_nps")]
    pub vehicle: Vehicle,
    /// What the paper reports for this case (documentation only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper: Option<String>,
    #[serde(default)]
    pub start_time: f64,
    pub stop_time: f64,
    #[serde(default = "default_step")]
    pub step: f64,
    #[serde(default = "default_interval")]
    pub interval: f64,
    /// States set explicitly; they override the closed-loop trim.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub initial: BTreeMap<String, f64>,
    /// Commands of inputs no loop drives (default 0, B = W).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub inputs: BTreeMap<String, f64>,
    /// Model parameters and settings by name (numbers, or strings for options).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub parameters: BTreeMap<String, Value>,
    pub loops: Vec<LoopSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<Sweep>,
    /// A plant FMU instead of the built-in NPS AUV II.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plant: Option<PlantSpec>,
}

fn is_nps(v: &Vehicle) -> bool {
    *v == Vehicle::NpsAuv2
}

fn default_step() -> f64 {
    DEFAULT_STEP
}
fn default_interval() -> f64 {
    DEFAULT_INTERVAL
}

/// A loaded, validated case: the file plus the model configuration it implies.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    pub file: CaseFile,
    pub config: AuvConfig,
    /// The REMUS 100 model's settings (used when the case flies it).
    pub remus: RemusConfig,
    /// The folder of the case file (a plant FMU's path is relative to it).
    pub dir: std::path::PathBuf,
}

/// Replace strings with a display unit ("30deg", "1400rpm") by SI numbers, everywhere.
fn convert_units(v: &mut Value) {
    match v {
        Value::String(s) => {
            let t = s.trim();
            if crate::units::DISPLAY_UNITS
                .iter()
                .any(|(u, _)| t.ends_with(u))
                && let Ok(x) = crate::units::parse_value("", t)
                && let Some(n) = serde_json::Number::from_f64(x)
            {
                *v = Value::Number(n);
            }
        }
        Value::Array(a) => a.iter_mut().for_each(convert_units),
        Value::Object(o) => o.values_mut().for_each(convert_units),
        _ => {}
    }
}

/// Replace `{"kind": "table", "file": "f.csv", "column": "c"}` by the table's times and values
/// (the file's `time` column and column `c`, linear interpolation between rows).
fn load_tables(v: &mut Value, dir: &Path) -> Result<(), ParamError> {
    match v {
        Value::Array(a) => a.iter_mut().try_for_each(|x| load_tables(x, dir)),
        Value::Object(o) => {
            if o.get("kind").and_then(Value::as_str) == Some("table")
                && let Some(file) = o.get("file").and_then(Value::as_str).map(String::from)
            {
                let column = o
                    .get("column")
                    .and_then(Value::as_str)
                    .ok_or_else(|| bad("table", &file, "a \"column\" naming the table's column"))?
                    .to_string();
                let path = dir.join(&file);
                let t = crate::io::csv::read_table(&path).map_err(|e| bad("table", &file, e))?;
                let find = |name: &str| {
                    t.names.iter().position(|n| n == name).ok_or_else(|| {
                        bad(
                            "table",
                            &file,
                            format!("a column '{name}'; it has {}", t.names.join(", ")),
                        )
                    })
                };
                let (ti, ci) = (find("time")?, find(&column)?);
                let times: Vec<Value> = t.rows.iter().map(|r| Value::from(r[ti])).collect();
                let values: Vec<Value> = t.rows.iter().map(|r| Value::from(r[ci])).collect();
                o.remove("file");
                o.remove("column");
                o.insert("times".into(), Value::Array(times));
                o.insert("values".into(), Value::Array(values));
                return Ok(());
            }
            o.values_mut().try_for_each(|x| load_tables(x, dir))
        }
        _ => Ok(()),
    }
}

/// serde_path_to_error's path as locate's steps.
fn steps(path: &serde_path_to_error::Path) -> Vec<Step> {
    use serde_path_to_error::Segment;
    path.iter()
        .filter_map(|s| match s {
            Segment::Seq { index } => Some(Step::Index(*index)),
            Segment::Map { key } => Some(Step::Key(key.clone())),
            Segment::Enum { variant } => Some(Step::Key(variant.clone())),
            Segment::Unknown => None,
        })
        .collect()
}

/// serde's message, with the hint a reader needs where a number was written as words.
fn format_message(message: &str) -> String {
    if !(message.starts_with("invalid type: string") && message.ends_with("expected f64")) {
        return message.to_string();
    }
    let units: Vec<&str> = crate::units::DISPLAY_UNITS
        .iter()
        .map(|(u, _)| *u)
        .collect();
    // The string serde quotes: `invalid type: string "30degs", expected f64`.
    let text = message
        .split_once('"')
        .and_then(|(_, rest)| rest.rsplit_once('"'))
        .map(|(t, _)| t.trim());
    match text {
        Some(t) if t.parse::<f64>().is_ok() => format!(
            "\"{t}\" is a number in quotes: write {t} without them, or a number and a display \
             unit ({})",
            units.join(", ")
        ),
        Some(t) => {
            let split = t
                .find(|c: char| c.is_ascii_alphabetic())
                .filter(|&i| t[..i].trim().parse::<f64>().is_ok());
            match split {
                Some(i) => format!(
                    "\"{t}\": unknown unit '{}' (the display units are {}): write a number in SI \
                     units, or a number and one of those",
                    t[i..].trim(),
                    units.join(", ")
                ),
                None => format!(
                    "\"{t}\" is not a number: write a number in SI units, or a string of a number \
                     and a display unit (\"30deg\", \"1400rpm\")"
                ),
            }
        }
        None => format!(
            "{message}: write a number in SI units, or a string of a number and a display unit \
             (\"30deg\", \"1400rpm\")"
        ),
    }
}

fn bad(name: &str, text: impl ToString, expected: impl ToString) -> ParamError {
    ParamError::BadText {
        name: name.to_string(),
        text: text.to_string(),
        expected: expected.to_string(),
    }
}

impl Case {
    /// A built-in case by name, or a case file by path.
    pub fn load(name_or_path: &str) -> Result<Case, ParamError> {
        if let Some(text) = builtin::text(name_or_path) {
            return Case::parse(text, name_or_path);
        }
        let p = Path::new(name_or_path);
        if !p.exists() {
            // A path (it has a folder or an extension) names a missing file; a bare word is
            // more likely a mistyped built-in case.
            let looks_like_file = p.extension().is_some() || p.components().count() > 1;
            let cwd = std::env::current_dir()
                .map(|d| d.display().to_string())
                .unwrap_or_else(|_| "the working directory".into());
            let builtins = builtin::NAMES.join(", ");
            return Err(bad(
                "CASE",
                name_or_path,
                if looks_like_file {
                    format!(
                        "an existing case file (there is no such file, relative to {cwd}), or a built-in case: {builtins}"
                    )
                } else {
                    format!(
                        "a built-in case ({builtins}), or a case file (there is no file of that name in {cwd})"
                    )
                },
            ));
        }
        let text = std::fs::read_to_string(p).map_err(|e| bad("CASE", name_or_path, e))?;
        let mut case = Case::parse(&text, name_or_path)?;
        case.own_copy(&text, p);
        Ok(case)
    }

    /// A case file that carries a built-in case's name, description or paper text but not its
    /// manoeuvre is the user's own edited copy: the built-in's description and the paper's
    /// figures (which describe the original) give way to a note saying what it was copied from;
    /// it keeps its own name, or takes its file's when it kept the built-in's. A copy that only
    /// renames the built-in, or does not change it at all, stays as it is.
    fn own_copy(&mut self, text: &str, path: &Path) {
        let described_so = |n: &str| -> bool {
            builtin::text(n)
                .and_then(|t| Case::parse(t, n).ok())
                .is_some_and(|b| {
                    (!self.file.description.is_empty()
                        && b.file.description == self.file.description)
                        || (self.file.paper.is_some() && b.file.paper == self.file.paper)
                })
        };
        let Some(original_name) = builtin::text(&self.file.name)
            .map(|_| self.file.name.clone())
            .or_else(|| {
                builtin::NAMES
                    .iter()
                    .find(|n| described_so(n))
                    .map(|n| n.to_string())
            })
        else {
            return;
        };
        let Some(original) = builtin::text(&original_name) else {
            return;
        };
        // The same manoeuvre whatever the name: not an edited copy.
        let without_name = |t: &str| {
            serde_json::from_str::<Value>(t).ok().map(|mut v| {
                if let Some(o) = v.as_object_mut() {
                    o.remove("name");
                }
                v
            })
        };
        if without_name(text).is_some() && without_name(text) == without_name(original) {
            return;
        }
        if self.file.name == original_name {
            self.file.name = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.is_empty() && *s != original_name)
                .unwrap_or_else(|| format!("{original_name}-edited"));
        }
        self.file.description = format!(
            "edited copy of built-in case {original_name} (whose description was: {})",
            self.file.description
        );
        self.file.paper = None;
    }

    /// After `--set` changed a loop's reference (a shaping value): the description says so, and
    /// the paper's figures, which describe the manoeuvre as it was, are not printed.
    fn note_shaping(&mut self, name: &str, text: &str) {
        const TAG: &str = "[as set: ";
        let item = format!("{name}={}", text.trim());
        let d = &mut self.file.description;
        if d.ends_with(']') && d.contains(TAG) {
            d.pop();
            d.push_str(&format!(", {item}]"));
        } else {
            if !d.is_empty() {
                d.push(' ');
            }
            d.push_str(&format!("{TAG}{item}]"));
        }
        self.file.paper = None;
    }

    /// Parse case-file text (`origin` names it in messages; a table term's `file` is read
    /// relative to `origin`'s folder).
    pub fn parse(text: &str, origin: &str) -> Result<Case, ParamError> {
        let at = |path: Vec<Step>, message: String| ParamError::CaseFile {
            origin: origin.to_string(),
            line: locate::line_of(text, &path),
            path: locate::path_text(&path),
            message,
        };
        let mut v: Value = serde_json::from_str(text).map_err(|e| ParamError::CaseFile {
            origin: origin.to_string(),
            line: Some(e.line()),
            path: String::new(),
            message: format!("not valid JSON: {e}"),
        })?;
        convert_units(&mut v);
        let dir = Path::new(origin).parent().unwrap_or(Path::new("."));
        load_tables(&mut v, dir)?;
        let file: CaseFile = serde_path_to_error::deserialize(v).map_err(|e| {
            let path = steps(e.path());
            let message = format_message(&e.inner().to_string());
            at(path, message)
        })?;
        // A plant case names the plant's variables: they are checked when the plant opens.
        let plant = file.plant.is_some();
        let parameters = if plant {
            BTreeMap::new()
        } else {
            file.parameters.clone()
        };
        let mut case = Case {
            file,
            config: AuvConfig::default(),
            remus: RemusConfig::default(),
            dir: dir.to_path_buf(),
        };
        for (name, value) in &parameters {
            let key = || vec![Step::Key("parameters".into()), Step::Key(name.clone())];
            let text = match value {
                Value::String(s) => s.clone(),
                Value::Number(n) => n.to_string(),
                other => return Err(at(key(), format!("{other} is not a number or a string"))),
            };
            case.set_model(name, &text)
                .map_err(|e| at(key(), e.to_string()))?;
        }
        if case.file.vehicle == Vehicle::Remus100 {
            // The hull as a whole (L > diam, zg > zb), before anything runs.
            case.remus
                .build()
                .map_err(|e| at(vec![Step::Key("parameters".into())], e.to_string()))?;
        }
        case.check_times()
            .map_err(|(field, message)| at(vec![Step::Key(field.into())], message))?;
        if !plant {
            case.check_names()
                .map_err(|(path, e)| at(path, e.to_string()))?;
        }
        Ok(case)
    }

    /// The run's times as a case file gives them: finite, a step and an interval > 0, the stop
    /// after the start; else the field and what is wrong.
    fn check_times(&self) -> Result<(), (&'static str, String)> {
        let f = &self.file;
        for (field, value, positive) in [
            ("start_time", f.start_time, false),
            ("stop_time", f.stop_time, false),
            ("step", f.step, true),
            ("interval", f.interval, true),
        ] {
            if !value.is_finite() || (positive && value <= 0.0) {
                return Err((
                    field,
                    format!(
                        "{field} = {value}: expected a finite number of seconds{}",
                        if positive { " > 0" } else { "" }
                    ),
                ));
            }
        }
        if f.stop_time <= f.start_time {
            return Err((
                "stop_time",
                format!(
                    "stop_time = {}: expected a time after start_time = {} s",
                    f.stop_time, f.start_time
                ),
            ));
        }
        Ok(())
    }

    /// Every loop's output and actuator, and every initial state and input, is a name the
    /// model has; else the path of the first that is not.
    fn check_names(&self) -> Result<(), (Vec<Step>, ParamError)> {
        let key = |k: &str| Step::Key(k.to_string());
        for (i, l) in self.file.loops.iter().enumerate() {
            let at = |field| vec![key("loops"), Step::Index(i), key(field)];
            self.state_index(&l.output).map_err(|e| (at("output"), e))?;
            self.input_index(&l.actuator)
                .map_err(|e| (at("actuator"), e))?;
        }
        for k in self.file.initial.keys() {
            self.state_index(k)
                .map_err(|e| (vec![key("initial"), key(k)], e))?;
        }
        for k in self.file.inputs.keys() {
            self.input_index(k)
                .map_err(|e| (vec![key("inputs"), key(k)], e))?;
        }
        Ok(())
    }

    /// Names `--set` accepts besides the model's settings.
    pub fn case_setting_names(&self) -> Vec<String> {
        let mut v = Vec::new();
        for k in 1..=self.file.loops.len() {
            for f in LOOP_FIELDS.iter().chain(PROFILE_FIELDS.iter()) {
                v.push(format!("loop{k}_{f}"));
            }
        }
        v.extend(TIME_SETTINGS.map(String::from));
        v
    }

    /// Override anything by name: `loopK_gain|sign|integral_gain|<profile field>`, a state or
    /// `initial_<state>` (initial value), an input (fixed command), run times, or a model
    /// setting. Numbers may carry a display unit (`30deg`). The FMU applies its parameters
    /// through the same names ([`Case::set_number`]).
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        if crate::model::options::is_option(name) {
            return self.set_model(name, text);
        }
        if self.file.plant.is_some() && loop_setting(name).is_none() {
            // A plant case: `initial_<state>` starts a plant state, any other name that is not
            // a run setting is a plant parameter (checked against the plant when it opens).
            if !TIME_SETTINGS.contains(&name) {
                let v = crate::units::parse_value(name, text)?;
                match name.strip_prefix("initial_") {
                    Some(state) => {
                        self.file.initial.insert(state.to_string(), v);
                    }
                    None => {
                        self.file
                            .parameters
                            .insert(name.to_string(), serde_json::Value::from(v));
                    }
                }
                return Ok(());
            }
        }
        if !self.has_setting(name) {
            return Err(self.unknown(name));
        }
        let v = crate::units::parse_value(name, text)?;
        let shaping = loop_setting(name).is_some_and(|(_, f)| PROFILE_FIELDS.contains(&f));
        let before = shaping.then(|| self.file.loops.clone());
        self.set_number(name, v)?;
        if before.is_some_and(|b| b != self.file.loops) {
            self.note_shaping(name, text);
        }
        Ok(())
    }

    /// Whether [`Case::set`] takes `name`.
    pub fn has_setting(&self, name: &str) -> bool {
        if let Some((_, field)) = loop_setting(name) {
            // A loop number out of range is reported by set_number, naming the range.
            return LOOP_FIELDS.contains(&field) || PROFILE_FIELDS.contains(&field);
        }
        let state = name.strip_prefix("initial_").unwrap_or(name);
        let v = self.file.vehicle;
        v.state_names().contains(&state)
            || v.input_names().contains(&name)
            || TIME_SETTINGS.contains(&name)
            || v.has_setting(name)
    }

    fn unknown(&self, name: &str) -> ParamError {
        // A setting of the other vehicle: say whose it is.
        let here = self.file.vehicle;
        if let Some(other) = Vehicle::ALL
            .into_iter()
            .find(|o| *o != here && o.has_setting(name))
        {
            return ParamError::OtherVehicle {
                name: name.to_string(),
                owner: other.title(),
                owner_key: other.name(),
                vehicle: here.title(),
                vehicle_key: here.name(),
            };
        }
        let mut valid = self.case_setting_names();
        valid.extend(here.state_names().iter().map(|s| s.to_string()));
        valid.extend(here.input_names().iter().map(|s| s.to_string()));
        valid.extend(self.model_setting_names());
        ParamError::Unknown {
            name: name.to_string(),
            valid: valid.join(", "),
        }
    }

    /// The settings of the case's vehicle's model.
    pub fn model_setting_names(&self) -> Vec<String> {
        match self.file.vehicle {
            Vehicle::NpsAuv2 => AuvConfig::setting_names(),
            Vehicle::Remus100 => RemusConfig::setting_names(),
        }
    }

    /// Set a setting of the case's vehicle's model from text (an option's spelling, or a number
    /// with an optional display unit); a setting of the other vehicle is refused, naming it.
    fn set_model(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        if !self.file.vehicle.has_setting(name) {
            return Err(self.unknown(name));
        }
        match self.file.vehicle {
            Vehicle::NpsAuv2 => self.config.set(name, text),
            Vehicle::Remus100 => self.remus.set(name, text),
        }
    }

    /// Set a numeric setting by name (SI value); `loopK_sign = 0` restores the derived sign.
    pub fn set_number(&mut self, name: &str, v: f64) -> Result<(), ParamError> {
        if let Some((k, field)) = loop_setting(name) {
            let n = self.file.loops.len();
            let l = self
                .file
                .loops
                .get_mut(k.wrapping_sub(1))
                .ok_or_else(|| bad(name, k, format!("a loop number 1..{n}")))?;
            return match field {
                "gain" => {
                    l.gain = v;
                    Ok(())
                }
                "integral_gain" => {
                    l.integral_gain = v;
                    Ok(())
                }
                "rate_gain" => {
                    l.rate_gain = v;
                    Ok(())
                }
                "sign" => {
                    l.sign = (v != 0.0).then_some(v);
                    Ok(())
                }
                f => l.reference.set(f, v).map_err(|e| bad(name, v, e)),
            };
        }
        let state = name.strip_prefix("initial_").unwrap_or(name);
        if self.file.plant.is_some() && state != name {
            // A plant's state: its name is checked against the plant when it opens.
            self.file.initial.insert(state.to_string(), v);
            return Ok(());
        }
        let vehicle = self.file.vehicle;
        if vehicle.state_names().contains(&state) {
            self.file.initial.insert(state.to_string(), v);
            return Ok(());
        }
        if vehicle.input_names().contains(&name) {
            self.file.inputs.insert(name.to_string(), v);
            return Ok(());
        }
        let f = &mut self.file;
        let slot = match name {
            "start_time" => Some(&mut f.start_time),
            "stop_time" => Some(&mut f.stop_time),
            "step" => Some(&mut f.step),
            "interval" => Some(&mut f.interval),
            _ => None,
        };
        if let Some(slot) = slot {
            *slot = v;
            return Ok(());
        }
        match vehicle {
            Vehicle::NpsAuv2 if AuvConfig::has_setting(name) => self.config.set_number(name, v),
            Vehicle::Remus100 if RemusConfig::has_setting(name) => {
                self.remus.set_number(name, v)?;
                // The hull as a whole: a length no longer than the diameter is refused now.
                self.remus.build().map(|_| ())
            }
            _ => Err(self.unknown(name)),
        }
    }

    /// Run settings of the case.
    pub fn settings(&self) -> RunSettings {
        RunSettings {
            start: self.file.start_time,
            stop: self.file.stop_time,
            step: self.file.step,
            interval: self.file.interval,
        }
    }

    /// The loops in index form.
    pub fn loops(&self) -> Result<Vec<Loop>, ParamError> {
        self.file
            .loops
            .iter()
            .map(|l| Ok(l.to_loop(self.state_index(&l.output)?, self.input_index(&l.actuator)?)))
            .collect()
    }

    /// The amplitude limit of each input's applied value, for the case's vehicle (in input
    /// order).
    pub fn applied_limits(&self) -> Result<Vec<f64>, ParamError> {
        Ok(match self.file.vehicle {
            Vehicle::NpsAuv2 => self.config.build()?.applied_limits().to_vec(),
            Vehicle::Remus100 => self.remus.build()?.applied_limits().to_vec(),
        })
    }

    /// The time constant of the lag between input `i`'s command and its actuator \[s\], where
    /// the case's vehicle has one (REMUS 100: the fins' servos and the propeller's motor).
    pub fn actuator_lag(&self, i: usize) -> Option<f64> {
        match self.file.vehicle {
            Vehicle::NpsAuv2 => None,
            Vehicle::Remus100 => {
                let c = &self.remus.coeffs;
                Some(if i == 2 { c.T_n } else { c.T_delta })
            }
        }
    }

    /// Index of a state of the case's vehicle by name.
    pub fn state_index(&self, name: &str) -> Result<usize, ParamError> {
        index_in(self.file.vehicle.state_names(), name, "output", "a state")
    }

    /// Index of an input of the case's vehicle by name.
    pub fn input_index(&self, name: &str) -> Result<usize, ParamError> {
        index_in(
            self.file.vehicle.input_names(),
            name,
            "actuator",
            "an input",
        )
    }

    /// The inverse problem of an NPS AUV II case (the default vehicle), on the model
    /// [`Case::config`] describes; [`Case::inverter_for`] for any vehicle.
    pub fn inverter(&self) -> Result<Inverter<AuvModel<f64>, 12, 6>, ParamError> {
        self.require_nps()?;
        self.inverter_for()
    }

    /// Refuses a case of another vehicle than NPS AUV II, for the parts of invsim that run
    /// only those so far.
    pub fn require_nps(&self) -> Result<(), ParamError> {
        if self.file.vehicle != Vehicle::NpsAuv2 {
            return Err(ParamError::CaseFile {
                origin: self.file.name.clone(),
                line: None,
                path: "vehicle".into(),
                message: format!(
                    "this case flies {}: this call takes NPS AUV II cases (Case::inverter_for \
                     and sensitivity_of take a case of any vehicle)",
                    self.file.vehicle.title()
                ),
            });
        }
        Ok(())
    }

    /// The inverse problem on the case's vehicle `V` (the model its settings describe).
    pub fn inverter_for<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
        &self,
    ) -> Result<Inverter<V, NX, NU>, ParamError> {
        if let Some(p) = &self.file.plant {
            return Err(ParamError::CaseFile {
                origin: self.file.name.clone(),
                line: None,
                path: "plant".into(),
                message: format!(
                    "this case names a plant FMU ({}); `invsim inverse`, `sweep`, `analyse` and \
                     `export --case` run plant cases (not pairing)",
                    p.fmu
                ),
            });
        }
        let model = V::from_case(self)?;
        let mut fixed: SVector<f64, NU> = model.default_input();
        for (k, v) in &self.file.inputs {
            fixed[self.input_index(k)?] = *v;
        }
        let mut initial = Vec::new();
        let mut base = SVector::<f64, NX>::zeros();
        for (k, v) in &self.file.initial {
            let i = self.state_index(k)?;
            initial.push((i, *v));
            base[i] = *v;
        }
        Ok(Inverter {
            model,
            loops: self.loops()?,
            fixed,
            base,
            initial,
            settings: self.settings(),
        })
    }
}

/// `loopK_field` as (K, field).
fn loop_setting(name: &str) -> Option<(usize, &str)> {
    let rest = name.strip_prefix("loop")?;
    let (k, field) = rest.split_once('_')?;
    Some((k.parse().ok()?, field))
}

/// Index of `name` in `names` (the states or inputs of a vehicle), else the error naming them.
fn index_in(names: &[&str], name: &str, field: &str, what: &str) -> Result<usize, ParamError> {
    names
        .iter()
        .position(|s| *s == name)
        .ok_or_else(|| bad(field, name, format!("{what}: {}", names.join(", "))))
}

/// Index of an NPS AUV II state by name.
pub fn state_index(name: &str) -> Result<usize, ParamError> {
    STATE_NAMES.iter().position(|s| *s == name).ok_or_else(|| {
        bad(
            "output",
            name,
            format!("a state: {}", STATE_NAMES.join(", ")),
        )
    })
}

/// Index of an NPS AUV II input by name.
pub fn input_index(name: &str) -> Result<usize, ParamError> {
    INPUT_NAMES.iter().position(|s| *s == name).ok_or_else(|| {
        bad(
            "actuator",
            name,
            format!("an input: {}", INPUT_NAMES.join(", ")),
        )
    })
}
