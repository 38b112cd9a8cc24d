//! The AUV derivative in plain f64, arranged for speed: an inverse run of 100 s evaluates it
//! 40 000 times. The same equations as auv.rs, which stays the reference (read it against
//! docs/model.md) and the code for dual numbers; tests check the two agree.
//!
//! Every force and moment of section 6 is a sum of terms "constant x monomial of (state,
//! input)". The constants, rho/2 L^k, the rigid-body terms and the inverse mass matrix are
//! folded once per parameter change into a 6-row matrix, so the accelerations are that matrix
//! times the vector of monomials, two or four rows per instruction (simd.rs); the monomials that
//! enter the X force only are summed into it first. The cross-flow strip sum and the Euler
//! angles' sines and cosines run several lanes per instruction too.

use super::derived::Derived;
use super::kinematics::{Trig, euler_rates};
use super::options::Propulsion;
use super::params::Coeffs;
use super::propulsion::{PropellerConstants, propeller_with};
use super::simd::{Columns, Isa, ROWS, Strips, matvec, sin_cos3, strip_sums};
use super::vectors::{Input, State, non_finite};
use crate::error::ModelError;
use nalgebra::Matrix6;

// Rows: the force and moment components.
const X: usize = 0;
const Y: usize = 1;
const Z: usize = 2;
const K: usize = 3;
const M: usize = 4;
const N: usize = 5;

// Monomials. Products of the body velocities (u v w p q r), u^2, u^3;
const UV: usize = 0;
const UW: usize = 1;
const UP: usize = 2;
const UQ: usize = 3;
const UR: usize = 4;
const VW: usize = 5;
const VP: usize = 6;
const VQ: usize = 7;
const VR: usize = 8;
const WP: usize = 9;
const WQ: usize = 10;
const WR: usize = 11;
const PQ: usize = 12;
const PR: usize = 13;
const QR: usize = 14;
const PP: usize = 15;
const QQ: usize = 16;
const RR: usize = 17;
const VV: usize = 18;
const UU: usize = 19;
const UUU: usize = 20;
// Weight and buoyancy B: sin(theta), cos(theta) sin(phi), cos(theta) cos(phi), and each times B.
const STH: usize = 21;
const CS: usize = 22;
const CC: usize = 23;
const BSTH: usize = 24;
const BCS: usize = 25;
const BCC: usize = 26;
// Cross-flow strip sums C_y C_z C_m C_n.
const CY: usize = 27;
const CZ: usize = 28;
const CM: usize = 29;
const CN: usize = 30;
// Control terms: dr, ds, db = delta_bp + delta_bs (the bow planes share their coefficients), and
// E = the propeller-loading factor eps.
const UUDR: usize = 31;
const UUDS: usize = 32;
const UUDB: usize = 33;
const EUQ: usize = 34;
const EUW: usize = 35;
const EUUDS: usize = 36;
const EUP: usize = 37;
/// Monomials that enter the X force only, from here on (w^2, the propeller's surge force and the
/// control terms of tau1): summed into X first, then one column (the first of M^-1) carries it.
const N_SHARED: usize = 38;
const WW: usize = N_SHARED;
const SURGE: usize = N_SHARED + 1;
const URDR: usize = N_SHARED + 2;
const UQDS: usize = N_SHARED + 3;
const UQDB: usize = N_SHARED + 4;
const UVDR: usize = N_SHARED + 5;
const UWDS: usize = N_SHARED + 6;
const UWDB: usize = N_SHARED + 7;
const UUDSDS: usize = N_SHARED + 8;
const UUDRDR: usize = N_SHARED + 9;
const EUQDS: usize = N_SHARED + 10;
const EUWDS: usize = N_SHARED + 11;
const EUUDSDS: usize = N_SHARED + 12;
/// Number of monomials.
pub const N_MONO: usize = 51;
const N_X_ONLY: usize = N_MONO - N_SHARED;
/// Columns of the folded matrix: the shared monomials, then the X force.
const N_COLS: usize = N_SHARED + 1;

/// The folded model: accelerations = `acc` times the monomial vector.
#[derive(Clone, Debug)]
pub struct Kernel {
    /// Column j < N_SHARED: the accelerations (u' v' w' p' q' r') per unit of monomial j; the
    /// last column, per unit of X force.
    acc: Columns<N_COLS>,
    /// X force per unit of each X-only monomial.
    x_only: [f64; N_X_ONLY],
    coeffs: Coeffs<f64>,
    prop: PropellerConstants<f64>,
    propulsion: Propulsion,
    /// Cross-flow stations (the 12th a dummy at x = 0 with zero weight) and strip width.
    strips: Strips,
    dx: f64,
    isa: Isa,
}

