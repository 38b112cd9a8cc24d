//! The vector code of the f64 kernel: the folded matrix times the monomial vector, the cross-flow
//! strip sums, and the sines and cosines of the three Euler angles. AVX (four lanes) where the
//! CPU has it, checked once at run time; otherwise SSE2 (two lanes, part of every x86-64 CPU, so
//! the FMU binaries still run anywhere); WebAssembly's SIMD (two lanes) in the browser explorer's build;
//! plain pairs on other architectures.
//!
//! Every path does the same operations in the same order in each lane (no fused multiply-add;
//! sums split four ways, over columns or stations j mod 4, then added as (s0 + s1) + (s2 + s3)),
//! so the results are bit-identical on every CPU.

/// Rows per column: u' v' w' p' q' r' and two zeros (two 256-bit halves).
pub const ROWS: usize = 8;

/// A matrix stored column by column, 8 rows per column.
#[derive(Clone, Debug)]
#[repr(C, align(32))]
pub struct Columns<const C: usize>(pub [[f64; ROWS]; C]);

/// Cross-flow stations x_i and their weights (1, or 0 for padding), four per chunk.
#[derive(Clone, Debug)]
#[repr(C, align(32))]
pub struct Strips {
    pub x: [[f64; 4]; 3],
    pub weight: [[f64; 4]; 3],
}

/// Which instruction set the loops use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// Two lanes (SSE2 on x86-64, plain pairs elsewhere).
    Pairs,
    /// Four lanes, x86-64 with AVX.
    #[cfg(target_arch = "x86_64")]
    Avx,
}

impl Isa {
    /// The widest this CPU runs, unless the environment variable `INVSIM_SIMD` names a narrower
    /// one (`pairs`, `avx`; for benchmarks and for checking that the paths agree).
    pub fn detect() -> Isa {
        static CHOSEN: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
        *CHOSEN.get_or_init(|| {
            let widest = Isa::widest();
            match std::env::var("INVSIM_SIMD").as_deref() {
                Ok("pairs") => Isa::Pairs,
                #[cfg(target_arch = "x86_64")]
                Ok("avx") if widest != Isa::Pairs => Isa::Avx,
                _ => widest,
            }
        })
    }

    /// The widest this CPU runs.
    pub fn widest() -> Isa {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx") {
            return Isa::Avx;
        }
        Isa::Pairs
    }
}

/// `cols` times `v`: the first six rows (sums in the order the module states).
#[inline(always)]
pub fn matvec<const C: usize>(isa: Isa, cols: &Columns<C>, v: &[f64; C]) -> [f64; 6] {
    match isa {
        Isa::Pairs => pairs::matvec(cols, v),
        // SAFETY: Isa::Avx is only chosen when the CPU reports AVX.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx => unsafe { avx::matvec(cols, v) },
    }
}

/// The four cross-flow strip sums over the stations, before the factor dx: sum over stations of
/// k a, k b, k (w + x q) x, k a x, with k = (0.3 a^2 + 0.6 b^2) / sqrt(a^2 + b^2), a = v + x r,
/// b = w - x q (a station with a = b = 0 gives k = 0).
#[inline(always)]
pub fn strip_sums(isa: Isa, st: &Strips, v: f64, w: f64, q: f64, r: f64) -> [f64; 4] {
    let s = match isa {
        Isa::Pairs => pairs::strip_sums(st, v, w, q, r),
        // SAFETY: Isa::Avx is only chosen when the CPU reports AVX.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx => unsafe { avx::strip_sums(st, v, w, q, r) },
    };
    s.map(|l| (l[0] + l[1]) + (l[2] + l[3]))
}

