//! Products of the parameters the forces use (r2 to r5, m', the propeller constants, the
//! cross-flow stations), computed once per parameter change.

use super::crossflow::Stations;
use super::params::Coeffs;
use super::propulsion::PropellerConstants;
use crate::scalar::Scalar;

/// Products of parameters the forces use, computed once per parameter change.
#[derive(Clone, Copy, Debug)]
pub(super) struct Derived<T> {
    pub(super) half_rho: T,
    pub(super) r2: T,
    pub(super) r3: T,
    pub(super) r4: T,
    pub(super) r5: T,
    /// m' = m / r3, and m' xG / L, m' yG / L, m' zG / L.
    pub(super) mp: T,
    pub(super) mp_xg: T,
    pub(super) mp_yg: T,
    pub(super) mp_zg: T,
    pub(super) prop: PropellerConstants<T>,
    pub(super) stations: Stations<T>,
}

impl<T: Scalar> Derived<T> {
    pub(super) fn new(c: &Coeffs<T>) -> Self {
        let half_rho = c.rho * 0.5;
        let r2 = half_rho * c.L * c.L;
        let r3 = r2 * c.L;
        let r4 = r3 * c.L;
        let r5 = r4 * c.L;
        let mp = c.m / r3;
        Derived {
            half_rho,
            r2,
            r3,
            r4,
            r5,
            mp,
            mp_xg: mp * c.xG / c.L,
            mp_yg: mp * c.yG / c.L,
            mp_zg: mp * c.zG / c.L,
            prop: PropellerConstants::new(c),
            stations: Stations::new(c),
        }
    }
}
