//! Least squares for the trim's Gauss-Newton steps: the x that minimises |J x - b|, the one of
//! least norm where J is rank deficient (redundant loops, free positions), by a one-sided Jacobi
//! SVD. Only +, -, *, / and sqrt, which IEEE 754 rounds the same everywhere, so every platform
//! gets the same bits (nalgebra's SVD goes through libm's hypot, which differs in the last bit
//! between glibc, macOS and Windows).

use nalgebra::{DMatrix, DVector};

/// Sweeps before giving up (the method converges quadratically; a few suffice).
const SWEEPS: usize = 60;
/// Columns count as orthogonal when |a_p . a_q| <= this times |a_p| |a_q|.
const ORTHOGONAL: f64 = 1e-15;

/// The minimum-norm least-squares solution of `j x = b`, singular values at or below
/// `drop_below` ignored; None if the rotations do not converge or an entry is not finite.
pub fn lstsq(j: &DMatrix<f64>, b: &DVector<f64>, drop_below: f64) -> Option<DVector<f64>> {
    let (m, n) = j.shape();
    if b.len() != m || j.iter().chain(b.iter()).any(|v| !v.is_finite()) {
        return None;
    }
    // A V = U S: rotate pairs of columns of A (and of V) until all are orthogonal.
    let mut a = j.clone();
    let mut v = DMatrix::<f64>::identity(n, n);
    let dot = |a: &DMatrix<f64>, p: usize, q: usize| -> f64 {
        let mut s = 0.0;
        for i in 0..a.nrows() {
            s += a[(i, p)] * a[(i, q)];
        }
        s
    };
    // Columns this much smaller than the largest are noise (below any kept singular value):
    // rotating them against the others only chases rounding.
    let biggest = (0..n).map(|k| dot(&a, k, k)).fold(0.0, f64::max);
    let negligible = biggest * 1e-30;
    let mut converged = false;
    for _ in 0..SWEEPS {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (alpha, beta, gamma) = (dot(&a, p, p), dot(&a, q, q), dot(&a, p, q));
                if alpha <= negligible
                    || beta <= negligible
                    || gamma.abs() <= ORTHOGONAL * (alpha * beta).sqrt()
                {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for mat in [&mut a, &mut v] {
                    for i in 0..mat.nrows() {
                        let (xp, xq) = (mat[(i, p)], mat[(i, q)]);
                        mat[(i, p)] = c * xp - s * xq;
                        mat[(i, q)] = s * xp + c * xq;
                    }
                }
            }
        }
        if !rotated {
            converged = true;
            break;
        }
    }
    if !converged {
        return None;
    }
    // x = sum over the kept singular values s_k of v_k (u_k . b) / s_k, u_k = a_k / s_k.
    let mut x = DVector::<f64>::zeros(n);
    for k in 0..n {
        let s2 = dot(&a, k, k);
        if s2.sqrt() <= drop_below || s2 == 0.0 {
            continue;
        }
        let mut ab = 0.0;
        for i in 0..m {
            ab += a[(i, k)] * b[i];
        }
        let f = ab / s2;
        for i in 0..n {
            x[i] += v[(i, k)] * f;
        }
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// The largest singular value of `j` (the scale the drop threshold is relative to).
pub fn largest_singular_value(j: &DMatrix<f64>) -> f64 {
    // The Frobenius norm bounds it within sqrt(rank); the threshold only needs a scale, and
    // this one is the same on every platform too.
    j.iter().map(|v| v * v).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_square_overdetermined_and_rank_deficient_systems() {
        // Square: the exact solution.
        let j = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, -1.0, 0.5, -1.0, 2.0]);
        let x0 = DVector::from_vec(vec![1.0, -2.0, 0.5]);
        let x = lstsq(&j, &(&j * &x0), 1e-12).unwrap();
        assert!((x - &x0).amax() < 1e-14);
        // Overdetermined: the normal equations' solution.
        let j = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0]);
        let b = DVector::from_vec(vec![1.0, 2.0, 2.0, 4.0]);
        let x = lstsq(&j, &b, 1e-12).unwrap();
        let normal = (j.transpose() * &j)
            .lu()
            .solve(&(j.transpose() * &b))
            .unwrap();
        assert!((x - normal).amax() < 1e-13);
        // Rank deficient (two equal columns): the minimum-norm solution splits the weight.
        let j = DMatrix::from_row_slice(2, 3, &[1.0, 1.0, 0.0, 0.0, 0.0, 2.0]);
        let b = DVector::from_vec(vec![2.0, 4.0]);
        let x = lstsq(&j, &b, 1e-12 * largest_singular_value(&j)).unwrap();
        assert!((x - DVector::from_vec(vec![1.0, 1.0, 2.0])).amax() < 1e-14);
        // And nalgebra's SVD agrees on it.
        let svd = j.clone().svd(true, true).solve(&b, 1e-12).unwrap();
        assert!((lstsq(&j, &b, 1e-12).unwrap() - svd).amax() < 1e-14);
        assert!(lstsq(&j, &DVector::from_vec(vec![f64::NAN, 0.0]), 0.0).is_none());
    }
}