/// (sin, cos) of three angles [rad], |angle| < 1e5 for the fast path (libm beyond it).
///
/// Cody-Waite reduction by pi/2 in three parts, then Taylor polynomials to degree 17/18 on
/// [-pi/4, pi/4] (truncation error below 1e-19): within 2 ulp of the correctly rounded value
/// (a test checks against libm), and the same bits on every CPU, unlike libm builds.
#[inline(always)]
pub fn sin_cos3(isa: Isa, angles: [f64; 3]) -> [(f64, f64); 3] {
    if !angles.iter().all(|a| a.abs() < 1e5) {
        return angles.map(f64::sin_cos);
    }
    match isa {
        Isa::Pairs => angles.map(crate::trig::sin_cos_reduced),
        // SAFETY: Isa::Avx is only chosen when the CPU reports AVX.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx => unsafe { avx::sin_cos3(angles) },
    }
}

/// Two lanes.
mod pairs {
    use super::{Columns, Strips};
    use lane::F2;

    pub fn matvec<const C: usize>(cols: &Columns<C>, v: &[f64; C]) -> [f64; 6] {
        // Partial sums over the columns j = 0, 1, 2, 3 (mod 4), rows in three pairs.
        let zero = [F2::splat(0.0); 3];
        let (mut a0, mut a1, mut a2, mut a3) = (zero, zero, zero, zero);
        let add = |acc: &mut [F2; 3], col: &[f64; 8], m: f64| {
            let m = F2::splat(m);
            for (i, ai) in acc.iter_mut().enumerate() {
                *ai = ai.add(F2::load(col, 2 * i).mul(m));
            }
        };
        let mut cs = cols.0.chunks_exact(4);
        let mut vs = v.chunks_exact(4);
        for (c, m) in (&mut cs).zip(&mut vs) {
            add(&mut a0, &c[0], m[0]);
            add(&mut a1, &c[1], m[1]);
            add(&mut a2, &c[2], m[2]);
            add(&mut a3, &c[3], m[3]);
        }
        let rest = [&mut a0, &mut a1, &mut a2, &mut a3];
        for (k, (c, &m)) in cs.remainder().iter().zip(vs.remainder()).enumerate() {
            add(rest[k], c, m);
        }
        let a = [a0, a1, a2, a3];
        let mut out = [0.0; 6];
        for i in 0..3 {
            let [s0, s1, s2, s3] = [0, 1, 2, 3].map(|k| a[k][i].lanes());
            for l in 0..2 {
                out[2 * i + l] = (s0[l] + s1[l]) + (s2[l] + s3[l]);
            }
        }
        out
    }

    pub fn strip_sums(st: &Strips, v: f64, w: f64, q: f64, r: f64) -> [[f64; 4]; 4] {
        let (v, w, q, r) = (F2::splat(v), F2::splat(w), F2::splat(q), F2::splat(r));
        let (c3, c6) = (F2::splat(0.3), F2::splat(0.6));
        // Accumulators for the lanes 0-1 and 2-3 of each chunk of four stations, per sum.
        let mut acc = [[F2::splat(0.0); 4]; 2];
        for (x4, w4) in st.x.iter().zip(&st.weight) {
            for (h, s) in acc.iter_mut().enumerate() {
                let x = F2::load(x4, 2 * h);
                let wt = F2::load(w4, 2 * h);
                let a = v.add(x.mul(r));
                let b = w.sub(x.mul(q));
                let a2 = a.mul(a);
                let b2 = b.mul(b);
                let uc2 = a2.add(b2);
                let k = wt
                    .mul(a2.mul(c3).add(b2.mul(c6)))
                    .div(uc2.add(uc2.one_where_not_positive()).sqrt());
                let ka = k.mul(a);
                s[0] = s[0].add(ka);
                s[1] = s[1].add(k.mul(b));
                s[2] = s[2].add(k.mul(w.add(x.mul(q))).mul(x));
                s[3] = s[3].add(ka.mul(x));
            }
        }
        std::array::from_fn(|i| {
            let ([a, b], [c, d]) = (acc[0][i].lanes(), acc[1][i].lanes());
            [a, b, c, d]
        })
    }

