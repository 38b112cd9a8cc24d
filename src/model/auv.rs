//! The NPS AUV II: forces and moments (docs/model.md section 5), accelerations through the mass matrix
//! (section 7) and kinematics (section 8). Terms are named after their coefficients so the code
//! can be read line by line against docs/model.md.

use super::Model;
use super::actuators::Actuators;
use super::crossflow::crossflow_at;
use super::current::{body_current, still};
use super::derived::Derived;
use super::kernel::Kernel;
use super::kinematics::{Trig, euler_rates};
use super::mass::{invert, mass_matrix, mss_inverse};
use super::options::{MassMatrixKind, Propulsion};
use super::params::Coeffs;
use super::propulsion::{Propeller, propeller, propeller_with, shaft_torque};
use super::vectors::check_finite;
use crate::error::{ModelError, ParamError};
use crate::scalar::Scalar;
use nalgebra::{Matrix6, SVector, Vector6};
use std::any::Any;

pub use super::vectors::{
    INPUT_NAMES, INPUT_UNITS, Input, N_INPUTS, N_STATES, OUTPUT_NAMES, OUTPUT_UNITS, STATE_NAMES,
    STATE_UNITS, State,
};

/// The vehicle model with its parameters in scalar type `T` and its mass matrix factored once.
#[derive(Clone, Debug)]
pub struct AuvModel<T: Scalar> {
    pub coeffs: Coeffs<T>,
    pub propulsion: Propulsion,
    pub mass_matrix: MassMatrixKind,
    pub actuators: Actuators<N_INPUTS>,
    minv: Matrix6<T>,
    k: Derived<T>,
    /// The same model folded for fast f64 evaluation (the real parts of the parameters).
    kernel: Kernel,
}

impl<T: Scalar> AuvModel<T> {
    /// Build from already-validated parameters; factors the mass matrix.
    pub fn new(
        coeffs: Coeffs<T>,
        propulsion: Propulsion,
        mass_kind: MassMatrixKind,
        actuators: Actuators<N_INPUTS>,
    ) -> Result<Self, ParamError> {
        let minv = match mass_kind {
            MassMatrixKind::Exact => invert(&mass_matrix(&coeffs))?,
            MassMatrixKind::Mss => mss_inverse().map(T::cst),
        };
        Ok(AuvModel {
            kernel: Kernel::new(
                &coeffs.map(|_, v| v.val()),
                propulsion,
                &minv.map(|v| v.val()),
            ),
            k: Derived::new(&coeffs),
            coeffs,
            propulsion,
            mass_matrix: mass_kind,
            actuators,
            minv,
        })
    }

    /// The state derivative evaluated term by term as docs/model.md writes it, in `T`: the reference
    /// the f64 kernel is checked against, and the code for dual numbers.
    pub fn reference_derivative(
        &self,
        x: &State<T>,
        inp: &Input<T>,
    ) -> Result<State<T>, ModelError> {
        check_finite(x, &STATE_NAMES)?;
        check_finite(inp, &INPUT_NAMES)?;
        let tr = Trig::of(x[9], x[10], x[11]);
        let f = self.forces_with(x, inp, &tr)?;
        let acc = self.minv * f;
        let nu = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let kin = euler_rates(nu, &tr, x[10].val())?;
        let mut dx = State::<T>::zeros();
        for i in 0..6 {
            dx[i] = acc[i];
            dx[i + 6] = kin[i];
        }
        Ok(dx)
    }

    /// The derivative in still water (the current's speed exactly 0): in f64 the folded
    /// kernel (same equations, arranged for speed; kernel.rs), else term by term.
    fn still_water_derivative(&self, x: &State<T>, inp: &Input<T>) -> Result<State<T>, ModelError> {
        if let (Some(x64), Some(u64)) = (
            (x as &dyn Any).downcast_ref::<State<f64>>(),
            (inp as &dyn Any).downcast_ref::<Input<f64>>(),
        ) {
            let dx = self.kernel.derivative(x64, u64)?;
            if let Some(dx) = (&dx as &dyn Any).downcast_ref::<State<T>>() {
                return Ok(*dx);
            }
        }
        self.reference_derivative(x, inp)
    }

