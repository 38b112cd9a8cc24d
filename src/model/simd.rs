//! The two vector loops of the f64 kernel: the folded matrix times the monomial vector, and the
//! cross-flow strip sums. AVX (four lanes) where the CPU has it, checked once at run time;
//! otherwise SSE2 (two lanes, part of every x86-64 CPU, so the FMU binaries still run anywhere);
//! plain pairs on other architectures.
//!
//! Every path does the same operations in the same order in each lane (no fused multiply-add,
//! the strip sums split four ways, then added as (s0 + s1) + (s2 + s3)), so the results are
//! bit-identical on every CPU.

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
    /// The widest this CPU runs.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx") {
            return Isa::Avx;
        }
        Isa::Pairs
    }
}

/// `cols` times `v`: the first six rows.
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
pub fn strip_sums(isa: Isa, st: &Strips, v: f64, w: f64, q: f64, r: f64) -> [f64; 4] {
    let s = match isa {
        Isa::Pairs => pairs::strip_sums(st, v, w, q, r),
        // SAFETY: Isa::Avx is only chosen when the CPU reports AVX.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx => unsafe { avx::strip_sums(st, v, w, q, r) },
    };
    s.map(|l| (l[0] + l[1]) + (l[2] + l[3]))
}

/// Two lanes.
mod pairs {
    use super::{Columns, Strips};
    use lane::F2;

    pub fn matvec<const C: usize>(cols: &Columns<C>, v: &[f64; C]) -> [f64; 6] {
        let mut a = [F2::splat(0.0); 3];
        for (col, &m) in cols.0.iter().zip(v) {
            let m = F2::splat(m);
            for (i, ai) in a.iter_mut().enumerate() {
                *ai = ai.add(F2::load(col, 2 * i).mul(m));
            }
        }
        let [a0, a1, a2] = a.map(F2::lanes);
        [a0[0], a0[1], a1[0], a1[1], a2[0], a2[1]]
    }

    pub fn strip_sums(st: &Strips, v: f64, w: f64, q: f64, r: f64) -> [[f64; 4]; 4] {
        let (v, w, q, r) = (F2::splat(v), F2::splat(w), F2::splat(q), F2::splat(r));
        let (c3, c6) = (F2::splat(0.3), F2::splat(0.6));
        // Accumulators per sum, for the lanes 0-1 and 2-3 of each chunk of four stations.
        let mut s = [[F2::splat(0.0); 2]; 4];
        for (x4, w4) in st.x.iter().zip(&st.weight) {
            for h in 0..2 {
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
                s[0][h] = s[0][h].add(ka);
                s[1][h] = s[1][h].add(k.mul(b));
                s[2][h] = s[2][h].add(k.mul(w.add(x.mul(q))).mul(x));
                s[3][h] = s[3][h].add(ka.mul(x));
            }
        }
        s.map(|[lo, hi]| {
            let ([a, b], [c, d]) = (lo.lanes(), hi.lanes());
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

    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    mod lane {
        #[derive(Clone, Copy)]
        pub struct F2([f64; 2]);

        impl F2 {
            pub fn splat(v: f64) -> Self {
                F2([v, v])
            }
            pub fn load(s: &[f64], i: usize) -> Self {
                F2([s[i], s[i + 1]])
            }
            fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
                F2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
            }
            pub fn add(self, o: Self) -> Self {
                self.zip(o, |a, b| a + b)
            }
            pub fn sub(self, o: Self) -> Self {
                self.zip(o, |a, b| a - b)
            }
            pub fn mul(self, o: Self) -> Self {
                self.zip(o, |a, b| a * b)
            }
            pub fn div(self, o: Self) -> Self {
                self.zip(o, |a, b| a / b)
            }
            pub fn sqrt(self) -> Self {
                F2(self.0.map(f64::sqrt))
            }
            pub fn one_where_not_positive(self) -> Self {
                F2(self.0.map(|v| if v > 0.0 { 0.0 } else { 1.0 }))
            }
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
        let mut a0 = _mm256_setzero_pd();
        let mut a1 = _mm256_setzero_pd();
        for (col, &m) in cols.0.iter().zip(v) {
            let m = _mm256_set1_pd(m);
            // SAFETY: `col` holds 8 f64: two loads of four.
            let (c0, c1) = unsafe {
                (
                    _mm256_loadu_pd(col.as_ptr()),
                    _mm256_loadu_pd(col[4..].as_ptr()),
                )
            };
            a0 = _mm256_add_pd(a0, _mm256_mul_pd(c0, m));
            a1 = _mm256_add_pd(a1, _mm256_mul_pd(c1, m));
        }
        let mut out = [0.0; 8];
        // SAFETY: `out` holds 8 f64: two stores of four.
        unsafe {
            _mm256_storeu_pd(out.as_mut_ptr(), a0);
            _mm256_storeu_pd(out[4..].as_mut_ptr(), a1);
        }
        [out[0], out[1], out[2], out[3], out[4], out[5]]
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
                _mm256_mul_pd(wt, _mm256_add_pd(_mm256_mul_pd(a2, c3), _mm256_mul_pd(b2, c6))),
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

    fn columns() -> Columns<5> {
        Columns(std::array::from_fn(|j| {
            std::array::from_fn(|i| if i < 6 { (1 + i + 7 * j) as f64 / 3.0 } else { 0.0 })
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
    fn matvec_is_the_column_sum_in_order() {
        let cols = columns();
        let v = [0.5, -1.25, 3.0, 1e-3, -7.0];
        let got = matvec(Isa::detect(), &cols, &v);
        for (i, g) in got.iter().enumerate() {
            let mut e = 0.0;
            for j in 0..5 {
                e += cols.0[j][i] * v[j];
            }
            assert_eq!(*g, e, "row {i}");
        }
        assert_eq!(matvec(Isa::Pairs, &cols, &v), got);
    }

    #[test]
    fn strip_sums_match_the_scalar_sum_and_agree_across_paths() {
        let st = strips();
        for &(v, w, q, r) in &[(0.3, -0.2, 0.05, 0.1), (0.0, 0.0, 0.1, 0.0), (0.1, 0.0, 0.0, 0.0)] {
            let got = strip_sums(Isa::detect(), &st, v, w, q, r);
            assert_eq!(strip_sums(Isa::Pairs, &st, v, w, q, r), got);
            let mut e = [0.0; 4];
            for i in 0..11 {
                let x = st.x[i / 4][i % 4];
                let (a, b) = (v + x * r, w - x * q);
                let uc2 = a * a + b * b;
                let k = if uc2 > 0.0 { (0.3 * a * a + 0.6 * b * b) / uc2.sqrt() } else { 0.0 };
                e[0] += k * a;
                e[1] += k * b;
                e[2] += k * (w + x * q) * x;
                e[3] += k * a * x;
            }
            for i in 0..4 {
                assert!((got[i] - e[i]).abs() <= 1e-14 * (1.0 + e[i].abs()), "{got:?} {e:?}");
            }
            assert!(got.iter().all(|s| s.is_finite()));
        }
    }
}
