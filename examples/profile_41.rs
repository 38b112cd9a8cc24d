//! Repeated paper-4.1 inverse runs from the trim, printing the mean and best wall time per run;
//! also the program to hand to profilers:
//! `cargo run --release --example profile_41 -- 200` or
//! `valgrind --tool=callgrind target/release/examples/profile_41 3`.
use std::time::Instant;

fn main() {
    let runs: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the argument is the number of runs"))
        .unwrap_or(3);
    let case = invsim::case::Case::load("paper-4.1").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    let mut best = f64::INFINITY;
    let all = Instant::now();
    for _ in 0..runs {
        let t = Instant::now();
        std::hint::black_box(inv.run_from(trim.clone()).unwrap());
        best = best.min(t.elapsed().as_secs_f64());
    }
    let mean = all.elapsed().as_secs_f64() / runs as f64;
    println!(
        "paper-4.1 run from trim: {runs} runs, mean {:.3} ms, best {:.3} ms",
        mean * 1e3,
        best * 1e3
    );
}
