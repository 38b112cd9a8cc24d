//! One paper-4.1 inverse run, for profilers: `valgrind --tool=callgrind target/release/examples/profile_41`.
fn main() {
    let case = invsim::case::Case::load("paper-4.1").unwrap();
    let inv = case.inverter().unwrap();
    let trim = inv.trim().unwrap();
    for _ in 0..3 {
        std::hint::black_box(inv.run_from(trim.clone()).unwrap());
    }
}
