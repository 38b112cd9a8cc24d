//! The REMUS 100's generalized forces, term by term as docs/remus100.md writes them: the
//! propeller, the Coriolis and centripetal matrices of the rigid body and the added mass, the
//! linear damping, the hull's lift and drag, the cross-flow drag by strips, the restoring
//! forces and the fins. All from the velocity relative to the water, nu_r.

use super::hull::Hull;
use super::params::RemusCoeffs;
use crate::scalar::Scalar;
use nalgebra::Matrix6;

/// Thrust \[N\] and torque \[N.m\] of the propeller at `n` \[rad/s\] and advance speed `va`.
pub fn propeller<T: Scalar>(c: &RemusCoeffs<T>, n: T, va: T) -> (T, T) {
    let n_rps = n / (2.0 * std::f64::consts::PI);
    let nn = n_rps.abs() * n_rps;
    let d = c.D_prop;
    let d4 = d * d * d * d;
    let d5 = d4 * d;
    if n_rps.val() > 0.0 {
        let j = va / d * n_rps.abs();
        let thrust = c.rho * d4 * (c.KT_0 * nn + (c.KT_max - c.KT_0) / c.Ja_max * j);
        let torque = c.rho * d5 * (c.KQ_0 * nn + (c.KQ_max - c.KQ_0) / c.Ja_max * j);
        (thrust, torque)
    } else {
        (c.rho * d4 * c.KT_0 * nn, c.rho * d5 * c.KQ_0 * nn)
    }
}

/// C(M') nu_r for a symmetric mass matrix M' ([`Hull`] symmetrises them): C has blocks [0, -S(t1); -S(t1), -S(t2)]
/// with t1 = M11 nu1 + M12 nu2, t2 = M21 nu1 + M22 nu2, so C nu = [nu2 x t1; nu1 x t1 + nu2 x
/// t2] (-S(a) b = b x a). `added`: without the entries the added mass's matrix leaves out
/// (`[4][0]`, `[0][4]`, `[4][2]`, `[2][4]`, `[5][0]`, `[0][5]`, `[5][1]`, `[1][5]`): each one's product taken
/// back out.
pub fn coriolis<T: Scalar>(m: &Matrix6<T>, nu: &[T; 6], added: bool) -> [T; 6] {
    let mut t = [T::cst(0.0); 6];
    for (i, ti) in t.iter_mut().enumerate() {
        for (j, nj) in nu.iter().enumerate() {
            *ti += m[(i, j)] * *nj;
        }
    }
    let [u, v, w, p, q, r] = *nu;
    let [t1x, t1y, t1z, t2x, t2y, t2z] = t;
    let mut out = [
        q * t1z - r * t1y,
        r * t1x - p * t1z,
        p * t1y - q * t1x,
        v * t1z - w * t1y + q * t2z - r * t2y,
        w * t1x - u * t1z + r * t2x - p * t2z,
        u * t1y - v * t1x + p * t2y - q * t2x,
    ];
    if added {
        // The entries of -S(t1): [0][4] = t1z, [0][5] = -t1y, [2][4] = -t1x, [1][5] = t1x and
        // [4][0] = -t1z, [4][2] = t1x, [5][0] = t1y, [5][1] = -t1x.
        out[0] -= t1z * q - t1y * r;
        out[1] -= t1x * r;
        out[2] -= -(t1x * q);
        out[4] -= t1x * w - t1z * u;
        out[5] -= t1y * u - t1x * v;
    }
    out
}

/// The applied fins and propeller, the relative velocity nu_r, the ground speed U and the roll
/// and pitch angles: everything the forces depend on.
pub struct Inputs<T> {
    pub nu_r: [T; 6],
    pub speed: T,
    pub delta_r: T,
    pub delta_s: T,
    pub n: T,
    pub phi: (T, T),
    pub theta: (T, T),
}

