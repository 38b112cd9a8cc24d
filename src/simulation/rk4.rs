//! The classical fourth-order Runge-Kutta step, generic over the scalar and the right-hand side.

use crate::scalar::Scalar;
use nalgebra::SVector;

/// One RK4 step of length `h` from (`t`, `x`) for dx/dt = f(t, x).
pub fn rk4_step<T: Scalar, const N: usize, E>(
    mut f: impl FnMut(f64, &SVector<T, N>) -> Result<SVector<T, N>, E>,
    t: f64,
    x: &SVector<T, N>,
    h: f64,
) -> Result<SVector<T, N>, E> {
    let half = T::cst(0.5 * h);
    let k1 = f(t, x)?;
    let k2 = f(t + 0.5 * h, &(x + k1 * half))?;
    let k3 = f(t + 0.5 * h, &(x + k2 * half))?;
    let k4 = f(t + h, &(x + k3 * T::cst(h)))?;
    Ok(x + (k1 + (k2 + k3) * T::cst(2.0) + k4) * T::cst(h / 6.0))
}
