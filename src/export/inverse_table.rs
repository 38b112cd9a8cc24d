//! The variable table of an inverse FMU (NpsAuvInverse, Remus100Inverse: the case's vehicle
//! picks it) exported for one case: the case's loops, each
//! loop's quantities in its output's unit, its gains and profile fields as parameters starting
//! at the case's values, a reference input only for a loop whose reference is external, the
//! initial states (the case's closed-loop trim), the model's settings, and the exact direct
//! feedthrough of every output. Every start value is the value the case uses, so a master that
//! writes them all runs the case unchanged.
//!
//! The exported case travels in the FMU as resources/case.json; the binary builds the same
//! table from it (and so the same GUID), once per case and process.

use super::inverse_vehicle::InverseVehicle;
use super::tables::{self, bool_output, int_param, real_input, real_output, real_param};
use crate::case::{Case, Vehicle, builtin};
use crate::fmi::component::Described;
use crate::fmi::component::DescribedCache;
use crate::fmi::variables::{Initial, ModelInfo, VarDef, VarType};
use crate::model::AuvModel;
use crate::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};

/// Most loops an FMU can run (one per actuator).
pub const MAX_LOOPS: usize = 6;

/// The case an NpsAuvInverse FMU is exported for when none is named.
pub const DEFAULT_CASE: &str = <AuvModel<f64> as InverseVehicle<12, 6>>::DEFAULT_CASE;

/// Where one loop's variables are.
#[derive(Clone, Debug)]
pub struct LoopVars {
    pub reference: usize,
    pub error: usize,
    pub max_error: usize,
    /// The reference input, for a loop whose reference is external.
    pub input: Option<usize>,
}

/// Where the variables are (value reference = index).
#[derive(Clone, Debug)]
pub struct Layout {
    /// The actuator outputs (the vehicle's inputs: 6 of NPS AUV II, REMUS 100's 3 commands),
    /// in input order.
    pub act0: usize,
    /// The states (12, or REMUS 100's 15).
    pub state0: usize,
    pub loops: Vec<LoopVars>,
    /// The at-limit flags, one per input.
    pub limit0: usize,
    /// shaft_torque, shaft_power, shaft_energy.
    pub shaft0: usize,
    pub rise: usize,
    pub max_abs_y: usize,
    pub start_at_trim: usize,
    /// The `initial_<state>` parameters, one per state.
    pub initial0: usize,
    /// Numeric parameters applied through [`Case::set_number`] under their own names.
    pub settings: Vec<usize>,
    /// The enumeration options (NPS AUV II's propulsion and mass matrix).
    pub options: Vec<usize>,
    pub sensitivity_parameter: usize,
    /// The sensitivity outputs (the inputs, then the states).
    pub sens0: usize,
}

/// What the component needs beside the model description: the case and the layout.
pub struct CaseSpec {
    /// The case as exported (resources/case.json).
    pub text: String,
    pub case: Case,
    pub layout: Layout,
}

/// The case's file text as the FMU carries it (tables inlined, units converted to SI).
pub fn case_text(case: &Case) -> String {
    let mut t = serde_json::to_string_pretty(&case.file).unwrap_or_default();
    t.push('\n');
    t
}

