//! Cross-flow drag: the strip sum over a block-shaped body (model.md section 5), as MSS classic
//! computes it.
//!
//! Note: the C_m integrand uses (w + x_i q) while b_i uses (w - x_i q), and C_z enters Z with a
//! plus sign. Both look inconsistent; they are what MSS classic does and matching it is the
//! reference, so they are kept deliberately.

use super::params::Coeffs;
use crate::scalar::Scalar;

/// Strip sums (C_y, C_z, C_m, C_n), before the factor rho/2.
pub fn crossflow<T: Scalar>(c: &Coeffs<T>, v: T, w: T, q: T, r: T) -> [T; 4] {
    let z = T::cst(0.0);
    let mut s = [z; 4];
    // The whole block is zero on a straight run, as in MSS (the sum is discontinuous there).
    if v.val() == 0.0 && w.val() == 0.0 {
        return s;
    }
    let dx = c.L / 10.0;
    for i in 0..=10 {
        let xi = -c.L * 0.5 + dx * (i as f64);
        let a = v + xi * r;
        let b = w - xi * q;
        let uc2 = a * a + b * b;
        if uc2.val() == 0.0 {
            continue; // never 0/0
        }
        let uc = uc2.sqrt();
        let d = a * a * 0.3 + b * b * 0.6;
        let k = dx * d / uc;
        s[0] += k * a;
        s[1] += k * b;
        s[2] += k * (w + xi * q) * xi;
        s[3] += k * a * xi;
    }
    s
}
