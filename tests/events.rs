//! Model Exchange events through the importer, on a C test FMU built here with gcc
//! (tests/c_fmu/recharge.c): state events located to the tolerance asked for, a time event,
//! event iteration, terminateSimulation, events that never settle, and a strict FMU's own
//! messages reaching the user. Checked against the model's analytic solution.

use invsim::import::Fmu;
use invsim::import::instance::Interface;
use invsim::master::simulate::{Options, Outcome, Results, SolverKind, simulate_run};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/scratch.rs"]
mod scratch_dir;

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/c_fmu/recharge");

/// Recharge.fmu in `dir` (its description's GUID replaced by `guid` if given).
fn build(dir: &Path, guid: Option<&str>) -> PathBuf {
    let so = dir.join("Recharge.so");
    let out = Command::new("gcc")
        .args([
            "-shared",
            "-fPIC",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-fvisibility=hidden",
            "-o",
        ])
        .arg(&so)
        .arg(format!("{SRC}.c"))
        .arg("-lm")
        .output()
        .expect("gcc runs (it is on every machine this project builds on)");
    assert!(
        out.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut xml = std::fs::read_to_string(format!("{SRC}.xml")).unwrap();
    if let Some(g) = guid {
        xml = xml.replace("{0d7c5a6e-2b8f-4e61-9c3a-5f1e7b2d4a90}", g);
    }
    let fmu = dir.join("Recharge.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    let platform = invsim::import::platform::HOST_PLATFORMS[0].0;
    z.start_file(format!("binaries/{platform}/Recharge.so"), o)
        .unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

/// The analytic recharge times up to `stop` for x' = -k x from x(0) = 1, k = k1 before
/// t_switch and k2 after, recharged to 1 at x = low.
fn recharges(k1: f64, k2: f64, t_switch: f64, low: f64, stop: f64) -> Vec<f64> {
    let (mut t, mut x, mut k, mut switched) = (0.0_f64, 1.0_f64, k1, false);
    let mut out = Vec::new();
    loop {
        let hit = t + (x / low).ln() / k;
        if !switched && hit > t_switch {
            x *= (-k * (t_switch - t)).exp();
            (t, k, switched) = (t_switch, k2, true);
            continue;
        }
        if hit > stop {
            return out;
        }
        out.push(hit);
        (t, x) = (hit, 1.0);
    }
}

/// x at time t (after the event at t when there is one).
fn x_exact(t: f64, events: &[f64]) -> f64 {
    let last = events
        .iter()
        .copied()
        .filter(|&e| e <= t)
        .fold(0.0, f64::max);
    let (k1, k2, ts) = (1.0, 2.0, 2.5);
    if last >= ts {
        (-k2 * (t - last)).exp()
    } else if t <= ts {
        (-k1 * (t - last)).exp()
    } else {
        (-k1 * (ts - last)).exp() * (-k2 * (t - ts)).exp()
    }
}

fn run(fmu: &Path, o: Options) -> (Results, Outcome) {
    let fmu = Fmu::open(fmu).unwrap();
    let o = Options {
        interface: Some(Interface::ModelExchange),
        ..o
    };
    simulate_run(&fmu, &o).unwrap()
}

/// `invsim simulate FMU --set SET --out OUT`, as a user runs it.
fn simulate_cli(fmu: &Path, set: &str, out: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_invsim"))
        .args(["simulate", "--set", set])
        .arg(fmu)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn col(r: &Results, name: &str) -> usize {
    r.names.iter().position(|n| n == name).unwrap()
}

/// The times of the event rows (a row before and one after each event, at the same time).
fn event_times(r: &Results) -> Vec<f64> {
    r.rows
        .windows(2)
        .filter(|w| w[0][0] == w[1][0])
        .map(|w| w[0][0])
        .collect()
}

#[test]
fn state_and_time_events_at_the_analytic_times() {
    let dir = scratch_dir::Scratch::new("events", "analytic");
    let fmu = build(&dir, None);
    let exact = recharges(1.0, 2.0, 2.5, 0.3, 5.0);
    assert_eq!(exact.len(), 6, "{exact:?}");
    for solver in [SolverKind::Rk4, SolverKind::Dopri45, SolverKind::Rosenbrock] {
        let (r, outcome) = run(
            &fmu,
            Options {
                solver,
                tolerance: Some(1e-9),
                ..Options::default()
            },
        );
        assert!(
            matches!(outcome, Outcome::Completed),
            "{solver:?}: {outcome:?}"
        );
        let ev = event_times(&r);
        // The recharges and the time event at 2.5 s, in order.
        let mut expected = exact.clone();
        expected.push(2.5);
        expected.sort_by(f64::total_cmp);
        assert_eq!(
            ev.len(),
            expected.len(),
            "{solver:?}: {ev:?} against {expected:?}"
        );
        for (a, b) in ev.iter().zip(&expected) {
            assert!(
                (a - b).abs() < 1e-8,
                "{solver:?}: event at {a} s, analytic {b} s"
            );
        }
        let (y, count, rounds) = (col(&r, "y"), col(&r, "count"), col(&r, "rounds"));
        let last = r.rows.last().unwrap();
        assert_eq!(last[0], 5.0);
        assert_eq!(last[count], 6.0, "{solver:?}: recharges counted");
        assert_eq!(
            last[rounds], 2.0,
            "each event took two rounds of event iteration"
        );
        // y = 2 x (an output, not a state) at every row.
        for row in &r.rows {
            let t = row[0];
            let after = ev.contains(&t)
                && r.rows.iter().rposition(|q| q[0] == t).unwrap()
                    == r.rows.iter().position(|q| std::ptr::eq(q, row)).unwrap();
            let x = if ev.contains(&t) && !after {
                // The row before a recharge: x at the threshold (or just past the switch).
                if exact.iter().any(|e| (e - t).abs() < 1e-8) {
                    0.3
                } else {
                    x_exact(t, &exact)
                }
            } else if after && exact.iter().any(|e| (e - t).abs() < 1e-8) {
                // The row after a recharge: x back at 1 (whichever side of the analytic time
                // the located crossing fell, within 1e-8 s).
                1.0
            } else {
                x_exact(t, &exact)
            };
            assert!(
                (row[y] - 2.0 * x).abs() < 1e-6,
                "{solver:?}: y({t}) = {} against {}",
                row[y],
                2.0 * x
            );
        }
    }
}

#[test]
fn a_state_event_is_located_to_the_tolerance_asked_for() {
    let dir = scratch_dir::Scratch::new("events", "tolerance");
    let fmu = build(&dir, None);
    let exact = recharges(1.0, 2.0, 2.5, 0.3, 5.0);
    // The solver's own error in the crossing time: RK4's at the 1 ms step, 1e-11 s; the
    // default (Rosenbrock) at a relative tolerance of 1e-10, 1e-9 s. (At its default 1e-6 the
    // sixth recharge is 7.6e-8 s early: the state's error, which location cannot undo.)
    for (solver, own, rtol) in [
        (SolverKind::Rk4, 1e-11, None),
        (SolverKind::default(), 1e-9, Some(1e-10)),
    ] {
        for tol in [1e-3, 1e-6, 1e-12] {
            let (r, _) = run(
                &fmu,
                Options {
                    event_tolerance: Some(tol),
                    solver,
                    tolerance: rtol,
                    ..Options::default()
                },
            );
            let ev: Vec<f64> = event_times(&r).into_iter().filter(|t| *t != 2.5).collect();
            assert_eq!(ev.len(), exact.len());
            // On the far side of the crossing, at most the tolerance after it; each recharge
            // starts the next decay, so a late one delays those after it. RK4's 1 ms steps
            // bracket each crossing far inside the tolerance; Rosenbrock's longer steps give
            // the located point up to the tolerance, which adds up over the events before.
            let late = if solver == SolverKind::Rk4 { 1.0 } else { 6.0 };
            for (a, b) in ev.iter().zip(&exact) {
                assert!(
                    *a >= b - own && *a <= b + late * tol + own,
                    "{solver:?}, tolerance {tol}: event at {a} s, analytic {b} s"
                );
            }
        }
    }
}

#[test]
fn terminate_simulation_ends_the_run_with_its_result() {
    let dir = scratch_dir::Scratch::new("events", "terminate");
    let fmu = build(&dir, None);
    let exact = recharges(1.0, 2.0, 2.5, 0.3, 5.0);
    let (r, outcome) = run(
        &fmu,
        Options {
            start_values: vec![("stop_after".into(), "2".into())],
            solver: SolverKind::Rk4,
            ..Options::default()
        },
    );
    let Outcome::Ended(note) = outcome else {
        panic!("{outcome:?}")
    };
    assert!(note.contains("Recharge asked to terminate"), "{note}");
    let last = r.rows.last().unwrap();
    assert!(
        (last[0] - exact[1]).abs() < 1e-8,
        "ends at {} s, the second recharge is at {} s",
        last[0],
        exact[1]
    );
    assert_eq!(last[col(&r, "count")], 2.0);
}

#[test]
fn events_that_never_settle_fail_clearly_and_keep_the_rows_before() {
    let dir = scratch_dir::Scratch::new("events", "settle");
    let fmu = build(&dir, None);
    let (r, outcome) = run(
        &fmu,
        Options {
            start_values: vec![("never_settle".into(), "1".into())],
            solver: SolverKind::Rk4,
            ..Options::default()
        },
    );
    let Outcome::Failed(e) = outcome else {
        panic!("{outcome:?}")
    };
    let e = e.to_string();
    let first = recharges(1.0, 2.0, 2.5, 0.3, 5.0)[0];
    assert!(
        e.contains("Recharge")
            && e.contains("do not settle")
            && e.contains("1000 rounds")
            && e.contains("event 1"),
        "{e}"
    );
    // The rows up to the first event are kept (the last one is the row before it).
    let last = r.rows.last().unwrap()[0];
    assert!(
        (last - first).abs() < 1e-8 && r.rows.len() > 100,
        "{} rows, to {last} s",
        r.rows.len()
    );

    // Through the CLI: the error names the FMU and the cause, the rows so far are written.
    let out_csv = dir.join("out.csv");
    let out = simulate_cli(&fmu, "k1=-1", &out_csv);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    // The FMU's own message (it logs errors whatever the logging setting).
    assert!(
        err.contains("fmi2ExitInitializationMode returned fmi2Error")
            && err.contains("k1 = -1, k2 = 2: the rates must be > 0 (Recharge)"),
        "{err}"
    );
}

#[test]
fn a_strict_fmus_refusal_says_what_it_logged() {
    let dir = scratch_dir::Scratch::new("events", "guid");
    // This FMU logs why it refuses only with logging on: the importer asks again with logging
    // on, so that the reason reaches the user.
    let fmu = build(&dir, Some("{00000000-0000-0000-0000-000000000000}"));
    let fmu = Fmu::open(&fmu).unwrap();
    let e = match fmu.instantiate_for(Interface::ModelExchange, "r", false, false) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("instantiated with a wrong GUID"),
    };
    assert!(
        // Formatted with its arguments (a %s each, and a %% as %).
        e.contains("fmi2Instantiate returned NULL")
            && e.contains(
                "the GUID {00000000-0000-0000-0000-000000000000} does not match this binary's \
                 {0d7c5a6e-2b8f-4e61-9c3a-5f1e7b2d4a90} (100% sure)"
            ),
        "{e}"
    );
    // And it instantiates (it insists on the memory callbacks) with the right one.
    let good = Fmu::open(&build(&dir, None)).unwrap();
    assert!(
        good.instantiate_for(Interface::ModelExchange, "r", false, false)
            .is_ok()
    );
    // Co-Simulation, which it does not offer, is refused before the binary is called.
    let e = good
        .instantiate("r", false, false)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("Recharge offers Model Exchange only"), "{e}");
}

#[test]
fn the_cli_writes_the_rows_before_a_failure_and_says_where_they_are() {
    let dir = scratch_dir::Scratch::new("events", "cli");
    let fmu = build(&dir, None);
    let out_csv = dir.join("out.csv");
    let out = simulate_cli(&fmu, "never_settle=1", &out_csv);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("do not settle") && err.contains("rows up to t = 1.20397"),
        "{err}"
    );
    let csv = std::fs::read_to_string(&out_csv).unwrap();
    assert!(
        csv.starts_with("\"time\",\"y\",\"count\",\"rounds\""),
        "{csv:.80}"
    );
    assert!(csv.lines().count() > 100);
    // A run the FMU ends itself: a note, and success.
    let out = simulate_cli(&fmu, "stop_after=1", &out_csv);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("note: Recharge asked to terminate the simulation at t = 1.20397"),
        "{err}"
    );
}

#[test]
fn an_fmu_that_breaks_down_mid_run_is_named_and_its_rows_kept() {
    let dir = scratch_dir::Scratch::new("events", "fatal");
    let fmu = build(&dir, None);
    for solver in [SolverKind::Rk4, SolverKind::Dopri45, SolverKind::Rosenbrock] {
        let (r, outcome) = run(
            &fmu,
            Options {
                solver,
                start_values: vec![("fail_at".into(), "1.5".into())],
                ..Options::default()
            },
        );
        let Outcome::Failed(e) = outcome else {
            panic!("{outcome:?}")
        };
        let e = e.to_string();
        // The FMU, the function, the status and what it logged (with a NULL category).
        assert!(
            e.contains("Recharge: fmi2GetDerivatives returned fmi2Fatal")
                && e.contains("internal solver broke down"),
            "{e}"
        );
        let last = r.rows.last().unwrap()[0];
        assert!(
            (1.4..1.5).contains(&last),
            "{solver:?}: rows kept to {last} s"
        );
    }
}
