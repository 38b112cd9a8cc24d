//! Pieces of the two variable tables that both FMUs share: units, the model's parameters and
//! options, actuator limits, the internal step, and reading them back into an [`AuvConfig`].

use crate::fmi::variables::{
    Causality, EnumType, Initial, ModelInfo, Value, VarDef, VarType, Variability,
};
use crate::model::auv::{INPUT_NAMES, INPUT_UNITS};
use crate::model::params::{COEFF_INFO, Check, ParamInfo};
use crate::model::{AuvConfig, MassMatrixKind, Propulsion};
use crate::units::ratio;

/// The display unit users expect for a variable of SI unit `unit` named `name`: that of the
/// state or input it measures (itself, `initial_<state>`, `<input>_max`, `<input>_dead_zone`)
/// from the model's catalogue ([`crate::model::vectors::units_of`]: rpm for n) when the units
/// agree, else the unit's first display unit ([`crate::units::display_units`]).
pub fn display_unit(name: &str, unit: &str) -> Option<&'static str> {
    let base = name.strip_prefix("initial_").unwrap_or(name);
    let quantity = [
        base,
        base.trim_end_matches("_max"),
        base.trim_end_matches("_dead_zone"),
    ]
    .into_iter()
    .find_map(crate::model::vectors::units_of);
    if let Some((si, display)) = quantity
        && si == unit
    {
        return (display != si).then_some(display);
    }
    // A rate limit (`<input>_rate_max`): its input's display unit per second where the unit
    // has it (rpm/s for n, not deg/s2).
    if let Some((si, display)) = base
        .strip_suffix("_rate_max")
        .and_then(crate::model::vectors::units_of)
    {
        let per_second = format!("{display}/s");
        if let Some((d, _)) = crate::units::display_units(unit)
            .iter()
            .find(|(d, _)| *d == per_second)
            .filter(|_| si != display)
        {
            return Some(d);
        }
    }
    crate::units::display_units(unit).first().map(|(n, _)| *n)
}

/// Enumerations: the propulsion and mass-matrix options.
pub fn enums() -> Vec<EnumType> {
    vec![
        EnumType {
            name: "Propulsion",
            items: vec![
                (
                    "bilinear".into(),
                    "Murray-Smith bilinear thrust (default)".into(),
                ),
                (
                    "original".into(),
                    "Healey & Lienard / MSS propulsion".into(),
                ),
            ],
        },
        EnumType {
            name: "MassMatrix",
            items: vec![
                (
                    "exact".into(),
                    "exact inverse of M_RB + M_A (default)".into(),
                ),
                (
                    "mss".into(),
                    "MSS classic hard-coded 4-digit inverse".into(),
                ),
            ],
        },
    ]
}

/// A variable's causality, variability and initial.
type Role = (Causality, Variability, Option<Initial>);

fn var(
    name: &str,
    ty: VarType,
    (causality, variability, initial): Role,
    start: Value,
    unit: Option<&str>,
    description: &str,
) -> VarDef {
    VarDef {
        name: name.to_string(),
        ty,
        causality,
        variability,
        initial,
        start,
        display_unit: unit.and_then(|u| display_unit(name, u)),
        unit: unit.map(String::from),
        description: description.to_string(),
        min: None,
        max: None,
        depends: Vec::new(),
        derivative_of: None,
    }
}

/// A fixed Real parameter.
pub fn real_param(name: &str, start: f64, unit: &str, description: &str) -> VarDef {
    var(
        name,
        VarType::Real,
        (
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
        ),
        Value::Real(start),
        Some(unit),
        description,
    )
}

/// A fixed Enumeration, Integer or Boolean parameter (Boolean starts: 0 false, 1 true).
pub fn int_param(name: &str, ty: VarType, start: i32, description: &str) -> VarDef {
    let value = if ty == VarType::Boolean {
        Value::Boolean(start != 0)
    } else {
        Value::Integer(start)
    };
    var(
        name,
        ty,
        (
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
        ),
        value,
        None,
        description,
    )
}

/// A fixed String parameter.
pub fn string_param(name: &str, start: &str, description: &str) -> VarDef {
    var(
        name,
        VarType::String,
        (
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
        ),
        Value::String(start.to_string()),
        None,
        description,
    )
}

