//! Fixed-step RK4 against the closed loop's eigenvalues: the stability region |R(lambda h)| <= 1
//! with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (the whole complex region, not only the real
//! axis), the largest stable internal step, the largest stable gain per loop at a step, and the
//! loop behind each fast eigenvalue.

use super::linear::{closed_loop_jacobian, eigenvalues};
use crate::error::{InverseError, ModelError};
use crate::inverse::Inverter;
use crate::inverse::inverter::Stepper;
use crate::model::GenericModel;
use nalgebra::Complex;

/// |R(z)| of classical RK4.
pub fn rk4_amplification(z: Complex<f64>) -> f64 {
    let one = Complex::new(1.0, 0.0);
    (one + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0).norm()
}

/// Eigenvalues this small (relative to the largest) are treated as zero: neutral modes such as
/// positions and an unheld heading.
const NEUTRAL: f64 = 1e-9;

/// The largest step h for which lambda h stays in RK4's stability region along the ray from 0
/// (None for a neutral or physically unstable eigenvalue).
pub fn max_step_for(lambda: Complex<f64>) -> Option<f64> {
    let r = lambda.norm();
    if r == 0.0 || lambda.re >= -NEUTRAL * r {
        return None;
    }
    // Scan |lambda h| from 0 to 3.5 (beyond the region) for the first exit, then bisect.
    let n = 3500;
    let mut prev = 0.0;
    for i in 1..=n {
        let h = 3.5 * i as f64 / n as f64 / r;
        if rk4_amplification(lambda * h) > 1.0 + 1e-12 {
            let (mut lo, mut hi) = (prev, h);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if rk4_amplification(lambda * mid) > 1.0 + 1e-12 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(lo);
        }
        prev = h;
    }
    None
}

/// Whether every eigenvalue is stable for RK4 at step `h` (and none is physically unstable).
pub fn stable_at(eig: &[Complex<f64>], h: f64) -> bool {
    let scale = eig.iter().map(|l| l.norm()).fold(0.0, f64::max).max(1e-300);
    eig.iter().all(|l| {
        if l.norm() <= NEUTRAL * scale || l.re.abs() <= NEUTRAL * scale {
            true
        } else {
            l.re < 0.0 && rk4_amplification(l * h) <= 1.0 + 1e-9
        }
    })
}

/// The result of a stability analysis.
#[derive(Clone, Debug)]
pub struct Analysis {
    pub time: f64,
    pub step: f64,
    pub eigenvalues: Vec<Complex<f64>>,
    /// The largest stable internal step (None: no eigenvalue limits it).
    pub max_stable_step: Option<f64>,
    /// Per loop, the largest gain stable at `step` with the other loops as they are (None: above
    /// 1e4 times the present one; 0: none, another loop or the step makes the loop unstable).
    pub max_stable_gain: Vec<Option<f64>>,
    /// The fastest eigenvalues with the index of the loop that moves each most.
    pub fastest: Vec<(Complex<f64>, Option<usize>)>,
    /// Eigenvalues with a positive real part (a physically unstable closed loop).
    pub unstable_modes: Vec<Complex<f64>>,
}

/// Linearise the closed loop at `s` (time `t`) and analyse it for internal step `h`.
pub fn analyse<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    s: &Stepper<NX, NU>,
    t: f64,
    h: f64,
) -> Result<Analysis, InverseError>
where
    M: GenericModel<NX, NU>,
{
    let gains: Vec<f64> = inv.loops.iter().map(|l| l.gain).collect();
    let eig_at = |g: &[f64]| -> Result<Vec<Complex<f64>>, ModelError> {
        Ok(eigenvalues(&closed_loop_jacobian(inv, s, t, h, g)?))
    };
    let eig = eig_at(&gains)?;
    let scale = eig.iter().map(|l| l.norm()).fold(0.0, f64::max).max(1e-300);
    let max_stable_step = eig.iter().filter_map(|l| max_step_for(*l)).reduce(f64::min);
    let unstable_modes = eig
        .iter()
        .copied()
        .filter(|l| l.re > NEUTRAL * scale)
        .collect();

    let mut max_gain = Vec::new();
    for k in 0..gains.len() {
        let stable = |g: f64| -> Result<bool, ModelError> {
            let mut gs = gains.clone();
            gs[k] = g;
            Ok(stable_at(&eig_at(&gs)?, h))
        };
        let g0 = gains[k];
        let (mut lo, mut hi);
        if stable(g0)? {
            lo = g0;
            hi = g0 * 2.0;
            while stable(hi)? {
                lo = hi;
                hi *= 2.0;
                if hi > g0 * 1e4 {
                    break;
                }
            }
            if hi > g0 * 1e4 {
                max_gain.push(None);
                continue;
            }
        } else {
            hi = g0;
            lo = g0 / 2.0;
            while !stable(lo)? && lo > g0 * 1e-4 {
                hi = lo;
                lo /= 2.0;
            }
            if !stable(lo)? {
                // Unstable whatever this loop's gain: another loop (or the step) is the cause.
                max_gain.push(Some(0.0));
                continue;
            }
        }
        while hi / lo > 1.0 + 1e-4 {
            let mid = (lo * hi).sqrt();
            if stable(mid)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        max_gain.push(Some(lo));
    }

    // Attribute the fastest eigenvalues to the loop whose gain moves them most.
    let mut order: Vec<Complex<f64>> = eig.clone();
    order.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    order.dedup_by(|a, b| {
        (a.re - b.re).abs() < 1e-12 * scale && (a.im + b.im).abs() < 1e-12 * scale
    });
    let perturbed: Vec<Vec<Complex<f64>>> = (0..gains.len())
        .map(|k| {
            let mut gs = gains.clone();
            gs[k] *= 1.01;
            eig_at(&gs)
        })
        .collect::<Result<_, _>>()?;
    let fastest = order
        .iter()
        .take(4)
        .map(|l| {
            let who = (0..gains.len())
                .map(|k| {
                    let nearest = perturbed[k]
                        .iter()
                        .map(|m| (m - l).norm())
                        .fold(f64::INFINITY, f64::min);
                    (k, nearest)
                })
                .filter(|(_, d)| *d > 1e-6 * l.norm())
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(k, _)| k);
            (*l, who)
        })
        .collect();
    Ok(Analysis {
        time: t,
        step: h,
        eigenvalues: eig,
        max_stable_step,
        max_stable_gain: max_gain,
        fastest,
        unstable_modes,
    })
}
