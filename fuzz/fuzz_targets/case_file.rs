//! Case files (JSON) on arbitrary text: parse, apply an override, build the inverter.
#![no_main]

use invsim::case::Case;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(mut case) = Case::parse(text, "fuzz.json")
    {
        let _ = case.set("loop1_gain", "2e4");
        let _ = case.set("theta", "5deg");
        if let Ok(inv) = case.inverter() {
            let _ = inv.validate();
        }
    }
});
