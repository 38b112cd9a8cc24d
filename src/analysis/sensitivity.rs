//! Sensitivity models: the derivative of an inverse solution (actuator and state histories)
//! with respect to a model parameter, without perturbing it: the closed loops are integrated
//! once more in dual numbers whose dual part follows the parameter (forward sensitivity
//! equations through the very same RK4 step, loop law and actuator shaping), from the trim's own
//! sensitivity (implicit function theorem).

use crate::error::InverseError;
use crate::inverse::loops::{closed_loop_rhs, commands, output_rates, reference_values};
use crate::inverse::trim::trim_sensitivity;
use crate::inverse::{Inverter, Trim};
use crate::model::{AuvConfig, AuvModel, GenericModel, Model};
use crate::simulation::rk4::{Augmented, rk4};
use nalgebra::SVector;
use num_dual::Dual64;

/// d(history)/d(parameter) at the output rows of the run.
#[derive(Clone, Debug)]
pub struct Sensitivity<const NX: usize = 12, const NU: usize = 6> {
    pub parameter: String,
    pub times: Vec<f64>,
    /// d(applied input)/dp per row.
    pub d_inputs: Vec<SVector<f64, NU>>,
    /// d(state)/dp per row.
    pub d_states: Vec<SVector<f64, NX>>,
    /// The real parts (the plain inverse solution), for checks.
    pub inputs: Vec<SVector<f64, NU>>,
}

/// The closed loops integrated in dual numbers whose dual part follows one parameter: the
/// forward sensitivity equations, stepped alongside an inverse run (CLI or FMU). `M`: the
/// vehicle's model in dual numbers, the parameter seeded.
#[derive(Clone, Debug)]
pub struct DualRun<M = AuvModel<Dual64>, const NX: usize = 12, const NU: usize = 6> {
    pub parameter: String,
    model: M,
    pub z: Augmented<Dual64, NX, NU>,
    prev: Option<SVector<Dual64, NU>>,
}

impl DualRun {
    /// NPS AUV II's run for model parameter `parameter` of `cfg`, from the trim's sensitivity.
    pub fn new(
        cfg: &AuvConfig,
        inv: &Inverter<AuvModel<f64>, 12, 6>,
        trim: &Trim<12, 6>,
        parameter: &str,
    ) -> Result<Self, InverseError> {
        crate::model::params::info_in(crate::model::params::COEFF_INFO, parameter)
            .map_err(|e| InverseError::Setup(format!("a sensitivity: {e}")))?;
        let model = cfg
            .build_with(|n, v| Dual64::new(v, if n == parameter { 1.0 } else { 0.0 }))
            .map_err(|e| InverseError::Setup(e.to_string()))?;
        DualRun::start(model, inv, trim, parameter)
    }
}

impl<M: Model<Dual64, NX, NU>, const NX: usize, const NU: usize> DualRun<M, NX, NU> {
    /// Start at the trim's sensitivity (explicit initial states have none); `model` is the
    /// inverter's model with `parameter`'s dual part seeded.
    pub fn start<V: GenericModel<NX, NU>>(
        model: M,
        inv: &Inverter<V, NX, NU>,
        trim: &Trim<NX, NU>,
        parameter: &str,
    ) -> Result<Self, InverseError> {
        let (dx0, dxi0) = trim_sensitivity(
            &inv.model,
            &model,
            &inv.loops,
            &inv.fixed,
            &inv.base,
            inv.settings.start,
            trim,
        )?;
        let mut x0 = SVector::<Dual64, NX>::from_fn(|i, _| Dual64::new(trim.x[i], dx0[i]));
        for &(i, v) in &inv.initial {
            x0[i] = Dual64::from(v);
        }
        Ok(DualRun {
            parameter: parameter.to_string(),
            model,
            z: Augmented {
                x: x0,
                xi: SVector::<Dual64, NU>::from_fn(|i, _| Dual64::new(trim.xi[i], dxi0[i])),
            },
            prev: None,
        })
    }

