//! The complete, validated configuration of the AUV model: parameters, model options and actuator
//! limits, settable by name (the CLI's `--set`, case files and FMI parameters all use these names).

use super::actuators::Actuators;
use super::auv::{AuvModel, INPUT_NAMES};
use super::params::{COEFF_INFO, Coeffs};
use crate::error::ParamError;
use crate::scalar::Scalar;
use std::f64::consts::PI;

pub use super::options::{MassMatrixKind, Propulsion};

/// Default amplitude limit of the control surfaces \[rad\] (20 deg).
pub const DELTA_MAX: f64 = 20.0 * PI / 180.0;
/// Default propeller speed limit [rad/s] (exactly 1500 rpm).
pub const N_MAX: f64 = 1500.0 * 2.0 * PI / 60.0;
/// Default buoyancy \[N\] (= W: neutral).
pub const B_DEFAULT: f64 = 53400.0;

/// Kind of actuator-limit setting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    Max,
    RateMax,
    DeadZone,
}

impl LimitKind {
    const ALL: [(LimitKind, &'static str); 3] = [
        (LimitKind::Max, "_max"),
        (LimitKind::RateMax, "_rate_max"),
        (LimitKind::DeadZone, "_dead_zone"),
    ];
}

/// The model's parameters, options and actuator limits.
#[derive(Clone, Debug, PartialEq)]
pub struct AuvConfig {
    pub coeffs: Coeffs<f64>,
    pub propulsion: Propulsion,
    pub mass_matrix: MassMatrixKind,
    pub actuators: Actuators<6>,
}

impl Default for AuvConfig {
    fn default() -> Self {
        let mut act = Actuators::unlimited();
        act.max = [
            DELTA_MAX,
            DELTA_MAX,
            DELTA_MAX,
            DELTA_MAX,
            N_MAX,
            f64::INFINITY,
        ];
        AuvConfig {
            coeffs: Coeffs::default(),
            propulsion: Propulsion::default(),
            mass_matrix: MassMatrixKind::default(),
            actuators: act,
        }
    }
}

/// Split `delta_r_rate_max` into (input index, kind); B has no amplitude limit.
fn parse_limit_name(name: &str) -> Option<(usize, LimitKind)> {
    for (kind, suffix) in LimitKind::ALL {
        if let Some(base) = name.strip_suffix(suffix)
            && let Some(i) = INPUT_NAMES.iter().position(|n| *n == base)
            && !(kind == LimitKind::Max && base == "B")
        {
            return Some((i, kind));
        }
    }
    None
}

impl AuvConfig {
    /// Names of the actuator-limit settings, in input order.
    pub fn limit_names() -> Vec<String> {
        let mut v = Vec::new();
        for (i, inp) in INPUT_NAMES.iter().enumerate() {
            for (kind, suffix) in LimitKind::ALL {
                if !(kind == LimitKind::Max && i == 5) {
                    v.push(format!("{inp}{suffix}"));
                }
            }
        }
        v
    }

    /// Every name [`AuvConfig::set`] accepts.
    pub fn setting_names() -> Vec<String> {
        let mut v = vec!["propulsion".to_string(), "mass_matrix".to_string()];
        v.extend(Self::limit_names());
        v.extend(COEFF_INFO.iter().map(|p| p.name.to_string()));
        v
    }

    /// Whether `name` is a setting of this configuration.
    pub fn has_setting(name: &str) -> bool {
        super::options::is_option(name)
            || parse_limit_name(name).is_some()
            || COEFF_INFO.iter().any(|p| p.name == name)
    }

    /// Set a numeric setting (parameter or actuator limit) by name.
    pub fn set_number(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        if let Some((i, kind)) = parse_limit_name(name) {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ParamError::BadValue {
                    name: name.to_string(),
                    value,
                    expected: "a finite number >= 0".to_string(),
                });
            }
            match kind {
                LimitKind::Max => self.actuators.max[i] = value,
                LimitKind::RateMax => self.actuators.rate_max[i] = value,
                LimitKind::DeadZone => self.actuators.dead_zone[i] = value,
            }
            return Ok(());
        }
        if super::options::is_option(name) {
            return Err(ParamError::BadText {
                name: name.to_string(),
                text: value.to_string(),
                expected: if name == "propulsion" {
                    Propulsion::NAMES.join(" or ")
                } else {
                    MassMatrixKind::NAMES.join(" or ")
                },
            });
        }
        self.coeffs.set(name, value).map_err(|e| match e {
            ParamError::Unknown { name, .. } => ParamError::Unknown {
                name,
                valid: Self::setting_names().join(", "),
            },
            other => other,
        })
    }

    /// Set any setting from text: an option by its spelling, a number with an optional display
    /// unit (`5deg`, `1340rpm`) converted to SI.
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        match name {
            "propulsion" => self.propulsion = text.parse()?,
            "mass_matrix" => self.mass_matrix = text.parse()?,
            _ => {
                if !Self::has_setting(name) {
                    return Err(ParamError::Unknown {
                        name: name.to_string(),
                        valid: Self::setting_names().join(", "),
                    });
                }
                let v = crate::units::parse_value(name, text)?;
                self.set_number(name, v)?;
            }
        }
        Ok(())
    }

    /// The model in `f64`.
    pub fn build(&self) -> Result<AuvModel<f64>, ParamError> {
        self.build_with(|_, v| v)
    }

    /// The model in another scalar type: `lift` turns each named parameter into a `T` (seed one
    /// parameter's derivative part for a sensitivity model).
    pub fn build_with<T: Scalar>(
        &self,
        lift: impl Fn(&'static str, f64) -> T,
    ) -> Result<AuvModel<T>, ParamError> {
        self.coeffs.validate()?;
        for (i, inp) in INPUT_NAMES.iter().enumerate() {
            for (v, suffix) in [
                (self.actuators.max[i], "_max"),
                (self.actuators.rate_max[i], "_rate_max"),
                (self.actuators.dead_zone[i], "_dead_zone"),
            ] {
                if v.is_nan() || v < 0.0 || (v.is_infinite() && !(i == 5 && suffix == "_max")) {
                    return Err(ParamError::BadValue {
                        name: format!("{inp}{suffix}"),
                        value: v,
                        expected: "a finite number >= 0".to_string(),
                    });
                }
            }
        }
        AuvModel::new(
            self.coeffs.map(lift),
            self.propulsion,
            self.mass_matrix,
            self.actuators,
        )
    }
}
