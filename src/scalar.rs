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