fn loop_output_unit(case: &Case, units: &[&'static str], k: usize) -> &'static str {
    let out = &case.file.loops[k].output;
    case.file
        .vehicle
        .state_names()
        .iter()
        .position(|s| s == out)
        .map_or("1", |i| units[i])
}

fn actuator_index(case: &Case, k: usize) -> usize {
    case.input_index(&case.file.loops[k].actuator).unwrap_or(0)
}

/// The table and layout of the FMU exported for `case`, of the case's vehicle.
pub fn build(case: &Case) -> Result<(ModelInfo, Layout), String> {
    match case.file.vehicle {
        Vehicle::NpsAuv2 => build_for::<AuvModel<f64>, 12, 6>(case),
        Vehicle::Remus100 => build_for::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>(case),
    }
}

/// The variable list as it is built: each variable's index is the one `add` returns; an output
/// fed through directly by the reference inputs of some loops names those loops, and
/// [`Table::resolve`] turns them into the inputs' indices once the inputs are placed (after
/// every output).
#[derive(Default)]
struct Table {
    v: Vec<VarDef>,
    /// (output, the loops whose external reference moves it).
    moved_by: Vec<(usize, Vec<usize>)>,
}

impl Table {
    fn add(&mut self, d: VarDef) -> usize {
        self.v.push(d);
        self.v.len() - 1
    }

    /// An output moved directly by the references of `loops` (those of them that are external).
    fn add_moved(&mut self, d: VarDef, loops: Vec<usize>) -> usize {
        let i = self.add(d);
        self.moved_by.push((i, loops));
        i
    }

    /// Each loop's reference input (None for a loop whose reference is internal) in the
    /// outputs' dependencies.
    fn resolve(&mut self, input_of: &[Option<usize>]) {
        for (i, loops) in std::mem::take(&mut self.moved_by) {
            self.v[i].depends = loops.iter().filter_map(|&k| input_of[k]).collect();
        }
    }
}

/// Where the outputs are.
struct Outputs {
    act0: usize,
    state0: usize,
    loops: Vec<LoopVars>,
    limit0: usize,
    shaft0: usize,
    rise: usize,
    max_abs_y: usize,
}

/// [`build`] for vehicle `V`.
fn build_for<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
) -> Result<(ModelInfo, Layout), String> {
    let nl = case.file.loops.len();
    if !(1..=MAX_LOOPS).contains(&nl) {
        return Err(format!(
            "case {}: {nl} loops; an FMU runs 1..{MAX_LOOPS}",
            case.file.name
        ));
    }
    // The initial state the case starts from: its closed-loop trim with its held states.
    let inv = case
        .inverter_for::<V, NX, NU>()
        .map_err(|e| e.to_string())?;
    let units: (&[&'static str], &[&'static str]) =
        (inv.model.state_units(), inv.model.input_units());
    let trim = inv
        .trim()
        .map_err(|e| format!("case {}: {e}", case.file.name))?;
    let x0 = inv.start(&trim).z.x;

    let mut t = Table::default();
    let mut out = add_outputs::<V, NX, NU>(&mut t, case, units);
    let input_of = add_reference_inputs(&mut t, case, units.0);
    t.resolve(&input_of);
    for (lv, input) in out.loops.iter_mut().zip(&input_of) {
        lv.input = *input;
    }
    let mut v = t.v;
    let (start_at_trim, initial0, settings, options) =
        add_parameters::<V, NX, NU>(&mut v, case, x0.as_slice(), units);
    let sensitivity_parameter = v.len();
    v.push(tables::string_param(
        "sensitivity_parameter",
        "",
        "A model parameter (e.g. Mds, alpha1): the outputs d_<variable>_d_parameter give the inverse solution's sensitivity to it (sensitivity models, dual numbers); empty = none",
    ));
    let sens0 = v.len();
    add_sensitivity_outputs(&mut v, case, units);
    let info = tables::model_info(
        V::FMU_NAME,
        V::FMU_NAME,
        description::<V, NX, NU>(case),
        v,
        |i| {
            i.enums = V::enums();
            i.default_start_time = case.file.start_time;
            i.default_stop_time = case.file.stop_time;
            i.default_step = case.file.interval;
            i.max_output_derivative_order = 1;
            i.can_interpolate_inputs = true;
            i.provides_directional_derivative = true;
            // The actuators applied on the internal step that starts, and the states there.
            i.intermediate = (out.act0..out.act0 + NU)
                .chain(out.state0..out.state0 + NX)
                .collect();
            i.returns_early = true;
        },
    );
    Ok((
        info,
        Layout {
            act0: out.act0,
            state0: out.state0,
            loops: out.loops,
            limit0: out.limit0,
            shaft0: out.shaft0,
            rise: out.rise,
            max_abs_y: out.max_abs_y,
            start_at_trim,
            initial0,
            settings,
            options,
            sensitivity_parameter,
            sens0,
        },
    ))
}

/// The FMU's description: the vehicle's, the case and its loops.
fn description<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>(case: &Case) -> String {
    let loops_text: Vec<String> = case
        .file
        .loops
        .iter()
        .map(|l| {
            format!(
                "{} -> {}{}",
                l.output,
                l.actuator,
                if l.external { " (external)" } else { "" }
            )
        })
        .collect();
    format!(
        "{}. Exported for case {}: {}",
        V::DESCRIPTION,
        case.file.name,
        loops_text.join(", ")
    )
}

/// Every output: the actuators, the states, each loop's reference and error, the at-limit
/// flags, the shaft's load and the running figures.
fn add_outputs<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    t: &mut Table,
    case: &Case,
    (state_units, input_units): (&[&'static str], &[&'static str]),
) -> Outputs {
    let nl = case.file.loops.len();
    let (state_names, input_names) = (
        case.file.vehicle.state_names(),
        case.file.vehicle.input_names(),
    );
    // The loops driving actuator `a`: their external references move it directly.
    let drive =
        |a: usize| -> Vec<usize> { (0..nl).filter(|&k| actuator_index(case, k) == a).collect() };
    let act0 = t.v.len();
    for (i, n) in input_names.iter().enumerate() {
        let text =
            format!("Inverse solution: the {n} the manoeuvre needs (after the actuator limits)");
        t.add_moved(
            real_output(n, input_units[i], Initial::Calculated, 0.0, &text),
            drive(i),
        );
    }
    let state0 = t.v.len();
    for (i, n) in state_names.iter().enumerate() {
        let text = format!("State {n} of the closed loops");
        t.add(real_output(
            n,
            state_units[i],
            Initial::Calculated,
            0.0,
            &text,
        ));
    }
    let mut loops = Vec::new();
    for (k, l) in case.file.loops.iter().enumerate() {
        let u = loop_output_unit(case, state_units, k);
        let name = format!("loop{}_reference", k + 1);
        let text = format!("Loop {}: the required {} now", k + 1, l.output);
        let reference = t.add_moved(
            real_output(&name, u, Initial::Calculated, 0.0, &text),
            vec![k],
        );
        let name = format!("loop{}_error", k + 1);
        let text = format!("Loop {}: required minus achieved {}", k + 1, l.output);
        let error = t.add_moved(
            real_output(&name, u, Initial::Calculated, 0.0, &text),
            vec![k],
        );
        loops.push(LoopVars {
            reference,
            error,
            max_error: 0,
            input: None,
        });
    }
    let limit0 = t.v.len();
    for (i, n) in input_names.iter().enumerate() {
        let text = format!("True while {n} sits at its amplitude or rate limit");
        t.add_moved(bool_output(&format!("{n}_at_limit"), &text), drive(i));
    }
    let load = || {
        if V::SHAFT_FEEDTHROUGH {
            drive(V::PROPELLER)
        } else {
            Vec::new()
        }
    };
    let [torque_text, power_text, energy_text] = V::SHAFT_TEXTS;
    let shaft0 = t.add_moved(
        real_output("shaft_torque", "N.m", Initial::Calculated, 0.0, torque_text),
        load(),
    );
    t.add_moved(
        real_output("shaft_power", "W", Initial::Calculated, 0.0, power_text),
        load(),
    );
    t.add(real_output(
        "shaft_energy",
        "J",
        Initial::Calculated,
        0.0,
        energy_text,
    ));
    let (rise, max_abs_y) = add_running_figures(t, case, state_units, &mut loops);
    Outputs {
        act0,
        state0,
        loops,
        limit0,
        shaft0,
        rise,
        max_abs_y,
    }
}

