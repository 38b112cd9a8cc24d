//! Pieces of the two variable tables that both FMUs share: units, the model's parameters and
//! options, actuator limits, the internal step, and reading them back into an [`AuvConfig`].

use super::variables::{
    Causality, EnumType, Initial, ModelInfo, UnitDef, Value, VarDef, VarType, Variability,
};
use crate::model::auv::{INPUT_NAMES, INPUT_UNITS, STATE_NAMES, STATE_UNITS};
use crate::model::params::COEFF_INFO;
use crate::model::{AuvConfig, MassMatrixKind, Propulsion};
use std::f64::consts::PI;

pub const DEG: f64 = 180.0 / PI;
pub const RPM: f64 = 60.0 / (2.0 * PI);

/// Every unit either FMU uses, with display units.
pub fn units() -> Vec<UnitDef> {
    let u = |name, display: Vec<(&'static str, f64)>| UnitDef { name, display };
    vec![
        u("1", vec![]),
        u("m", vec![]),
        u("m/s", vec![]),
        u("rad", vec![("deg", DEG)]),
        u("rad/s", vec![("deg/s", DEG), ("rpm", RPM)]),
        u("rad/s2", vec![]),
        u("N", vec![]),
        u("N.m", vec![]),
        u("W", vec![]),
        u("J", vec![]),
        u("kg", vec![]),
        u("kg/m3", vec![]),
        u("kg.m2", vec![]),
        u("m/rad", vec![]),
        u("s", vec![]),
    ]
}

/// The display unit users expect for a variable of SI unit `unit` named `name`.
pub fn display_unit(name: &str, unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" if name.starts_with('n') => Some("rpm"),
        "rad/s" => Some("deg/s"),
        _ => None,
    }
}

