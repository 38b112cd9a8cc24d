//! What an inverse FMU needs of its vehicle beyond the case layer's [`CaseVehicle`]: the FMU's
//! name and default case, the model's settings as variables, and how the shaft load depends on
//! the propeller command within a step. NPS AUV II (NpsAuvInverse) and REMUS 100
//! (Remus100Inverse) implement it; inverse_fmu.rs and inverse_table.rs are written against it.

use super::tables;
use crate::case::{Case, CaseVehicle};
use crate::error::ParamError;
use crate::fmi::variables::{EnumType, VarDef};
use crate::model::remus100::config::RemusConfig;
use crate::model::remus100::{REMUS_INFO, REMUS_INPUTS, REMUS_STATES, Remus100};
use crate::model::{AuvModel, Model};
use nalgebra::SVector;
use num_dual::Dual64;

/// A vehicle an inverse FMU can be exported for.
pub trait InverseVehicle<const NX: usize, const NU: usize>: CaseVehicle<NX, NU> + 'static {
    /// The FMU's model name and identifier.
    const FMU_NAME: &'static str;
    /// The case an FMU is exported for when none is named.
    const DEFAULT_CASE: &'static str;
    /// The model in dual numbers (a sensitivity run's).
    type Dual: Model<Dual64, NX, NU> + Clone + Send + std::fmt::Debug + 'static;
    /// The model with `parameter`'s dual part seeded; an unknown name lists the valid ones.
    fn dual(case: &Case, parameter: &str) -> Result<Self::Dual, ParamError>;
    /// The model's settings as parameters starting at the case's values, the internal step
    /// among them: returns the indices of the enumeration options (set by their text) and of
    /// the numeric settings (set by [`Case::set_number`]).
    fn model_parameters(v: &mut Vec<VarDef>, case: &Case) -> (Vec<usize>, Vec<usize>);
    /// The enumeration types the options use.
    fn enums() -> Vec<EnumType>;
    /// The head of the FMU's description.
    const DESCRIPTION: &'static str;
    /// The descriptions of the shaft_torque, shaft_power and shaft_energy outputs.
    const SHAFT_TEXTS: [&'static str; 3];
    /// Whether the shaft load moves with the propeller command within a step (direct
    /// feedthrough from the references that drive it).
    const SHAFT_FEEDTHROUGH: bool;
    /// The shaft torque \[N.m\] and power \[W\] at state `x` and applied input `u`, given the
    /// last internal step's input and length.
    fn shaft_load(
        &self,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        prev: Option<&SVector<f64, NU>>,
        h: f64,
    ) -> Result<(f64, f64), crate::error::ModelError>;
    /// The shaft load's derivatives with respect to the propeller command at applied input `u`
    /// (d torque/dn, d power/dn), given the last internal step's input and length; `None`
    /// where the load follows states only (a propeller with a motor lag).
    fn shaft_feedthrough(
        &self,
        u: &SVector<f64, NU>,
        prev: Option<&SVector<f64, NU>>,
        h: f64,
    ) -> Option<(f64, f64)>;
}