/// The running figures of the manoeuvre, sampled like `invsim inverse` samples its output rows
/// (a master can run a whole manoeuvre in one fmi2DoStep and read them once, as a sweep does):
/// rise, max |y| and each loop's largest error. Returns where rise and max_abs_y are.
fn add_running_figures(
    t: &mut Table,
    case: &Case,
    state_units: &[&'static str],
    loops: &mut [LoopVars],
) -> (usize, usize) {
    let rise = t.add(real_output(
        "rise",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)",
    ));
    let max_abs_y = t.add(real_output(
        "max_abs_y",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: the largest |y| sampled so far (lateral displacement)",
    ));
    for (k, lv) in loops.iter_mut().enumerate() {
        let text = format!(
            "Running figure: the largest |loop{}_error| sampled so far",
            k + 1
        );
        let u = loop_output_unit(case, state_units, k);
        lv.max_error = t.add(real_output(
            &format!("loop{}_max_error", k + 1),
            u,
            Initial::Calculated,
            0.0,
            &text,
        ));
    }
    (rise, max_abs_y)
}

/// The reference input of each external loop (after every output): each loop's input index,
/// None for a loop whose reference is internal.
fn add_reference_inputs(
    t: &mut Table,
    case: &Case,
    state_units: &[&'static str],
) -> Vec<Option<usize>> {
    let t0 = case.file.start_time;
    let mut input_of = Vec::new();
    for (k, l) in case.file.loops.iter().enumerate() {
        if !l.external {
            input_of.push(None);
            continue;
        }
        input_of.push(Some(t.add(real_input(
            &format!("loop{}_reference_input", k + 1),
            loop_output_unit(case, state_units, k),
            l.reference.value(t0),
            &format!(
                "Loop {}: the required {} (external reference; ramped over each step at its derivative when the master gives one, else at the slope from its last sample)",
                k + 1,
                l.output
            ),
        ))));
    }
    input_of
}

/// The parameters: start_at_trim, the initial states (starting at the trim `x0`), each loop's
/// settings, the interval and the model's: (start_at_trim, initial0, the numeric settings, the
/// options).
fn add_parameters<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    v: &mut Vec<VarDef>,
    case: &Case,
    x0: &[f64],
    (state_units, input_units): (&[&'static str], &[&'static str]),
) -> (usize, usize, Vec<usize>, Vec<usize>) {
    let mut settings = Vec::new();
    let start_at_trim = v.len();
    v.push(int_param(
        "start_at_trim",
        VarType::Boolean,
        1,
        "Start at the closed-loop trim of the initial references (the states the case holds keep their initial_<state>); false: start at the initial_<state> values",
    ));
    let held: Vec<&str> = case.file.initial.keys().map(String::as_str).collect();
    let initial0 = v.len();
    for (i, n) in case.file.vehicle.state_names().iter().enumerate() {
        let used = if held.contains(n) {
            "always (the case holds it)"
        } else {
            "when start_at_trim = false"
        };
        v.push(real_param(
            &format!("initial_{n}"),
            x0[i],
            state_units[i],
            &format!("Initial {n}, used {used}; the start value is the case's trim"),
        ));
    }
    for (k, l) in case.file.loops.iter().enumerate() {
        let u = loop_output_unit(case, state_units, k);
        let a = input_units[actuator_index(case, k)];
        tables::loop_parameters(v, &mut settings, k, l, u, a, true);
    }
    settings.push(v.len());
    v.push(
        real_param(
            "interval",
            case.file.interval,
            "s",
            "Sampling interval of the running figures (a multiple of step; the CLI's output interval)",
        )
        .non_negative(),
    );
    let (options, model_settings) = V::model_parameters(v, case);
    settings.extend(model_settings);
    (start_at_trim, initial0, settings, options)
}

