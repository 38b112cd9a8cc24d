//! The classical integration-based inverse simulation (Hess, Gao and Wang; Thomson and Bradley),
//! for comparison with the feedback method: over each output interval the looped actuators are
//! held constant and found by Newton iteration so that the forward model's outputs meet their
//! requirements at the end of the interval. The Jacobian comes from dual numbers through the same
//! RK4 steps. Actuator limits are imposed by projecting each Newton update onto them; where an
//! actuator must sit at its limit the requirement cannot be met and Newton does not converge:
//! those intervals are counted, not hidden.

use super::trim::Trim;
use super::{InverseRun, Inverter};
use crate::error::{InverseError, SimError};
use crate::model::{GenericModel, Limit, Model};
use crate::scalar::Scalar;
use crate::simulation::Sample;
use crate::simulation::rk4::rk4_step;
use nalgebra::{DMatrix, DVector, SVector};
use num_dual::Dual64;

/// A Newton inverse run and how its iterations went.
#[derive(Clone, Debug)]
pub struct NewtonRun<const NX: usize, const NU: usize> {
    pub run: InverseRun<NX, NU>,
    /// Newton iterations per output interval.
    pub iterations: Vec<u32>,
    /// Intervals whose requirement could not be met (time, largest remaining error).
    pub failures: Vec<(f64, f64)>,
}

/// Most Newton iterations per interval, and the convergence threshold on the outputs.
const MAX_ITER: u32 = 30;
const TOL: f64 = 1e-10;

/// Integrate the model over one interval from `x` with input `u` held, in substeps of `h`.
fn hold<T: Scalar, M: Model<T, NX, NU>, const NX: usize, const NU: usize>(
    m: &M,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
    t: f64,
    steps: &[f64],
) -> Result<SVector<T, NX>, crate::error::ModelError> {
    let mut xs = *x;
    let mut tt = t;
    for &h in steps {
        xs = rk4_step(|_, z| m.derivative(z, u), tt, &xs, h)?;
        tt += h;
    }
    Ok(xs)
}

/// Newton's iteration on the inputs held over one interval (`steps` from `t`): the loops'
/// actuators in `w` moved, within their limits, until each loop's output at the interval's
/// end meets its reference `refs`. Returns the iterations and the residual left.
#[allow(clippy::too_many_arguments)]
fn held_inputs<M, const NX: usize, const NU: usize>(
    model: &M,
    dm: &M::In<Dual64>,
    loops: &[super::loops::Loop],
    act: &crate::model::actuators::Actuators<NU>,
    x: &SVector<f64, NX>,
    w: &mut SVector<f64, NU>,
    t: f64,
    steps: &[f64],
    refs: &[f64],
) -> Result<(u32, f64), InverseError>
where
    M: GenericModel<NX, NU>,
{
    let nl = loops.len();
    let mut iters = 0;
    let mut resid;
    loop {
        let xe =
            hold(model, x, w, t, steps).map_err(|source| SimError::Model { time: t, source })?;
        let f: Vec<f64> = loops
            .iter()
            .enumerate()
            .map(|(i, l)| xe[l.output] - refs[i])
            .collect();
        resid = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scale = refs.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        if resid <= TOL * scale || iters >= MAX_ITER {
            break;
        }
        let mut jac = DMatrix::<f64>::zeros(nl, nl);
        for (j, lj) in loops.iter().enumerate() {
            let ud = SVector::<Dual64, NU>::from_fn(|i, _| {
                Dual64::new(w[i], if i == lj.actuator { 1.0 } else { 0.0 })
            });
            let xd = hold(dm, &x.map(Dual64::from), &ud, t, steps)
                .map_err(|source| SimError::Model { time: t, source })?;
            for (i, li) in loops.iter().enumerate() {
                jac[(i, j)] = xd[li.output].eps;
            }
        }
        let rhs = -DVector::from_vec(f);
        let svd = jac.svd(true, true);
        let smax = svd.singular_values.max();
        let Ok(d) = svd.solve(&rhs, 1e-12 * smax.max(1e-300)) else {
            break;
        };
        let before = *w;
        for (j, l) in loops.iter().enumerate() {
            let a = l.actuator;
            let m = act.max[a];
            w[a] = (w[a] + d[j]).clamp(-m, m);
        }
        iters += 1;
        if (*w - before).amax() == 0.0 {
            break; // pinned at the limits: nothing more to gain
        }
    }
    Ok((iters, resid))
}

/// The at-limit stretches and times of the row at `t` (held to `t_end`): a stretch opens where
/// an actuator reaches its limit and closes where it leaves it.
fn track_limits<const NX: usize, const NU: usize>(
    run: &mut InverseRun<NX, NU>,
    limit_since: &mut [Option<f64>; NU],
    limits: &[Limit; NU],
    t: f64,
    t_end: f64,
) {
    for i in 0..NU {
        let at = limits[i] == Limit::Amplitude;
        match (at, limit_since[i]) {
            (true, None) => limit_since[i] = Some(t),
            (false, Some(s)) => {
                run.at_limit[i].push((s, t));
                limit_since[i] = None;
            }
            _ => {}
        }
        if at {
            run.time_at_limit[i] += t_end - t;
        }
    }
}