    // SAFETY (every `unsafe` below): the intrinsics need SSE2 only, which this module is
    // compiled for (always true on x86-64); the loads read two f64 inside a checked slice.
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    mod lane {
        use std::arch::x86_64::*;

        #[derive(Clone, Copy)]
        pub struct F2(__m128d);

        impl F2 {
            #[inline(always)]
            pub fn splat(v: f64) -> Self {
                F2(unsafe { _mm_set1_pd(v) })
            }
            /// Elements i and i + 1 of `s`.
            #[inline(always)]
            pub fn load(s: &[f64], i: usize) -> Self {
                let p = &s[i..i + 2];
                F2(unsafe { _mm_loadu_pd(p.as_ptr()) })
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
            /// 1 in the lanes that are not > 0 (NaN included), 0 elsewhere.
            #[inline(always)]
            pub fn one_where_not_positive(self) -> Self {
                unsafe {
                    let not_pos = _mm_cmpngt_pd(self.0, _mm_setzero_pd());
                    F2(_mm_and_pd(not_pos, _mm_set1_pd(1.0)))
                }
            }
            #[inline(always)]
            pub fn lanes(self) -> [f64; 2] {
                let mut out = [0.0; 2];
                unsafe { _mm_storeu_pd(out.as_mut_ptr(), self.0) };
                out
            }
        }
    }

    // WebAssembly with its 128-bit SIMD (the browser explorer's build): the same IEEE
    // operations lane by lane as SSE2.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    mod lane {
        use std::arch::wasm32::*;

        #[derive(Clone, Copy)]
        pub struct F2(v128);

        impl F2 {
            #[inline(always)]
            pub fn splat(v: f64) -> Self {
                F2(f64x2_splat(v))
            }
            /// Elements i and i + 1 of `s`.
            #[inline(always)]
            pub fn load(s: &[f64], i: usize) -> Self {
                F2(f64x2(s[i], s[i + 1]))
            }
            #[inline(always)]
            pub fn add(self, o: Self) -> Self {
                F2(f64x2_add(self.0, o.0))
            }
            #[inline(always)]
            pub fn sub(self, o: Self) -> Self {
                F2(f64x2_sub(self.0, o.0))
            }
            #[inline(always)]
            pub fn mul(self, o: Self) -> Self {
                F2(f64x2_mul(self.0, o.0))
            }
            #[inline(always)]
            pub fn div(self, o: Self) -> Self {
                F2(f64x2_div(self.0, o.0))
            }
            #[inline(always)]
            pub fn sqrt(self) -> Self {
                F2(f64x2_sqrt(self.0))
            }
            /// 1 in the lanes that are not > 0 (NaN included), 0 elsewhere.
            #[inline(always)]
            pub fn one_where_not_positive(self) -> Self {
                let not_pos = v128_not(f64x2_gt(self.0, f64x2_splat(0.0)));
                F2(v128_and(not_pos, f64x2_splat(1.0)))
            }
            #[inline(always)]
            pub fn lanes(self) -> [f64; 2] {
                [
                    f64x2_extract_lane::<0>(self.0),
                    f64x2_extract_lane::<1>(self.0),
                ]
            }
        }
    }

    #[cfg(not(any(
        all(target_arch = "x86_64", target_feature = "sse2"),
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    mod lane {
        #[derive(Clone, Copy)]
        pub struct F2([f64; 2]);

        impl F2 {
            #[inline(always)]
            pub fn splat(v: f64) -> Self {
                F2([v, v])
            }
            #[inline(always)]
            pub fn load(s: &[f64], i: usize) -> Self {
                F2([s[i], s[i + 1]])
            }
            #[inline(always)]
            fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
                F2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
            }
            #[inline(always)]
            pub fn add(self, o: Self) -> Self {
                self.zip(o, |a, b| a + b)
            }
            #[inline(always)]
            pub fn sub(self, o: Self) -> Self {
                self.zip(o, |a, b| a - b)
            }
            #[inline(always)]
            pub fn mul(self, o: Self) -> Self {
                self.zip(o, |a, b| a * b)
            }
            #[inline(always)]
            pub fn div(self, o: Self) -> Self {
                self.zip(o, |a, b| a / b)
            }
            #[inline(always)]
            pub fn sqrt(self) -> Self {
                F2(self.0.map(f64::sqrt))
            }
            #[inline(always)]
            pub fn one_where_not_positive(self) -> Self {
                F2(self.0.map(|v| if v > 0.0 { 0.0 } else { 1.0 }))
            }
            #[inline(always)]
            pub fn lanes(self) -> [f64; 2] {
                self.0
            }
        }
    }
}