/// The sensitivity outputs d_<variable>_d_parameter: the inputs, then the states.
fn add_sensitivity_outputs(
    v: &mut Vec<VarDef>,
    case: &Case,
    (state_units, input_units): (&[&'static str], &[&'static str]),
) {
    let names = case.file.vehicle.input_names();
    let states = case.file.vehicle.state_names();
    let nu = names.len();
    for (i, n) in names.iter().chain(states.iter()).enumerate() {
        let unit = if i < nu {
            input_units[i]
        } else {
            state_units[i - nu]
        };
        let mut d = real_output(
            &format!("d_{n}_d_parameter"),
            "1",
            Initial::Calculated,
            0.0,
            &format!("Sensitivity of {n} [{unit}] to sensitivity_parameter (per its unit)"),
        );
        d.unit = None;
        d.display_unit = None;
        v.push(d);
    }
}

/// The descriptions built so far in this process, one per case text (freed at unload).
static CASES: DescribedCache = DescribedCache::new();

/// The description of the FMU exported for the case file `text`: built on first use.
pub fn described_for_text(text: &str) -> Result<&'static Described, String> {
    CASES.get_or_make(
        |s: &CaseSpec| s.text == text,
        || {
            let case = Case::parse(text, "resources/case.json").map_err(|e| e.to_string())?;
            let (info, layout) = build(&case)?;
            let mut d = super::described(info);
            d.spec = Some(Box::new(CaseSpec {
                text: text.to_string(),
                case,
                layout,
            }));
            Ok(d)
        },
    )
}

/// The description of the FMU exported for `case`.
pub fn described_for_case(case: &Case) -> Result<&'static Described, String> {
    if let Some(p) = &case.file.plant {
        return Err(format!(
            "case {} names a plant FMU ({}): its inverse FMU is described by the plant table \
             (plant_table::described_for), not the vehicle's",
            case.file.name, p.fmu
        ));
    }
    described_for_text(&case_text(case))
}

/// The default NpsAuvInverse FMU's description (case [`DEFAULT_CASE`]).
pub fn default_described() -> &'static Described {
    default_described_for::<AuvModel<f64>, 12, 6>()
}

/// The default inverse FMU of vehicle `V` (its [`InverseVehicle::DEFAULT_CASE`]).
pub fn default_described_for<V: InverseVehicle<NX, NU>, const NX: usize, const NU: usize>()
-> &'static Described {
    let case = builtin::text(V::DEFAULT_CASE)
        .and_then(|t| Case::parse(t, V::DEFAULT_CASE).ok())
        .expect("the default case is built in and valid");
    described_for_case(&case).expect("the default case builds an FMU")
}

/// Free every description (at unload, when no instance or state is alive).
///
/// # Safety
/// No reference returned by [`described_for_text`] may be used afterwards.
pub unsafe fn release_cases() {
    unsafe { CASES.release() }
}
