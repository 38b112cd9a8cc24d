//! Sensitivity models: the derivative of an inverse solution (actuator and state histories)
//! with respect to a model parameter, without perturbing it: the closed loops are integrated
//! once more in dual numbers whose dual part follows the parameter (forward sensitivity
//! equations through the very same RK4 step, loop law and actuator shaping), from the trim's own
//! sensitivity (implicit function theorem).

use crate::case::Case;
use crate::error::InverseError;
use crate::inverse::loops::commands;
use crate::inverse::trim::trim_sensitivity;
use crate::model::params::COEFF_INFO;
use crate::model::{Limit, Model};
use crate::simulation::rk4::{Augmented, rk4};
use nalgebra::SVector;
use num_dual::Dual64;

/// d(history)/d(parameter) at the output rows of the run.
#[derive(Clone, Debug)]
pub struct Sensitivity {
    pub parameter: String,
    pub times: Vec<f64>,
    /// d(applied input)/dp per row.
    pub d_inputs: Vec<SVector<f64, 6>>,
    /// d(state)/dp per row.
    pub d_states: Vec<SVector<f64, 12>>,
    /// The real parts (the plain inverse solution), for checks.
    pub inputs: Vec<SVector<f64, 6>>,
}

/// The sensitivity of `case`'s inverse solution to model parameter `parameter`.
pub fn sensitivity(case: &Case, parameter: &str) -> Result<Sensitivity, InverseError> {
    if !COEFF_INFO.iter().any(|p| p.name == parameter) {
        return Err(InverseError::Setup(format!(
            "unknown parameter '{parameter}' for a sensitivity; valid: {}",
            COEFF_INFO
                .iter()
                .map(|p| p.name)
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let inv = case
        .inverter()
        .map_err(|e| InverseError::Setup(e.to_string()))?;
    let trim = inv.trim()?;
    let mp = case
        .config
        .build_with(|n, v| Dual64::new(v, if n == parameter { 1.0 } else { 0.0 }))
        .map_err(|e| InverseError::Setup(e.to_string()))?;
    let st = inv.settings;
    let (dx0, dxi0) = trim_sensitivity(
        &inv.model, &mp, &inv.loops, &inv.fixed, &inv.base, st.start, &trim,
    )?;
    let mut x0 = SVector::<Dual64, 12>::from_fn(|i, _| Dual64::new(trim.x[i], dx0[i]));
    for &(i, v) in &inv.initial {
        x0[i] = Dual64::from(v); // set explicitly: independent of the parameter
    }
    let mut z = Augmented {
        x: x0,
        xi: SVector::<Dual64, 6>::from_fn(|i, _| Dual64::new(trim.xi[i], dxi0[i])),
    };
    let (per, nsteps) = st.grid()?;
    let act = mp.actuators;
    let loops = &inv.loops;
    let signs = &trim.signs;
    let fixed = &inv.fixed;
    let mut out = Sensitivity {
        parameter: parameter.to_string(),
        times: Vec::new(),
        d_inputs: Vec::new(),
        d_states: Vec::new(),
        inputs: Vec::new(),
    };
    let mut prev: Option<SVector<Dual64, 6>> = None;
    for k in 0..=nsteps {
        let t = st.time(k);
        let h = st.time(k + 1) - t;
        let h_rate = if k == nsteps { st.step } else { h };
        let (cmd, _) = commands(loops, signs, fixed, t, &z.x, &z.xi);
        let (u, _) = act.shape(&cmd, prev.as_ref(), h_rate);
        if k % per == 0 || k == nsteps {
            out.times.push(t);
            out.d_inputs.push(u.map(|d| d.eps));
            out.inputs.push(u.map(|d| d.re));
            out.d_states.push(z.x.map(|d| d.eps));
        }
        if k == nsteps {
            break;
        }
        let start = prev;
        z = rk4::<Dual64, _, crate::error::ModelError>(
            |ts, zs: &Augmented<Dual64, 12, 6>| {
                let (c, e) = commands(loops, signs, fixed, ts, &zs.x, &zs.xi);
                let (us, lim) = act.shape(&c, start.as_ref(), h);
                let dx = mp.derivative(&zs.x, &us)?;
                let mut dxi = SVector::<Dual64, 6>::zeros();
                for (j, l) in loops.iter().enumerate() {
                    if l.integral_gain > 0.0 {
                        let pushes = (e[j].re * signs[j]).signum() == us[l.actuator].re.signum();
                        if !(lim[l.actuator] == Limit::Amplitude && pushes) {
                            dxi[j] = e[j];
                        }
                    }
                }
                Ok(Augmented { x: dx, xi: dxi })
            },
            t,
            &z,
            h,
        )
        .map_err(|e| InverseError::Setup(format!("sensitivity run failed at t = {t}: {e}")))?;
        prev = Some(u);
    }
    Ok(out)
}
