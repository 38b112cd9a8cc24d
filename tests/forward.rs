//! Forward runs: RK4 order and grid, zero-order hold, saturation in the loop, symmetry, rest.

use invsim::model::auv::{Input, State};
use invsim::model::{AuvConfig, AuvModel};
use invsim::simulation::{Forward, RunSettings, Trajectory, ZohTable};
use std::f64::consts::PI;

const RPM: f64 = 2.0 * PI / 60.0;

fn run(
    model: &AuvModel<f64>,
    table: &ZohTable<6>,
    x0: State<f64>,
    stop: f64,
    step: f64,
    interval: f64,
) -> Trajectory<12, 6> {
    Forward {
        model,
        signal: table,
        settings: RunSettings {
            start: 0.0,
            stop,
            step,
            interval,
        },
    }
    .run(x0)
    .unwrap()
}

fn cmd(dr: f64, ds: f64, rpm: f64) -> Input<f64> {
    Input::from([dr, ds, 0.0, 0.0, rpm * RPM, 53400.0])
}

fn cruising(u: f64) -> State<f64> {
    let mut x = State::zeros();
    x[0] = u;
    x
}

#[test]
fn rk4_converges_at_fourth_order() {
    let model = AuvConfig::default().build().unwrap();
    let table = ZohTable::constant(cmd(0.15, -0.1, 1200.0));
    let x0 = cruising(3.0);
    let end = |h: f64| {
        run(&model, &table, x0, 8.0, h, 8.0)
            .samples
            .last()
            .unwrap()
            .x
    };
    let reference = end(0.2 / 64.0);
    let e1 = (end(0.2) - reference).norm();
    let e2 = (end(0.1) - reference).norm();
    let ratio = e1 / e2;
    assert!(
        ratio > 13.0 && ratio < 19.0,
        "error ratio {ratio} (e1 {e1}, e2 {e2})"
    );
    // h = 0.01 s is converged (docs/model.md section 9: ~1e-13).
    let d = (end(0.01) - end(0.005)).amax();
    assert!(d < 1e-9, "h=0.01 vs 0.005 differ by {d}");
}

#[test]
fn grid_rows_and_zero_order_hold() {
    let model = AuvConfig::default().build().unwrap();
    // Rudder step at t = 0.3 s (not a multiple of the step in binary floating point).
    let table = ZohTable::new(
        vec![0.0, 0.3],
        vec![cmd(0.0, 0.0, 1000.0), cmd(0.1, 0.0, 1000.0)],
    )
    .unwrap();
    let tr = run(&model, &table, cruising(3.0), 1.05, 0.01, 0.1);
    let times: Vec<f64> = tr.samples.iter().map(|s| s.t).collect();
    assert_eq!(times.len(), 12, "{times:?}");
    assert_eq!(times[0], 0.0);
    assert_eq!(times[11], 1.05, "the last row lands on the stop time");
    assert!((times[3] - 0.3).abs() < 1e-15);
    assert_eq!(tr.samples[2].u[0], 0.0);
    assert_eq!(
        tr.samples[3].u[0], 0.1,
        "the row at t = 0.3 shows the input applied from 0.3"
    );
    // Hardly any yaw before the rudder acts (only the inertia coupling of the surge change).
    assert!(tr.samples[3].x[5].abs() < 1e-6);
    assert!(
        tr.samples[4].x[5] < -1e-4,
        "positive rudder gives a negative yaw rate"
    );
}

#[test]
fn saturation_is_applied_before_the_model_sees_the_input() {
    let model = AuvConfig::default().build().unwrap();
    let big = ZohTable::constant(cmd(1.0, 0.0, 3000.0));
    let at_limit = ZohTable::constant(cmd(20f64.to_radians(), 0.0, 1500.0));
    let a = run(&model, &big, cruising(3.0), 5.0, 0.01, 1.0);
    let b = run(&model, &at_limit, cruising(3.0), 5.0, 0.01, 1.0);
    assert_eq!(a.samples.last().unwrap().x, b.samples.last().unwrap().x);
    assert_eq!(a.samples[0].u[4], 1500.0 * RPM);
    assert!((a.time_at_limit[0] - 5.0).abs() < 1e-9);
    assert!((a.time_at_limit[4] - 5.0).abs() < 1e-9);
    assert_eq!(a.time_at_limit[1], 0.0);
}

#[test]
fn rate_limit_slows_a_step() {
    let mut cfg = AuvConfig::default();
    cfg.set("delta_r_rate_max", "10deg").unwrap();
    let model = cfg.build().unwrap();
    let table = ZohTable::new(
        vec![0.0, 1.0],
        vec![cmd(0.0, 0.0, 1000.0), cmd(0.1, 0.0, 1000.0)],
    )
    .unwrap();
    let tr = run(&model, &table, cruising(3.0), 2.0, 0.01, 0.1);
    // 0.1 rad at 10 deg/s takes 0.573 s; the row at t shows the value applied on the step that
    // starts at t, so at 1.2 s the rudder has moved over 21 steps.
    let at = |t: f64| {
        tr.samples
            .iter()
            .find(|s| (s.t - t).abs() < 1e-9)
            .unwrap()
            .u[0]
    };
    assert!(
        (at(1.0) - 0.01 * 10f64.to_radians()).abs() < 1e-12,
        "{}",
        at(1.0)
    );
    assert!(
        (at(1.2) - 0.21 * 10f64.to_radians()).abs() < 1e-9,
        "{}",
        at(1.2)
    );
    assert_eq!(at(1.7), 0.1);
}

