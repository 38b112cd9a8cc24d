//! The closed-loop trim (docs/method.md, "The starting point"): the state at which the loops' own
//! commands hold the model steady on the initial references, up to each proportional loop's
//! steady-state error. Solved by Gauss-Newton with exact (dual-number) Jacobians in two phases:
//! first the open-loop trim (outputs exactly on their references, actuators free), where the
//! loop signs are taken; then the closed-loop trim, started from it, so the solver finds the
//! trim with the actuators working rather than the n = 0 equilibrium a surge loop also has.

use super::loops::{Loop, effectiveness};
use super::lstsq::{largest_singular_value, lstsq};
use crate::error::InverseError;
use crate::model::GenericModel;
use crate::model::jacobian::{jacobian, linearise};
use crate::scalar::Scalar;
use nalgebra::{DVector, SVector};
use num_dual::Dual64;

/// The trim found for a set of loops.
#[derive(Clone, Debug, PartialEq)]
pub struct Trim<const NX: usize, const NU: usize> {
    /// Open-loop trim: outputs exactly on their references.
    pub open_x: SVector<f64, NX>,
    pub open_u: SVector<f64, NU>,
    /// Closed-loop trim state and the inputs the loops command there.
    pub x: SVector<f64, NX>,
    pub u: SVector<f64, NU>,
    /// Control effectiveness of each loop at the open-loop trim, and its relative degree.
    pub effectiveness: Vec<(f64, usize)>,
    /// Loop signs in use (derived, or the explicit override).
    pub signs: Vec<f64>,
    /// Initial integrator state per loop (integral loops only; 0 otherwise).
    pub xi: SVector<f64, NU>,
}

/// Largest change of a state unknown per Newton step (its SI unit: m/s, rad/s, rad).
const STATE_STEP: f64 = 0.05;

enum Phase<'a> {
    Open,
    Closed(&'a [f64]),
}

/// The trim equations: unknowns z = (free states, loop actuators), residuals = derivatives of
/// the free states and one equation per loop. Generic over the scalar, so the same equations give
/// the Jacobian (dual states) and the parameter sensitivity (dual parameters).
struct TrimProblem<'a, const NX: usize, const NU: usize> {
    free: Vec<usize>,
    loops: &'a [Loop],
    refs: Vec<f64>,
    /// The references' rates at the start (loops with a rate term).
    rates: Vec<f64>,
    fixed: SVector<f64, NU>,
    base: SVector<f64, NX>,
}

impl<'a, const NX: usize, const NU: usize> TrimProblem<'a, NX, NU> {
    fn new<M: GenericModel<NX, NU>>(
        model: &M,
        loops: &'a [Loop],
        fixed: &SVector<f64, NU>,
        base: &SVector<f64, NX>,
        t0: f64,
    ) -> Self {
        TrimProblem {
            free: (0..NX).filter(|&i| !model.drifts(i)).collect(),
            loops,
            refs: loops.iter().map(|l| l.reference.value(t0)).collect(),
            rates: loops.iter().map(|l| l.reference.derivative(t0)).collect(),
            fixed: *fixed,
            base: *base,
        }
    }

    fn unpack<T: Scalar>(&self, z: &[T]) -> (SVector<T, NX>, SVector<T, NU>) {
        let nf = self.free.len();
        let mut x = self.base.map(T::cst);
        for (j, &i) in self.free.iter().enumerate() {
            x[i] = z[j];
        }
        let mut u = self.fixed.map(T::cst);
        for (k, l) in self.loops.iter().enumerate() {
            u[l.actuator] = z[nf + k];
        }
        (x, u)
    }