impl InverseVehicle<12, 6> for AuvModel<f64> {
    const FMU_NAME: &'static str = "NpsAuvInverse";
    const DEFAULT_CASE: &'static str = "paper-5.1a";
    type Dual = AuvModel<Dual64>;
    const DESCRIPTION: &'static str = "Inverse simulation of the NPS AUV II by high-gain feedback: the actuator histories that fly a required manoeuvre, with actuator limits in the loop";
    const SHAFT_TEXTS: [&'static str; 3] = [
        "Shaft torque the motor must supply",
        "Shaft power: torque times n",
        "Shaft energy since the start",
    ];
    const SHAFT_FEEDTHROUGH: bool = true;
    fn shaft_load(
        &self,
        _x: &SVector<f64, 12>,
        u: &SVector<f64, 6>,
        prev: Option<&SVector<f64, 6>>,
        h: f64,
    ) -> Result<(f64, f64), crate::error::ModelError> {
        // Torque from n and its rate over the last internal step (the model's shaft outputs,
        // without the thrust, which the FMU does not report).
        let n = u[4];
        let dndt = prev.map_or(0.0, |p| (n - p[4]) / h);
        let torque = crate::model::propulsion::shaft_torque(&self.coeffs, n, dndt);
        Ok((torque, torque * n))
    }
    fn dual(case: &Case, parameter: &str) -> Result<AuvModel<Dual64>, ParamError> {
        Self::seeded(case, parameter)
    }
    fn model_parameters(v: &mut Vec<VarDef>, case: &Case) -> (Vec<usize>, Vec<usize>) {
        let model0 = v.len();
        tables::model_parameters(v, &case.config, case.file.step);
        (vec![model0, model0 + 1], (model0 + 2..v.len()).collect())
    }
    fn enums() -> Vec<EnumType> {
        let mut enums = tables::enums();
        enums.retain(|e| e.name == "Propulsion" || e.name == "MassMatrix");
        enums
    }
    fn shaft_feedthrough(
        &self,
        u: &SVector<f64, 6>,
        prev: Option<&SVector<f64, 6>>,
        h: f64,
    ) -> Option<(f64, f64)> {
        use crate::model::propulsion::{shaft_torque, shaft_torque_slope};
        let n = u[4];
        let dtorque_dn = shaft_torque_slope(&self.coeffs, n, h);
        let torque = shaft_torque(&self.coeffs, n, prev.map_or(0.0, |p| (n - p[4]) / h));
        Some((dtorque_dn, dtorque_dn * n + torque))
    }
}

impl InverseVehicle<REMUS_STATES, REMUS_INPUTS> for Remus100<f64> {
    const FMU_NAME: &'static str = "Remus100Inverse";
    const DEFAULT_CASE: &'static str = "remus100-turn";
    type Dual = Remus100<Dual64>;
    const DESCRIPTION: &'static str = "Inverse simulation of the REMUS 100 by high-gain feedback: the command histories that fly a required manoeuvre through the fins' and propeller's lags, with the limits of their applied positions";
    const SHAFT_TEXTS: [&'static str; 3] = [
        "Propeller torque at the motor's own speed n_actual",
        "Shaft power: torque times n_actual",
        "Shaft energy since the start",
    ];
    const SHAFT_FEEDTHROUGH: bool = false;
    fn shaft_load(
        &self,
        x: &SVector<f64, REMUS_STATES>,
        u: &SVector<f64, REMUS_INPUTS>,
        _prev: Option<&SVector<f64, REMUS_INPUTS>>,
        _h: f64,
    ) -> Result<(f64, f64), crate::error::ModelError> {
        let mut out = [0.0; 3];
        self.outputs(x, u, &SVector::zeros(), &mut out)?;
        Ok((out[0], out[1]))
    }
    fn dual(case: &Case, parameter: &str) -> Result<Remus100<Dual64>, ParamError> {
        Self::seeded(case, parameter)
    }
    fn model_parameters(v: &mut Vec<VarDef>, case: &Case) -> (Vec<usize>, Vec<usize>) {
        let first = v.len();
        remus_parameters(v, &case.remus, case.file.step);
        (Vec::new(), (first..v.len()).collect())
    }
    fn enums() -> Vec<EnumType> {
        Vec::new()
    }
    fn shaft_feedthrough(
        &self,
        _u: &SVector<f64, REMUS_INPUTS>,
        _prev: Option<&SVector<f64, REMUS_INPUTS>>,
        _h: f64,
    ) -> Option<(f64, f64)> {
        // The propeller turns at its motor's own speed (a state): no command reaches the load
        // within a step.
        None
    }
}

/// REMUS 100's settings as parameters at `cfg`'s values, after the internal step.
pub fn remus_parameters(v: &mut Vec<VarDef>, cfg: &RemusConfig, step: f64) {
    v.push(tables::step_param(step));
    for p in REMUS_INFO {
        v.push(tables::coefficient_param(
            p,
            cfg.coeffs.get(p.name).unwrap_or(p.default),
        ));
    }
}