/// The force and moment columns of section 6, term by term in the order of auv.rs.
fn force_columns(c: &Coeffs<f64>, k: &Derived<f64>) -> [[f64; 6]; N_MONO] {
    let mut f = [[0.0; 6]; N_MONO];
    let mut set = |mono: usize, row: usize, v: f64| f[mono][row] += v;
    for terms in [
        control_terms,
        surge_terms,
        sway_terms,
        heave_terms,
        roll_terms,
        pitch_terms,
        yaw_terms,
    ] {
        terms(&mut set, c, k);
    }
    f
}

/// The terms of tau1 .. tau6: the control forces.
fn control_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived { r2, r3, r4, .. } = *k;
    set(URDR, X, r3 * c.Xrdr);
    set(UQDS, X, r3 * c.Xqds);
    set(UQDB, X, r3 * c.Xqdb2);
    set(UVDR, X, r2 * c.Xvdr);
    set(UWDS, X, r2 * c.Xwds);
    set(UWDB, X, r2 * c.Xwdb2);
    set(UUDSDS, X, r2 * c.Xdsds);
    set(UUDRDR, X, r2 * c.Xdrdr);
    set(EUQDS, X, r3 * c.Xqdsn);
    set(EUWDS, X, r2 * c.Xwdsn);
    set(EUUDSDS, X, r2 * c.Xdsdsn);
    set(SURGE, X, 1.0);
    set(UUDR, Y, r2 * c.Ydr);
    set(UUDS, Z, r2 * c.Zds);
    set(UUDB, Z, r2 * c.Zdb2);
    set(EUQ, Z, r3 * c.Zqn);
    set(EUW, Z, r2 * c.Zwn);
    set(EUUDS, Z, r2 * c.Zdsn);
    set(EUP, K, r4 * c.Kpn);
    set(UUU, K, r3 * c.Kprop);
    set(UUDB, K, r3 * c.Kdb2);
    set(EUQ, M, r4 * c.Mqn);
    set(EUW, M, r3 * c.Mwn);
    set(EUUDS, M, r3 * c.Mdsn);
    set(UUDS, M, r3 * c.Mds);
    set(UUDB, M, r3 * c.Mdb2);
    set(UU, N, r3 * c.Nprop);
    set(UUDR, N, r3 * c.Ndr);
}

/// The terms of X, surge.
fn surge_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived {
        r2,
        r3,
        r4,
        mp_xg,
        mp_yg,
        mp_zg,
        mp,
        ..
    } = *k;
    let w = c.W;
    set(VR, X, r3 * (mp + c.Xvr));
    set(WQ, X, r3 * (c.Xwq - mp));
    set(VP, X, r3 * c.Xvp);
    set(QQ, X, r4 * (mp_xg + c.Xqq));
    set(RR, X, r4 * (mp_xg + c.Xrr));
    set(PQ, X, -r4 * mp_yg);
    set(PR, X, r4 * (c.Xpr - mp_zg));
    set(PP, X, r4 * c.Xpp);
    set(VV, X, r2 * c.Xvv);
    set(WW, X, r2 * c.Xww);
    set(STH, X, -w); // - (W - B) sin(theta)
    set(BSTH, X, 1.0);
}

/// The terms of Y, sway.
fn sway_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived {
        half_rho,
        r2,
        r3,
        r4,
        ..
    } = *k;
    let m = c.m;
    let w = c.W;
    set(UV, Y, r2 * c.Yv);
    set(VW, Y, r2 * c.Yvw);
    set(UP, Y, r3 * c.Yp);
    set(UR, Y, r3 * c.Yr);
    set(VQ, Y, r3 * c.Yvq);
    set(WP, Y, r3 * c.Ywp);
    set(WR, Y, r3 * c.Ywr);
    set(PQ, Y, r4 * c.Ypq);
    set(QR, Y, r4 * c.Yqr);
    set(CS, Y, w); // + (W - B) cos(theta) sin(phi)
    set(BCS, Y, -1.0);
    // - m (u r - w p + xG p q - yG (p^2 + r^2) + zG q r)
    set(UR, Y, -m);
    set(WP, Y, m);
    set(PQ, Y, -m * c.xG);
    set(PP, Y, m * c.yG);
    set(RR, Y, m * c.yG);
    set(QR, Y, -m * c.zG);
    set(CY, Y, -half_rho);
}