/// Enumerations: the states, the inputs, the propulsion and mass-matrix options.
pub fn enums() -> Vec<EnumType> {
    vec![
        EnumType {
            name: "State",
            items: STATE_NAMES
                .iter()
                .zip(STATE_UNITS)
                .map(|(n, u)| (n.to_string(), format!("state {n} [{u}]")))
                .collect(),
        },
        EnumType {
            name: "Actuator",
            items: INPUT_NAMES
                .iter()
                .zip(INPUT_UNITS)
                .map(|(n, u)| (n.to_string(), format!("input {n} [{u}]")))
                .collect(),
        },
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

fn unit_static(u: &str) -> Option<&'static str> {
    units().into_iter().map(|d| d.name).find(|n| *n == u)
}

/// A fixed Real parameter.
pub fn real_param(name: &str, start: f64, unit: &str, description: &str) -> VarDef {
    VarDef {
        name: name.to_string(),
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Value::Real(start),
        unit: unit_static(unit),
        display_unit: display_unit(name, unit),
        description: description.to_string(),
    }
}

/// A fixed Enumeration or Integer parameter.
pub fn int_param(name: &str, ty: VarType, start: i32, description: &str) -> VarDef {
    VarDef {
        name: name.to_string(),
        ty,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Value::Integer(start),
        unit: None,
        display_unit: None,
        description: description.to_string(),
    }
}

/// A continuous Real output.
pub fn real_output(
    name: &str,
    unit: &str,
    initial: Initial,
    start: f64,
    description: &str,
) -> VarDef {
    VarDef {
        name: name.to_string(),
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(initial),
        start: Value::Real(start),
        unit: unit_static(unit),
        display_unit: display_unit(name, unit),
        description: description.to_string(),
    }
}

/// A continuous Real input.
pub fn real_input(name: &str, unit: &str, start: f64, description: &str) -> VarDef {
    VarDef {
        name: name.to_string(),
        ty: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Value::Real(start),
        unit: unit_static(unit),
        display_unit: display_unit(name, unit),
        description: description.to_string(),
    }
}

/// The model's options, parameters, actuator limits and internal step.
pub fn model_parameters(vars: &mut Vec<VarDef>) {
    let cfg = AuvConfig::default();
    vars.push(int_param(
        "propulsion",
        VarType::Enumeration("Propulsion"),
        1,
        "Propulsion model: bilinear (default) or original",
    ));
    vars.push(int_param(
        "mass_matrix",
        VarType::Enumeration("MassMatrix"),
        1,
        "Inverse mass matrix: exact (default) or mss",
    ));
    for (i, inp) in INPUT_NAMES.iter().enumerate() {
        let u = INPUT_UNITS[i];
        let rate_unit = match u {
            "rad" => "rad/s",
            "rad/s" => "rad/s2",
            _ => "1",
        };
        if i != 5 {
            vars.push(real_param(
                &format!("{inp}_max"),
                cfg.actuators.max[i],
                u,
                &format!("Amplitude limit of {inp}: |{inp}| <= this"),
            ));
        }
        let mut rate = real_param(
            &format!("{inp}_rate_max"),
            0.0,
            rate_unit,
            &format!("Rate limit of {inp} (0 = none)"),
        );
        if rate_unit == "rad/s" {
            rate.display_unit = Some("deg/s");
        }
        vars.push(rate);
        vars.push(real_param(
            &format!("{inp}_dead_zone"),
            0.0,
            u,
            &format!("Dead-zone half-width on the {inp} command (0 = none)"),
        ));
    }
    vars.push(real_param(
        "integration_step",
        0.01,
        "s",
        "Internal fixed RK4 step; a communication step that is not a multiple ends with a short step",
    ));
    for p in COEFF_INFO {
        vars.push(real_param(p.name, p.default, p.unit, p.description));
    }
}

/// Read the model configuration back from the store (`value_of` gives a variable's value by
/// name), naming a refused value.
pub fn config_from(
    info: &ModelInfo,
    value_of: &dyn Fn(&str) -> Option<Value>,
    mut cfg: AuvConfig,
    only_explicit: &dyn Fn(&str) -> bool,
) -> Result<AuvConfig, String> {
    let _ = info;
    if only_explicit("propulsion")
        && let Some(v) = value_of("propulsion")
    {
        cfg.propulsion = match v.integer() {
            1 => Propulsion::Bilinear,
            2 => Propulsion::Original,
            k => {
                return Err(format!(
                    "propulsion = {k}: expected 1 (bilinear) or 2 (original)"
                ));
            }
        };
    }
    if only_explicit("mass_matrix")
        && let Some(v) = value_of("mass_matrix")
    {
        cfg.mass_matrix = match v.integer() {
            1 => MassMatrixKind::Exact,
            2 => MassMatrixKind::Mss,
            k => return Err(format!("mass_matrix = {k}: expected 1 (exact) or 2 (mss)")),
        };
    }
    let mut names: Vec<String> = AuvConfig::limit_names();
    names.extend(COEFF_INFO.iter().map(|p| p.name.to_string()));
    for name in names {
        if only_explicit(&name)
            && let Some(v) = value_of(&name)
        {
            cfg.set_number(&name, v.real()).map_err(|e| e.to_string())?;
        }
    }
    Ok(cfg)
}

/// Write a configuration's values into the store's model parameters (`put` by name).
pub fn config_into(cfg: &AuvConfig, put: &mut dyn FnMut(&str, Value)) {
    put(
        "propulsion",
        Value::Integer(match cfg.propulsion {
            Propulsion::Bilinear => 1,
            Propulsion::Original => 2,
        }),
    );
    put(
        "mass_matrix",
        Value::Integer(match cfg.mass_matrix {
            MassMatrixKind::Exact => 1,
            MassMatrixKind::Mss => 2,
        }),
    );
    for (i, inp) in INPUT_NAMES.iter().enumerate() {
        if i != 5 {
            put(&format!("{inp}_max"), Value::Real(cfg.actuators.max[i]));
        }
        put(
            &format!("{inp}_rate_max"),
            Value::Real(cfg.actuators.rate_max[i]),
        );
        put(
            &format!("{inp}_dead_zone"),
            Value::Real(cfg.actuators.dead_zone[i]),
        );
    }
    for p in COEFF_INFO {
        put(
            p.name,
            Value::Real(cfg.coeffs.get(p.name).unwrap_or(p.default)),
        );
    }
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