impl<const NX: usize, const NU: usize> NewtonRun<NX, NU> {
    /// A run with nothing recorded yet, from `trim` and the initial state `x0`.
    fn starting(trim: Trim<NX, NU>, x0: SVector<f64, NX>) -> Self {
        NewtonRun {
            run: InverseRun {
                trim,
                x0,
                samples: Vec::new(),
                references: Vec::new(),
                errors: Vec::new(),
                step_times: Vec::new(),
                step_inputs: Vec::new(),
                at_limit: vec![Vec::new(); NU],
                time_at_limit: [0.0; NU],
                swings: Vec::new(),
            },
            iterations: Vec::new(),
            failures: Vec::new(),
        }
    }
}

/// Run the Newton inverse of `inv`'s loops (their outputs, actuators and references; gains are
/// not used) from the trim.
pub fn newton_inverse<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    trim: Trim<NX, NU>,
) -> Result<NewtonRun<NX, NU>, InverseError>
where
    M: GenericModel<NX, NU>,
{
    inv.validate()?;
    let st = inv.settings;
    let (per, nsteps) = st.grid()?;
    let model = &inv.model;
    let dm = model.lift::<Dual64>();
    let act = *model.actuators();
    let loops = &inv.loops;
    let mut x = trim.x;
    for &(i, v) in &inv.initial {
        x[i] = v;
    }
    let x0 = x;
    let mut w = trim.u;
    let ny = model.output_names().len();
    let mut out = NewtonRun::starting(trim, x0);
    let mut prev_w: Option<SVector<f64, NU>> = None;
    let mut limit_since: [Option<f64>; NU] = [None; NU];
    let mut k = 0;
    loop {
        let t = st.time(k);
        let end = (k + per).min(nsteps);
        let steps: Vec<f64> = (k..end).map(|j| st.time(j + 1) - st.time(j)).collect();
        let t_end = st.time(end);
        // Newton on the held inputs of this interval.
        let mut iters = 0;
        if !steps.is_empty() {
            let refs: Vec<f64> = loops.iter().map(|l| l.reference.value(t_end)).collect();
            let resid;
            (iters, resid) = held_inputs(model, &dm, loops, &act, &x, &mut w, t, &steps, &refs)?;
            let scale = refs.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            if resid > 1e-6 * scale {
                out.failures.push((t_end, resid));
            }
        }
        // Record the row at t (the input held from t) and the internal steps.
        let limits: [Limit; NU] = std::array::from_fn(|i| {
            if act.max[i].is_finite() && w[i].abs() >= act.max[i] {
                Limit::Amplitude
            } else {
                Limit::Free
            }
        });
        let dudt = prev_w.map_or(SVector::zeros(), |p| (w - p) / st.step);
        let mut y = vec![0.0; ny];
        model
            .outputs(&x, &w, &dudt, &mut y)
            .map_err(|source| SimError::Model { time: t, source })?;
        out.run
            .references
            .push(loops.iter().map(|l| l.reference.value(t)).collect());
        out.run.errors.push(
            loops
                .iter()
                .map(|l| l.reference.value(t) - x[l.output])
                .collect(),
        );
        out.run.samples.push(Sample {
            t,
            x,
            u: w,
            limits,
            y,
        });
        out.iterations.push(iters);
        track_limits(&mut out.run, &mut limit_since, &limits, t, t_end);
        if steps.is_empty() {
            break;
        }
        let mut tt = t;
        for &h in &steps {
            out.run.step_times.push(tt);
            out.run.step_inputs.push(w);
            x = rk4_step(|_, z| model.derivative(z, &w), tt, &x, h)
                .map_err(|source| SimError::Model { time: tt, source })?;
            tt += h;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite() || v.abs() > 1e9) {
            return Err(InverseError::Diverged {
                time: t_end,
                symptom: crate::error::Symptom::NewtonRanAway {
                    state: model.state_names()[i].to_string(),
                },
                loop_index: None,
                loop_name: "the Newton iteration".into(),
                gain: 0.0,
                step: st.step,
            });
        }
        prev_w = Some(w);
        k = end;
    }
    out.run.step_times.push(st.stop);
    out.run.step_inputs.push(w);
    // The same swing watch as the feedback run's, over the held inputs.
    let mut watches = inv.swing_watches(&out.run.trim);
    for (t, u) in out.run.step_times.iter().zip(&out.run.step_inputs) {
        for w in watches.iter_mut() {
            out.run.swings.extend(w.1.observe(*t, u[w.0]));
        }
    }
    for (i, since) in limit_since.iter().enumerate() {
        if let Some(s) = since {
            out.run.at_limit[i].push((*s, st.stop));
        }
    }
    Ok(out)
}
