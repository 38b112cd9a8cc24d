//! The variable table of an inverse FMU exported for a plant case (`invsim export --case
//! PLANT.json`): the plant's inputs (the inverse solution) and states by the plant's own names,
//! each loop's reference, error and running largest error, at-limit flags, and as parameters the
//! loops' gains, signs and profile fields, the initial states (the case's closed-loop trim), the
//! step and the interval. The plant FMU travels in the resources (resources/plant.fmu) beside the
//! case (resources/case.json, whose plant path is rewritten to it); the binary builds the same
//! table from them at instantiation, so the same GUID.

use super::inverse_table::MAX_LOOPS;
use super::tables::{self, bool_output, int_param, real_output, real_param};
use crate::case::Case;
use crate::fmi::component::Described;
use crate::fmi::component::DescribedCache;
use crate::fmi::variables::{Initial, ModelInfo, VarDef, VarType};
use crate::plant::model::{PlantInfo, plant_inverter};
use std::path::{Path, PathBuf};

/// The plant FMU's file name in the resources.
pub const PLANT_FILE: &str = "plant.fmu";

/// Where the variables are (value reference = index).
#[derive(Clone, Debug)]
pub struct PlantLayout {
    /// The plant's inputs, in its order.
    pub act0: usize,
    /// The plant's states.
    pub state0: usize,
    /// Per loop: reference, error, largest error.
    pub loops: Vec<[usize; 3]>,
    pub limit0: usize,
    pub start_at_trim: usize,
    pub initial0: usize,
    /// Numeric parameters applied through [`Case::set_number`] under their own names.
    pub settings: Vec<usize>,
}

/// What the component needs beside the description.
pub struct PlantCaseSpec {
    pub text: String,
    /// The resources folder (the case's plant path is relative to it).
    pub dir: PathBuf,
    pub case: Case,
    pub info: PlantInfo,
    pub layout: PlantLayout,
}

/// A model identifier from a name: letters, digits and underscores.
fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s.insert(0, 'P');
    }
    s
}

/// The table and layout of the inverse FMU of `case` (whose plant path resolves).
pub fn build(case: &Case) -> Result<(ModelInfo, PlantLayout, PlantInfo), String> {
    let nl = case.file.loops.len();
    if !(1..=MAX_LOOPS).contains(&nl) {
        return Err(format!(
            "case {}: {nl} loops; an FMU runs 1..{MAX_LOOPS}",
            case.file.name
        ));
    }
    if let Some(l) = case.file.loops.iter().find(|l| l.external) {
        return Err(format!(
            "loop on {}: external references are not exported for plant cases yet",
            l.output
        ));
    }
    let (inv, info) = plant_inverter(case).map_err(|e| e.to_string())?;
    let trim = inv
        .trim()
        .map_err(|e| format!("case {}: {e}", case.file.name))?;
    let x0 = inv.start(&trim).z.x;
    let out_unit = |k: usize| unit(&info.state_units[inv.loops[k].output]);
    let mut v: Vec<VarDef> = Vec::new();
    let (act0, state0, loops, limit0) = add_outputs(&mut v, case, &info, &out_unit);
    let start_at_trim = v.len();
    let (initial0, settings) = add_parameters(&mut v, case, &info, x0.as_slice(), &|k| {
        (out_unit(k), unit(&info.input_units[inv.loops[k].actuator]))
    });
    let model_name: &'static str =
        Box::leak(format!("{}Inverse", info.model_name).into_boxed_str());
    let model_identifier: &'static str = Box::leak(identifier(model_name).into_boxed_str());
    let loops_text: Vec<String> = case
        .file
        .loops
        .iter()
        .map(|l| format!("{} -> {}", l.output, l.actuator))
        .collect();
    let description = format!(
        "Inverse simulation of the plant FMU {} (packed in the resources, Model Exchange) by high-gain feedback, built by invsim for case {}: {}",
        info.model_name,
        case.file.name,
        loops_text.join(", ")
    );
    let mut info_md = tables::model_info(model_name, model_identifier, description, v, |i| {
        i.default_start_time = case.file.start_time;
        i.default_stop_time = case.file.stop_time;
        i.default_step = case.file.interval;
    });
    // Units the plant declares but invsim does not know stay without a base unit.
    info_md.units.retain(|u| !u.name.is_empty());
    Ok((
        info_md,
        PlantLayout {
            act0,
            state0,
            loops,
            limit0,
            start_at_trim,
            initial0,
            settings,
        },
        info,
    ))
}

/// Whether the resources folder `dir` holds a case that names a plant (an inverse FMU of a
/// plant, not of the vehicle).
pub fn names_a_plant(dir: Option<&Path>) -> bool {
    dir.and_then(|d| std::fs::read_to_string(d.join("case.json")).ok())
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|v| v.get("plant").is_some())
}

/// The case text an exported plant FMU carries: the plant path rewritten to [`PLANT_FILE`].
pub fn packed_case_text(case: &Case) -> String {
    let mut c = case.clone();
    if let Some(p) = c.file.plant.as_mut() {
        p.fmu = PLANT_FILE.into();
    }
    super::inverse_table::case_text(&c)
}

