//! The paper's cases (docs/method.md): each built-in case lands every figure in the paper's
//! acceptance band and on the README's pinned value, tracks the paper's requirement (computed here
//! from the profile formulas) within an absolute tolerance in the inverse run and on replay, and
//! replays on the plain forward model.

use invsim::case::Case;
use invsim::inverse::{InverseRun, Loop, replay};
use invsim::model::AuvModel;
use std::f64::consts::PI;

const RPM: f64 = 60.0 / (2.0 * PI);
const DEG: f64 = 180.0 / PI;

struct Ran {
    case: Case,
    model: AuvModel<f64>,
    loops: Vec<Loop>,
    run: InverseRun<12, 6>,
}

fn run(name: &str, sets: &[(&str, &str)]) -> Ran {
    let mut case = Case::load(name).unwrap();
    for (k, v) in sets {
        case.set(k, v).unwrap();
    }
    let model = case.config.build().unwrap();
    let inv = case.inverter().unwrap();
    let run = inv.run().unwrap_or_else(|e| panic!("{name}: {e}"));
    let loops = inv.loops.clone();
    Ran {
        case,
        model,
        loops,
        run,
    }
}

impl Ran {
    fn series(&self, f: impl Fn(&invsim::simulation::Sample<12, 6>) -> f64) -> Vec<(f64, f64)> {
        self.run.samples.iter().map(|s| (s.t, f(s))).collect()
    }
    fn max(&self, f: impl Fn(&invsim::simulation::Sample<12, 6>) -> f64) -> f64 {
        self.series(f)
            .iter()
            .map(|p| p.1)
            .fold(f64::NEG_INFINITY, f64::max)
    }
    fn at(&self, t: f64) -> &invsim::simulation::Sample<12, 6> {
        self.run
            .samples
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
            .unwrap()
    }
    fn rise(&self) -> f64 {
        let z0 = self.run.samples[0].x[8];
        z0 - self
            .run
            .samples
            .iter()
            .map(|s| s.x[8])
            .fold(f64::INFINITY, f64::min)
    }
    /// Whether t lies in an actuator-limit period or the 5 s after it.
    fn excluded(&self, t: f64) -> bool {
        self.run
            .at_limit
            .iter()
            .flatten()
            .any(|&(a, b)| t >= a - 1e-9 && t < b + 5.0)
    }
    /// (1) Tracking in absolute terms: the inverse run's outputs and the replay's (the found
    /// inputs on the plain forward model) against the requirement as the paper states it,
    /// computed here from the profile formulas of docs/method.md (not by the crate's profile
    /// code), outside actuator-limit periods and the 5 s after them, within [`TRACK_TOL`]. (2) The step replay
    /// within the issue's tolerances of the inverse run. Returns the worst |inverse output -
    /// requirement| per loop, in the output's SI unit.
    fn check_tracking_and_replay(&self) -> Vec<f64> {
        let name = &self.case.file.name;
        let settings = self.case.settings();
        let rep = replay(&self.model, &self.loops, &self.run, settings, false).unwrap();
        let mut worst_per_loop = Vec::new();
        for l in &self.loops {
            let tol = tolerance(name, l.output);
            let (mut w_inv, mut w_rep) = (0.0_f64, 0.0_f64);
            for (s, r) in self.run.samples.iter().zip(&rep.trajectory.samples) {
                if self.excluded(s.t) {
                    continue;
                }
                let req = required(name, l.output, s.t);
                w_inv = w_inv.max((s.x[l.output] - req).abs());
                w_rep = w_rep.max((r.x[l.output] - req).abs());
            }
            if std::env::var("PAPER_CASES_PRINT").is_ok() {
                println!(
                    "{name} output {}: inverse {w_inv:.3e}, replay {w_rep:.3e} (tolerance {:.3e})",
                    l.output, tol.0
                );
            }
            assert!(
                w_inv <= tol.0 && w_rep <= tol.0,
                "{name}: {} off its requirement by {w_inv:.3e} (inverse run), {w_rep:.3e} \
                 (replay); tolerance {:.3e} {}",
                tol.1,
                tol.0,
                tol.2
            );
            worst_per_loop.push(w_inv);
        }
        let tol = [
            0.002,
            0.0,
            0.0,
            0.1 / DEG,
            0.1 / DEG,
            0.1 / DEG,
            0.0,
            0.0,
            0.0,
            0.05 / DEG,
            0.05 / DEG,
            0.05 / DEG,
        ];
        for (s, inv) in rep.trajectory.samples.iter().zip(&self.run.samples) {
            if self.excluded(s.t) {
                continue;
            }
            for i in [0, 3, 4, 5, 9, 10, 11] {
                let d = (s.x[i] - inv.x[i]).abs();
                assert!(
                    d <= tol[i],
                    "{name}: replay of state {i} off by {d} at t = {}",
                    s.t
                );
            }
        }
        // (3) the replay held over the output interval is reported, and larger.
        let ri = replay(&self.model, &self.loops, &self.run, settings, true).unwrap();
        let worst = |r: &invsim::inverse::Replay<12, 6>| {
            r.errors
                .iter()
                .map(|e| e.max_vs_inverse)
                .fold(0.0, f64::max)
        };
        assert!(
            worst(&ri) >= worst(&rep),
            "{name}: interval replay is not worse than step replay"
        );
        worst_per_loop
    }
}