/// The terms of Z, heave.
fn heave_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived {
        half_rho,
        r2,
        r3,
        r4,
        ..
    } = *k;
    let m = c.m;
    let w = c.W;
    set(UW, Z, r2 * c.Zw);
    set(VV, Z, r2 * c.Zvv);
    set(UQ, Z, r3 * c.Zq);
    set(VP, Z, r3 * c.Zvp);
    set(VR, Z, r3 * c.Zvr);
    set(PP, Z, r4 * c.Zpp);
    set(PR, Z, r4 * c.Zpr);
    set(RR, Z, r4 * c.Zrr);
    set(CC, Z, w); // + (W - B) cos(theta) cos(phi)
    set(BCC, Z, -1.0);
    // - m (v p - u q + xG p r + yG q r - zG (p^2 + q^2))
    set(VP, Z, -m);
    set(UQ, Z, m);
    set(PR, Z, -m * c.xG);
    set(QR, Z, -m * c.yG);
    set(PP, Z, m * c.zG);
    set(QQ, Z, m * c.zG);
    set(CZ, Z, half_rho); // + as MSS classic (see crossflow.rs)
}

/// The terms of K, roll.
fn roll_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived { r3, r4, r5, .. } = *k;
    let m = c.m;
    let w = c.W;
    set(UV, K, r3 * c.Kv);
    set(VW, K, r3 * c.Kvw);
    set(UP, K, r4 * c.Kp);
    set(UR, K, r4 * c.Kr);
    set(VQ, K, r4 * c.Kvq);
    set(WP, K, r4 * c.Kwp);
    set(WR, K, r4 * c.Kwr);
    set(PQ, K, r5 * c.Kpq);
    set(QR, K, r5 * c.Kqr);
    set(QR, K, c.Iy - c.Iz);
    set(PR, K, -c.Ixy);
    set(RR, K, -c.Iyz); // - (r^2 - q^2) Iyz
    set(QQ, K, c.Iyz);
    set(PQ, K, c.Ixz);
    // - m (yG (v p - u q) - zG (u r - w p))
    set(VP, K, -m * c.yG);
    set(UQ, K, m * c.yG);
    set(UR, K, m * c.zG);
    set(WP, K, -m * c.zG);
    set(CC, K, c.yG * w); // + (yG W - yB B) cos(phi) cos(theta)
    set(BCC, K, -c.yB);
    set(CS, K, -c.zG * w); // - (zG W - zB B) cos(theta) sin(phi)
    set(BCS, K, c.zB);
}

/// The terms of M, pitch.
fn pitch_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived {
        half_rho,
        r3,
        r4,
        r5,
        ..
    } = *k;
    let m = c.m;
    let w = c.W;
    set(UW, M, r3 * c.Muw);
    set(VV, M, r3 * c.Mvv);
    set(UQ, M, r4 * c.Muq);
    set(VP, M, r4 * c.Mvp);
    set(VR, M, r4 * c.Mvr);
    set(PP, M, r5 * c.Mpp);
    set(PR, M, r5 * c.Mpr);
    set(RR, M, r5 * c.Mrr);
    set(CC, M, -c.xG * w); // - (xG W - xB B) cos(phi) cos(theta)
    set(BCC, M, c.xB);
    set(STH, M, -c.zG * w); // - (zG W - zB B) sin(theta)
    set(BSTH, M, c.zB);
    set(PR, M, c.Iz - c.Ix);
    set(QR, M, c.Ixy);
    set(PQ, M, -c.Iyz);
    set(PP, M, -c.Ixz); // - (p^2 - r^2) Ixz
    set(RR, M, c.Ixz);
    // + m (xG (v p - u q) - zG (w q - v r))
    set(VP, M, m * c.xG);
    set(UQ, M, -m * c.xG);
    set(WQ, M, -m * c.zG);
    set(VR, M, m * c.zG);
    set(CM, M, -half_rho);
}

