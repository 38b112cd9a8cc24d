//! The classical Newton inverse, for comparison: it meets its requirements at the output times
//! where no actuator saturates, and reports the intervals it cannot meet where one does.

use invsim::case::Case;
use invsim::inverse::newton::newton_inverse;
use invsim::inverse::replay;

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
