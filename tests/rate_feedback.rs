//! Output-rate feedback, the paper's suggested remedy for its lightly damped angle loops: the
//! `-rate` cases against the paper's, the limit-to-limit swing warning, and the rate gain's
//! stability prediction checked against nonlinear runs on both sides of the boundary.

use invsim::analysis::linear::stepper_at;
use invsim::analysis::stability::analyse;
use invsim::case::Case;
use invsim::error::InverseError;
use invsim::inverse::InverseRun;

const DELTA_S: usize = 1;
const DELTA_R: usize = 0;

fn case(name: &str, sets: &[(&str, &str)]) -> Case {
    let mut c = Case::load(name).unwrap();
    for (k, v) in sets {
        c.set(k, v).unwrap();
    }
    c
}

fn run(c: &Case) -> Result<InverseRun<12, 6>, InverseError> {
    c.inverter().unwrap().run()
}

fn max_error(r: &InverseRun<12, 6>, k: usize) -> f64 {
    r.errors.iter().map(|e| e[k].abs()).fold(0.0, f64::max)
}

fn max_rate(r: &InverseRun<12, 6>, a: usize) -> f64 {
    r.step_times
        .windows(2)
        .zip(r.step_inputs.windows(2))
        .filter(|(t, _)| t[1] > t[0])
        .map(|(t, u)| (u[1][a] - u[0][a]).abs() / (t[1] - t[0]))
        .fold(0.0, f64::max)
}

#[test]
fn the_pop_up_with_rate_feedback_saturates_once_and_does_not_swing() {
    let paper = run(&case("paper-5.1b", &[])).unwrap();
    let rate = run(&case("paper-5.1b-rate", &[])).unwrap();
    // The paper's method: three intervals at the limit and a swing from -20 to +20 deg at
    // 18.87-19.10 s (and back at 19.49-19.78 s).
    assert_eq!(
        paper.at_limit[DELTA_S].len(),
        3,
        "{:?}",
        paper.at_limit[DELTA_S]
    );
    let s = &paper.swings;
    assert_eq!(s.len(), 2, "{s:?}");
    assert_eq!((s[0].actuator, s[0].from), (DELTA_S, -1));
    // Regression pin: the README's swing times (the section on output-rate feedback).
    assert!((s[0].left_at - 18.87).abs() < 0.015 && (s[0].reached_at - 19.10).abs() < 0.015);
    // With the rate term: one interval, no swing, pitch tracked no worse.
    assert_eq!(
        rate.at_limit[DELTA_S].len(),
        1,
        "{:?}",
        rate.at_limit[DELTA_S]
    );
    assert!(rate.swings.is_empty(), "{:?}", rate.swings);
    assert!(max_error(&rate, 2) <= max_error(&paper, 2), "pitch error");
    // Leaving the limit, the stern plane still moves at the proportional loop's pace (K e'):
    // the rate term lowers its largest rate only a little (212.7 -> 194.7 deg/s).
    let (p, r) = (max_rate(&paper, DELTA_S), max_rate(&rate, DELTA_S));
    assert!(
        r < p && r > 0.8 * p,
        "{} -> {} deg/s",
        p.to_degrees(),
        r.to_degrees()
    );
}

#[test]
fn the_slow_side_step_with_rate_feedback_keeps_the_rudder_off_its_limit() {
    let paper = run(&case("paper-5.2b", &[])).unwrap();
    let rate = run(&case("paper-5.2b-rate", &[])).unwrap();
    assert_eq!(paper.at_limit[DELTA_R].len(), 1);
    assert!(
        rate.at_limit[DELTA_R].is_empty(),
        "{:?}",
        rate.at_limit[DELTA_R]
    );
    // Heading tracked better: 2.57 deg -> 1.57 deg.
    assert!(max_error(&rate, 1) < 0.7 * max_error(&paper, 1));
}

#[test]
fn no_paper_case_but_the_pop_up_at_60_deg_swings() {
    for name in [
        "paper-4.1",
        "paper-4.2",
        "paper-4.3",
        "paper-5.1a",
        "paper-5.2a",
        "paper-5.2b",
        "paper-5.3",
    ] {
        let r = run(&case(name, &[])).unwrap();
        assert!(r.swings.is_empty(), "{name}: {:?}", r.swings);
    }
}

#[test]
fn the_rate_gain_prediction_matches_the_nonlinear_runs() {
    // The first 4 s of the pop-up: the stern plane has not reached its limit yet.
    let sets = [("stop_time", "4")];
    let c = case("paper-5.1b", &sets);
    let inv = c.inverter().unwrap();
    let an = analyse(&inv, &stepper_at(&inv, 0.0).unwrap(), 0.0, c.file.step).unwrap();
    let advice = an.rate[2]
        .clone()
        .expect("theta -> delta_s takes a rate term");
    assert!(
        an.rate[0].is_none(),
        "u -> n: relative degree one, no rate term"
    );
    // The built-in rate case carries the suggestion for damping 0.7 (to its 3 digits).
    let built_in = Case::load("paper-5.1b-rate").unwrap().file.loops[2].rate_gain;
    assert!(
        (advice.suggested - built_in).abs() < 0.05,
        "{advice:?} vs {built_in}"
    );
    assert!(advice.suggested_stable);
    let max = advice.max_stable.expect("a bound at h = 0.01 s");
    let below = format!("{}", 0.8 * max);
    let above = format!("{}", 1.25 * max);
    run(&case(
        "paper-5.1b",
        &[sets[0], ("loop3_rate_gain", below.as_str())],
    ))
    .unwrap();
    let e = run(&case(
        "paper-5.1b",
        &[sets[0], ("loop3_rate_gain", above.as_str())],
    ))
    .unwrap_err();
    assert!(matches!(e, InverseError::Diverged { .. }), "{e}");
    assert!(e.to_string().contains("loop 3 (theta -> delta_s)"), "{e}");
}

#[test]
fn a_rate_term_needs_an_output_whose_rate_the_state_gives() {
    let e = case("paper-5.1b", &[("loop1_rate_gain", "1")])
        .inverter()
        .unwrap()
        .run()
        .unwrap_err()
        .to_string();
    assert!(e.contains("loop 1 (u -> n): a rate gain needs"), "{e}");
    let mut c = case("paper-5.1b", &[]);
    c.set_number("loop3_rate_gain", -1.0).unwrap();
    let e = c.inverter().unwrap().run().unwrap_err().to_string();
    assert!(e.contains("rate gain -1 must be finite and >= 0"), "{e}");
}

#[test]
fn with_a_rate_limited_stern_plane_only_the_rate_term_recovers_from_the_saturation() {
    // A real actuator's rate limit (60 deg/s): the paper's proportional pitch loop slews between
    // the limits to the end of the run; with the rate term it leaves the limit within a second.
    let limited = [("delta_s_rate_max", "60deg")];
    let p = run(&case("paper-5.1b", &limited)).unwrap();
    let r = run(&case("paper-5.1b-rate", &limited)).unwrap();
    assert!(p.swings.len() >= 10, "{} swings", p.swings.len());
    let p_last = p.at_limit[1].last().unwrap();
    assert!(
        p_last.1 >= 59.9,
        "the paper's loop is at a limit to the end: {p_last:?}"
    );
    assert!(r.swings.is_empty(), "{:?}", r.swings);
    let r_last = r.at_limit[1].last().unwrap();
    assert!(
        r_last.1 < 21.0,
        "the rate term's plane is off its limits after 21 s: {r_last:?}"
    );
    for run in [&p, &r] {
        assert!(max_rate(run, 1) <= 60f64.to_radians() * (1.0 + 1e-9));
    }
}
