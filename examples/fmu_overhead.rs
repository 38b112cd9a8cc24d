//! The inverse FMU's own work per communication step beyond its internal RK4 steps: 600
//! fmi2DoStep-equivalent calls of 0.1 s (case 5.1a, ten internal steps each) on the FMU instance,
//! against the same 6 000 internal steps of the inverter alone (the loop law, the RK4 step and
//! the divergence watch), alternated, best of N rounds.
//! `cargo run --release --example fmu_overhead -- 20`
//!
//! Wall time on a shared machine is noisy; instruction counts are not:
//! `valgrind --tool=callgrind target/release/examples/fmu_overhead count fmu 600` (and `core`,
//! and 1200 steps: the difference per 600 steps cancels the set-up; see `--help`).
use invsim::case::Case;
use invsim::export::InverseFmu;
use invsim::fmi::Component;
use invsim::fmi::instance::{Instance, Sink, Status};
use std::hint::black_box;
use std::time::Instant;

struct Quiet;
impl Sink for Quiet {
    fn log(&self, _: &str, _: Status, _: &str, _: &str) {}
}

const STEPS: usize = 600;
const H: f64 = 0.1;

/// Seconds for STEPS communication steps on the FMU instance.
fn fmu_run() -> f64 {
    fmu_steps(STEPS)
}

fn fmu_steps(steps: usize) -> f64 {
    let mut i: Instance<InverseFmu> =
        Instance::new("bench", Box::new(Quiet), false, InverseFmu::described());
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    i.enter_initialization();
    assert_eq!(i.exit_initialization(), Status::Ok);
    let t = Instant::now();
    for k in 0..steps {
        let s = i.do_step(k as f64 * H, H);
        assert_eq!(black_box(s), Status::Ok);
    }
    t.elapsed().as_secs_f64()
}

/// Seconds for the same internal steps of the inverter alone (the loop law, the RK4 step, the
/// divergence watch).
fn core_run() -> f64 {
    core_steps(STEPS)
}

fn core_steps(steps: usize) -> f64 {
    let case = Case::load("paper-5.1a").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let mut s = inv.start(&trim);
    let h = inv.settings.step;
    let n = (H / h).round() as usize;
    let t = Instant::now();
    // As the CLI's run steps: each step starts from the references the last one ended with.
    let mut refs = invsim::inverse::loops::reference_values(&inv.loops, 0.0);
    for k in 0..steps * n {
        let ts = k as f64 * h;
        let applied = inv.applied_for(&s, &refs, h);
        refs = inv.step(&mut s, ts, h, applied).unwrap();
    }
    black_box(&s);
    t.elapsed().as_secs_f64()
}

/// Seconds for the CLI's whole run of the case (60 s: the same 6 000 internal steps, plus its
/// rows, limit intervals and replay-ready histories).
fn cli_run() -> f64 {
    let case = Case::load("paper-5.1a").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let t = Instant::now();
    black_box(inv.run_from(trim).unwrap());
    t.elapsed().as_secs_f64()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--help") {
        println!(
            "fmu_overhead [ROUNDS]: wall time, best of ROUNDS\n\
             fmu_overhead count fmu|core STEPS: run once, for an instruction counter"
        );
        return;
    }
    if args.first().map(String::as_str) == Some("count") {
        let steps: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(STEPS);
        match args.get(1).map(String::as_str) {
            Some("fmu") => black_box(fmu_steps(steps)),
            _ => black_box(core_steps(steps)),
        };
        return;
    }
    let rounds: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the argument is the number of rounds"))
        .unwrap_or(10);
    let (mut fmu, mut core, mut cli) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..rounds {
        fmu = fmu.min(fmu_run());
        core = core.min(core_run());
        cli = cli.min(cli_run());
    }
    let per = |x: f64| x / STEPS as f64 * 1e6;
    println!(
        "case 5.1a, {STEPS} communication steps of {H} s (10 internal steps each), best of {rounds}:"
    );
    println!(
        "  FMU instance (fmi2DoStep without the C ABI): {:.2} us per step",
        per(fmu)
    );
    println!(
        "  inverter alone, the same internal steps:     {:.2} us per step",
        per(core)
    );
    println!(
        "  the CLI's run of the case (Inverter::run_from): {:.2} us per 0.1 s",
        per(cli)
    );
    println!(
        "  the FMU's own work beyond the RK4 substeps:   {:.2} us per step ({:.1} %)",
        per(fmu - core),
        100.0 * (fmu - core) / core
    );
}