/// The absolute tracking tolerance of a case's output: (tolerance in SI, name, unit). Origin:
/// the proportional loop's steady-state error is |actuator| / K (docs/method.md), so its a priori
/// bound is the actuator's limit over the gain: 1500 rpm / 1e5 = 1.6e-3 m/s for u; 20 deg / 100
/// = 0.2 deg for theta and (in deg/s) for q and r; 20 deg / 10 = 2 deg for psi. Each tolerance is
/// that bound plus what the replay adds (inputs held over each 0.01 s step: up to 0.05 deg and
/// 4e-4 m/s here), except the heading outside 5.2b, where the rudder stays under 6 deg and the
/// bound is 0.6 deg. Measured worst values (PAPER_CASES_PRINT=1 cargo test --test paper_cases --
/// --nocapture): u 1.7e-3 m/s (4.3 replay), theta 0.22 deg (5.1b), q 0.022 deg/s, psi 0.42 deg
/// (5.2a) and 1.99 deg (5.2b, the rudder near its limit). A reference profile 0.5 s late moves u,
/// theta or psi by several times these.
fn tolerance(case: &str, output: usize) -> (f64, &'static str, &'static str) {
    match output {
        0 => (2.0e-3, "u", "m/s"),
        4 => (0.25 / DEG, "q", "rad/s"),
        5 => (0.25 / DEG, "r", "rad/s"),
        10 => (0.25 / DEG, "theta", "rad"),
        11 if case == "paper-5.2b" => (2.1 / DEG, "psi", "rad"),
        11 => (0.6 / DEG, "psi", "rad"),
        _ => panic!("no tolerance for output {output}"),
    }
}

/// The bell of docs/method.md (the paper's eq. 18): 0 at t0, `peak` at t0 + Tm/2, 0 from
/// t0 + Tm (16 s^2 (1 - s)^2, the velocity-type profile scaled to its peak).
fn bell(t: f64, t0: f64, tm: f64, peak: f64) -> f64 {
    let s = ((t - t0) / tm).clamp(0.0, 1.0);
    peak * 16.0 * s * s * (1.0 - s) * (1.0 - s)
}

/// The paper's requirement for a case's output (state index) at time t, in SI units, as the
/// paper states it (the table "The paper's cases" of docs/method.md).
fn required(case: &str, output: usize, t: f64) -> f64 {
    let r = 1.0 / DEG;
    let after = |t0: f64, v: f64| if t >= t0 { v } else { 0.0 };
    match (case, output) {
        ("paper-4.1" | "paper-4.2", 0) => 5.0 - 0.01 * (t - 20.0).max(0.0),
        ("paper-4.1" | "paper-4.2", 4) => after(50.0, -0.01),
        ("paper-4.3", 0) => 3.88,
        ("paper-4.3", 5) => after(50.0, 0.01),
        ("paper-4.1" | "paper-4.2" | "paper-4.3", 4 | 5) => 0.0,
        ("paper-5.1a", 10) => bell(t, 0.0, 40.0, 30.0 * r),
        ("paper-5.1b", 10) => bell(t, 0.0, 40.0, 60.0 * r),
        ("paper-5.1a" | "paper-5.1b", 0) => 2.0,
        ("paper-5.2a" | "paper-5.2b", 11) => bell(t, 0.0, 40.0, -30.0 * r),
        ("paper-5.2a", 0) => 3.0,
        ("paper-5.2b", 0) => 1.0,
        ("paper-5.3", 0) => 1.0 + bell(t, 0.0, 40.0, 1.1),
        (_, 10 | 11) => 0.0,
        _ => panic!("no requirement for {case} output {output}"),
    }
}