    fn residual<T: Scalar, Mm: crate::model::Model<T, NX, NU>>(
        &self,
        m: &Mm,
        z: &[T],
        phase: &Phase,
    ) -> Result<Vec<T>, crate::error::ModelError> {
        let (x, u) = self.unpack(z);
        let f = m.derivative(&x, &u)?;
        let mut r: Vec<T> = self.free.iter().map(|&i| f[i]).collect();
        for (k, l) in self.loops.iter().enumerate() {
            let e = T::cst(self.refs[k]) - x[l.output];
            r.push(match phase {
                Phase::Open => -e,
                Phase::Closed(signs) => {
                    if l.integral_gain > 0.0 {
                        -e // an integral loop settles with no error
                    } else if l.rate_gain > 0.0 {
                        // u = s (K e + K_d (r' - y')), y' from the kinematics.
                        let ydot = m
                            .state_rate(&x, l.output)
                            .unwrap_or_else(|| Ok(T::cst(0.0)))?;
                        u[l.actuator] / (signs[k] * l.gain)
                            - e
                            - (T::cst(self.rates[k]) - ydot) * (l.rate_gain / l.gain)
                    } else {
                        u[l.actuator] / (signs[k] * l.gain) - e
                    }
                }
            });
        }
        Ok(r)
    }
}

/// d(trim)/d(parameter): the closed-loop trim's state and integrator sensitivities, by the
/// implicit function theorem, dz/dp = -J_z^+ dr/dp, with J_z from dual states and dr/dp from
/// `model_p`, the model whose parameter carries a unit dual part.
pub fn trim_sensitivity<M, Mp, const NX: usize, const NU: usize>(
    model: &M,
    model_p: &Mp,
    loops: &[Loop],
    fixed: &SVector<f64, NU>,
    base: &SVector<f64, NX>,
    t0: f64,
    trim: &Trim<NX, NU>,
) -> Result<(SVector<f64, NX>, SVector<f64, NU>), InverseError>
where
    M: GenericModel<NX, NU>,
    Mp: crate::model::Model<Dual64, NX, NU>,
{
    let dm = model.lift::<Dual64>();
    let problem = TrimProblem::new(model, loops, fixed, base, t0);
    let nf = problem.free.len();
    let mut z: Vec<f64> = problem.free.iter().map(|&i| trim.x[i]).collect();
    z.extend(loops.iter().map(|l| trim.u[l.actuator]));
    let phase = Phase::Closed(&trim.signs);
    let (_, j) =
        jacobian(|zz| problem.residual(&dm, zz, &phase), &z).map_err(InverseError::TrimModel)?;
    let zd: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
    let rp = problem
        .residual(model_p, &zd, &phase)
        .map_err(InverseError::TrimModel)?;
    let rhs = -DVector::from_iterator(rp.len(), rp.iter().map(|d| d.eps));
    if j.iter().any(|v| !v.is_finite()) {
        return Err(InverseError::Trim(
            "the trim's Jacobian is not finite: no sensitivity".into(),
        ));
    }
    let smax = largest_singular_value(&j);
    let dz = lstsq(&j, &rhs, 1e-12 * smax.max(1e-300)).ok_or_else(|| {
        InverseError::Trim("the trim's least-squares solve did not converge".into())
    })?;
    let mut dx = SVector::<f64, NX>::zeros();
    for (j, &i) in problem.free.iter().enumerate() {
        dx[i] = dz[j];
    }
    let mut dxi = SVector::<f64, NU>::zeros();
    for (k, l) in loops.iter().enumerate() {
        if l.integral_gain > 0.0 {
            dxi[k] = dz[nf + k] / (trim.signs[k] * l.integral_gain);
        }
    }
    Ok((dx, dxi))
}

