//! Cross-flow drag: the strip sum over a block-shaped body (docs/model.md section 4), as MSS classic
//! computes it.
//!
//! Note: the C_m integrand uses (w + x_i q) while b_i uses (w - x_i q), and C_z enters Z with a
//! plus sign. Both look inconsistent; they are what MSS classic does and matching it is the
//! reference, so they are kept deliberately.

use super::params::Coeffs;
use crate::scalar::Scalar;

/// The 11 strip stations x_i = -L/2 + i L/10 and the strip width L/10.
#[derive(Clone, Copy, Debug)]
pub struct Stations<T> {
    pub x: [T; 11],
    pub dx: T,
}

impl<T: Scalar> Stations<T> {
    pub fn new(c: &Coeffs<T>) -> Self {
        let dx = c.L / 10.0;
        let mut x = [T::cst(0.0); 11];
        for (i, xi) in x.iter_mut().enumerate() {
            *xi = -c.L * 0.5 + dx * (i as f64);
        }
        Stations { x, dx }
    }
}

/// Strip sums (C_y, C_z, C_m, C_n), before the factor rho/2.
pub fn crossflow<T: Scalar>(c: &Coeffs<T>, v: T, w: T, q: T, r: T) -> [T; 4] {
    crossflow_at(&Stations::new(c), v, w, q, r)
}

/// [`crossflow`] with the stations precomputed.
pub fn crossflow_at<T: Scalar>(st: &Stations<T>, v: T, w: T, q: T, r: T) -> [T; 4] {
    let z = T::cst(0.0);
    let mut s = [z; 4];
    // The whole block is zero on a straight run, as in MSS (the sum is discontinuous there).
    if v.val() == 0.0 && w.val() == 0.0 {
        return s;
    }
    for &xi in &st.x {
        let a = v + xi * r;
        let b = w - xi * q;
        let a2 = a * a;
        let b2 = b * b;
        let uc2 = a2 + b2;
        // A station with U_i = 0 contributes 0 (never 0/0).
        let k = if uc2.val() > 0.0 {
            (a2 * 0.3 + b2 * 0.6) / uc2.sqrt()
        } else {
            z
        };
        let ka = k * a;
        s[0] += ka;
        s[1] += k * b;
        s[2] += k * (w + xi * q) * xi;
        s[3] += ka * xi;
    }
    // Equal strip widths: the factor dx comes out of the sums.
    for v in &mut s {
        *v *= st.dx;
    }
    s
}