    /// The last applied input as (re, eps) pairs, and whether there is one (for FMU states).
    pub fn prev_parts(&self) -> (Vec<f64>, bool) {
        match self.prev {
            Some(p) => (p.iter().flat_map(|v| [v.re, v.eps]).collect(), true),
            None => (vec![0.0; 2 * NU], false),
        }
    }

    /// Restore the dual state from (re, eps) pairs: `NX` states then `NU` integrators, and the
    /// last applied input.
    pub fn restore(&mut self, z: &[f64], prev: Option<&[f64]>) {
        for i in 0..NX {
            self.z.x[i] = Dual64::new(z[2 * i], z[2 * i + 1]);
        }
        for i in 0..NU {
            self.z.xi[i] = Dual64::new(z[2 * NX + 2 * i], z[2 * NX + 2 * i + 1]);
        }
        self.prev = prev.map(|p| SVector::from_fn(|i, _| Dual64::new(p[2 * i], p[2 * i + 1])));
    }

    /// The input applied on the step of length `h` that starts at `t`.
    pub fn applied<V>(
        &self,
        inv: &Inverter<V, NX, NU>,
        signs: &[f64],
        t: f64,
        h: f64,
    ) -> SVector<Dual64, NU> {
        let refs = reference_values(&inv.loops, t);
        let ydot =
            output_rates(&self.model, &inv.loops, &self.z.x).unwrap_or_else(|_| SVector::zeros());
        let (cmd, _) = commands(
            &inv.loops, signs, &inv.fixed, &refs, &self.z.x, &self.z.xi, &ydot,
        );
        self.model.actuators().shape(&cmd, self.prev.as_ref(), h).0
    }

    /// One internal step.
    pub fn advance<V>(
        &mut self,
        inv: &Inverter<V, NX, NU>,
        signs: &[f64],
        t: f64,
        h: f64,
    ) -> Result<(), InverseError> {
        let u = self.applied(inv, signs, t, h);
        let start = self.prev;
        let (loops, fixed, mp) = (&inv.loops, &inv.fixed, &self.model);
        let act = *mp.actuators();
        self.z = rk4::<Dual64, _, crate::error::ModelError>(
            |ts, zs: &Augmented<Dual64, NX, NU>| {
                let refs = reference_values(loops, ts);
                closed_loop_rhs(mp, &act, loops, signs, fixed, start.as_ref(), h, &refs, zs)
                    .map(|r| r.0)
            },
            t,
            &self.z,
            h,
        )
        .map_err(|e| InverseError::Setup(format!("sensitivity run failed at t = {t}: {e}")))?;
        self.prev = Some(u);
        Ok(())
    }
}

/// The sensitivity of `inv`'s inverse solution to one model parameter: `model` is `inv`'s model
/// in dual numbers with `parameter`'s dual part seeded (a case builds both:
/// [`crate::case::sensitivity`]).
pub fn sensitivity_run<V, M, const NX: usize, const NU: usize>(
    inv: &Inverter<V, NX, NU>,
    model: M,
    parameter: &str,
) -> Result<Sensitivity<NX, NU>, InverseError>
where
    V: GenericModel<NX, NU>,
    M: Model<Dual64, NX, NU>,
{
    let trim = inv.trim()?;
    let mut d = DualRun::start(model, inv, &trim, parameter)?;
    let st = inv.settings;
    let (per, nsteps) = st.grid()?;
    let mut out = Sensitivity {
        parameter: parameter.to_string(),
        times: Vec::new(),
        d_inputs: Vec::new(),
        d_states: Vec::new(),
        inputs: Vec::new(),
    };
    for k in 0..=nsteps {
        let t = st.time(k);
        let h = st.time(k + 1) - t;
        let h_rate = if k == nsteps { st.step } else { h };
        if k % per == 0 || k == nsteps {
            let u = d.applied(inv, &trim.signs, t, h_rate);
            out.times.push(t);
            out.d_inputs.push(u.map(|v| v.eps));
            out.inputs.push(u.map(|v| v.re));
            out.d_states.push(d.z.x.map(|v| v.eps));
        }
        if k == nsteps {
            break;
        }
        d.advance(inv, &trim.signs, t, h)?;
    }
    Ok(out)
}
