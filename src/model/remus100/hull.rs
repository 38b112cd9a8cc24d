//! What the REMUS 100's dimensions imply, computed once per set of parameters: the spheroid's
//! mass and inertia, its added mass (Lamb's k-factors), the rigid-body and added mass matrices
//! and the inverse of their sum, the restoring weight, the linear damping, the hull's lift and
//! drag constants and Hoerner's cross-flow drag coefficient (docs/remus100.md).

use super::params::RemusCoeffs;
use crate::error::ParamError;
use crate::model::mass::invert;
use crate::scalar::Scalar;
use nalgebra::Matrix6;
use std::f64::consts::PI;

/// Hoerner's 2D cross-flow drag coefficient against x = B/(2T) (breadth over twice the draft).
const HOERNER_X: [f64; 20] = [
    0.0109, 0.1766, 0.3530, 0.4519, 0.4728, 0.4929, 0.4933, 0.5585, 0.6464, 0.8336, 0.9880, 1.3081,
    1.6392, 1.8600, 2.3129, 2.6000, 3.0088, 3.4508, 3.7379, 4.0031,
];
const HOERNER_CD: [f64; 20] = [
    1.9661, 1.9657, 1.8976, 1.7872, 1.5837, 1.2786, 1.2108, 1.0836, 0.9986, 0.8796, 0.8284, 0.7599,
    0.6914, 0.6571, 0.6307, 0.5962, 0.5868, 0.5859, 0.5599, 0.5593,
];

/// Hoerner's curve interpolated linearly at `x` (held at its ends).
pub fn hoerner(x: f64) -> f64 {
    if x <= HOERNER_X[0] {
        return HOERNER_CD[0];
    }
    for i in 1..HOERNER_X.len() {
        if x <= HOERNER_X[i] {
            let f = (x - HOERNER_X[i - 1]) / (HOERNER_X[i] - HOERNER_X[i - 1]);
            return HOERNER_CD[i - 1] + f * (HOERNER_CD[i] - HOERNER_CD[i - 1]);
        }
    }
    HOERNER_CD[HOERNER_CD.len() - 1]
}

/// Number of strips the cross-flow drag sums over (x_L = -L/2 .. L/2 in steps of L/20).
pub const STRIPS: usize = 21;

/// The quantities the derivative needs, in the parameters' scalar type.
#[derive(Clone, Debug)]
pub struct Hull<T: Scalar> {
    /// Spheroid mass m = 4/3 pi rho a b^2 \[kg\] and weight W = B = m g \[N\].
    pub m: T,
    pub weight: T,
    /// Rigid-body and added mass matrices, their sum's inverse.
    pub mrb: Matrix6<T>,
    pub ma: Matrix6<T>,
    pub minv: Matrix6<T>,
    /// (M + M^T)/2 of the rigid-body and added mass matrices, for their Coriolis matrices.
    pub mrb_sym: Matrix6<T>,
    pub ma_sym: Matrix6<T>,
    /// The diagonal of the linear damping (surge and sway still to be faded by exp(-3 U_r)).
    pub damping: [T; 6],
    /// Hull lift slope CL_alpha, zero-lift drag CD_0, area S = 0.7 L diam \[m2\] and aspect
    /// ratio AR = diam^2 / S.
    pub cl_alpha: T,
    pub cd_0: T,
    pub area: T,
    pub aspect: T,
    /// Hoerner's Cd_2D at B/(2T) = 0.5 (B = T = diam).
    pub cd_2d: T,
    /// Strip positions x_L \[m\] and width dx.
    pub strips: [T; STRIPS],
    pub dx: T,
}

/// The skew matrix S(a): S(a) c = a x c.
fn skew<T: Scalar>(a: [T; 3]) -> [[T; 3]; 3] {
    let z = T::cst(0.0);
    [[z, -a[2], a[1]], [a[2], z, -a[0]], [-a[1], a[0], z]]
}

/// H(r): the 6x6 identity with S(r)^T in its upper-right block.
fn h_matrix<T: Scalar>(r: [T; 3]) -> Matrix6<T> {
    let mut h = Matrix6::<T>::identity();
    let s = skew(r);
    for i in 0..3 {
        for j in 0..3 {
            h[(i, j + 3)] = s[j][i];
        }
    }
    h
}