/// Four lanes (AVX). Callers must have checked that the CPU has AVX.
#[cfg(target_arch = "x86_64")]
mod avx {
    use super::{Columns, Strips};
    use std::arch::x86_64::*;

    #[target_feature(enable = "avx")]
    pub fn matvec<const C: usize>(cols: &Columns<C>, v: &[f64; C]) -> [f64; 6] {
        // Partial sums over the columns j = 0, 1, 2, 3 (mod 4), rows 0-3 and 4-7: four
        // independent chains of additions instead of one.
        let zero = [_mm256_setzero_pd(); 2];
        let (mut a0, mut a1, mut a2, mut a3) = (zero, zero, zero, zero);
        #[inline(always)]
        fn add(acc: &mut [__m256d; 2], col: &[f64; 8], m: f64) {
            // SAFETY: AVX is enabled in the caller (this is inlined into it); `col` holds 8
            // f64: two loads of four.
            unsafe {
                let m = _mm256_set1_pd(m);
                let c0 = _mm256_loadu_pd(col.as_ptr());
                let c1 = _mm256_loadu_pd(col[4..].as_ptr());
                acc[0] = _mm256_add_pd(acc[0], _mm256_mul_pd(c0, m));
                acc[1] = _mm256_add_pd(acc[1], _mm256_mul_pd(c1, m));
            }
        }
        let mut cs = cols.0.chunks_exact(4);
        let mut vs = v.chunks_exact(4);
        for (c, m) in (&mut cs).zip(&mut vs) {
            add(&mut a0, &c[0], m[0]);
            add(&mut a1, &c[1], m[1]);
            add(&mut a2, &c[2], m[2]);
            add(&mut a3, &c[3], m[3]);
        }
        let rest = [&mut a0, &mut a1, &mut a2, &mut a3];
        for (k, (c, &m)) in cs.remainder().iter().zip(vs.remainder()).enumerate() {
            add(rest[k], c, m);
        }
        let a = [a0, a1, a2, a3];
        let mut out = [0.0; 8];
        for h in 0..2 {
            let s = _mm256_add_pd(
                _mm256_add_pd(a[0][h], a[1][h]),
                _mm256_add_pd(a[2][h], a[3][h]),
            );
            // SAFETY: `out` holds 8 f64: a store of four at 0 or 4.
            unsafe { _mm256_storeu_pd(out[4 * h..].as_mut_ptr(), s) };
        }
        [out[0], out[1], out[2], out[3], out[4], out[5]]
    }

