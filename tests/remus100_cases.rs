//! The REMUS 100's built-in cases: each tracks its requirement (computed here from the profile
//! formulas, not by the crate's profile code), its commands replayed through the vehicle with
//! its actuator lags fly the same manoeuvre, the actuators' own positions stay within their
//! limits, the figures the descriptions quote hold (pins, labelled as such), and the current
//! changes what the turn needs. Bad input gets a clear error.

use invsim::case::Case;
use invsim::case::run::run_vehicle_case;
use invsim::inverse::InverseRun;
use invsim::model::remus100::{REMUS_INPUTS, REMUS_STATES, Remus100};
use invsim::report::summary::Summary;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const RPM: f64 = 60.0 / (2.0 * PI);
type Run = InverseRun<REMUS_STATES, REMUS_INPUTS>;

fn run(name: &str, sets: &[(&str, &str)]) -> (Case, Run, Summary) {
    let mut case = Case::load(name).unwrap();
    for (k, v) in sets {
        case.set(k, v).unwrap();
    }
    let (run, summary) =
        run_vehicle_case::<Remus100<f64>, REMUS_STATES, REMUS_INPUTS>(&case, false, None)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
    (case, run, summary)
}

/// 10 s^3 - 15 s^4 + 6 s^5 over [start, start + duration], then 1.
fn smooth_step(t: f64, start: f64, duration: f64) -> f64 {
    let s = ((t - start) / duration).clamp(0.0, 1.0);
    s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
}

/// 16 s^2 (1 - s)^2 over [start, start + duration] (peak 1 at the middle), else 0.
fn bell(t: f64, start: f64, duration: f64) -> f64 {
    let s = (t - start) / duration;
    if (0.0..=1.0).contains(&s) {
        16.0 * s * s * (1.0 - s) * (1.0 - s)
    } else {
        0.0
    }
}

/// The largest |achieved - required| of state `i` over the run.
fn worst(run: &Run, i: usize, required: impl Fn(f64) -> f64) -> f64 {
    run.samples
        .iter()
        .map(|s| (s.x[i] - required(s.t)).abs())
        .fold(0.0, f64::max)
}