/// Two kinds of band, each figure checked against both:
/// - `paper(...)`: the acceptance band around the figure the paper reports (the README's table
///   of the paper's cases, first column), wide because our model differs in detail from the authors'; the band's
///   width is given with each figure.
/// - `pin(...)`: a regression pin on invsim's own figure, as the README's table of the paper's
///   cases prints it (to its last printed digit); it fails on any change of the model, the method
///   or the cases. The same figures, recomputed from each case's inverse solution replayed through
///   the independent NumPy model (tests/independent/replay_cases.py, run by
///   tests/python/test_replay_cases.py), agree to that digit.
fn paper(what: &str, value: f64, lo: f64, hi: f64) {
    assert!(
        (lo..=hi).contains(&value),
        "{what} = {value}: outside the paper's band {lo}..{hi}"
    );
}

fn pin(what: &str, value: f64, expected: f64, tol: f64) {
    assert!(
        (value - expected).abs() <= tol,
        "{what} = {value}: the README's figure is {expected} (+-{tol})"
    );
}

#[test]
fn case_4_1_speed_ramp_and_pitch_rate_step() {
    let r = run("paper-4.1", &[]);
    let n0 = r.run.samples[0].u[4] * RPM;
    paper("n(0) [rpm], paper: near 1340", n0, 1300.0, 1380.0);
    pin("n(0) [rpm]", n0, 1339.9, 0.05);
    // n falls with the ramp.
    let n20 = r.at(20.0).u[4];
    let n45 = r.at(45.0).u[4];
    let n100 = r.at(100.0).u[4];
    assert!(n45 < n20 && n100 < n45, "n {n20} -> {n45} -> {n100}");
    let psi = r.max(|s| s.x[11].abs()) * DEG;
    let phi = r.max(|s| s.x[9].abs()) * DEG;
    paper("max |psi| [deg], paper: < 0.001", psi, 0.0, 0.001);
    paper("max |phi| [deg], paper: < 0.001", phi, 0.0, 0.001);
    pin("max |psi| [deg]", psi, 1.7e-5, 0.05e-5);
    pin("max |phi| [deg]", phi, 3.7e-4, 0.05e-4);
    r.check_tracking_and_replay();
}

#[test]
fn case_4_2_starts_slow_and_saturates_the_propeller() {
    let r = run("paper-4.2", &[]);
    let n_iv = &r.run.at_limit[4];
    assert!(
        !n_iv.is_empty() && n_iv[0].0 == 0.0,
        "n at its limit from the start: {n_iv:?}"
    );
    assert!((r.run.samples[0].u[4] * RPM - 1500.0).abs() < 1e-9);
    let dur = n_iv[0].1 - n_iv[0].0;
    paper("time at 1500 rpm [s], paper: about 12", dur, 8.0, 16.0);
    pin("time at 1500 rpm [s]", dur, 13.38, 0.005);
    let n_settled = r.at(19.9).u[4] * RPM;
    paper(
        "settled n [rpm], paper: about 1340",
        n_settled,
        1300.0,
        1380.0,
    );
    pin("settled n [rpm]", n_settled, 1339.9, 0.05);
    r.check_tracking_and_replay();
}