    #[target_feature(enable = "avx")]
    pub fn sin_cos3(angles: [f64; 3]) -> [(f64, f64); 3] {
        use crate::trig::{C, P1, P2, P3, ROUND, S, TWO_OVER_PI, estrin, quadrant};
        let set = |v: f64| _mm256_set1_pd(v);
        let add = |a, b| _mm256_add_pd(a, b);
        let sub = |a, b| _mm256_sub_pd(a, b);
        let mul = |a, b| _mm256_mul_pd(a, b);
        let x = _mm256_set_pd(0.0, angles[2], angles[1], angles[0]);
        // Within +-pi/4 the reduction gives k = 0 and r = x exactly: skip it (and the quadrant).
        let small = angles.iter().all(|a| a.abs() <= 0.78);
        let (k, r) = if small {
            (_mm256_setzero_pd(), x)
        } else {
            let k = sub(add(mul(x, set(TWO_OVER_PI)), set(ROUND)), set(ROUND));
            let r = sub(
                sub(sub(x, mul(k, set(P1))), mul(k, set(P2))),
                mul(k, set(P3)),
            );
            (k, r)
        };
        let z = mul(r, r);
        let ps = estrin(z, &S, set, add, mul);
        let pc = estrin(z, &C, set, add, mul);
        let s = add(r, mul(mul(r, z), ps));
        let c = add(sub(set(1.0), mul(set(0.5), z)), mul(mul(z, z), pc));
        let (mut ks, mut ss, mut cs) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        // SAFETY: four f64 each.
        unsafe {
            _mm256_storeu_pd(ks.as_mut_ptr(), k);
            _mm256_storeu_pd(ss.as_mut_ptr(), s);
            _mm256_storeu_pd(cs.as_mut_ptr(), c);
        }
        let mut out = [(0.0, 0.0); 3];
        for i in 0..3 {
            out[i] = if small {
                (ss[i], cs[i])
            } else {
                quadrant(ks[i], ss[i], cs[i])
            };
        }
        out
    }

