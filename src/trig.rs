//! (sin, cos) with the same bits on every CPU: Cody-Waite reduction by pi/2 in three parts,
//! then Taylor polynomials to degree 17/18 on [-pi/4, pi/4] (truncation error below 1e-19),
//! within 2 ulp of the correctly rounded value. The scalar definition; model/simd.rs runs the
//! same operations in AVX lanes. Pure arithmetic: the lowest layer, beside scalar.rs.

/// pi/2 in three parts: the first two with 33 significant bits (so k P1 and k P2 are exact
/// for |k| < 2^20), the third the rest.
pub const P1: f64 = 1.5707963267341256;
pub const P2: f64 = 6.077100506303966e-11;
pub const P3: f64 = 2.0222662487959506e-21;
pub const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// 1.5 2^52: adding and subtracting it rounds to the nearest integer.
pub const ROUND: f64 = 6755399441055744.0;
/// Taylor coefficients of sin (r^3 .. r^17) and cos (r^4 .. r^18).
pub const S: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362880.0,
    -1.0 / 39916800.0,
    1.0 / 6227020800.0,
    -1.0 / 1307674368000.0,
    1.0 / 355687428096000.0,
];
pub const C: [f64; 8] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40320.0,
    -1.0 / 3628800.0,
    1.0 / 479001600.0,
    -1.0 / 87178291200.0,
    1.0 / 20922789888000.0,
    -1.0 / 6402373705728000.0,
];

/// x = k pi/2 + r.
#[inline(always)]
pub fn reduce(x: f64) -> (f64, f64) {
    let k = (x * TWO_OVER_PI + ROUND) - ROUND;
    (k, ((x - k * P1) - k * P2) - k * P3)
}

/// `c[0] + c[1] z + ... + c[7] z^7` by Estrin's scheme (three levels deep instead of Horner's
/// seven: the sines and cosines sit on the critical path of every RK4 stage). Generic over the
/// lane type so that the scalar and the vector paths do the same operations.
#[inline(always)]
pub fn estrin<T: Copy>(
    z: T,
    c: &[f64; 8],
    set: impl Fn(f64) -> T,
    add: impl Fn(T, T) -> T,
    mul: impl Fn(T, T) -> T,
) -> T {
    let z2 = mul(z, z);
    let z4 = mul(z2, z2);
    let pair = |i: usize| add(set(c[i]), mul(set(c[i + 1]), z));
    let (p01, p23, p45, p67) = (pair(0), pair(2), pair(4), pair(6));
    let p03 = add(p01, mul(z2, p23));
    let p47 = add(p45, mul(z2, p67));
    add(p03, mul(z4, p47))
}

/// (sin r, cos r) for |r| <= pi/4.
#[inline(always)]
pub fn poly(r: f64) -> (f64, f64) {
    let z = r * r;
    let ps = estrin(z, &S, |v| v, |a, b| a + b, |a, b| a * b);
    let pc = estrin(z, &C, |v| v, |a, b| a + b, |a, b| a * b);
    (r + (r * z) * ps, (1.0 - 0.5 * z) + (z * z) * pc)
}

/// (sin x, cos x) from the quadrant k and (sin r, cos r).
#[inline(always)]
pub fn quadrant(k: f64, s: f64, c: f64) -> (f64, f64) {
    match (k as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

pub fn sin_cos_reduced(x: f64) -> (f64, f64) {
    let (k, r) = reduce(x);
    let (s, c) = poly(r);
    quadrant(k, s, c)
}

/// (sin, cos) of one angle with the bits of `model::simd::sin_cos3` (libm beyond |x| = 1e5).
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < 1e5 {
        sin_cos_reduced(x)
    } else {
        x.sin_cos()
    }
}
