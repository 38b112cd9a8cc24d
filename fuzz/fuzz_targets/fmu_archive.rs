//! The .fmu unpacker on arbitrary bytes: refuses or unpacks into its own temporary folder, never
//! writes outside it, never inflates past the limit.
#![no_main]

use invsim::import::archive::unpack_from;
use libfuzzer_sys::fuzz_target;
use std::io::Cursor;
use std::path::Path;

const LIMIT: u64 = 1 << 20;

fuzz_target!(|data: &[u8]| {
    if let Ok(dir) = unpack_from(Cursor::new(data), Path::new("fuzz.fmu"), LIMIT) {
        // What landed is inside the folder and within the limit.
        let mut total = 0;
        let mut stack = vec![dir.path.clone()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let e = e.unwrap();
                let m = std::fs::symlink_metadata(e.path()).unwrap();
                assert!(!m.file_type().is_symlink(), "a symbolic link was written");
                assert!(e.path().starts_with(&dir.path));
                if m.is_dir() {
                    stack.push(e.path());
                } else {
                    total += m.len();
                }
            }
        }
        assert!(total <= LIMIT, "{total} bytes unpacked");
    }
});
