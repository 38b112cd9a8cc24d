//! The rigid-body plus added mass matrix M = M_RB + M_A and its inverse (docs/model.md section 6), and
//! the classic MSS hard-coded 4-digit inverse.

use super::params::Coeffs;
use crate::error::ParamError;
use crate::scalar::Scalar;
use nalgebra::Matrix6;

/// M = M_RB + M_A from the parameters.
pub fn mass_matrix<T: Scalar>(c: &Coeffs<T>) -> Matrix6<T> {
    let z = T::cst(0.0);
    let m = c.m;
    let (xg, yg, zg) = (c.xG, c.yG, c.zG);
    // M_RB = [m I3, -m S(rG); m S(rG), I_G], S(a) b = a x b.
    #[rustfmt::skip]
    let mrb = Matrix6::new(
        m,       z,       z,       z,        m * zg,   -m * yg,
        z,       m,       z,       -m * zg,  z,        m * xg,
        z,       z,       m,       m * yg,   -m * xg,  z,
        z,       -m * zg, m * yg,  c.Ix,     -c.Ixy,   -c.Ixz,
        m * zg,  z,       -m * xg, -c.Ixy,   c.Iy,     -c.Iyz,
        -m * yg, m * xg,  z,       -c.Ixz,   -c.Iyz,   c.Iz,
    );
    // A (non-dimensional added mass), then M_A = -r3 T A T with T = diag(1, 1, 1, L, L, L).
    #[rustfmt::skip]
    let a = Matrix6::new(
        c.Xudot, z,       z,       z,       z,       z,
        z,       c.Yvdot, z,       c.Ypdot, z,       c.Yrdot,
        z,       z,       c.Zwdot, z,       c.Zqdot, z,
        z,       c.Kvdot, z,       c.Kpdot, z,       c.Krdot,
        z,       z,       c.Mwdot, z,       c.Mqdot, z,
        z,       c.Nvdot, z,       c.Npdot, z,       c.Nrdot,
    );
    let r3 = c.rho * c.L * c.L * c.L * 0.5;
    let one = T::cst(1.0);
    let t = [one, one, one, c.L, c.L, c.L];
    let mut mm = mrb;
    for i in 0..6 {
        for j in 0..6 {
            mm[(i, j)] -= r3 * t[i] * a[(i, j)] * t[j];
        }
    }
    mm
}

/// The inverse of a 6x6 matrix by Gauss-Jordan elimination with partial pivoting (pivots chosen
/// on the real part), valid for dual numbers too. Refuses a matrix whose pivot is negligible.
pub fn invert<T: Scalar>(m: &Matrix6<T>) -> Result<Matrix6<T>, ParamError> {
    let scale = m.iter().map(|v| v.val().abs()).fold(0.0, f64::max);
    if !(scale.is_finite() && scale > 0.0) {
        return Err(ParamError::SingularMassMatrix);
    }
    let mut a = *m;
    let mut inv = Matrix6::<T>::identity();
    for col in 0..6 {
        let piv = (col..6)
            .max_by(|&i, &j| a[(i, col)].val().abs().total_cmp(&a[(j, col)].val().abs()))
            .unwrap_or(col);
        if a[(piv, col)].val().abs() <= 1e-12 * scale {
            return Err(ParamError::SingularMassMatrix);
        }
        a.swap_rows(col, piv);
        inv.swap_rows(col, piv);
        let d = a[(col, col)];
        for j in 0..6 {
            a[(col, j)] /= d;
            inv[(col, j)] /= d;
        }
        for i in 0..6 {
            if i != col {
                let f = a[(i, col)];
                for j in 0..6 {
                    let (acj, icj) = (a[(col, j)], inv[(col, j)]);
                    a[(i, j)] -= f * acj;
                    inv[(i, j)] -= f * icj;
                }
            }
        }
    }
    if inv.iter().any(|v| !v.val().is_finite()) {
        return Err(ParamError::SingularMassMatrix);
    }
    Ok(inv)
}

/// The 4-significant-digit M^-1 that MSS classic `npsauv.m` hard-codes (docs/model.md section 6). With
/// it, mass and added-mass parameters do not enter the accelerations.
#[rustfmt::skip]
pub fn mss_inverse() -> Matrix6<f64> {
    Matrix6::new(
         1.662e-4,   1.846e-10,  1.303e-7,   3.726e-9,  -1.132e-6,   7.320e-10,
         1.846e-10,  1.052e-4,   3.843e-10,  9.638e-6,  -3.340e-9,   2.368e-6,
         1.303e-7,   3.843e-10,  4.315e-5,   7.757e-9,  -2.357e-6,   1.524e-9,
         3.726e-9,   9.638e-6,   7.757e-9,   2.431e-4,  -6.742e-8,  -7.740e-7,
        -1.132e-6,  -3.340e-9,  -2.357e-6,  -6.742e-8,   2.049e-5,  -1.324e-8,
         7.320e-10,  2.368e-6,   1.524e-9,  -7.740e-7,  -1.324e-8,   4.838e-5,
    )
}