#[test]
fn case_4_3_yaw_rate_step() {
    let r = run("paper-4.3", &[]);
    let n_before = r.at(49.9).u[4];
    let n_after = r.at(100.0).u[4];
    let change = (n_after - n_before).abs() / n_before * 100.0;
    // (The paper's "about 0.4 %" is not this model's 0.12 %: docs/guide/inverse.md says why. No
    // band is drawn around it; the figure is pinned, and the inverse solution replayed through
    // the independent model by tests/independent/replay_cases.py.)
    pin("steady n change [%]", change, 0.12, 0.005);
    let ds_before = r.at(49.9).u[1];
    let ds_change = r
        .series(|s| s.u[1])
        .iter()
        .filter(|p| p.0 >= 50.0)
        .map(|p| (p.1 - ds_before).abs())
        .fold(0.0, f64::max)
        * DEG;
    // The paper's own bound, to its precision.
    paper("delta_s change [deg], paper: < 0.02", ds_change, 0.0, 0.02);
    pin("delta_s change [deg]", ds_change, 0.019, 0.0005);
    // The rudder's overshoot: at its limit for 3 steps from 50 s, then -1.0 deg at 50.1 s,
    // settling to -0.67 deg.
    let iv = &r.run.at_limit[0];
    assert_eq!(iv.len(), 1, "{iv:?}");
    pin("rudder limit start [s]", iv[0].0, 50.0, 1e-9);
    pin("rudder at its limit [s]", iv[0].1 - iv[0].0, 0.03, 1e-9);
    pin("rudder at 50.1 s [deg]", r.at(50.1).u[0] * DEG, -1.0, 0.05);
    pin(
        "rudder at 100 s [deg]",
        r.at(100.0).u[0] * DEG,
        -0.67,
        0.005,
    );
    // On replay (paper: roll up to about 0.6 deg, v about 0.035 m/s, a pitch-rate transient of
    // about 0.06 deg/s; ours 3.3e-4 deg/s held over the step, 3.0e-3 over the 0.1 s interval).
    let settings = r.case.settings();
    let rep = replay(&r.model, &r.loops, &r.run, settings, false).unwrap();
    let max_rep = |i: usize| {
        rep.trajectory
            .samples
            .iter()
            .map(|s| s.x[i].abs())
            .fold(0.0, f64::max)
    };
    // (The paper's roll, "about 0.6 deg", is not this model's 0.54 deg at the paper's precision:
    // pinned only. Its sway, "about 0.035 m/s", is, to the paper's last digit.)
    pin("replay roll [deg]", max_rep(9) * DEG, 0.54, 0.005);
    paper(
        "replay v [m/s], paper: about 0.035",
        max_rep(1),
        0.0345,
        0.0355,
    );
    pin("replay v [m/s]", max_rep(1), 0.035, 0.0005);
    let q_step = rep.errors[1].max_vs_inverse * DEG;
    let rep_i = replay(&r.model, &r.loops, &r.run, settings, true).unwrap();
    let q_interval = rep_i.errors[1].max_vs_inverse * DEG;
    pin("replay q, step hold [deg/s]", q_step, 3.3e-4, 0.05e-4);
    pin("replay q, 0.1 s hold [deg/s]", q_interval, 3.0e-3, 0.05e-3);
    r.check_tracking_and_replay();
}

#[test]
fn case_5_1a_pop_up() {
    let r = run("paper-5.1a", &[]);
    let ds = r.max(|s| s.u[1].abs()) * DEG;
    paper("max |delta_s| [deg], paper: about 12", ds, 9.0, 15.0);
    pin("max |delta_s| [deg]", ds, 12.2, 0.05);
    let rise = r.rise();
    paper("rise [m], paper: about 20", rise, 17.0, 24.0);
    pin("rise [m]", rise, 20.8, 0.05);
    // Paper: heading change negligible, u stays near 2 m/s.
    assert!(r.max(|s| s.x[11].abs()) * DEG < 0.1);
    assert!(r.max(|s| (s.x[0] - 2.0).abs()) < 0.05);
    r.check_tracking_and_replay();
}

#[test]
fn case_5_1b_pop_up_saturates_the_stern_plane() {
    let r = run("paper-5.1b", &[]);
    let iv = &r.run.at_limit[1];
    assert!(!iv.is_empty(), "delta_s reaches its limit");
    // (The paper's "from about 6 s for about 10 s" is this model's at a peak of about 55 deg, not
    // 60 (docs/guide/inverse.md): at the paper's precision 4.63 s and 15.4 s differ from it, so no
    // band is drawn; the figures are pinned, and recomputed from the independent replay by
    // tests/independent/replay_cases.py.)
    let first = iv[0].0;
    pin("delta_s first at its limit [s]", first, 4.63, 0.005);
    let total = r.run.time_at_limit[1];
    pin("delta_s at its limit in all [s]", total, 15.4, 0.05);
    assert!((r.max(|s| s.u[1].abs()) * DEG - 20.0).abs() < 1e-9);
    let pitch_error = r.run.errors.iter().map(|e| e[2].abs()).fold(0.0, f64::max) * DEG;
    pin("pitch error while saturated [deg]", pitch_error, 4.8, 0.05);
    // Paper: "pitch still as required" once the plane is off its limit.
    let late = r
        .run
        .samples
        .iter()
        .zip(&r.run.errors)
        .filter(|(s, _)| s.t >= 30.0)
        .map(|(_, e)| e[2].abs())
        .fold(0.0, f64::max)
        * DEG;
    assert!(late < 0.5, "pitch error after 30 s: {late} deg");
    r.check_tracking_and_replay();
}

