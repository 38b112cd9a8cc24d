//! The REMUS 100 forward model against an implementation that is not this crate.
//!
//! Origin: tests/independent/remus100/remus100_reference.py, a NumPy implementation of the REMUS
//! 100 written from docs/remus100.md alone (matrix form: full Coriolis matrices, H-matrix
//! transforms, a linear solve for the accelerations; no code shared with or read from src/), ran
//! the manoeuvres of tests/independent/remus100/manoeuvres.json (from rest; a rudder turn into a
//! saturated rudder and propeller; a dive with a reversed propeller; a turn in a 0.5 m/s cross
//! current; a larger hull with off-centre gravity and buoyancy in a current, other lags) with RK4
//! at h = 0.01 s and wrote the 15 states every 0.1 s to the CSVs beside it.
//! tests/python/test_independent.py checks that the script still writes exactly these files.
//!
//! Tolerance: every state at every row within 1e-10 of the larger of 1 and the column's largest
//! magnitude in the same unit, as for NPS AUV II (tests/independent_reference.rs); a 10 % error
//! in one coefficient (the stern planes' lift) fails it by orders of magnitude (the last test).

use invsim::model::remus100::REMUS_STATE_NAMES;
use invsim::model::remus100::config::RemusConfig;
use invsim::simulation::{Forward, RunSettings, ZohTable};
use nalgebra::SVector;
use serde_json::Value;
use std::f64::consts::PI;
use std::path::PathBuf;

const DEG: f64 = PI / 180.0;
const RPM: f64 = 2.0 * PI / 60.0;
const TOLERANCE: f64 = 1e-10;
type Row = (f64, [f64; 15]);

fn folder() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/independent/remus100")
}

fn manoeuvres() -> Vec<Value> {
    let text = std::fs::read_to_string(folder().join("manoeuvres.json")).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["manoeuvres"].as_array().unwrap().clone()
}

/// The committed reference: (time, 15 states) per row.
fn reference(name: &str) -> Vec<Row> {
    let text = std::fs::read_to_string(folder().join(format!("{name}.csv"))).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert_eq!(&header[1..], REMUS_STATE_NAMES, "{name}.csv columns");
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
            let mut x = [0.0; 15];
            x.copy_from_slice(&v[1..16]);
            (v[0], x)
        })
        .collect()
}

/// The crate's run of one manoeuvre from the reference's first row, with `extra` settings.
fn crate_run(m: &Value, x0: [f64; 15], extra: &[(&str, f64)]) -> Vec<Row> {
    let mut config = RemusConfig::default();
    if let Some(s) = m["settings"].as_object() {
        for (k, v) in s {
            config.set_number(k, v.as_f64().unwrap()).unwrap();
        }
    }
    if let Some(c) = m["current"].as_array() {
        config
            .set_number("current_speed", c[0].as_f64().unwrap())
            .unwrap();
        config
            .set_number("current_direction", c[1].as_f64().unwrap() * DEG)
            .unwrap();
    }
    for (k, v) in extra {
        config.set_number(k, *v).unwrap();
    }
    let model = config.build().unwrap();
    let rows = m["commands"].as_array().unwrap();
    let times = rows.iter().map(|r| r[0].as_f64().unwrap()).collect();
    let values = rows
        .iter()
        .map(|r| {
            let f = |i: usize| r[i].as_f64().unwrap();
            SVector::from([f(1) * DEG, f(2) * DEG, f(3) * RPM])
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
    .run(SVector::from(x0))
    .unwrap();
    trajectory
        .samples
        .iter()
        .map(|s| {
            let mut x = [0.0; 15];
            x.copy_from_slice(s.x.as_slice());
            (s.t, x)
        })
        .collect()
}

/// The largest difference of each state, relative to max(1, the column's largest magnitude),
/// and when.
fn worst(reference: &[Row], ours: &[Row]) -> [(f64, f64); 15] {
    assert_eq!(reference.len(), ours.len(), "row count");
    let mut out = [(0.0, 0.0); 15];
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
fn remus_forward_runs_equal_the_independent_implementation() {
    let all = manoeuvres();
    assert!(all.len() >= 5, "five manoeuvres in manoeuvres.json");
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
            REMUS_STATE_NAMES[j]
        );
        for (j, (d, t)) in w.iter().enumerate() {
            if *d > TOLERANCE {
                failures.push(format!(
                    "{name}: {} differs by {d:.3e} of its scale at t = {t} s",
                    REMUS_STATE_NAMES[j]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The reference is not flat: each manoeuvre moves what it is meant to move.
#[test]
fn the_reference_manoeuvres_excite_the_model() {
    let at = |name: &str, t: f64| {
        reference(name)
            .into_iter()
            .find(|r| (r.0 - t).abs() < 1e-9)
            .unwrap()
            .1
    };
    // From rest at 1200 rpm: near 2 m/s after 30 s, the propeller at its command.
    let x = at("straight-from-rest", 30.0);
    assert!(
        (x[0] - 2.0).abs() < 0.1 && (x[14] - 1200.0 * RPM).abs() < 1e-6,
        "{x:?}"
    );
    // +10 deg rudder: a turn to starboard (psi increasing: the rudder's sway force at the tail
    // is to port); later the rudder command of -25 deg and 1525 rpm saturate at 15 deg and
    // 1525 rpm.
    assert!(at("rudder-turn", 14.0)[11] > 0.5);
    let x = at("rudder-turn", 30.0);
    // (A state crosses its limit within the RK4 step that reaches it, and stays there: the
    // applied value is the state clipped to the limit. The propeller's command is its limit,
    // which the lag approaches from below.)
    assert!(
        x[12] <= -15.0 * DEG && x[12] > -16.0 * DEG,
        "rudder {}",
        x[12]
    );
    assert!((x[14] - 1525.0 * RPM).abs() < 1e-3, "n {}", x[14]);
    // The dive: +8 deg stern plane pitches the nose down and the vehicle goes deeper.
    assert!(at("dive", 11.0)[8] > 1.0);
    assert!(at("dive", 30.0)[14] < 0.0, "the propeller reversed");
    // The cross current pushes the vehicle east: y grows beyond what the turn gives.
    assert!(at("turn-in-cross-current", 30.0)[7].abs() > 5.0);
}

/// The comparison has teeth: the stern planes' lift 10 % larger in the crate fails it.
#[test]
fn a_ten_percent_error_in_the_stern_plane_lift_is_caught() {
    let m = manoeuvres()
        .into_iter()
        .find(|m| m["name"] == "dive")
        .unwrap();
    let reference = reference("dive");
    let ours = crate_run(&m, reference[0].1, &[("CL_delta_s", 0.77)]);
    let d = worst(&reference, &ours)
        .iter()
        .map(|x| x.0)
        .fold(0.0, f64::max);
    println!("CL_delta_s x 1.1: largest relative difference {d:.3e}");
    assert!(
        d > 1e3 * TOLERANCE,
        "CL_delta_s x 1.1 moved the run by only {d:.3e}"
    );
}