/// The terms of N, yaw.
fn yaw_terms(set: &mut dyn FnMut(usize, usize, f64), c: &Coeffs<f64>, k: &Derived<f64>) {
    let Derived {
        half_rho,
        r3,
        r4,
        r5,
        ..
    } = *k;
    let m = c.m;
    let w = c.W;
    set(UV, N, r3 * c.Nv);
    set(VW, N, r3 * c.Nvw);
    set(UP, N, r4 * c.Np);
    set(UR, N, r4 * c.Nr);
    set(VQ, N, r4 * c.Nvq);
    set(WP, N, r4 * c.Nwp);
    set(WR, N, r4 * c.Nwr);
    set(PQ, N, r5 * c.Npq);
    set(QR, N, r5 * c.Nqr);
    set(CS, N, c.xG * w); // + (xG W - xB B) sin(phi) cos(theta)
    set(BCS, N, -c.xB);
    set(STH, N, c.yG * w); // + (yG W - yB B) sin(theta)
    set(BSTH, N, -c.yB);
    set(PQ, N, c.Ix - c.Iy);
    set(PP, N, c.Ixy); // + (p^2 - q^2) Ixy
    set(QQ, N, -c.Ixy);
    set(PR, N, c.Iyz);
    set(QR, N, -c.Ixz);
    // - m (xG (u r - w p) - yG (w q - v r))
    set(UR, N, -m * c.xG);
    set(WP, N, m * c.xG);
    set(WQ, N, m * c.yG);
    set(VR, N, -m * c.yG);
    set(CN, N, -half_rho);
}

impl Kernel {
    /// Fold the parameters and the inverse mass matrix `minv`.
    pub fn new(c: &Coeffs<f64>, propulsion: Propulsion, minv: &Matrix6<f64>) -> Self {
        let k = Derived::new(c);
        let forces = force_columns(c, &k);
        let fold = |f: &[f64; 6]| {
            std::array::from_fn::<f64, ROWS, _>(|i| {
                if i < 6 {
                    (0..6).map(|j| minv[(i, j)] * f[j]).sum()
                } else {
                    0.0
                }
            })
        };
        let acc = Columns(std::array::from_fn(|j| {
            if j < N_SHARED {
                fold(&forces[j])
            } else {
                fold(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
            }
        }));
        let x_only = std::array::from_fn(|i| forces[N_SHARED + i][X]);
        let st = k.stations;
        let mut strips = Strips {
            x: [[0.0; 4]; 3],
            weight: [[0.0; 4]; 3],
        };
        for (i, &x) in st.x.iter().enumerate() {
            strips.x[i / 4][i % 4] = x;
            strips.weight[i / 4][i % 4] = 1.0;
        }
        Kernel {
            acc,
            x_only,
            coeffs: *c,
            prop: k.prop,
            propulsion,
            strips,
            dx: st.dx,
            isa: Isa::detect(),
        }
    }

    /// The same kernel on another vector path (tests compare the paths).
    #[cfg(test)]
    pub fn with_isa(mut self, isa: Isa) -> Self {
        self.isa = isa;
        self
    }

    /// The state derivative, as [`super::Model::derivative`] of [`super::AuvModel`].
    pub fn derivative(&self, x: &State<f64>, inp: &Input<f64>) -> Result<State<f64>, ModelError> {
        #[cfg(target_arch = "x86_64")]
        if self.isa == Isa::Avx {
            // SAFETY: Isa::Avx is only chosen when the CPU reports AVX.
            return unsafe { self.derivative_avx(x, inp) };
        }
        self.derivative_body(x, inp)
    }

    /// [`Kernel::derivative`] compiled for AVX as a whole (three-operand instructions, the vector
    /// loops inlined); the same operations, so the same results.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    fn derivative_avx(&self, x: &State<f64>, inp: &Input<f64>) -> Result<State<f64>, ModelError> {
        self.derivative_body(x, inp)
    }

