//! The inverse FMU's own work per communication step beyond its internal RK4 steps: 600
//! fmi2DoStep-equivalent calls of 0.1 s (case 5.1a, ten internal steps each) on the FMU instance,
//! against the same 6 000 internal steps of the inverter alone (the loop law, the RK4 step and
//! the divergence watch), alternated, best of N rounds.
//! `cargo run --release --example fmu_overhead -- 20`
use invsim::case::Case;
use invsim::fmi2::instance::{Instance, Sink, Status};
use invsim::fmi2::{Component, InverseFmu};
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
    let mut i: Instance<InverseFmu> =
        Instance::new("bench", Box::new(Quiet), false, InverseFmu::described());
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    i.enter_initialization();
    assert_eq!(i.exit_initialization(), Status::Ok);
    let t = Instant::now();
    for k in 0..STEPS {
        let s = i.do_step(k as f64 * H, H);
        assert_eq!(black_box(s), Status::Ok);
    }
    t.elapsed().as_secs_f64()
}

/// Seconds for the same internal steps of the inverter alone.
fn core_run() -> f64 {
    let case = Case::load("paper-5.1a").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let mut s = inv.start(&trim);
    let h = inv.settings.step;
    let n = (H / h).round() as usize;
    let t = Instant::now();
    for k in 0..STEPS * n {
        let ts = k as f64 * h;
        let applied = inv.applied(&s, ts, h);
        inv.advance_from(&mut s, ts, h, applied).unwrap();
    }
    black_box(&s);
    t.elapsed().as_secs_f64()
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the argument is the number of rounds"))
        .unwrap_or(10);
    let (mut fmu, mut core) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..rounds {
        fmu = fmu.min(fmu_run());
        core = core.min(core_run());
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
        "  the FMU's own work beyond the RK4 substeps:   {:.2} us per step ({:.1} %)",
        per(fmu - core),
        100.0 * (fmu - core) / core
    );
}