/// The trim's initial guess: outputs on their references, actuators at zero, except where zero
/// actuation is a degenerate equilibrium of the loop: the output has no restoring or damping
/// term of its own there (A[y][y] = 0) though the actuator acts on it directly. That is the
/// surge loop at n = 0 with the bilinear thrust (no surge drag): its actuator starts at half its
/// range.
fn initial_guess<M, const NX: usize, const NU: usize>(
    model: &M,
    loops: &[Loop],
    fixed: &SVector<f64, NU>,
    base: &SVector<f64, NX>,
    free: &[usize],
    refs: &[f64],
) -> Result<Vec<f64>, InverseError>
where
    M: GenericModel<NX, NU>,
{
    let nf = free.len();
    let mut z = vec![0.0; nf + loops.len()];
    for (j, &i) in free.iter().enumerate() {
        z[j] = base[i];
    }
    for (k, l) in loops.iter().enumerate() {
        if let Some(j) = free.iter().position(|&i| i == l.output) {
            z[j] = refs[k];
        }
    }
    let mut x_guess = *base;
    for (j, &i) in free.iter().enumerate() {
        x_guess[i] = z[j];
    }
    let mut u_guess = *fixed;
    for l in loops {
        u_guess[l.actuator] = 0.0;
    }
    let (a0, mut b0) = linearise(model, &x_guess, &u_guess).map_err(InverseError::TrimModel)?;
    // An actuator with a state of its own (a lag) acts on the output through that state: the
    // guess looks at the state's column.
    for l in loops {
        if let Some((i, _)) = model.actuator_state(l.actuator) {
            b0.set_column(l.actuator, &a0.column(i));
        }
    }
    for (k, l) in loops.iter().enumerate() {
        let (e, degree) = effectiveness(&a0, &b0, l.output, l.actuator);
        // Within round-off of zero: initial states of 1e-18 (a trim written out and read back)
        // must not turn the guess into another one. An actuator with no effect at 0 (the
        // `original` propeller: its force goes with |eta| eta, flat at n = 0) starts at half its
        // limit too, or the solver would sit on that stationary point.
        let degenerate = (degree == 1 && a0[(l.output, l.output)].abs() <= 1e-9) || e == 0.0;
        let state = model.actuator_state(l.actuator);
        let m = state.map_or(model.actuators().max[l.actuator], |(_, lim)| lim);
        z[nf + k] = if degenerate && m.is_finite() {
            0.5 * m
        } else {
            0.0
        };
        // The actuator's own state starts where its command does.
        if let Some(j) = state.and_then(|(i, _)| free.iter().position(|&f| f == i)) {
            z[j] = z[nf + k];
        }
    }
    Ok(z)
}