    #[inline(always)]
    fn derivative_body(&self, x: &State<f64>, inp: &Input<f64>) -> Result<State<f64>, ModelError> {
        let (u, v, w, p, q, r) = (x[0], x[1], x[2], x[3], x[4], x[5]);
        let (dr, ds, db, n, b) = (inp[0], inp[1], inp[2] + inp[3], inp[4], inp[5]);
        // A sum is finite only if every term is; the detailed check names the culprit (and
        // finds none if the sum merely overflowed).
        let sum = (((u + v) + (w + p)) + ((q + r) + (x[6] + x[7])))
            + (((x[8] + x[9]) + (x[10] + x[11])) + ((dr + ds) + (db + (n + b))));
        if !sum.is_finite() {
            non_finite(x, inp)?;
        }
        let tr = Trig::from_sin_cos(sin_cos3(self.isa, [x[9], x[10], x[11]]));
        let prop = propeller_with(&self.coeffs, &self.prop, self.propulsion, u, n)?;
        let e = prop.eps;
        let [cy, cz, cm, cn] = self.crossflow(v, w, q, r);
        let (u2, uq, uw) = (u * u, u * q, u * w);
        let (cs, cc) = (tr.cth * tr.sphi, tr.cth * tr.cphi);
        let mut mono = [0.0; N_COLS];
        let mut xo = [0.0; N_X_ONLY];
        mono[UV] = u * v;
        mono[UW] = uw;
        mono[UP] = u * p;
        mono[UQ] = uq;
        mono[UR] = u * r;
        mono[VW] = v * w;
        mono[VP] = v * p;
        mono[VQ] = v * q;
        mono[VR] = v * r;
        mono[WP] = w * p;
        mono[WQ] = w * q;
        mono[WR] = w * r;
        mono[PQ] = p * q;
        mono[PR] = p * r;
        mono[QR] = q * r;
        mono[PP] = p * p;
        mono[QQ] = q * q;
        mono[RR] = r * r;
        mono[VV] = v * v;
        xo[WW - N_SHARED] = w * w;
        mono[UU] = u2;
        mono[UUU] = u * u2;
        mono[STH] = tr.sth;
        mono[CS] = cs;
        mono[CC] = cc;
        mono[BSTH] = b * tr.sth;
        mono[BCS] = b * cs;
        mono[BCC] = b * cc;
        mono[CY] = cy;
        mono[CZ] = cz;
        mono[CM] = cm;
        mono[CN] = cn;
        xo[SURGE - N_SHARED] = prop.surge_force;
        xo[URDR - N_SHARED] = u * r * dr;
        xo[UQDS - N_SHARED] = uq * ds;
        xo[UQDB - N_SHARED] = uq * db;
        xo[UVDR - N_SHARED] = u * v * dr;
        xo[UWDS - N_SHARED] = uw * ds;
        xo[UWDB - N_SHARED] = uw * db;
        xo[UUDSDS - N_SHARED] = u2 * ds * ds;
        xo[UUDRDR - N_SHARED] = u2 * dr * dr;
        xo[EUQDS - N_SHARED] = e * uq * ds;
        xo[EUWDS - N_SHARED] = e * uw * ds;
        xo[EUUDSDS - N_SHARED] = e * u2 * ds * ds;
        mono[UUDR] = u2 * dr;
        mono[UUDS] = u2 * ds;
        mono[UUDB] = u2 * db;
        mono[EUQ] = e * uq;
        mono[EUW] = e * uw;
        mono[EUUDS] = e * u2 * ds;
        mono[EUP] = e * u * p;
        let mut fx = 0.0;
        for (k, m) in self.x_only.iter().zip(&xo) {
            fx += k * m;
        }
        mono[N_SHARED] = fx;
        let acc = matvec(self.isa, &self.acc, &mono);
        let kin = euler_rates([u, v, w, p, q, r], &tr, x[10])?;
        let mut dx = State::zeros();
        for i in 0..6 {
            dx[i] = acc[i];
            dx[i + 6] = kin[i];
        }
        Ok(dx)
    }

    /// Strip sums (C_y, C_z, C_m, C_n) as [`super::crossflow::crossflow_at`].
    #[inline(always)]
    fn crossflow(&self, v: f64, w: f64, q: f64, r: f64) -> [f64; 4] {
        // The whole block is zero on a straight run, as in MSS (the sum is discontinuous there).
        if v == 0.0 && w == 0.0 {
            return [0.0; 4];
        }
        strip_sums(self.isa, &self.strips, v, w, q, r).map(|s| s * self.dx)
    }
}

#[cfg(test)]
mod tests {
    use super::Isa;
    use crate::model::auv::{Input, State};
    use crate::model::{AuvConfig, MassMatrixKind, Model, Propulsion};