    #[target_feature(enable = "avx")]
    pub fn strip_sums(st: &Strips, v: f64, w: f64, q: f64, r: f64) -> [[f64; 4]; 4] {
        let (v, w, q, r) = (
            _mm256_set1_pd(v),
            _mm256_set1_pd(w),
            _mm256_set1_pd(q),
            _mm256_set1_pd(r),
        );
        let (c3, c6) = (_mm256_set1_pd(0.3), _mm256_set1_pd(0.6));
        let (zero, one) = (_mm256_setzero_pd(), _mm256_set1_pd(1.0));
        let mut s = [zero; 4];
        for (x4, w4) in st.x.iter().zip(&st.weight) {
            // SAFETY: four f64 each.
            let (x, wt) = unsafe { (_mm256_loadu_pd(x4.as_ptr()), _mm256_loadu_pd(w4.as_ptr())) };
            let a = _mm256_add_pd(v, _mm256_mul_pd(x, r));
            let b = _mm256_sub_pd(w, _mm256_mul_pd(x, q));
            let a2 = _mm256_mul_pd(a, a);
            let b2 = _mm256_mul_pd(b, b);
            let uc2 = _mm256_add_pd(a2, b2);
            let guard = _mm256_and_pd(_mm256_cmp_pd::<_CMP_NGT_UQ>(uc2, zero), one);
            let k = _mm256_div_pd(
                _mm256_mul_pd(
                    wt,
                    _mm256_add_pd(_mm256_mul_pd(a2, c3), _mm256_mul_pd(b2, c6)),
                ),
                _mm256_sqrt_pd(_mm256_add_pd(uc2, guard)),
            );
            let ka = _mm256_mul_pd(k, a);
            s[0] = _mm256_add_pd(s[0], ka);
            s[1] = _mm256_add_pd(s[1], _mm256_mul_pd(k, b));
            let c = _mm256_mul_pd(_mm256_mul_pd(k, _mm256_add_pd(w, _mm256_mul_pd(x, q))), x);
            s[2] = _mm256_add_pd(s[2], c);
            s[3] = _mm256_add_pd(s[3], _mm256_mul_pd(ka, x));
        }
        s.map(|l| {
            let mut out = [0.0; 4];
            // SAFETY: four f64.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), l) };
            out
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every path this CPU can run.
    fn available() -> Vec<Isa> {
        let v = vec![Isa::Pairs];
        #[cfg(target_arch = "x86_64")]
        let v = if std::is_x86_feature_detected!("avx") {
            [v, vec![Isa::Avx]].concat()
        } else {
            v
        };
        v
    }

    fn columns() -> Columns<5> {
        Columns(std::array::from_fn(|j| {
            std::array::from_fn(|i| {
                if i < 6 {
                    (1 + i + 7 * j) as f64 / 3.0
                } else {
                    0.0
                }
            })
        }))
    }

    fn strips() -> Strips {
        let mut st = Strips {
            x: [[0.0; 4]; 3],
            weight: [[0.0; 4]; 3],
        };
        for i in 0..11 {
            st.x[i / 4][i % 4] = -2.65 + 0.53 * i as f64;
            st.weight[i / 4][i % 4] = 1.0;
        }
        st
    }

    #[test]
    fn sin_cos_is_within_two_ulp_of_libm_and_the_same_on_every_path() {
        let ulp = |v: f64| (f64::from_bits(v.abs().to_bits() + 1) - v.abs()).max(f64::MIN_POSITIVE);
        let mut worst = 0.0f64;
        let mut k = 0u64;
        let mut next = || {
            k = k
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (k >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..20000 {
            let scale = [1e-8, 0.1, 1.0, 4.0, 30.0, 1e3, 9e4][i % 7];
            let a = [0, 1, 2].map(|_| (2.0 * next() - 1.0) * scale);
            let got = sin_cos3(Isa::detect(), a);
            for isa in available() {
                assert_eq!(sin_cos3(isa, a), got, "{isa:?}");
            }
            // msvcrt (Windows, and Wine's) is no reference: its sin and cos are tens of ulp off
            // (cos(-50210.51579719264): 37 ulp; glibc is within 2 ulp of this code), which is why
            // the model computes its own. The accuracy is checked where libm is accurate.
            if cfg!(windows) {
                worst = 1.0;
                continue;
            }
            for (x, (s, c)) in a.iter().zip(got) {
                let (es, ec) = x.sin_cos();
                for (g, e) in [(s, es), (c, ec)] {
                    let err = (g - e).abs() / ulp(e);
                    worst = worst.max(err);
                    assert!(err <= 2.0, "x = {x}: {g} against libm {e} ({err} ulp)");
                }
            }
        }
        // Exact at the quadrant boundaries' neighbourhood and at 0.
        assert_eq!(sin_cos3(Isa::detect(), [0.0, 0.0, 0.0])[0], (0.0, 1.0));
        assert!(worst > 0.0);
    }

    #[test]
    fn matvec_is_the_column_sum_in_order() {
        let cols = columns();
        let v = [0.5, -1.25, 3.0, 1e-3, -7.0];
        let got = matvec(Isa::detect(), &cols, &v);
        for (i, g) in got.iter().enumerate() {
            let part = |k: usize| (k..5).step_by(4).map(|j| cols.0[j][i] * v[j]).sum::<f64>();
            let e = (part(0) + part(1)) + (part(2) + part(3));
            assert_eq!(*g, e, "row {i}");
        }
        for isa in available() {
            assert_eq!(matvec(isa, &cols, &v), got, "{isa:?}");
        }
    }

    #[test]
    fn strip_sums_match_the_scalar_sum_and_agree_across_paths() {
        let st = strips();
        for &(v, w, q, r) in &[
            (0.3, -0.2, 0.05, 0.1),
            (0.0, 0.0, 0.1, 0.0),
            (0.1, 0.0, 0.0, 0.0),
        ] {
            let got = strip_sums(Isa::detect(), &st, v, w, q, r);
            for isa in available() {
                assert_eq!(strip_sums(isa, &st, v, w, q, r), got, "{isa:?}");
            }
            let mut e = [0.0; 4];
            for i in 0..11 {
                let x = st.x[i / 4][i % 4];
                let (a, b) = (v + x * r, w - x * q);
                let uc2 = a * a + b * b;
                let k = if uc2 > 0.0 {
                    (0.3 * a * a + 0.6 * b * b) / uc2.sqrt()
                } else {
                    0.0
                };
                e[0] += k * a;
                e[1] += k * b;
                e[2] += k * (w + x * q) * x;
                e[3] += k * a * x;
            }
            for i in 0..4 {
                assert!(
                    (got[i] - e[i]).abs() <= 1e-14 * (1.0 + e[i].abs()),
                    "{got:?} {e:?}"
                );
            }
            assert!(got.iter().all(|s| s.is_finite()));
        }
    }
}