/// Solve the trim of `loops` at time `t0`; `base` holds the positions (and any state no loop
/// or trim determines), `fixed` the commands of inputs no loop drives.
pub fn closed_loop_trim<M, const NX: usize, const NU: usize>(
    model: &M,
    loops: &[Loop],
    fixed: &SVector<f64, NU>,
    base: &SVector<f64, NX>,
    t0: f64,
) -> Result<Trim<NX, NU>, InverseError>
where
    M: GenericModel<NX, NU>,
{
    let dm = model.lift::<Dual64>();
    let problem = TrimProblem::new(model, loops, fixed, base, t0);
    let nf = problem.free.len();
    let free = problem.free.clone();
    let refs = problem.refs.clone();
    let unpack = |z: &[Dual64]| problem.unpack(z);
    let residual = |z: &[Dual64], phase: &Phase| problem.residual(&dm, z, phase);

    let z = initial_guess(model, loops, fixed, base, &free, &refs)?;

    // States move at most this far per Newton step, so the solver slides to the trim nearest the
    // initial guess (and not, say, to the vehicle upside down at theta = pi); actuators and
    // their own states move freely.
    let actuator_states: Vec<usize> = loops
        .iter()
        .filter_map(|l| model.actuator_state(l.actuator).map(|(i, _)| i))
        .collect();
    let max_move: Vec<f64> = (0..nf + loops.len())
        .map(|j| {
            if j < nf && !actuator_states.contains(&free[j]) {
                STATE_STEP
            } else {
                f64::INFINITY
            }
        })
        .collect();
    let z_open = solve(|zz| residual(zz, &Phase::Open), z, &max_move)?;
    let (xo, uo) = unpack(&z_open.iter().map(|&v| Dual64::from(v)).collect::<Vec<_>>());
    let open_x = xo.map(|d| d.re);
    let open_u = uo.map(|d| d.re);

    let (a, b) = linearise(model, &open_x, &open_u).map_err(InverseError::TrimModel)?;
    let mut eff = Vec::new();
    let mut signs = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let e = effectiveness(&a, &b, l.output, l.actuator);
        if e.0 == 0.0 && l.sign.is_none() {
            return Err(InverseError::Setup(format!(
                "loop {}: the actuator has no effect on the output at the trim of the initial references",
                k + 1
            )));
        }
        signs.push(l.sign.unwrap_or(e.0.signum()));
        eff.push(e);
    }

    let z_closed = solve(|zz| residual(zz, &Phase::Closed(&signs)), z_open, &max_move)?;
    let (xc, uc) = unpack(
        &z_closed
            .iter()
            .map(|&v| Dual64::from(v))
            .collect::<Vec<_>>(),
    );
    let x = xc.map(|d| d.re);
    let u = uc.map(|d| d.re);
    let mut xi = SVector::<f64, NU>::zeros();
    for (k, l) in loops.iter().enumerate() {
        let (value, m) = match model.actuator_state(l.actuator) {
            Some((i, lim)) => (x[i], lim),
            None => (u[l.actuator], model.actuators().max[l.actuator]),
        };
        if value.abs() > m {
            return Err(InverseError::Trim(format!(
                "loop {} needs actuator value {} at the start, beyond its limit {}",
                k + 1,
                value,
                m
            )));
        }
        if l.integral_gain > 0.0 {
            xi[k] = u[l.actuator] / (signs[k] * l.integral_gain);
        }
    }
    Ok(Trim {
        open_x,
        open_u,
        x,
        u,
        effectiveness: eff,
        signs,
        xi,
    })
}

/// Damped Gauss-Newton with SVD least-squares steps (handles the redundant and the
/// unobservable equations a trim has, e.g. heading when no loop holds it).
fn solve(
    res: impl Fn(&[Dual64]) -> Result<Vec<Dual64>, crate::error::ModelError>,
    mut z: Vec<f64>,
    max_move: &[f64],
) -> Result<Vec<f64>, InverseError> {
    let norm_at = |z: &[f64]| -> f64 {
        let zd: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
        match res(&zd) {
            Ok(r) => r.iter().map(|d| d.re * d.re).sum::<f64>().sqrt(),
            Err(_) => f64::INFINITY,
        }
    };
    let mut norm = f64::INFINITY;
    for _ in 0..200 {
        let (r, j) = jacobian(&res, &z).map_err(InverseError::TrimModel)?;
        norm = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !norm.is_finite() {
            break;
        }
        if norm < 1e-13 {
            return Ok(z);
        }
        // A solve with non-finite or extreme entries may not converge: bounded sweeps, and a
        // Jacobian that is not finite ends the solve (found by fuzzing decoded FMU states).
        if j.iter().any(|v| !v.is_finite()) {
            break;
        }
        let smax = largest_singular_value(&j);
        let rhs = -DVector::from_vec(r);
        let Some(step) = lstsq(&j, &rhs, 1e-12 * smax.max(1e-300)) else {
            break;
        };
        // Trust region: shrink the step so no unknown moves more than its allowance.
        let mut alpha: f64 = 1.0;
        for (s, m) in step.iter().zip(max_move) {
            if s.abs() * alpha > *m {
                alpha = m / s.abs();
            }
        }
        let mut accepted = false;
        while alpha > 1e-6 {
            let trial: Vec<f64> = z
                .iter()
                .zip(step.iter())
                .map(|(a, s)| a + alpha * s)
                .collect();
            if norm_at(&trial) < norm {
                z = trial;
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if norm < 1e-8 {
        Ok(z)
    } else {
        Err(InverseError::Trim(format!(
            "the solver stopped with residual {norm:e} (the references may be unreachable at the start)"
        )))
    }
}
