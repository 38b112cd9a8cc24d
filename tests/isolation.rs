//! The importer on a stiff FMU and on FMUs that crash, built here with gcc (tests/c_fmu/stiff.c):
//! the default Model Exchange solver runs the stiff system accurately with a fraction of the
//! derivative evaluations RK4 needs; with `--isolate` an FMU that segfaults, aborts or hangs
//! ends the run with an error naming the FMU, the call and the time, the rows up to then kept,
//! and the test process (the master) survives; isolated runs equal in-process ones bit for bit.

use invsim::import::instance::Interface;
use invsim::import::{Fmu, Isolation};
use invsim::master::simulate::{Options, Outcome, Results, SolverKind, simulate_run};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

#[path = "common/scratch.rs"]
mod scratch_dir;

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/c_fmu/stiff");
const INVSIM: &str = env!("CARGO_BIN_EXE_invsim");

/// Stiff.fmu in `dir`.
fn build(dir: &Path) -> PathBuf {
    let so = dir.join("Stiff.so");
    let out = Command::new("gcc")
        .args([
            "-shared", "-fPIC", "-O2", "-Wall", "-Wextra", "-Werror", "-I",
        ])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/c_fmu/fmi2"))
        .arg("-o")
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
    let fmu = dir.join("Stiff.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(&std::fs::read(format!("{SRC}.xml")).unwrap())
        .unwrap();
    let platform = invsim::import::platform::HOST_PLATFORMS[0].0;
    z.start_file(format!("binaries/{platform}/Stiff.so"), o)
        .unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

/// The exact solution (x1, x2) at t for a = 1e-3, b = 1e4 from rest.
fn exact(t: f64) -> (f64, f64) {
    let (a, b): (f64, f64) = (1e-3, 1e4);
    let (ca, cb) = (a / (a * a + 1.0), 1.0 / (a * a + 1.0));
    let c1 = -ca;
    let x1 = c1 * (-a * t).exp() + ca * t.cos() + cb * t.sin();
    // x2' + b x2 = b x1: each term of x1 passed through b / (s + b).
    let p = (b * b * ca - b * cb) / (1.0 + b * b);
    let q = b * ca - b * p;
    let e = b / (b - a) * c1;
    let d = -e - p;
    let x2 = e * (-a * t).exp() + p * t.cos() + q * t.sin() + d * (-b * t).exp();
    (x1, x2)
}

fn column(r: &Results, name: &str) -> usize {
    r.names.iter().position(|n| n == name).unwrap()
}

fn me(solver: SolverKind, step: Option<f64>) -> Options {
    Options {
        interface: Some(Interface::ModelExchange),
        solver,
        solver_step: step,
        ..Options::default()
    }
}

#[test]
fn the_default_solver_runs_a_stiff_fmu_accurately_in_a_fraction_of_rk4_s_work() {
    let dir = scratch_dir::Scratch::new("isolation", "stiff");
    let fmu = Fmu::open(&build(&dir)).unwrap();
    let (r, outcome) = simulate_run(&fmu, &me(SolverKind::default(), None)).unwrap();
    assert!(matches!(outcome, Outcome::Completed), "{outcome:?}");
    let (k1, k2, ke) = (
        column(&r, "x1"),
        column(&r, "x2"),
        column(&r, "evaluations"),
    );
    let mut worst: f64 = 0.0;
    for row in &r.rows {
        let (x1, x2) = exact(row[0]);
        worst = worst.max((row[k1] - x1).abs()).max((row[k2] - x2).abs());
    }
    let ours = r.rows.last().unwrap()[ke];
    // RK4 is stable only below 2.8/b = 2.8e-4 s: at its default step (1 ms) it diverges; at
    // 2e-4 s it is accurate, for 4 evaluations a step.
    let e = match simulate_run(&fmu, &me(SolverKind::Rk4, None)).unwrap().1 {
        Outcome::Failed(e) => e.to_string(),
        o => panic!("RK4 at 1 ms on a stiff system: {o:?}"),
    };
    assert!(e.contains("became NaN") || e.contains("diverges"), "{e}");
    let (rk, _) = simulate_run(&fmu, &me(SolverKind::Rk4, Some(2e-4))).unwrap();
    let theirs = rk.rows.last().unwrap()[ke];
    println!(
        "default solver: {ours} derivative evaluations, worst error {worst:.2e}; RK4 at \
         2e-4 s: {theirs} evaluations"
    );
    assert!(worst < 1e-5, "the default solver is off by {worst:e}");
    assert!(
        ours * 10.0 < theirs,
        "{ours} evaluations against RK4's {theirs}"
    );
}

fn isolation(timeout: f64) -> Isolation {
    Isolation {
        host: PathBuf::from(INVSIM),
        timeout: Duration::from_secs_f64(timeout),
    }
}

/// A run of the stiff FMU in its own process with `fault` (0 none, 1 segfault, 2 abort, 3
/// hang) from 0.5 s.
fn isolated_run(fmu: &Path, interface: Interface, fault: i32) -> (Results, Outcome) {
    let o = Options {
        interface: Some(interface),
        start_values: vec![("fault".into(), fault.to_string())],
        ..Options::default()
    };
    let fmu = Fmu::open_isolated(fmu, isolation(1.0)).unwrap();
    simulate_run(&fmu, &o).unwrap()
}

#[test]
fn an_isolated_fmu_that_crashes_aborts_or_hangs_ends_the_run_with_an_error_and_its_rows() {
    let dir = scratch_dir::Scratch::new("isolation", "faults");
    let path = build(&dir);
    // Co-Simulation: the step from 0.5 s fails, the row at 0.5 s is the last; Model Exchange:
    // the integration from 0.4 s asks for the derivatives at 0.5 s, the row at 0.4 s is the last.
    for (interface, function, last_row) in [
        (Interface::CoSimulation, "fmi2DoStep", 0.5),
        (Interface::ModelExchange, "fmi2GetDerivatives", 0.4),
    ] {
        for (fault, how) in [
            (1, "signal 11 (SIGSEGV"),
            (2, "signal 6 (SIGABRT"),
            (3, "did not return within 1 s (--fmu-timeout)"),
        ] {
            let label = format!("{interface:?}, fault {fault}");
            let (r, outcome) = isolated_run(&path, interface, fault);
            let Outcome::Failed(e) = outcome else {
                panic!("{label}: {outcome:?}")
            };
            let e = e.to_string();
            assert!(e.starts_with("Stiff: "), "{label}: the FMU is named: {e}");
            assert!(e.contains(function), "{label}: the call is named: {e}");
            assert!(e.contains(how), "{label}: {e}");
            assert!(
                e.contains("at t = 0.5 s"),
                "{label}: the time is named: {e}"
            );
            // The rows up to the last completed communication point.
            let last = r.rows.last().unwrap()[0];
            assert!(
                (last - last_row).abs() < 1e-9,
                "{label}: rows end at {last} s"
            );
            assert_eq!(
                r.rows.len(),
                (last_row * 10.0).round() as usize + 1,
                "{label}"
            );
        }
    }
}

#[test]
fn an_isolated_run_equals_the_run_in_this_process_bit_for_bit() {
    let dir = scratch_dir::Scratch::new("isolation", "equal");
    let path = build(&dir);
    for interface in [Interface::CoSimulation, Interface::ModelExchange] {
        let o = Options {
            interface: Some(interface),
            ..Options::default()
        };
        let here = simulate_run(&Fmu::open(&path).unwrap(), &o).unwrap();
        let there = simulate_run(&Fmu::open_isolated(&path, isolation(30.0)).unwrap(), &o).unwrap();
        assert!(matches!(there.1, Outcome::Completed), "{:?}", there.1);
        assert_eq!(here.0.names, there.0.names);
        assert_eq!(here.0.rows.len(), there.0.rows.len());
        for (a, b) in here.0.rows.iter().zip(&there.0.rows) {
            let same = a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{interface:?}: {a:?} against {b:?}");
        }
    }
}

#[test]
fn the_cli_writes_the_rows_and_names_the_component_that_crashed() {
    let dir = scratch_dir::Scratch::new("isolation", "cli");
    let path = build(&dir);
    // invsim simulate --isolate: the error, a failing exit code, the rows in the CSV.
    let out = dir.join("stiff.csv");
    let run = Command::new(INVSIM)
        .args(["simulate", "--isolate", "--set", "fault=1", "--out"])
        .arg(&out)
        .arg(&path)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success(), "{err}");
    assert!(
        err.contains("SIGSEGV") && err.contains("fmi2DoStep"),
        "{err}"
    );
    assert!(err.contains("rows up to t = 0.5 s"), "{err}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 6, "{csv}");
    // invsim cosim --isolate: the faulty component named, the other's rows kept.
    let system = dir.join("system.json");
    let fmu = path.display().to_string();
    std::fs::write(
        &system,
        format!(
            r#"{{"stop": 1, "step": 0.1, "components": [
                {{"name": "calm", "fmu": "{fmu}"}},
                {{"name": "wild", "fmu": "{fmu}", "parameters": {{"fault": 2, "fault_time": 0.3}}}}
            ]}}"#
        ),
    )
    .unwrap();
    let out = dir.join("system.csv");
    let run = Command::new(INVSIM)
        .args(["cosim", "--isolate", "--out"])
        .arg(&out)
        .arg(&system)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success(), "{err}");
    assert!(
        err.contains("wild (Stiff)") && err.contains("SIGABRT") && err.contains("t = 0.3 s"),
        "{err}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4, "rows 0 .. 0.3 s: {csv}");
    // The same system without the fault runs to the end.
    std::fs::write(
        &system,
        format!(
            r#"{{"stop": 1, "step": 0.1, "components": [{{"name": "calm", "fmu": "{fmu}"}}]}}"#
        ),
    )
    .unwrap();
    let run = Command::new(INVSIM)
        .args(["cosim", "--isolate"])
        .arg(&system)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
}