/// A continuous Real output (no direct feedthrough until [`VarDef::depends_on`] says so).
pub fn real_output(
    name: &str,
    unit: &str,
    initial: Initial,
    start: f64,
    description: &str,
) -> VarDef {
    var(
        name,
        VarType::Real,
        (Causality::Output, Variability::Continuous, Some(initial)),
        Value::Real(start),
        Some(unit),
        description,
    )
}

/// A discrete Boolean output.
pub fn bool_output(name: &str, description: &str) -> VarDef {
    var(
        name,
        VarType::Boolean,
        (
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
        ),
        Value::Boolean(false),
        None,
        description,
    )
}

/// The time derivative of state variable `state` (index), named `der(<name>)`: a local,
/// calculated from the state and the inputs (Model Exchange's fmi2GetDerivatives, and readable
/// by fmi2GetReal in both interfaces).
pub fn state_derivative(state: usize, name: &str, unit: &str, description: &str) -> VarDef {
    var(
        &format!("der({name})"),
        VarType::Real,
        (
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Calculated),
        ),
        Value::Real(0.0),
        Some(unit),
        description,
    )
    .derivative_of(state)
}

/// A continuous Real input.
pub fn real_input(name: &str, unit: &str, start: f64, description: &str) -> VarDef {
    var(
        name,
        VarType::Real,
        (Causality::Input, Variability::Continuous, None),
        Value::Real(start),
        Some(unit),
        description,
    )
}

/// The model's options, parameters and actuator limits, starting at `cfg`'s values, and the
/// internal step `step`. Limits are non-negative, and so is every parameter the model requires
/// to be.
pub fn model_parameters(vars: &mut Vec<VarDef>, cfg: &AuvConfig, step: f64) {
    let (p, m) = config_options(cfg);
    vars.push(int_param(
        "propulsion",
        VarType::Enumeration("Propulsion"),
        p,
        "Propulsion model: bilinear (default) or original",
    ));
    vars.push(int_param(
        "mass_matrix",
        VarType::Enumeration("MassMatrix"),
        m,
        "Inverse mass matrix: exact (default) or mss",
    ));
    for (i, inp) in INPUT_NAMES.iter().enumerate() {
        let u = INPUT_UNITS[i];
        let rate_unit = crate::units::ratio(u, "s");
        if i != 5 {
            vars.push(
                real_param(
                    &format!("{inp}_max"),
                    cfg.actuators.max[i],
                    u,
                    &format!("Amplitude limit of {inp}: |{inp}| <= this"),
                )
                .non_negative(),
            );
        }
        vars.push(
            real_param(
                &format!("{inp}_rate_max"),
                cfg.actuators.rate_max[i],
                &rate_unit,
                &format!("Rate limit of {inp} (0 = none)"),
            )
            .non_negative(),
        );
        vars.push(
            real_param(
                &format!("{inp}_dead_zone"),
                cfg.actuators.dead_zone[i],
                u,
                &format!("Dead-zone half-width on the {inp} command (0 = none)"),
            )
            .non_negative(),
        );
    }
    vars.push(step_param(step));
    for p in COEFF_INFO {
        vars.push(coefficient_param(
            p,
            cfg.coeffs.get(p.name).unwrap_or(p.default),
        ));
    }
}

/// The internal RK4 step as a parameter (every model FMU has it).
pub fn step_param(step: f64) -> VarDef {
    real_param(
        "step",
        step,
        "s",
        "Internal fixed RK4 step; the internal grid is start + k step, and a communication \
         step ending off it ends with a shorter step",
    )
    .non_negative()
}

/// A model coefficient as a parameter at `value`, bounded as its check says.
pub fn coefficient_param(p: &ParamInfo, value: f64) -> VarDef {
    let v = real_param(p.name, value, p.unit, p.description);
    match p.check {
        Check::Finite => v,
        Check::Positive | Check::NonNegative => v.non_negative(),
        Check::Current => v.range(Some(0.0), Some(crate::model::params::MAX_CURRENT)),
    }
}

/// The enumeration values of the propulsion and mass-matrix options.
pub fn config_options(cfg: &AuvConfig) -> (i32, i32) {
    (
        match cfg.propulsion {
            Propulsion::Bilinear => 1,
            Propulsion::Original => 2,
        },
        match cfg.mass_matrix {
            MassMatrixKind::Exact => 1,
            MassMatrixKind::Mss => 2,
        },
    )
}

