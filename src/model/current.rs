//! The ocean current: constant, horizontal and irrotational, of speed V_c flowing towards the
//! direction beta_c (from north, clockwise), seen in the body frame of a vehicle at heading psi.
//! Both vehicles take it the same way: their hydrodynamic, propulsive and inertial terms see the
//! velocity relative to the water, nu_r = nu - nu_c, and the ground-relative accelerations gain
//! the rate at which the body-frame current turns with the vehicle.

use crate::scalar::{Scalar, sin_cos};

/// The current in the body frame at heading `psi` and yaw rate `r`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyCurrent<T> {
    /// u_c = V_c cos(beta_c - psi) \[m/s\].
    pub u: T,
    /// v_c = V_c sin(beta_c - psi) \[m/s\].
    pub v: T,
    /// The body-frame current's rate of change, the surge and sway parts of Dnu_c: r v_c and
    /// -r u_c \[m/s2\].
    pub du: T,
    pub dv: T,
}

/// The current of speed `speed` towards `direction` \[rad\], seen from heading `psi` turning at
/// `r`.
pub fn body_current<T: Scalar>(speed: T, direction: T, psi: T, r: T) -> BodyCurrent<T> {
    let (s, c) = sin_cos(direction - psi);
    let (u, v) = (speed * c, speed * s);
    BodyCurrent {
        u,
        v,
        du: r * v,
        dv: -(r * u),
    }
}

/// Whether a current of `speed` is still water (a dual number with a derivative part is not:
/// a sensitivity to the current's speed runs the current's terms).
pub fn still<T: Scalar>(speed: T) -> bool {
    // (A dual number compares by its real part alone: its derivative part is looked at here.)
    let seeded = (&speed as &dyn std::any::Any)
        .downcast_ref::<num_dual::Dual64>()
        .is_some_and(|d| d.eps != 0.0);
    speed == T::cst(0.0) && !seeded
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seeded_zero_speed_is_not_still_water() {
        use num_dual::Dual64;
        assert!(still(0.0));
        assert!(!still(0.1));
        assert!(still(Dual64::from(0.0)));
        assert!(!still(Dual64::new(0.0, 1.0)));
    }

    #[test]
    fn a_current_towards_the_heading_is_a_following_current_and_from_the_side_pushes_to_starboard()
    {
        let ahead = body_current(0.5f64, 0.3, 0.3, 0.0);
        assert!((ahead.u - 0.5).abs() < 1e-15 && ahead.v.abs() < 1e-15);
        // Heading north, water flowing east: it pushes the vehicle to starboard (+v).
        let side = body_current(0.5f64, std::f64::consts::FRAC_PI_2, 0.0, 0.2);
        assert!(side.u.abs() < 1e-15 && (side.v - 0.5).abs() < 1e-15);
        assert!((side.du - 0.1).abs() < 1e-15 && side.dv.abs() < 1e-15);
    }
}
