//! Propulsion: the propeller-loading factor eps and the surge propulsion force of the two models,
//! `bilinear` (Murray-Smith, the default) and `original` (Healey & Lienard / MSS). docs/model.md section 3.

use super::options::Propulsion;
use super::params::Coeffs;
use crate::error::ModelError;
use crate::scalar::{Scalar, sign_of};

/// Below this surge speed [m/s] the advance ratio is taken as 0 and sign(u) as +1 (docs/model.md 9.1).
pub const U_REST: f64 = 1e-6;

/// What the propeller contributes at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Propeller<T> {
    /// Propeller-loading factor used by the X, Z, K, M terms that carry "n".
    pub eps: T,
    /// Thrust \[N\]: T of the bilinear model; r2 u^2 Cd0 |eta| eta for the original one.
    pub thrust: T,
    /// The surge propulsion force entering X \[N\].
    pub surge_force: T,
}

/// Propeller constants derived from the parameters once per parameter change.
#[derive(Clone, Copy, Debug)]
pub struct PropellerConstants<T> {
    /// k_ct L^2 / 2: C_t = this |eta| eta.
    ct_factor: T,
    /// 1 / (sqrt(C_t1 + 1) - 1).
    inv_ct1: T,
    /// rho D^4 alpha1 and rho D^3 alpha2.
    tm: T,
    tnu: T,
    /// rho L^2 / 2.
    r2: T,
}

impl<T: Scalar> PropellerConstants<T> {
    pub fn new(c: &Coeffs<T>) -> Self {
        let one = T::cst(1.0);
        let ct_factor = c.k_ct * c.L * c.L * 0.5;
        PropellerConstants {
            ct_factor,
            inv_ct1: one / ((ct_factor + one).sqrt() - one),
            tm: c.rho * c.D.powi(4) * c.alpha1,
            tnu: c.rho * c.D.powi(3) * c.alpha2,
            r2: c.rho * c.L * c.L * 0.5,
        }
    }
}

/// Evaluate the propeller at surge speed `u` [m/s] and shaft speed `n` [rad/s, already clipped].
pub fn propeller<T: Scalar>(
    c: &Coeffs<T>,
    kind: Propulsion,
    u: T,
    n: T,
) -> Result<Propeller<T>, ModelError> {
    propeller_with(c, &PropellerConstants::new(c), kind, u, n)
}

/// [`propeller`] with the constants precomputed.
pub fn propeller_with<T: Scalar>(
    c: &Coeffs<T>,
    k: &PropellerConstants<T>,
    kind: Propulsion,
    u: T,
    n: T,
) -> Result<Propeller<T>, ModelError> {
    let one = T::cst(1.0);
    let (eta, sgn_u) = if u.val().abs() < U_REST {
        (T::cst(0.0), 1.0)
    } else {
        (c.k_eta * n / u, sign_of(u.val()))
    };
    let sgn_n = sign_of(n.val());
    let abs_eta_eta = eta.abs() * eta;
    let ct = k.ct_factor * abs_eta_eta;
    if (ct + one).val() < 0.0 {
        // MSS silently goes complex here (docs/model.md 9.2).
        return Err(ModelError::Undefined {
            what: "the propeller loading sqrt(C_t + 1) (propeller reversed at low surge speed)",
            variable: "n",
            value: n.val(),
        });
    }
    let eps = -one + ((ct + one).sqrt() - one) * k.inv_ct1 * (sgn_n / sgn_u);
    let (thrust, surge_force) = match kind {
        Propulsion::Bilinear => {
            let t = (k.tm * n + k.tnu * u) * n.abs();
            (t, c.eta_p * t)
        }
        Propulsion::Original => {
            let r2u2 = k.r2 * u * u;
            (
                r2u2 * c.Cd0 * abs_eta_eta,
                r2u2 * c.Cd0 * (abs_eta_eta - one),
            )
        }
    };
    Ok(Propeller {
        eps,
        thrust,
        surge_force,
    })
}

/// Shaft torque the motor must supply [N.m]: I_o dn/dt + 0.5 rho C_D n^2 R_disc^3 (docs/model.md 4).
pub fn shaft_torque(c: &Coeffs<f64>, n: f64, dndt: f64) -> f64 {
    c.I_o * dndt + 0.5 * c.rho * c.C_D * n * n * c.R_disc.powi(3)
}

/// The slope of [`shaft_torque`] in n when the rate is taken over a step `h` from `n_prev`
/// (dn/dt = (n - n_prev) / h): I_o / h + rho C_D n R_disc^3 [N.m per rad/s].
pub fn shaft_torque_slope(c: &Coeffs<f64>, n: f64, h: f64) -> f64 {
    c.I_o / h + c.rho * c.C_D * n * c.R_disc.powi(3)
}