#[test]
fn case_5_1_sweep_rise_against_peak_pitch() {
    let case = Case::load("paper-5.1-sweep").unwrap();
    let sweep = case.file.sweep.clone().unwrap();
    assert_eq!(sweep.values.len(), 6);
    let mut rises = Vec::new();
    for v in &sweep.values {
        let r = run("paper-5.1-sweep", &[(sweep.set.as_str(), &v.to_string())]);
        rises.push((v * DEG, r.rise(), r.run.time_at_limit[1]));
    }
    // The README's rises at 10, 20, ..., 60 deg.
    for (&(p, rise, _), expected) in rises.iter().zip([7.1, 14.1, 20.8, 27.2, 33.1, 37.6]) {
        pin(&format!("rise at {p:.0} deg [m]"), rise, expected, 0.05);
    }
    for w in rises.windows(2) {
        assert!(w[1].1 > w[0].1, "rise grows with peak pitch: {rises:?}");
    }
    // Paper: about linear until about 50 deg; here within 10 % of the 10 deg slope to 40 deg.
    let k10 = rises[0].1 / rises[0].0;
    for &(p, rise, _) in rises.iter().filter(|r| r.0 <= 40.5) {
        assert!(
            ((rise / p) / k10 - 1.0).abs() < 0.10,
            "not linear at {p} deg: {rises:?}"
        );
    }
    for &(p, _, at) in rises.iter().filter(|r| r.0 <= 40.5) {
        assert_eq!(at, 0.0, "no saturation at {p} deg");
    }
    // The stern plane first reaches its limit between 45 and 50 deg (README: at 50 deg).
    let at45 = run("paper-5.1-sweep", &[("loop3_peak", "45deg")])
        .run
        .time_at_limit[1];
    assert_eq!(at45, 0.0);
    assert!(rises[4].2 > 0.0, "saturated at 50 deg: {rises:?}");
}

#[test]
fn case_5_2a_side_step() {
    let r = run("paper-5.2a", &[]);
    let dr = r.max(|s| s.u[0].abs()) * DEG;
    paper("max |delta_r| [deg], paper: about 4", dr, 2.5, 6.0);
    pin("max |delta_r| [deg]", dr, 4.1, 0.05);
    let y = r.max(|s| s.x[7].abs());
    paper("max |y| [m], paper: about 32.5", y, 28.0, 36.0);
    pin("max |y| [m]", y, 32.6, 0.05);
    assert!(r.max(|s| s.x[8].abs()) < 1.0, "z small");
    r.check_tracking_and_replay();
}

#[test]
fn case_5_2b_side_step_slow_saturates_the_rudder() {
    let r = run("paper-5.2b", &[]);
    assert!(
        (r.max(|s| s.u[0]) * DEG - 20.0).abs() < 1e-9,
        "rudder reaches +20 deg"
    );
    let iv = &r.run.at_limit[0];
    assert_eq!(iv.len(), 1, "{iv:?}");
    pin(
        "rudder at its limit [s]",
        r.run.time_at_limit[0],
        4.95,
        0.005,
    );
    // Paper: "the propeller loop visibly interacts while it is there": n rises from its
    // trim to its largest value at the end of the rudder's limit period.
    let n0 = r.run.samples[0].u[4] * RPM;
    let n_end = r.at(iv[0].1).u[4] * RPM;
    pin("n(0) [rpm]", n0, 268.0, 0.5);
    pin("n at the rudder's release [rpm]", n_end, 357.0, 0.5);
    pin("max n [rpm]", r.max(|s| s.u[4]) * RPM, n_end, 1e-9);
    r.check_tracking_and_replay();
}

