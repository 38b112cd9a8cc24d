//! The paper's cases (mission.md): each built-in case reproduces the paper's figures within the
//! acceptance bands, tracks its requirements within the proportional loop's own bound, and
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
    /// (1) own tracking within max|w|/K + 10 %; (2) step replay within the tolerances.
    /// Returns the worst error / bound ratio of (1) per loop.
    fn check_tracking_and_replay(&self) -> Vec<f64> {
        let name = &self.case.file.name;
        let mut ratios = Vec::new();
        for (k, l) in self.loops.iter().enumerate() {
            let kept: Vec<usize> = (0..self.run.samples.len())
                .filter(|&i| !self.excluded(self.run.samples[i].t))
                .collect();
            let wmax = kept
                .iter()
                .map(|&i| self.run.samples[i].u[l.actuator].abs())
                .fold(0.0, f64::max);
            let bound = wmax / l.gain * 1.1;
            let emax = kept
                .iter()
                .map(|&i| self.run.errors[i][k].abs())
                .fold(0.0, f64::max);
            assert!(
                emax <= bound + 1e-15,
                "{name} loop {}: error {emax} above bound {bound}",
                k + 1
            );
            ratios.push(emax / bound.max(1e-300));
        }
        let settings = self.case.settings();
        let rep = replay(&self.model, &self.loops, &self.run, settings, false).unwrap();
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
        ratios
    }
}

#[test]
fn case_4_1_speed_ramp_and_pitch_rate_step() {
    let r = run("paper-4.1", &[]);
    let n0 = r.run.samples[0].u[4] * RPM;
    assert!((1300.0..=1380.0).contains(&n0), "n(0) = {n0} rpm");
    // n falls with the ramp.
    let n20 = r.at(20.0).u[4];
    let n45 = r.at(45.0).u[4];
    let n100 = r.at(100.0).u[4];
    assert!(n45 < n20 && n100 < n45, "n {n20} -> {n45} -> {n100}");
    let psi = r.max(|s| s.x[11].abs()) * DEG;
    let phi = r.max(|s| s.x[9].abs()) * DEG;
    assert!(
        psi < 0.001 && phi < 0.001,
        "|psi| {psi} deg, |phi| {phi} deg"
    );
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
    let dur = n_iv[0].1 - n_iv[0].0;
    assert!((8.0..=16.0).contains(&dur), "n at 1500 rpm for {dur} s");
    assert!((r.run.samples[0].u[4] * RPM - 1500.0).abs() < 1e-9);
    let n_settled = r.at(19.9).u[4] * RPM;
    assert!(
        (1300.0..=1380.0).contains(&n_settled),
        "settles at {n_settled} rpm"
    );
    r.check_tracking_and_replay();
}

#[test]
fn case_4_3_yaw_rate_step() {
    let r = run("paper-4.3", &[]);
    let n_before = r.at(49.9).u[4];
    let n_after = r.at(100.0).u[4];
    let change = (n_after - n_before).abs() / n_before * 100.0;
    assert!(
        (0.05..=1.0).contains(&change),
        "steady n changes by {change} %"
    );
    let ds_before = r.at(49.9).u[1];
    let ds_change = r
        .series(|s| s.u[1])
        .iter()
        .filter(|p| p.0 >= 50.0)
        .map(|p| (p.1 - ds_before).abs())
        .fold(0.0, f64::max)
        * DEG;
    assert!(ds_change < 0.05, "delta_s changes by {ds_change} deg");
    // Rudder: first peak after t = 50 s exceeds its later steady value.
    let peak = r
        .series(|s| s.u[0].abs())
        .iter()
        .filter(|p| p.0 >= 50.0 && p.0 <= 52.0)
        .map(|p| p.1)
        .fold(0.0, f64::max);
    let steady = r.at(100.0).u[0].abs();
    assert!(
        peak > steady && steady > 0.0,
        "rudder peak {peak} vs steady {steady}"
    );
    r.check_tracking_and_replay();
}

#[test]
fn case_5_1a_pop_up() {
    let r = run("paper-5.1a", &[]);
    let ds = r.max(|s| s.u[1].abs()) * DEG;
    assert!((9.0..=15.0).contains(&ds), "max |delta_s| {ds} deg");
    let rise = r.rise();
    assert!((17.0..=24.0).contains(&rise), "rise {rise} m");
    assert!(r.max(|s| s.x[11].abs()) * DEG < 0.1);
    assert!(r.max(|s| (s.x[0] - 2.0).abs()) < 0.05);
    let ratios = r.check_tracking_and_replay();
    // The pitch loop works its bound: the error is proportional to the stern plane.
    assert!(ratios[2] > 0.8, "{ratios:?}");
}