    /// The f64 kernel (tests compare its vector paths).
    #[cfg(test)]
    pub(crate) fn kernel_for_tests(&self) -> &Kernel {
        &self.kernel
    }

    /// The inverse mass matrix the accelerations use.
    pub fn mass_inverse(&self) -> &Matrix6<T> {
        &self.minv
    }

    /// The propeller at surge speed `u` and shaft speed `n`.
    pub fn propeller(&self, u: T, n: T) -> Result<Propeller<T>, ModelError> {
        propeller_with(&self.coeffs, &self.k.prop, self.propulsion, u, n)
    }

    /// Generalized forces and moments [X Y Z K M N] for state `x` and applied input `inp`.
    pub fn forces(&self, x: &State<T>, inp: &Input<T>) -> Result<Vector6<T>, ModelError> {
        self.forces_with(x, inp, &Trig::of(x[9], x[10], x[11]))
    }

    fn forces_with(
        &self,
        x: &State<T>,
        inp: &Input<T>,
        tr: &Trig<T>,
    ) -> Result<Vector6<T>, ModelError> {
        let c = &self.coeffs;
        let (u, v, w, p, q, r) = (x[0], x[1], x[2], x[3], x[4], x[5]);
        let (dr, ds, dbp, dbs, n, b) = (inp[0], inp[1], inp[2], inp[3], inp[4], inp[5]);

        let Derived {
            half_rho,
            r2,
            r3,
            r4,
            r5,
            mp,
            mp_xg,
            mp_yg,
            mp_zg,
            ..
        } = self.k;
        let u2 = u * u;
        let (sphi, cphi, sth, cth) = (tr.sphi, tr.cphi, tr.sth, tr.cth);
        let wmb = c.W - b;

        let prop = self.propeller(u, n)?;
        let eps = prop.eps;

        // Control forces (section 6).
        let tau1 = r3
            * (c.Xrdr * u * r * dr + (c.Xqds * ds + c.Xqdb2 * dbp + c.Xqdb2 * dbs) * u * q)
            + r2 * (c.Xvdr * u * v * dr
                + (c.Xwds * ds + c.Xwdb2 * dbs + c.Xwdb2 * dbp) * u * w
                + (c.Xdsds * ds * ds + c.Xdrdr * dr * dr) * u2)
            + r3 * c.Xqdsn * u * q * ds * eps
            + r2 * (c.Xwdsn * u * w * ds + c.Xdsdsn * u2 * ds * ds) * eps
            + prop.surge_force;
        let tau2 = r2 * c.Ydr * u2 * dr;
        let tau3 = r2 * u2 * (c.Zds * ds + c.Zdb2 * dbs + c.Zdb2 * dbp)
            + r3 * c.Zqn * u * q * eps
            + r2 * (c.Zwn * u * w + c.Zdsn * u2 * ds) * eps;
        let tau4 = r4 * c.Kpn * u * p * eps
            + r3 * u * u2 * c.Kprop // u^3 as MSS writes it
            + r3 * u2 * (c.Kdb2 * dbp + c.Kdb2 * dbs);
        let tau5 = r4 * c.Mqn * u * q * eps
            + r3 * (c.Mwn * w * u + c.Mdsn * u2 * ds) * eps
            + r3 * u2 * (c.Mds * ds + c.Mdb2 * dbp + c.Mdb2 * dbs);
        let tau6 = r3 * u2 * c.Nprop + r3 * u2 * c.Ndr * dr;

        let [cy, cz, cm, cn] = crossflow_at(&self.k.stations, v, w, q, r);

        let fx = r3 * ((mp + c.Xvr) * v * r + (c.Xwq - mp) * w * q + c.Xvp * v * p)
            + r4 * ((mp_xg + c.Xqq) * q * q + (mp_xg + c.Xrr) * r * r - mp_yg * p * q
                + (c.Xpr - mp_zg) * p * r
                + c.Xpp * p * p)
            + r2 * (c.Xvv * v * v + c.Xww * w * w)
            - wmb * sth
            + tau1;
        let fy = r2 * (c.Yv * u * v + c.Yvw * v * w)
            + r3 * (c.Yp * u * p + c.Yr * u * r + c.Yvq * v * q + c.Ywp * w * p + c.Ywr * w * r)
            + r4 * (c.Ypq * p * q + c.Yqr * q * r)
            + wmb * cth * sphi
            - c.m * (u * r - w * p + c.xG * p * q - c.yG * (p * p + r * r) + c.zG * q * r)
            + tau2
            - half_rho * cy;
        let fz = r2 * (c.Zw * w * u + c.Zvv * v * v)
            + r3 * (c.Zq * u * q + c.Zvp * v * p + c.Zvr * v * r)
            + r4 * (c.Zpp * p * p + c.Zpr * p * r + c.Zrr * r * r)
            + wmb * cth * cphi
            - c.m * (v * p - u * q + c.xG * p * r + c.yG * q * r - c.zG * (p * p + q * q))
            + tau3
            + half_rho * cz; // + as MSS classic (see crossflow.rs)
        let fk = r3 * (c.Kv * u * v + c.Kvw * v * w)
            + r4 * (c.Kp * u * p + c.Kr * u * r + c.Kvq * v * q + c.Kwp * w * p + c.Kwr * w * r)
            + r5 * (c.Kpq * p * q + c.Kqr * q * r)
            + (c.Iy - c.Iz) * q * r
            - c.Ixy * p * r
            - (r * r - q * q) * c.Iyz
            + c.Ixz * p * q
            - c.m * (c.yG * (v * p - u * q) - c.zG * (u * r - w * p))
            + (c.yG * c.W - c.yB * b) * cphi * cth
            - (c.zG * c.W - c.zB * b) * cth * sphi
            + tau4;
        let fm = r3 * (c.Muw * u * w + c.Mvv * v * v)
            + r4 * (c.Muq * u * q + c.Mvp * v * p + c.Mvr * v * r)
            + r5 * (c.Mpp * p * p + c.Mpr * p * r + c.Mrr * r * r)
            - (c.xG * c.W - c.xB * b) * cphi * cth
            - (c.zG * c.W - c.zB * b) * sth
            + (c.Iz - c.Ix) * p * r
            + c.Ixy * q * r
            - c.Iyz * p * q
            - (p * p - r * r) * c.Ixz
            + c.m * (c.xG * (v * p - u * q) - c.zG * (w * q - v * r))
            + tau5
            - half_rho * cm;
        let fn_ = r3 * (c.Nv * u * v + c.Nvw * v * w)
            + r4 * (c.Np * u * p + c.Nr * u * r + c.Nvq * v * q + c.Nwp * w * p + c.Nwr * w * r)
            + r5 * (c.Npq * p * q + c.Nqr * q * r)
            + (c.xG * c.W - c.xB * b) * sphi * cth
            + (c.yG * c.W - c.yB * b) * sth
            + (c.Ix - c.Iy) * p * q
            + (p * p - q * q) * c.Ixy
            + c.Iyz * p * r
            - c.Ixz * q * r
            - c.m * (c.xG * (u * r - w * p) - c.yG * (w * q - v * r))
            + tau6
            - half_rho * cn;
        Ok(Vector6::new(fx, fy, fz, fk, fm, fn_))
    }
}

