//! The forward model against an implementation that is not this crate.
//!
//! Origin: tests/independent/npsauv_reference.py, a NumPy implementation of the NPS AUV II written
//! from docs/model.md alone (no code shared with or read from src/), ran the eight manoeuvres of
//! tests/independent/manoeuvres.json (a straight run from rest, a stern-plane step, a rudder turn
//! with bow planes, buoyancy and propeller changes and a saturated rudder, a turn with the
//! original propulsion and the MSS mass matrix, a reversed propeller, off-centre gravity and
//! buoyancy, rate limits and dead zones on three actuators, and a turn in a current) with RK4 at
//! h = 0.01 s and wrote the 12 states
//! every 0.1 s to the CSVs beside it. tests/python/test_independent.py checks that the script
//! still writes exactly these files.
//!
//! Tolerance: every state at every row within 1e-10 of the larger of 1 and the column's largest
//! magnitude in the same unit (m/s, rad/s, m, rad). Two correct implementations differ only in
//! the order of floating-point operations; the largest difference seen was 1.2e-14 of that
//! scale (`cargo test --test independent_reference -- --nocapture` prints it), while a 20 % error
//! in one coefficient (Zw) moves the trajectories by more than 1e-7 of it (the last test).

use invsim::model::AuvConfig;
use invsim::model::auv::{Input, State};
use invsim::simulation::{Forward, RunSettings, ZohTable};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::PathBuf;

const DEG: f64 = PI / 180.0;
const RPM: f64 = 2.0 * PI / 60.0;
const TOLERANCE: f64 = 1e-10;
const NAMES: [&str; 12] = [
    "u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
];

fn folder() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/independent")
}

fn manoeuvres() -> Vec<Value> {
    let text = std::fs::read_to_string(folder().join("manoeuvres.json")).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["manoeuvres"].as_array().unwrap().clone()
}

/// The committed reference: (time, 12 states) per row.
fn reference(name: &str) -> Vec<(f64, [f64; 12])> {
    let text = std::fs::read_to_string(folder().join(format!("{name}.csv"))).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert_eq!(&header[1..], NAMES, "{name}.csv columns");
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
            let mut x = [0.0; 12];
            x.copy_from_slice(&v[1..13]);
            (v[0], x)
        })
        .collect()
}

/// The crate's run of one manoeuvre, from the reference's first row, with `extra` settings.
fn crate_run(m: &Value, x0: [f64; 12], extra: &[(&str, &str)]) -> Vec<(f64, [f64; 12])> {
    let mut config = AuvConfig::default();
    for key in ["propulsion", "mass_matrix"] {
        if let Some(s) = m[key].as_str() {
            config.set(key, s).unwrap();
        }
    }
    if let Some(settings) = m["settings"].as_object() {
        for (k, v) in settings {
            config.set_number(k, v.as_f64().unwrap()).unwrap();
        }
    }
    for (k, v) in extra {
        config.set(k, v).unwrap();
    }
    let model = config.build().unwrap();
    let rows = m["inputs"].as_array().unwrap();
    let times = rows.iter().map(|r| r[0].as_f64().unwrap()).collect();
    let values = rows
        .iter()
        .map(|r| {
            let f = |i: usize| r[i].as_f64().unwrap();
            Input::from([
                f(1) * DEG,
                f(2) * DEG,
                f(3) * DEG,
                f(4) * DEG,
                f(5) * RPM,
                f(6),
            ])
        })
        .collect();
    let table = ZohTable::new(times, values).unwrap();
    let trajectory = Forward {
        model: &model,
        signal: &table,
        settings: RunSettings {
            start: 0.0,
            stop: m["stop"].as_f64().unwrap(),
            step: 0.01,
            interval: 0.1,
        },
    }
    .run(State::from(x0))
    .unwrap();
    trajectory
        .samples
        .iter()
        .map(|s| {
            let mut x = [0.0; 12];
            x.copy_from_slice(s.x.as_slice());
            (s.t, x)
        })
        .collect()
}

/// The largest difference of each state, relative to max(1, the column's largest magnitude).
fn worst(reference: &[(f64, [f64; 12])], ours: &[(f64, [f64; 12])]) -> [(f64, f64); 12] {
    assert_eq!(reference.len(), ours.len(), "row count");
    let mut out = [(0.0, 0.0); 12];
    for (j, o) in out.iter_mut().enumerate() {
        let scale = reference
            .iter()
            .map(|r| r.1[j].abs())
            .fold(1.0_f64, f64::max);
        for (r, c) in reference.iter().zip(ours) {
            assert!((r.0 - c.0).abs() < 1e-9, "times {} and {}", r.0, c.0);
            let d = (r.1[j] - c.1[j]).abs() / scale;
            if d > o.0 {
                *o = (d, r.0);
            }
        }
    }
    out
}

