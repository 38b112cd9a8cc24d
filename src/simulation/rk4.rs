//! The classical fourth-order Runge-Kutta step, generic over the scalar, the state container and
//! the right-hand side.

use crate::scalar::Scalar;
use nalgebra::SVector;
use std::ops::{Add, Mul};

/// A state an ODE integrator can combine: sums and products with a scalar.
pub trait OdeState<T>: Copy + Add<Output = Self> + Mul<T, Output = Self> {}
impl<T, S: Copy + Add<Output = S> + Mul<T, Output = S>> OdeState<T> for S {}

/// One RK4 step of length `h` from (`t`, `x`) for dx/dt = f(t, x).
pub fn rk4<T: Scalar, S: OdeState<T>, E>(
    mut f: impl FnMut(f64, &S) -> Result<S, E>,
    t: f64,
    x: &S,
    h: f64,
) -> Result<S, E> {
    let half = T::cst(0.5 * h);
    let k1 = f(t, x)?;
    let k2 = f(t + 0.5 * h, &(*x + k1 * half))?;
    let k3 = f(t + 0.5 * h, &(*x + k2 * half))?;
    let k4 = f(t + h, &(*x + k3 * T::cst(h)))?;
    Ok(*x + (k1 + (k2 + k3) * T::cst(2.0) + k4) * T::cst(h / 6.0))
}

/// One RK4 step for a plain state vector.
pub fn rk4_step<T: Scalar, const N: usize, E>(
    f: impl FnMut(f64, &SVector<T, N>) -> Result<SVector<T, N>, E>,
    t: f64,
    x: &SVector<T, N>,
    h: f64,
) -> Result<SVector<T, N>, E> {
    rk4::<T, SVector<T, N>, E>(f, t, x, h)
}

/// A model state extended by integrator states (one slot per actuator).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Augmented<T: Scalar, const NX: usize, const NU: usize> {
    pub x: SVector<T, NX>,
    pub xi: SVector<T, NU>,
}

impl<T: Scalar, const NX: usize, const NU: usize> Add for Augmented<T, NX, NU> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Augmented {
            x: self.x + o.x,
            xi: self.xi + o.xi,
        }
    }
}

impl<T: Scalar, const NX: usize, const NU: usize> Mul<T> for Augmented<T, NX, NU> {
    type Output = Self;
    fn mul(self, k: T) -> Self {
        Augmented {
            x: self.x * k,
            xi: self.xi * k,
        }
    }
}

/// [`rk4`] for a state whose size is known only at run time (an imported Model Exchange FMU):
/// the same operations in the same order, so it gives the same bits as [`rk4_step`].
pub fn rk4_dyn<E>(
    mut f: impl FnMut(f64, &[f64]) -> Result<Vec<f64>, E>,
    t: f64,
    x: &[f64],
    h: f64,
) -> Result<Vec<f64>, E> {
    let half = 0.5 * h;
    let along =
        |k: &[f64], s: f64| -> Vec<f64> { x.iter().zip(k).map(|(a, b)| a + b * s).collect() };
    let k1 = f(t, x)?;
    let k2 = f(t + 0.5 * h, &along(&k1, half))?;
    let k3 = f(t + 0.5 * h, &along(&k2, half))?;
    let k4 = f(t + h, &along(&k3, h))?;
    Ok((0..x.len())
        .map(|i| x[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * (h / 6.0))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_run_time_sized_step_gives_the_same_bits_as_the_fixed_one() {
        let f = |t: f64, x: &SVector<f64, 3>| -> Result<SVector<f64, 3>, ()> {
            Ok(SVector::from([
                x[1],
                -x[0].sin() + 0.1 * t,
                x[0] * x[2] - 1.0,
            ]))
        };
        let x0 = SVector::from([0.3, -1.2, 2.5]);
        let a = rk4_step(f, 0.7, &x0, 0.013).unwrap();
        let b = rk4_dyn(
            |t, x: &[f64]| f(t, &SVector::from_column_slice(x)).map(|v| v.as_slice().to_vec()),
            0.7,
            x0.as_slice(),
            0.013,
        )
        .unwrap();
        assert_eq!(a.as_slice(), b.as_slice());
    }
}
