//! A stiff solver for Model Exchange: Rodas3, the four-stage Rosenbrock method of order 3 with
//! an embedded order-2 solution (Sandu et al., 1997), L-stable and stiffly accurate. Each step
//! solves four linear systems with one LU factorisation of I/(h gamma) - J, where J is the
//! Jacobian of the right-hand side at the step's start (by finite differences here: the FMU's
//! derivatives at perturbed states); the difference between the two solutions is the error
//! estimate the step size control reads. Pure numerics over a right-hand side closure: it knows
//! nothing of FMUs.

use nalgebra::{DMatrix, DVector};

/// The diagonal coefficient gamma.
const GAMMA: f64 = 0.5;
/// The stage coefficients a_ij and c_ij (j < i), row by row: stage 2 has one, stage 3 two,
/// stage 4 three.
const A: [f64; 6] = [0.0, 2.0, 0.0, 2.0, 0.0, 1.0];
const C: [f64; 6] = [4.0, 1.0, -1.0, 1.0, -1.0, -8.0 / 3.0];
/// The weights of the solution (M) and of the error estimate (E).
const M: [f64; 4] = [2.0, 0.0, 1.0, 1.0];
const E: [f64; 4] = [0.0, 0.0, 0.0, 1.0];
/// Where each stage evaluates the right-hand side in time (a fraction of h), the sum of its
/// gamma_ij (the weight of df/dt), and whether it evaluates it anew (stage 2 reuses stage 1's).
const ALPHA: [f64; 4] = [0.0, 0.0, 1.0, 1.0];
const GAMMA_SUM: [f64; 4] = [0.5, 1.5, 0.0, 0.0];
const NEW_F: [bool; 4] = [true, false, true, true];

/// A right-hand side: the derivative at (t, y), or the error its evaluation gave.
pub(crate) type Rhs<'a, Err> = dyn FnMut(f64, &[f64]) -> Result<Vec<f64>, Err> + 'a;

/// A step's solution and its error estimate's components.
pub(crate) type Stepped = (Vec<f64>, Vec<f64>);

/// The order of the embedded error estimate plus one: the exponent of the step size control.
pub(crate) const ERROR_ORDER: f64 = 3.0;

/// The right-hand side linearised at a step's start: f there, its Jacobian in the state and
/// its derivative in time.
#[derive(Clone, Debug)]
pub(crate) struct Linearised {
    pub f0: Vec<f64>,
    jacobian: DMatrix<f64>,
    dfdt: Vec<f64>,
}

/// The right-hand side's value, Jacobian and time derivative at (t, y) by forward differences
/// (n + 1 evaluations beside `f0`, the value there).
pub(crate) fn linearise<Err>(
    f: &mut Rhs<'_, Err>,
    t: f64,
    y: &[f64],
    f0: Vec<f64>,
) -> Result<Linearised, Err> {
    let n = y.len();
    let root_eps = f64::EPSILON.sqrt();
    let mut jacobian = DMatrix::zeros(n, n);
    let mut yp = y.to_vec();
    for j in 0..n {
        let d = root_eps * y[j].abs().max(1.0);
        yp[j] = y[j] + d;
        let d = yp[j] - y[j];
        let fj = f(t, &yp)?;
        for i in 0..n {
            jacobian[(i, j)] = (fj[i] - f0[i]) / d;
        }
        yp[j] = y[j];
    }
    let dt = root_eps * t.abs().max(1.0);
    let ft = f(t + dt, y)?;
    let dfdt = ft.iter().zip(&f0).map(|(a, b)| (a - b) / dt).collect();
    Ok(Linearised { f0, jacobian, dfdt })
}

