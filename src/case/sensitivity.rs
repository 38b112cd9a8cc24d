//! A case's sensitivity models: the case builds the inverter and the vehicle's model in dual
//! numbers with one parameter seeded; analysis/sensitivity.rs integrates them.

use super::{Case, CaseVehicle};
use crate::analysis::sensitivity::{Sensitivity, sensitivity_run};
use crate::error::InverseError;
use crate::model::AuvModel;

/// The sensitivity of an NPS AUV II case's inverse solution to model parameter `parameter`.
pub fn sensitivity(case: &Case, parameter: &str) -> Result<Sensitivity, InverseError> {
    case.require_nps()
        .map_err(|e| InverseError::Setup(e.to_string()))?;
    sensitivity_of::<AuvModel<f64>, 12, 6>(case, parameter)
}

/// The sensitivity of the inverse solution of a case of vehicle `V` to its model parameter
/// `parameter` (any setting `invsim params --vehicle` lists, the current's too).
pub fn sensitivity_of<V: CaseVehicle<NX, NU>, const NX: usize, const NU: usize>(
    case: &Case,
    parameter: &str,
) -> Result<Sensitivity<NX, NU>, InverseError> {
    let inv = case
        .inverter_for::<V, NX, NU>()
        .map_err(|e| InverseError::Setup(e.to_string()))?;
    let model = V::seeded(case, parameter)
        .map_err(|e| InverseError::Setup(format!("a sensitivity: {e}")))?;
    sensitivity_run(&inv, model, parameter)
}
