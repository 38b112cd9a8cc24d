//! The physics layer: a generic dynamic-model interface and the NPS AUV II that implements it.
//!
//! Pure functions of (parameters, state, input). Knows nothing of loops, FMI, files or logging.

pub mod actuators;
pub mod auv;
pub mod config;
pub mod crossflow;
pub mod current;
pub(crate) mod derived;
pub mod jacobian;
pub mod kernel;
pub mod kinematics;
pub mod mass;
pub mod options;
pub mod params;
pub mod propulsion;
pub mod remus100;
pub(crate) mod simd;
pub mod vectors;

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
    /// Whether state `i` is a position that integrates a velocity: its derivative need not vanish
    /// at a trim, and a trim holds it at its initial value.
    fn drifts(&self, _i: usize) -> bool {
        false
    }
    /// The rate of state `i` where it depends on the state alone (a kinematic state: a position
    /// or an angle, whose rate the body velocities give), for output-rate feedback; `None`
    /// where it depends on the inputs too.
    fn state_rate(&self, _x: &SVector<T, NX>, _i: usize) -> Option<Result<T, ModelError>> {
        None
    }
    /// The part of the derivative at `x` that depends on the state alone, where the model's
    /// derivative splits so: the rates of every state whose [`Model::state_rate`] is `Some`,
    /// the same numbers (the other slots are completed by [`Model::complete_derivative`]). It
    /// lets a step share that work between the loops' output rates and the derivative (REMUS
    /// 100's body accelerations do not depend on its commands). `None` (the default): no split.
    fn state_part(&self, _x: &SVector<T, NX>) -> Option<Result<SVector<T, NX>, ModelError>> {
        None
    }
    /// The derivative at `x` and input `u` from [`Model::state_part`]'s `part` at `x`: the same
    /// numbers as [`Model::derivative`].
    fn complete_derivative(
        &self,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        _part: SVector<T, NX>,
    ) -> Result<SVector<T, NX>, ModelError> {
        self.derivative(x, u)
    }
    /// Whether state `x` lies where the model is valid; an error names the state, its value and
    /// why the model breaks there. Integrators check it after each step.
    fn check_state(&self, _x: &SVector<f64, NX>) -> Result<(), String> {
        Ok(())
    }
    /// Where input `i`'s applied position is a state of the model (an actuator with dynamics of
    /// its own, such as a lag): that state's index and its amplitude limit. The inverse then
    /// reports the input at a limit while that state sits at it. `None` (the default): the
    /// input is applied as the actuators shape the command.
    fn actuator_state(&self, _i: usize) -> Option<(usize, f64)> {
        None
    }
    /// The command an input takes when nothing drives it (no loop, no table column).
    fn default_input(&self) -> SVector<f64, NU> {
        SVector::zeros()
    }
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

/// A model that can be re-expressed in any scalar type: the same parameters, evaluated in dual
/// numbers for exact Jacobians, or carrying a parameter's derivative for sensitivities.
pub trait GenericModel<const NX: usize, const NU: usize>: Model<f64, NX, NU> {
    /// The model in scalar `T`.
    type In<T: Scalar>: Model<T, NX, NU>;
    /// This model with every parameter as a constant of type `T`.
    fn lift<T: Scalar>(&self) -> Self::In<T>;
}