/// M nu_dot - Dnu_c terms: tau + tau_liftdrag + tau_crossflow - (C + D) nu_r - g, and the
/// propeller's thrust and torque.
pub fn generalized_force<T: Scalar>(
    c: &RemusCoeffs<T>,
    h: &Hull<T>,
    i: &Inputs<T>,
) -> ([T; 6], (T, T)) {
    let [u_r, v_r, w_r, _, _, r_r] = i.nu_r;
    let half_rho = c.rho * 0.5;
    let u_rel = (u_r * u_r + v_r * v_r + w_r * w_r).sqrt();
    let u_rh2 = u_r * u_r + v_r * v_r;
    let u_rv2 = u_r * u_r + w_r * w_r;
    let alpha = crate::scalar::atan2(w_r, u_r);

    // Propeller, its advance speed from the ground speed.
    let (x_prop, k_prop) = propeller(c, i.n, i.speed * c.wake);

    // Coriolis and centripetal, damping.
    let crb = coriolis(&h.mrb_sym, &i.nu_r, false);
    let ca = coriolis(&h.ma_sym, &i.nu_r, true);
    let fade = crate::scalar::exp(u_rel * -3.0);
    let mut d = h.damping;
    d[0] *= fade;
    d[1] *= fade;

    // Hull lift and drag (Beard and McLain).
    let cl = h.cl_alpha * alpha;
    let cd = h.cd_0 + cl * cl / (h.aspect * (std::f64::consts::PI * 0.7));
    let q_dyn = half_rho * u_rel * u_rel * h.area;
    let (f_drag, f_lift) = (q_dyn * cd, q_dyn * cl);
    let (sa, ca_) = crate::scalar::sin_cos(alpha);
    let x_ld = -(ca_ * f_drag) + sa * f_lift;
    let z_ld = -(sa * f_drag) - ca_ * f_lift;

    // Cross-flow drag by strips.
    let (mut y_h, mut n_h) = (T::cst(0.0), T::cst(0.0));
    let k = half_rho * c.diam * h.cd_2d * h.dx;
    for x_l in h.strips {
        let s = v_r + x_l * r_r;
        let f = k * s.abs() * s;
        y_h -= f;
        n_h -= f * x_l;
    }

    // Restoring forces (W = B).
    let (sphi, cphi) = i.phi;
    let (sth, cth) = i.theta;
    let (w, b) = (h.weight, h.weight);
    let wb = w - b;
    let zw = c.zg * w - c.zb * b;
    let xw = c.xg * w - c.xb * b;
    let yw = c.yg * w - c.yb * b;
    let g = [
        wb * sth,
        -(wb * cth * sphi),
        -(wb * cth * cphi),
        -(yw * cth * cphi) + zw * cth * sphi,
        zw * sth + xw * cth * cphi,
        -(xw * cth * sphi) - yw * sth,
    ];

    // Fins, at the tail x = -L/2.
    let a_fin = c.S_fin * 2.0;
    let x_fin = c.L * -0.5;
    let x_r = -(half_rho * u_rh2 * a_fin * c.CL_delta_r * i.delta_r * i.delta_r);
    let x_s = -(half_rho * u_rv2 * a_fin * c.CL_delta_s * i.delta_s * i.delta_s);
    let y_r = -(half_rho * u_rh2 * a_fin * c.CL_delta_r * i.delta_r);
    let z_s = -(half_rho * u_rv2 * a_fin * c.CL_delta_s * i.delta_s);
    let tau = [
        (T::cst(1.0) - c.t_prop) * x_prop + x_r + x_s,
        y_r,
        z_s,
        k_prop / 10.0,
        -(x_fin * z_s),
        x_fin * y_r,
    ];
    let extra = [x_ld, y_h, z_ld, T::cst(0.0), T::cst(0.0), n_h];
    let mut f = [T::cst(0.0); 6];
    for j in 0..6 {
        f[j] = tau[j] + extra[j] - crb[j] - ca[j] - d[j] * i.nu_r[j] - g[j];
    }
    (f, (x_prop, k_prop))
}