/// The descriptions built so far in this process (freed at unload).
static PLANTS: DescribedCache = DescribedCache::new();

/// The description of the plant inverse FMU whose resources folder is `dir` and whose case
/// file text is `text`: built on first use (opens the plant FMU and finds the trim).
pub fn described_for(text: &str, dir: &Path) -> Result<&'static Described, String> {
    PLANTS.get_or_make(
        |s: &PlantCaseSpec| s.text == text && s.dir == dir,
        || {
            let mut case = Case::parse(text, "resources/case.json").map_err(|e| e.to_string())?;
            case.dir = dir.to_path_buf();
            let (info, layout, plant) = build(&case)?;
            let mut d = super::described(info);
            d.spec = Some(Box::new(PlantCaseSpec {
                text: text.to_string(),
                dir: dir.to_path_buf(),
                case,
                info: plant,
                layout,
            }));
            Ok(d)
        },
    )
}

/// Free every description.
///
/// # Safety
/// No reference returned by [`described_for`] may be used afterwards.
pub unsafe fn release_plants() {
    unsafe { PLANTS.release() }
}

/// A unit as a description writes it ("1" for none).
fn unit(u: &str) -> String {
    if u.is_empty() {
        "1".to_string()
    } else {
        u.to_string()
    }
}

/// The outputs: the plant's inputs (the inverse solution), its states, each loop's reference,
/// error and largest error, the at-limit flags. Returns (act0, state0, each loop's three,
/// limit0); `out_unit(k)` is loop k's output unit.
fn add_outputs(
    v: &mut Vec<VarDef>,
    case: &Case,
    info: &PlantInfo,
    out_unit: &dyn Fn(usize) -> String,
) -> (usize, usize, Vec<[usize; 3]>, usize) {
    let act0 = v.len();
    for (k, n) in info.input_names.iter().enumerate() {
        v.push(real_output(
            n,
            &unit(&info.input_units[k]),
            Initial::Calculated,
            0.0,
            &format!("Inverse solution: the {n} the required outputs need (after its limit)"),
        ));
    }
    let state0 = v.len();
    for (k, n) in info.state_names.iter().enumerate() {
        v.push(real_output(
            n,
            &unit(&info.state_units[k]),
            Initial::Calculated,
            0.0,
            &format!("State {n} of the plant in the closed loops"),
        ));
    }
    let mut loops = Vec::new();
    for (k, l) in case.file.loops.iter().enumerate() {
        let r = v.len();
        let texts = [
            (
                "reference",
                format!("Loop {}: the required {} now", k + 1, l.output),
            ),
            (
                "error",
                format!("Loop {}: required minus achieved {}", k + 1, l.output),
            ),
            (
                "max_error",
                format!(
                    "Running figure: the largest |loop{}_error| sampled so far",
                    k + 1
                ),
            ),
        ];
        for (what, text) in texts {
            let name = format!("loop{}_{what}", k + 1);
            v.push(real_output(
                &name,
                &out_unit(k),
                Initial::Calculated,
                0.0,
                &text,
            ));
        }
        loops.push([r, r + 1, r + 2]);
    }
    let limit0 = v.len();
    for n in &info.input_names {
        v.push(bool_output(
            &format!("{n}_at_limit"),
            &format!("True while {n} sits at its amplitude limit"),
        ));
    }
    (act0, state0, loops, limit0)
}

/// The parameters: start_at_trim, the initial states (starting at the trim `x0`), each loop's
/// settings (`units_of(k)`: loop k's output and actuator units), step and interval. Returns
/// (initial0, the numeric settings).
fn add_parameters(
    v: &mut Vec<VarDef>,
    case: &Case,
    info: &PlantInfo,
    x0: &[f64],
    units_of: &dyn Fn(usize) -> (String, String),
) -> (usize, Vec<usize>) {
    v.push(int_param(
        "start_at_trim",
        VarType::Boolean,
        1,
        "Start at the closed-loop trim of the initial references (the states the case holds keep their initial_<state>); false: start at the initial_<state> values",
    ));
    let initial0 = v.len();
    for (k, n) in info.state_names.iter().enumerate() {
        v.push(real_param(
            &format!("initial_{n}"),
            x0[k],
            &unit(&info.state_units[k]),
            &format!("Initial {n}; the start value is the case's trim"),
        ));
    }
    let mut settings = Vec::new();
    for (k, l) in case.file.loops.iter().enumerate() {
        let (u, a) = units_of(k);
        tables::loop_parameters(v, &mut settings, k, l, &u, &a, false);
    }
    for (name, x, what) in [
        (
            "step",
            case.file.step,
            "Internal RK4 step of the closed loops",
        ),
        (
            "interval",
            case.file.interval,
            "Sampling interval of the running figures (a multiple of step)",
        ),
    ] {
        settings.push(v.len());
        v.push(real_param(name, x, "s", what).non_negative());
    }
    (initial0, settings)
}