#[test]
fn forward_runs_equal_the_independent_implementation() {
    let all = manoeuvres();
    assert!(all.len() >= 8, "eight manoeuvres in manoeuvres.json");
    let mut failures = Vec::new();
    for m in &all {
        let name = m["name"].as_str().unwrap();
        let reference = reference(name);
        let ours = crate_run(m, reference[0].1, &[]);
        let w = worst(&reference, &ours);
        let (j, (d, t)) = w
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.0.total_cmp(&b.1.0))
            .unwrap();
        println!(
            "{name}: largest relative difference {d:.2e} ({} at t = {t} s)",
            NAMES[j]
        );
        for (j, (d, t)) in w.iter().enumerate() {
            if *d > TOLERANCE {
                failures.push(format!(
                    "{name}: {} differs by {d:.3e} of its scale at t = {t} s",
                    NAMES[j]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The reference is not flat: each manoeuvre moves what it is meant to move (else the
/// comparison above would prove little).
#[test]
fn the_reference_manoeuvres_excite_the_model() {
    let last = |name: &str| *reference(name).last().unwrap();
    // From rest the propeller accelerates the vehicle towards its 1340 rpm trim (4.999 m/s).
    let (_, x) = last("straight-from-rest");
    assert!(x[0] > 4.0 && x[0] < 5.0, "u {}", x[0]);
    // The stern plane at -10 deg from 2 s raises the vehicle (z negative).
    let z_min = reference("stern-plane-step")
        .iter()
        .map(|r| r.1[8])
        .fold(f64::INFINITY, f64::min);
    assert!(z_min < -20.0, "z min {z_min}");
    // +15 deg rudder: turn to port (psi decreasing), with roll and sway.
    let r18 = reference("rudder-turn")
        .into_iter()
        .find(|r| (r.0 - 18.0).abs() < 1e-9)
        .unwrap();
    assert!(r18.1[11] < -1.0, "psi at 18 s {}", r18.1[11]);
    assert!(r18.1[9].abs() > 1e-3 && r18.1[1].abs() > 1e-2);
    let (_, x) = last("original-propulsion-turn");
    assert!(x[7].abs() > 5.0, "y {}", x[7]);
    // The reversed propeller (-450 rpm from 3 s) brakes the vehicle by over 1 m/s.
    let u_min = reference("reversed-propeller")
        .iter()
        .map(|r| r.1[0])
        .fold(f64::INFINITY, f64::min);
    assert!(u_min < 2.7, "u min {u_min}");
    // The off-centre gravity and buoyancy roll and pitch the vehicle at rest on its trim.
    let r1 = reference("off-centre-turn")[10].1;
    assert!(r1[9].abs() > 1e-6 && r1[10].abs() > 1e-6, "{r1:?}");
    // The rate-limited rudder takes 3 s to its 15 deg (5 deg/s, less its 2 deg dead zone).
    let rl = reference("rate-limits-and-dead-zones");
    let r_at = |t: f64| rl.iter().find(|r| (r.0 - t).abs() < 1e-9).unwrap().1[5];
    assert!(
        r_at(3.0).abs() < r_at(6.0).abs(),
        "yaw rate grows as the rudder ramps"
    );
    // The current (0.8 m/s towards 60 deg) carries the vehicle east while the rudder turns it
    // to port, west.
    let (_, x) = last("current-turn");
    assert!(x[7] > 1.0, "y {}", x[7]);
}

/// The comparison has teeth: Zw 20 % larger in the crate fails it by orders of magnitude.
#[test]
fn a_twenty_percent_error_in_zw_is_caught() {
    let m = manoeuvres()
        .into_iter()
        .find(|m| m["name"] == "stern-plane-step")
        .unwrap();
    let reference = reference("stern-plane-step");
    let zw = (-0.3 * 1.2).to_string();
    let ours = crate_run(&m, reference[0].1, &[("Zw", &zw)]);
    let w = worst(&reference, &ours);
    let d = w.iter().map(|x| x.0).fold(0.0, f64::max);
    println!("Zw x 1.2: largest relative difference {d:.3e}");
    assert!(
        d > 1e3 * TOLERANCE,
        "Zw x 1.2 moved the run by only {d:.3e}"
    );
}