#[test]
fn case_5_1b_pop_up_saturates_the_stern_plane() {
    let r = run("paper-5.1b", &[]);
    let iv = &r.run.at_limit[1];
    assert!(!iv.is_empty(), "delta_s reaches its limit");
    let first = iv[0].0;
    assert!(
        (3.5..=9.0).contains(&first),
        "first at the limit at {first} s"
    );
    let total = r.run.time_at_limit[1];
    assert!(
        (6.0..=16.0).contains(&total),
        "at the limit {total} s in all"
    );
    assert!((r.max(|s| s.u[1].abs()) * DEG - 20.0).abs() < 1e-9);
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
    for w in rises.windows(2) {
        assert!(w[1].1 > w[0].1, "rise grows with peak pitch: {rises:?}");
    }
    let k10 = rises[0].1 / rises[0].0;
    for &(p, rise, _) in rises.iter().filter(|r| r.0 <= 40.5) {
        assert!(
            ((rise / p) / k10 - 1.0).abs() < 0.10,
            "not linear at {p} deg: {rises:?}"
        );
        let _ = rise;
    }
    for &(p, _, at) in rises.iter().filter(|r| r.0 <= 40.5) {
        assert_eq!(at, 0.0, "no saturation at {p} deg");
    }
    // The stern plane first reaches its limit between 45 and 60 deg.
    let at45 = run("paper-5.1-sweep", &[("loop3_peak", "45deg")])
        .run
        .time_at_limit[1];
    assert_eq!(at45, 0.0);
    assert!(rises[5].2 > 0.0, "saturated at 60 deg");
}

#[test]
fn case_5_2a_side_step() {
    let r = run("paper-5.2a", &[]);
    let dr = r.max(|s| s.u[0].abs()) * DEG;
    assert!((2.5..=6.0).contains(&dr), "max |delta_r| {dr} deg");
    let y = r.max(|s| s.x[7].abs());
    assert!((28.0..=36.0).contains(&y), "max |y| {y} m");
    assert!(r.max(|s| s.x[8].abs()) < 1.0);
    r.check_tracking_and_replay();
}

#[test]
fn case_5_2b_side_step_slow_saturates_the_rudder() {
    let r = run("paper-5.2b", &[]);
    assert!(
        (r.max(|s| s.u[0]) * DEG - 20.0).abs() < 1e-9,
        "rudder reaches +20 deg"
    );
    assert!(r.run.time_at_limit[0] > 0.0);
    r.check_tracking_and_replay();
}

#[test]
fn case_5_3_quick_hop() {
    let r = run("paper-5.3", &[]);
    let dn = (r.max(|s| s.u[4]) - r.run.samples[0].u[4]) * RPM;
    assert!((500.0..=900.0).contains(&dn), "propeller change {dn} rpm");
    let psi_e = r.run.errors.iter().map(|e| e[1].abs()).fold(0.0, f64::max) * DEG;
    let th_e = r.run.errors.iter().map(|e| e[2].abs()).fold(0.0, f64::max) * DEG;
    assert!(
        psi_e < 0.1 && th_e < 0.1,
        "psi error {psi_e}, theta error {th_e} deg"
    );
    // The deceleration reverses the propeller.
    assert!(r.max(|s| -s.u[4]) > 0.0);
    r.check_tracking_and_replay();
}

#[test]
fn surge_trim_matches_the_closed_form() {
    // mission.md: u0 = K u_ref / (K + |alpha2| / (D alpha1)), n(0) = 1339.9 rpm at 5 m/s.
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
    let ratios_p = p.check_tracking_and_replay();
    let ratios_i = i.check_tracking_and_replay();
    // Proportional: the surge error sits on its bound; integral: within a tenth of the same bound.
    assert!(ratios_p[0] > 0.8, "{ratios_p:?}");
    let bound_p = |r: &Ran| {
        r.run
            .samples
            .iter()
            .filter(|s| !r.excluded(s.t))
            .map(|s| s.u[4].abs())
            .fold(0.0, f64::max)
            / 1e5
            * 1.1
    };
    let emax_i = i
        .run
        .errors
        .iter()
        .zip(&i.run.samples)
        .filter(|(_, s)| !i.excluded(s.t))
        .map(|(e, _)| e[0].abs())
        .fold(0.0, f64::max);
    assert!(
        emax_i < 0.1 * bound_p(&p),
        "integral error {emax_i} vs P bound {}",
        bound_p(&p)
    );
    assert!(ratios_i[0] < 0.1);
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
