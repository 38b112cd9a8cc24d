//! The physics layer: a generic dynamic-model interface and the NPS AUV II that implements it.
//!
//! Pure functions of (parameters, state, input). Knows nothing of loops, FMI, files or logging.

pub mod actuators;
pub mod auv;
pub mod config;
pub mod crossflow;
pub mod kinematics;
pub mod mass;
pub mod params;
pub mod propulsion;

use crate::error::ModelError;
use crate::scalar::Scalar;
use nalgebra::SVector;

pub use actuators::{Actuators, Limit};
pub use auv::{AuvModel, INPUT_NAMES, N_INPUTS, N_STATES, OUTPUT_NAMES, STATE_NAMES};
pub use config::{AuvConfig, MassMatrixKind, Propulsion};

/// A state-space model dx/dt = f(x, u) with `NX` states and `NU` actuator inputs, evaluated in the
/// scalar type `T`. Simulation, inversion and analysis are written against this trait only.
pub trait Model<T: Scalar, const NX: usize, const NU: usize> {
    /// State names, in state-vector order.
    fn state_names(&self) -> &'static [&'static str; NX];
    /// Input names, in input-vector order.
    fn input_names(&self) -> &'static [&'static str; NU];
    /// The actuators' amplitude, rate and dead-zone limits.
    fn actuators(&self) -> &Actuators<NU>;
    /// The state derivative for an input that has already been through the actuators.
    fn derivative(
        &self,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
    ) -> Result<SVector<T, NX>, ModelError>;
    /// Names of further outputs computed by [`Model::outputs`].
    fn output_names(&self) -> &'static [&'static str] {
        &[]
    }
    /// Further outputs at state `x`, applied input `u` and input rate `dudt` (backward difference
    /// over the last internal step); `out` has `output_names().len()` slots.
    fn outputs(
        &self,
        _x: &SVector<f64, NX>,
        _u: &SVector<f64, NU>,
        _dudt: &SVector<f64, NU>,
        _out: &mut [f64],
    ) -> Result<(), ModelError> {
        Ok(())
    }
}