    /// A small deterministic generator (no dependency needed for test inputs).
    struct Lcg(u64);
    impl Lcg {
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
        }
    }

    #[test]
    fn the_kernel_agrees_with_the_term_by_term_reference() {
        let mut rng = Lcg(7);
        let mut worst = 0.0f64;
        for (propulsion, mass) in [
            (Propulsion::Bilinear, MassMatrixKind::Exact),
            (Propulsion::Original, MassMatrixKind::Mss),
        ] {
            let mut cfg = AuvConfig {
                propulsion,
                mass_matrix: mass,
                ..AuvConfig::default()
            };
            // Off-centre masses and buoyancy so that every coupling term is exercised.
            for (name, v) in [
                ("xG", 0.05),
                ("yG", -0.02),
                ("xB", 0.03),
                ("yB", 0.01),
                ("zB", -0.02),
            ] {
                cfg.set_number(name, v).unwrap();
            }
            let model = cfg.build().unwrap();
            for case in 0..2000 {
                let mut x = State::from_fn(|i, _| match i {
                    0 => rng.uniform(0.5, 6.0),
                    1..=2 => rng.uniform(-1.0, 1.0),
                    3..=5 => rng.uniform(-0.5, 0.5),
                    6..=8 => rng.uniform(-100.0, 100.0),
                    _ => rng.uniform(-1.5, 1.5),
                });
                if case % 10 == 0 {
                    // Straight runs: the cross-flow block is exactly zero.
                    x[1] = 0.0;
                    x[2] = 0.0;
                }
                let u = Input::from_fn(|i, _| match i {
                    0..=3 => rng.uniform(-0.4, 0.4),
                    4 => rng.uniform(0.0, 150.0),
                    _ => rng.uniform(50000.0, 56000.0),
                });
                let fast = model.derivative(&x, &u).unwrap();
                let reference = model.reference_derivative(&x, &u).unwrap();
                for i in 0..12 {
                    let scale = 1.0 + reference[i].abs();
                    let e = (fast[i] - reference[i]).abs() / scale;
                    worst = worst.max(e);
                    assert!(
                        e < 1e-12,
                        "state {i}: kernel {} reference {} at x = {x:?}, u = {u:?}",
                        fast[i],
                        reference[i]
                    );
                }
            }
        }
        assert!(
            worst > 0.0,
            "the two evaluations should differ by rounding only"
        );
    }

    #[test]
    fn every_vector_path_gives_the_same_bits() {
        let mut cfg = AuvConfig::default();
        cfg.set_number("yG", 0.01).unwrap();
        let model = cfg.build().unwrap();
        let kernel = model.kernel_for_tests();
        let pairs = kernel.clone().with_isa(Isa::Pairs);
        let mut rng = Lcg(11);
        for _ in 0..2000 {
            let x = State::from_fn(|i, _| match i {
                0 => rng.uniform(-1.0, 6.0),
                9..=11 => rng.uniform(-7.0, 7.0),
                _ => rng.uniform(-1.0, 1.0),
            });
            let u = Input::from_fn(|i, _| match i {
                4 => rng.uniform(-150.0, 150.0),
                5 => rng.uniform(50000.0, 56000.0),
                _ => rng.uniform(-0.4, 0.4),
            });
            let (a, b) = (kernel.derivative(&x, &u), pairs.derivative(&x, &u));
            match (a, b) {
                (Ok(a), Ok(b)) => {
                    for i in 0..12 {
                        assert_eq!(a[i].to_bits(), b[i].to_bits(), "state {i} at {x:?} {u:?}");
                    }
                }
                (a, b) => assert_eq!(a.is_err(), b.is_err()),
            }
        }
    }

    #[test]
    fn the_x_only_monomials_enter_no_other_row() {
        let mut c = crate::model::params::Coeffs::default();
        // Every coefficient non-zero, so that no entry is zero by accident of the defaults.
        c = c.map(|_, v| if v == 0.0 { 0.125 } else { v });
        let f = super::force_columns(&c, &super::Derived::new(&c));
        for (j, col) in f.iter().enumerate().skip(super::N_SHARED) {
            let others = col[1..].iter().any(|&v| v != 0.0);
            assert!(!others && col[0] != 0.0, "monomial {j}: {col:?}");
        }
    }

    #[test]
    fn the_kernel_names_a_non_finite_input_as_the_reference_does() {
        let model = AuvConfig::default().build().unwrap();
        let mut x = State::zeros();
        x[0] = 2.0;
        let mut u = Input::zeros();
        u[5] = 53400.0;
        u[1] = f64::NAN;
        let fast = model.derivative(&x, &u).unwrap_err().to_string();
        let reference = model.reference_derivative(&x, &u).unwrap_err().to_string();
        assert_eq!(fast, reference);
        assert!(fast.contains("delta_s"), "{fast}");
    }
}
