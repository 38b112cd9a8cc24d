//! One feedback loop: a model output paired with an actuator, a gain magnitude, an optional
//! explicit sign, integral gain and output-rate gain, and the required output history. Also the
//! loop law and the loop sign from the control effectiveness.

use crate::error::ModelError;
use crate::model::{Actuators, Limit, Model};
use crate::scalar::Scalar;
use crate::simulation::profile::Reference;
use crate::simulation::rk4::Augmented;
use nalgebra::{SMatrix, SVector};

/// A loop: actuator command = sign (gain e + rate_gain e' + integral_gain * integral of e),
/// e = reference - y, e' = reference' - y' (y' exact from the model's kinematics).
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    /// Index of the output state.
    pub output: usize,
    /// Index of the actuator input.
    pub actuator: usize,
    /// Proportional gain magnitude (actuator unit per output unit).
    pub gain: f64,
    /// Explicit sign (+1 or -1) overriding the one derived from the control effectiveness.
    pub sign: Option<f64>,
    /// Integral gain magnitude (0: proportional only, the paper's method).
    pub integral_gain: f64,
    /// Output-rate gain magnitude (actuator unit per output unit per second; 0: none, the
    /// paper's method). Only for outputs whose rate depends on the state alone (positions and
    /// angles: [`Model::state_rate`]).
    pub rate_gain: f64,
    /// The required output history.
    pub reference: Reference,
}

/// The loop sign's source quantity: the first derivative of the output that the actuator
/// affects, from the linearisation (A, B) at a trim: e_y' A^(k-1) B e_a for the smallest k with a
/// non-zero value (k = 1 for a velocity and its force, k = 2 for theta and q, psi and r).
pub fn effectiveness<const NX: usize, const NU: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NU>,
    output: usize,
    actuator: usize,
) -> (f64, usize) {
    let mut v: SVector<f64, NX> = b.column(actuator).into_owned();
    for k in 1..=NX {
        let scale = v.amax();
        if scale == 0.0 {
            break;
        }
        if v[output].abs() > 1e-9 * scale {
            return (v[output], k);
        }
        v = a * v;
    }
    (0.0, 0)
}

/// The loops' reference values and, for loops with a rate term, their rates at one time,
/// indexed by loop (slots past the last loop are 0; a valid loop set has at most one loop per
/// actuator, so at most `NU`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refs<const NU: usize> {
    pub value: [f64; NU],
    pub rate: [f64; NU],
}

/// Each loop's reference (and, where it has a rate term, its rate) at time `t`.
pub fn reference_values<const NU: usize>(loops: &[Loop], t: f64) -> Refs<NU> {
    let mut r = Refs {
        value: [0.0; NU],
        rate: [0.0; NU],
    };
    for (k, l) in loops.iter().enumerate().take(NU) {
        r.value[k] = l.reference.value(t);
        if l.rate_gain > 0.0 {
            r.rate[k] = l.reference.derivative(t);
        }
    }
    r
}

/// Each rate loop's output rate y' at state `x`, indexed by loop (0 for loops without a rate
/// term). The loop set was validated: every rate loop's output has a state rate.
pub fn output_rates<T: Scalar, M: Model<T, NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    loops: &[Loop],
    x: &SVector<T, NX>,
) -> Result<SVector<T, NU>, ModelError> {
    let mut r = SVector::<T, NU>::zeros();
    for (k, l) in loops.iter().enumerate().take(NU) {
        if l.rate_gain > 0.0 {
            r[k] = model
                .state_rate(x, l.output)
                .unwrap_or_else(|| Ok(T::cst(0.0)))?;
        }
    }
    Ok(r)
}

/// Whether any loop has a rate term.
pub fn any_rate(loops: &[Loop]) -> bool {
    loops.iter().any(|l| l.rate_gain > 0.0)
}

/// Actuator commands of all loops for the loops' references `refs` (from
/// [`reference_values`]), (x, integrators) and the rate loops' output rates `ydot` (from
/// [`output_rates`]); inputs no loop drives take `fixed`.
/// Returns the commands and each loop's error (indexed by loop).
#[allow(clippy::too_many_arguments)]
pub fn commands<T: Scalar, const NX: usize, const NU: usize>(
    loops: &[Loop],
    signs: &[f64],
    fixed: &SVector<f64, NU>,
    refs: &Refs<NU>,
    x: &SVector<T, NX>,
    xi: &SVector<T, NU>,
    ydot: &SVector<T, NU>,
) -> (SVector<T, NU>, SVector<T, NU>) {
    let mut cmd = fixed.map(T::cst);
    let mut err = SVector::<T, NU>::zeros();
    for (k, l) in loops.iter().enumerate() {
        let e = T::cst(refs.value[k]) - x[l.output];
        let mut c = e * l.gain;
        if l.rate_gain > 0.0 {
            c += (T::cst(refs.rate[k]) - ydot[k]) * l.rate_gain;
        }
        if l.integral_gain > 0.0 {
            c += xi[k] * l.integral_gain;
        }
        cmd[l.actuator] = c * signs[k];
        err[k] = e;
    }
    (cmd, err)
}

/// The closed loops' right-hand side for the loops' reference values `refs` at the stage time:
/// the model derivative under the loops'
/// commands (through the actuators, rate-limited against the step's `start` input over `h`),
/// and the integrators' rates (conditional integration: an integral holds while its actuator is
/// at a limit and the error pushes it further). Returns the derivative and the applied input.
/// The one definition the inverse run, its sensitivity run and the FMU step.
#[allow(clippy::too_many_arguments)]
pub fn closed_loop_rhs<T: Scalar, M: Model<T, NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    act: &Actuators<NU>,
    loops: &[Loop],
    signs: &[f64],
    fixed: &SVector<f64, NU>,
    start: Option<&SVector<T, NU>>,
    h: f64,
    refs: &Refs<NU>,
    z: &Augmented<T, NX, NU>,
) -> Result<(Augmented<T, NX, NU>, SVector<T, NU>), ModelError> {
    let ydot = output_rates(model, loops, &z.x)?;
    let (c, e) = commands(loops, signs, fixed, refs, &z.x, &z.xi, &ydot);
    let (us, lim) = act.shape(&c, start, h);
    let dx = model.derivative(&z.x, &us)?;
    let mut dxi = SVector::<T, NU>::zeros();
    for (j, l) in loops.iter().enumerate() {
        if l.integral_gain > 0.0 {
            let pushes = (e[j].val() * signs[j]).signum() == us[l.actuator].val().signum();
            if !(lim[l.actuator] == Limit::Amplitude && pushes) {
                dxi[j] = e[j];
            }
        }
    }
    Ok((Augmented { x: dx, xi: dxi }, us))
}
