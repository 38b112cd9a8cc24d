//! The stability advice of `invsim analyse` in words: the closed loop linearised at a time of
//! a case, its fastest modes, the largest stable RK4 step and gains, and rate gains for a
//! damping. The command-line tool prints these lines; the browser explorer shows them.

use super::Case;
use crate::analysis::stability::Analysis;

/// The lines `invsim analyse` prints for `an`, the analysis of `case`.
pub fn advice_lines(case: &Case, an: &Analysis) -> Vec<String> {
    let loops = &case.file.loops;
    let mut out = Vec::new();
    out.push(format!(
        "{}: closed loop linearised at t = {} s, internal step {} s",
        case.file.name, an.time, an.step
    ));
    out.push("  fastest eigenvalues [1/s] and the loop that moves each most:".to_string());
    for (l, k) in &an.fastest {
        let who = k.map_or("no loop (open-loop dynamics)".to_string(), |k| {
            format!(
                "loop {} ({} -> {}, gain {})",
                k + 1,
                loops[k].output,
                loops[k].actuator,
                loops[k].gain
            )
        });
        out.push(format!(
            "    {:>12.4} {:+.4}i   |lambda h| = {:.3}   {who}",
            l.re,
            l.im,
            l.norm() * an.step
        ));
    }
    match an.max_stable_step {
        Some(h) => out.push(format!(
            "  largest stable RK4 step: {h:.5} s ({})",
            if h >= an.step {
                "the step is stable"
            } else {
                "THE STEP IS UNSTABLE"
            }
        )),
        None => out.push("  no eigenvalue limits the RK4 step".to_string()),
    }
    gain_lines(case, an, &mut out);
    let lagged = lag_lines(case, &mut out);
    rate_lines(case, an, &lagged, &mut out);
    if !an.unstable_modes.is_empty() {
        out.push(format!(
            "  physically unstable modes: {:?}",
            an.unstable_modes
                .iter()
                .map(|l| (l.re, l.im))
                .collect::<Vec<_>>()
        ));
    }
    out
}

/// Each loop's gain against the largest stable one.
fn gain_lines(case: &Case, an: &Analysis, out: &mut Vec<String>) {
    let loops = &case.file.loops;
    for (k, g) in an.max_stable_gain.iter().enumerate() {
        let l = &loops[k];
        if an.saturated[k] {
            out.push(format!(
                "  loop {} ({} -> {}): {} sits at a limit at t = {} s: the loop is open there and \
                 feeds nothing back, so no gain bound applies (analyse another time with --at)",
                k + 1,
                l.output,
                l.actuator,
                l.actuator,
                an.time
            ));
            continue;
        }
        match g {
            Some(g) if *g == 0.0 => out.push(format!(
                "  loop {} ({} -> {}): no gain is stable while the other loops stay as they are",
                k + 1,
                l.output,
                l.actuator
            )),
            Some(g) => out.push(format!(
                "  loop {} ({} -> {}): gain {} of a largest stable {:.4e} at h = {} s{}",
                k + 1,
                l.output,
                l.actuator,
                l.gain,
                g,
                an.step,
                if l.gain > *g {
                    "  <- UNSTABLE: reduce the gain or the step"
                } else {
                    ""
                }
            )),
            None => out.push(format!(
                "  loop {} ({} -> {}): gain {} stable up to at least 1e4 times",
                k + 1,
                l.output,
                l.actuator,
                l.gain
            )),
        }
    }
}

/// Loops through an actuator lag: the rate gain that cancels it. Returns which loops have one.
fn lag_lines(case: &Case, out: &mut Vec<String>) -> Vec<bool> {
    let loops = &case.file.loops;
    let mut lagged = vec![false; loops.len()];
    for (k, l) in loops.iter().enumerate() {
        let Some(lag) = case
            .input_index(&l.actuator)
            .ok()
            .and_then(|a| case.actuator_lag(a))
        else {
            continue;
        };
        lagged[k] = true;
        let cancel = l.gain * lag;
        let state = if (l.rate_gain - cancel).abs() <= 1e-9 * cancel {
            "it has that: the loop acts as if the actuator had no lag".to_string()
        } else {
            format!(
                "it has {}: the lag is not cancelled (--set loop{}_rate_gain={cancel})",
                l.rate_gain,
                k + 1
            )
        };
        out.push(format!(
            "  loop {} ({} -> {}): {} follows its command with a lag of {lag} s; rate gain = gain x \
             lag = {cancel} cancels it ({state})",
            k + 1,
            l.output,
            l.actuator,
            l.actuator,
        ));
    }
    lagged
}

/// The rate gains for the damping asked (loops at a limit or through a lag aside).
fn rate_lines(case: &Case, an: &Analysis, lagged: &[bool], out: &mut Vec<String>) {
    let loops = &case.file.loops;
    for (k, r) in an.rate.iter().enumerate() {
        let Some(r) = r else { continue };
        if an.saturated[k] || lagged[k] {
            continue;
        }
        let l = &loops[k];
        let max = match r.max_stable {
            Some(0.0) => "no rate gain is stable at this step".to_string(),
            Some(m) => format!("largest stable {m:.4}"),
            None => "stable up to at least 1e4 times that".to_string(),
        };
        // The loop law's damping treats the output as a double integrator; the closed loop's
        // own mode (the eigenvalue this loop moves most, nearest its natural frequency) has the
        // vehicle's damping on top: say both, or the two figures read as a contradiction.
        let mode = an
            .fastest
            .iter()
            .filter(|(e, who)| *who == Some(k) && e.im > 0.0)
            .min_by(|a, b| {
                (a.0.norm() - r.natural_frequency)
                    .abs()
                    .total_cmp(&(b.0.norm() - r.natural_frequency).abs())
            })
            .map_or(String::new(), |(e, _)| {
                format!(
                    ": its mode {:.4} {:+.4}i above has {:.2}",
                    e.re,
                    e.im,
                    -e.re / e.norm()
                )
            });
        out.push(format!(
            "  loop {} ({} -> {}): natural frequency {:.3} rad/s, damping {:.2} from the loop law \
             with rate gain {} (its output taken as a double integrator; the vehicle's own damping \
             comes on top{mode}); rate gain {:.4} for damping {} ({} at h = {} s; {max}; --set \
             loop{}_rate_gain={:.4})",
            k + 1,
            l.output,
            l.actuator,
            r.natural_frequency,
            r.present_damping,
            l.rate_gain,
            r.suggested,
            r.damping,
            if r.suggested_stable {
                "stable"
            } else {
                "UNSTABLE"
            },
            an.step,
            k + 1,
            r.suggested
        ));
    }
}
