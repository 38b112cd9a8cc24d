//! Exact Jacobians by forward-mode dual numbers through the same generic code (no finite
//! differences): of any vector function, and of a model's derivative (A = df/dx, B = df/du).

use super::{GenericModel, Model};
use crate::error::ModelError;
use nalgebra::{DMatrix, SMatrix, SVector};
use num_dual::Dual64;

/// Value and Jacobian of `f` at `z`, one dual-number sweep per column.
pub fn jacobian<E>(
    f: impl Fn(&[Dual64]) -> Result<Vec<Dual64>, E>,
    z: &[f64],
) -> Result<(Vec<f64>, DMatrix<f64>), E> {
    let n = z.len();
    let mut value = Vec::new();
    let mut jac = DMatrix::zeros(0, n);
    let mut seeded: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
    for j in 0..n {
        seeded[j] = Dual64::new(z[j], 1.0);
        let out = f(&seeded)?;
        seeded[j] = Dual64::from(z[j]);
        if j == 0 {
            value = out.iter().map(|d| d.re).collect();
            jac = DMatrix::zeros(out.len(), n);
        }
        for (i, d) in out.iter().enumerate() {
            jac[(i, j)] = d.eps;
        }
    }
    if n == 0 {
        value = f(&seeded)?.iter().map(|d| d.re).collect();
    }
    Ok((value, jac))
}

/// A = df/dx and B = df/du of a model at (x, u), with u the applied input.
pub fn linearise<M: GenericModel<NX, NU>, const NX: usize, const NU: usize>(
    model: &M,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
) -> Result<(SMatrix<f64, NX, NX>, SMatrix<f64, NX, NU>), ModelError> {
    let dm = model.lift::<Dual64>();
    let mut z = Vec::with_capacity(NX + NU);
    z.extend(x.iter());
    z.extend(u.iter());
    let (_, j) = jacobian(
        |zz| {
            let xs = SVector::<Dual64, NX>::from_fn(|i, _| zz[i]);
            let us = SVector::<Dual64, NU>::from_fn(|i, _| zz[NX + i]);
            dm.derivative(&xs, &us).map(|d| d.iter().copied().collect())
        },
        &z,
    )?;
    let a = SMatrix::<f64, NX, NX>::from_fn(|i, k| j[(i, k)]);
    let b = SMatrix::<f64, NX, NU>::from_fn(|i, k| j[(i, NX + k)]);
    Ok((a, b))
}
