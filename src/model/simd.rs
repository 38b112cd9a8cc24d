//! Two f64 lanes for the f64 kernel: SSE2 on x86-64 (part of every x86-64 CPU, so the FMU
//! binaries still run anywhere), a plain pair elsewhere. Each lane is computed exactly as the
//! scalar expression would be (no fused multiply-add), so results do not depend on the CPU.

use std::ops::{Add, Mul, Sub};

// SAFETY (every `unsafe` below): the intrinsics need SSE2 only, which this module is compiled
// for (cfg target_feature = "sse2", always true on x86-64); none touches memory.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
mod imp {
    use std::arch::x86_64::*;

    #[derive(Clone, Copy, Debug)]
    pub struct F2(__m128d);

    impl F2 {
        #[inline(always)]
        pub fn new(lo: f64, hi: f64) -> Self {
            F2(unsafe { _mm_set_pd(hi, lo) })
        }
        #[inline(always)]
        pub fn splat(v: f64) -> Self {
            F2(unsafe { _mm_set1_pd(v) })
        }
        #[inline(always)]
        pub fn add(self, o: Self) -> Self {
            F2(unsafe { _mm_add_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn sub(self, o: Self) -> Self {
            F2(unsafe { _mm_sub_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn mul(self, o: Self) -> Self {
            F2(unsafe { _mm_mul_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn div(self, o: Self) -> Self {
            F2(unsafe { _mm_div_pd(self.0, o.0) })
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F2(unsafe { _mm_sqrt_pd(self.0) })
        }
        /// 1 in the lanes that are not > 0, 0 elsewhere.
        #[inline(always)]
        pub fn one_where_not_positive(self) -> Self {
            // SAFETY: see the module.
            unsafe {
                let not_pos = _mm_cmpngt_pd(self.0, _mm_setzero_pd());
                F2(_mm_and_pd(not_pos, _mm_set1_pd(1.0)))
            }
        }
        #[inline(always)]
        pub fn lanes(self) -> [f64; 2] {
            // SAFETY: see the module.
            unsafe {
                [
                    _mm_cvtsd_f64(self.0),
                    _mm_cvtsd_f64(_mm_unpackhi_pd(self.0, self.0)),
                ]
            }
        }
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
mod imp {
    #[derive(Clone, Copy, Debug)]
    pub struct F2([f64; 2]);

    impl F2 {
        #[inline(always)]
        pub fn new(lo: f64, hi: f64) -> Self {
            F2([lo, hi])
        }
        #[inline(always)]
        pub fn splat(v: f64) -> Self {
            F2([v, v])
        }
        #[inline(always)]
        pub fn add(self, o: Self) -> Self {
            F2([self.0[0] + o.0[0], self.0[1] + o.0[1]])
        }
        #[inline(always)]
        pub fn sub(self, o: Self) -> Self {
            F2([self.0[0] - o.0[0], self.0[1] - o.0[1]])
        }
        #[inline(always)]
        pub fn mul(self, o: Self) -> Self {
            F2([self.0[0] * o.0[0], self.0[1] * o.0[1]])
        }
        #[inline(always)]
        pub fn div(self, o: Self) -> Self {
            F2([self.0[0] / o.0[0], self.0[1] / o.0[1]])
        }
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F2([self.0[0].sqrt(), self.0[1].sqrt()])
        }
        #[inline(always)]
        pub fn one_where_not_positive(self) -> Self {
            let f = |v: f64| if v > 0.0 { 0.0 } else { 1.0 };
            F2([f(self.0[0]), f(self.0[1])])
        }
        #[inline(always)]
        pub fn lanes(self) -> [f64; 2] {
            self.0
        }
    }
}

pub use imp::F2;

impl F2 {
    /// Lane 0 plus lane 1.
    #[inline(always)]
    pub fn sum(self) -> f64 {
        let [a, b] = self.lanes();
        a + b
    }
}

impl Add for F2 {
    type Output = F2;
    #[inline(always)]
    fn add(self, o: F2) -> F2 {
        F2::add(self, o)
    }
}

impl Sub for F2 {
    type Output = F2;
    #[inline(always)]
    fn sub(self, o: F2) -> F2 {
        F2::sub(self, o)
    }
}

impl Mul for F2 {
    type Output = F2;
    #[inline(always)]
    fn mul(self, o: F2) -> F2 {
        F2::mul(self, o)
    }
}

impl std::ops::Div for F2 {
    type Output = F2;
    #[inline(always)]
    fn div(self, o: F2) -> F2 {
        F2::div(self, o)
    }
}

#[cfg(test)]
mod tests {
    use super::F2;

    #[test]
    fn lanes_compute_as_scalars() {
        let a = F2::new(2.0, -3.0);
        let b = F2::new(0.5, 4.0);
        assert_eq!((a + b).lanes(), [2.5, 1.0]);
        assert_eq!((a - b).lanes(), [1.5, -7.0]);
        assert_eq!((a * b).lanes(), [1.0, -12.0]);
        assert_eq!((a / b).lanes(), [4.0, -0.75]);
        assert_eq!(F2::new(9.0, 2.0).sqrt().lanes(), [3.0, 2f64.sqrt()]);
        assert_eq!(
            F2::new(0.0, 1e-300).one_where_not_positive().lanes(),
            [1.0, 0.0]
        );
        assert_eq!(
            F2::new(-1.0, f64::NAN).one_where_not_positive().lanes(),
            [1.0, 1.0]
        );
        assert_eq!(F2::splat(1.5).sum(), 3.0);
    }
}