impl<T: Scalar> Hull<T> {
    /// From validated parameters: refuses a hull that is not a prolate spheroid (L <= diam) or
    /// that has no righting moment (zg <= zb).
    pub fn new(c: &RemusCoeffs<T>) -> Result<Self, ParamError> {
        if c.L.val() <= c.diam.val() {
            return Err(ParamError::BadValue {
                name: "L".into(),
                value: c.L.val(),
                expected: format!(
                    "a length greater than the diameter diam = {} m (the hull is a prolate spheroid)",
                    c.diam.val()
                ),
            });
        }
        if c.zg.val() <= c.zb.val() {
            return Err(ParamError::BadValue {
                name: "zg".into(),
                value: c.zg.val(),
                expected: format!(
                    "a centre of gravity below the centre of buoyancy zb = {} m (zg > zb: the roll and \
                     pitch modes need a righting moment)",
                    c.zb.val()
                ),
            });
        }
        let one = T::cst(1.0);
        let two = T::cst(2.0);
        let a = c.L * 0.5;
        let b = c.diam * 0.5;
        let m = a * b * b * c.rho * (4.0 / 3.0 * PI);
        let ix = m * b * b * 0.4;
        let iy = m * (a * a + b * b) * 0.2;
        let weight = m * c.g;
        let mut mrb_cg = Matrix6::<T>::zeros();
        for (i, v) in [m, m, m, ix, iy, iy].into_iter().enumerate() {
            mrb_cg[(i, i)] = v;
        }
        let h = h_matrix([c.xg, c.yg, c.zg]);
        let mrb = h.transpose() * mrb_cg * h;
        // Lamb's k-factors of the prolate spheroid.
        let e = (one - (b / a) * (b / a)).sqrt();
        let e2 = e * e;
        let e3 = e2 * e;
        let log = crate::scalar::ln((one + e) / (one - e));
        let alpha_0 = (one - e2) * two / e3 * (log * 0.5 - e);
        let beta_0 = one / e2 - (one - e2) / (e3 * two) * log;
        let k1 = alpha_0 / (two - alpha_0);
        let k2 = beta_0 / (two - beta_0);
        let k_prime = e2 * e2 * (beta_0 - alpha_0)
            / ((two - e2) * (e2 * two - (two - e2) * (beta_0 - alpha_0)));
        let mut ma = Matrix6::<T>::zeros();
        for (i, v) in [m * k1, m * k2, m * k2, ix * 0.3, k_prime * iy, k_prime * iy]
            .into_iter()
            .enumerate()
        {
            ma[(i, i)] = v;
        }
        let mass = mrb + ma;
        let minv = invert(&mass)?;
        let w_roll = (weight * (c.zg - c.zb) / mass[(3, 3)]).sqrt();
        let w_pitch = (weight * (c.zg - c.zb) / mass[(4, 4)]).sqrt();
        let damping = [
            mass[(0, 0)] / c.T_surge,
            mass[(1, 1)] / c.T_sway,
            mass[(2, 2)] / c.T_heave,
            mass[(3, 3)] * c.zeta_roll * w_roll * 2.0,
            mass[(4, 4)] * c.zeta_pitch * w_pitch * 2.0,
            mass[(5, 5)] / c.T_yaw,
        ];
        let area = c.L * c.diam * 0.7;
        let aspect = c.diam * c.diam / area;
        let cl_alpha = aspect * PI / (one + (one + (aspect * 0.5) * (aspect * 0.5)).sqrt());
        let cd_0 = c.Cd * PI * b * b / area;
        let dx = c.L / 20.0;
        let strips = std::array::from_fn(|i| c.L * -0.5 + dx * (i as f64));
        let sym = |a: &Matrix6<T>| (a + a.transpose()) * T::cst(0.5);
        Ok(Hull {
            m,
            weight,
            mrb_sym: sym(&mrb),
            ma_sym: sym(&ma),
            mrb,
            ma,
            minv,
            damping,
            cl_alpha,
            cd_0,
            area,
            aspect,
            cd_2d: T::cst(hoerner(0.5)),
            strips,
            dx,
        })
    }
}

impl Hull<f64> {
    /// The same quantities as constants of another scalar type.
    pub fn constants<T: Scalar>(&self) -> Hull<T> {
        Hull {
            m: T::cst(self.m),
            weight: T::cst(self.weight),
            mrb: self.mrb.map(T::cst),
            ma: self.ma.map(T::cst),
            minv: self.minv.map(T::cst),
            mrb_sym: self.mrb_sym.map(T::cst),
            ma_sym: self.ma_sym.map(T::cst),
            damping: self.damping.map(T::cst),
            cl_alpha: T::cst(self.cl_alpha),
            cd_0: T::cst(self.cd_0),
            area: T::cst(self.area),
            aspect: T::cst(self.aspect),
            cd_2d: T::cst(self.cd_2d),
            strips: self.strips.map(T::cst),
            dx: T::cst(self.dx),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_hull_weighs_what_a_remus_100_weighs_and_is_a_spheroid() {
        let h = Hull::new(&RemusCoeffs::<f64>::default()).unwrap();
        // 4/3 pi 1026 0.8 0.095^2: about 31 kg (the vehicle's published mass is 31.9 kg).
        assert!((h.m - 31.03).abs() < 0.05, "m = {}", h.m);
        // The added surge mass of a slender spheroid is a few per cent of its mass, sway and
        // heave nearly all of it.
        assert!(h.ma[(0, 0)] / h.m < 0.06 && h.ma[(1, 1)] / h.m > 0.85);
        // Hoerner at 0.5: between the table's 0.4933 and 0.5585.
        assert!((hoerner(0.5) - 1.19773).abs() < 1e-5, "{}", hoerner(0.5));
        // The rigid-body matrix of a CG 2 cm below the origin couples surge and pitch.
        assert!((h.mrb[(0, 4)] - h.m * 0.02).abs() < 1e-12);
        assert!((h.mrb[(4, 0)] - h.m * 0.02).abs() < 1e-12);
    }

    #[test]
    fn a_hull_no_longer_than_wide_or_without_a_righting_moment_is_refused() {
        let c = RemusCoeffs::<f64> {
            L: 0.19,
            ..Default::default()
        };
        let e = Hull::new(&c).unwrap_err().to_string();
        assert!(e.contains("L") && e.contains("diam"), "{e}");
        let c = RemusCoeffs::<f64> {
            zg: 0.0,
            ..Default::default()
        };
        let e = Hull::new(&c).unwrap_err().to_string();
        assert!(e.contains("zg") && e.contains("zb"), "{e}");
    }
}