fn peak(run: &Run, f: impl Fn(&invsim::simulation::Sample<15, 3>) -> f64) -> f64 {
    run.samples.iter().map(f).fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn the_turns_track_their_heading_and_speed_and_the_current_asks_more_of_the_rudder() {
    let mut rudder = Vec::new();
    for (name, speed) in [("remus100-turn", 1.8), ("remus100-turn-current", 1.8)] {
        let (_, run, summary) = run(name, &[]);
        // The requirement: u = 1.8 m/s, psi a 45 deg smooth step from 5 s over 20 s, theta 0.
        let e_u = worst(&run, 0, |_| speed);
        let e_psi = worst(&run, 11, |t| 45.0 * DEG * smooth_step(t, 5.0, 20.0));
        let e_theta = worst(&run, 10, |_| 0.0);
        assert!(e_u < 0.02, "{name}: u misses 1.8 m/s by {e_u}");
        assert!(e_psi < 0.2 * DEG, "{name}: psi error {} deg", e_psi / DEG);
        assert!(
            e_theta < 0.01 * DEG,
            "{name}: theta error {} deg",
            e_theta / DEG
        );
        // The replays through the whole model (commands through the lags) fly it too.
        for (k, r) in &summary.replay_step {
            assert!(r.max_vs_inverse < 1e-3, "{name} {k}: {}", r.max_vs_inverse);
        }
        // The rudder never reaches its 15 deg limit: the applied position stays inside it.
        assert!(run.at_limit[0].is_empty(), "{name}: {:?}", run.at_limit[0]);
        let applied = peak(&run, |s| s.x[12].abs());
        assert!(applied < 15.0 * DEG, "{name}: {}", applied / DEG);
        rudder.push(applied / DEG);
    }
    // Pins (the descriptions quote them): 11.1 deg in still water, 13.7 deg in the current.
    assert!((rudder[0] - 11.1).abs() < 0.05, "still water {}", rudder[0]);
    assert!(
        (rudder[1] - 13.7).abs() < 0.05,
        "cross current {}",
        rudder[1]
    );
}

#[test]
fn in_the_cross_current_the_vehicle_drifts_east_and_the_propeller_eases_downstream() {
    let (_, still, _) = run("remus100-turn", &[]);
    let (_, current, s) = run("remus100-turn-current", &[]);
    // Ground speed held: in water flowing east at 0.5 m/s the turn to the east (45 deg) goes
    // downstream, so the propeller needs less (pin: 959 rpm, the description's figure).
    let n_min = s.figures["min_n_rpm"];
    assert!((n_min - 959.1).abs() < 1.0, "min n {n_min} rpm");
    let n_still = still
        .samples
        .iter()
        .map(|p| p.u[2])
        .fold(f64::INFINITY, f64::min)
        * RPM;
    assert!(n_still > n_min + 50.0, "{n_still} vs {n_min}");
    // The ground track: east (y) further in the current, which v (ground) shows from the start.
    let y = |r: &Run| r.samples.last().unwrap().x[7];
    assert!(
        y(&current) > y(&still) + 5.0,
        "{} vs {}",
        y(&current),
        y(&still)
    );
}

#[test]
fn the_popup_tracks_its_pitch_bell_and_the_stern_plane_nears_its_limit() {
    let (_, popup, summary) = run("remus100-popup", &[]);
    let e_theta = worst(&popup, 10, |t| 20.0 * DEG * bell(t, 0.0, 30.0));
    assert!(e_theta < 0.3 * DEG, "theta error {} deg", e_theta / DEG);
    assert!(worst(&popup, 0, |_| 1.5) < 0.02);
    assert!(popup.at_limit[1].is_empty());
    // Pins: the stern plane peaks at 14.1 deg of 15, the vehicle rises 7.4 m.
    let stern = peak(&popup, |s| s.x[13].abs()) / DEG;
    assert!((stern - 14.1).abs() < 0.05, "{stern}");
    assert!((summary.figures["rise_m"] - 7.43).abs() < 0.02);
    // The summary gives both the commands and the applied positions, with the limit.
    let actual = &summary.actuators["delta_s_actual"];
    assert!((actual.limit - 15.0 * DEG).abs() < 1e-12);
    assert!((actual.min.abs() / DEG - stern).abs() < 0.05);
    assert!(summary.actuators.contains_key("delta_s"));
    // A 30 deg peak is more than the stern plane can give: at its limit, for a pinned 13.9 s.
    let (_, run30, s30) = run("remus100-popup", &[("loop3_peak", "30deg")]);
    assert!(!run30.at_limit[1].is_empty());
    let seconds = s30.actuators["delta_s_actual"].seconds_at_limit;
    assert!((seconds - 13.9).abs() < 0.1, "{seconds}");
    // While it sits there its state stays where the step that reached the limit left it: past
    // the limit by at most one step's travel (the command at twice the limit moves it by
    // 15 deg x h / T_delta = 1.5 deg per step), the applied position clipped to the limit.
    for s in &run30.samples {
        assert!(s.x[13].abs() <= 16.5 * DEG, "{}", s.x[13] / DEG);
    }
    let shown = &s30.actuators["delta_s_actual"];
    assert!(shown.min >= -15.0 * DEG && shown.max <= 15.0 * DEG);
}

#[test]
fn the_lag_cancelling_rate_gains_are_what_lets_the_gains_be_high() {
    // Without the rate terms that cancel the 0.1 s fin lags the heading and pitch loops at gain
    // 100 have unstable modes at the trim (the run then limit-cycles against the commands'
    // range) and track ten times worse; with them the same gains track to 0.2 deg
    // (docs/remus100.md).
    let lagged = [("loop2_rate_gain", "0"), ("loop3_rate_gain", "0")];
    let mut case = Case::load("remus100-turn").unwrap();
    for (k, v) in lagged {
        case.set(k, v).unwrap();
    }
    let an = invsim::case::run::analyse_vehicle_case(&case, 0.0, 0.7).unwrap();
    assert!(
        !an.unstable_modes.is_empty(),
        "no unstable mode without lag cancellation: {:?}",
        an.eigenvalues
    );
    let cancelled = Case::load("remus100-turn").unwrap();
    let an = invsim::case::run::analyse_vehicle_case(&cancelled, 0.0, 0.7).unwrap();
    assert!(an.unstable_modes.is_empty(), "{:?}", an.unstable_modes);
    let (_, with, _) = run("remus100-turn", &[]);
    let (_, without, _) = run("remus100-turn", &lagged);
    let psi = |r: &Run| worst(r, 11, |t| 45.0 * DEG * smooth_step(t, 5.0, 20.0));
    assert!(
        psi(&without) > 5.0 * psi(&with),
        "{} vs {}",
        psi(&without),
        psi(&with)
    );
}

#[test]
fn bad_vehicle_settings_are_refused_naming_what_is_wrong() {
    let err = |text: &str| Case::parse(text, "t.json").unwrap_err().to_string();
    let loops = r#""loops": [{"output": "u", "actuator": "n", "gain": 8000, "reference": [{"kind": "constant", "value": 1.5}]}]"#;
    // An unknown vehicle: the valid ones listed.
    let e = err(&format!(
        r#"{{"name": "a", "vehicle": "remus600", "stop_time": 5, {loops}}}"#
    ));
    assert!(
        e.contains("remus600") && e.contains("nps-auv-ii") && e.contains("remus100"),
        "{e}"
    );
    // A setting of the other vehicle: named as such.
    let e = err(&format!(
        r#"{{"name": "a", "vehicle": "remus100", "stop_time": 5, "parameters": {{"Zw": -0.3}}, {loops}}}"#
    ));
    assert!(
        e.contains("t.json:1: parameters.Zw") && e.contains("a setting of NPS AUV II"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{"name": "a", "stop_time": 5, "parameters": {{"diam": 0.3}}, {loops}}}"#
    ));
    assert!(e.contains("diam") && e.contains("REMUS 100"), "{e}");
    // Non-physical dimensions and currents.
    for (p, says) in [
        (r#""diam": 0"#, "diam"),
        (r#""diam": -0.2"#, "diam"),
        (r#""L": 0.19"#, "greater than the diameter"),
        (r#""current_speed": 3.5"#, "0 to 3 m/s"),
        (r#""zg": -0.01"#, "righting moment"),
    ] {
        let e = err(&format!(
            r#"{{"name": "a", "vehicle": "remus100", "stop_time": 5, "parameters": {{{p}}}, {loops}}}"#
        ));
        assert!(e.contains(says), "{p}: {e}");
    }
    // Through --set: the same checks, and a non-finite current.
    let mut c = Case::load("remus100-turn").unwrap();
    for (name, v, says) in [
        ("current_speed", "NaN", "finite"),
        ("current_speed", "inf", "finite"),
        ("current_speed", "-0.5", "0 to 3 m/s"),
        ("L", "0.1", "greater than the diameter"),
        ("Zw", "1", "NPS AUV II"),
    ] {
        let e = c.set(name, v).unwrap_err().to_string();
        assert!(e.contains(says), "{name}={v}: {e}");
    }
    // An NPS AUV II state in a REMUS case's loop.
    let e = err(
        r#"{"name": "a", "vehicle": "remus100", "stop_time": 5, "loops": [{"output": "u", "actuator": "delta_bp", "gain": 1, "reference": [{"kind": "constant", "value": 0}]}]}"#,
    );
    assert!(
        e.contains("delta_bp") && e.contains("delta_r, delta_s, n"),
        "{e}"
    );
}