/// The text `--set` takes for an option's enumeration value.
pub fn option_text(name: &str, k: i32) -> Result<&'static str, String> {
    match (name, k) {
        ("propulsion", 1) => Ok("bilinear"),
        ("propulsion", 2) => Ok("original"),
        ("mass_matrix", 1) => Ok("exact"),
        ("mass_matrix", 2) => Ok("mss"),
        ("propulsion", _) => Err(format!(
            "propulsion = {k}: expected 1 (bilinear) or 2 (original)"
        )),
        _ => Err(format!("{name} = {k}: expected 1 (exact) or 2 (mss)")),
    }
}

/// Read the model configuration from the store (`value_of` gives a variable's value by name),
/// naming a refused value: every setting is applied as it stands.
pub fn config_from(value_of: &dyn Fn(&str) -> Option<Value>) -> Result<AuvConfig, String> {
    let mut cfg = AuvConfig::default();
    for name in AuvConfig::setting_names() {
        let Some(v) = value_of(&name) else { continue };
        if crate::model::options::is_option(&name) {
            cfg.set(&name, option_text(&name, v.integer())?)
                .map_err(|e| e.to_string())?;
        } else {
            cfg.set_number(&name, v.real()).map_err(|e| e.to_string())?;
        }
    }
    Ok(cfg)
}

/// A model's information: its names, description and variables, what every invsim FMU has
/// unless `differ` says otherwise (the log categories, a DefaultExperiment of 0 to 60 s every
/// 0.1 s at tolerance 1e-6, Co-Simulation only, no output or directional derivatives, no
/// intermediate update or early return), then the unit table and the FMI 3 arrays its variables
/// make.
pub fn model_info(
    model_name: &'static str,
    model_identifier: &'static str,
    description: String,
    variables: Vec<VarDef>,
    differ: impl FnOnce(&mut ModelInfo),
) -> ModelInfo {
    let mut info = ModelInfo {
        model_name,
        model_identifier,
        description,
        variables,
        enums: Vec::new(),
        units: Vec::new(),
        log_categories: log_categories(),
        default_start_time: 0.0,
        default_stop_time: 60.0,
        default_step: 0.1,
        default_tolerance: 1e-6,
        max_output_derivative_order: 0,
        can_interpolate_inputs: false,
        provides_directional_derivative: false,
        intermediate: Vec::new(),
        arrays: Vec::new(),
        returns_early: false,
        model_exchange: false,
    };
    differ(&mut info);
    info.units = crate::fmi::variables::UnitDef::used_by(&info.variables);
    info.arrays = auv_arrays(&info);
    info
}

/// The FMI 3 arrays of an AUV FMU: `states` (u, v, w, p, q, r, x, y, z, phi, theta, psi) and
/// `actuators` (delta_r, delta_s, delta_bp, delta_bs, n, B), each where all its elements are
/// variables of one causality.
fn auv_arrays(info: &ModelInfo) -> Vec<crate::fmi::variables::ArrayDef> {
    use crate::model::auv::{INPUT_NAMES, STATE_NAMES};
    let mut out = Vec::new();
    for (name, description, names) in [
        (
            "states",
            "The 12 states (u, v, w [m/s], p, q, r [rad/s], x, y, z [m], phi, theta, psi [rad]) as one array",
            &STATE_NAMES[..],
        ),
        (
            "actuators",
            "The 6 actuators (delta_r, delta_s, delta_bp, delta_bs [rad], n [rad/s], B [N]) as one array",
            &INPUT_NAMES[..],
        ),
    ] {
        let elements: Option<Vec<usize>> = names.iter().map(|n| info.index(n)).collect();
        if let Some(e) = elements
            && e.iter().all(|&i| {
                let v = &info.variables[i];
                v.causality == info.variables[e[0]].causality
                    && v.ty == crate::fmi::variables::VarType::Real
            })
        {
            out.push(crate::fmi::variables::ArrayDef {
                name,
                description,
                elements: e,
            });
        }
    }
    out
}

