//! The built-in vehicles a case can fly: NPS AUV II (the default: a case file without
//! `"vehicle"` means what it always meant) and REMUS 100. Each is a model of its own size
//! (12 states and 6 inputs, 15 states and 3 commands); what the case layer needs of either
//! (its configuration from the case, names, units, the applied actuators' limits, where the
//! propeller and the depth are) is the trait [`CaseVehicle`], over which the runs, summaries,
//! tables and figures are written once.

use super::Case;
use crate::error::ParamError;
use crate::model::params::{ParamInfo, info_in};
use crate::model::remus100::{
    REMUS_INPUT_UNITS, REMUS_INPUTS, REMUS_STATE_UNITS, REMUS_STATES, Remus100,
};
use crate::model::{AuvModel, GenericModel};
use num_dual::Dual64;
use serde::{Deserialize, Serialize};

/// Which built-in vehicle a case flies.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Vehicle {
    /// The NPS AUV II of the paper (Healey and Lienard).
    #[default]
    #[serde(rename = "nps-auv-ii")]
    NpsAuv2,
    /// The REMUS 100 in Fossen's model, from its dimensions.
    #[serde(rename = "remus100")]
    Remus100,
}

impl Vehicle {
    /// Every vehicle, in the order lists show them.
    pub const ALL: [Vehicle; 2] = [Vehicle::NpsAuv2, Vehicle::Remus100];

    /// The name case files, `--vehicle` and messages use.
    pub fn name(self) -> &'static str {
        match self {
            Vehicle::NpsAuv2 => "nps-auv-ii",
            Vehicle::Remus100 => "remus100",
        }
    }

    /// The vehicle's name as people write it.
    pub fn title(self) -> &'static str {
        match self {
            Vehicle::NpsAuv2 => "NPS AUV II",
            Vehicle::Remus100 => "REMUS 100",
        }
    }

    /// Whether `name` is a setting of this vehicle's model.
    pub fn has_setting(self, name: &str) -> bool {
        match self {
            Vehicle::NpsAuv2 => crate::model::AuvConfig::has_setting(name),
            Vehicle::Remus100 => crate::model::remus100::config::RemusConfig::has_setting(name),
        }
    }

    /// The vehicle's state and input names.
    pub fn state_names(self) -> &'static [&'static str] {
        match self {
            Vehicle::NpsAuv2 => &crate::model::auv::STATE_NAMES,
            Vehicle::Remus100 => &crate::model::remus100::REMUS_STATE_NAMES,
        }
    }
    pub fn input_names(self) -> &'static [&'static str] {
        match self {
            Vehicle::NpsAuv2 => &crate::model::auv::INPUT_NAMES,
            Vehicle::Remus100 => &crate::model::remus100::REMUS_INPUT_NAMES,
        }
    }
    /// The names of the further outputs (shaft torque, power, thrust for both).
    pub fn output_names(self) -> &'static [&'static str] {
        match self {
            Vehicle::NpsAuv2 => &crate::model::auv::OUTPUT_NAMES,
            Vehicle::Remus100 => &crate::model::remus100::REMUS_OUTPUT_NAMES,
        }
    }
    /// The state that holds input `i`'s applied position, where the actuator has dynamics of
    /// its own (REMUS 100's lags).
    pub fn actuator_state(self, i: usize) -> Option<usize> {
        match self {
            Vehicle::NpsAuv2 => None,
            Vehicle::Remus100 => Some(crate::model::remus100::ACTUATOR_STATE + i),
        }
    }
}

impl std::str::FromStr for Vehicle {
    type Err = ParamError;
    fn from_str(s: &str) -> Result<Self, ParamError> {
        Vehicle::ALL
            .into_iter()
            .find(|v| v.name() == s.trim())
            .ok_or_else(|| ParamError::BadText {
                name: "vehicle".into(),
                text: s.to_string(),
                expected: format!(
                    "a built-in vehicle: {}",
                    Vehicle::ALL.map(|v| v.name()).join(", ")
                ),
            })
    }
}

/// What the case layer needs of a built-in vehicle's model.
pub trait CaseVehicle<const NX: usize, const NU: usize>:
    GenericModel<NX, NU> + Clone + Send + Sync
{
    /// The model the case's settings describe.
    fn from_case(case: &Case) -> Result<Self, ParamError>;
    /// SI units of the states and inputs.
    fn state_units(&self) -> &'static [&'static str; NX];
    fn input_units(&self) -> &'static [&'static str; NU];
    /// The amplitude limit of each input's applied value (the command's, or its actuator
    /// state's where it has one).
    fn applied_limits(&self) -> [f64; NU] {
        std::array::from_fn(|j| {
            self.actuator_state(j)
                .map_or(self.actuators().max[j], |(_, lim)| lim)
        })
    }
    /// The model in dual numbers with model parameter `parameter`'s dual part seeded (a
    /// sensitivity model); an unknown name is an error listing the vehicle's parameters.
    fn seeded(case: &Case, parameter: &str) -> Result<Self::In<Dual64>, ParamError>;
    /// The vehicle's parameter table (names, units, descriptions).
    fn parameter_info() -> &'static [ParamInfo];
    /// The index of the propeller's input (rad/s) and of the shaft power among the further
    /// outputs.
    const PROPELLER: usize;
    const SHAFT_POWER: usize;
}

/// Parameter `name` at value `v`, its dual part 1 if it is the one `seeded` follows.
fn seed(name: &str, v: f64, seeded: &str) -> Dual64 {
    Dual64::new(v, if name == seeded { 1.0 } else { 0.0 })
}

impl CaseVehicle<12, 6> for AuvModel<f64> {
    fn from_case(case: &Case) -> Result<Self, ParamError> {
        case.config.build()
    }
    fn state_units(&self) -> &'static [&'static str; 12] {
        &crate::model::auv::STATE_UNITS
    }
    fn input_units(&self) -> &'static [&'static str; 6] {
        &crate::model::auv::INPUT_UNITS
    }
    fn seeded(case: &Case, parameter: &str) -> Result<AuvModel<Dual64>, ParamError> {
        info_in(Self::parameter_info(), parameter)?;
        case.config.build_with(|n, v| seed(n, v, parameter))
    }
    fn parameter_info() -> &'static [ParamInfo] {
        crate::model::params::COEFF_INFO
    }
    const PROPELLER: usize = 4;
    const SHAFT_POWER: usize = 1;
}

impl CaseVehicle<REMUS_STATES, REMUS_INPUTS> for Remus100<f64> {
    fn from_case(case: &Case) -> Result<Self, ParamError> {
        case.remus.build()
    }
    fn state_units(&self) -> &'static [&'static str; REMUS_STATES] {
        &REMUS_STATE_UNITS
    }
    fn input_units(&self) -> &'static [&'static str; REMUS_INPUTS] {
        &REMUS_INPUT_UNITS
    }
    fn seeded(case: &Case, parameter: &str) -> Result<Remus100<Dual64>, ParamError> {
        info_in(Self::parameter_info(), parameter)?;
        case.remus.build_with(|n, v| seed(n, v, parameter))
    }
    fn parameter_info() -> &'static [ParamInfo] {
        crate::model::remus100::params::REMUS_INFO
    }
    const PROPELLER: usize = 2;
    const SHAFT_POWER: usize = 1;
}