/// One Rodas3 step of length `h` from (t, y), linearised there: the order-3 solution and the
/// error estimate's components, or `Ok(None)` when I/(h gamma) - J is singular (the caller
/// shortens the step).
pub(crate) fn step<Err>(
    f: &mut Rhs<'_, Err>,
    t: f64,
    y: &[f64],
    h: f64,
    lin: &Linearised,
) -> Result<Option<Stepped>, Err> {
    let n = y.len();
    if n == 0 {
        // No states (an FMU of inputs, outputs and events only): nothing to integrate.
        return Ok(Some((Vec::new(), Vec::new())));
    }
    let mut matrix = -lin.jacobian.clone();
    for i in 0..n {
        matrix[(i, i)] += 1.0 / (h * GAMMA);
    }
    let lu = matrix.lu();
    if !lu.is_invertible() {
        return Ok(None);
    }
    let mut k: Vec<DVector<f64>> = Vec::with_capacity(4);
    let mut fcn = DVector::from_column_slice(&lin.f0);
    for s in 0..4usize {
        let row = s * s.saturating_sub(1) / 2;
        if s > 0 && NEW_F[s] {
            let mut ys = DVector::from_column_slice(y);
            for (j, kj) in k.iter().enumerate() {
                ys.axpy(A[row + j], kj, 1.0);
            }
            fcn = DVector::from_vec(f(t + ALPHA[s] * h, ys.as_slice())?);
        }
        let mut rhs = fcn.clone();
        for (j, kj) in k.iter().enumerate() {
            rhs.axpy(C[row + j] / h, kj, 1.0);
        }
        if GAMMA_SUM[s] != 0.0 {
            for (r, d) in rhs.iter_mut().zip(&lin.dfdt) {
                *r += h * GAMMA_SUM[s] * d;
            }
        }
        let Some(ks) = lu.solve(&rhs) else {
            return Ok(None);
        };
        k.push(ks);
    }
    let mut y_new = DVector::from_column_slice(y);
    let mut err = DVector::zeros(n);
    for (j, kj) in k.iter().enumerate() {
        y_new.axpy(M[j], kj, 1.0);
        err.axpy(E[j], kj, 1.0);
    }
    Ok(Some((y_new.as_slice().to_vec(), err.as_slice().to_vec())))
}

#[cfg(test)]
mod tests {
    use super::*;

    type Rhs = dyn FnMut(f64, &[f64]) -> Result<Vec<f64>, ()>;

    /// Fixed steps of `h` from 0 to `end`.
    fn integrate(f: &mut Rhs, y0: &[f64], h: f64, end: f64) -> Vec<f64> {
        let (mut t, mut y) = (0.0, y0.to_vec());
        while t < end - 1e-12 {
            let f0 = f(t, &y).unwrap();
            let lin = linearise(f, t, &y, f0).unwrap();
            y = step(f, t, &y, h, &lin).unwrap().unwrap().0;
            t += h;
        }
        y
    }

    #[test]
    fn the_error_falls_with_the_cube_of_the_step() {
        // y' = -y + sin t, y(0) = 1: y = 1.5 e^-t + (sin t - cos t) / 2.
        let exact = |t: f64| 1.5 * (-t).exp() + 0.5 * (t.sin() - t.cos());
        let mut f = |t: f64, y: &[f64]| Ok::<_, ()>(vec![-y[0] + t.sin()]);
        let errs: Vec<f64> = [0.1, 0.05, 0.025]
            .iter()
            .map(|&h| (integrate(&mut f, &[1.0], h, 2.0)[0] - exact(2.0)).abs())
            .collect();
        for w in errs.windows(2) {
            let ratio = w[0] / w[1];
            assert!(
                (6.0..11.0).contains(&ratio),
                "halving h divides the error by {ratio}: {errs:?}"
            );
        }
    }

    #[test]
    fn a_stiff_mode_is_damped_at_steps_far_beyond_its_time_constant() {
        // y' = -1e6 (y - cos t) - sin t, y(0) = 0: y = cos t after a transient of 1 us; steps
        // of 0.1 s (1e5 time constants) are stable and land on cos t.
        let mut f = |t: f64, y: &[f64]| Ok::<_, ()>(vec![-1e6 * (y[0] - t.cos()) - t.sin()]);
        let y = integrate(&mut f, &[0.0], 0.1, 1.0);
        assert!(
            (y[0] - 1.0f64.cos()).abs() < 1e-6,
            "{} against {}",
            y[0],
            1.0f64.cos()
        );
    }

    #[test]
    fn a_model_without_states_steps_without_a_matrix() {
        let mut f = |_t: f64, _y: &[f64]| Ok::<_, ()>(Vec::new());
        let lin = linearise(&mut f, 0.0, &[], Vec::new()).unwrap();
        assert_eq!(
            step(&mut f, 0.0, &[], 0.1, &lin),
            Ok(Some((vec![], vec![])))
        );
    }

    #[test]
    fn the_error_estimate_is_of_the_step_s_error() {
        let mut f = |_t: f64, y: &[f64]| Ok::<_, ()>(vec![y[1], -y[0]]);
        let y0 = [1.0, 0.0];
        let f0 = f(0.0, &y0).unwrap();
        let lin = linearise(&mut f, 0.0, &y0, f0).unwrap();
        let (y, e) = step(&mut f, 0.0, &y0, 0.1, &lin).unwrap().unwrap();
        let true_err = (y[0] - 0.1f64.cos()).abs();
        let est = e[0].abs();
        assert!(
            est > 0.0 && est < 1e-3 && true_err < est * 10.0,
            "{true_err} {est}"
        );
    }
}
