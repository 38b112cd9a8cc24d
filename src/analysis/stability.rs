//! Fixed-step RK4 against the closed loop's eigenvalues: the stability region |R(lambda h)| <= 1
//! with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (the whole complex region, not only the real
//! axis), the largest stable internal step, the largest stable gain per loop at a step, the
//! loop behind each fast eigenvalue, and for angle and position loops a rate gain for a chosen
//! damping with the largest stable one.

use super::linear::{closed_loop_jacobian, eigenvalues};
use crate::error::{InverseError, ModelError};
use crate::inverse::Inverter;
use crate::inverse::inverter::Stepper;
use crate::inverse::loops::effectiveness;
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
    max_step_scan(lambda, f64::INFINITY)
}

/// [`max_step_for`] where it is below `bound`, else None; the same value, found sooner: the scan
/// stops at the first point at or beyond `bound` (an exit further out bisects to a step of at
/// least that point's, so at least `bound`).
pub fn max_step_below(lambda: Complex<f64>, bound: f64) -> Option<f64> {
    max_step_scan(lambda, bound).filter(|h| *h < bound)
}

fn max_step_scan(lambda: Complex<f64>, bound: f64) -> Option<f64> {
    let r = lambda.norm();
    if r == 0.0 || lambda.re >= -NEUTRAL * r {
        return None;
    }
    // Scan |lambda h| from 0 to 3.5 (beyond the region) in steps of 0.01 for the first exit,
    // then bisect (the region is crossed once along a ray; 0.01 keeps a check along a run cheap).
    let n = 350;
    let mut prev = 0.0;
    for i in 1..=n {
        if prev >= bound {
            return None;
        }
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
    /// Per loop, output-rate advice where a rate term applies (positions and angles whose
    /// actuator acts on the output's second derivative).
    pub rate: Vec<Option<RateAdvice>>,
    /// Per loop, whether its actuator sits at a limit at the point: the loop is open there (it
    /// feeds nothing back), so its gain bounds say nothing about it.
    pub saturated: Vec<bool>,
}

/// Output-rate advice for one loop: the loop seen as y'' = c u (c its control effectiveness at
/// the point), closed by u = s (K e + K_d e'), has lambda^2 + |c| K_d lambda + |c| K = 0, natural
/// frequency sqrt(|c| K) and damping |c| K_d / (2 sqrt(|c| K)). The vehicle's own damping comes on
/// top (the eigenvalues of the full closed loop include it).
#[derive(Clone, Debug, PartialEq)]
pub struct RateAdvice {
    /// The damping asked for.
    pub damping: f64,
    /// sqrt(|c| K) \[rad/s\].
    pub natural_frequency: f64,
    /// The loop's damping with its present rate gain (from the formula above).
    pub present_damping: f64,
    /// K_d = 2 damping sqrt(K / |c|).
    pub suggested: f64,
    /// Whether the whole closed loop is stable at the step with the suggested rate gain.
    pub suggested_stable: bool,
    /// The largest rate gain stable at the step with the other gains as they are (None: above
    /// 1e4 times the suggested one; 0: none).
    pub max_stable: Option<f64>,
}

/// The largest value of a gain for which `stable` holds, from `g0 > 0` (None: above 1e4 g0;
/// Some(0): not even g0 / 1e4), to a relative 1e-4.
fn largest_stable(
    g0: f64,
    stable: &dyn Fn(f64) -> Result<bool, ModelError>,
) -> Result<Option<f64>, ModelError> {
    let (mut lo, mut hi);
    if stable(g0)? {
        lo = g0;
        hi = g0 * 2.0;
        while stable(hi)? {
            lo = hi;
            hi *= 2.0;
            if hi > g0 * 1e4 {
                return Ok(None);
            }
        }
    } else {
        hi = g0;
        lo = g0 / 2.0;
        while !stable(lo)? && lo > g0 * 1e-4 {
            hi = lo;
            lo /= 2.0;
        }
        if !stable(lo)? {
            return Ok(Some(0.0));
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
    Ok(Some(lo))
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
    analyse_for(inv, s, t, h, DEFAULT_DAMPING)
}

/// The damping `invsim analyse` suggests rate gains for.
pub const DEFAULT_DAMPING: f64 = 0.7;

/// The largest stable RK4 step of the closed loop linearised at the stepper's state and time
/// where it is below the run's step `h` (the closed loop there is unstable for RK4), else None:
/// one Jacobian and one eigenvalue problem, and each eigenvalue's ray scanned only up to `h`,
/// cheap enough to check along a whole run.
pub fn unstable_step_at<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    s: &Stepper<NX, NU>,
    t: f64,
    h: f64,
) -> Result<Option<f64>, ModelError>
where
    M: GenericModel<NX, NU>,
{
    let gains: Vec<f64> = inv.loops.iter().map(|l| l.gain).collect();
    let rates: Vec<f64> = inv.loops.iter().map(|l| l.rate_gain).collect();
    let eig = eigenvalues(&closed_loop_jacobian(inv, s, t, h, &gains, &rates)?);
    Ok(eig
        .iter()
        .filter_map(|l| max_step_below(*l, h))
        .reduce(f64::min))
}

pub fn analyse_for<M, const NX: usize, const NU: usize>(
    inv: &Inverter<M, NX, NU>,
    s: &Stepper<NX, NU>,
    t: f64,
    h: f64,
    damping: f64,
) -> Result<Analysis, InverseError>
where
    M: GenericModel<NX, NU>,
{
    let gains: Vec<f64> = inv.loops.iter().map(|l| l.gain).collect();
    let rates: Vec<f64> = inv.loops.iter().map(|l| l.rate_gain).collect();
    let eig_with = |g: &[f64], r: &[f64]| -> Result<Vec<Complex<f64>>, ModelError> {
        Ok(eigenvalues(&closed_loop_jacobian(inv, s, t, h, g, r)?))
    };
    let eig_at = |g: &[f64]| eig_with(g, &rates);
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
        max_gain.push(largest_stable(gains[k], &stable)?);
    }

    // Rate advice for loops on a kinematic output of relative degree two.
    let (u, limits, _) = inv.applied(s, t, h);
    let saturated = inv
        .loops
        .iter()
        .map(|l| limits[l.actuator] != crate::model::Limit::Free)
        .collect();
    let (a, b) = crate::model::jacobian::linearise(&inv.model, &s.z.x, &u)?;
    let mut rate = Vec::new();
    for (k, l) in inv.loops.iter().enumerate() {
        let (c, order) = effectiveness(&a, &b, l.output, l.actuator);
        if order != 2 || inv.model.state_rate(&s.z.x, l.output).is_none() {
            rate.push(None);
            continue;
        }
        let c = c.abs();
        let wn = (c * l.gain).sqrt();
        let suggested = 2.0 * damping * (l.gain / c).sqrt();
        let with_rate = |kd: f64| -> Result<Vec<Complex<f64>>, ModelError> {
            let mut r = rates.clone();
            r[k] = kd;
            eig_with(&gains, &r)
        };
        let suggested_stable = stable_at(&with_rate(suggested)?, h);
        let stable = |kd: f64| -> Result<bool, ModelError> { Ok(stable_at(&with_rate(kd)?, h)) };
        rate.push(Some(RateAdvice {
            damping,
            natural_frequency: wn,
            present_damping: c * l.rate_gain / (2.0 * wn),
            suggested,
            suggested_stable,
            max_stable: largest_stable(suggested, &stable)?,
        }));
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
        rate,
        saturated,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shortened scan gives max_step_for's value wherever that is below the bound, and
    /// nothing elsewhere: over eigenvalues of every direction in the left half-plane and
    /// magnitudes from 1e-3 to 1e4, and bounds on both sides of each one's largest step.
    #[test]
    fn the_bounded_scan_agrees_with_the_full_one() {
        let mut checked = 0;
        let mut below = 0;
        for a in 0..=90 {
            let angle = std::f64::consts::FRAC_PI_2 * (1.0 + a as f64 / 90.0);
            for m in -3..=4 {
                let r = 10f64.powi(m) * 1.37;
                let l = Complex::new(r * angle.cos(), r * angle.sin());
                let full = max_step_for(l);
                for bound in [1e-4, 1e-3, 0.01, 0.02, 0.1, 1.0, 10.0] {
                    let expected = full.filter(|h| *h < bound);
                    assert_eq!(max_step_below(l, bound), expected, "{l} below {bound}");
                    checked += 1;
                    below += usize::from(expected.is_some());
                }
                if let Some(h) = full {
                    // Just above and at the value itself.
                    assert_eq!(max_step_below(l, h * (1.0 + 1e-15)), Some(h));
                    assert_eq!(max_step_below(l, h), None);
                }
            }
        }
        assert!(below > 100 && checked - below > 100, "{below} of {checked}");
    }
}
