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
