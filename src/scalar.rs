//! The scalar type every numeric layer is generic over: `f64` for plain runs, dual numbers
//! (num-dual) for exact Jacobians and parameter sensitivities through the same code.

use num_dual::DualNum;

/// A real number, or a dual number whose real part is an `f64`.
///
/// Branches (saturation, sign tests, guards) are taken on the real part, so a dual number follows
/// the same path as the `f64` it extends and carries the derivative of that path.
pub trait Scalar: DualNum<Primitive = f64> + Copy + nalgebra::Scalar {
    /// The real part.
    fn val(&self) -> f64 {
        self.re()
    }
    /// A constant (zero derivative part).
    fn cst(v: f64) -> Self {
        Self::from(v)
    }
}

impl<T: DualNum<Primitive = f64> + Copy + nalgebra::Scalar> Scalar for T {}

/// (sin a, cos a) with the same bits on every platform: the kernel's own polynomial
/// (model/simd.rs) on the real part, and for a first-order dual number its
/// derivative part times cos and -sin (libm's sin and cos differ in the last bit between
/// glibc, macOS and Windows, and would make the trim's Jacobians differ with them).
pub fn sin_cos<T: Scalar>(a: T) -> (T, T) {
    let x = a.val();
    let (s, c) = crate::trig::sin_cos(x);
    let d = a - T::cst(x);
    (T::cst(s) + d * c, T::cst(c) - d * s)
}

/// exp with the same bits on every platform (the `libm` crate's, where glibc, macOS, Windows
/// and the browser's differ in the last bit), and for a dual number its derivative part.
pub fn exp<T: Scalar>(a: T) -> T {
    let x = a.val();
    let e = libm::exp(x);
    T::cst(e) + (a - T::cst(x)) * e
}

/// The natural logarithm, as [`exp`]: the same bits everywhere, the derivative part 1/x.
pub fn ln<T: Scalar>(a: T) -> T {
    let x = a.val();
    T::cst(libm::log(x)) + (a - T::cst(x)) * (1.0 / x)
}

/// atan2(y, x), as [`exp`]: the same bits everywhere, the derivative part
/// (x dy - y dx) / (x^2 + y^2) (none at the origin, where the angle has no derivative).
pub fn atan2<T: Scalar>(y: T, x: T) -> T {
    let (yv, xv) = (y.val(), x.val());
    let v = T::cst(libm::atan2(yv, xv));
    let r2 = xv * xv + yv * yv;
    if r2 == 0.0 {
        return v;
    }
    v + ((y - T::cst(yv)) * xv - (x - T::cst(xv)) * yv) * (1.0 / r2)
}

/// MATLAB's sign: -1, 0 or +1 (0 for 0), taken on the real part.
pub fn sign_of(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Clamp to `[lo, hi]` on the real part; a clamped value is a constant.
pub fn clamp<T: Scalar>(v: T, lo: f64, hi: f64) -> T {
    if v.val() > hi {
        T::cst(hi)
    } else if v.val() < lo {
        T::cst(lo)
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual64, DualNum};

    /// The platform-independent functions carry the same derivative parts as num-dual's own,
    /// and the real parts are libm's.
    #[test]
    fn exp_ln_atan2_match_num_dual_to_rounding() {
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0);
        for &(x, dx) in &[(-3.2, 0.7), (-0.01, -2.0), (0.4, 1.0), (2.5, 0.3)] {
            let d = Dual64::new(x, dx);
            let (a, b) = (exp(d), d.exp());
            assert!(
                close(a.re, b.re) && close(a.eps, b.eps),
                "exp({x}): {a} vs {b}"
            );
            assert_eq!(exp(x), libm::exp(x));
            let p = Dual64::new(x.abs() + 0.1, dx);
            let (a, b) = (ln(p), p.ln());
            assert!(close(a.re, b.re) && close(a.eps, b.eps), "ln: {a} vs {b}");
            for &(y, dy) in &[(0.3, -0.4), (-1.5, 0.2), (0.0, 1.0)] {
                let yd = Dual64::new(y, dy);
                let (a, b) = (atan2(yd, d), yd.atan2(d));
                assert!(
                    close(a.re, b.re) && close(a.eps, b.eps),
                    "atan2({y}, {x}): {a} vs {b}"
                );
            }
        }
        // At the origin the angle is 0 and has no derivative part (no NaN).
        let z = atan2(Dual64::new(0.0, 1.0), Dual64::new(0.0, 1.0));
        assert_eq!((z.re, z.eps), (0.0, 0.0));
        assert_eq!(atan2(0.0, 0.0), 0.0);
    }
}