#[test]
fn rudder_plus_and_minus_give_mirrored_lateral_responses() {
    // Exactly mirrored when the products of inertia that break port/starboard symmetry are 0.
    let mut cfg = AuvConfig::default();
    cfg.set("Ixy", "0").unwrap();
    cfg.set("Iyz", "0").unwrap();
    let model = cfg.build().unwrap();
    let lateral = [1, 3, 5, 7, 9, 11]; // v p r y phi psi
    let check = |model: &AuvModel<f64>, tol: f64| {
        let p = run(
            model,
            &ZohTable::constant(cmd(0.1, 0.0, 1200.0)),
            cruising(4.0),
            30.0,
            0.01,
            1.0,
        );
        let m = run(
            model,
            &ZohTable::constant(cmd(-0.1, 0.0, 1200.0)),
            cruising(4.0),
            30.0,
            0.01,
            1.0,
        );
        for (sp, sm) in p.samples.iter().zip(&m.samples) {
            for i in 0..12 {
                let (a, b) = (sp.x[i], sm.x[i]);
                let mirrored = if lateral.contains(&i) { -b } else { b };
                let scale = p.samples.iter().map(|s| s.x[i].abs()).fold(1e-12, f64::max);
                assert!(
                    (a - mirrored).abs() <= tol * scale,
                    "state {i} at t = {}: {a} vs {b}",
                    sp.t
                );
            }
        }
        assert!(p.samples.last().unwrap().x[11] < -0.5, "the vehicle turned");
    };
    check(&model, 1e-12);
    // With the default products of inertia the mirror is approximate.
    check(&AuvConfig::default().build().unwrap(), 2e-2);
}

#[test]
fn start_from_rest_with_the_bilinear_model() {
    let model = AuvConfig::default().build().unwrap();
    let tr = run(
        &model,
        &ZohTable::constant(cmd(0.0, 0.0, 1000.0)),
        State::zeros(),
        100.0,
        0.01,
        0.1,
    );
    let last = tr.samples.last().unwrap();
    assert!(
        tr.samples
            .iter()
            .all(|s| s.x.iter().chain(s.y.iter()).all(|v| v.is_finite()))
    );
    // It accelerates towards the 1000 rpm trim (3.7306 m/s) and gets close within 100 s.
    assert!(last.x[0] > 3.0 && last.x[0] < 3.7306, "u = {}", last.x[0]);
    // And a run from rest with the propeller still stays at rest.
    let tr = run(
        &model,
        &ZohTable::constant(cmd(0.0, 0.0, 0.0)),
        State::zeros(),
        5.0,
        0.01,
        1.0,
    );
    assert_eq!(tr.samples.last().unwrap().x, State::zeros());
}

#[test]
fn shaft_outputs() {
    let cfg = AuvConfig::default();
    let model = cfg.build().unwrap();
    let table = ZohTable::new(
        vec![0.0, 1.0],
        vec![cmd(0.0, 0.0, 1000.0), cmd(0.0, 0.0, 1100.0)],
    )
    .unwrap();
    let tr = run(&model, &table, cruising(3.0), 2.0, 0.01, 0.1);
    let c = cfg.coeffs;
    let n0 = 1000.0 * RPM;
    let steady = 0.5 * c.rho * c.C_D * n0 * n0 * c.R_disc.powi(3);
    let s0 = &tr.samples[0];
    assert!((s0.y[0] - steady).abs() < 1e-9, "torque {}", s0.y[0]);
    assert!((s0.y[1] - steady * n0).abs() < 1e-6, "power");
    // At t = 1 the step in n is differentiated over one internal step.
    let s1 = tr
        .samples
        .iter()
        .find(|s| (s.t - 1.0).abs() < 1e-9)
        .unwrap();
    let n1 = 1100.0 * RPM;
    let expect = c.I_o * (n1 - n0) / 0.01 + 0.5 * c.rho * c.C_D * n1 * n1 * c.R_disc.powi(3);
    assert!((s1.y[0] - expect).abs() < 1e-6, "{} vs {expect}", s1.y[0]);
    // Thrust is positive below the trim speed.
    assert!(s0.y[2] > 0.0);
}

#[test]
fn bad_run_settings_are_refused() {
    let model = AuvConfig::default().build().unwrap();
    let table = ZohTable::constant(cmd(0.0, 0.0, 1000.0));
    for (step, interval, stop) in [
        (0.0, 0.1, 1.0),
        (0.01, 0.015, 1.0),
        (0.01, 0.1, -1.0),
        (f64::NAN, 0.1, 1.0),
    ] {
        let r = Forward {
            model: &model,
            signal: &table,
            settings: RunSettings {
                start: 0.0,
                stop,
                step,
                interval,
            },
        }
        .run(cruising(1.0));
        assert!(r.is_err(), "step {step} interval {interval} stop {stop}");
    }
}
