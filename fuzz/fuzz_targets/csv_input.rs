//! The forward run's CSV input on arbitrary text: the table parser and the input signal built
//! from it; every value the signal returns is finite.
#![no_main]

use invsim::io::csv::parse_table;
use invsim::io::inputs::input_signal;
use invsim::model::INPUT_NAMES;
use invsim::simulation::InputSignal;
use libfuzzer_sys::fuzz_target;
use nalgebra::SVector;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(table) = parse_table(Path::new("fuzz.csv"), text)
        && let Ok(signal) = input_signal(&table, &INPUT_NAMES, &SVector::<f64, 6>::zeros())
    {
        for t in [-1.0, 0.0, 0.5, 1e9] {
            let u = signal.at(t);
            assert!(u.iter().all(|x| x.is_finite()), "non-finite input at t = {t}");
        }
    }
});
