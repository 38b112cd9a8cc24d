//! What `--isolate` costs: one call into an FMU in this process against the same call into the
//! FMU in its own process (a request and a reply over the child's pipes), and a whole Model
//! Exchange run both ways. Best of N rounds; the FMU is the Reference FMUs' BouncingBall unless
//! one is named, and the host is the invsim executable cargo built beside this example.
//! `cargo build --release && cargo run --release --example isolation_overhead -- 5 [FMU]`
use invsim::import::instance::Interface;
use invsim::import::{Fmu, Isolation};
use invsim::master::simulate::{Options, simulate_run};
use std::path::PathBuf;
use std::time::{Duration, Instant};

const CALLS: usize = 20_000;

/// Seconds per fmi2GetReal of one value (and one fmi2SetReal of it back: a master's exchange).
fn per_call(fmu: &Fmu) -> f64 {
    let mut i = fmu
        .instantiate_for(Interface::CoSimulation, "bench", false, false)
        .unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let vr = [fmu.md.variables[1].vr];
    let t = Instant::now();
    for _ in 0..CALLS {
        let v = i.get_real(&vr).unwrap();
        std::hint::black_box(v);
    }
    t.elapsed().as_secs_f64() / CALLS as f64
}

/// Seconds for a Model Exchange run with the default solver.
fn me_run(fmu: &Fmu) -> f64 {
    let o = Options {
        interface: Some(Interface::ModelExchange),
        ..Options::default()
    };
    let t = Instant::now();
    let (r, _) = simulate_run(fmu, &o).unwrap();
    std::hint::black_box(r);
    t.elapsed().as_secs_f64()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rounds: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5);
    let path = args.get(2).map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/reference_fmus/fmi2/BouncingBall.fmu"
        ))
    });
    // target/<profile>/examples/isolation_overhead -> target/<profile>/invsim
    let exe = std::env::current_exe().unwrap();
    let host = exe
        .parent()
        .and_then(|p| p.parent())
        .unwrap()
        .join("invsim");
    if !host.exists() {
        eprintln!(
            "{} is not built: run `cargo build --release` first",
            host.display()
        );
        std::process::exit(2);
    }
    let iso = Isolation {
        host,
        timeout: Duration::from_secs(60),
    };
    let here = Fmu::open(&path).unwrap();
    let there = Fmu::open_isolated(&path, iso).unwrap();
    let (mut call_here, mut call_there, mut run_here, mut run_there) =
        (f64::INFINITY, f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..rounds {
        call_here = call_here.min(per_call(&here));
        call_there = call_there.min(per_call(&there));
        run_here = run_here.min(me_run(&here));
        run_there = run_there.min(me_run(&there));
    }
    println!("{}: best of {rounds} rounds", path.display());
    println!(
        "  one fmi2GetReal: {:.2} us in this process, {:.1} us isolated ({:.0} x; {:.1} us the \
         pipe's round trip)",
        call_here * 1e6,
        call_there * 1e6,
        call_there / call_here,
        (call_there - call_here) * 1e6
    );
    println!(
        "  a Model Exchange run (default solver): {:.2} ms in this process, {:.2} ms isolated \
         ({:.1} x)",
        run_here * 1e3,
        run_there * 1e3,
        run_there / run_here
    );
}
