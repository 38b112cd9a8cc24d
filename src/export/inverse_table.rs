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
    let (state_names, input_names) = (
        case.file.vehicle.state_names(),
        case.file.vehicle.input_names(),
    );
    let (state_units, input_units) = (inv.model.state_units(), inv.model.input_units());
    let unit_of = |k: usize| loop_output_unit(case, state_units, k);
    let trim = inv
        .trim()
        .map_err(|e| format!("case {}: {e}", case.file.name))?;
    let x0 = inv.start(&trim).z.x;
    let t0 = case.file.start_time;

    let mut v: Vec<VarDef> = Vec::new();
    // Inputs are placed after the outputs; their indices are known up front.
    let n_outputs = NU + NX + 2 * nl + NU + 3 + 2 + nl;
    let mut inputs = Vec::new();
    for (k, l) in case.file.loops.iter().enumerate() {
        if l.external {
            inputs.push((k, n_outputs + inputs.len()));
        }
    }
    let input_of = |k: usize| inputs.iter().find(|(j, _)| *j == k).map(|(_, i)| *i);
    // Inputs that move actuator `a` directly: the references of the external loops driving it.
    let moves = |a: usize| -> Vec<usize> {
        (0..nl)
            .filter(|&k| actuator_index(case, k) == a)
            .filter_map(input_of)
            .collect()
    };

    let act0 = v.len();
    for (i, n) in input_names.iter().enumerate() {
        v.push(
            real_output(
                n,
                input_units[i],
                Initial::Calculated,
                0.0,
                &format!(
                    "Inverse solution: the {n} the manoeuvre needs (after the actuator limits)"
                ),
            )
            .depends_on(moves(i)),
        );
    }
    let state0 = v.len();
    for (i, n) in state_names.iter().enumerate() {
        v.push(real_output(
            n,
            state_units[i],
            Initial::Calculated,
            0.0,
            &format!("State {n} of the closed loops"),
        ));
    }
    let mut loops = Vec::new();
    for k in 0..nl {
        let u = unit_of(k);
        let l = &case.file.loops[k];
        let dep: Vec<usize> = input_of(k).into_iter().collect();
        let reference = v.len();
        v.push(
            real_output(
                &format!("loop{}_reference", k + 1),
                u,
                Initial::Calculated,
                0.0,
                &format!("Loop {}: the required {} now", k + 1, l.output),
            )
            .depends_on(dep.clone()),
        );
        let error = v.len();
        v.push(
            real_output(
                &format!("loop{}_error", k + 1),
                u,
                Initial::Calculated,
                0.0,
                &format!("Loop {}: required minus achieved {}", k + 1, l.output),
            )
            .depends_on(dep),
        );
        loops.push(LoopVars {
            reference,
            error,
            max_error: 0,
            input: input_of(k),
        });
    }
    let limit0 = v.len();
    for (i, n) in input_names.iter().enumerate() {
        v.push(
            bool_output(
                &format!("{n}_at_limit"),
                &format!("True while {n} sits at its amplitude or rate limit"),
            )
            .depends_on(moves(i)),
        );
    }
    let shaft0 = v.len();
    let load_moves = if V::SHAFT_FEEDTHROUGH {
        moves(V::PROPELLER)
    } else {
        Vec::new()
    };
    let [torque_text, power_text, energy_text] = V::SHAFT_TEXTS;
    v.push(
        real_output("shaft_torque", "N.m", Initial::Calculated, 0.0, torque_text)
            .depends_on(load_moves.clone()),
    );
    v.push(
        real_output("shaft_power", "W", Initial::Calculated, 0.0, power_text)
            .depends_on(load_moves),
    );
    v.push(real_output(
        "shaft_energy",
        "J",
        Initial::Calculated,
        0.0,
        energy_text,
    ));
    // Running figures of the manoeuvre, sampled like `invsim inverse` samples its output rows:
    // a master can run a whole manoeuvre in one fmi2DoStep and read them once (a sweep).
    let rise = v.len();
    v.push(real_output(
        "rise",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)",
    ));
    let max_abs_y = v.len();
    v.push(real_output(
        "max_abs_y",
        "m",
        Initial::Calculated,
        0.0,
        "Running figure: the largest |y| sampled so far (lateral displacement)",
    ));
    for (k, lv) in loops.iter_mut().enumerate() {
        lv.max_error = v.len();
        v.push(real_output(
            &format!("loop{}_max_error", k + 1),
            unit_of(k),
            Initial::Calculated,
            0.0,
            &format!(
                "Running figure: the largest |loop{}_error| sampled so far",
                k + 1
            ),
        ));
    }
    debug_assert_eq!(v.len(), n_outputs);
    for &(k, _) in &inputs {
        let l = &case.file.loops[k];
        v.push(real_input(
            &format!("loop{}_reference_input", k + 1),
            unit_of(k),
            l.reference.value(t0),
            &format!(
                "Loop {}: the required {} (external reference; ramped over each step at its derivative when the master gives one, else at the slope from its last sample)",
                k + 1,
                l.output
            ),
        ));
    }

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
    for (i, n) in state_names.iter().enumerate() {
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
        let u = unit_of(k);
        let a = input_units[actuator_index(case, k)];
        tables::loop_parameters(&mut v, &mut settings, k, l, u, a, true);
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
    let (options, model_settings) = V::model_parameters(&mut v, case);
    settings.extend(model_settings);
    let sensitivity_parameter = v.len();
    v.push(tables::string_param(
        "sensitivity_parameter",
        "",
        "A model parameter (e.g. Mds, alpha1): the outputs d_<variable>_d_parameter give the inverse solution's sensitivity to it (sensitivity models, dual numbers); empty = none",
    ));
    let sens0 = v.len();
    for (i, n) in input_names.iter().chain(state_names.iter()).enumerate() {
        let unit = if i < NU {
            input_units[i]
        } else {
            state_units[i - NU]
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
    let enums = V::enums();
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
    let description = format!(
        "{}. Exported for case {}: {}",
        V::DESCRIPTION,
        case.file.name,
        loops_text.join(", ")
    );
    let info = tables::model_info(V::FMU_NAME, V::FMU_NAME, description, v, |i| {
        i.enums = enums;
        i.default_start_time = t0;
        i.default_stop_time = case.file.stop_time;
        i.default_step = case.file.interval;
        i.max_output_derivative_order = 1;
        i.can_interpolate_inputs = true;
        i.provides_directional_derivative = true;
        // The actuators applied on the internal step that starts, and the states there.
        i.intermediate = (act0..act0 + NU).chain(state0..state0 + NX).collect();
        i.returns_early = true;
    });
    Ok((
        info,
        Layout {
            act0,
            state0,
            loops,
            limit0,
            shaft0,
            rise,
            max_abs_y,
            start_at_trim,
            initial0,
            settings,
            options,
            sensitivity_parameter,
            sens0,
        },
    ))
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
