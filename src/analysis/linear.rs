//! The closed inverse loops linearised at a point of a run: exact Jacobian of the closed-loop
//! right-hand side (model states plus the integrator states of integral loops): the model's
//! Jacobians by dual numbers through the same code the run uses, closed by the loop law.

use crate::error::ModelError;
use crate::inverse::Inverter;
use crate::inverse::inverter::Stepper;
use crate::model::{GenericModel, Limit};
use nalgebra::{Complex, DMatrix};

/// The closed-loop Jacobian at time `t` and stepper state `s`, with the loops' gains and rate
/// gains replaced by `gains` and `rate_gains` (one per loop), for internal step `h` (rate limits
/// act over it).
///
/// The operating point (state, applied inputs, which actuators sit at a limit) is the run's; the
/// gains change only the feedback around it: J = [A + B F, B G; -C, 0] with A, B the model's
/// exact Jacobians (dual numbers), F = -s K on each free actuator's output column (and
/// -s K_d A[output, :] for a rate term), G = s K_i for integral loops. A saturated actuator feeds nothing back, as in the run.
pub fn closed_loop_jacobian<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    s: &Stepper<NX, NU>,
    t: f64,
    h: f64,
    gains: &[f64],
    rate_gains: &[f64],
) -> Result<DMatrix<f64>, ModelError>
where
    M: GenericModel<NX, NU>,
{
    let (u, limits, _) = inv.applied(s, t, h);
    let (a, b) = crate::model::jacobian::linearise(&inv.model, &s.z.x, &u)?;
    let integral: Vec<usize> = (0..inv.loops.len())
        .filter(|&k| inv.loops[k].integral_gain > 0.0)
        .collect();
    let n = NX + integral.len();
    let mut j = DMatrix::<f64>::zeros(n, n);
    for r in 0..NX {
        for c in 0..NX {
            j[(r, c)] = a[(r, c)];
        }
    }
    for (k, l) in inv.loops.iter().enumerate() {
        if limits[l.actuator] != Limit::Free {
            continue;
        }
        let sk = s.signs[k];
        for r in 0..NX {
            j[(r, l.output)] -= b[(r, l.actuator)] * sk * gains[k];
        }
        if rate_gains[k] > 0.0 {
            // u_a += s K_d (r' - y'), y' = A[output, :] x near the point (a kinematic output's
            // rate does not depend on the inputs).
            for r in 0..NX {
                for c in 0..NX {
                    j[(r, c)] -= b[(r, l.actuator)] * sk * rate_gains[k] * a[(l.output, c)];
                }
            }
        }
        if let Some(col) = integral.iter().position(|&q| q == k) {
            for r in 0..NX {
                j[(r, NX + col)] += b[(r, l.actuator)] * sk * l.integral_gain;
            }
        }
    }
    for (col, &k) in integral.iter().enumerate() {
        j[(NX + col, inv.loops[k].output)] = -1.0;
    }
    Ok(j)
}

/// Eigenvalues of a square matrix.
pub fn eigenvalues(j: &DMatrix<f64>) -> Vec<Complex<f64>> {
    j.clone().complex_eigenvalues().iter().copied().collect()
}

/// The closed loops' state at time `t` of the run (from the trim, stepping as the run does).
pub fn stepper_at<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    t: f64,
) -> Result<Stepper<NX, NU>, crate::error::InverseError>
where
    M: GenericModel<NX, NU>,
{
    let trim = inv.trim()?;
    let mut s = inv.start(&trim);
    let st = inv.settings;
    let mut k = 0usize;
    loop {
        let tk = st.start + k as f64 * st.step;
        if tk >= t - 1e-9 * st.step {
            break;
        }
        let h = (t - tk).min(st.step);
        inv.advance(&mut s, tk, h)?;
        k += 1;
    }
    Ok(s)
}