#[test]
fn case_5_3_quick_hop() {
    let r = run("paper-5.3", &[]);
    let n0 = r.run.samples[0].u[4] * RPM;
    let n_max = r.max(|s| s.u[4]) * RPM;
    paper(
        "propeller change [rpm], paper: about 700",
        n_max - n0,
        500.0,
        900.0,
    );
    pin("n(0) [rpm]", n0, 268.0, 0.5);
    pin("max n [rpm]", n_max, 902.0, 0.5);
    // The deceleration reverses the propeller.
    pin("min n [rpm]", -r.max(|s| -s.u[4]) * RPM, -492.0, 0.5);
    // Paper: the other outputs stay on their references.
    let psi_e = r.run.errors.iter().map(|e| e[1].abs()).fold(0.0, f64::max) * DEG;
    let th_e = r.run.errors.iter().map(|e| e[2].abs()).fold(0.0, f64::max) * DEG;
    assert!(
        psi_e < 0.1 && th_e < 0.1,
        "psi error {psi_e}, theta error {th_e} deg"
    );
    r.check_tracking_and_replay();
}

#[test]
fn surge_trim_matches_the_closed_form() {
    // docs/method.md: u0 = K u_ref / (K + |alpha2| / (D alpha1)), n(0) = 1339.9 rpm at 5 m/s.
    let r = run("paper-4.1", &[]);
    let c = &r.model.coeffs;
    let k = 1e5;
    let u0 = k * 5.0 / (k + c.alpha2.abs() / (c.D * c.alpha1));
    assert!((r.run.x0[0] - u0).abs() < 1e-6, "{} vs {u0}", r.run.x0[0]);
    assert!((r.run.x0[0] - 4.998597).abs() < 1e-6);
    assert!((r.run.samples[0].u[4] * RPM - 1339.9).abs() < 0.05);
    assert_eq!(r.run.trim.signs, vec![1.0, -1.0, -1.0]);
    // Started from the trim the loops hold still until the references move.
    assert!((r.at(10.0).x[0] - u0).abs() < 1e-9);
}

#[test]
fn integral_option_removes_the_surge_steady_state_error() {
    let p = run("paper-4.1", &[]);
    let i = run("paper-4.1", &[("loop1_integral_gain", "5e4")]);
    let worst_p = p.check_tracking_and_replay();
    let worst_i = i.check_tracking_and_replay();
    // Proportional: the ramp leaves a surge error of n / K, about 1.3e-3 m/s (the a priori
    // bound's size); the integral action removes all but a tenth of it.
    assert!(worst_p[0] > 1.0e-3, "P surge error {}", worst_p[0]);
    assert!(
        worst_i[0] < 0.1 * worst_p[0],
        "integral error {} vs P {}",
        worst_i[0],
        worst_p[0]
    );
    // The default (no integral) results are unchanged by the option's existence.
    let again = run("paper-4.1", &[("loop1_integral_gain", "0")]);
    assert_eq!(again.run.samples, p.run.samples);
}

#[test]
fn unstable_gain_is_reported_not_nan() {
    let mut case = Case::load("paper-4.1").unwrap();
    case.set("loop1_gain", "3e5").unwrap();
    let e = case.inverter().unwrap().run().unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("unstable") && msg.contains("loop 1 (u -> n)") && msg.contains("300000"),
        "{msg}"
    );
    assert!(msg.contains("reduce"), "{msg}");
    // Rate loops at gain 1000 (the paper's limit cycles).
    let mut case = Case::load("paper-4.1").unwrap();
    case.set("loop2_gain", "1000").unwrap();
    let e = case.inverter().unwrap().run().unwrap_err();
    assert!(e.to_string().contains("loop 2 (q -> delta_s)"), "{e}");
}

#[test]
fn explicit_sign_override_and_bad_loops() {
    // An explicit sign is honoured: the wrong one makes the pitch loop positive feedback; with
    // the stern plane pinned at a limit the vehicle pitches over to -90 deg, where the Euler
    // angles end the run with a clear error.
    let mut case = Case::load("paper-5.1a").unwrap();
    case.set("loop3_sign", "1").unwrap();
    let inv = case.inverter().unwrap();
    assert_eq!(inv.loops[2].sign, Some(1.0));
    let e = inv.run().unwrap_err().to_string();
    assert!(
        e.contains("theta = -89") && e.contains("Euler-angle kinematics are singular"),
        "{e}"
    );
    let mut case = Case::load("paper-5.1a").unwrap();
    case.set("loop3_gain", "-100").unwrap();
    let e = case.inverter().unwrap().run().unwrap_err();
    assert!(e.to_string().contains("gain -100"), "{e}");
    let e = Case::load("paper-5.1a")
        .unwrap()
        .set("loop9_gain", "1")
        .unwrap_err();
    assert!(e.to_string().contains("1..3"), "{e}");
}