/// How close to +-90 deg the pitch angle may come \[deg\]: there the Euler-angle rates divide by
/// cos(theta), and a manoeuvre that needs more pitch cannot be flown in this state space.
pub const PITCH_MARGIN_DEG: f64 = 1.0;

/// Whether pitch angle `theta` \[rad\] is far enough from +-90 deg for the Euler-angle
/// kinematics (both vehicles use them); else the error that says why the manoeuvre cannot be
/// flown.
pub fn check_pitch(theta: f64) -> Result<(), String> {
    // (Within 89 deg of level, without the cosine.)
    if theta.abs() >= (90.0 - PITCH_MARGIN_DEG).to_radians()
        && theta.cos().abs() < PITCH_MARGIN_DEG.to_radians().sin()
    {
        return Err(format!(
            "pitch angle theta = {:.2} deg is within {PITCH_MARGIN_DEG} deg of +-90 deg, where the \
             Euler-angle kinematics are singular (docs/model.md section 8): this manoeuvre cannot be \
             flown by this model",
            theta.to_degrees()
        ));
    }
    Ok(())
}

impl<T: Scalar> Model<T, N_STATES, N_INPUTS> for AuvModel<T> {
    fn check_state(&self, x: &SVector<f64, N_STATES>) -> Result<(), String> {
        check_pitch(x[10])
    }
    fn state_names(&self) -> &'static [&'static str; N_STATES] {
        &STATE_NAMES
    }
    fn input_names(&self) -> &'static [&'static str; N_INPUTS] {
        &INPUT_NAMES
    }
    fn actuators(&self) -> &Actuators<N_INPUTS> {
        &self.actuators
    }
    fn state_rate(&self, x: &State<T>, i: usize) -> Option<Result<T, ModelError>> {
        // x, y, z, phi, theta, psi: the kinematics of the body velocities, whatever the inputs.
        if !(6..12).contains(&i) {
            return None;
        }
        let tr = Trig::of(x[9], x[10], x[11]);
        let nu = [x[0], x[1], x[2], x[3], x[4], x[5]];
        Some(euler_rates(nu, &tr, x[10].val()).map(|k| k[i - 6]))
    }

    fn derivative(&self, x: &State<T>, inp: &Input<T>) -> Result<State<T>, ModelError> {
        let c = &self.coeffs;
        if still(c.current_speed) {
            return self.still_water_derivative(x, inp);
        }
        // In a current: the forces from the velocity relative to the water, the accelerations
        // plus the turning current's rate, the kinematics from the ground velocity.
        check_finite(x, &STATE_NAMES)?;
        let cur = body_current(c.current_speed, c.current_direction, x[11], x[5]);
        let mut xr = *x;
        xr[0] -= cur.u;
        xr[1] -= cur.v;
        let mut dx = self.still_water_derivative(&xr, inp)?;
        dx[0] += cur.du;
        dx[1] += cur.dv;
        let tr = Trig::of(x[9], x[10], x[11]);
        let kin = euler_rates([x[0], x[1], x[2], x[3], x[4], x[5]], &tr, x[10].val())?;
        for (i, k) in kin.into_iter().enumerate() {
            dx[i + 6] = k;
        }
        Ok(dx)
    }

    fn drifts(&self, i: usize) -> bool {
        (6..9).contains(&i) // x, y, z
    }

    fn default_input(&self) -> Input<f64> {
        let mut u = Input::zeros();
        u[5] = self.coeffs.W.val(); // neutral buoyancy
        u
    }

    fn output_names(&self) -> &'static [&'static str] {
        &OUTPUT_NAMES
    }

    fn outputs(
        &self,
        x: &State<f64>,
        inp: &Input<f64>,
        dudt: &Input<f64>,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let c = self.coeffs.map(|_, v| v.val());
        let n = inp[4];
        let torque = shaft_torque(&c, n, dudt[4]);
        // The propeller sees the water: the surge speed relative to the current.
        let u_r = if still(c.current_speed) {
            x[0]
        } else {
            x[0] - body_current(c.current_speed, c.current_direction, x[11], x[5]).u
        };
        let prop = propeller(&c, self.propulsion, u_r, n)?;
        out[0] = torque;
        out[1] = torque * n;
        out[2] = prop.thrust;
        Ok(())
    }
}

impl super::GenericModel<N_STATES, N_INPUTS> for AuvModel<f64> {
    type In<T: Scalar> = AuvModel<T>;
    fn lift<T: Scalar>(&self) -> AuvModel<T> {
        let coeffs = self.coeffs.map(|_, v| T::cst(v));
        AuvModel {
            kernel: self.kernel.clone(),
            k: Derived::new(&coeffs),
            coeffs,
            propulsion: self.propulsion,
            mass_matrix: self.mass_matrix,
            actuators: self.actuators,
            minv: self.minv.map(T::cst),
        }
    }
}