/// The log categories both FMUs declare.
pub fn log_categories() -> Vec<(&'static str, &'static str)> {
    vec![
        ("logStatusWarning", "Warnings"),
        (
            "logStatusDiscard",
            "Discarded steps (a numerical fault: the cause and the last good time)",
        ),
        ("logStatusError", "Errors"),
        ("logAll", "Everything, including each call"),
        ("logSaturation", "An actuator reaching or leaving a limit"),
    ]
}

/// The settings of loop `k` of a case, each a parameter whose index goes to `settings`: gain,
/// sign, integral gain, the output-rate gain (`rate`: the vehicle's loops), and the fields of its
/// reference profile (none for an external reference), in the units of its output `u` and
/// actuator `a`. One table for every inverse FMU, the vehicle's and a plant's.
pub fn loop_parameters(
    v: &mut Vec<VarDef>,
    settings: &mut Vec<usize>,
    k: usize,
    l: &crate::case::LoopSpec,
    u: &str,
    a: &str,
    rate: bool,
) {
    let p = |f: &str| format!("loop{}_{f}", k + 1);
    settings.push(v.len());
    v.push(
        real_param(
            &p("gain"),
            l.gain,
            &ratio(a, u),
            &format!(
                "Loop {}: gain magnitude ({} per {})",
                k + 1,
                l.actuator,
                l.output
            ),
        )
        .non_negative(),
    );
    settings.push(v.len());
    v.push(
        int_param(
            &p("sign"),
            VarType::Integer,
            l.sign.map_or(0, |s| s as i32),
            &format!(
                "Loop {}: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it",
                k + 1
            ),
        )
        .range(Some(-1.0), Some(1.0)),
    );
    settings.push(v.len());
    v.push(
        real_param(
            &p("integral_gain"),
            l.integral_gain,
            &ratio(&ratio(a, u), "s"),
            &format!(
                "Loop {}: integral gain (0 = proportional, the paper's method)",
                k + 1
            ),
        )
        .non_negative(),
    );
    if rate {
        settings.push(v.len());
        v.push(
            real_param(
                &p("rate_gain"),
                l.rate_gain,
                &ratio(a, &ratio(u, "s")),
                &format!(
                    "Loop {}: output-rate gain, adds rate_gain (reference' - {}') (0 = none, the paper's method; positions and angles only)",
                    k + 1,
                    l.output
                ),
            )
            .non_negative(),
        );
    }
    if l.external {
        return;
    }
    for (f, x) in l.reference.fields() {
        let (unit, what) = match f {
            "start" => ("s".to_string(), "start time of its term"),
            "duration" => ("s".to_string(), "duration of its term"),
            "rate" => (ratio(u, "s"), "ramp rate"),
            "value" => (u.to_string(), "constant part"),
            "size" => (u.to_string(), "step size"),
            _ => (u.to_string(), "bell peak"),
        };
        settings.push(v.len());
        let d = real_param(
            &p(f),
            x,
            &unit,
            &format!("Loop {}: reference {what} ({f})", k + 1),
        );
        v.push(if f == "duration" { d.non_negative() } else { d });
    }
}

#[cfg(test)]
mod display_unit_tests {
    use super::display_unit;

    #[test]
    fn display_units_come_from_the_quantity_a_variable_measures() {
        // The propeller speed and its limits in rpm, the rates in deg/s (same SI unit rad/s).
        assert_eq!(display_unit("n", "rad/s"), Some("rpm"));
        assert_eq!(display_unit("n_max", "rad/s"), Some("rpm"));
        assert_eq!(display_unit("n_dead_zone", "rad/s"), Some("rpm"));
        assert_eq!(display_unit("initial_q", "rad/s"), Some("deg/s"));
        assert_eq!(display_unit("delta_s_max", "rad"), Some("deg"));
        // Not a state or input: the unit's first display unit, or none.
        assert_eq!(display_unit("delta_s_rate_max", "rad/s"), Some("deg/s"));
        assert_eq!(display_unit("loop3_peak", "rad"), Some("deg"));
        assert_eq!(display_unit("nonsense", "rad/s"), Some("deg/s"));
        assert_eq!(display_unit("u", "m/s"), None);
        assert_eq!(display_unit("loop1_gain", "1"), None);
    }
}

