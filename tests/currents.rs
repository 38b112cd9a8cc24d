//! Ocean currents for both vehicles: a uniform, irrotational current carries the vehicle with
//! the water (its motion relative to the water is that of still water), so on a straight run
//! the ground velocity is the still-water one plus the current, seen in the body frame, and the
//! track is the still-water track carried with the water.

use invsim::model::AuvConfig;
use invsim::model::remus100::config::RemusConfig;
use invsim::simulation::{Forward, RunSettings, ZohTable};
use nalgebra::SVector;
use std::f64::consts::PI;

const SETTINGS: RunSettings = RunSettings {
    start: 0.0,
    stop: 60.0,
    step: 0.01,
    interval: 1.0,
};

/// The last state of NPS AUV II at 1340 rpm from 5 m/s, heading 30 deg, in a current.
fn nps(speed: f64, direction_deg: f64) -> SVector<f64, 12> {
    let mut cfg = AuvConfig::default();
    cfg.set_number("current_speed", speed).unwrap();
    cfg.set_number("current_direction", direction_deg.to_radians())
        .unwrap();
    let model = cfg.build().unwrap();
    let mut u = invsim::model::Model::default_input(&model);
    u[4] = 1340.0 * PI / 30.0;
    // Moving through the water as the still-water run does: the current added to the ground
    // velocity.
    let (uc, vc) = in_body(speed, direction_deg, 30f64.to_radians());
    let mut x0 = SVector::<f64, 12>::zeros();
    x0[0] = 5.0 + uc;
    x0[1] = vc;
    x0[11] = 30f64.to_radians();
    let signal = ZohTable::constant(u);
    let run = Forward {
        model: &model,
        signal: &signal,
        settings: SETTINGS,
    };
    run.run(x0).unwrap().samples.last().unwrap().x
}

/// The last state of REMUS 100 at 1200 rpm from 2 m/s, heading 30 deg, in a current, with
/// the propeller's advance speed `wake` times the ground speed (the published model's: 0.944).
fn remus(speed: f64, direction_deg: f64, wake: f64) -> SVector<f64, 15> {
    let mut cfg = RemusConfig::default();
    cfg.set_number("wake", wake).unwrap();
    cfg.set_number("current_speed", speed).unwrap();
    cfg.set_number("current_direction", direction_deg.to_radians())
        .unwrap();
    let model = cfg.build().unwrap();
    let n = 1200.0 * PI / 30.0;
    let (uc, vc) = in_body(speed, direction_deg, 30f64.to_radians());
    let mut x0 = SVector::<f64, 15>::zeros();
    x0[0] = 2.0 + uc;
    x0[1] = vc;
    x0[11] = 30f64.to_radians();
    x0[14] = n;
    let signal = ZohTable::constant(SVector::from([0.0, 0.0, n]));
    let run = Forward {
        model: &model,
        signal: &signal,
        settings: SETTINGS,
    };
    run.run(x0).unwrap().samples.last().unwrap().x
}

/// The current (speed, direction) in the body frame of heading `psi`.
fn in_body(speed: f64, direction_deg: f64, psi: f64) -> (f64, f64) {
    let a = direction_deg.to_radians() - psi;
    (speed * a.cos(), speed * a.sin())
}

#[test]
fn both_vehicles_are_carried_by_the_water() {
    for (speed, dir) in [(0.5, 30.0), (0.5, 120.0), (1.0, -150.0)] {
        let (still, moving) = (nps(0.0, 0.0), nps(speed, dir));
        let (uc, vc) = in_body(speed, dir, moving[11]);
        assert!(
            (moving[0] - still[0] - uc).abs() < 1e-9,
            "NPS u: {} {}",
            moving[0],
            still[0]
        );
        assert!(
            (moving[1] - still[1] - vc).abs() < 1e-9,
            "NPS v: {} {}",
            moving[1],
            still[1]
        );
        assert!((moving[11] - still[11]).abs() < 1e-9, "NPS heading");
        // Its track is the still-water one carried with the water for 60 s.
        let (east, north) = (dir.to_radians().sin(), dir.to_radians().cos());
        assert!(
            (moving[6] - still[6] - 60.0 * speed * north).abs() < 1e-6,
            "NPS x"
        );
        assert!(
            (moving[7] - still[7] - 60.0 * speed * east).abs() < 1e-6,
            "NPS y"
        );
        // REMUS 100's propeller takes its advance speed from the ground speed, as the model is
        // published (docs/remus100.md): the test sets wake 0. And the model takes the current
        // in the body frame from the heading alone, so where the propeller's torque rolls the
        // vehicle (1.5 deg) the water carries it to within that roll times the current.
        let (still, moving) = (remus(0.0, 0.0, 0.0), remus(speed, dir, 0.0));
        let (uc, vc) = in_body(speed, dir, moving[11]);
        let tol = 0.03 * speed;
        assert!(
            (moving[0] - still[0] - uc).abs() < tol,
            "REMUS u: {} {}",
            moving[0],
            still[0]
        );
        assert!(
            (moving[1] - still[1] - vc).abs() < tol,
            "REMUS v: {} {}",
            moving[1],
            still[1]
        );
    }
}

#[test]
fn no_current_is_still_water_to_the_bit() {
    // The still-water path is taken exactly when the speed is 0, whatever the direction.
    assert_eq!(nps(0.0, 0.0), nps(0.0, 75.0));
    assert_eq!(remus(0.0, 0.0, 0.944), remus(0.0, 75.0, 0.944));
}

#[test]
fn remus_propeller_feels_the_ground_speed_so_a_following_current_unloads_it() {
    // A current from astern raises the ground speed, hence the advance speed: less thrust, so
    // the vehicle gains less than the current's speed (0.27 of 0.5 m/s here).
    let (still, moving) = (remus(0.0, 0.0, 0.944), remus(0.5, 30.0, 0.944));
    let gain = moving[0] - still[0];
    assert!(gain > 0.2 && gain < 0.45, "{gain}");
}
