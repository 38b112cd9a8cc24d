//! ZYX Euler kinematics: Earth-fixed position and attitude rates from body velocities
//! (docs/model.md section 7).

use crate::error::ModelError;
use crate::scalar::Scalar;

/// |cos theta| below which the Euler-angle rates are refused (theta = +-90 deg).
pub const COS_THETA_MIN: f64 = 1e-9;

/// Sines and cosines of the Euler angles, computed once per derivative evaluation.
#[derive(Clone, Copy, Debug)]
pub struct Trig<T> {
    pub sphi: T,
    pub cphi: T,
    pub sth: T,
    pub cth: T,
    pub spsi: T,
    pub cpsi: T,
}

impl<T: Scalar> Trig<T> {
    pub fn of(phi: T, theta: T, psi: T) -> Self {
        use crate::scalar::sin_cos;
        Self::from_sin_cos([sin_cos(phi), sin_cos(theta), sin_cos(psi)])
    }

    /// From the (sin, cos) pairs of phi, theta, psi.
    pub fn from_sin_cos(pairs: [(T, T); 3]) -> Self {
        let [(sphi, cphi), (sth, cth), (spsi, cpsi)] = pairs;
        Trig {
            sphi,
            cphi,
            sth,
            cth,
            spsi,
            cpsi,
        }
    }
}

/// (dx, dy, dz, dphi, dtheta, dpsi) from body velocities (u, v, w, p, q, r) and the angles'
/// sines and cosines; `theta` only names the value in an error.
pub fn euler_rates<T: Scalar>(nu: [T; 6], tr: &Trig<T>, theta: f64) -> Result<[T; 6], ModelError> {
    let [u, v, w, p, q, r] = nu;
    let Trig {
        sphi,
        cphi,
        sth,
        cth,
        spsi,
        cpsi,
    } = *tr;
    if cth.val().abs() < COS_THETA_MIN {
        return Err(ModelError::Undefined {
            what: "the Euler-angle kinematics (pitch at +-90 deg)",
            variable: "theta",
            value: theta,
        });
    }
    let tth = sth / cth;
    let dx = cpsi * cth * u
        + (cpsi * sth * sphi - spsi * cphi) * v
        + (spsi * sphi + cpsi * cphi * sth) * w;
    let dy = spsi * cth * u
        + (cphi * cpsi + sphi * sth * spsi) * v
        + (cphi * sth * spsi - cpsi * sphi) * w;
    let dz = -sth * u + cth * sphi * v + cphi * cth * w;
    let dphi = p + sphi * tth * q + cphi * tth * r;
    let dtheta = cphi * q - sphi * r;
    let dpsi = sphi / cth * q + cphi / cth * r;
    Ok([dx, dy, dz, dphi, dtheta, dpsi])
}