/// One catalogue line is all a new model parameter needs: the test build's extra parameter
/// (`catalogue_probe` in model/params.rs) is a setting `--set` takes and a parameter of both
/// FMUs, in FMI 2 and FMI 3, with its unit and description.
#[cfg(test)]
mod catalogue {
    use crate::case::Case;
    use crate::export::forward_fmu::ForwardFmu;
    use crate::fmi::component::Component;
    use crate::model::params::COEFF_INFO;

    const NAME: &str = "catalogue_probe";

    /// The `<ScalarVariable ...>` (FMI 2) or `<Float64 ...>` (FMI 3) element of `name`.
    fn element<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
        let at = xml.find(&format!("name=\"{name}\""))?;
        let start = xml[..at].rfind('<')?;
        let end = at + xml[at..].find('>')?;
        Some(&xml[start..=end])
    }

    fn assert_declared(xml: &str, what: &str) {
        let e = element(xml, NAME).unwrap_or_else(|| panic!("{what}: no variable {NAME}"));
        assert!(e.contains("causality=\"parameter\""), "{what}: {e}");
        assert!(
            e.contains("A parameter that exists in the test build only"),
            "{what}: {e}"
        );
        // FMI 2 puts the unit on the <Real> child, FMI 3 on the element's declared type.
        let after = &xml[xml.find(e).unwrap()..];
        let upto = after.find("</ScalarVariable>").map_or(e.len(), |i| i);
        assert!(
            after[..upto].contains("unit=\"m\"")
                || (after[..upto].contains("declaredType=\"Length\"")
                    && xml
                        .contains("<Float64Type name=\"Length\" quantity=\"Length\" unit=\"m\"/>")),
            "{what}: {}",
            &after[..upto]
        );
        assert!(
            after[..upto].contains("1.5"),
            "{what}: start value 1.5 in {}",
            &after[..upto]
        );
    }

    #[test]
    fn a_parameter_added_to_the_catalogue_is_a_setting_and_a_parameter_of_both_fmus() {
        assert!(COEFF_INFO.iter().any(|p| p.name == NAME));
        // The settings `--set` takes (cli::apply_sets calls Case::set): accepted, and listed
        // where a wrong name is refused.
        let mut case = Case::load("paper-5.1a").unwrap();
        case.set(NAME, "2.5").unwrap();
        assert_eq!(case.config.coeffs.get(NAME), Some(2.5));
        let refused = case.set("no_such_setting", "1").unwrap_err().to_string();
        assert!(refused.contains(NAME), "{refused}");
        assert!(
            crate::model::AuvConfig::setting_names()
                .iter()
                .any(|n| n == NAME)
        );
        // Both FMUs, both FMI versions.
        let forward = ForwardFmu::described();
        assert_declared(&forward.xml, "NpsAuv, FMI 2");
        assert_declared(
            &crate::fmi::description3::model_description(forward),
            "NpsAuv, FMI 3",
        );
        let inverse = crate::export::inverse_table::default_described();
        assert_declared(&inverse.xml, "NpsAuvInverse, FMI 2");
        assert_declared(
            &crate::fmi::description3::model_description(inverse),
            "NpsAuvInverse, FMI 3",
        );
    }
}

/// The case an inverse FMU runs from its initialisation: the exported case with the FMU's
/// numeric settings (`settings`, applied by their names), its initial states (`initial0` on, one
/// per name of `states`: every one, or with `start_at_trim` only those the case holds) and the
/// master's start time as start and stop (the master's clock drives the FMU).
#[allow(clippy::too_many_arguments)]
pub(super) fn case_at_start(
    exported: &crate::case::Case,
    info: &ModelInfo,
    store: &crate::fmi::variables::Store,
    settings: &[usize],
    start_at_trim: usize,
    initial0: usize,
    states: &[&str],
    t0: f64,
) -> Result<crate::case::Case, crate::error::ComponentError> {
    let mut case = exported.clone();
    for &i in settings {
        case.set_number(&info.variables[i].name, store.real(i))?;
    }
    let at_trim = store.boolean(start_at_trim);
    for (k, n) in states.iter().enumerate() {
        if !at_trim || exported.file.initial.contains_key(*n) {
            case.set_number(&format!("initial_{n}"), store.real(initial0 + k))?;
        }
    }
    case.file.start_time = t0;
    case.file.stop_time = t0;
    Ok(case)
}
