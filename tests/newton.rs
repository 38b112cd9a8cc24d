//! The classical Newton inverse, for comparison: it meets its requirements at the output times
//! where no actuator saturates, and reports the intervals it cannot meet where one does.

use invsim::case::Case;
use invsim::inverse::newton::newton_inverse;
use invsim::inverse::replay;
use invsim::model::Model;

#[test]
fn newton_meets_the_requirement_at_each_output_time_without_saturation() {
    let case = Case::load("paper-5.2a").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let nt = newton_inverse(&inv, trim).unwrap();
    assert!(
        nt.failures.is_empty(),
        "{:?}",
        &nt.failures[..nt.failures.len().min(3)]
    );
    // After the first interval every output sits on its requirement at the output times.
    for (row, err) in nt.run.samples.iter().zip(&nt.run.errors).skip(1) {
        for (k, e) in err.iter().enumerate() {
            assert!(e.abs() < 1e-8, "loop {} at t = {}: {e}", k + 1, row.t);
        }
    }
    // Its inputs are held over each interval: a replay held over the interval is the run itself.
    let r = replay(&inv.model, &inv.loops, &nt.run, inv.settings, true).unwrap();
    for e in &r.errors {
        assert!(e.max_vs_inverse < 1e-12, "{e:?}");
    }
    assert!(nt.iterations.iter().all(|&i| i <= 30));
}

#[test]
fn newton_cannot_meet_the_requirement_while_an_actuator_is_saturated() {
    let case = Case::load("paper-5.1b").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    // Newton over the first 12 s (the stern plane is at its limit from 4.6 s to 20.6 s; each
    // interval there fails after every iteration allowed, slow in a debug build).
    let mut first = case.clone();
    first.set("stop_time", "12").unwrap();
    let nt = newton_inverse(&first.inverter().unwrap(), trim.clone()).unwrap();
    assert!(
        nt.failures.len() > 10,
        "{} failed intervals",
        nt.failures.len()
    );
    assert!(
        nt.run.time_at_limit[1] > 5.0,
        "the stern plane sits at its limit"
    );
    // The feedback method rides the same limit and is back on the pitch requirement by 30 s.
    let fb = inv.run_from(trim).unwrap();
    let late = fb
        .samples
        .iter()
        .zip(&fb.errors)
        .filter(|(s, _)| s.t >= 30.0)
        .map(|(_, e)| e[2].abs())
        .fold(0.0, f64::max);
    assert!(late < 0.5f64.to_radians());
}

/// |feedback - Newton| for actuator `a` at each output time t >= `from`: the feedback's applied
/// input averaged over the interval [t, t + dt) that Newton holds its input over (for a
/// relative-degree-one loop the held input that meets the requirement at the interval's end is
/// that average to second order in dt).
fn differences(
    fb: &invsim::inverse::InverseRun<12, 6>,
    newton: &invsim::inverse::InverseRun<12, 6>,
    a: usize,
    from: f64,
) -> Vec<(f64, f64)> {
    let dt = newton.samples[1].t - newton.samples[0].t;
    let mut out = Vec::new();
    for s in newton.samples.iter().filter(|s| s.t >= from) {
        let held: Vec<f64> = fb
            .step_times
            .iter()
            .zip(&fb.step_inputs)
            .filter(|(t, _)| **t >= s.t - 1e-9 && **t < s.t + dt - 1e-9)
            .map(|(_, u)| u[a])
            .collect();
        if !held.is_empty() {
            let mean = held.iter().sum::<f64>() / held.len() as f64;
            out.push((s.t, (s.u[a] - mean).abs()));
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// On a straight run the two methods differ by what docs/method.md derives: the feedback flies
/// u_ref - e with e = n / K, and the steady propeller speed is proportional to u (thrust and drag
/// both quadratic), so n_feedback - n_newton = -(n / u) e = -n^2 / (u K).
#[test]
fn newton_and_feedback_differ_by_the_derived_offset_on_a_straight_run() {
    let mut case = Case::load("paper-4.3").unwrap();
    // The straight part: the yaw-rate step comes at 50 s.
    case.set("stop_time", "30").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let nt = newton_inverse(&inv, trim.clone()).unwrap();
    assert!(nt.failures.is_empty());
    let fb = inv.run_from(trim).unwrap();
    let k = case.file.loops[0].gain;
    for (t, d) in differences(&fb, &nt.run, 4, 1.0) {
        let s = nt.run.samples.iter().find(|s| s.t == t).unwrap();
        let (n, u) = (s.u[4], s.x[0]);
        let predicted = n * n / (u * k);
        assert!(
            (d - predicted).abs() < 0.05 * predicted,
            "t = {t}: |n_feedback - n_newton| = {d:.4e} rad/s, derived n^2/(u K) = {predicted:.4e}"
        );
    }
}

/// The feedback solution converges on Newton's as the gains grow: ten times the gains (and a
/// tenth of the step, for RK4's stability) bring every actuator's median difference down by
/// close to ten, on the side-step where all three loops act and nothing saturates.
#[test]
fn newton_and_feedback_agree_to_order_one_over_the_gain() {
    let mut case = Case::load("paper-5.2a").unwrap();
    case.set("stop_time", "20").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let nt = newton_inverse(&inv, trim.clone()).unwrap();
    assert!(nt.failures.is_empty());
    let fb = inv.run_from(trim).unwrap();
    let mut high = case.clone();
    for l in high.file.loops.iter_mut() {
        l.gain *= 10.0;
    }
    high.set("step", "0.001").unwrap();
    let hinv = high.inverter().unwrap();
    let fb10 = hinv.run_from(hinv.trim().unwrap()).unwrap();
    for l in &inv.loops {
        let a = l.actuator;
        // From 1 s: the first second is the closed-loop trim's start, where Newton takes its
        // steady error out in one interval.
        let at_k = median(
            differences(&fb, &nt.run, a, 1.0)
                .into_iter()
                .map(|d| d.1)
                .collect(),
        );
        let at_10k = median(
            differences(&fb10, &nt.run, a, 1.0)
                .into_iter()
                .map(|d| d.1)
                .collect(),
        );
        let limit = inv.model.actuators().max[a];
        println!(
            "actuator {a}: median difference {at_k:.3e} at K, {at_10k:.3e} at 10 K (limit {limit:.3e})"
        );
        assert!(
            at_k < 0.01 * limit,
            "actuator {a}: {at_k:.3e} against a limit of {limit:.3e}"
        );
        assert!(
            at_10k < at_k / 5.0,
            "actuator {a}: {at_k:.3e} at K, {at_10k:.3e} at 10 K: not O(1/K)"
        );
    }
}
