//! The importer's modelDescription.xml parser and validation on arbitrary text.
#![no_main]

use invsim::import::ModelDescription;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(md) = ModelDescription::parse(text)
    {
        // Everything a parsed description offers must be usable.
        for v in &md.variables {
            let _ = md.variable(&v.name);
            let _ = md.parse_real(v, "1.5");
        }
    }
});
