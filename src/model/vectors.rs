//! The vehicle's state and input vectors: their sizes, names, SI units, and the check that
//! names the first non-finite value.

use crate::error::ModelError;
use crate::scalar::Scalar;
use nalgebra::SVector;

pub const N_STATES: usize = 12;
pub const N_INPUTS: usize = 6;

/// Where each state sits in the state vector (both vehicles' first twelve states are these).
pub mod state {
    pub const U: usize = 0;
    pub const V: usize = 1;
    pub const W: usize = 2;
    pub const P: usize = 3;
    pub const Q: usize = 4;
    pub const R: usize = 5;
    /// North position (m).
    pub const X: usize = 6;
    /// East position (the track offset of a run along x) (m).
    pub const Y: usize = 7;
    /// Depth, positive down (m).
    pub const Z: usize = 8;
    pub const PHI: usize = 9;
    pub const THETA: usize = 10;
    pub const PSI: usize = 11;
}
/// State names, in state-vector order.
pub const STATE_NAMES: [&str; N_STATES] = [
    "u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
];
/// SI units of the states.
/// What each of the 12 rigid-body states is, in words (both vehicles share them).
pub const STATE_DESCRIPTIONS: [&str; N_STATES] = [
    "surge velocity",
    "sway velocity",
    "heave velocity",
    "roll rate",
    "pitch rate",
    "yaw rate",
    "North position",
    "East position",
    "Down position (positive down)",
    "roll angle",
    "pitch angle",
    "yaw angle",
];
pub const STATE_UNITS: [&str; N_STATES] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "m", "m", "m", "rad", "rad", "rad",
];
/// Input names, in input-vector order.
pub const INPUT_NAMES: [&str; N_INPUTS] = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"];
/// SI units of the inputs.
pub const INPUT_UNITS: [&str; N_INPUTS] = ["rad", "rad", "rad", "rad", "rad/s", "N"];
/// The units users read the states in (display units of [`STATE_UNITS`]).
pub const STATE_DISPLAY_UNITS: [&str; N_STATES] = [
    "m/s", "m/s", "m/s", "deg/s", "deg/s", "deg/s", "m", "m", "m", "deg", "deg", "deg",
];
/// The units users read the inputs in (display units of [`INPUT_UNITS`]: rpm for n).
pub const INPUT_DISPLAY_UNITS: [&str; N_INPUTS] = ["deg", "deg", "deg", "deg", "rpm", "N"];

/// A state's or input's SI unit and display unit, by name: the one catalogue the CLI's tables
/// and both FMUs' descriptions read (None for any other name).
pub fn units_of(name: &str) -> Option<(&'static str, &'static str)> {
    if let Some(i) = STATE_NAMES.iter().position(|n| *n == name) {
        return Some((STATE_UNITS[i], STATE_DISPLAY_UNITS[i]));
    }
    if let Some(i) = INPUT_NAMES.iter().position(|n| *n == name) {
        return Some((INPUT_UNITS[i], INPUT_DISPLAY_UNITS[i]));
    }
    // The REMUS 100's actuator states, in their inputs' units.
    name.strip_suffix("_actual").and_then(units_of)
}

/// Further outputs: shaft torque \[N.m\], shaft power \[W\], thrust \[N\].
pub const OUTPUT_NAMES: [&str; 3] = ["shaft_torque", "shaft_power", "thrust"];
/// SI units of the further outputs.
pub const OUTPUT_UNITS: [&str; 3] = ["N.m", "W", "N"];

/// State vector `u v w p q r x y z phi theta psi`.
pub type State<T> = SVector<T, N_STATES>;
/// Input vector `delta_r delta_s delta_bp delta_bs n B`.
pub type Input<T> = SVector<T, N_INPUTS>;

/// The first non-finite state or input, as the error that names it.
pub(super) fn non_finite(x: &State<f64>, inp: &Input<f64>) -> Result<(), ModelError> {
    check_finite(x, &STATE_NAMES)?;
    check_finite(inp, &INPUT_NAMES)
}

pub(super) fn check_finite<T: Scalar, const N: usize>(
    v: &SVector<T, N>,
    names: &[&'static str; N],
) -> Result<(), ModelError> {
    for (i, name) in names.iter().enumerate() {
        if !v[i].val().is_finite() {
            return Err(ModelError::NonFiniteInput {
                variable: name,
                value: v[i].val(),
            });
        }
    }
    Ok(())
}
